// Loops over particles on a run's threads (thread_pool.hpp). With one thread
// they are plain loops. The hot loops' bodies are lambdas
// marked always_inline (GCC's attribute syntax: the standard one does not
// apply to a lambda's call operator), so that both loops inline them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "scheme/thread_pool.hpp"

namespace sphtube {

// Particles per piece of a dynamically scheduled loop: large enough that
// taking a piece costs little beside it, small enough to balance two threads.
inline constexpr std::size_t kDynamicChunk = 256;
// Pieces per thread of a loop whose iterations cost alike. One: each piece
// claimed costs the threads about 0.17 us of cache-line traffic (an empty
// loop on two threads takes 1.1 us in two pieces, 2.2 us in eight), and
// more pieces gained nothing where a core was busy. Measured on Sod,
// n = 7200, two threads against four pieces a thread (2026-12-23):
// wall 0.79x on two free cores in a slow spell, 0.94x with one core kept
// busy; a thread the system deschedules mid-piece holds the loop for its
// time slice whatever the piece's size.
inline constexpr std::size_t kPiecesPerThread = 1;

enum class Schedule { kStatic, kDynamic };

// A run's threads: copies share one pool (thread_pool.hpp).
class Threads {
 public:
  explicit Threads(int count)
      : count_(count < 1 ? 1 : count), pool_(count_ > 1 ? std::make_shared<ThreadPool>(count_) : nullptr) {}
  int count() const noexcept { return count_; }

  template <class Body>
  void parallel_for(std::size_t begin, std::size_t end, Body&& body) const {
    if (count_ == 1) {
      for (std::size_t i = begin; i < end; ++i) body(i);
      return;
    }
    const Pieces pieces = cut(begin, end, Schedule::kStatic);
    struct Context {
      const Pieces& pieces;
      Body& body;
    } context{pieces, body};
    pool_->run(pieces.count, [](void* c, std::size_t piece) {
      auto& [cut_at, loop_body] = *static_cast<Context*>(c);
      for (std::size_t i = cut_at.first(piece); i < cut_at.first(piece + 1); ++i) loop_body(i);
    }, &context);
  }

  // body(i, acc) folds particle i into its piece's accumulator; `combine`
  // joins the pieces' in piece order, so the result does not depend on the
  // threads. kDynamic: pieces of kDynamicChunk, for loops whose iterations
  // differ in cost.
  template <Schedule kSchedule = Schedule::kStatic, class T, class Body, class Combine>
  T parallel_reduce(std::size_t begin, std::size_t end, T init, Body&& body, Combine&& combine) const {
    if (count_ == 1) {
      T acc = init;
      for (std::size_t i = begin; i < end; ++i) body(i, acc);
      return acc;
    }
    const Pieces pieces = cut(begin, end, kSchedule);
    std::vector<T> partial(pieces.count, init);
    struct Context {
      const Pieces& pieces;
      Body& body;
      std::vector<T>& partial;
    } context{pieces, body, partial};
    pool_->run(pieces.count, [](void* c, std::size_t piece) {
      auto& [cut_at, loop_body, sums] = *static_cast<Context*>(c);
      T acc = sums[piece];
      for (std::size_t i = cut_at.first(piece); i < cut_at.first(piece + 1); ++i) loop_body(i, acc);
      sums[piece] = acc;
    }, &context);
    T result = init;
    for (const T& p : partial) result = combine(result, p);
    return result;
  }

 private:
  // [begin, end) cut into `count` pieces, piece k from first(k).
  struct Pieces {
    std::size_t begin, size, count;
    std::size_t first(std::size_t k) const noexcept { return begin + size * k / count; }
  };
  Pieces cut(std::size_t begin, std::size_t end, Schedule schedule) const noexcept {
    const std::size_t size = end > begin ? end - begin : 0;
    const std::size_t wanted = schedule == Schedule::kDynamic
                                   ? (size + kDynamicChunk - 1) / kDynamicChunk
                                   : kPiecesPerThread * static_cast<std::size_t>(count_);
    return {begin, size, std::min({wanted, size, ThreadPool::kMostPieces})};
  }

  int count_;
  std::shared_ptr<ThreadPool> pool_;  // none for one thread
};

}  // namespace sphtube
