// Conservation: mass exactly, momentum to round-off, energy to the time
// integration error (second order in dt).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "../support.hpp"
#include "sphtube/compare.hpp"

using namespace sphtube;
using sphtube::test::run_scene;

namespace {

// Two shock tubes in a periodic box: waves cross the periodic seam.
const std::vector<std::string> kPeriodic = {"domain.left=periodic", "domain.right=periodic", "scene.t_end=0.1",
                                            "particles.n=300"};

}  // namespace

TEST_CASE("periodic tube conserves mass exactly and momentum to round-off", "[conservation]") {
  for (const char* h_rule : {"adaptive", "fixed"})
    for (const char* visc : {"monaghan97", "worksheet"}) {
      auto overrides = kPeriodic;
      overrides.push_back(std::string("sph.h=") + h_rule);
      overrides.push_back(std::string("viscosity.form=") + visc);
      // Fixed h must cover the rarefaction's growing spacing: the worksheet's
      // 5 dx does; 1.5 dx fails (u < 0 at t = 0.055, measured).
      if (std::string(h_rule) == "fixed") overrides.push_back("sph.eta=4");
      const auto r = run_scene("sod", overrides);
      INFO(h_rule << " h, " << visc << " viscosity");
      // Masses never change: the same multiset (particles that cross the
      // seam change their place in x order, and so the order of the sum).
      auto m0 = r.initial.particles.m, m1 = r.snapshot.particles.m;
      std::sort(m0.begin(), m0.end());
      std::sort(m1.begin(), m1.end());
      CHECK(m0 == m1);
      // Reordering a sum of n = 300 terms moves it by at most n eps = 7e-14.
      CHECK(r.report.final.mass == Approx(r.report.initial.mass).epsilon(7e-14));
      // Sum m |v| is about 0.1 here; round-off of ~1e3 steps of ~600 pair
      // terms of 1e-17 each is ~1e-15 of it; 1e-12 is the bound.
      CHECK(std::abs(r.report.final.momentum - r.report.initial.momentum) < 1e-12 * r.report.final.abs_momentum);
      CHECK(r.report.final.abs_momentum > 0.05);  // the gas did move
      CHECK(r.boundary_impulse == 0.0);
    }
}

TEST_CASE("switches and conductivity keep momentum and energy conserved", "[conservation]") {
  for (const char* extra : {"viscosity.switch=morris-monaghan", "viscosity.switch=cullen-dehnen",
                            "viscosity.switch=price18", "conductivity.form=price08"}) {
    auto overrides = kPeriodic;
    overrides.push_back(extra);
    const auto r = run_scene("sod", overrides);
    INFO(extra);
    CHECK(std::abs(r.report.final.momentum - r.report.initial.momentum) < 1e-12 * r.report.final.abs_momentum);
    // Pairwise antisymmetric heat flux and viscous heating: the energy error
    // stays that of the integrator (6.4e-6 without these terms, above).
    CHECK(std::abs(r.report.final.energy - r.report.initial.energy) / r.report.initial.energy < 2e-5);
  }
}

TEST_CASE("viscosity switches raise alpha at the shock and let it decay elsewhere", "[conservation]") {
  for (const char* which : {"morris-monaghan", "cullen-dehnen", "price18"}) {
    const auto r = run_scene("sod", {std::string("viscosity.switch=") + which});
    const auto& s = r.snapshot.particles;
    REQUIRE(s.alpha.size() == s.size());
    // Exact shock position at t = 0.2: x0 + 1.75216 t = 0.8504 (Toro 2009,
    // test 1 shock speed).
    constexpr double kShock = 0.5 + 1.752155732 * 0.2;
    double at_shock = 0.0, far = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      CHECK(s.alpha[i] >= 0.1 - 1e-12);
      CHECK(s.alpha[i] <= 1.0 + 1e-12);
      if (std::abs(s.x[i] - kShock) < 0.02) at_shock = std::max(at_shock, s.alpha[i]);
      if (s.x[i] > 0.05 && s.x[i] < 0.2) far = std::max(far, s.alpha[i]);  // gas the waves never reached
    }
    INFO(which << ": alpha at the shock " << at_shock << ", ahead of the rarefaction " << far);
    // Measured at the shock: 0.54 (Morris-Monaghan), 0.45 (Cullen-Dehnen),
    // 1 (Price et al. 2018, alpha_loc capped at alpha_max); undisturbed gas
    // stays at alpha_min = 0.1.
    CHECK(at_shock > 0.4);
    CHECK(far < 0.11);
  }
}

TEST_CASE("walls: momentum changes only by the walls' impulse", "[conservation]") {
  const auto r = run_scene("sod", {"particles.n=300"});
  const double change = r.report.final.momentum - r.report.initial.momentum;
  // The walls push with p_left - p_right = 0.9 until the waves arrive, which
  // they do not by t = 0.2: the impulse is 0.9 * 0.2.
  // The SPH force of a uniform lattice on its neighbours differs from p by
  // the kernel sum's discretisation error (measured impulse 0.17968).
  CHECK(r.boundary_impulse == Approx(0.18).epsilon(5e-3));
  CHECK(std::abs(change - r.boundary_impulse) < 1e-12 * r.report.final.abs_momentum);
}

