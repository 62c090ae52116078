#include "skinpose/nn/transfer_net.h"

#include <numeric>

#include <torch/utils.h>

#include "skinpose/nn/gk_edge_conv.h"
#include "skinpose/nn/rigging_net.h"
#include "skinpose/nn/skeleton_edge_conv.h"
#include "skinpose/nn/skeleton_prior.h"
#include "skinpose/nn/skinning_pool.h"

namespace skinpose {

TransferNetImpl::TransferNetImpl(const NetworkConfig& config) : config_(config) {
  encoder_ = register_module("encoder", torch::nn::ModuleList());
  int in = 3;
  for (const int width : config.transfer_widths) {
    encoder_->push_back(GKEdgeConv(in, width, config.knn));
    in = width;
  }
  const int features = std::accumulate(config.transfer_widths.begin(), config.transfer_widths.end(), 0);
  skeleton_ = register_module("skeleton", torch::nn::ModuleList());
  in = 2 * features + 6;  // eq. (12)
  for (const int width : config.transfer_skeleton_widths) {
    skeleton_->push_back(SkeletonEdgeConv(in, width, config.skeleton.joint_parents()));
    in = width;
  }
  const int positions = config.transfer_prior == "skeleton_lbs" ? 6 : 3;
  decoder1_ = register_module("decoder1", torch::nn::Linear(config.latent_transform_width() + positions, config.decoder_width));
  decoder2_ = register_module("decoder2", torch::nn::Linear(config.decoder_width, config.decoder_width / 2));
  decoder3_ = register_module("decoder3", torch::nn::Linear(config.decoder_width / 2, 3));
  if (positions == 6) {
    // Start exactly at skeleton LBS: the correction begins at zero.
    const torch::NoGradGuard no_grad;
    decoder3_->weight.zero_();
    decoder3_->bias.zero_();
  }
}

torch::Tensor TransferNetImpl::forward(const TransferInput& input) {
  // N(W): the ablation replaces both weight matrices by all-ones matrices of the same shape.
  const bool ones = config_.ablation.all_ones_weights;
  const torch::Tensor source_weights = ones ? torch::ones_like(input.source_weights) : input.source_weights;
  const torch::Tensor reference_weights = ones ? torch::ones_like(input.reference_weights) : input.reference_weights;
  const torch::Tensor source_features = encode_vertices(encoder_, input.source_vertices, input.source_rings, input.source_knn);        // eq. (8)
  const torch::Tensor reference_features = encode_vertices(encoder_, input.reference_vertices, input.reference_rings, input.reference_knn);  // eq. (9)
  torch::Tensor x = torch::cat({skinning_pool(source_weights, source_features), skinning_pool(reference_weights, reference_features),
                                input.source_joints, input.reference_joints},
                               -1);  // eq. (12)
  for (const auto& layer : *skeleton_) x = layer->as<SkeletonEdgeConv>()->forward(x);  // T [B,J,h_t]
  const torch::Tensor per_vertex = skinning_unpool(source_weights, x);               // eq. (13)
  if (config_.transfer_prior == "skeleton_lbs") {
    // The prior uses the real weights even under N(W): it is the baseline being corrected.
    const torch::Tensor prior = skeleton_lbs(input.source_vertices, input.source_weights, input.source_joints, input.reference_joints, config_.skeleton.joint_parents());
    const torch::Tensor decoder_input = torch::cat({per_vertex, input.source_vertices, prior}, -1);
    return prior + decoder3_->forward(leaky(decoder2_->forward(leaky(decoder1_->forward(decoder_input)))));
  }
  const torch::Tensor hidden = leaky(decoder2_->forward(leaky(decoder1_->forward(torch::cat({per_vertex, input.source_vertices}, -1)))));
  return input.source_vertices + decoder3_->forward(hidden);  // eq. (14), as a displacement
}

}  // namespace skinpose
