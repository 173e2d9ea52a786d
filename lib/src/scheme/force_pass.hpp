// The force pass: every pair of neighbours, on the run's threads, generic
// over the scheme's terms (terms/term.hpp). It knows no physics: the terms'
// inputs, sums and hooks are held in tuples, one column per term, so a new
// term adds no field here.
//
// Banded (issue 10): in sorted 1D order a particle's neighbours are the next
// and the previous few, so a block of particles takes its pairs offset by
// offset, in loops that GCC vectorises, and each particle gathers its own
// shares. No particle is written by two blocks, and the order in which a
// particle's shares are added is fixed by the particle alone, so that 1, 2
// or N threads give the same bits.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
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
  // The pairs, each real particle's dv_dt and du_dt written into
  // ctx.rates (0 for particles that do not move); then the terms' end
  // hooks and their time-step conditions. Returns the step the conditions
  // allow.
  virtual double run(TermContext& ctx) = 0;
  // dv/dt of extended particle k, a ghost or a particle that does not
  // move, for the reaction of walls and frozen ends.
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

// Whether a term names an end_range or limit_range, as a template over
// the sums' column alone or as one function that is no template: the pass
// then requires that it take the pass's arguments (end_loop, limit_loop).
// (An overloaded one, or a template of other parameters, it does not see.)
template <class Term, class SumColumn>
concept declares_end_range =
    requires { &Term::template end_range<SumColumn>; } || requires { &Term::end_range; };
template <class Term, class SumColumn>
concept declares_limit_range =
    requires { &Term::template limit_range<SumColumn>; } || requires { &Term::limit_range; };

// The banded blocks have an x86-64-v3 version (four doubles a vector) beside
// the baseline one (two), chosen when the pass is made, as the density's.
#if defined(__x86_64__)
#define SPHTUBE_BANDED_PAIRS_V3 1
#else
#define SPHTUBE_BANDED_PAIRS_V3 0
#endif

// A term's Sum as the banded loops hold it: one array of lanes per double
// of the Sum, so that a loop over the lanes reads and writes doubles, which
// GCC vectorises (it vectorises no copy of a struct). A Sum is empty or
// made of doubles alone, with every one 0 in Sum{} (the identity of its
// merge), which the static_asserts check.
template <class S, std::size_t kLanes>
struct SumLanes {
  static constexpr std::size_t kWords = std::is_empty_v<S> ? 0 : sizeof(S) / sizeof(double);
  using Words = std::array<double, kWords>;
  static_assert(std::is_empty_v<S> || (std::is_trivially_copyable_v<S> && sizeof(S) == kWords * sizeof(double)));
  static_assert(std::is_empty_v<S> ||
                    std::bit_cast<std::array<std::uint64_t, kWords>>(S{}) == std::array<std::uint64_t, kWords>{},
                "Sum{} must be all +0.0");
  std::array<std::array<double, kLanes>, kWords> word;

  [[gnu::always_inline]] void put(std::size_t lane, const S& sum, bool keep) noexcept {
    if constexpr (kWords > 0) {
      const Words w = std::bit_cast<Words>(sum);
      for (std::size_t c = 0; c < kWords; ++c) word[c][lane] = keep ? w[c] : 0.0;
    }
  }
  [[gnu::always_inline]] S get(std::size_t lane) const noexcept {
    if constexpr (kWords > 0) {
      Words w;
      for (std::size_t c = 0; c < kWords; ++c) w[c] = word[c][lane];
      return std::bit_cast<S>(w);
    } else {
      return S{};
    }
  }
};

template <class Kernel, class... Terms>
class ForcePassOf final : public ForcePass {
  using Index = std::index_sequence_for<Terms...>;
  using Sums = std::tuple<typename Terms::Sum...>;
  using Limits = std::tuple<typename Terms::Limit...>;
  static constexpr std::size_t kB = kPairBlock;

