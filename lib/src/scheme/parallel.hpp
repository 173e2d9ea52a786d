// Loops over particles on a run's threads (thread_pool.hpp). With one thread
// they are plain loops. The hot loops' bodies are lambdas
// marked always_inline (GCC's attribute syntax: the standard one does not
// apply to a lambda's call operator), so that both loops inline them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "scheme/thread_choice.hpp"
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

// A run's threads: copies share one pool (thread_pool.hpp) and one choice.
// With `measured`, the run's steps go on all `count` threads or on one,
// whichever it measures faster (thread_choice.hpp; after_step() tells it a
// step's time); otherwise always on all. The loops' results are the same
// on one thread as on all.
class Threads {
 public:
  explicit Threads(int count, bool measured = false)
      : count_(count < 1 ? 1 : count), team_(count_ > 1 ? std::make_shared<Team>(count_, measured) : nullptr) {}
  int count() const noexcept { return count_; }

  // The wall time of a step just done, for the choice between one thread
  // and all.
  void after_step(double seconds) const noexcept {
    if (team_ && team_->choice) team_->choice->after_step(seconds);
  }
  // Steps the choice put on one thread.
  long steps_on_one() const noexcept {
    if (!team_) return 0;
    return team_->choice ? team_->choice->steps_on_one() : 0;
  }

  template <class Body>
  void parallel_for(std::size_t begin, std::size_t end, Body&& body) const {
    if (serial()) {
      for (std::size_t i = begin; i < end; ++i) body(i);
      return;
    }
    const Pieces pieces = cut(begin, end, Schedule::kStatic);
    struct Context {
      const Pieces& pieces;
      Body& body;
    } context{pieces, body};
    team_->pool.run(pieces.count, [](void* c, std::size_t piece) {
      auto& [cut_at, loop_body] = *static_cast<Context*>(c);
      for (std::size_t i = cut_at.first(piece); i < cut_at.first(piece + 1); ++i) loop_body(i);
    }, &context);
  }

  // body(i, acc) folds particle i into its piece's accumulator; `combine`
  // joins the pieces' in piece order. One thread folds the whole range into
  // one accumulator, so a loop whose result must not depend on the threads
  // (every loop of a run: a run may put any step on one thread) folds
  // exactly: a min or a max, never a floating-point sum. kDynamic: pieces
  // of kDynamicChunk, for loops whose iterations differ in cost.
  template <Schedule kSchedule = Schedule::kStatic, class T, class Body, class Combine>
  T parallel_reduce(std::size_t begin, std::size_t end, T init, Body&& body, Combine&& combine) const {
    if (serial()) {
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
    team_->pool.run(pieces.count, [](void* c, std::size_t piece) {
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
  struct Team {
    Team(int count, bool measured) : pool(count) {
      if (measured) choice.emplace();
    }
    ThreadPool pool;
    // none: always all threads. A line of its own: the workers spin on
    // the pool's, and the choice is written every step.
    alignas(64) std::optional<ThreadChoice> choice;
  };
  bool serial() const noexcept { return !team_ || (team_->choice && !team_->choice->all()); }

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
  std::shared_ptr<Team> team_;  // none for one thread
};

}  // namespace sphtube
