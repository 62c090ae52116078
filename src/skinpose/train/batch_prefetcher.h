#pragma once
/// \file batch_prefetcher.h
/// Makes one stage's batches in order on a background thread, a few steps ahead of the
/// loop. Batch s is whatever `make(s)` returns: the trainer's is a pure function of the step
/// (trainer.cpp), so the data never depends on timing, and resuming at step s sees exactly
/// what an uninterrupted run would.

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "skinpose/train/training_batch.h"

namespace skinpose {

class BatchPrefetcher {
 public:
  /// Steps first … last − 1; at most `ahead` batches wait made.
  BatchPrefetcher(std::function<TrainingBatch(long long step)> make, long long first, long long last, int ahead = 3);
  ~BatchPrefetcher();
  BatchPrefetcher(const BatchPrefetcher&) = delete;
  BatchPrefetcher& operator=(const BatchPrefetcher&) = delete;

  /// The next step's batch; rethrows what `make` threw for it.
  TrainingBatch next();

 private:
  std::function<TrainingBatch(long long)> make_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<TrainingBatch> queue_;
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread worker_;  // last: starts after the members it uses exist
};

}  // namespace skinpose
