// The banded density sums against the particle-by-particle scan they
// replace: the same bits for every kernel, on particles whose spacing jumps
// eightfold (so that a band is wide on one side of the jump and narrow on
// the other) and whose h wanders. Compiled with the schemes' options
// (tests/CMakeLists.txt), so that these are the vectorised loops. They
// run on x86-64-v3 (AVX2) alone: elsewhere every block is refused.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sphtube/kernel.hpp"
#include "sphtube/terms/summation_density.hpp"

using namespace sphtube;

namespace {

constexpr std::size_t kParticles = 240;

// Spacing 0.01 for the first half of the particles (from x = -1) and 0.08
// for the second (the jump at x = 0.2), each position moved by up to
// `jitter` of its spacing; masses within 20% of 0.01;
// h = eta dx (1 + wobble sin k).
template <class Kernel>
Fluid make_jump(double jitter, double wobble) {
  Fluid f(Kernel::kSupport);
  double x = -1.0;
  for (std::size_t k = 0; k < kParticles; ++k) {
    const double dx = k < kParticles / 2 ? 0.01 : 0.08;
    const double kd = static_cast<double>(k);
    f.layer.x.push_back(x + jitter * dx * std::sin(3.7 * kd));
    f.m.push_back(0.01 * (1.0 + 0.2 * std::cos(1.3 * kd)));
    f.h.push_back(Kernel::kEtaDefault * dx * (1.0 + wobble * std::sin(kd)));
    x += dx;
  }
  f.layer.first_real = 0;
  f.layer.n_real = kParticles;
  return f;
}

template <class Kernel, bool kByNumber>
void check_banded(const Fluid& f) {
  using Sums = SmoothingSums<Kernel, kByNumber>;
  std::size_t banded = 0, widest = 0;
  for (std::size_t k0 = 0; k0 + kDensityBlock <= kParticles; ++k0) {
    typename Sums::BlockSums out;
    if (!Sums::block_sums(f, k0, &f.h[k0], out)) continue;
    ++banded;
    for (std::size_t b = 0; b < kDensityBlock; ++b) {
      const std::size_t k = k0 + b;
      const auto scan = Sums::sums(f, k, f.h[k]);
      std::size_t band = 0;
      for (std::size_t j = 0; j < kParticles; ++j)
        if (std::abs(f.layer.x[j] - f.layer.x[k]) < Kernel::kSupport * f.h[k]) ++band;
      widest = std::max(widest, band);
      for (std::size_t c = 0; c < Sums::kCount; ++c) {
        INFO("kernel " << Kernel::kName << ", block " << k0 << ", particle " << k << ", sum " << c);
        CHECK(out.y[c][b] == scan[c].first);
        CHECK(out.dy_dh[c][b] == scan[c].second);
      }
    }
  }
#if SPHTUBE_BANDED_DENSITY
  const bool v3 = __builtin_cpu_supports("x86-64-v3");
#else
  const bool v3 = false;
#endif
  if (!v3) {
    // The scalar scan is all this machine runs, and all there is to check.
    WARN("not x86-64-v3: the banded sums are not run here");
    CHECK(banded == 0);
    return;
  }
  // Blocks whose band would reach past an end are refused: at least the
  // first and the last; the wide h near the jump makes bands of tens.
  CHECK(banded > 0);
  CHECK(banded < kParticles - kDensityBlock - 1);
  CHECK(widest > 10);
  typename Sums::BlockSums out;
  CHECK_FALSE(Sums::block_sums(f, 0, &f.h[0], out));
  CHECK_FALSE(Sums::block_sums(f, kParticles - kDensityBlock, &f.h[kParticles - kDensityBlock], out));
}

// first_steps and then, where its step is not final, solve() from the same
// sums (compute_density's way) against solve() alone: the same bits for
// every particle, whatever the sums. A linear tolerance of 5% leaves some
// steps final and some not for h 5% off.
template <class Rule>
void check_first_steps(const Rule& rule, const Fluid& f, bool expect_further) {
  std::size_t final_steps = 0, further = 0;
  for (std::size_t k0 = 0; k0 + kDensityBlock <= kParticles; k0 += kDensityBlock) {
    typename Rule::BlockSums sums;
    for (std::size_t b = 0; b < kDensityBlock; ++b) {
      const std::size_t k = k0 + b;
      const auto scan = Rule::Base::sums(f, k, f.h[k]);
      for (std::size_t c = 0; c < scan.size(); ++c) {
        sums.y[c][b] = scan[c].first;
        sums.dy_dh[c][b] = scan[c].second;
      }
    }
    // into copies of the block's h, rho and Omega
    std::array<double, kDensityBlock> h, rho, omega;
    std::copy_n(&f.h[k0], kDensityBlock, h.begin());
    rho.fill(-7.0);
    omega.fill(-7.0);
    BlockSteps steps;
    const double* m = &f.m[k0];
    const bool all_final = rule.first_steps(sums, h.data(), rho.data(), omega.data(), m, steps);
    std::size_t block_further = 0;
    for (std::size_t b = 0; b < kDensityBlock; ++b) {
      const std::size_t k = k0 + b;
      const DensityResult want = rule.solve(f, k, f.h[k], f.m[k]);
      const bool done = steps.done[b] != 0.0;
      (done ? final_steps : further) += 1;
      block_further += !done;
      INFO("particle " << k << ", final " << done);
      CHECK(steps.h_start[b] == f.h[k]);
      const DensityResult got = done ? DensityResult{h[b], rho[b], omega[b], true}
                                     : rule.solve(f, k, steps.h_start[b], f.m[k], sums.at(b));
      CHECK(got.ok == want.ok);
      CHECK(got.h == want.h);
      CHECK(got.rho == want.rho);
      CHECK(got.omega == want.omega);
    }
    // what compute_density reads to skip a block
    CHECK(all_final == (block_further == 0));
  }
  CHECK(final_steps > 0);
  CHECK((further > 0) == expect_further);
}

template <class Kernel>
void check_both() {
  // Bands of every width, each offset a mix of the kernel's pieces.
  const Fluid rough = make_jump<Kernel>(0.1, 0.4);
  check_banded<Kernel, false>(rough);
  check_banded<Kernel, true>(rough);
  // Nearly a lattice on each side of the jump: M4's offsets 1 and 2 each
  // in one piece for a whole block, which takes that piece's own loop.
  const Fluid smooth = make_jump<Kernel>(0.01, 0.05);
  check_banded<Kernel, false>(smooth);
  check_banded<Kernel, true>(smooth);
  check_first_steps(AdaptiveSmoothing<Kernel, false>{Kernel::kEtaDefault, 0.05}, smooth, true);
  check_first_steps(AdaptiveSmoothing<Kernel, true>{Kernel::kEtaDefault, 0.05}, smooth, true);
  check_first_steps(FixedSmoothing<Kernel>{}, smooth, false);
  // a tolerance that takes every first step: every block all final
  check_first_steps(AdaptiveSmoothing<Kernel, false>{Kernel::kEtaDefault, 0.5}, smooth, false);
}

}  // namespace

TEST_CASE("banded density sums and first Newton steps equal the scalar solve's to the bit", "[unit][terms]") {
  check_both<KernelM4>();
  check_both<KernelM5>();
  check_both<KernelM6>();
  check_both<KernelWendlandC2>();
  check_both<KernelWendlandC4>();
  check_both<KernelWendlandC6>();
}
