// Initial particles for a scene.
#pragma once

#include <string>
#include <vector>

#include "sphtube/scene.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube {

// Particles on a lattice on each side of x0 with the jump exactly at x0
// (cell-centred: no particle on x0). Masses carry the lattice density
// factor, so the summation density equals the intended density away from the
// jump. rho holds the intended density, h its matching smoothing length.
ParticleState place_particles(const SceneParams& scene);

// One line for each state of the scene that place_particles gives fewer
// particles than one kernel support spans (a light side of a large density
// ratio, with equal masses): its density is never resolved. Empty for a
// scene with smoothed jumps.
std::vector<std::string> placement_warnings(const SceneParams& scene);

// The placed particles with densities, smoothing lengths, pressures and sound
// speeds from the kernel summation of the scene's scheme, at t = 0.
Snapshot make_initial_snapshot(const Scene& scene);

}  // namespace sphtube