  // One pair's shares.
  struct PairOut {
    PairForce force;
    Sums sum_i, sum_j;
  };
  // A block's pairs at one offset d: slot kB + b holds the pair of
  // particles k0 + b and k0 + b + d, slot kB - d + b (b < d) the pair of
  // k0 + b - d and k0 + b, so that particle k0 + b finds its right pair at
  // kB + b and its left one at kB + b - d. The pair of two particles that
  // are not neighbours is held as zero shares.
  struct Slots {
    std::array<double, 2 * kB> force, heat_i, heat_j;
    std::tuple<SumLanes<typename Terms::Sum, 2 * kB>...> sum_i, sum_j;
    template <std::size_t... I>
    [[gnu::always_inline]] void put(std::size_t s, const PairOut& out, bool in, std::index_sequence<I...>) noexcept {
      force[s] = in ? out.force.force : 0.0;
      heat_i[s] = in ? out.force.heat_i : 0.0;
      heat_j[s] = in ? out.force.heat_j : 0.0;
      (std::get<I>(sum_i).put(s, std::get<I>(out.sum_i), in), ...);
      (std::get<I>(sum_j).put(s, std::get<I>(out.sum_j), in), ...);
    }
  };

 public:
  ForcePassOf(Threads threads, Terms... terms) : threads_(threads), terms_(std::move(terms)...) {
#if SPHTUBE_BANDED_PAIRS_V3
    v3_ = __builtin_cpu_supports("x86-64-v3");
#endif
  }

  void init(ParticleState& s) override {
    std::apply([&](auto&... term) { (term.init(s), ...); }, terms_);
  }

  void prepare(const ParticleState& s, const Fluid& f) override { prepare(s, f, Index{}); }

  double run(TermContext& ctx) override {
    pairs(ctx.f, ctx.rates);
    const double dt = finish(ctx, Index{});
    dv_ = du_ = nullptr;  // ctx.rates may be swapped away; dv_dt() reads only ends
    return dt;
  }

  double dv_dt(std::size_t k) const override { return rates(k).dv_dt; }

  void for_each_array(const std::function<void(std::vector<double>&)>& fn) override {
    std::apply([&](auto&... term) { (term.for_each_array(fn), ...); }, terms_);
  }
  PassOutputs outputs() const override {
    PassOutputs out;
    std::apply([&](const auto&... term) { (term.outputs(out), ...); }, terms_);
    return out;
  }
  bool smoothed_pressure() const override { return (Terms::kSmoothedPressure || ...); }

  // For the tests: the pairs alone (after prepare), into `rates` for the
  // real particles; what the pairs gave extended particle k (a moving
  // particle's read from the rates pairs_only was given, so not after
  // run()), and the baseline blocks instead of the x86-64-v3 ones.
  void pairs_only(const Fluid& f, Rates& rates) { pairs(f, rates); }
  RateSum rates(std::size_t k) const noexcept {
    const bool real = k >= first_real_ && k < end_real_;
    const std::size_t i = k - first_real_;
    if (real && (i < frozen_left_ || i >= end_real_ - first_real_ - frozen_right_)) return frozen_[frozen_index(i)];
    const auto [dv, du] = slot(*this, k);
    return RateSum{*dv, *du};
  }
  Sums sums(std::size_t k) const noexcept {
    return [&]<std::size_t... I>(std::index_sequence<I...>) { return Sums{std::get<I>(sums_)[k]...}; }(Index{});
  }
  void use_baseline_blocks() noexcept {
    v3_ = false;
  }