TEST_CASE("energy error is second order in the time step", "[conservation]") {
  auto drift = [](const char* courant) {
    auto overrides = kPeriodic;
    overrides.push_back(std::string("time.courant=") + courant);
    overrides.push_back("time.force=0");
    const auto r = run_scene("sod", overrides);
    return std::abs(r.report.final.energy - r.report.initial.energy) / r.report.initial.energy;
  };
  const double coarse = drift("0.3");
  const double fine = drift("0.15");
  INFO("relative energy drift " << coarse << " at C = 0.3, " << fine << " at C = 0.15");
  // Measured: 6.4e-6 at C = 0.3 and 2.0e-6 at C = 0.15 (n = 300), a ratio
  // of 3.2: leapfrog's O(dt^2) with the shocks' rougher content. First order
  // would give 2.
  CHECK(coarse < 1e-5);
  CHECK(coarse / fine > 2.5);
}

TEST_CASE("a uniform boost leaves the switched viscosity unchanged across the periodic seam", "[conservation]") {
  // Galilean invariance: every pair term depends on velocity differences
  // only. Boosted by v0 = 1, the periodic tube's gas crosses the seam and
  // the x order is rebuilt at every wrap; per-particle histories (the
  // Cullen-Dehnen d(div v)/dt) must follow their particles through it.
  auto scheme = kPeriodic;
  scheme.push_back("viscosity.switch=cullen-dehnen");
  auto boosted = scheme;
  boosted.push_back("left.v=1");
  boosted.push_back("right.v=1");
  const auto rest = run_scene("sod", scheme);
  const auto moving = run_scene("sod", boosted);
  const auto& a = rest.snapshot.particles;
  const auto& b = moving.snapshot.particles;
  REQUIRE(a.size() == b.size());
  // The boosted particles, carried back by v0 t and wrapped, in x order.
  const double shift = 1.0 * rest.snapshot.time;
  std::vector<std::pair<double, std::size_t>> back;
  for (std::size_t i = 0; i < b.size(); ++i) {
    double x = b.x[i] - shift;
    if (x < 0.0) x += 1.0;
    back.emplace_back(x, i);
  }
  std::sort(back.begin(), back.end());
  double worst_x = 0.0, worst_alpha = 0.0, worst_rho = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = back[i].second;
    worst_x = std::max(worst_x, std::abs(a.x[i] - back[i].first));
    worst_alpha = std::max(worst_alpha, std::abs(a.alpha[i] - b.alpha[j]));
    worst_rho = std::max(worst_rho, std::abs(a.rho[i] - b.rho[j]));
  }
  INFO("worst differences: x " << worst_x << ", alpha " << worst_alpha << ", rho " << worst_rho);
  // Only the rounding of x + v0 t differs (measured: x 1e-15, alpha 9e-15,
  // rho 1.5e-13). With the histories left in place at a re-sort, alpha
  // differed by 0.16 (measured before the fix).
  CHECK(worst_x < 1e-10);
  CHECK(worst_rho < 1e-8);
  CHECK(worst_alpha < 1e-6);
}

TEST_CASE("threads share a run without changing its physics", "[conservation][threads]") {
  // Walls (ghosts at both ends of the pair pass's blocks) and a periodic box
  // with every optional term on (a Sum of each kind in the blocks).
  const std::vector<std::vector<std::string>> setups = {
      {"particles.n=600"},
      {"domain.left=periodic", "domain.right=periodic", "scene.t_end=0.1", "particles.n=600",
       "viscosity.switch=cullen-dehnen", "conductivity.form=price08"}};
  for (const auto& setup : setups) {
    const auto one = run_scene("sod", setup, 1);
    for (const int threads : {2, 3}) {
      INFO(setup.back() << ", " << threads << " threads");
      const auto a = run_scene("sod", setup, threads);
      const auto b = run_scene("sod", setup, threads);
      // The same thread count adds the same terms in the same order.
      CHECK(a.snapshot.particles.x == b.snapshot.particles.x);
      CHECK(a.snapshot.particles.u == b.snapshot.particles.u);
      CHECK(a.report.steps == one.report.steps);
      // And one thread's bits: the pair pass's chunks are fixed by n and
      // every reduction over the threads is a min, a max or a count (so a
      // run may put any step on one thread, ThreadSetting).
      CHECK(a.snapshot.particles.x == one.snapshot.particles.x);
      CHECK(a.snapshot.particles.u == one.snapshot.particles.u);
      CHECK(a.snapshot.particles.v == one.snapshot.particles.v);
      CHECK(a.snapshot.particles.h == one.snapshot.particles.h);
      CHECK(std::abs(a.report.final.momentum - a.report.initial.momentum - a.boundary_impulse) <
            1e-12 * a.report.final.abs_momentum);
    }
  }
}
