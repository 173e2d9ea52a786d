// The step's per-particle passes over blocks of kStepBlock moving
// particles: the first kick and the drift, fill_fluid's predictor and
// equation of state, the second kick, and the checks after each. Each is a
// loop of fixed length over arrays that cannot overlap, with the checks
// counted instead of returned from, which GCC vectorises: two lanes in the
// baseline build, four in an x86-64-v3 version chosen at start-up
// (step_blocks.cpp). The expressions are the scalar ones (Leapfrog,
// IdealGas, predicted_h), so the blocks and the scalar loops that take the
// rest (a block holding a frozen particle, the last, short one) give the
// same bits. A block's count is 0 if every check passed; otherwise the
// caller finds the first bad particle with its scalar checks.
#pragma once

#include <cstddef>

namespace sphtube {

inline constexpr std::size_t kStepBlock = 32;

// The first kick and the drift (Leapfrog::kick_drift) of a block, from the
// step's starting state and rates into the new state; with dh_dt, h gets
// the density solve's start (predicted_h), without it h is copied.
struct DriftBlock {
  const double *x, *v, *u, *h, *dv_dt, *du_dt, *dh_dt;
  double *x_out, *v_out, *u_out, *h_out;
};
void kick_drift_block(const DriftBlock& b, double dt) noexcept;

// fill_fluid for a block: the predicted v and u (Leapfrog::predicted), p
// and cs of the equation of state, h, 1/h, rho and Omega, from the state
// (and the step's first rates) into the fluid's arrays. Counts the
// particles whose predicted u is negative or whose rho is not positive
// and finite.
struct PredictBlock {
  const double *v, *u, *h, *rho, *omega, *dv_dt, *du_dt;
  double *v_out, *u_out, *p_out, *cs_out, *h_out, *inv_h_out, *rho_out, *omega_out;
};
double predict_block(const PredictBlock& b, double dt, double gamma) noexcept;

// The second kick (Leapfrog::kick) of a block, in place, then the step's
// checks: x and v finite, u >= 0, rho positive and finite, x within
// [x_lowest, x_highest]. Counts the particles that fail one.
struct KickBlock {
  double *v, *u;
  const double *dv_dt, *du_dt, *x, *rho;
  double x_lowest, x_highest;
};
double kick_block(const KickBlock& b, double dt) noexcept;

// The order check of wrap_and_sort: counts the x[b] that are not finite or
// below x[b - 1], for b in [0, kStepBlock); x[-1] must exist.
double order_block(const double* x) noexcept;

}  // namespace sphtube