 private:
  template <std::size_t... I>
  void prepare(const ParticleState& s, const Fluid& f, std::index_sequence<I...>) {
    const std::size_t n = f.size();
    first_real_ = f.layer.first_real;
    end_real_ = f.real(s.size());
    edge_.resize(n - (end_real_ - first_real_));
    frozen_left_ = frozen_right_ = 0;  // none yet (finish())
    (std::get<I>(inputs_).resize(n), ...);
    (std::get<I>(sums_).resize(n), ...);
    threads_.parallel_for(0, n, [&](std::size_t k) __attribute__((always_inline)) {
      const std::size_t i = f.layer.source(k);
      ((std::get<I>(inputs_)[k] = input_of(std::get<I>(terms_), s, i, f, k)), ...);
      ((std::get<I>(sums_)[k] = start_of(std::get<I>(terms_), f, k)), ...);
    });
    wide_.assign((n + kB - 1) / kB, 0);
    resize_extended(left_, n);
    resize_extended(right_, n);
  }

  // The pairs, in two phases. First block by block, the pairs up to kB
  // apart in index: each particle gathers its own shares (no scatter: a
  // pair at a block's edge is computed by both blocks), in an order fixed
  // by the particle alone (for d = 1, 2, ... the pair with k + d, then the
  // pair with k - d), so the blocks are independent. Then, one thread, the
  // few pairs wider than kB (a particle whose h is many times its
  // neighbours', at a strong contact or near vacuum), found as
  // for_each_pair finds them, by the particle whose reach covers the other,
  // and added to both in index order. So 1, 2 or N threads give the same
  // bits, and a particle of large h costs its own pairs, not a band that
  // wide for all its neighbours.
  void pairs(const Fluid& f, Rates& rates) {
    dv_ = rates.dv_dt.data();
    du_ = rates.du_dt.data();
    const std::size_t blocks = (f.size() + kB - 1) / kB;
    // (a flag and direct calls: a pointer to member for this broke the
    // ASan and UBSan build, every call through it a bad access)
    threads_.parallel_for(0, blocks, [&](std::size_t c) {
#if SPHTUBE_BANDED_PAIRS_V3
      if (v3_) return counts_v3(f, c * kB);
#endif
      counts_baseline(f, c * kB);
    });
    threads_.parallel_for(0, blocks, [&](std::size_t c) {
#if SPHTUBE_BANDED_PAIRS_V3
      if (v3_) return block_v3(f, c * kB);
#endif
      block_baseline(f, c * kB);
    });
    for (std::size_t c = 0; c < blocks; ++c)
      if (wide_[c])
        for (std::size_t k = c * kB; k < std::min((c + 1) * kB, f.size()); ++k) wide_pairs(f, k, Index{});
  }

  // How many particles each particle of the block from k0 reaches on each
  // side with its own reach (up to kB + 1, which stands for more than kB):
  // the reach rises with the offset, so each count ends at the first
  // particle beyond.
  [[gnu::always_inline]] void count_reaches(const Fluid& f, std::size_t k0) noexcept {
    const std::size_t n = f.size();
    const double* x = f.layer.x.data();
    if (k0 > kB && k0 + 2 * kB + 1 < n) {
      // a whole block inside the arrays: offset by offset, a loop of fixed
      // length over the block that GCC vectorises, to the first offset that
      // no particle reaches on either side
      const double* xk = x + k0;
      std::array<double, kB> reach;
      std::array<std::uint64_t, kB> left, right;
      for (std::size_t b = 0; b < kB; ++b) {
        reach[b] = f.support * f.h[k0 + b];
        left[b] = right[b] = 0;
      }
      for (std::size_t d = 1; d <= kB + 1; ++d) {
        const double *r = xk + d, *l = xk - d;
        std::uint64_t inside = 0;
        for (std::size_t b = 0; b < kB; ++b) {
          const std::uint64_t in_r = r[b] - xk[b] < reach[b], in_l = xk[b] - l[b] < reach[b];
          right[b] += in_r;
          left[b] += in_l;
          inside += in_r + in_l;
        }
        if (inside == 0) break;
      }
      for (std::size_t b = 0; b < kB; ++b) {
        right_[k0 + b] = static_cast<unsigned char>(right[b]);
        left_[k0 + b] = static_cast<unsigned char>(left[b]);
      }
      return;
    }
    for (std::size_t k = k0; k < std::min(k0 + kB, n); ++k) {
      const double reach = f.support * f.h[k];
      std::size_t r = 0, l = 0;
      while (r <= kB && k + r + 1 < n && x[k + r + 1] - x[k] < reach) ++r;
      while (l <= kB && k >= l + 1 && x[k] - x[k - l - 1] < reach) ++l;
      right_[k] = static_cast<unsigned char>(r);
      left_[k] = static_cast<unsigned char>(l);
    }
  }
  [[gnu::flatten, gnu::optimize("no-tree-sink")]] void counts_baseline(const Fluid& f, std::size_t k0) {
    count_reaches(f, k0);
  }
#if SPHTUBE_BANDED_PAIRS_V3
  [[gnu::target("arch=x86-64-v3"), gnu::flatten, gnu::optimize("no-tree-sink")]] void counts_v3(const Fluid& f,
                                                                                                 std::size_t k0) {
    count_reaches(f, k0);
  }
#endif

