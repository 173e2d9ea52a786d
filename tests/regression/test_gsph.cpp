// Godunov SPH (sph.force = gsph, terms/godunov_force.hpp) on every hard
// built-in scene, with each Riemann solver and reconstruction: it runs to
// t_end, the state stays physical, masses are unchanged, momentum changes
// only by the walls' impulse and energy only by the time integration's
// error, as tests/regression/test_conservation.cpp checks the standard
// scheme.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "../support.hpp"

using namespace sphtube;
using sphtube::test::run_scene;

namespace {

// Small n keeps the test fast (about 4 s for both solvers, exact 4-5 times
// the cost of hllc), enough particles for each scene's waves to form.
struct HardScene {
  const char* name;
  long n;
};
const HardScene kHardScenes[] = {
    {"blast-wave", 100}, {"leblanc", 150}, {"noh", 100},    {"vacuum", 100}, {"vacuum-generation", 100},
    {"sjogreen", 100},   {"peak", 50},     {"toro-1", 100}, {"toro-2", 100}, {"toro-3", 100},
    {"toro-4", 100},     {"toro-5", 100},  {"shu-osher", 300},
};
// Each pair's heat is its work, so energy changes by the leapfrog's error
// alone. Measured worst relative drift over these runs: 2.9e-4 (noh, hllc,
// second order); most are 1e-5 or less.
constexpr double kEnergyDrift = 1e-3;

void check_hard_scenes(const char* solver) {
  for (const HardScene& scene : kHardScenes)
    for (const char* order : {"first", "second"}) {
      const std::vector<std::string> set = {"particles.n=" + std::to_string(scene.n), "sph.force=gsph",
                                            "viscosity.form=none", std::string("sph.riemann=") + solver,
                                            std::string("sph.reconstruction=") + order};
      INFO(scene.name << ", n = " << scene.n << ", " << solver << ", " << order << " order");
      test::RunResult r;
      REQUIRE_NOTHROW(r = run_scene(scene.name, set));
      const ParticleState& s = r.snapshot.particles;
      CHECK(r.snapshot.time == Approx(r.snapshot.scene.params().t_end).epsilon(1e-12));
      bool physical = true;
      for (std::size_t i = 0; i < s.size(); ++i)
        physical = physical && std::isfinite(s.x[i]) && std::isfinite(s.v[i]) && s.rho[i] > 0.0 && s.u[i] >= 0.0;
      CHECK(physical);
      auto m0 = r.initial.particles.m, m1 = s.m;
      std::sort(m0.begin(), m0.end());
      std::sort(m1.begin(), m1.end());
      CHECK(m0 == m1);
      // Pairs are antisymmetric: round-off only, as for the standard scheme.
      const double momentum = r.report.final.momentum - r.report.initial.momentum - r.boundary_impulse;
      CHECK(std::abs(momentum) < 1e-12 * std::max(r.report.final.abs_momentum, r.report.initial.abs_momentum));
      const double drift = std::abs(r.report.final.energy - r.report.initial.energy) / r.report.initial.energy;
      INFO("relative energy drift " << drift);
      CHECK(drift < kEnergyDrift);
    }
}

}  // namespace

TEST_CASE("gsph with the exact solver survives every hard scene in both orders and conserves",
          "[regression][gsph]") {
  check_hard_scenes("exact");
}

TEST_CASE("gsph with hllc survives every hard scene in both orders and conserves", "[regression][gsph]") {
  check_hard_scenes("hllc");
}
