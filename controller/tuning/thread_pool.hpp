// A small fixed pool of std::threads that runs the iterations of a loop in parallel.
// Used by the particle swarm optimiser to evaluate the particles of one iteration concurrently
// (spec 7: a run is reproducible from its seed whatever the number of threads, so the pool only
// evaluates; every random draw and every reduction stays on the calling thread).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lgsim {

class ThreadPool {
 public:
  /// `threads` counts the calling thread, which works too: the pool starts threads - 1 workers.
  /// 0 means std::thread::hardware_concurrency() (at least 1). 1 runs everything on the caller.
  explicit ThreadPool(std::size_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Number of threads that run a loop, the caller included.
  [[nodiscard]] std::size_t threadCount() const { return workers_.size() + 1; }

  /// Calls body(i) once for each i in [0, count), in any order and on any of the threads, and returns
  /// when every call has returned. If calls throw, the others still run and one of the exceptions is
  /// rethrown here. Not reentrant: call it from one thread at a time, and not from inside body.
  void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body);

 private:
  void workerLoop();
  void runAvailableTasks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  // The current loop; written under mutex_ before generation_ changes, read by the workers after.
  const std::function<void(std::size_t)>* body_ = nullptr;
  std::size_t count_ = 0;
  std::atomic<std::size_t> next_index_{0};
  std::uint64_t generation_ = 0;      // incremented for each loop
  std::size_t workers_finished_ = 0;  // workers done with the current loop
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace lgsim
