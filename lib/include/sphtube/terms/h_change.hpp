// How far h may move in one go: the bound of a Newton step of the density
// solve (summation_density.hpp) and of the start a step gives it. In a
// header of its own so that the step's blocks (lib/src/scheme/step_blocks.cpp)
// take the start's expression without summation_density.hpp, which clang 14
// (the fuzz build compiles step_blocks.cpp) cannot compile.
#pragma once

#include <algorithm>

namespace sphtube {

// A Newton step changes h by at most this factor, which keeps it positive and
// inside the ghost layer (kGhostMargin in lib/src/scheme/sph_scheme.hpp
// widens the layer by it).
inline constexpr double kMaxHChange = 1.5;

// The start of a step's density solve, h + dt dh/dt, kept within a Newton
// step (AdaptiveSmoothing::predict).
inline double predicted_h(double h, double dt, double dh_dt) noexcept {
  return std::clamp(h + dt * dh_dt, h / kMaxHChange, h * kMaxHChange);
}

}  // namespace sphtube
