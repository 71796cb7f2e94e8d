#pragma once
// A fixed set of threads for parallel loops (the forward pass's matrix panels and attention
// heads, the models of an ensemble). Work is handed out one item at a time, so a core busy
// with something else simply takes fewer items, and a call waits only for the items that were
// taken, never for a thread that has not woken up yet: on a loaded machine the caller then
// does the work itself rather than stall at a barrier.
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
  struct Job {
    const Task* task = nullptr;
    std::size_t n = 0;
    std::uint32_t generation = 0;  // counts the calls of for_each
  };

  void work(std::size_t thread, Job job);
  void worker_loop(std::size_t thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  bool stop_ = false;
  Job job_;                    // the latest for_each's
  std::size_t completed_ = 0;  // of its items
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
  // generation << 32 | next item: taking an item and learning which call it belongs to is one
  // atomic step, so a thread that woke up late cannot take an item of a call it has not seen.
  std::atomic<std::uint64_t> next_{0};
};

}  // namespace saycan::lm
