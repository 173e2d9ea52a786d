// The banded pair pass (lib/src/scheme/force_pass.hpp) against an O(N^2)
// oracle: every pair of every particle tested with for_each_pair's
// neighbour test, the shares added in the order the pass promises (for
// d = 1, 2, ...: the pair with k + d, then with k - d), with the same terms.
// The same bits are asserted, for the baseline blocks and the x86-64-v3
// ones, on 1 and 2 threads, on particles whose spacing jumps (so that the
// bands are wide on one side and the partner's reach, not the particle's
// own, decides some pairs) and whose h wanders. Compiled with the schemes'
// options (tests/CMakeLists.txt).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "scheme/force_pass.hpp"
#include "sphtube/kernel.hpp"
#include "sphtube/terms/courant_condition.hpp"
#include "sphtube/terms/grad_h_force.hpp"
#include "sphtube/terms/monaghan97_viscosity.hpp"
#include "sphtube/terms/velocity_divergence.hpp"

using namespace sphtube;

namespace {

constexpr std::size_t kParticles = 300;

constexpr std::size_t kNone = static_cast<std::size_t>(-1);

// What a fluid of the test has (make_fluid).
struct Case {
  double ratio;                   // the spacing of the second half over the first's
  std::vector<std::size_t> wide;  // particles of h = factor eta dx
  double factor;
  std::size_t n = kParticles;
  std::size_t nan_h = kNone;  // a particle whose h is NaN
  std::size_t ghosts = 0;     // the first and the last this many are ghosts
};

// n particles, spacing 0.01 for the first half (from x = -1) and `ratio`
// times that for the second, each position moved by a fifth of its
// spacing; masses within 20% of 0.01; h = eta dx (1 + 0.3 sin k); v, p,
// rho and cs varied so that pairs approach and recede. The wide particles:
// partners whose reach, not the particle's, makes pairs at wide offsets.
// With factor 12 (a reach of 29 spacings) at 40 or 118, one is 24 or 23
// spacings beyond the ends of the block of 32 from particle 64; with
// factor 20 (48 spacings) at 60 and 100 they reach each other, 40 apart,
// beyond a block's band.
template <class Kernel>
Fluid make_fluid(const Case& c) {
  Fluid f(Kernel::kSupport);
  double x = -1.0;
  for (std::size_t k = 0; k < c.n; ++k) {
    const double dx = k < c.n / 2 ? 0.01 : 0.01 * c.ratio;
    const double kd = static_cast<double>(k);
    f.layer.x.push_back(x + 0.2 * dx * std::sin(3.7 * kd));
    f.m.push_back(0.01 * (1.0 + 0.2 * std::cos(1.3 * kd)));
    const bool wide = std::find(c.wide.begin(), c.wide.end(), k) != c.wide.end();
    f.h.push_back(k == c.nan_h ? std::numeric_limits<double>::quiet_NaN()
                               : Kernel::kEtaDefault * dx * (wide ? c.factor : 1.0 + 0.3 * std::sin(kd)));
    f.inv_h.push_back(1.0 / f.h.back());
    f.v.push_back(0.3 * std::sin(0.9 * kd));
    f.rho.push_back(1.0 + 0.5 * std::cos(0.7 * kd));
    f.p.push_back(0.8 + 0.3 * std::sin(1.1 * kd));
    f.cs.push_back(std::sqrt(1.4 * f.p.back() / f.rho.back()));
    f.omega.push_back(1.0 + 0.05 * std::cos(2.3 * kd));
    f.u.push_back(f.p.back() / (0.4 * f.rho.back()));
    x += dx;
  }
  // The ghosts' sources are any real particles: the pass reads only the
  // extended arrays, and the sources for the terms' inputs.
  f.layer.first_real = c.ghosts;
  f.layer.n_real = c.n - 2 * c.ghosts;
  for (std::size_t g = 0; g < 2 * c.ghosts; ++g) f.layer.ghost_sources.push_back(g % f.layer.n_real);
  return f;
}

using Viscosity = Monaghan97Viscosity<ConstantAlpha>;
using Pass = ForcePassOf<KernelM4, GradHForce, Viscosity, VelocityDivergence, CourantCondition, ForceCondition>;

struct Terms {
  GradHForce force{};
  Viscosity viscosity{{}, ConstantAlpha{1.0}, 2.0};
  VelocityDivergence div_v{{}, true, false, {}};
  CourantCondition courant{{}, 0.3, 2.0, false};
  ForceCondition force_condition{{}, 0.25};
};

Pass make_pass(int threads, const Terms& t) {
  return Pass(Threads(threads), t.force, t.viscosity, t.div_v, t.courant, t.force_condition);
}

struct Expected {
  RateSum rates;
  double div_sum, v_sig;
};

// The oracle's shares of pair (i, j), i < j, to particle k (i or j).
void add_pair(const Fluid& f, const Terms& t, const ParticleState& s, std::size_t i, std::size_t j, std::size_t k,
              Expected& e) {
  const Pair pr = make_pair<KernelM4>(f, i, j);
  PairForce out;
  TermBase::Sum none_i, none_j;
  VelocityDivergence::Sum div_i, div_j;
  CourantCondition::Sum sig_i, sig_j;
  t.force.pair(pr, t.force.input(s, i, f, i), t.force.input(s, j, f, j), out, none_i, none_j);
  t.viscosity.pair(pr, t.viscosity.input(s, i, f, i), t.viscosity.input(s, j, f, j), out, none_i, none_j);
  t.div_v.pair(pr, {}, {}, out, div_i, div_j);
  t.courant.pair(pr, {}, {}, out, sig_i, sig_j);
  if (k == i) {
    e.rates.dv_dt += -(f.m[j] * out.force);
    e.rates.du_dt += f.m[j] * out.heat_i;
    e.div_sum += div_i.sum;
    e.v_sig = std::max(e.v_sig, sig_i.v_sig);
  } else {
    e.rates.dv_dt += f.m[i] * out.force;
    e.rates.du_dt += f.m[i] * out.heat_j;
    e.div_sum += div_j.sum;
    e.v_sig = std::max(e.v_sig, sig_j.v_sig);
  }
}

bool neighbours(const Fluid& f, std::size_t i, std::size_t j) {
  const double r = f.layer.x[j] - f.layer.x[i];
  return r < f.support * f.h[i] || r < f.support * f.h[j];
}

// Every particle's sums in the pass's order, from the definition of a pair
// (neighbours(): x_j - x_i below either reach): first the pairs up to
// kPairBlock apart, each particle for d = 1, 2, ... the pair with k + d,
// then with k - d; then the wider pairs, each added to both particles
// when the particle that finds it comes in index order, a particle
// finding first those to its right that its reach covers, then those to
// its left that its reach covers and theirs does not.
std::vector<Expected> oracle(const Fluid& f, const Terms& t, const ParticleState& s, std::size_t& widest) {
  const std::size_t n = f.size();
  std::vector<Expected> e(n);
  for (std::size_t k = 0; k < n; ++k) {
    e[k] = Expected{{}, 0.0, f.cs[k]};
    for (std::size_t d = 1; d <= kPairBlock; ++d) {
      if (k + d < n && neighbours(f, k, k + d)) add_pair(f, t, s, k, k + d, k, e[k]);
      if (k >= d && neighbours(f, k - d, k)) add_pair(f, t, s, k - d, k, k, e[k]);
    }
  }
  const auto covers = [&](std::size_t a, std::size_t b) {  // a's reach covers b
    return std::abs(f.layer.x[b] - f.layer.x[a]) < f.support * f.h[a];
  };
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + kPairBlock + 1; b < n; ++b)
      if (covers(a, b)) {
        add_pair(f, t, s, a, b, a, e[a]);
        add_pair(f, t, s, a, b, b, e[b]);
      }
    for (std::size_t b = a > kPairBlock ? a - kPairBlock : 0; b-- > 0;)
      if (covers(a, b) && !covers(b, a)) {
        add_pair(f, t, s, b, a, a, e[a]);
        add_pair(f, t, s, b, a, b, e[b]);
      }
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (neighbours(f, i, j)) widest = std::max(widest, j - i);
  return e;
}

