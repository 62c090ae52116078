#pragma once
/// \file network_commands.h
/// The commands that run the networks. They live in `skinpose-networks`, the binary that
/// links LibTorch; `skinpose` lists them and hands them over (forward_command.cpp), so that
/// the commands that need no network start without LibTorch's second of initialisers.

#include <array>
#include <string_view>
#include <utility>

namespace skinpose::cli {

/// Name and one-line description of each network command, in --help order.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kNetworkCommands = {{
    {"rig", "Predict 24 joints and skinning weights for a mesh; write rig JSON or a skinned GLB"},
    {"transfer", "Pose the source mesh like the reference; the source keeps its vertices, faces and scale"},
    {"eval", "Score the model(s) and the baselines on generated pairs (the seed's Tables 1-2)"},
    {"bench", "Time what a user runs: start-up, generation, file reading, rig, transfer, sequences (median wall times)"},
    {"train", "Train the rigging and transfer networks (the seed's three stages)"},
    {"serve", "A local HTTP server that keeps the model loaded, with a web page: GET /, GET /health, POST /rig, POST /transfer"},
}};

/// The description of network command `name` (empty for another name).
constexpr std::string_view network_command_description(std::string_view name) {
  for (const auto& [command, description] : kNetworkCommands) {
    if (command == name) return description;
  }
  return {};
}

/// The file name of the binary that runs them, beside `skinpose`.
inline constexpr std::string_view kNetworksBinary = "skinpose-networks";

}  // namespace skinpose::cli
