#include "skinpose/train/cosine_schedule.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <torch/optim/adam.h>

namespace skinpose {

CosineSchedule::CosineSchedule(double initial, long long total_steps, double minimum, long long warmup_steps)
    : initial_(initial), total_(std::max(total_steps, 1LL)), minimum_(minimum), warmup_(std::max(warmup_steps, 0LL)) {}

double CosineSchedule::rate(long long step) const {
  if (step < warmup_) return initial_ * static_cast<double>(step + 1) / static_cast<double>(warmup_);
  const double progress = std::clamp(static_cast<double>(step) / static_cast<double>(total_), 0.0, 1.0);
  return minimum_ + 0.5 * (initial_ - minimum_) * (1.0 + std::cos(std::numbers::pi * progress));
}

void CosineSchedule::apply(torch::optim::Optimizer& optimizer, long long step) const {
  for (auto& group : optimizer.param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(rate(step));
}

}  // namespace skinpose