  // The pairs more than kB apart that particle k's reach finds: to its
  // right all within its reach, to its left those within its reach and
  // beyond the other's (which that one finds), as for_each_pair.
  template <std::size_t... I>
  void wide_pairs(const Fluid& f, std::size_t k, std::index_sequence<I...> seq) {
    const std::size_t n = f.size();
    const double* x = f.layer.x.data();
    const double reach = f.support * f.h[k];
    // (the tests written as neighbours() writes them, so that a NaN h
    // makes the same pairs here as in the blocks)
    for (std::size_t j = k + kB + 1; j < n && x[j] - x[k] < reach; ++j) add_pair(f, k, j, seq);
    for (std::size_t j = k > kB ? k - kB : 0; j-- > 0;) {  // from k - kB - 1 down
      const double r = x[k] - x[j];
      if (!(r < reach)) break;
      if (!(r < f.support * f.h[j])) add_pair(f, j, k, seq);
    }
  }
  // Pair (i, j), i < j, added to both particles' rates and sums.
  template <std::size_t... I>
  void add_pair(const Fluid& f, std::size_t i, std::size_t j, std::index_sequence<I...> seq) {
    const PairOut out = pair_of(f, i, j, seq);
    add_rates(i, -(f.m[j] * out.force.force), f.m[j] * out.force.heat_i);
    add_rates(j, f.m[i] * out.force.force, f.m[i] * out.force.heat_j);
    ((std::get<I>(sums_)[i].merge(std::get<I>(out.sum_i))), ...);
    ((std::get<I>(sums_)[j].merge(std::get<I>(out.sum_j))), ...);
  }

  // Where extended particle k's pair rates are: a real particle's in the
  // scheme's rates (dv_, du_), a ghost's in edge_ (the left ghosts, then
  // the right). The one map, for the pass and for its const readers.
  template <class Self>
  [[gnu::always_inline]] static auto slot(Self& self, std::size_t k) noexcept {
    using D = std::conditional_t<std::is_const_v<Self>, const double, double>;
    if (k >= self.first_real_ && k < self.end_real_) {
      const std::size_t i = k - self.first_real_;
      return std::pair<D*, D*>{self.dv_ + i, self.du_ + i};
    }
    auto& edge = self.edge_[k < self.first_real_ ? k : k - (self.end_real_ - self.first_real_)];
    return std::pair<D*, D*>{&edge.dv_dt, &edge.du_dt};
  }
  [[gnu::always_inline]] void store_rates(std::size_t k, double dv, double du) noexcept {
    const auto [dv_k, du_k] = slot(*this, k);
    *dv_k = dv;
    *du_k = du;
  }
  void add_rates(std::size_t k, double dv, double du) noexcept {
    const auto [dv_k, du_k] = slot(*this, k);
    *dv_k += dv;
    *du_k += du;
  }

