// Kick-drift-kick leapfrog with a global step (Verlet 1967, Phys. Rev. 159,
// 98; in SPH e.g. Springel 2005, MNRAS 364, 1105), apart from the scheme
// that supplies the rates:
//   v(1/2) = v + dt/2 dv_dt,   u(1/2) = u + dt/2 du_dt,   x' = x + dt v(1/2)
//   rates at x' and the predicted v' = v(1/2) + dt/2 dv_dt, u' likewise
//   v' = v(1/2) + dt/2 dv_dt', u' = u(1/2) + dt/2 du_dt'
// Second order in dt and time-reversible for forces of x alone.
#pragma once

#include <cstddef>

#include "sphtube/state.hpp"

namespace sphtube {

struct Leapfrog {
  // The first kick and the drift of particle i, from the state `from` (and
  // its rates) into `to`: the scheme keeps the state a step starts from.
  static void kick_drift(const ParticleState& from, const Rates& r, ParticleState& to, std::size_t i,
                         double dt) noexcept {
    to.v[i] = from.v[i] + 0.5 * dt * r.dv_dt[i];
    to.u[i] = from.u[i] + 0.5 * dt * r.du_dt[i];
    to.x[i] = from.x[i] + dt * to.v[i];
  }
  // The second kick, with the rates of the new positions.
  static void kick(ParticleState& s, const Rates& r, std::size_t i, double dt) noexcept {
    s.v[i] += 0.5 * dt * r.dv_dt[i];
    s.u[i] += 0.5 * dt * r.du_dt[i];
  }
  // What the force evaluation after the drift sees of a half-step value y:
  // y(1/2) + dt/2 dy/dt (dt = 0 before the first step).
  static double predicted(double y_half, double rate, double dt) noexcept { return y_half + 0.5 * dt * rate; }
};

}  // namespace sphtube
