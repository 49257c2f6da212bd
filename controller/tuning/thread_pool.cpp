#include "controller/tuning/thread_pool.hpp"

#include <algorithm>

namespace lgsim {

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads - 1);
  for (std::size_t k = 1; k < threads; ++k) workers_.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::parallelFor(std::size_t count, const std::function<void(std::size_t)>& body) {
  if (count == 0) return;
  if (workers_.empty()) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    count_ = count;
    next_index_.store(0);
    workers_finished_ = 0;
    error_ = nullptr;
    ++generation_;
  }
  work_ready_.notify_all();
  runAvailableTasks();
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    // Every worker must have seen this loop before the next one may start.
    work_done_.wait(lock, [this] { return workers_finished_ == workers_.size(); });
    body_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

void ThreadPool::workerLoop() {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    runAvailableTasks();
    {
      std::lock_guard lock(mutex_);
      ++workers_finished_;
    }
    work_done_.notify_one();
  }
}

void ThreadPool::runAvailableTasks() {
  for (;;) {
    const std::size_t i = next_index_.fetch_add(1);
    if (i >= count_) return;
    try {
      (*body_)(i);
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }
}

}  // namespace lgsim