  // The pair of extended particles i < j, with the terms inlined into one
  // loop body; and whether they are neighbours (as for_each_pair has it:
  // x_j - x_i below either particle's reach).
  template <std::size_t... I>
  [[gnu::always_inline]] PairOut pair_of(const Fluid& f, std::size_t i, std::size_t j,
                                         std::index_sequence<I...>) const noexcept {
    const Pair pr = make_pair<Kernel>(f, i, j);
    PairOut out;
    (std::get<I>(terms_).pair(pr, std::get<I>(inputs_)[i], std::get<I>(inputs_)[j], out.force,
                              std::get<I>(out.sum_i), std::get<I>(out.sum_j)),
     ...);
    return out;
  }
  [[gnu::always_inline]] static bool neighbours(const Fluid& f, std::size_t i, std::size_t j) noexcept {
    const double r = f.layer.x[j] - f.layer.x[i];
    return (r < f.support * f.h[i]) | (r < f.support * f.h[j]);
  }
  template <std::size_t... I>
  [[gnu::always_inline]] static void merge(Sums& acc, const Sums& add, std::index_sequence<I...>) noexcept {
    (std::get<I>(acc).merge(std::get<I>(add)), ...);
  }

  // The widest offset, up to kB, at which a particle of [k0, k1) has a
  // neighbour, from the particles' counts (count_reaches): a pair is
  // found by the reach of one of the two, so it is at most the count of a
  // particle of the block, or of a partner up to kB beyond the block's
  // ends whose reach takes it into the block. Exact and tight, so that
  // masking stands for the scan's end; 0 means no pairs.
  [[gnu::always_inline]] std::size_t band_of(const Fluid& f, std::size_t k0, std::size_t k1) const noexcept {
    const std::size_t n = f.size();
    // a partner j left of the block reaches up to j + right_[j]; one right
    // of it down to j - left_[j]
    if (k1 - k0 == kB && k0 >= kB && k1 + kB <= n) {
      // a whole block inside the arrays: loops of fixed length, offsets
      // counted from the block's ends, in 32-bit lanes, which GCC
      // vectorises (its size_t loops of bytes it did not)
      unsigned band = 0;
      for (std::size_t b = 0; b < kB; ++b) band = std::max({band, unsigned{left_[k0 + b]}, unsigned{right_[k0 + b]}});
      for (std::size_t b = 0; b < kB; ++b) {
        const auto to_block = static_cast<unsigned>(kB - b);  // partner k0 - kB + b reaches the block past this
        const unsigned in = right_[k0 - kB + b];
        band = std::max(band, in >= to_block ? std::min(in, to_block + unsigned{kB} - 1) : 0u);
        const auto from_block = static_cast<unsigned>(b + 1);  // partner k1 + b, likewise
        const unsigned in_l = left_[k1 + b];
        band = std::max(band, in_l >= from_block ? std::min(in_l, from_block + unsigned{kB} - 1) : 0u);
      }
      return std::min<std::size_t>(band, kB);
    }
    std::size_t band = 0;
    for (std::size_t k = k0; k < k1; ++k) band = std::max<std::size_t>(band, std::max(left_[k], right_[k]));
    for (std::size_t j = k0 - std::min(k0, kB); j < k0; ++j)
      if (j + right_[j] >= k0) band = std::max(band, std::min<std::size_t>(j + right_[j], k1 - 1) - j);
    for (std::size_t j = k1; j < std::min(n, k1 + kB); ++j)
      if (j - left_[j] < k1) band = std::max(band, j - std::max<std::size_t>(j - left_[j], k0));
    return std::min(band, kB);
  }

