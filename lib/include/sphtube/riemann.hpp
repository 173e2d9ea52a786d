// Exact solution of the Riemann problem for the 1D Euler equations of an
// ideal gas, any left and right states including vacuum (Toro 2009,
// "Riemann Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 4).
//
// Conventions (see lib/src/riemann.cpp for the equations and their sources):
// - Vacuum is rho == 0 and p == 0. A vacuum side's velocity has no meaning;
//   it is ignored and stored as 0.
// - Inside vacuum sample() returns rho = 0, v = 0, p = 0. (The gas velocity
//   tends to the front speed at a gas/vacuum front; inside the vacuum there is
//   no gas and so no velocity, and 0 keeps L1 norms and plots finite.)
// - Exactly on a discontinuity (xi equal to a shock or contact speed) sample()
//   returns the state on its left.
#pragma once

#include <string>

namespace sphtube::riemann {

// Primitive state. rho = 0 (and p = 0) means vacuum.
struct State {
  double rho;
  double v;
  double p;
};

enum class WaveKind { kShock, kRarefaction, kNone };

// "shock", "rarefaction", "none".
const char* to_string(WaveKind kind) noexcept;

// One non-linear wave. For a shock, speed is the shock speed and head == tail
// == speed. For a rarefaction, head and tail are the speeds of its leading
// (into the undisturbed gas) and trailing edges; speed == head. A rarefaction
// into vacuum has its tail at the gas front. kNone: the side is vacuum (no
// wave on it); speeds are 0. A wave of zero strength (p_star equal to that
// side's pressure) is reported as a rarefaction with head == tail.
struct Wave {
  WaveKind kind = WaveKind::kNone;
  double speed = 0.0;
  double head = 0.0;
  double tail = 0.0;
};

struct StarRegion {
  double p_star = 0.0;          // 0 when the star region is vacuum
  // Contact speed when no vacuum forms. With vacuum: the gas front speed if
  // one side started as vacuum; the mean of the two front speeds (eq. 4.9 of
  // Toro evaluated at p = 0) if vacuum is generated; 0 if both sides are vacuum.
  double v_star = 0.0;
  double rho_star_left = 0.0;   // 0 where the star region is vacuum
  double rho_star_right = 0.0;
  Wave left;
  Wave right;
  bool vacuum = false;          // vacuum present in the solution (initial or generated)
  // Speeds of the vacuum boundaries: the left gas front moves at
  // vacuum_front_left, the right gas front at vacuum_front_right; the solution
  // is vacuum for vacuum_front_left < xi < vacuum_front_right. A side that is
  // vacuum initially has no gas front: its bound is -infinity (left) or
  // +infinity (right). Both equal v_star when there is no vacuum.
  double vacuum_front_left = 0.0;
  double vacuum_front_right = 0.0;
  // Passes of the safeguarded Newton loop for p_star (Newton or bisection
  // steps); 0 when no iteration is needed (vacuum, or p_star equal to p_L or
  // p_R to round-off, e.g. a uniform state).
  int iterations = 0;
};

// Whether star_state() found p_star: kOverflow when p_star overflows a
// double (an enormous velocity jump), kNoConvergence if the safeguarded
// Newton loop ran out of passes (never seen in a measured case).
enum class StarStatus { kOk, kOverflow, kNoConvergence };

// The star region's pressure and velocity, what a pair of SPH particles
// needs of the Riemann problem between them (Godunov SPH,
// terms/godunov_force.hpp). p_star = 0 when vacuum is present (a side is
// vacuum, or the pressure positivity condition fails); v_star as in
// StarRegion.
struct StarState {
  double p_star = 0.0;
  double v_star = 0.0;
  int iterations = 0;
  bool vacuum = false;
  StarStatus status = StarStatus::kOk;
};

// The exact p_star and v_star (Toro 2009, ch. 4: the iteration of
// Solver, which calls this), without the checks: each side must be gas
// (rho > 0, p > 0, finite) or vacuum (rho = 0, p = 0); gamma > 1. Never
// throws, so that a pair loop can call it; a failure is its status.
StarState star_state(const State& left, const State& right, double gamma) noexcept;

class Solver {
 public:
  // Throws sphtube::ConfigError, naming the quantity, for: gamma not finite or
  // <= 1; any NaN or infinite density, velocity or pressure; negative density
  // or pressure; rho > 0 with p == 0 (a cold gas has no sound speed, and the
  // rarefaction branch of the pressure function is singular there); rho == 0
  // with p > 0; a state whose sound speed overflows; a velocity jump so large
  // that p_star overflows a double.
  Solver(State left, State right, double gamma);

  const StarRegion& star() const noexcept { return star_; }
  double gamma() const noexcept { return gamma_; }

  // The solution at similarity coordinate xi = (x - x0) / t.
  State sample(double xi) const noexcept;
  // The solution at position x, time t > 0, for a jump initially at x0. At
  // t <= 0 it returns the initial state (left for x < x0, right otherwise).
  State sample(double x, double x0, double t) const noexcept;

 private:
  State left_, right_;
  double gamma_;
  StarRegion star_;
};

// u = p / ((gamma - 1) rho); 0 in vacuum (the limit along a rarefaction).
double specific_internal_energy(const State& s, double gamma) noexcept;

}  // namespace sphtube::riemann
