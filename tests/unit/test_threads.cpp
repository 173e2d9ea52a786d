// The run's thread pool (lib/src/scheme/thread_pool.hpp) and the loops on
// it (parallel.hpp): every iteration once, reductions joined in piece
// order, and loops that finish when a thread is slow to come.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstddef>
#include <numeric>
#include <thread>
#include <vector>

#include "scheme/parallel.hpp"

using namespace sphtube;

TEST_CASE("thread pool loops run every iteration once", "[unit][threads]") {
  for (const int count : {1, 2, 3, 5}) {
    const Threads threads(count);
    // Many short loops back to back: the generations of the pool's loops
    // must never let a piece of one run in another.
    for (const std::size_t n : {0u, 1u, 2u, 7u, 64u, 1000u, 100003u}) {
      std::vector<int> seen(n, 0);
      for (int loop = 0; loop < 50; ++loop) threads.parallel_for(0, n, [&](std::size_t i) { ++seen[i]; });
      INFO(count << " threads, n = " << n);
      CHECK(std::count(seen.begin(), seen.end(), 50) == static_cast<long>(n));
      // Dynamic and static reductions: a sum of integers is exact, so any
      // lost or repeated iteration shows.
      const long sum = threads.parallel_reduce<Schedule::kDynamic>(
          std::size_t{3}, n + 3, 0L, [](std::size_t i, long& acc) { acc += static_cast<long>(i); },
          [](long a, long b) { return a + b; });
      const long expected = static_cast<long>((n + 3) * (n + 2) / 2 - 3);
      CHECK(sum == expected);
      const long max = threads.parallel_reduce(
          std::size_t{0}, n, -1L, [](std::size_t i, long& acc) { acc = std::max(acc, static_cast<long>(i)); },
          [](long a, long b) { return std::max(a, b); });
      CHECK(max == static_cast<long>(n) - 1);
    }
  }
}

TEST_CASE("thread pool reductions join in piece order whatever the thread count", "[unit][threads]") {
  // Floating-point sums depend on their order: the same pieces joined in
  // the same order give the same bits for every thread count.
  const std::size_t n = 5000;
  auto term = [](std::size_t i) { return 1.0 / (1.0 + static_cast<double>(i) * 0.37); };
  auto sum_with = [&](int count) {
    return Threads(count).parallel_reduce<Schedule::kDynamic>(
        std::size_t{0}, n, 0.0, [&](std::size_t i, double& acc) { acc += term(i); },
        [](double a, double b) { return a + b; });
  };
  CHECK(sum_with(2) == sum_with(3));
  CHECK(sum_with(3) == sum_with(4));
}

TEST_CASE("a thread pool loop finishes without a thread that is busy", "[unit][threads]") {
  // One piece holds its thread for 100 ms; the other pieces do not wait
  // for it, and the loop returns when it is done.
  const Threads threads(2);
  std::atomic<int> pieces_done{0};
  const auto start = std::chrono::steady_clock::now();
  threads.parallel_for(0, 8, [&](std::size_t i) {
    if (i == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ++pieces_done;
  });
  CHECK(pieces_done == 8);
  CHECK(std::chrono::steady_clock::now() - start >= std::chrono::milliseconds(100));
}