  // One block of particles from k0: banded when it is whole and its band
  // stays inside the arrays and within a block, else particle by particle.
  // The two give the same bits: the same pairs in the same order, with the
  // same expressions (the scheme files are built with -ffp-contract=off).
  [[gnu::always_inline]] void block(const Fluid& f, std::size_t k0) {
    const std::size_t n = f.size();
    const std::size_t k1 = std::min(k0 + kB, n);
    const std::size_t band = band_of(f, k0, k1);
    if (k1 - k0 == kB && k0 >= band && k1 + band <= n)
      banded_block(f, k0, band, Index{});
    else
      scalar_block(f, k0, k1, band, Index{});
    // the particles with pairs wider than kB, for the second phase
    bool wide = false;
    if (band == kB)
      for (std::size_t k = k0; k < k1; ++k) wide |= std::max(left_[k], right_[k]) > kB;
    wide_[k0 / kB] = wide;
  }
  [[gnu::flatten, gnu::optimize("no-tree-sink")]] void block_baseline(const Fluid& f, std::size_t k0) { block(f, k0); }
#if SPHTUBE_BANDED_PAIRS_V3
  [[gnu::target("arch=x86-64-v3"), gnu::flatten, gnu::optimize("no-tree-sink")]] void block_v3(const Fluid& f,
                                                                                                  std::size_t k0) {
    block(f, k0);
  }
#endif

  // The loops over the block's 32 pairs and 32 particles have a fixed trip
  // count and no branch (the pairs of non-neighbours zeroed, not skipped),
  // so that GCC vectorises them (-fopt-info-vec); the d pairs at the
  // block's left edge, which the block before computes too, are a short
  // loop of their own. A zero share changes no sum: times a partner's
  // (finite) mass it is +-0.0, a sum of these shares started at +0.0 is
  // never -0.0, and a v_sig max started at cs >= 0 is not moved by 0.
  template <std::size_t... I>
  [[gnu::always_inline]] void banded_block(const Fluid& f, std::size_t k0, std::size_t band,
                                           std::index_sequence<I...> seq) {
    const double* m = f.m.data();
    std::array<double, kB> dv{}, du{};
    std::tuple<SumLanes<typename Terms::Sum, kB>...> acc;
    for (std::size_t b = 0; b < kB; ++b) (std::get<I>(acc).put(b, std::get<I>(sums_)[k0 + b], true), ...);
    Slots slots;
    for (std::size_t d = 1; d <= band; ++d) {
      for (std::size_t b = 0; b < kB; ++b) put_pair(slots, kB + b, f, k0 + b, k0 + b + d, seq);
      for (std::size_t b = 0; b < d; ++b) put_pair(slots, kB - d + b, f, k0 + b - d, k0 + b, seq);
      for (std::size_t b = 0; b < kB; ++b) {
        const std::size_t k = k0 + b, r = kB + b, l = kB + b - d;
        dv[b] += -(m[k + d] * slots.force[r]);
        du[b] += m[k + d] * slots.heat_i[r];
        dv[b] += m[k - d] * slots.force[l];
        du[b] += m[k - d] * slots.heat_j[l];
        (merge_lane(std::get<I>(acc), b, std::get<I>(slots.sum_i), r, std::get<I>(slots.sum_j), l), ...);
      }
    }
    if (k0 >= first_real_ && k0 + kB <= end_real_) {
      double* __restrict dv_out = dv_ + (k0 - first_real_);
      double* __restrict du_out = du_ + (k0 - first_real_);
      for (std::size_t b = 0; b < kB; ++b) {
        dv_out[b] = dv[b];
        du_out[b] = du[b];
      }
    } else {
      for (std::size_t b = 0; b < kB; ++b) store_rates(k0 + b, dv[b], du[b]);
    }
    for (std::size_t b = 0; b < kB; ++b) ((std::get<I>(sums_)[k0 + b] = std::get<I>(acc).get(b)), ...);
  }
  template <std::size_t... I>
  [[gnu::always_inline]] void put_pair(Slots& slots, std::size_t slot, const Fluid& f, std::size_t i, std::size_t j,
                                       std::index_sequence<I...> seq) const noexcept {
    const bool in = neighbours(f, i, j);
    if constexpr ((Terms::kVectorPair && ...)) {
      slots.put(slot, pair_of(f, i, j, seq), in, seq);
    } else {
      PairOut out;
      if (in) out = pair_of(f, i, j, seq);
      slots.put(slot, out, in, seq);
    }
  }
  // Lane b of a block's sum merges the right pair's share, then the left's.
  template <class S>
  [[gnu::always_inline]] static void merge_lane(SumLanes<S, kB>& acc, std::size_t b, const SumLanes<S, 2 * kB>& right,
                                                std::size_t r, const SumLanes<S, 2 * kB>& left,
                                                std::size_t l) noexcept {
    if constexpr (SumLanes<S, kB>::kWords > 0) {
      S sum = acc.get(b);
      sum.merge(right.get(r));
      sum.merge(left.get(l));
      acc.put(b, sum, true);
    }
  }

