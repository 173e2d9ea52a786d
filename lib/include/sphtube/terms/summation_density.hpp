// Summation density and the smoothing length (Price 2012, JCP 231, 759,
// sect. 2.1, 2.4):
//   rho_i = sum_j m_j W(|x_ij|, h_i)
// with either a fixed h (the worksheet) or h_i = eta m_i / rho_i solved with
// the density by Newton-Raphson, and the grad-h term
//   Omega_i = 1 - (dh_i/drho_i) sum_j m_j dW_ij(h_i)/dh_i,  dh/drho = -h / rho.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>

#include "sphtube/neighbours.hpp"
#include "sphtube/terms/h_change.hpp"
#include "sphtube/terms/term.hpp"

// The banded density sums run on x86-64-v3 alone (SmoothingSums::block_sums):
// GCC's function multiversioning, and the level's name, exist on x86-64
// only, and every other architecture takes the scalar scan.
#if defined(__x86_64__)
#define SPHTUBE_BANDED_DENSITY 1
#else
#define SPHTUBE_BANDED_DENSITY 0
#endif

namespace sphtube {

// sum_j w_j W(|x_kj|, h) and sum_j w_j dW/dh over the extended arrays, self
// term included, for the weights w_j = weight(j) of each weight function
// given (one scan of the neighbours for all): the masses for the density,
// 1 for the number density, m_j u_j for the pressure-energy sum
// (pressure_energy_force.hpp). With W = sigma/h f(q) and
// dW/dh = -sigma/h^2 (f + q f'), the sums are taken over f and f + q f' and
// scaled once.
template <class Kernel, class... Weights>
[[gnu::always_inline]] inline std::array<std::pair<double, double>, sizeof...(Weights)> kernel_sums(
    const Fluid& f, std::size_t k, double h, Weights... weights) {
  constexpr std::size_t kCount = sizeof...(Weights);
  const double inv_h = 1.0 / h;
  std::array<double, kCount> sum_f{weights(k) * Kernel::f(0.0)...};
  std::array<double, kCount> sum_g = sum_f;  // f(0) + 0 f'(0)
  for_each_neighbour(std::span<const double>(f.layer.x), k, Kernel::kSupport * h, [&](std::size_t j, double r) {
    const double q = r * inv_h;
    const double w = Kernel::f(q);
    const double g = w + q * Kernel::df(q);
    std::size_t c = 0;
    ((sum_f[c] += weights(j) * w, sum_g[c] += weights(j) * g, ++c), ...);
  });
  const double scale = Kernel::kSigma * inv_h;
  std::array<std::pair<double, double>, kCount> out;
  for (std::size_t c = 0; c < kCount; ++c) out[c] = {scale * sum_f[c], -scale * inv_h * sum_g[c]};
  return out;
}

// Particles per block of banded_kernel_sums.
inline constexpr std::size_t kDensityBlock = 32;

// A kernel of two polynomial pieces, q < 1 and 1 <= q < support, that
// names them (kernel.hpp), so that a loop that knows which applies
// evaluates that one alone.
template <class Kernel>
concept TwoPieceKernel = requires(double q) {
  Kernel::f_inner(q);
  Kernel::f_outer(q);
  Kernel::df_inner(q);
  Kernel::df_outer(q);
};

// A block's sums, one array per weight and kind: the layout a vectorised
// loop over the block reads.
template <std::size_t kCount>
struct BlockSumsOf {
  std::array<std::array<double, kDensityBlock>, kCount> y, dy_dh;  // sum w W and sum w dW/dh, weight c
  std::array<std::pair<double, double>, kCount> at(std::size_t b) const noexcept {
    std::array<std::pair<double, double>, kCount> out;
    for (std::size_t c = 0; c < kCount; ++c) out[c] = {y[c][b], dy_dh[c][b]};
    return out;
  }
};

// The sums of kernel_sums, each at its own h (h[b] for extended particle
// k0 + b), for the kDensityBlock consecutive particles from k0
// (out.at(b)). Banded (issue 10): in sorted order a particle's neighbours
// are the next and the previous few, so the loops run over the offsets
// d = 1, 2, ... on each side until no particle of the block has a
// neighbour at d, and within each over the block's particles, a neighbour
// beyond a particle's support masked to zero instead of ending a scan. The
// inner loops have a fixed trip count and no branch, and GCC vectorises
// them (-fopt-info-vec). Where every particle's neighbour at an offset
// lies in one piece of a two-piece kernel (on a lattice of M4 at eta = 1.2,
// offset 1 in the inner piece and 2 in the outer), only that piece is
// evaluated. Each particle adds the same terms in the same order as
// kernel_sums does (itself, the right neighbours outwards, then the left
// ones), with the same expressions, so the results are the same to the
// bit: a masked term adds +0.0, which changes no sum (a sum of these terms
// is never -0.0), and masking stands for the scan's end because the
// extended positions are sorted.
// Returns false, with `out` unspecified, when an offset it must look at
// lies past either end of the extended arrays.
template <class Kernel, class... Weights>
[[gnu::always_inline]] inline bool banded_kernel_sums(const Fluid& f, std::size_t k0, const double* h,
                                                      BlockSumsOf<sizeof...(Weights)>& out, Weights... weights) {
  constexpr std::size_t kB = kDensityBlock, kCount = sizeof...(Weights);
  const std::size_t n = f.layer.x.size();
  const double* x = f.layer.x.data();
  if (k0 + kB > n) return false;
  std::array<double, kB> xk, inv_h, radius, r, q;
  for (std::size_t b = 0; b < kB; ++b) {
    xk[b] = x[k0 + b];
    inv_h[b] = 1.0 / h[b];
    radius[b] = Kernel::kSupport * h[b];
  }
  std::array<std::array<double, kB>, kCount> sum_f, sum_g;
  for (std::size_t b = 0; b < kB; ++b) {
    std::size_t c = 0;
    ((sum_f[c][b] = sum_g[c][b] = weights(k0 + b) * Kernel::f(0.0), ++c), ...);
  }
  // Adds w and g = w + q f' of the neighbour j = k0 + b + shift of each b.
  auto add = [&]<std::size_t... C>(std::ptrdiff_t shift, auto kernel, std::index_sequence<C...>)
                 __attribute__((always_inline)) {
    for (std::size_t b = 0; b < kB; ++b) {
      const auto [w, g] = kernel(b);
      const std::size_t j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(k0 + b) + shift);
      ((sum_f[C][b] += weights(j) * w, sum_g[C][b] += weights(j) * g), ...);
    }
  };
  // One side, d = 1, 2, ...: false if it would look past the arrays' end.
  auto side = [&](bool right) __attribute__((always_inline)) {
    for (std::size_t d = 1;; ++d) {
      if (right ? k0 + kB - 1 + d >= n : d > k0) return false;
      const double* x_d = right ? x + k0 + d : x + k0 - d;
      std::size_t inside = 0, inner = 0, within = 0;
      for (std::size_t b = 0; b < kB; ++b) {
        // r < radius is kernel_sums' test of a neighbour, whatever q rounds to.
        r[b] = right ? x_d[b] - xk[b] : xk[b] - x_d[b];
        q[b] = r[b] * inv_h[b];
        inside += r[b] < radius[b];
        inner += q[b] < 1.0;
        within += q[b] < Kernel::kSupport;
      }
      if (inside == 0) return true;
      const std::ptrdiff_t shift = right ? static_cast<std::ptrdiff_t>(d) : -static_cast<std::ptrdiff_t>(d);
      constexpr auto seq = std::make_index_sequence<kCount>{};
      if constexpr (TwoPieceKernel<Kernel>) {
        if (inside == kB && inner == kB) {
          add(shift, [&](std::size_t b) __attribute__((always_inline)) {
            const double w = Kernel::f_inner(q[b]);
            return std::pair{w, w + q[b] * Kernel::df_inner(q[b])};
          }, seq);
          continue;
        }
        if (inside == kB && inner == 0 && within == kB) {
          add(shift, [&](std::size_t b) __attribute__((always_inline)) {
            const double w = Kernel::f_outer(q[b]);
            return std::pair{w, w + q[b] * Kernel::df_outer(q[b])};
          }, seq);
          continue;
        }
      }
      add(shift, [&](std::size_t b) __attribute__((always_inline)) {
        const bool in = r[b] < radius[b];
        const double w = in ? Kernel::f(q[b]) : 0.0;
        return std::pair{w, in ? w + q[b] * Kernel::df(q[b]) : 0.0};
      }, seq);
    }
  };
  if (!side(true) || !side(false)) return false;
  for (std::size_t c = 0; c < kCount; ++c) {
    for (std::size_t b = 0; b < kB; ++b) {
      const double scale = Kernel::kSigma * inv_h[b];
      out.y[c][b] = scale * sum_f[c][b];
      out.dy_dh[c][b] = -scale * inv_h[b] * sum_g[c][b];
    }
  }
  return true;
}

