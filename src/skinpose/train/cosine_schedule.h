#pragma once
/// \file cosine_schedule.h
/// Cosine annealing (LibTorch's C++ API has none): lr(t) = lr_min + ½(lr_0 − lr_min)(1 + cos(πt/T)),
/// optionally after a linear warm-up over the first W steps, lr(t) = lr_0 · (t+1)/W. The
/// warm-up is for fine-tuning a trained network: a fresh Adam's first steps move every
/// weight by about the learning rate whatever the gradient (docs/shipped_model.md).

#include <torch/optim/optimizer.h>

namespace skinpose {

class CosineSchedule {
 public:
  CosineSchedule(double initial, long long total_steps, double minimum = 0.0, long long warmup_steps = 0);
  double rate(long long step) const;
  /// Sets every parameter group of `optimizer` (Adam) to rate(step).
  void apply(torch::optim::Optimizer& optimizer, long long step) const;

 private:
  double initial_;
  long long total_;
  double minimum_;
  long long warmup_;
};

}  // namespace skinpose
