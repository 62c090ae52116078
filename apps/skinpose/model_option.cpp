#include "model_option.h"

#include <cstdlib>

namespace skinpose::cli {

std::string default_model_path() {
  if (const char* path = std::getenv("SKINPOSE_MODEL"); path != nullptr && *path != '\0') return path;
  return SKINPOSE_DEFAULT_MODEL;
}

void add_model_option(CLI::App* command, std::string& path) {
  path = default_model_path();
  command->add_option("--model", path, "model file (default: the shipped model, or $SKINPOSE_MODEL)");
}

SkinposeModel load_inference_model(const std::string& path) {
  LoadedModel loaded = load_model(path);
  loaded.model->eval();
  return loaded.model;
}

}  // namespace skinpose::cli
