// Particle state of a 1D SPH run, structure of arrays (docs/CODING.md, State).
//
// Glossary, used in every file and in the output columns:
//   x      position                       v      velocity
//   m      mass                           h      smoothing length
//   rho    density (kernel summation)     u      specific internal energy
//   p      pressure                       cs     sound speed
//   omega  grad-h correction term Omega_i (Springel & Hernquist 2002;
//          Price 2012, JCP 231, 759); 1 when h is fixed
//   alpha  per-particle viscosity parameter (empty unless a switch is on)
//   dv_dt, du_dt, dh_dt   rates, kept apart from the state in Rates
//   w, dw_dr              kernel value and radial derivative
//   v_sig                 signal velocity
//   pi_ij                 artificial viscosity of a pair
// Pair quantities end in _i, _j, _ij with dx_ij = x_i - x_j, v_ij = v_i - v_j.
#pragma once

#include <cstddef>
#include <vector>

namespace sphtube {

struct ParticleState {
  std::vector<double> x, v, m, h, rho, u, p, cs, omega;
  std::vector<double> alpha;  // empty unless the scene enables a viscosity switch

  std::size_t size() const noexcept { return x.size(); }
  void resize(std::size_t n) {
    for (auto* field : {&x, &v, &m, &h, &rho, &u, &p, &cs, &omega}) field->resize(n);
  }
};

struct Rates {
  std::vector<double> dv_dt, du_dt, dh_dt;
  void resize(std::size_t n) {
    dv_dt.assign(n, 0.0);
    du_dt.assign(n, 0.0);
    dh_dt.assign(n, 0.0);
  }
};

// What a step reads of the force pass before it besides the particle state:
// the rates of the first kick and of the predictor, the step the stability
// conditions allow, the force of the ends, and the div v of a switch that
// takes d(div v)/dt from two passes. The pass ran on predicted v and u, so
// none of it can be recomputed from a snapshot's state: a snapshot carries
// it, and a run restarted from it takes the steps the run would have taken
// (docs/INTERFACES.md, Restart). Empty after init, which ran no step.
struct LastPass {
  Rates rates;                 // dh_dt empty with a fixed h
  std::vector<double> div_v;   // empty unless a switch reads d(div v)/dt
  double dt_allowed = 0.0;
  double boundary_force = 0.0;
  bool empty() const noexcept { return rates.dv_dt.empty(); }
};

}  // namespace sphtube