// The same double, or both NaN (whose payloads the vector and the scalar
// code need not agree on).
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void check_pass(const Case& c, bool baseline, int threads) {
  const Fluid f = make_fluid<KernelM4>(c);
  ParticleState s;
  s.resize(f.layer.n_real);
  const Terms t;
  Pass pass = make_pass(threads, t);
  if (baseline) pass.use_baseline_blocks();
  pass.prepare(s, f);
  Rates rates;
  rates.resize(f.layer.n_real);
  pass.pairs_only(f, rates);
  std::size_t widest = 0;
  const std::vector<Expected> expected = oracle(f, t, s, widest);
  std::size_t nan = 0;
  for (std::size_t k = 0; k < c.n; ++k) {
    const Expected& e = expected[k];
    const auto sums = pass.sums(k);
    INFO("n " << c.n << ", spacing ratio " << c.ratio << ", wide particle " << c.wide.at(0) << ", NaN h at "
              << c.nan_h << ", " << c.ghosts << " ghosts each end" << (baseline ? ", baseline" : ", best")
              << " blocks, " << threads << " threads, particle " << k);
    // a real particle's rates are the scheme's, a ghost's the pass's own
    const bool ghost = f.layer.is_ghost(k);
    CHECK(same(ghost ? pass.rates(k).dv_dt : rates.dv_dt[k - c.ghosts], e.rates.dv_dt));
    CHECK(same(ghost ? pass.rates(k).du_dt : rates.du_dt[k - c.ghosts], e.rates.du_dt));
    CHECK(same(std::get<2>(sums).sum, e.div_sum));
    CHECK(same(std::get<3>(sums).v_sig, e.v_sig));
    nan += std::isnan(e.rates.dv_dt);
  }
  if (c.n < kParticles) return;
  // The fluid has what the test is for: bands of tens of offsets near the
  // jump and the wide particle (beyond a block's 32 at the larger ratio),
  // and NaN only where an h is NaN.
  CHECK(widest > (c.ratio > 20.0 || c.factor > 15.0 ? kPairBlock : 10));
  CHECK((nan > 0) == (c.nan_h != kNone));
}

}  // namespace