template <class Kernel, class Weight>
[[gnu::always_inline]] inline std::pair<double, double> kernel_sum(const Fluid& f, std::size_t k, double h,
                                                                  Weight weight) {
  return kernel_sums<Kernel>(f, k, h, weight)[0];
}

// rho and drho/dh: the sum with the masses.
template <class Kernel>
std::pair<double, double> density_sum(const Fluid& f, std::size_t k, double h) {
  return kernel_sum<Kernel>(f, k, h, [&f](std::size_t j) { return f.m[j]; });
}

// What a density solve gives one particle.
struct DensityResult {
  double h, rho, omega;
  bool ok;  // false: h did not converge, or Omega <= 0 (which would flip the pressure force)
};

// The first sums of a block of particles, each at its own h: the
// smoothings' common part. The scheme takes them banded for whole blocks
// (banded_kernel_sums) and hands each particle's to solve().
template <class Kernel, bool kByNumber>
struct SmoothingSums {
  // By number: the number density's sums and, in the same scan, the mass
  // density's at the same h.
  static constexpr std::size_t kCount = kByNumber ? 2 : 1;
  using Sums = std::array<std::pair<double, double>, kCount>;
  using BlockSums = BlockSumsOf<kCount>;

  template <class Fn>
  [[gnu::always_inline]] static auto with_weights(const Fluid& f, Fn fn) {
    auto mass = [&f](std::size_t j) { return f.m[j]; };
    if constexpr (kByNumber)
      return fn([](std::size_t) { return 1.0; }, mass);
    else
      return fn(mass);
  }
  [[gnu::always_inline]] static Sums sums(const Fluid& f, std::size_t k, double h) {
    return with_weights(f, [&](auto... w) { return kernel_sums<Kernel>(f, k, h, w...); });
  }
  // false: the block is too near an end of the arrays (banded_kernel_sums),
  // or the processor is not x86-64-v3. Two versions, the one the processor
  // can run chosen when the program starts (GCC's function
  // multiversioning), so that the Debian package stays baseline: on
  // x86-64-v3 (AVX2 and FMA, four doubles a vector) the banded sums; on the
  // baseline (SSE2, two) and on other architectures none, the scalar scan
  // being as fast there (docs/BENCHMARKS.md). The schemes are compiled with
  // -ffp-contract=off, so that the v3 code fuses no multiply and add and
  // gives the scalar scan's bits (lib/CMakeLists.txt).
#if SPHTUBE_BANDED_DENSITY
  [[gnu::target("default")]] static bool block_sums(const Fluid&, std::size_t, const double*, BlockSums&) {
    return false;
  }
  [[gnu::target("arch=x86-64-v3"), gnu::flatten]] static bool block_sums(const Fluid& f, std::size_t k0,
                                                                         const double* h, BlockSums& out) {
    return with_weights(f, [&](auto... w) { return banded_kernel_sums<Kernel>(f, k0, h, out, w...); });
  }
#else
  static bool block_sums(const Fluid&, std::size_t, const double*, BlockSums&) { return false; }
#endif
};

