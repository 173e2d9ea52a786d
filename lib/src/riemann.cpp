// Exact Riemann solver for the 1D Euler equations of an ideal gas,
// p = (gamma - 1) rho u, following Toro (2009), "Riemann Solvers and Numerical
// Methods for Fluid Dynamics", 3rd ed., Springer, chapter 4:
//   1. p_star is the root of f(p) = f_L(p) + f_R(p) + (v_R - v_L) = 0, eq. (4.5),
//      with f_L, f_R from eqs. (4.6), (4.7) and the constants A_K, B_K of (4.8).
//      f is increasing and concave (section 4.3.1). Newton's iteration is
//      kept inside a sign-change bracket [p_lo, p_hi] and falls back to
//      bisection when a step leaves it or stops shrinking, so it converges
//      for any valid data; it stops on Toro's relative change criterion or
//      when f is zero to round-off.
//   2. Initial guess, section 4.3.2: the two-rarefaction value (4.46) when
//      f(min(p_L, p_R)) >= 0 (both waves rarefactions: then it is exact),
//      otherwise the two-shock value built on the PVRS value (4.47).
//   3. v_star from eq. (4.9); star densities, wave speeds and the fans from
//      sections 4.4 and 4.5 (shock relations, isentropic law, Riemann
//      invariants across a fan).
//   4. Vacuum, section 4.6: vacuum on the right, on the left, or generated
//      between two rarefactions when the pressure positivity condition
//      (Delta v)_crit = 2 a_L / (gamma - 1) + 2 a_R / (gamma - 1) > v_R - v_L
//      fails.
// Equation numbers (4.5), (4.9), (4.46), (4.47) were cross-checked against
// public codes that cite the 3rd edition; (4.6)-(4.8) are the standard
// numbering of Proposition 4.1. Formulas whose equation number could not be
// checked are cited by section only.
#include "sphtube/riemann.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sphtube/eos.hpp"
#include "sphtube/error.hpp"

