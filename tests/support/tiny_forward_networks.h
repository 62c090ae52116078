#pragma once
/// \file tiny_forward_networks.h
/// tiny_network()'s networks with LibTorch's initial weights, run without LibTorch (as
/// `skinpose transfer` runs a model file): the inference tests' networks.

#include <torch/torch.h>

#include "skinpose/forward/forward_networks.h"
#include "skinpose/nn/skinpose_model.h"
#include "support/tiny_network.h"

namespace skinpose::test {

inline std::unique_ptr<ForwardNetworks> tiny_forward_networks(int network_vertices, int seed) {
  torch::manual_seed(seed);
  NetworkConfig config = tiny_network();
  config.network_vertices = network_vertices;
  SkinposeModel model(config);
  return std::make_unique<ForwardNetworks>(model_file(model), "tiny");
}

}  // namespace skinpose::test
