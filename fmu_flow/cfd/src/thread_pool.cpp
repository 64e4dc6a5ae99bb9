#include "ff/cfd/thread_pool.hpp"

#include <algorithm>
#include <chrono>

namespace ff::cfd {

namespace {
// Spin up to about this long for the value to change before sleeping on it.
constexpr auto kSpin = std::chrono::microseconds(100);

template <class T, class Pred>
void spinThenWait(const std::atomic<T>& value, Pred ready) {
  T seen = value.load(std::memory_order_acquire);
  if (ready(seen)) return;
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 0;; ++k) {
    for (int i = 0; i < 64; ++i) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
      seen = value.load(std::memory_order_acquire);
      if (ready(seen)) return;
    }
    if ((k & 7) == 7 && std::chrono::steady_clock::now() > until) break;
  }
  for (;;) {
    value.wait(seen, std::memory_order_acquire);
    seen = value.load(std::memory_order_acquire);
    if (ready(seen)) return;
  }
}
}  // namespace

ThreadPool::ThreadPool(int threads)
    : threads_(std::max(1, threads)), shares_(static_cast<std::size_t>(threads_)) {
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { workerLoop(t); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_release);
  generation_.fetch_add(1, std::memory_order_acq_rel);
  generation_.notify_all();
  workers_.clear();  // joins
}

void ThreadPool::run(const std::function<void(int)>& task) {
  if (threads_ == 1) {
    task(0);
    return;
  }
  task_ = &task;
  pending_.store(threads_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);  // publishes task_ and pending_
  generation_.notify_all();
  task(0);
  spinThenWait(pending_, [](int p) { return p == 0; });
  task_ = nullptr;
}

void ThreadPool::workerLoop(int index) {
  unsigned seen = 0;
  for (;;) {
    spinThenWait(generation_, [&](unsigned g) { return g != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    (*task_)(index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace ff::cfd