namespace sphtube::riemann {
namespace {

// Newton stops when the relative change 2 |p_k - p_(k-1)| / (p_k + p_(k-1))
// falls below this (Toro's CHA criterion, section 4.3.2); about 45 machine
// epsilons, above the round-off floor of f, 100 times tighter than 1e-12.
constexpr double kPressureRelTolerance = 1.0e-14;
// Hard cap on Newton/bisection passes, a backstop: each pass either bisects
// the bracket (geometrically while it spans decades) or takes a Newton step
// at most half the step before last, so convergence is at worst geometric;
// the worst count measured over the unit tests' random sweeps is 12.
constexpr int kMaxIterations = 200;
// p_hi is doubled until f(p_hi) > 0; 2^2100 spans the double range.
// f is taken as zero when |f| <= this many eps times |f_L| + |f_R| + |dv|,
// the round-off of its sum (each term is accurate to about 1 ulp).
constexpr double kNoiseUlps = 4.0;
constexpr int kMaxBracketDoublings = 2100;
// Above this ratio p_hi / p_lo bisect geometrically (the root may be many
// decades below p_hi); below it the arithmetic midpoint is as good.
constexpr double kGeometricBisectionRatio = 4.0;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Gas-dependent constants, computed once per solver (nothing is global).
struct GammaConstants {
  explicit GammaConstants(double g)
      : gamma(g), gm1(g - 1.0), gp1(g + 1.0), z((g - 1.0) / (2.0 * g)), shock_b_factor((g - 1.0) / (g + 1.0)) {}
  double gamma;
  double gm1;             // gamma - 1
  double gp1;             // gamma + 1
  double z;               // (gamma - 1) / (2 gamma), exponent of rarefaction laws
  double shock_b_factor;  // (gamma - 1) / (gamma + 1), B_K = this * p_K, eq. (4.8)
};

double sound_speed(const State& s, double gamma) noexcept { return IdealGas{gamma}.sound_speed(s.rho, s.p); }

struct PressureFunctionValue {
  double f;      // f_K(p)
  double slope;  // f_K'(p)
};

// f_K(p), Toro (2009) eqs. (4.6)-(4.8), and its derivative (section 4.3.1):
//   shock (p > p_K):       f_K = (p - p_K) sqrt(A_K / (p + B_K)),
//                          f_K' = sqrt(A_K / (B_K + p)) (1 - (p - p_K) / (2 (B_K + p)))
//   rarefaction (p <= p_K): f_K = 2 a_K / (gamma - 1) ((p / p_K)^z - 1),
//                          f_K' = (p / p_K)^(-(gamma + 1) / (2 gamma)) / (rho_K a_K)
//   A_K = 2 / ((gamma + 1) rho_K), B_K = (gamma - 1) / (gamma + 1) p_K.
PressureFunctionValue pressure_function(double p, const State& k, double a_k, const GammaConstants& g) noexcept {
  if (p > k.p) {
    const double a_coef = 2.0 / (g.gp1 * k.rho);
    const double b_coef = g.shock_b_factor * k.p;
    const double root = std::sqrt(a_coef / (p + b_coef));
    return {(p - k.p) * root, root * (1.0 - (p - k.p) / (2.0 * (b_coef + p)))};
  }
  // (p / p_K)^z - 1 as expm1(z ln(p / p_K)): z -> 0 as gamma -> 1, and the
  // plain difference would lose log10(1/z) digits to cancellation.
  const double ratio = p / k.p;
  return {2.0 * a_k / g.gm1 * std::expm1(g.z * std::log(ratio)),
          std::pow(ratio, -g.gp1 / (2.0 * g.gamma)) / (k.rho * a_k)};
}

// "riemann: <what> (got <value>)", the value printed round-trip exact.
std::string describe(const std::string& what, double value) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "riemann: " << what << " (got " << value << ")";
  return out.str();
}

// Validates one side ("left" or "right"); returns true if it is vacuum.
bool check_state(const State& s, const std::string& side, double gamma) {
  if (!std::isfinite(s.rho)) throw ConfigError(describe(side + " density must be finite", s.rho));
  if (!std::isfinite(s.v)) throw ConfigError(describe(side + " velocity must be finite", s.v));
  if (!std::isfinite(s.p)) throw ConfigError(describe(side + " pressure must be finite", s.p));
  if (s.rho < 0.0) throw ConfigError(describe(side + " density must be >= 0", s.rho));
  if (s.p < 0.0) throw ConfigError(describe(side + " pressure must be >= 0", s.p));
  if (s.rho == 0.0) {
    if (s.p > 0.0) {
      throw ConfigError(describe(side + " pressure must be 0 where the density is 0 (vacuum)", s.p));
    }
    return true;
  }
  if (s.p == 0.0) {
    throw ConfigError(describe(side + " pressure is 0 with density > 0: a cold gas has no sound speed; give "
                                      "p > 0, or rho = 0 and p = 0 for vacuum; density",
                               s.rho));
  }
  if (!std::isfinite(sound_speed(s, gamma))) {
    throw ConfigError(describe(side + " sound speed sqrt(gamma p / rho) overflows a double; p / rho", s.p / s.rho));
  }
  return false;
}

// p_TR, Toro (2009) eq. (4.46): exact when both waves are rarefactions.
//   p_TR = [(a_L + a_R - (gamma - 1)/2 (v_R - v_L)) / (a_L / p_L^z + a_R / p_R^z)]^(1/z)
double two_rarefaction_pressure(const State& l, const State& r, double a_l, double a_r, const GammaConstants& g) noexcept {
  const double numerator = a_l + a_r - 0.5 * g.gm1 * (r.v - l.v);
  const double denominator = a_l / std::pow(l.p, g.z) + a_r / std::pow(r.p, g.z);
  return std::pow(numerator / denominator, 1.0 / g.z);
}

// p_PV, Toro (2009) eq. (4.47), without its clamp to positive values:
//   p_PV = (p_L + p_R)/2 - (v_R - v_L)(rho_L + rho_R)(a_L + a_R)/8
double pvrs_pressure(const State& l, const State& r, double a_l, double a_r) noexcept {
  return 0.5 * (l.p + r.p) - 0.125 * (r.v - l.v) * (l.rho + r.rho) * (a_l + a_r);
}

// p_TS, Toro (2009) section 4.3.2 (two-shock approximation):
//   p_TS = (g_L(p0) p_L + g_R(p0) p_R - (v_R - v_L)) / (g_L(p0) + g_R(p0)),
//   g_K(p) = sqrt(A_K / (p + B_K)), p0 = the PVRS estimate.
double two_shock_pressure(const State& l, const State& r, double p0, const GammaConstants& g) noexcept {
  const auto g_k = [&](const State& k) { return std::sqrt(2.0 / (g.gp1 * k.rho) / (p0 + g.shock_b_factor * k.p)); };
  const double g_l = g_k(l);
  const double g_r = g_k(r);
  return (g_l * l.p + g_r * r.p - (r.v - l.v)) / (g_l + g_r);
}

struct StarPressure {
  double p_star;
  int iterations;
  StarStatus status;
};

// Root of f(p) = f_L(p) + f_R(p) + v_R - v_L for two non-vacuum states that
// satisfy the pressure positivity condition (so f(0+) < 0 and p_star > 0).
// Never throws: a p_star that overflows or an iteration that does not
// converge comes back as a status, for the pair loops that call it.
StarPressure solve_star_pressure(const State& l, const State& r, double a_l, double a_r,
                                 const GammaConstants& g) noexcept {
  const double dv = r.v - l.v;
  // f(p) and f'(p), plus the size of its round-off: a few eps times the
  // summands, below which the sign of f means nothing.
  struct Evaluation {
    double f;
    double slope;
    double noise;
  };
  const auto evaluate = [&](double p) {
    const PressureFunctionValue fl = pressure_function(p, l, a_l, g);
    const PressureFunctionValue fr = pressure_function(p, r, a_r, g);
    return Evaluation{fl.f + fr.f + dv, fl.slope + fr.slope,
                      kNoiseUlps * std::numeric_limits<double>::epsilon() *
                          (std::abs(fl.f) + std::abs(fr.f) + std::abs(dv))};
  };
  const double p_min = std::min(l.p, r.p);
  const double p_max = std::max(l.p, r.p);
  double p_lo = 0.0;
  double p_hi = 0.0;
  double guess = 0.0;
  const Evaluation at_min = evaluate(p_min);
  if (std::abs(at_min.f) <= at_min.noise) return {p_min, 0, StarStatus::kOk};
  const double f_min = at_min.f;
  if (f_min > 0.0) {
    // Two rarefactions (Toro 2009, section 4.3.1): p_TR is exact.
    p_hi = p_min;
    guess = two_rarefaction_pressure(l, r, a_l, a_r, g);
  } else {
    p_lo = p_min;
    const Evaluation at_max = evaluate(p_max);
    if (std::abs(at_max.f) <= at_max.noise) return {p_max, 0, StarStatus::kOk};
    const double f_max = at_max.f;
    const double p_pv = std::max(pvrs_pressure(l, r, a_l, a_r), p_min);
    guess = two_shock_pressure(l, r, p_pv, g);
    if (f_max > 0.0) {
      p_hi = p_max;  // one shock, one rarefaction
    } else {
      p_lo = p_max;  // two shocks
      p_hi = std::max(guess, p_max);
      int doublings = 0;
      while (evaluate(p_hi).f < 0.0) {
        p_lo = p_hi;
        p_hi *= 2.0;
        if (!std::isfinite(p_hi) || ++doublings > kMaxBracketDoublings)
          return {kInfinity, doublings, StarStatus::kOverflow};
      }
    }
  }

  const auto bisect = [&]() {
    if (p_lo > 0.0 && p_hi > kGeometricBisectionRatio * p_lo) return std::sqrt(p_lo) * std::sqrt(p_hi);
    return 0.5 * (p_lo + p_hi);
  };
  double p = (guess > p_lo && guess < p_hi) ? guess : bisect();
  // Safeguard as in rtsafe (Press et al. 2007, Numerical Recipes, 3rd ed.,
  // section 9.4): bisect when a Newton step leaves the bracket or is not at
  // most half the step before last, so the steps shrink geometrically.
  double step_before_last = p_hi - p_lo;
  double last_step = step_before_last;
  for (int iteration = 1; iteration <= kMaxIterations; ++iteration) {
    const Evaluation value = evaluate(p);
    if (std::abs(value.f) <= value.noise) return {p, iteration, StarStatus::kOk};
    if (value.f < 0.0) {
      p_lo = p;
    } else {
      p_hi = p;
    }
    // p_k = p_(k-1) - f(p_(k-1)) / f'(p_(k-1)), Toro (2009) section 4.3.2.
    // The step is tested before the bracket: at the root f is round-off, and
    // a step of that size may land on the bracket end just set to p.
    const double newton_step = value.f / value.slope;
    if (2.0 * std::abs(newton_step) <= kPressureRelTolerance * (2.0 * p - newton_step)) {
      const double next = p - newton_step;
      return {(next >= p_lo && next <= p_hi) ? next : p, iteration, StarStatus::kOk};
    }
    double next = p - newton_step;
    if (!(next > p_lo && next < p_hi) || 2.0 * std::abs(newton_step) > std::abs(step_before_last)) next = bisect();
    step_before_last = last_step;
    last_step = next - p;
    if (p_hi - p_lo <= kPressureRelTolerance * p_hi) return {next, iteration, StarStatus::kOk};
    p = next;
  }
  // Not reached in any measured case (see kMaxIterations); kept so that a
  // logic error can never pass as a result.
  return {p, kMaxIterations, StarStatus::kNoConvergence};
}

// Fan of a rarefaction moving left into the left state, Toro (2009) section
// 4.5 (Riemann invariant v + 2a/(gamma - 1) and isentropic law across it):
//   rho = rho_L [2/(gamma+1) + (gamma-1)/((gamma+1) a_L) (v_L - xi)]^(2/(gamma-1))
//   v   = 2/(gamma+1) (a_L + (gamma-1)/2 v_L + xi)
//   p   = p_L [2/(gamma+1) + (gamma-1)/((gamma+1) a_L) (v_L - xi)]^(2 gamma/(gamma-1))
State left_fan(const State& l, double a_l, double xi, const GammaConstants& g) {
  // The base is >= 0 inside the fan; clamp the round-off at a vacuum front.
  const double base = std::max(0.0, 2.0 / g.gp1 + g.gm1 / (g.gp1 * a_l) * (l.v - xi));
  return {l.rho * std::pow(base, 2.0 / g.gm1), 2.0 / g.gp1 * (a_l + 0.5 * g.gm1 * l.v + xi),
          l.p * std::pow(base, 2.0 * g.gamma / g.gm1)};
}

// Mirror image for a rarefaction moving right into the right state:
//   rho = rho_R [2/(gamma+1) - (gamma-1)/((gamma+1) a_R) (v_R - xi)]^(2/(gamma-1))
//   v   = 2/(gamma+1) (-a_R + (gamma-1)/2 v_R + xi)
//   p   = p_R [2/(gamma+1) - (gamma-1)/((gamma+1) a_R) (v_R - xi)]^(2 gamma/(gamma-1))
State right_fan(const State& r, double a_r, double xi, const GammaConstants& g) {
  const double base = std::max(0.0, 2.0 / g.gp1 - g.gm1 / (g.gp1 * a_r) * (r.v - xi));
  return {r.rho * std::pow(base, 2.0 / g.gm1), 2.0 / g.gp1 * (-a_r + 0.5 * g.gm1 * r.v + xi),
          r.p * std::pow(base, 2.0 * g.gamma / g.gm1)};
}

constexpr State kVacuum{0.0, 0.0, 0.0};

// Left-moving rarefaction into vacuum (or into a generated vacuum): head at
// v_L - a_L, tail at the gas front S_*L = v_L + 2 a_L / (gamma - 1)
// (Toro 2009, section 4.6).
Wave left_rarefaction_to_vacuum(const State& l, double a_l, const GammaConstants& g) noexcept {
  const double head = l.v - a_l;
  return {WaveKind::kRarefaction, head, head, l.v + 2.0 * a_l / g.gm1};
}

// Right-moving rarefaction into vacuum: head v_R + a_R, tail (gas front)
// S_*R = v_R - 2 a_R / (gamma - 1) (Toro 2009, section 4.6).
Wave right_rarefaction_to_vacuum(const State& r, double a_r, const GammaConstants& g) noexcept {
  const double head = r.v + a_r;
  return {WaveKind::kRarefaction, head, head, r.v - 2.0 * a_r / g.gm1};
}

}  // namespace

