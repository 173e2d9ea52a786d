// The driver and a failed step: the snapshot a failed run keeps is the state
// the failed step started from, to the last bit, with the last pass that
// step read; the scheme keeps it by double buffering (sph_scheme.hpp), so
// this is what shows that no field of the kept buffer is overwritten.
#include <catch2/catch.hpp>
#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sphtube/error.hpp"
#include "sphtube/init.hpp"
#include "sphtube/scene.hpp"
#include "sphtube/simulation.hpp"

using namespace sphtube;

namespace {

struct Kept {
  ParticleState state;
  LastPass pass;
  double time = 0.0;
  long step = 0;
};

void check_same(const ParticleState& a, const ParticleState& b) {
  CHECK(a.x == b.x);
  CHECK(a.v == b.v);
  CHECK(a.m == b.m);
  CHECK(a.h == b.h);
  CHECK(a.rho == b.rho);
  CHECK(a.u == b.u);
  CHECK(a.p == b.p);
  CHECK(a.cs == b.cs);
  CHECK(a.omega == b.omega);
  CHECK(a.alpha == b.alpha);
}

void check_same(const LastPass& a, const LastPass& b) {
  CHECK(a.rates.dv_dt == b.rates.dv_dt);
  CHECK(a.rates.du_dt == b.rates.du_dt);
  CHECK(a.rates.dh_dt == b.rates.dh_dt);
  CHECK(a.div_v == b.div_v);
  CHECK(a.dt_allowed == b.dt_allowed);
  CHECK(a.boundary_force == b.boundary_force);
}

// Runs the scene, keeping a copy of every completed step; returns the last
// one and what on_failure got, and the error's message.
struct Failure {
  Kept last_completed, handed_on;
  std::string message;
  long steps = 0;
};

Failure fail(const Scene& scene) {
  const Snapshot initial = make_initial_snapshot(scene);
  auto sim = make_simulation(scene, initial.particles, 0.0, 0);
  Failure out;
  RunOptions opts;
  opts.t_end = scene.params().t_end;
  opts.on_step = [&](double t, long step) {
    out.last_completed.state = sim->state();
    sim->save_last_pass(out.last_completed.pass);
    out.last_completed.time = t;
    out.last_completed.step = step;
    ++out.steps;
  };
  opts.on_failure = [&](const ParticleState& s, const LastPass& last, double t, long step) {
    out.handed_on = Kept{s, last, t, step};
  };
  try {
    run(*sim, opts);
  } catch (const PhysicsError& e) {
    out.message = e.what();
  }
  return out;
}

}  // namespace

TEST_CASE("a failed step hands on the state it started from bit for bit", "[regression]") {
  // Ten times the stable Courant factor blows each of these up within a few
  // steps (measured: steps 4 to 9); the switch keeps div v of the step
  // before, frozen ends keep particles that the step copies, fixed h the
  // h that it copies. Periodic ends, the gas advected at v = 1 and unequal
  // masses: particles wrap and are sorted in every step, the failing one
  // too, and m, which has one buffer, must come back in the order that
  // step started from.
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"viscosity.switch=cullen-dehnen"}, {"viscosity.switch=morris-monaghan"},
        {"domain.left=frozen", "domain.right=frozen"}, {"domain.left=periodic", "domain.right=periodic"},
        {"domain.left=periodic", "domain.right=periodic", "particles.placement=equal-spacing", "left.v=1",
         "right.v=1"},
        {"sph.h=fixed", "sph.eta=4"}}) {
    std::vector<std::string> keys = {"particles.n=200", "time.courant=3", "time.force=0"};
    keys.insert(keys.end(), extra.begin(), extra.end());
    const Scene scene = Scene::load("sod", keys);
    const Failure f = fail(scene);
    INFO(scene.params().t_end << " " << (extra.empty() ? "" : extra.front()) << ": " << f.message);
    REQUIRE(!f.message.empty());
    REQUIRE(f.steps >= 2);
    // The advected case sorted: m is no longer in the initial order.
    // (That its failing step sorts too was seen by mutation: without the
    // old-order copy of m, permute(), this case fails on m.)
    if (scene.params().left.v != 0.0)
      CHECK(f.handed_on.state.m != make_initial_snapshot(scene).particles.m);
    CHECK(f.handed_on.time == f.last_completed.time);
    CHECK(f.handed_on.step == f.last_completed.step);
    check_same(f.handed_on.state, f.last_completed.state);
    check_same(f.handed_on.pass, f.last_completed.pass);

    // Restarted from what was handed on, the run takes the same step and
    // fails the same way.
    auto again = make_simulation(scene, f.handed_on.state, f.handed_on.time, f.handed_on.step, 1, f.handed_on.pass);
    RunOptions opts;
    opts.t_end = scene.params().t_end;
    std::string message;
    try {
      run(*again, opts);
    } catch (const PhysicsError& e) {
      message = e.what();
    }
    CHECK(message == f.message);
  }
}

