#include "model_option.h"

#include <cstdlib>

#include "skinpose/forward/forward_networks.h"

namespace skinpose::cli {

std::string default_model_path() {
  if (const char* path = std::getenv("SKINPOSE_MODEL"); path != nullptr && *path != '\0') return path;
  return SKINPOSE_DEFAULT_MODEL;
}

void add_model_option(CLI::App* command, std::string& path) {
  path = default_model_path();
  command->add_option("--model", path, "model file (default: the shipped model, or $SKINPOSE_MODEL)");
}

std::unique_ptr<PoseNetworks> load_inference_model(const std::string& path) { return open_forward_networks(path); }

}  // namespace skinpose::cli
