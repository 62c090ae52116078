#pragma once
/// \file tiny_network.h
/// A network small enough for unit tests: the structure is what they check.

#include "skinpose/forward/network_config.h"

namespace skinpose::test {

inline NetworkConfig tiny_network() {
  NetworkConfig config = NetworkConfig::standard();
  config.knn = 6;
  config.rig_widths = {8, 8, 8};
  config.rig_global_width = 8;
  config.rig_head_width = 16;
  config.joint_skeleton_widths = {8};
  config.transfer_widths = {16, 16, 16};
  config.transfer_skeleton_widths = {32};
  config.decoder_width = 64;
  return config;
}

}  // namespace skinpose::test
