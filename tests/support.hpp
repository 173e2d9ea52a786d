// Helpers shared by the test files.
#pragma once

#include <spdlog/spdlog.h>

#include <string>
#include <vector>

#include "sphtube/init.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube::test {

struct RunResult {
  Snapshot initial;
  Snapshot snapshot;
  RunReport report;
  double boundary_impulse = 0.0;
};

// init and run a scene to its t_end through the library, as the CLI does.
inline RunResult run_scene(const Scene& scene, int threads = 1) {
  RunResult result;
  result.initial = make_initial_snapshot(scene);
  result.snapshot = result.initial;
  // Every step on all the threads, which the tests compare with one.
  auto sim = make_simulation(scene, result.snapshot.particles, 0.0, 0, ThreadSetting(threads, true));
  RunOptions opts;
  opts.t_end = scene.params().t_end;
  opts.on_output = [&](const ParticleState& s, double t, long step) {
    result.snapshot.particles = s;
    result.snapshot.time = t;
    result.snapshot.step = step;
  };
  result.report = run(*sim, opts);
  result.boundary_impulse = sim->boundary_impulse();
  return result;
}

inline RunResult run_scene(const std::string& name, const std::vector<std::string>& overrides, int threads = 1) {
  return run_scene(Scene::load(name, overrides), threads);
}

}  // namespace sphtube::test
