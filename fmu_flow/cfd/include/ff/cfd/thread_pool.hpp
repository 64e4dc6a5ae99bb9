#pragma once
// A small persistent pool of threads for shared-memory loops.
//
// The hand-off between loops spins briefly before it sleeps: an iteration of the solver runs about
// ten parallel loops, and waking a sleeping thread through the kernel costs tens of microseconds
// on a virtual machine (a large share of a loop on a small mesh). The spin is bounded, so an idle
// pool (an FMU between steps) sleeps.
#include <algorithm>
#include <atomic>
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

  /// Number of chunks parallelFor splits [0, n) into; depends on n only, not on the thread count.
  [[nodiscard]] static int chunks(int n) { return n <= 0 ? 0 : (n + chunkSize(n) - 1) / chunkSize(n); }

  /// Splits [0, n) into chunks(n) contiguous chunks that the threads take in turn (first come,
  /// first served, so a thread the machine slows down does less of the loop); body(begin, end,
  /// chunk). The chunks do not depend on the thread count, so a reduction into one slot per chunk,
  /// summed in chunk order, gives the same bits on any number of threads.
  template <class Body>
  void parallelFor(int n, Body&& body) {
    const int size = chunkSize(n);
    const int count = chunks(n);
    if (threads_ == 1 || count == 1) {
      for (int k = 0; k < count; ++k) body(k * size, std::min(n, (k + 1) * size), k);
      return;
    }
    std::atomic<int> next{0};
    run([&](int) {
      for (int k = next.fetch_add(1, std::memory_order_relaxed); k < count;
           k = next.fetch_add(1, std::memory_order_relaxed))
        body(k * size, std::min(n, (k + 1) * size), k);
    });
  }

 private:
  // About 64 chunks a loop (load balance), at least 512 items each (hand-off cost).
  static int chunkSize(int n) { return std::max(512, (n + 63) / 64); }
  void workerLoop(int index);

  int threads_;
  std::vector<std::jthread> workers_;
  const std::function<void(int)>* task_ = nullptr;
  std::atomic<unsigned> generation_{0};  // bumped once per run(); workers start on a change
  std::atomic<int> pending_{0};          // workers still busy with the current task
  std::atomic<bool> stop_{false};
};

}  // namespace ff::cfd
