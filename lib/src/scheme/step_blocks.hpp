// The step's per-particle passes over blocks of kStepBlock particles: the
// first kick and the drift with the new positions' order check and the
// largest new h, fill_fluid's predictor and equation of state, the second
// kick with the step's checks, and wrap_and_sort's order check where
// periodic ends wrap x after the drift. Each is a loop of fixed length
// over arrays that cannot overlap, with the checks counted instead of
// returned from, which GCC vectorises (step_blocks.cpp): built by GCC for
// x86-64, in a baseline version (two doubles a vector) and an x86-64-v3
// one (four), the fastest that the processor runs chosen at the first
// call. The expressions are the scalar ones (Leapfrog, IdealGas,
// predicted_h), so the blocks and the scalar loops that take the rest give
// the same bits. The callers take the scalar
// loop for a block that holds a frozen particle, for the last, short one,
// for wrap_and_sort's first (no x[-1]), and again for a block whose count
// is not 0, to name the first bad particle with their scalar checks; the
// drift's caller checks the joints between its blocks.
#pragma once

#include <cstddef>
#include <span>

namespace sphtube {

// Four vectors of four (x86-64-v3) a loop, as the density's blocks
// (kDensityBlock); short enough that a block the scalar loop takes, at a
// frozen end or the last, costs little.
inline constexpr std::size_t kStepBlock = 32;

// The first kick and the drift (Leapfrog::kick_drift) of a block, from the
// step's starting state and rates into the new state; with dh_dt, h gets
// the density solve's start (predicted_h), without it h is copied. Then
// the order check of the block's own new positions: counts the x_out[b]
// that are not finite, and those below x_out[b - 1] for b >= 1 (the first
// against the block before is the caller's, which has it only once that
// block is drifted too). h_max becomes the larger of itself and the
// block's largest new h, folded as SphScheme::max_h() folds it.
struct DriftBlock {
  const double *x, *v, *u, *h, *dv_dt, *du_dt, *dh_dt;
  double *x_out, *v_out, *u_out, *h_out;
};
double kick_drift_block(const DriftBlock& b, double dt, double& h_max) noexcept;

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

// The order check of wrap_and_sort where periodic ends wrap x after the
// drift: counts the x[b] that are not finite or below x[b - 1], for b in
// [0, kStepBlock); x[-1] must exist.
double order_block(const double* x) noexcept;

// The four blocks of one version, for the tests to check each.
struct StepBlockVersion {
  const char* name;
  double (*kick_drift)(const DriftBlock&, double, double&) noexcept;
  double (*predict)(const PredictBlock&, double, double) noexcept;
  double (*kick)(const KickBlock&, double) noexcept;
  double (*order)(const double*) noexcept;
};
// The versions this build has that the processor runs, the fastest (the
// one the functions above call) first.
std::span<const StepBlockVersion> step_block_versions() noexcept;

}  // namespace sphtube