// Which of a block's particles the first Newton step left final (done[b]
// = 1: the step within the tolerance, Omega > 0) and which not (0:
// solve() goes on from the particle's sums at h_start[b], the h the step
// started from). first_steps writes every particle's step into the
// block's h, rho and Omega, final or not, and returns whether every one
// was final.
struct BlockSteps {
  std::array<double, kDensityBlock> done, h_start;
};

template <class Kernel>
struct FixedSmoothing {
  using Base = SmoothingSums<Kernel, false>;
  static constexpr bool kAdaptive = false;
  using Sums = Base::Sums;
  using BlockSums = Base::BlockSums;
  using BlockSteps = sphtube::BlockSteps;
  [[gnu::flatten]] DensityResult solve(const Fluid& f, std::size_t k, double h, double m) const {
    return solve(f, k, h, m, Base::sums(f, k, h));
  }
  // With the sums at h already taken.
  DensityResult solve(const Fluid&, std::size_t, double h, double, const Sums& at_h) const {
    return {h, at_h[0].first, 1.0, true};
  }
  // A block's results from its sums (AdaptiveSmoothing::first_steps): all
  // final, h as it was.
  [[nodiscard]] bool first_steps(const BlockSums& sums, const double* h, double* __restrict rho,
                                 double* __restrict omega, const double*, BlockSteps& out) const {
    for (std::size_t b = 0; b < kDensityBlock; ++b) {
      rho[b] = sums.y[0][b];
      omega[b] = 1.0;
      out.done[b] = 1.0;
      out.h_start[b] = h[b];
    }
    return true;
  }
};

