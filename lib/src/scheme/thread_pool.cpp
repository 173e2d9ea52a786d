#include "scheme/thread_pool.hpp"

#include <chrono>

namespace sphtube {
namespace {

// How long a waiting thread spins before it sleeps: a few times the gap
// between two loops of a step, short beside a scheduler's time slice.
constexpr auto kSpinTime = std::chrono::microseconds(50);

constexpr std::uint64_t pack(std::uint32_t generation, std::uint64_t pieces, std::uint64_t next) noexcept {
  return (static_cast<std::uint64_t>(generation) << 32) | (pieces << 16) | next;
}
constexpr std::uint32_t generation_of(std::uint64_t loop) noexcept { return static_cast<std::uint32_t>(loop >> 32); }
constexpr std::uint64_t pieces_of(std::uint64_t loop) noexcept { return (loop >> 16) & 0xffff; }
constexpr std::uint64_t next_of(std::uint64_t loop) noexcept { return loop & 0xffff; }

inline void relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Waits until `value` no longer holds `old`: spins for kSpinTime, then
// sleeps in the kernel.
template <class T>
void await_change(const std::atomic<T>& value, T old) noexcept {
  const auto until = std::chrono::steady_clock::now() + kSpinTime;
  for (;;) {
    for (int k = 0; k < 64; ++k) {
      if (value.load(std::memory_order_acquire) != old) return;
      relax();
    }
    if (std::chrono::steady_clock::now() > until) break;
  }
  value.wait(old, std::memory_order_acquire);
}

}  // namespace

ThreadPool::ThreadPool(int count) {
  for (int k = 1; k < count; ++k) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  stop_.store(true, std::memory_order_release);
  // A new generation wakes every worker, which then sees stop_.
  loop_.store(pack(generation_ + 1, 0, 0), std::memory_order_release);
  loop_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ThreadPool::run(std::size_t pieces, Task task, void* context) {
  if (pieces == 0) return;
  task_ = task;
  context_ = context;
  done_.store(0, std::memory_order_relaxed);
  ++generation_;
  // Release: a worker that claims a piece sees task_, context_ and done_.
  loop_.store(pack(generation_, pieces, 0), std::memory_order_release);
  loop_.notify_all();
  take_pieces(generation_);
  // The pieces that workers took and have not finished.
  for (std::uint32_t done = done_.load(std::memory_order_acquire); done != pieces;
       done = done_.load(std::memory_order_acquire))
    await_change(done_, done);
}

void ThreadPool::take_pieces(std::uint32_t generation) {
  std::uint64_t loop = loop_.load(std::memory_order_acquire);
  while (generation_of(loop) == generation && next_of(loop) < pieces_of(loop)) {
    if (!loop_.compare_exchange_weak(loop, loop + 1, std::memory_order_acq_rel, std::memory_order_acquire)) continue;
    // The loop stays current until this piece is counted done, so task_
    // and context_ are still its own.
    task_(context_, next_of(loop));
    if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == pieces_of(loop)) done_.notify_one();
    loop = loop_.load(std::memory_order_acquire);
  }
}

void ThreadPool::work() {
  std::uint32_t seen = 0;
  for (;;) {
    const std::uint64_t loop = loop_.load(std::memory_order_acquire);
    if (stop_.load(std::memory_order_acquire)) return;
    if (generation_of(loop) == seen) {
      await_change(loop_, loop);
      continue;
    }
    seen = generation_of(loop);
    take_pieces(seen);
  }
}

}  // namespace sphtube
