#include "lm/thread_pool.hpp"

#include <algorithm>
#include <utility>

namespace saycan::lm {

ThreadPool::ThreadPool(std::size_t threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  workers_.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) workers_.emplace_back([this, t] { worker_loop(t); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::for_each(std::size_t n, const Task& task) {
  if (workers_.empty() || n <= 1) {
    for (std::size_t i = 0; i < n; ++i) task(i, 0);
    return;
  }
  Job job;
  {
    const std::lock_guard lock(mutex_);
    job = {&task, n, job_.generation + 1};
    job_ = job;
    completed_ = 0;
    error_ = nullptr;
    failed_.store(false);
    next_.store(std::uint64_t{job.generation} << 32);
  }
  wake_.notify_all();
  work(0, job);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return completed_ == job.n; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::work(std::size_t thread, Job job) {
  for (;;) {
    const std::uint64_t claim = next_.fetch_add(1);
    const auto generation = static_cast<std::uint32_t>(claim >> 32);
    const std::size_t item = claim & 0xffffffffu;
    if (generation != job.generation) {
      // A later call began since this thread looked. If the item is one of its items that call
      // is still the latest (it cannot finish before the item does); otherwise it is past the
      // end of a call that has already finished.
      const std::lock_guard lock(mutex_);
      if (job_.generation != generation) return;
      job = job_;
    }
    if (item >= job.n) return;
    if (!failed_.load()) {
      try {
        (*job.task)(item, thread);
      } catch (...) {
        const std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        failed_.store(true);
      }
    }
    const std::lock_guard lock(mutex_);
    if (++completed_ == job.n) done_.notify_all();
  }
}

void ThreadPool::worker_loop(std::size_t thread) {
  std::uint32_t seen = 0;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || job_.generation != seen; });
      if (stop_) return;
      job = job_;
      seen = job.generation;
    }
    work(thread, job);
  }
}

}  // namespace saycan::lm
