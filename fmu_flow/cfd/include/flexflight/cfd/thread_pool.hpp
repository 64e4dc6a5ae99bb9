#pragma once
// A small persistent pool of threads for shared-memory loops.
//
// The hand-off between loops polls briefly (busy, then yielding the core) before it sleeps: an
// iteration of the solver runs about ten parallel loops, and waking a sleeping thread through the
// kernel costs tens of microseconds on a virtual machine (a large share of a loop on a small
// mesh). The polling is bounded, so an idle pool (an FMU between steps) sleeps.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace ff::cfd {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  [[nodiscard]] int size() const { return threads_; }

  /// Runs task(t) on every thread t = 0..size()-1 and waits for all.
  void run(const std::function<void(int)>& task);

  /// Number of chunks parallel_for splits [0, n) into; depends on n only, not on the thread count.
  [[nodiscard]] static int chunks(int n) {
    return n <= 0 ? 0 : (n + chunk_size(n) - 1) / chunk_size(n);
  }

  /// Splits [0, n) into chunks(n) contiguous chunks; body(begin, end, chunk). Thread t first works
  /// through its own share of the chunks, front to back, so that every loop gives a cell to the
  /// same thread (its data stays in that core's cache between loops); a thread that is done takes
  /// the remaining chunks of the others from their back ends (a thread the machine slows down
  /// does less). The chunks do not depend on the thread count, so a reduction into one slot per
  /// chunk, summed in chunk order, gives the same bits on any number of threads.
  template <class Body>
  void parallel_for(int n, Body&& body) {
    const int size = chunk_size(n);
    const int count = chunks(n);
    if (threads_ == 1 || count == 1) {
      for (int k = 0; k < count; ++k) body(k * size, std::min(n, (k + 1) * size), k);
      return;
    }
    for (int t = 0; t < threads_; ++t)
      shares_[static_cast<std::size_t>(t)].reset(count * t / threads_, count * (t + 1) / threads_);
    run([&](int t) {
      const auto chunk = [&](int k) { body(k * size, std::min(n, (k + 1) * size), k); };
      for (int k; (k = shares_[static_cast<std::size_t>(t)].take_front()) >= 0;) chunk(k);
      for (int o = 1; o < threads_; ++o)
        for (int k; (k = shares_[static_cast<std::size_t>((t + o) % threads_)].take_back()) >= 0;)
          chunk(k);
    });
  }

 private:
  // About 64 chunks a loop (load balance), at least 512 items each (hand-off cost).
  static int chunk_size(int n) { return std::max(512, (n + 63) / 64); }
  void worker_loop(int index);

  // The chunks [front, back) of one thread's share still to do, in one word so that the owner
  // (front) and a helper (back) never take the same chunk.
  struct alignas(64) Share {
    std::atomic<std::uint64_t> range{0};
    void reset(int front, int back) { range.store(pack(front, back), std::memory_order_relaxed); }
    int take_front() { return take(true); }
    int take_back() { return take(false); }

   private:
    static std::uint64_t pack(int front, int back) {
      return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(front)) << 32) |
             static_cast<std::uint32_t>(back);
    }
    int take(bool from_front) {
      std::uint64_t v = range.load(std::memory_order_relaxed);
      for (;;) {
        const int front = static_cast<int>(v >> 32);
        const int back = static_cast<int>(v & 0xffffffffu);
        if (front >= back) return -1;
        const std::uint64_t next = from_front ? pack(front + 1, back) : pack(front, back - 1);
        if (range.compare_exchange_weak(v, next, std::memory_order_relaxed))
          return from_front ? front : back - 1;
      }
    }
  };

  int threads_;
  std::vector<Share> shares_;  // one per thread, refilled by every parallel_for
  std::vector<std::jthread> workers_;
  const std::function<void(int)>* task_ = nullptr;
  std::atomic<unsigned> generation_{0};  // bumped once per run(); workers start on a change
  std::atomic<int> pending_{0};          // workers still busy with the current task
  std::atomic<bool> stop_{false};
};

}  // namespace ff::cfd
