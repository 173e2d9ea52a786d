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
  // A half kick of y by its rate, y + dt/2 dy/dt, and the drift x + dt v:
  // the expressions of every update below and of their vectorised blocks
  // (step_blocks.cpp), so that both give the same bits.
  static double kicked(double y, double rate, double dt) noexcept { return y + 0.5 * dt * rate; }
  static double drifted(double x, double v, double dt) noexcept { return x + dt * v; }
  // The first kick and the drift of particle i, from the state `from` (and
  // its rates) into `to`: the scheme keeps the state a step starts from.
  static void kick_drift(const ParticleState& from, const Rates& r, ParticleState& to, std::size_t i,
                         double dt) noexcept {
    to.v[i] = kicked(from.v[i], r.dv_dt[i], dt);
    to.u[i] = kicked(from.u[i], r.du_dt[i], dt);
    to.x[i] = drifted(from.x[i], to.v[i], dt);
  }
  // The second kick, with the rates of the new positions.
  static void kick(ParticleState& s, const Rates& r, std::size_t i, double dt) noexcept {
    s.v[i] = kicked(s.v[i], r.dv_dt[i], dt);
    s.u[i] = kicked(s.u[i], r.du_dt[i], dt);
  }
  // What the force evaluation after the drift sees of a half-step value y:
  // y(1/2) + dt/2 dy/dt (dt = 0 before the first step).
  static double predicted(double y_half, double rate, double dt) noexcept { return kicked(y_half, rate, dt); }
};

}  // namespace sphtube
