#pragma once
/// \file tensor_fingerprint.h
/// A 64-bit fingerprint of tensors' bytes: model files and checkpoints carry one of their
/// weights, so a damaged file is an error rather than a silently different model, and
/// data-parallel ranks compare theirs to find replicas that drifted apart.

#include <cstdint>
#include <vector>

#include <torch/nn/module.h>
#include <torch/types.h>

namespace skinpose {

/// FNV-1a over the bytes of every tensor, in order (read on the CPU). Equal tensors hash
/// equal; one flipped bit changes the hash.
std::uint64_t tensor_fingerprint(const std::vector<torch::Tensor>& tensors);

/// The fingerprint of a module's parameters and buffers, in registration order.
std::uint64_t weights_fingerprint(const torch::nn::Module& module);

}  // namespace skinpose