const char* to_string(WaveKind kind) noexcept {
  switch (kind) {
    case WaveKind::kShock:
      return "shock";
    case WaveKind::kRarefaction:
      return "rarefaction";
    case WaveKind::kNone:
      return "none";
  }
  return "unknown";
}

double specific_internal_energy(const State& s, double gamma) noexcept {
  if (s.rho <= 0.0) return 0.0;
  return IdealGas{gamma}.internal_energy(s.rho, s.p);
}

StarState star_state(const State& left, const State& right, double gamma) noexcept {
  const GammaConstants g(gamma);
  const bool left_vacuum = left.rho == 0.0;
  const bool right_vacuum = right.rho == 0.0;
  StarState star;
  if (left_vacuum || right_vacuum) {
    star.vacuum = true;
    // The gas front of the side that is not vacuum (Toro 2009, section 4.6);
    // 0 if both are.
    if (!left_vacuum) star.v_star = left_rarefaction_to_vacuum(left, sound_speed(left, gamma), g).tail;
    if (!right_vacuum) star.v_star = right_rarefaction_to_vacuum(right, sound_speed(right, gamma), g).tail;
    return star;
  }
  const double a_l = sound_speed(left, gamma);
  const double a_r = sound_speed(right, gamma);
  // Pressure positivity condition, Toro (2009) section 4.6: with
  // (Delta v)_crit <= v_R - v_L two rarefactions leave vacuum between them.
  // Equality gives p_star = 0, a vacuum of zero width, treated the same way.
  const double dv_crit = 2.0 * a_l / g.gm1 + 2.0 * a_r / g.gm1;
  if (dv_crit <= right.v - left.v) {
    star.vacuum = true;
    star.v_star = 0.5 * (left_rarefaction_to_vacuum(left, a_l, g).tail + right_rarefaction_to_vacuum(right, a_r, g).tail);
    return star;
  }
  const StarPressure solution = solve_star_pressure(left, right, a_l, a_r, g);
  star.p_star = solution.p_star;
  star.iterations = solution.iterations;
  star.status = solution.status;
  if (solution.status != StarStatus::kOk) return star;
  // v_star = (v_L + v_R)/2 + (f_R(p_star) - f_L(p_star))/2, Toro (2009) eq. (4.9)
  const double f_l = pressure_function(star.p_star, left, a_l, g).f;
  const double f_r = pressure_function(star.p_star, right, a_r, g).f;
  star.v_star = 0.5 * (left.v + right.v) + 0.5 * (f_r - f_l);
  return star;
}