// kByNumber false: h = eta m / rho, from the mass density (Price 2012,
// sect. 2.4). true: h = eta / n, from the number density
// n = sum_j W(|x_kj|, h) (Hopkins 2013, MNRAS 428, 2840, sect. 2), the same
// for equal masses, and the same h on both sides of a contact of equally
// spaced particles of unequal masses (pressure_energy_force.hpp). Omega is
// then n's grad-h term, 1 + (h / n) dn/dh, and rho the mass density at
// that h. A template parameter, so that the mass-density solve of every
// other scheme carries no trace of it.
template <class Kernel, bool kByNumber = false>
struct AdaptiveSmoothing {
  using Base = SmoothingSums<Kernel, kByNumber>;
  using Sums = Base::Sums;
  using BlockSums = Base::BlockSums;
  using BlockSteps = sphtube::BlockSteps;
  static constexpr bool kAdaptive = true;
  // From the predicted h nearly every particle needs one sum (1.02 per
  // particle-step on Sod, n = 1800); a shock takes two or three.
  static constexpr int kMaxNewtonIterations = 60;
  double eta;
  double linear_tolerance;  // sqrt of the scene's h tolerance: see below

  [[gnu::flatten]] DensityResult solve(const Fluid& f, std::size_t k, double h, double m) const {
    return solve(f, k, h, m, Base::sums(f, k, h));
  }

  // With the first iteration's sums, at h, already taken.
  [[gnu::flatten]] DensityResult solve(const Fluid& f, std::size_t k, double h, double m, Sums sums) const {
    for (int it = 1;; ++it) {
      const auto [y_sum, dy_dh] = sums[0];
      const double h_new = newton_step(h, kByNumber ? 1.0 : m, y_sum, dy_dh);
      const double dh = h_new - h;
      // Newton's error after the step is of order (dh / h)^2: once that is
      // below the tolerance, take h_new with rho_sum(h_new) to first order,
      // rho_sum + drho/dh dh, instead of summing again.
      if (std::abs(dh) < linear_tolerance * h) {
        // Omega = 1 - (dh/drho) sum m dW/dh with dh/drho = -h / rho
        // (n, sum dW/dh and dh/dn = -h / n by number)
        const double y = y_sum + dy_dh * dh;
        const double omega = 1.0 + h_new / y * dy_dh;
        if constexpr (kByNumber) {
          // the mass density at the same h, to the same first order
          const auto [mass_sum, dmass_dh] = sums[1];
          return {h_new, mass_sum + dmass_dh * dh, omega, omega > 0.0};
        } else {
          return {h_new, y, omega, omega > 0.0};
        }
      }
      h = h_new;
      if (it == kMaxNewtonIterations) return {h, 0.0, 0.0, false};
      sums = Base::sums(f, k, h);
    }
  }

