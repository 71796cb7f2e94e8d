#pragma once
// A fixed set of threads for the forward pass's parallel loops (matrix panels, attention
// heads). Work is handed out one item at a time, so a core busy with something else simply
// takes fewer items.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace saycan::lm {

class ThreadPool {
 public:
  using Task = std::function<void(std::size_t item, std::size_t thread)>;

  // `threads` counts the calling thread; 0 means one per hardware thread.
  explicit ThreadPool(std::size_t threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  std::size_t size() const { return workers_.size() + 1; }

  // Calls task(item, thread) for every item in [0, n), thread in [0, size()) (the caller is
  // thread 0), and returns when all are done. The first exception a task throws is rethrown
  // here, after the running tasks have finished; items not yet started are skipped.
  void for_each(std::size_t n, const Task& task);

 private:
  void work(std::size_t thread);
  void worker_loop(std::size_t thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::uint64_t generation_ = 0;
  std::size_t busy_ = 0;
  bool stop_ = false;
  const Task* task_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<std::size_t> next_{0};
  std::exception_ptr error_;
};

}  // namespace saycan::lm