TEST_CASE("a lent last pass is the saved one and leaves the run as it was", "[regression]") {
  // with_last_pass lends the rates to an output instead of copying them:
  // the output sees what save_last_pass gives, and the steps after are
  // those of a run that lent nothing, bit for bit.
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, {"viscosity.switch=cullen-dehnen"}, {"sph.h=fixed", "sph.eta=4"}}) {
    std::vector<std::string> keys = {"particles.n=200"};
    keys.insert(keys.end(), extra.begin(), extra.end());
    const Scene scene = Scene::load("sod", keys);
    INFO((extra.empty() ? "default" : extra.front()));
    const Snapshot initial = make_initial_snapshot(scene);
    auto lending = make_simulation(scene, initial.particles, 0.0, 0);
    auto other = make_simulation(scene, initial.particles, 0.0, 0);
    RunOptions opts;
    opts.t_end = 0.02;
    run(*lending, opts);
    run(*other, opts);
    LastPass saved;
    lending->save_last_pass(saved);
    REQUIRE(!saved.empty());
    int calls = 0;
    lending->with_last_pass([&](const LastPass& lent) {
      check_same(lent, saved);
      ++calls;
    });
    CHECK(calls == 1);
    LastPass after;
    lending->save_last_pass(after);
    check_same(after, saved);
    opts.t_end = 0.04;
    run(*lending, opts);
    run(*other, opts);
    check_same(lending->state(), other->state());
  }
}

TEST_CASE("particles that overtake in a step are sorted, at a joint of the drift's blocks and inside one",
          "[regression]") {
  // The drift's pass checks the order of each block of kStepBlock (32)
  // particles, and the step the joints between blocks (sph_scheme.hpp).
  // Two particles of gas otherwise at rest approach each other at v = 1
  // and -1: 31 and 32 sit either side of a joint, 40 and 41 inside a block
  // the vector path takes, 196 and 197 in the last, short one (200 = 6 x 32
  // + 8), which the scalar loop takes. Without viscosity nothing slows
  // them: each moves by the spacing, so they trade places, which only the
  // sort puts back in x order.
  for (const std::size_t a : {std::size_t{31}, std::size_t{40}, std::size_t{196}}) {
    for (const int threads : {1, 2}) {
      INFO("particles " << a << " and " << a + 1 << ", " << threads << " threads");
      const Scene scene = Scene::load(
          "sod", {"particles.n=200", "right.rho=1", "right.p=1", "viscosity.form=none", "conductivity.form=none"});
      ParticleState s = make_initial_snapshot(scene).particles;
      const double spacing = s.x[a + 1] - s.x[a];
      REQUIRE(spacing > 0.0);
      s.v[a] = 1.0;
      s.v[a + 1] = -1.0;
      auto sim = make_simulation(scene, s, 0.0, 0, ThreadSetting(threads, true));
      sim->prepare();
      sim->step(spacing);
      const ParticleState& after = sim->state();
      CHECK(std::is_sorted(after.x.begin(), after.x.end()));
      // The particle that moved left is now the left one of the two.
      CHECK(after.v[a] < 0.0);
      CHECK(after.v[a + 1] > 0.0);
    }
  }
}

TEST_CASE("a position that the drift makes not finite stops the step, naming the first such particle",
          "[regression]") {
  // A restart's last pass with NaN in dv_dt of particles a and a + 3:
  // the first kick makes their v NaN, the drift their x. The drift's pass
  // flags the block (its vector path: 5 in the first block, 40 inside the
  // second; the scalar loop: 196 in the last, short one of 200 = 6 x 32 +
  // 8), the scalar recheck finds the first, and the step fails there.
  for (const std::size_t a : {std::size_t{5}, std::size_t{40}, std::size_t{196}}) {
    for (const int threads : {1, 2}) {
      INFO("particle " << a << ", " << threads << " threads");
      const Scene scene = Scene::load("sod", {"particles.n=200"});
      const ParticleState s = make_initial_snapshot(scene).particles;
      const std::size_t n = s.size();
      LastPass last;
      last.rates.dv_dt.assign(n, 0.0);
      last.rates.du_dt.assign(n, 0.0);
      last.rates.dh_dt.assign(n, 0.0);
      last.rates.dv_dt[a] = std::numeric_limits<double>::quiet_NaN();
      last.rates.dv_dt[a + 3] = std::numeric_limits<double>::quiet_NaN();
      last.dt_allowed = 1e-4;
      auto sim = make_simulation(scene, s, 0.0, 0, ThreadSetting(threads, true), last);
      sim->prepare();
      try {
        sim->step(1e-4);
        FAIL("the step did not fail");
      } catch (const PhysicsError& e) {
        CHECK(e.particle() == static_cast<long>(a));
        CHECK(std::string(e.what()).find("position is not finite") != std::string::npos);
      }
    }
  }
}
