#pragma once
/// \file model_option.h
/// `--model M` for the commands that run the networks: the shipped model by default.

#include <string>

#include <CLI/CLI.hpp>

#include <memory>

#include "skinpose/forward/pose_networks.h"

namespace skinpose::cli {

/// $SKINPOSE_MODEL if set, else the installed share's shipped model, else the source tree's
/// (util/install_layout.h).
std::string default_model_path();

/// Registers `--model` on `command`, writing into `path` (preset to the default).
void add_model_option(CLI::App* command, std::string& path);

/// Loads a model file (format 3) for inference, without LibTorch; errors name the file.
std::unique_ptr<PoseNetworks> load_inference_model(const std::string& path);

}  // namespace skinpose::cli