TEST_CASE("the banded pair pass gives each particle the oracle's sums to the bit", "[force_pass]") {
  std::vector<Case> cases;
  for (const double ratio : {1.0, 8.0, 40.0})
    for (const Case& c : {Case{ratio, {40}, 12.0}, Case{ratio, {118}, 12.0}, Case{ratio, {60, 100}, 20.0}})
      cases.push_back(c);
  // a NaN h 40 from a particle whose reach covers it, and fewer particles
  // than a few blocks
  cases.push_back(Case{8.0, {100}, 20.0, kParticles, 60});
  for (const std::size_t n : {1, 2, 31, 33, 65}) cases.push_back(Case{8.0, {n / 2}, 12.0, n});
  // ghosts at both ends: 3, and 40 (more than a block, so that a banded
  // block holds ghosts and real particles); wide particles 20 from each end,
  // ghosts among the 40, whose pairs reach beyond a block into the real
  // particles (the wide phase adds to ghosts)
  for (const std::size_t g : {3, 40})
    for (const Case& c : {Case{8.0, {118}, 12.0}, Case{8.0, {20, 280}, 20.0}}) {
      Case with = c;
      with.ghosts = g;
      cases.push_back(with);
    }
  for (const Case& c : cases)
    for (const bool baseline : {false, true})
      for (const int threads : {1, 2}) check_pass(c, baseline, threads);
}

