#include "skinpose/train/batch_prefetcher.h"

#include <utility>

namespace skinpose {

BatchPrefetcher::BatchPrefetcher(std::function<TrainingBatch(long long step)> make, long long first, long long last, int ahead)
    : make_(std::move(make)), worker_([this, first, last, ahead] {
        for (long long step = first; step < last; ++step) {
          TrainingBatch made;
          try {
            made = make_(step);
          } catch (...) {
            const std::lock_guard<std::mutex> lock(mutex_);
            error_ = std::current_exception();
            ready_.notify_all();
            return;
          }
          std::unique_lock<std::mutex> lock(mutex_);
          space_.wait(lock, [this, ahead] { return queue_.size() < static_cast<std::size_t>(ahead) || stop_; });
          if (stop_) return;
          queue_.push_back(std::move(made));
          ready_.notify_all();
        }
      }) {}

BatchPrefetcher::~BatchPrefetcher() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    space_.notify_all();
  }
  worker_.join();
}

TrainingBatch BatchPrefetcher::next() {
  std::unique_lock<std::mutex> lock(mutex_);
  ready_.wait(lock, [this] { return !queue_.empty() || error_; });
  if (queue_.empty()) std::rethrow_exception(error_);
  TrainingBatch batch = std::move(queue_.front());
  queue_.pop_front();
  space_.notify_all();
  return batch;
}

}  // namespace skinpose
