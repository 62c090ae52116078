#pragma once
/// \file libtorch_commands.h
/// The commands that need LibTorch: training, and evaluating or upgrading model files of any
/// format. They live in `skinpose-networks`; `skinpose` lists them and hands them over
/// (forward_command.cpp), so that every other command, inference included, starts without
/// LibTorch's second of initialisers (docs/startup.md).

#include <array>
#include <string_view>
#include <utility>

namespace skinpose::cli {

/// Name and one-line description of each LibTorch command, in --help order.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 3> kLibTorchCommands = {{
    {"eval", "Score the model(s) and the baselines on generated pairs (the seed's Tables 1-2), or on real characters posed by their own animations"},
    {"train", "Train the rigging and transfer networks (the seed's three stages)"},
    {"upgrade-model", "Rewrite a model file of format 1 or 2 (a LibTorch archive) as format 3, which inference reads"},
}};

/// The description of LibTorch command `name` (empty for another name).
constexpr std::string_view libtorch_command_description(std::string_view name) {
  for (const auto& [command, description] : kLibTorchCommands) {
    if (command == name) return description;
  }
  return {};
}

/// The file name of the binary that runs them, beside `skinpose`.
inline constexpr std::string_view kLibTorchBinary = "skinpose-networks";

}  // namespace skinpose::cli
