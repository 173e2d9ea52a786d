// The force pass: every pair once, on the run's threads, generic over the
// scheme's terms (terms/term.hpp). It knows no physics: the terms' inputs,
// sums and hooks are held in tuples, one column per term, so a new term
// adds no field here.
//
// Each thread takes one chunk of the extended particles and finds its pairs
// (a pair belongs to the particle whose scan finds it, so none is done
// twice). What a pair gives a particle outside the chunk goes to the chunk's
// halo and is added in afterwards, chunk by chunk, so threads never write the
// same particle and the sums' order depends on n alone, not on the threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "scheme/parallel.hpp"
#include "sphtube/neighbours.hpp"
#include "sphtube/terms/term.hpp"

namespace sphtube {

// dv/dt and du/dt of one particle, the sum every scheme has.
struct RateSum {
  double dv_dt = 0.0, du_dt = 0.0;
  void merge(const RateSum& o) noexcept {
    dv_dt += o.dv_dt;
    du_dt += o.du_dt;
  }
};

// The pass as the scheme sees it: called a few times per step, so one
// virtual call each (none per pair) lets the scheme's class be one per
// kernel and smoothing while the pass is one per list of terms.
class ForcePass {
 public:
  virtual ~ForcePass() = default;
  virtual void init(ParticleState& s) = 0;
  // Each term's inputs and started sums, for every extended particle.
  virtual void prepare(const ParticleState& s, const Fluid& f) = 0;
  // The pairs; then, per real particle, dv_dt and du_dt into ctx.rates
  // (0 for particles that do not move), the terms' end hooks and their
  // time-step conditions. Returns the step the conditions allow.
  virtual double run(TermContext& ctx) = 0;
  // dv/dt of extended particle k, for the reaction of walls and frozen ends.
  virtual double dv_dt(std::size_t k) const = 0;
  virtual void for_each_array(const std::function<void(std::vector<double>&)>& fn) = 0;
  // What the last pass left for the viscosity switches.
  virtual PassOutputs outputs() const = 0;
  // Whether the force reads the smoothed pressure (TermBase::kSmoothedPressure).
  virtual bool smoothed_pressure() const = 0;
};

// One per-particle column of a term's type; an empty type takes no memory.
template <class T, bool = std::is_empty_v<T>>
struct Column {
  std::vector<T> data;
  void resize(std::size_t n) { resize_extended(data, n); }
  T& operator[](std::size_t k) noexcept { return data[k]; }
  const T& operator[](std::size_t k) const noexcept { return data[k]; }
};
template <class T>
struct Column<T, true> {
  [[no_unique_address]] T value;
  void resize(std::size_t) noexcept {}
  T& operator[](std::size_t) noexcept { return value; }
  const T& operator[](std::size_t) const noexcept { return value; }
};

// Particles per chunk of the pair pass: a chunk's halo (the few particles
// beyond its ends that its pairs reach) is small beside it, and from about
// a thousand particles up two threads get a chunk each.
inline constexpr std::size_t kPairChunk = 512;

template <class Kernel, class... Terms>
class ForcePassOf final : public ForcePass {
  using Index = std::index_sequence_for<Terms...>;
  using Sums = std::tuple<typename Terms::Sum...>;
  using Limits = std::tuple<typename Terms::Limit...>;

  // What one chunk's pairs give the few particles just outside it.
  struct Halo {
    struct Entry {
      RateSum rates;
      Sums sums;
    };
    std::size_t lo = 0, hi = 0;
    std::vector<Entry> left, right;  // left[d]: particle lo - 1 - d; right[d]: hi + d
  };

 public:
  ForcePassOf(Threads threads, Terms... terms) : threads_(threads), terms_(std::move(terms)...) {}

  void init(ParticleState& s) override {
    std::apply([&](auto&... term) { (term.init(s), ...); }, terms_);
  }

  void prepare(const ParticleState& s, const Fluid& f) override { prepare(s, f, Index{}); }

  double run(TermContext& ctx) override {
    pairs(ctx.f);
    return finish(ctx, Index{});
  }

  double dv_dt(std::size_t k) const override { return rates_[k].dv_dt; }

  void for_each_array(const std::function<void(std::vector<double>&)>& fn) override {
    std::apply([&](auto&... term) { (term.for_each_array(fn), ...); }, terms_);
  }
  PassOutputs outputs() const override {
    PassOutputs out;
    std::apply([&](const auto&... term) { (term.outputs(out), ...); }, terms_);
    return out;
  }
  bool smoothed_pressure() const override { return (Terms::kSmoothedPressure || ...); }

 private:
  template <std::size_t... I>
  void prepare(const ParticleState& s, const Fluid& f, std::index_sequence<I...>) {
    const std::size_t n = f.size();
    resize_extended(rates_, n);  // not assign(n, ...), which reallocates whenever n grows
    std::fill(rates_.begin(), rates_.end(), RateSum{});
    (std::get<I>(inputs_).resize(n), ...);
    (std::get<I>(sums_).resize(n), ...);
    threads_.parallel_for(0, n, [&](std::size_t k) __attribute__((always_inline)) {
      const std::size_t i = f.layer.source(k);
      ((std::get<I>(inputs_)[k] = input_of(std::get<I>(terms_), s, i, f, k)), ...);
      ((std::get<I>(sums_)[k] = start_of(std::get<I>(terms_), f, k)), ...);
    });
  }