  template <std::size_t... I>
  [[gnu::always_inline]] void scalar_block(const Fluid& f, std::size_t k0, std::size_t k1, std::size_t band,
                                           std::index_sequence<I...> seq) {
    const std::size_t n = f.size();
    const double* m = f.m.data();
    for (std::size_t k = k0; k < k1; ++k) {
      RateSum rate;
      Sums acc{std::get<I>(sums_)[k]...};
      for (std::size_t d = 1; d <= band; ++d) {
        if (k + d < n && neighbours(f, k, k + d)) {
          const PairOut out = pair_of(f, k, k + d, seq);
          rate.dv_dt += -(m[k + d] * out.force.force);
          rate.du_dt += m[k + d] * out.force.heat_i;
          merge(acc, out.sum_i, seq);
        }
        if (k >= d && neighbours(f, k - d, k)) {
          const PairOut out = pair_of(f, k - d, k, seq);
          rate.dv_dt += m[k - d] * out.force.force;
          rate.du_dt += m[k - d] * out.force.heat_j;
          merge(acc, out.sum_j, seq);
        }
      }
      store_rates(k, rate.dv_dt, rate.du_dt);
      ((std::get<I>(sums_)[k] = std::get<I>(acc)), ...);
    }
  }

  // Per real particle: the frozen particles' rates kept for dv_dt() and
  // zeroed (they keep their state), the end hooks, and over the moving
  // particles the time-step conditions. Block by block, and within a block
  // one loop per term and hook, so that each loop is simple enough to
  // vectorise and a condition that is off (has_limit) costs no loop. The
  // conditions' minima and maxima are exact, so folding them in lanes
  // (term.hpp, fold_min) or in blocks changes no bit.
  template <std::size_t... I>
  double finish(TermContext& ctx, std::index_sequence<I...>) {
    const std::size_t n = ctx.s.size();
    frozen_left_ = ctx.first;
    frozen_right_ = n - ctx.last;
    frozen_.resize(frozen_left_ + frozen_right_);
    const Limits limits = threads_.parallel_reduce(
        0, (n + kB - 1) / kB, Limits{},
        [&](std::size_t c, Limits& acc) {
#if SPHTUBE_BANDED_PAIRS_V3
          if (v3_) return finish_v3(ctx, c * kB, acc);
#endif
          finish_baseline(ctx, c * kB, acc);
        },
        [](Limits a, const Limits& b) {
          (std::get<I>(a).merge(std::get<I>(b)), ...);
          return a;
        });
    double dt = std::numeric_limits<double>::infinity();
    ((dt = std::min(dt, std::get<I>(terms_).dt(std::get<I>(limits)))), ...);
    return dt;
  }
  // The end of the block of real particles from i0.
  template <std::size_t... I>
  [[gnu::always_inline]] void finish_block(TermContext& ctx, std::size_t i0, Limits& acc,
                                           std::index_sequence<I...>) noexcept {
    const std::size_t i1 = std::min(i0 + kB, ctx.s.size());
    const std::size_t m0 = std::clamp(ctx.first, i0, i1), m1 = std::clamp(ctx.last, m0, i1);
    double* dv = ctx.rates.dv_dt.data();
    double* du = ctx.rates.du_dt.data();
    const auto keep_frozen = [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        frozen_[frozen_index(i)] = RateSum{dv[i], du[i]};
        dv[i] = du[i] = 0.0;
      }
    };
    keep_frozen(i0, m0);  // the left end's
    keep_frozen(m1, i1);  // the right end's
    (end_loop(std::get<I>(terms_), std::get<I>(sums_), ctx, i0, i1), ...);
    (limit_loop(std::get<I>(terms_), std::get<I>(sums_), ctx, m0, m1, std::get<I>(acc)), ...);
  }
  [[gnu::flatten]] void finish_baseline(TermContext& ctx, std::size_t i0, Limits& acc) noexcept {
    finish_block(ctx, i0, acc, Index{});
  }
