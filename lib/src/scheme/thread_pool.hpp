// The run's worker threads, and how a loop is shared among them.
//
// A loop is cut into pieces that the caller and the workers claim one at a
// time, so a worker the system has not scheduled yet simply claims none:
// the others finish the loop without it. (libgomp's barrier waits for
// every thread of the team: on two busy cores its spinning made a run on
// two threads 5 to 25 times slower than on one, in paired runs of Sod at
// n = 7200.) A worker the system deschedules in the middle of its piece
// still holds the loop up for its time slice: with one core busy, two
// threads take 1.16 of one thread's time, which is why a run measures
// which is faster (thread_choice.hpp). A thread waiting for work or for the last piece spins
// for kSpinTime, then sleeps in the kernel (std::atomic::wait, a futex), so
// an idle run holds no core.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

namespace sphtube {

class ThreadPool {
 public:
  // The caller and count - 1 workers.
  explicit ThreadPool(int count);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const noexcept { return static_cast<int>(workers_.size()) + 1; }
  // The most pieces one loop is cut into.
  static constexpr std::size_t kMostPieces = 0xffff;

  // Calls task(context, piece) once for each piece in [0, pieces) (at most
  // kMostPieces) on the caller and the workers, and returns when all have
  // returned. The task must not throw. One loop at a time: the caller is
  // the run's one thread.
  using Task = void (*)(void* context, std::size_t piece);
  void run(std::size_t pieces, Task task, void* context);

 private:
  void work();
  // Claims and runs pieces of loop `generation` until none is left.
  void take_pieces(std::uint32_t generation);

  // generation (32 bits) | pieces (16) | next piece (16): a piece is
  // claimed by one compare-and-swap, and only while its loop is current.
  std::atomic<std::uint64_t> loop_{0};
  std::atomic<std::uint32_t> done_{0};  // pieces of the current loop finished
  std::atomic<bool> stop_{false};
  Task task_ = nullptr;
  void* context_ = nullptr;
  std::uint32_t generation_ = 0;
  std::vector<std::thread> workers_;
};

}  // namespace sphtube
