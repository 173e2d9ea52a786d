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

// The choice between one thread and all (thread_choice.hpp), fed the step
// times of a model machine: `one` and `all` seconds a step.
namespace {
struct ChoiceRun {
  long steps = 0, on_all = 0;
  double seconds = 0.0;
};
ChoiceRun feed(ThreadChoice& choice, double seconds, double one, double all) {
  ChoiceRun r;
  while (r.seconds < seconds) {
    const bool on_all = choice.all();
    const double t = on_all ? all : one;
    choice.after_step(t);
    r.seconds += t;
    ++r.steps;
    r.on_all += on_all ? 1 : 0;
  }
  return r;
}
}  // namespace

TEST_CASE("the choice of threads takes the faster of one and all, and tries again", "[unit][threads]") {
  constexpr double kStep = 1e-4;  // a step of Sod at n = 7200 on one thread
  SECTION("two free cores: all threads, one only in the trials") {
    ThreadChoice choice;
    const ChoiceRun r = feed(choice, 10.0, kStep, kStep / 1.8);
    // A trial is four turns of 20 ms (kTurnSeconds), two of them on one
    // thread (400 steps), the holds after them 16, 32 and 64 trials long
    // (1.3, 2.6 and 5.1 s): four trials in 10 s, 0.9% of the steps on one.
    CHECK(choice.all());
    const double share_on_one = static_cast<double>(choice.steps_on_one()) / static_cast<double>(r.steps);
    CHECK(share_on_one > 0.0);
    CHECK(share_on_one < 0.01);
    CHECK(r.steps - r.on_all == choice.steps_on_one());
  }
  SECTION("a busy core: one thread after the first trial") {
    ThreadChoice choice;
    const ChoiceRun r = feed(choice, 10.0, kStep, kStep / 0.88);
    CHECK_FALSE(choice.all());
    CHECK(static_cast<double>(r.on_all) / static_cast<double>(r.steps) < 0.02);
  }
  SECTION("a tie, or all threads barely faster, goes to one") {
    ThreadChoice choice;
    feed(choice, 1.0, kStep, kStep / 1.03);
    CHECK_FALSE(choice.all());
  }
  SECTION("a step of a large run: holds of 16 to 64 trials") {
    ThreadChoice choice;
    constexpr double kLarge = 0.05;  // N = 1e6: two steps a turn
    const ChoiceRun r = feed(choice, 200.0, kLarge, kLarge / 1.8);
    CHECK(choice.all());
    // A trial is 0.31 s (four turns of two steps), four of its eight steps
    // on one thread; the holds 5, 10 and then 20 s: twelve trials in 200 s,
    // 48 of the 7162 steps on one (0.67%).
    const long on_one = choice.steps_on_one();
    CHECK(static_cast<double>(on_one) / static_cast<double>(r.steps) < 0.008);
    CHECK(on_one == 4 * 12);
  }
  SECTION("a load that comes: a trial at once, then one thread; when it goes, all again") {
    ThreadChoice choice;
    feed(choice, 2.0, kStep, kStep / 1.8);
    REQUIRE(choice.all());
    // Another program takes a core: the steps on all threads take twice as
    // long, 1.11 of one thread's (more than 1.5 of what the trial measured
    // on all, less than 1.5 of one). After one turn (20 ms) a trial starts,
    // and chooses one thread.
    feed(choice, 0.2, kStep, 2.0 * kStep / 1.8);
    CHECK_FALSE(choice.all());
    // The load goes: the next trial (after 16 trials' time, 1.3 s) finds
    // all threads faster again.
    feed(choice, 2.0, kStep, kStep / 1.8);
    CHECK(choice.all());
  }
}

TEST_CASE("loops on a measured choice of threads run every iteration once", "[unit][threads]") {
  // Whichever the choice says, one thread or all, a loop and a reduction
  // cover their range once.
  const Threads threads(2, true);
  std::vector<int> seen(1000, 0);
  for (int step = 0; step < 200; ++step) {
    threads.parallel_for(0, seen.size(), [&](std::size_t i) { ++seen[i]; });
    const long sum = threads.parallel_reduce(
        std::size_t{0}, seen.size(), 0L, [&](std::size_t i, long& acc) { acc += seen[i]; },
        [](long a, long b) { return a + b; });
    CHECK(sum == 1000L * (step + 1));
    // Steps of 1 ms on all threads and, alternately, of more: both kinds of turn.
    threads.after_step(step % 50 < 25 ? 1e-3 : 3e-3);
  }
  CHECK(std::count(seen.begin(), seen.end(), 200) == 1000);
  // Some steps on one thread, some on all.
  CHECK(threads.steps_on_one() > 0);
  CHECK(threads.steps_on_one() < 200);
}