#if SPHTUBE_BANDED_PAIRS_V3
  [[gnu::target("arch=x86-64-v3"), gnu::flatten]] void finish_v3(TermContext& ctx, std::size_t i0,
                                                                  Limits& acc) noexcept {
    finish_block(ctx, i0, acc, Index{});
  }
#endif
  template <class Term, class SumColumn>
  [[gnu::always_inline]] static void end_loop(Term& term, const SumColumn& sums, TermContext& ctx, std::size_t i0,
                                              std::size_t i1) noexcept {
    // a term that names an end_range whose signature the call does not
    // match would fall back to end() in silence (TermBase's: nothing)
    constexpr bool takes = requires { term.end_range(ctx.f, sums, ctx, i0, i1); };
    static_assert(!declares_end_range<Term, SumColumn> || takes,
                  "end_range(f, sums, ctx, i0, i1) does not take the pass's arguments");
    if constexpr (takes)
      term.end_range(ctx.f, sums, ctx, i0, i1);
    else
      for (std::size_t i = i0; i < i1; ++i) term.end(ctx.f, ctx.f.real(i), i, sums[ctx.f.real(i)], ctx);
  }
  template <class Term, class SumColumn, class Limit>
  [[gnu::always_inline]] static void limit_loop(const Term& term, const SumColumn& sums, const TermContext& ctx,
                                                std::size_t m0, std::size_t m1, Limit& acc) noexcept {
    constexpr bool takes = requires { term.limit_range(ctx.f, sums, ctx, m0, m1, acc); };
    static_assert(!declares_limit_range<Term, SumColumn> || takes,
                  "limit_range(f, sums, ctx, m0, m1, acc) does not take the pass's arguments");
    if (!term.has_limit()) return;
    if constexpr (takes)
      term.limit_range(ctx.f, sums, ctx, m0, m1, acc);
    else
      for (std::size_t i = m0; i < m1; ++i) term.limit(ctx.f, ctx.f.real(i), i, sums[ctx.f.real(i)], ctx, acc);
  }

  Threads threads_;
  std::tuple<Terms...> terms_;
  std::tuple<Column<typename Terms::Input>...> inputs_;
  std::tuple<Column<typename Terms::Sum>...> sums_;
  // The pairs' rates: the real particles' go straight into the scheme's
  // (dv_, du_: ctx.rates of the run, cleared when it ends), the ghosts'
  // into edge_; finish_block keeps the frozen particles' in frozen_ (the
  // left end's, then the right's: frozen_index) before it zeroes them.
  double *dv_ = nullptr, *du_ = nullptr;
  std::size_t first_real_ = 0, end_real_ = 0;
  std::vector<RateSum> edge_;
  std::vector<RateSum> frozen_;
  std::size_t frozen_left_ = 0, frozen_right_ = 0;
  // Where frozen real particle i's rates are kept in frozen_.
  std::size_t frozen_index(std::size_t i) const noexcept {
    return i < frozen_left_ ? i : frozen_left_ + i - (end_real_ - first_real_ - frozen_right_);
  }
  std::vector<unsigned char> wide_;  // per block: a particle with pairs wider than kB
  std::vector<unsigned char> left_, right_;  // per extended particle: count_reaches
  bool v3_ = false;  // the x86-64-v3 versions of the blocks
};

}  // namespace sphtube
