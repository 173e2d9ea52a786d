// The step's vectorised blocks (step_blocks.hpp). Each public function
// hands its arrays to an always-inlined loop as __restrict parameters:
// GCC at -O2 vectorises only a loop it need not guard with run-time
// overlap checks, and a fixed trip count leaves no scalar remainder. A
// check is counted in a double (0 or 1 per test, so the sum is exact in
// any order): GCC 12 vectorises no reduction of a bool. Compiled with the
// schemes' flags (lib/CMakeLists.txt): no contraction into fused
// multiply-adds, which the x86-64-v3 version could otherwise use, and
// -fno-math-errno, without which sqrt is a call per particle.
#include "scheme/step_blocks.hpp"

#include <cmath>

#include "scheme/leapfrog.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/terms/summation_density.hpp"

// GCC's function multiversioning, on x86-64 alone (as the banded density
// sums, summation_density.hpp); clang (the fuzz build, which runs no
// scheme) and other processors take the one version.
#if defined(__x86_64__) && !defined(__clang__)
#define SPHTUBE_STEP_CLONES [[gnu::target_clones("default", "arch=x86-64-v3")]]
#else
#define SPHTUBE_STEP_CLONES
#endif

namespace sphtube {
namespace {

constexpr std::size_t kB = kStepBlock;

// 1.0 where a check fails.
[[gnu::always_inline]] inline double failed(bool ok) noexcept { return ok ? 0.0 : 1.0; }

[[gnu::always_inline]] inline void kick_drift_loop(double dt, const double* __restrict x, const double* __restrict v,
                                                   const double* __restrict u, const double* __restrict h,
                                                   const double* __restrict dv_dt, const double* __restrict du_dt,
                                                   const double* __restrict dh_dt, double* __restrict x_out,
                                                   double* __restrict v_out, double* __restrict u_out,
                                                   double* __restrict h_out) noexcept {
  for (std::size_t b = 0; b < kB; ++b) {
    const double v_half = Leapfrog::kicked(v[b], dv_dt[b], dt);
    v_out[b] = v_half;
    u_out[b] = Leapfrog::kicked(u[b], du_dt[b], dt);
    x_out[b] = Leapfrog::drifted(x[b], v_half, dt);
  }
  if (dh_dt == nullptr) {
    for (std::size_t b = 0; b < kB; ++b) h_out[b] = h[b];
    return;
  }
  for (std::size_t b = 0; b < kB; ++b) h_out[b] = predicted_h(h[b], dt, dh_dt[b]);
}

[[gnu::always_inline]] inline double predict_loop(double dt, IdealGas eos, const double* __restrict v,
                                                  const double* __restrict u, const double* __restrict h,
                                                  const double* __restrict rho, const double* __restrict omega,
                                                  const double* __restrict dv_dt, const double* __restrict du_dt,
                                                  double* __restrict v_out, double* __restrict u_out,
                                                  double* __restrict p_out, double* __restrict cs_out,
                                                  double* __restrict h_out, double* __restrict inv_h_out,
                                                  double* __restrict rho_out, double* __restrict omega_out) noexcept {
  double bad = 0.0;
  for (std::size_t b = 0; b < kB; ++b) {
    const double u_b = Leapfrog::predicted(u[b], du_dt[b], dt);
    const double rho_b = rho[b];
    bad += failed(u_b >= 0.0) + failed(rho_b > 0.0) + failed(std::isfinite(rho_b));
    const double p = eos.pressure(rho_b, u_b);
    u_out[b] = u_b;
    p_out[b] = p;
    cs_out[b] = eos.sound_speed(rho_b, p);
    v_out[b] = Leapfrog::predicted(v[b], dv_dt[b], dt);
    h_out[b] = h[b];
    inv_h_out[b] = 1.0 / h[b];
    rho_out[b] = rho_b;
    omega_out[b] = omega[b];
  }
  return bad;
}

[[gnu::always_inline]] inline double kick_loop(double dt, double x_lowest, double x_highest, double* __restrict v,
                                               double* __restrict u, const double* __restrict dv_dt,
                                               const double* __restrict du_dt, const double* __restrict x,
                                               const double* __restrict rho) noexcept {
  double bad = 0.0;
  for (std::size_t b = 0; b < kB; ++b) {
    const double v_b = Leapfrog::kicked(v[b], dv_dt[b], dt);
    const double u_b = Leapfrog::kicked(u[b], du_dt[b], dt);
    v[b] = v_b;
    u[b] = u_b;
    const double x_b = x[b], rho_b = rho[b];
    bad += failed(std::isfinite(x_b)) + failed(std::isfinite(v_b)) + failed(u_b >= 0.0) + failed(rho_b > 0.0) +
           failed(std::isfinite(rho_b)) + failed(!(x_b < x_lowest)) + failed(!(x_b > x_highest));
  }
  return bad;
}

}  // namespace

SPHTUBE_STEP_CLONES void kick_drift_block(const DriftBlock& b, double dt) noexcept {
  kick_drift_loop(dt, b.x, b.v, b.u, b.h, b.dv_dt, b.du_dt, b.dh_dt, b.x_out, b.v_out, b.u_out, b.h_out);
}

SPHTUBE_STEP_CLONES double predict_block(const PredictBlock& b, double dt, double gamma) noexcept {
  return predict_loop(dt, IdealGas{gamma}, b.v, b.u, b.h, b.rho, b.omega, b.dv_dt, b.du_dt, b.v_out, b.u_out,
                      b.p_out, b.cs_out, b.h_out, b.inv_h_out, b.rho_out, b.omega_out);
}

SPHTUBE_STEP_CLONES double kick_block(const KickBlock& b, double dt) noexcept {
  return kick_loop(dt, b.x_lowest, b.x_highest, b.v, b.u, b.dv_dt, b.du_dt, b.x, b.rho);
}

SPHTUBE_STEP_CLONES double order_block(const double* x) noexcept {
  double bad = 0.0;
  for (std::size_t b = 0; b < kB; ++b) bad += failed(std::isfinite(x[b])) + failed(x[b] >= x[b - 1]);
  return bad;
}

}  // namespace sphtube
