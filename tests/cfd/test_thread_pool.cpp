// ThreadPool: parallel_for covers every index once, its chunks do not depend on the thread count
// (so per-chunk reductions are bit-identical on any number of threads), and the spin-then-sleep
// hand-off survives many short loops, idle spells and several pools in one process.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#include <flexflight/cfd/thread_pool.hpp>

using ff::cfd::ThreadPool;

namespace {
const int kSizes[] = {0, 1, 255, 256, 511, 512, 513, 4096, 32767, 100003};

// Sum of 1/(i+1) over [0, n), one partial per chunk, partials added in chunk order.
double chunked_harmonic_sum(ThreadPool& pool, int n) {
  std::vector<double> partial(static_cast<std::size_t>(ThreadPool::chunks(n)), 0.0);
  pool.parallel_for(n, [&](int b, int e, int chunk) {
    double s = 0.0;
    for (int i = b; i < e; ++i) s += 1.0 / (i + 1.0);
    partial[static_cast<std::size_t>(chunk)] = s;
  });
  double sum = 0.0;
  for (double p : partial) sum += p;
  return sum;
}
}  // namespace

TEST(CfdThreadPool, ParallelForVisitsEveryIndexOnce) {
  for (int threads : {1, 2, 3, 4}) {
    ThreadPool pool(threads);
    for (int n : kSizes) {
      std::vector<int> visits(static_cast<std::size_t>(n), 0);
      pool.parallel_for(n, [&](int b, int e, int) {
        for (int i = b; i < e; ++i) ++visits[static_cast<std::size_t>(i)];
      });
      for (int i = 0; i < n; ++i)
        ASSERT_EQ(visits[static_cast<std::size_t>(i)], 1) << "n " << n << " threads " << threads;
    }
  }
}

TEST(CfdThreadPool, ChunksAndReductionsDoNotDependOnTheThreadCount) {
  for (int n : kSizes) {
    std::vector<std::pair<int, int>> reference;
    double reference_sum = 0.0;
    for (int threads : {1, 2, 3, 4}) {
      ThreadPool pool(threads);
      std::vector<std::pair<int, int>> ranges(static_cast<std::size_t>(ThreadPool::chunks(n)));
      pool.parallel_for(n, [&](int b, int e, int chunk) {
        ranges[static_cast<std::size_t>(chunk)] = {b, e};
      });
      const double sum = chunked_harmonic_sum(pool, n);
      if (threads == 1) {
        reference = ranges;
        reference_sum = sum;
        // Independent check of the sum: log(n) + Euler-Mascheroni + 1/(2n) - 1/(12 n^2).
        if (n >= 4096) {
          EXPECT_NEAR(sum, std::log(n) + 0.5772156649015329 + 0.5 / n - 1.0 / (12.0 * n * n),
                      1e-12);
        }
        continue;
      }
      EXPECT_EQ(ranges, reference) << "n " << n << " threads " << threads;
      EXPECT_EQ(sum, reference_sum) << "n " << n << " threads " << threads;  // same bits
    }
  }
}

TEST(CfdThreadPool, ManyShortLoopsAndIdleSpells) {
  ThreadPool pool(2);
  long long total = 0;
  for (int k = 0; k < 20000; ++k) {
    std::vector<int> hits(2, 0);
    pool.run([&](int t) { ++hits[static_cast<std::size_t>(t)]; });
    total += hits[0] + hits[1];
    if (k % 5000 == 0)  // longer than the spin: the workers go to sleep and must be woken
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(total, 40000);
}

TEST(CfdThreadPool, SeveralPoolsInOneProcess) {
  // As several Flow FMU instances, each with its own pool, stepped from different threads.
  const int n = 50000;
  const double expected = [&] {
    ThreadPool one(1);
    return chunked_harmonic_sum(one, n);
  }();
  std::vector<double> got(3, 0.0);
  {
    std::vector<std::jthread> users;
    for (int u = 0; u < 3; ++u)
      users.emplace_back([&, u] {
        ThreadPool pool(2);
        for (int k = 0; k < 300; ++k)
          got[static_cast<std::size_t>(u)] = chunked_harmonic_sum(pool, n);
      });
  }
  for (double g : got) EXPECT_EQ(g, expected);
}

TEST(CfdThreadPool, AThreadThatIsDoneTakesOverTheOthersChunks) {
  // The first thread's share is slow (2 ms a chunk); the other thread, done with its own share,
  // must take chunks of it from the back, and still every index runs exactly once.
  ThreadPool pool(2);
  const int n = 64 * 1024;
  const int chunks = ThreadPool::chunks(n);
  std::vector<std::thread::id> done_by(static_cast<std::size_t>(chunks));
  std::vector<int> visits(static_cast<std::size_t>(n), 0);
  pool.parallel_for(n, [&](int b, int e, int chunk) {
    if (chunk < chunks / 2) std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (int i = b; i < e; ++i) ++visits[static_cast<std::size_t>(i)];
    done_by[static_cast<std::size_t>(chunk)] = std::this_thread::get_id();
  });
  for (int i = 0; i < n; ++i) ASSERT_EQ(visits[static_cast<std::size_t>(i)], 1) << i;
  int taken_over = 0;
  for (int k = 1; k < chunks / 2; ++k)
    taken_over += done_by[static_cast<std::size_t>(k)] != done_by[0];
  EXPECT_GT(taken_over, 0) << "no chunk of the slow share was taken over";
  EXPECT_EQ(done_by[static_cast<std::size_t>(chunks / 2 - 1)] != done_by[0], true)
      << "the slow share's last chunk should go to the helper first";
}
