#include "model_option.h"

#include "skinpose/forward/forward_networks.h"
#include "skinpose/util/install_layout.h"

namespace skinpose::cli {

std::string default_model_path() { return shipped_model_path(executable_folder(), SKINPOSE_DEFAULT_MODEL); }

void add_model_option(CLI::App* command, std::string& path) {
  path = default_model_path();
  command->add_option("--model", path, "model file (default: the shipped model, or $SKINPOSE_MODEL)");
}

std::unique_ptr<PoseNetworks> load_inference_model(const std::string& path) { return open_forward_networks(path); }

}  // namespace skinpose::cli
