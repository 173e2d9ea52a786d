// The step's vectorised blocks (step_blocks.hpp). Each version's functions
// hand their arrays to an always-inlined loop as __restrict parameters:
// GCC at -O2 vectorises only a loop it need not guard with run-time
// overlap checks, and a fixed trip count leaves no scalar remainder. A
// check is counted in a double (0 or 1 per test, so the sum is exact in
// any order): GCC 12 vectorises no reduction of a bool. Compiled with the
// schemes' flags (lib/CMakeLists.txt): no contraction into fused
// multiply-adds, which the x86-64-v3 version could otherwise use, and
// -fno-math-errno, without which sqrt is a conditional call that keeps
// the loop scalar.
#include "scheme/step_blocks.hpp"

#include <algorithm>
#include <cmath>

#include "scheme/leapfrog.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/terms/h_change.hpp"

// An x86-64-v3 version beside the baseline one where GCC can build it for
// x86-64 (the `target` attribute); clang, which builds this file for the
// fuzz targets (they run no scheme), and other processors have the one.
#if defined(__x86_64__) && !defined(__clang__)
#define SPHTUBE_STEP_V3 1
#else
#define SPHTUBE_STEP_V3 0
#endif

namespace sphtube {
namespace {

constexpr std::size_t kB = kStepBlock;

// 1.0 where a check fails.
[[gnu::always_inline]] inline double failed(bool ok) noexcept { return ok ? 0.0 : 1.0; }

[[gnu::always_inline]] inline double kick_drift_loop(double dt, const double* __restrict x, const double* __restrict v,
                                                     const double* __restrict u, const double* __restrict h,
                                                     const double* __restrict dv_dt, const double* __restrict du_dt,
                                                     const double* __restrict dh_dt, double* __restrict x_out,
                                                     double* __restrict v_out, double* __restrict u_out,
                                                     double* __restrict h_out, double& h_max) noexcept {
  for (std::size_t b = 0; b < kB; ++b) {
    const double v_half = Leapfrog::kicked(v[b], dv_dt[b], dt);
    v_out[b] = v_half;
    u_out[b] = Leapfrog::kicked(u[b], du_dt[b], dt);
    x_out[b] = Leapfrog::drifted(x[b], v_half, dt);
  }
  if (dh_dt == nullptr)
    for (std::size_t b = 0; b < kB; ++b) h_out[b] = h[b];
  else
    for (std::size_t b = 0; b < kB; ++b) h_out[b] = predicted_h(h[b], dt, dh_dt[b]);
  // The largest h as SphScheme::max_h() folds it, std::max(most, h): a
  // NaN h is passed over, since `most` never is one. Scalar: GCC 12
  // vectorises no max reduction of doubles (four lanes by hand it kept
  // scalar too, and they cost more).
  double most = h_max;
  for (std::size_t b = 0; b < kB; ++b) most = std::max(most, h_out[b]);
  h_max = most;
  double bad = 0.0;
  for (std::size_t b = 0; b < kB; ++b) bad += failed(std::isfinite(x_out[b]));
  for (std::size_t b = 1; b < kB; ++b) bad += failed(x_out[b] >= x_out[b - 1]);
  return bad;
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
    const double u_predicted = Leapfrog::predicted(u[b], du_dt[b], dt);
    const double density = rho[b];
    bad += failed(u_predicted >= 0.0) + failed(density > 0.0) + failed(std::isfinite(density));
    const double p = eos.pressure(density, u_predicted);
    u_out[b] = u_predicted;
    p_out[b] = p;
    cs_out[b] = eos.sound_speed(density, p);
    v_out[b] = Leapfrog::predicted(v[b], dv_dt[b], dt);
    h_out[b] = h[b];
    inv_h_out[b] = 1.0 / h[b];
    rho_out[b] = density;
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
    const double v_kicked = Leapfrog::kicked(v[b], dv_dt[b], dt);
    const double u_kicked = Leapfrog::kicked(u[b], du_dt[b], dt);
    v[b] = v_kicked;
    u[b] = u_kicked;
    const double position = x[b], density = rho[b];
    bad += failed(std::isfinite(position)) + failed(std::isfinite(v_kicked)) + failed(u_kicked >= 0.0) +
           failed(density > 0.0) + failed(std::isfinite(density)) + failed(!(position < x_lowest)) +
           failed(!(position > x_highest));
  }
  return bad;
}

[[gnu::always_inline]] inline double order_loop(const double* __restrict x, const double* __restrict before) noexcept {
  double bad = 0.0;
  for (std::size_t b = 0; b < kB; ++b) bad += failed(std::isfinite(x[b])) + failed(x[b] >= before[b]);
  return bad;
}

// Each version's four functions: the same loops, compiled for its level.
double kick_drift_baseline(const DriftBlock& b, double dt, double& h_max) noexcept {
  return kick_drift_loop(dt, b.x, b.v, b.u, b.h, b.dv_dt, b.du_dt, b.dh_dt, b.x_out, b.v_out, b.u_out, b.h_out,
                         h_max);
}
double predict_baseline(const PredictBlock& b, double dt, double gamma) noexcept {
  return predict_loop(dt, IdealGas{gamma}, b.v, b.u, b.h, b.rho, b.omega, b.dv_dt, b.du_dt, b.v_out, b.u_out,
                      b.p_out, b.cs_out, b.h_out, b.inv_h_out, b.rho_out, b.omega_out);
}
double kick_baseline(const KickBlock& b, double dt) noexcept {
  return kick_loop(dt, b.x_lowest, b.x_highest, b.v, b.u, b.dv_dt, b.du_dt, b.x, b.rho);
}
// x[-1] is read as before[0]: x - 1 is inside the caller's array.
double order_baseline(const double* x) noexcept { return order_loop(x, x - 1); }

#if SPHTUBE_STEP_V3
[[gnu::target("arch=x86-64-v3")]] double kick_drift_v3(const DriftBlock& b, double dt, double& h_max) noexcept {
  return kick_drift_loop(dt, b.x, b.v, b.u, b.h, b.dv_dt, b.du_dt, b.dh_dt, b.x_out, b.v_out, b.u_out, b.h_out,
                         h_max);
}
[[gnu::target("arch=x86-64-v3")]] double predict_v3(const PredictBlock& b, double dt, double gamma) noexcept {
  return predict_loop(dt, IdealGas{gamma}, b.v, b.u, b.h, b.rho, b.omega, b.dv_dt, b.du_dt, b.v_out, b.u_out,
                      b.p_out, b.cs_out, b.h_out, b.inv_h_out, b.rho_out, b.omega_out);
}
[[gnu::target("arch=x86-64-v3")]] double kick_v3(const KickBlock& b, double dt) noexcept {
  return kick_loop(dt, b.x_lowest, b.x_highest, b.v, b.u, b.dv_dt, b.du_dt, b.x, b.rho);
}
[[gnu::target("arch=x86-64-v3")]] double order_v3(const double* x) noexcept { return order_loop(x, x - 1); }
#endif

const StepBlockVersion kVersions[] = {
#if SPHTUBE_STEP_V3
    {"x86-64-v3", kick_drift_v3, predict_v3, kick_v3, order_v3},
#endif
    {"baseline", kick_drift_baseline, predict_baseline, kick_baseline, order_baseline},
};

}  // namespace

std::span<const StepBlockVersion> step_block_versions() noexcept {
  static const std::span<const StepBlockVersion> runnable = [] {
    const std::span<const StepBlockVersion> all(kVersions);
#if SPHTUBE_STEP_V3
    __builtin_cpu_init();
    if (!__builtin_cpu_supports("x86-64-v3")) return all.subspan(1);
#endif
    return all;
  }();
  return runnable;
}

namespace {
// Chosen when the program starts (no test of a guard at each call).
const StepBlockVersion& chosen = step_block_versions().front();
}  // namespace

double kick_drift_block(const DriftBlock& b, double dt, double& h_max) noexcept {
  return chosen.kick_drift(b, dt, h_max);
}
double predict_block(const PredictBlock& b, double dt, double gamma) noexcept { return chosen.predict(b, dt, gamma); }
double kick_block(const KickBlock& b, double dt) noexcept { return chosen.kick(b, dt); }
double order_block(const double* x) noexcept { return chosen.order(x); }

}  // namespace sphtube