Solver::Solver(State left, State right, double gamma) : left_(left), right_(right), gamma_(gamma) {
  if (!std::isfinite(gamma) || !(gamma > 1.0)) throw ConfigError(describe("gamma must be finite and > 1", gamma));
  const bool left_vacuum = check_state(left_, "left", gamma_);
  const bool right_vacuum = check_state(right_, "right", gamma_);
  if (left_vacuum) left_ = kVacuum;
  if (right_vacuum) right_ = kVacuum;
  const GammaConstants g(gamma_);
  const StarState star = star_state(left_, right_, gamma_);
  if (star.status == StarStatus::kOverflow)
    throw ConfigError(describe("p_star overflows a double; velocity jump v_R - v_L", right_.v - left_.v));
  if (star.status == StarStatus::kNoConvergence)
    throw Error(describe("Newton iteration for p_star did not converge; last iterate p", star.p_star));
  star_.vacuum = star.vacuum;
  star_.v_star = star.v_star;

  if (left_vacuum && right_vacuum) {
    star_.vacuum_front_left = -kInfinity;
    star_.vacuum_front_right = kInfinity;
    return;
  }
  if (right_vacuum) {
    star_.left = left_rarefaction_to_vacuum(left_, sound_speed(left_, gamma_), g);
    star_.vacuum_front_left = star_.left.tail;
    star_.vacuum_front_right = kInfinity;
    return;
  }
  if (left_vacuum) {
    star_.right = right_rarefaction_to_vacuum(right_, sound_speed(right_, gamma_), g);
    star_.vacuum_front_left = -kInfinity;
    star_.vacuum_front_right = star_.right.tail;
    return;
  }

  const double a_l = sound_speed(left_, gamma_);
  const double a_r = sound_speed(right_, gamma_);
  if (star.vacuum) {
    star_.left = left_rarefaction_to_vacuum(left_, a_l, g);
    star_.right = right_rarefaction_to_vacuum(right_, a_r, g);
    star_.vacuum_front_left = star_.left.tail;
    star_.vacuum_front_right = star_.right.tail;
    return;
  }

  const double p_star = star.p_star;
  star_.p_star = p_star;
  star_.iterations = star.iterations;
  const double v_star = star.v_star;
  star_.vacuum_front_left = v_star;
  star_.vacuum_front_right = v_star;

  // Left wave, Toro (2009) section 4.4.
  if (p_star > left_.p) {
    // rho_*L = rho_L (p*/p_L + (g-1)/(g+1)) / ((g-1)/(g+1) p*/p_L + 1)
    // S_L = v_L - a_L sqrt((g+1)/(2g) p*/p_L + (g-1)/(2g))
    const double ratio = p_star / left_.p;
    star_.rho_star_left = left_.rho * (ratio + g.shock_b_factor) / (g.shock_b_factor * ratio + 1.0);
    const double speed = left_.v - a_l * std::sqrt(g.gp1 / (2.0 * g.gamma) * ratio + g.z);
    star_.left = {WaveKind::kShock, speed, speed, speed};
  } else {
    // rho_*L = rho_L (p*/p_L)^(1/g), a_*L = a_L (p*/p_L)^((g-1)/(2g));
    // head S_HL = v_L - a_L, tail S_TL = v* - a_*L
    const double ratio = p_star / left_.p;
    star_.rho_star_left = left_.rho * std::pow(ratio, 1.0 / g.gamma);
    const double a_star = a_l * std::pow(ratio, g.z);
    const double head = left_.v - a_l;
    star_.left = {WaveKind::kRarefaction, head, head, v_star - a_star};
  }
  // Right wave, the mirror image.
  if (p_star > right_.p) {
    // rho_*R = rho_R (p*/p_R + (g-1)/(g+1)) / ((g-1)/(g+1) p*/p_R + 1)
    // S_R = v_R + a_R sqrt((g+1)/(2g) p*/p_R + (g-1)/(2g))
    const double ratio = p_star / right_.p;
    star_.rho_star_right = right_.rho * (ratio + g.shock_b_factor) / (g.shock_b_factor * ratio + 1.0);
    const double speed = right_.v + a_r * std::sqrt(g.gp1 / (2.0 * g.gamma) * ratio + g.z);
    star_.right = {WaveKind::kShock, speed, speed, speed};
  } else {
    // rho_*R = rho_R (p*/p_R)^(1/g); head S_HR = v_R + a_R, tail S_TR = v* + a_*R
    const double ratio = p_star / right_.p;
    star_.rho_star_right = right_.rho * std::pow(ratio, 1.0 / g.gamma);
    const double a_star = a_r * std::pow(ratio, g.z);
    const double head = right_.v + a_r;
    star_.right = {WaveKind::kRarefaction, head, head, v_star + a_star};
  }
}