  // solve()'s first Newton step for a whole block from its sums, with the
  // same expressions, so the same bits, written into the block's h, rho
  // and Omega; out.done[b] = 0 where solve() must go on (or fail) from
  // out.h_start[b]. Vectorised, and in two versions like block_sums
  // (first_steps_loop says what that takes). Every lane is stored, final
  // or not: a store under a condition GCC makes a branch, and then it does
  // not vectorise the loop.
#if SPHTUBE_BANDED_DENSITY
  // (block_sums' default version gives no sums, so the scheme calls only
  // the v3 one; the default serves the tests and multiversioning.)
  [[gnu::target("default"), nodiscard]] bool first_steps(const BlockSums& sums, double* h, double* rho,
                                                         double* omega, const double* m, BlockSteps& out) const {
    return first_steps_of(sums, h, rho, omega, m, out);
  }
  [[gnu::target("arch=x86-64-v3"), nodiscard]] bool first_steps(const BlockSums& sums, double* h, double* rho,
                                                                double* omega, const double* m,
                                                                BlockSteps& out) const {
    return first_steps_of(sums, h, rho, omega, m, out);
  }
#else
  [[nodiscard]] bool first_steps(const BlockSums& sums, double* h, double* rho, double* omega, const double* m,
                                 BlockSteps& out) const {
    return first_steps_of(sums, h, rho, omega, m, out);
  }
#endif
  [[gnu::always_inline]] bool first_steps_of(const BlockSums& sums, double* h, double* rho, double* omega,
                                             const double* m, BlockSteps& out) const {
    constexpr std::size_t c = kByNumber ? 1 : 0;  // the mass density's sums (by number: the second)
    return first_steps_loop(*this, sums.y[0].data(), sums.dy_dh[0].data(), sums.y[c].data(), sums.dy_dh[c].data(),
                            m, h, rho, omega, out.done.data(), out.h_start.data());
  }
  // Every array restrict and the rule a copy of its own: GCC 12's -O2 cost
  // model vectorises no loop that needs a run-time alias check. Whether
  // every step was final is an AND of the comparisons as 64-bit words in
  // the loop, which vectorises on x86-64-v3 (on the baseline, SSE2, GCC 12
  // vectorises no such word, and the loop stays scalar there).
  [[gnu::always_inline]] static bool first_steps_loop(const AdaptiveSmoothing rule, const double* __restrict y_sum,
                                                      const double* __restrict dy_dh, const double* __restrict rho_sum,
                                                      const double* __restrict drho_dh, const double* __restrict m,
                                                      double* __restrict h, double* __restrict rho,
                                                      double* __restrict omega, double* __restrict done,
                                                      double* __restrict h_start) noexcept {
    std::uint64_t final_bits = ~std::uint64_t{0};
    for (std::size_t b = 0; b < kDensityBlock; ++b) {
      const double h0 = h[b];
      const double h1 = rule.newton_step(h0, kByNumber ? 1.0 : m[b], y_sum[b], dy_dh[b]);
      const double dh = h1 - h0;
      const double y = y_sum[b] + dy_dh[b] * dh;
      const double omega1 = 1.0 + h1 / y * dy_dh[b];
      h[b] = h1;
      rho[b] = kByNumber ? rho_sum[b] + drho_dh[b] * dh : y;
      omega[b] = omega1;
      const std::uint64_t final_step = (std::abs(dh) < rule.linear_tolerance * h0) & (omega1 > 0.0);
      done[b] = final_step ? 1.0 : 0.0;
      final_bits &= final_step;
      h_start[b] = h0;
    }
    return final_bits != 0;
  }

  // The Newton step of y_sum(h) = eta w / h, w the particle's own weight
  // (its mass, or 1 by number): F(h) = y_sum - eta w / h,
  // F'(h) = sum_j w_j dW/dh + eta w / h^2.
  double newton_step(double h, double w, double y_sum, double dy_dh) const noexcept {
    const double y_h = eta * w / h;
    const double residual = y_sum - y_h;
    const double slope = dy_dh + y_h / h;
    // residual < 0: h too small (the self term alone is below eta w / h);
    // > 0: too large. Where the residual is not increasing, Newton's step
    // points nowhere useful: step the factor the sign asks for.
    const double h_new = slope > 0.0 ? h - residual / slope : (residual > 0.0 ? h / kMaxHChange : h * kMaxHChange);
    return std::clamp(h_new, h / kMaxHChange, h * kMaxHChange);
  }

  // The start of the next solve, h + dt dh/dt, kept within a Newton step.
  static double predict(double h, double dt, double dh_dt) noexcept { return predicted_h(h, dt, dh_dt); }
};

}  // namespace sphtube