  // The pairs, chunk by chunk. The chunks are fixed by n, not by the
  // threads, and the halos are drained in chunk order, so that every sum
  // adds its shares in one order and 1, 2 or N threads give the same bits.
  void pairs(const Fluid& f) {
    const std::size_t n = f.size();
    const std::size_t chunks = std::max<std::size_t>(1, (n + kPairChunk / 2) / kPairChunk);
    halos_.resize(chunks);
    for (std::size_t c = 0; c < chunks; ++c) {
      halos_[c].lo = n * c / chunks;
      halos_[c].hi = n * (c + 1) / chunks;
    }
    threads_.parallel_for(0, chunks, [&](std::size_t c) { scan(f, halos_[c]); });
    // The terms each chunk gave particles outside it, in chunk order.
    for (Halo& halo : halos_) drain(halo, Index{});
  }

  // The pairs that the particles of one chunk find. (flatten: the terms,
  // the kernel and the deposits inlined into one loop, as if written by hand.)
  [[gnu::flatten]] void scan(const Fluid& f, Halo& halo) {
    for_each_pair(std::span<const double>(f.layer.x), std::span<const double>(f.h), f.support, halo.lo, halo.hi,
                  [&](std::size_t i, std::size_t j) { interact(f, halo, i, j, Index{}); });
  }

  template <std::size_t... I>
  [[gnu::always_inline]] void interact(const Fluid& f, Halo& halo, std::size_t i, std::size_t j,
                                       std::index_sequence<I...>) {
    const Pair pr = make_pair<Kernel>(f, i, j);
    PairForce force;
    Sums sum_i, sum_j;
    (std::get<I>(terms_).pair(pr, std::get<I>(inputs_)[i], std::get<I>(inputs_)[j], force, std::get<I>(sum_i),
                              std::get<I>(sum_j)),
     ...);
    const double m_i = f.m[i], m_j = f.m[j];
    deposit(halo, i, RateSum{-(m_j * force.force), m_j * force.heat_i}, sum_i, Index{});
    deposit(halo, j, RateSum{m_i * force.force, m_i * force.heat_j}, sum_j, Index{});
  }

  // Adds one pair's share to particle k: straight into the columns when k
  // is in the chunk at work, else into the chunk's halo.
  template <std::size_t... I>
  [[gnu::always_inline]] void deposit(Halo& halo, std::size_t k, const RateSum& rates, const Sums& sums,
                                      std::index_sequence<I...>) {
    if (k >= halo.lo && k < halo.hi) [[likely]] {
      rates_[k].merge(rates);
      (std::get<I>(sums_)[k].merge(std::get<I>(sums)), ...);
      return;
    }
    add_to_halo(halo, k, rates, sums, Index{});
  }

  template <std::size_t... I>
  [[gnu::noinline]] void add_to_halo(Halo& halo, std::size_t k, const RateSum& rates, const Sums& sums,
                                     std::index_sequence<I...>) {
    std::vector<typename Halo::Entry>& side = k < halo.lo ? halo.left : halo.right;
    const std::size_t d = k < halo.lo ? halo.lo - 1 - k : k - halo.hi;
    if (side.size() <= d) side.resize(d + 1);
    typename Halo::Entry& entry = side[d];
    entry.rates.merge(rates);
    (std::get<I>(entry.sums).merge(std::get<I>(sums)), ...);
  }

  template <std::size_t... I>
  void drain(Halo& halo, std::index_sequence<I...>) {
    auto add = [&](std::size_t k, const typename Halo::Entry& entry) {
      rates_[k].merge(entry.rates);
      (std::get<I>(sums_)[k].merge(std::get<I>(entry.sums)), ...);
    };
    for (std::size_t d = 0; d < halo.left.size(); ++d) add(halo.lo - 1 - d, halo.left[d]);
    for (std::size_t d = 0; d < halo.right.size(); ++d) add(halo.hi + d, halo.right[d]);
    // Emptied, not only zeroed: the chunks move with n, and an entry kept
    // from an earlier pass can name a particle past the end (the last
    // chunk's, once fewer ghosts make fewer chunks).
    halo.left.clear();
    halo.right.clear();
  }

  // Per real particle: the rates (frozen particles keep their state), the
  // end hooks, and over the moving particles the time-step conditions.
  template <std::size_t... I>
  double finish(TermContext& ctx, std::index_sequence<I...>) {
    const Fluid& f = ctx.f;
    const Limits limits = threads_.parallel_reduce(
        0, ctx.s.size(), Limits{},
        [&](std::size_t i, Limits& acc) __attribute__((always_inline)) {
          const std::size_t k = f.real(i);
          const bool moving = i >= ctx.first && i < ctx.last;
          ctx.rates.dv_dt[i] = moving ? rates_[k].dv_dt : 0.0;
          ctx.rates.du_dt[i] = moving ? rates_[k].du_dt : 0.0;
          (std::get<I>(terms_).end(f, k, i, std::get<I>(sums_)[k], ctx), ...);
          if (moving) (std::get<I>(terms_).limit(f, k, i, std::get<I>(sums_)[k], ctx, std::get<I>(acc)), ...);
        },
        [](Limits a, const Limits& b) {
          (std::get<I>(a).merge(std::get<I>(b)), ...);
          return a;
        });
    double dt = std::numeric_limits<double>::infinity();
    ((dt = std::min(dt, std::get<I>(terms_).dt(std::get<I>(limits)))), ...);
    return dt;
  }

  Threads threads_;
  std::tuple<Terms...> terms_;
  std::tuple<Column<typename Terms::Input>...> inputs_;
  std::tuple<Column<typename Terms::Sum>...> sums_;
  std::vector<RateSum> rates_;
  std::vector<Halo> halos_;  // one per chunk
};

}  // namespace sphtube
