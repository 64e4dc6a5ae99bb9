#include <flexflight/cfd/thread_pool.hpp>

#include <algorithm>
#include <chrono>

namespace ff::cfd {

namespace {
// Wait for the value to become ready: a few microseconds of busy polling, then polling that
// yields the core (another runnable thread, say of a second process when the machine is
// oversubscribed, runs instead; a pure busy wait would keep the very thread it waits for off the
// core), then sleep on the value.
// Measured on the 2-core VM (cfd_bdf2, small meshes, many short loops): sleeping at once 9.2 s;
// 100 polls + 50 us of yielding 3.5 s alone and 6.9 s beside another 2-thread test (ctest -j2);
// 2000 busy polls (no yielding) 3.5 s alone but 12.3 s beside the other test.
constexpr int kBusyPolls = 100;  // a few microseconds of pause instructions
constexpr auto kYieldFor = std::chrono::microseconds(50);

template <class T, class Pred>
void spin_then_wait(const std::atomic<T>& value, Pred ready) {
  T seen = value.load(std::memory_order_acquire);
  for (int i = 0; i < kBusyPolls; ++i) {
    if (ready(seen)) return;
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
    seen = value.load(std::memory_order_acquire);
  }
  const auto until = std::chrono::steady_clock::now() + kYieldFor;
  while (!ready(seen) && std::chrono::steady_clock::now() < until) {
    std::this_thread::yield();
    seen = value.load(std::memory_order_acquire);
  }
  while (!ready(seen)) {
    value.wait(seen, std::memory_order_acquire);
    seen = value.load(std::memory_order_acquire);
  }
}
}  // namespace

ThreadPool::ThreadPool(int threads)
    : threads_(std::max(1, threads)), shares_(static_cast<std::size_t>(threads_)) {
  for (int t = 1; t < threads_; ++t) workers_.emplace_back([this, t] { worker_loop(t); });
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
  spin_then_wait(pending_, [](int p) { return p == 0; });
  task_ = nullptr;
}

void ThreadPool::worker_loop(int index) {
  unsigned seen = 0;
  for (;;) {
    spin_then_wait(generation_, [&](unsigned g) { return g != seen; });
    seen = generation_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    (*task_)(index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

}  // namespace ff::cfd