State Solver::sample(double xi) const noexcept {
  const GammaConstants g(gamma_);
  const bool left_vacuum = left_.rho == 0.0;
  const bool right_vacuum = right_.rho == 0.0;
  if (star_.vacuum) {
    // Toro (2009) section 4.6: gas, fan, vacuum, fan, gas; a side that starts
    // as vacuum has neither gas nor fan.
    if (!left_vacuum && xi <= star_.vacuum_front_left) {
      if (xi <= star_.left.head) return left_;
      return left_fan(left_, sound_speed(left_, gamma_), xi, g);
    }
    if (!right_vacuum && xi >= star_.vacuum_front_right) {
      if (xi >= star_.right.head) return right_;
      return right_fan(right_, sound_speed(right_, gamma_), xi, g);
    }
    return kVacuum;
  }

  // Toro (2009) section 4.5, fig. 4.14.
  if (xi <= star_.v_star) {
    const State star_left{star_.rho_star_left, star_.v_star, star_.p_star};
    if (star_.left.kind == WaveKind::kShock) return xi <= star_.left.speed ? left_ : star_left;
    if (xi <= star_.left.head) return left_;
    if (xi > star_.left.tail) return star_left;
    return left_fan(left_, sound_speed(left_, gamma_), xi, g);
  }
  const State star_right{star_.rho_star_right, star_.v_star, star_.p_star};
  if (star_.right.kind == WaveKind::kShock) return xi <= star_.right.speed ? star_right : right_;
  if (xi >= star_.right.head) return right_;
  if (xi < star_.right.tail) return star_right;
  return right_fan(right_, sound_speed(right_, gamma_), xi, g);
}

State Solver::sample(double x, double x0, double t) const noexcept {
  if (!(t > 0.0)) return x < x0 ? left_ : right_;
  return sample((x - x0) / t);
}

}  // namespace sphtube::riemann