TEST_CASE("the pass's end gives the moving particles' rates, dh/dt and the conditions' step", "[force_pass]") {
  // After the pairs, per real particle (no ghosts here, so extended k = i):
  // the rates of the moving ones and 0 for the frozen ends, dh/dt = h div v,
  // and the step min(C min h / v_sig, C_F sqrt(min h / |a|)) over the
  // moving particles (courant_condition.hpp). C_F = 0.25 leaves the Courant
  // condition binding, 0.1 the force condition; the frozen end from
  // particle 120 holds the particles whose conditions would be tighter still
  // (near the wide particle and the jump).
  const Fluid f = make_fluid<KernelM4>(Case{8.0, {118}, 12.0});
  ParticleState s;
  s.resize(kParticles);
  s.h = f.h;
  Rates rates;
  rates.resize(kParticles);
  for (const double factor : {0.25, 0.1}) {
    Terms t;
    t.force_condition.factor = factor;
    for (const int threads : {1, 2}) {
      Pass pass = make_pass(threads, t);
      // the pairs' rates alone, then the whole pass afresh
      Rates pairs;
      pairs.resize(kParticles);
      pass.prepare(s, f);
      pass.pairs_only(f, pairs);
      pass.prepare(s, f);
      constexpr std::size_t kFirst = 7, kLast = 120;
      TermContext ctx{s, rates, f, kFirst, kLast};
      const double dt = pass.run(ctx);
      constexpr double kNone = std::numeric_limits<double>::infinity();
      double h_over_v_sig = kNone, h_over_a = kNone, ends_h_over_v_sig = kNone, ends_h_over_a = kNone;
      for (std::size_t i = 0; i < kParticles; ++i) {
        INFO("C_F " << factor << ", " << threads << " threads, particle " << i);
        const bool moving = i >= kFirst && i < kLast;
        CHECK(rates.dv_dt[i] == (moving ? pairs.dv_dt[i] : 0.0));
        CHECK(rates.du_dt[i] == (moving ? pairs.du_dt[i] : 0.0));
        // what the reaction of the ends reads (the frozen particles' only:
        // the pass lets go of the moving ones' when the run ends)
        if (!moving) {
          CHECK(pass.dv_dt(i) == pairs.dv_dt[i]);
          CHECK(pass.rates(i).du_dt == pairs.du_dt[i]);
        }
        const auto sums = pass.sums(i);
        CHECK(rates.dh_dt[i] == s.h[i] * (-std::get<2>(sums).sum / (f.omega[i] * f.rho[i])));
        const double v_sig = std::get<3>(sums).v_sig, a = std::abs(pairs.dv_dt[i]);
        (moving ? h_over_v_sig : ends_h_over_v_sig) = std::min(moving ? h_over_v_sig : ends_h_over_v_sig, s.h[i] / v_sig);
        (moving ? h_over_a : ends_h_over_a) = std::min(moving ? h_over_a : ends_h_over_a, s.h[i] / a);
      }
      const double courant = t.courant.courant * h_over_v_sig;
      const double force = factor * std::sqrt(h_over_a);
      CHECK(dt == std::min(courant, force));
      CHECK((factor > 0.2 ? courant < force : force < courant));
      CHECK(ends_h_over_v_sig < h_over_v_sig);
      CHECK(ends_h_over_a < h_over_a);
    }
  }
}

TEST_CASE("a zero Sum is the identity of each term's merge", "[force_pass]") {
  // The banded blocks merge a zero Sum for two particles that are not
  // neighbours (SumLanes); the sums they merge into start at 0 or at cs.
  VelocityDivergence::Sum div{0.25};
  div.merge({});
  CHECK(div.sum == 0.25);
  CourantCondition::Sum sig{0.5};
  sig.merge({});
  CHECK(sig.v_sig == 0.5);
}
