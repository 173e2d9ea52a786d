// Each term of the scheme (lib/include/sphtube/terms/) on a few particles
// built by hand, against its formula written out here: the expected values
// never call the term's own helpers, so a wrong coefficient or sign in a
// term shows as a failed test, not only as a slightly larger L1 error.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "sphtube/kernel.hpp"
#include "sphtube/terms/courant_condition.hpp"
#include "sphtube/terms/cullen_dehnen_switch.hpp"
#include "sphtube/riemann.hpp"
#include "sphtube/terms/fixed_h_force.hpp"
#include "sphtube/terms/godunov_force.hpp"
#include "sphtube/terms/grad_h_force.hpp"
#include "sphtube/terms/monaghan97_viscosity.hpp"
#include "sphtube/terms/morris_monaghan_switch.hpp"
#include "sphtube/terms/pressure_energy_force.hpp"
#include "sphtube/terms/price08_conductivity.hpp"
#include "sphtube/terms/price18_switch.hpp"
#include "sphtube/terms/reconstructed_dissipation.hpp"
#include "sphtube/terms/reconstruction.hpp"
#include "sphtube/terms/riemann_exact.hpp"
#include "sphtube/terms/riemann_hllc.hpp"
#include "sphtube/terms/summation_density.hpp"
#include "sphtube/terms/velocity_divergence.hpp"
#include "sphtube/terms/worksheet_viscosity.hpp"

using namespace sphtube;

namespace {

// Values computed in a different order agree to a few ulps.
constexpr double kRoundOff = 1e-12;

// The M4 cubic spline in 1D, written out (Monaghan 2005, Rep. Prog. Phys.
// 68, 1703, sect. 2.1): W = 2/3 / h f(q), dW/dr = 2/3 / h^2 f'(q), q = r / h,
//   f = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), 1/4 (2 - q)^3 (1 <= q < 2)
double m4_w(double r, double h) {
  const double q = std::abs(r) / h;
  const double f = q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : q < 2.0 ? 0.25 * std::pow(2.0 - q, 3) : 0.0;
  return 2.0 / 3.0 / h * f;
}
double m4_dw_dr(double r, double h) {
  const double q = std::abs(r) / h;
  const double df = q < 1.0 ? -3.0 * q + 2.25 * q * q : q < 2.0 ? -0.75 * (2.0 - q) * (2.0 - q) : 0.0;
  return 2.0 / 3.0 / (h * h) * df;
}
// dW(|x_a - x_b|, h)/dx_a = dW/dr (x_a - x_b) / |x_a - x_b|
double m4_grad(double x_a, double x_b, double h) {
  const double dx = x_a - x_b;
  return m4_dw_dr(dx, h) * (dx > 0.0 ? 1.0 : -1.0);
}

struct Particle {
  double x, v, m, h, rho, u, p, cs, omega = 1.0;
};

// A fluid of real particles only, sorted by x.
Fluid make_fluid(const std::vector<Particle>& ps) {
  Fluid f(KernelM4::kSupport);
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const Particle& q = ps[k];
    f.layer.x.push_back(q.x);
    f.v.push_back(q.v);
    f.m.push_back(q.m);
    f.h.push_back(q.h);
    f.inv_h.push_back(1.0 / q.h);
    f.rho.push_back(q.rho);
    f.u.push_back(q.u);
    f.p.push_back(q.p);
    f.cs.push_back(q.cs);
    f.omega.push_back(q.omega);
  }
  f.layer.first_real = 0;
  f.layer.n_real = ps.size();
  return f;
}

// The state behind a fluid of real particles (for the hooks that read it).
ParticleState make_state(const Fluid& f) {
  ParticleState s;
  s.resize(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    s.x[k] = f.layer.x[k];
    s.v[k] = f.v[k];
    s.m[k] = f.m[k];
    s.h[k] = f.h[k];
    s.rho[k] = f.rho[k];
    s.u[k] = f.u[k];
    s.p[k] = f.p[k];
    s.cs[k] = f.cs[k];
    s.omega[k] = f.omega[k];
  }
  return s;
}

// Two particles, i at the left, with every pair quantity different on the
// two sides, so that a mean taken wrongly or a swapped index shows.
// r = 0.7 is inside both supports (2 h = 1 and 1.2).
Particle left_particle(double v) { return {0.0, v, 0.3, 0.5, 1.0, 2.5, 1.0, 1.1, 0.9}; }
Particle right_particle(double v) { return {0.7, v, 0.2, 0.6, 0.5, 1.6, 0.32, 0.9, 1.1}; }

// The same pair mirrored through x = 0 (x -> -x, v -> -v), which puts j's
// particle at the left: the physics must give the same Pi_ij, force and heat.
std::vector<Particle> mirrored(std::vector<Particle> ps) {
  for (Particle& q : ps) {
    q.x = -q.x;
    q.v = -q.v;
  }
  return {ps[1], ps[0]};
}

// The pair (i, j) of real particles, i left of j: by default the first two.
template <class Term>
PairForce pair_force(const Term& term, const Fluid& f, const ParticleState& s, std::size_t i = 0,
                     std::size_t j = 1) {
  const Pair pr = make_pair<KernelM4>(f, i, j);
  PairForce out;
  typename Term::Sum sum_i{}, sum_j{};
  term.pair(pr, input_of(term, s, i, f, i), input_of(term, s, j, f, j), out, sum_i, sum_j);
  return out;
}

// Monaghan (1997) JCP 136, 298, sect. 4, written out:
//   w = v_ij x_ij / |x_ij|,  v_sig = cs_i + cs_j - beta w,
//   Pi = -(alpha_ij / 2) v_sig w / ((rho_i + rho_j) / 2) for w < 0
double monaghan97_pi(const Particle& a, const Particle& b, double alpha_ij, double beta) {
  const double w = (a.v - b.v) * (a.x - b.x) / std::abs(a.x - b.x);
  if (w >= 0.0) return 0.0;
  return -alpha_ij / 2.0 * (a.cs + b.cs - beta * w) * w / ((a.rho + b.rho) / 2.0);
}

// Monaghan & Gingold (1983) JCP 52, 374:
//   phi = hbar v_ij x_ij / (x_ij^2 + epsilon^2 hbar^2),
//   Pi = (-alpha cbar phi + beta phi^2) / rhobar for v_ij x_ij < 0
double worksheet_pi(const Particle& a, const Particle& b, double alpha_ij, double beta, double epsilon) {
  const double dx = a.x - b.x, vx = (a.v - b.v) * dx;
  if (vx >= 0.0) return 0.0;
  const double h = (a.h + b.h) / 2.0, cs = (a.cs + b.cs) / 2.0, rho = (a.rho + b.rho) / 2.0;
  const double phi = h * vx / (dx * dx + epsilon * epsilon * h * h);
  return (-alpha_ij * cs * phi + beta * phi * phi) / rho;
}

// How a Pi_ij enters (Monaghan 1992, ARA&A 30, 543), per unit partner mass:
//   force = Pi dWbar/dx_i,  heat_i = heat_j = 1/2 Pi v_ij dWbar/dx_i
struct Expected {
  double force, heat;
};
Expected viscous_pair(const Particle& a, const Particle& b, double pi) {
  const double grad_mean = (m4_grad(a.x, b.x, a.h) + m4_grad(a.x, b.x, b.h)) / 2.0;
  return {pi * grad_mean, pi * (a.v - b.v) * grad_mean / 2.0};
}

// The checks every viscosity must pass, for a term built to give Pi with
// alpha_ij (the constant, or the mean of alpha = {alpha_i, alpha_j}).
template <class Term, class PiFn>
void check_viscosity(const Term& term, const std::vector<double>& alpha, double alpha_ij, PiFn&& pi_of) {
  auto state_of = [&](const Fluid& f, bool swapped) {
    ParticleState s = make_state(f);
    s.alpha = swapped ? std::vector<double>{alpha[1], alpha[0]} : alpha;
    return s;
  };
  SECTION("zero for a receding pair") {
    const std::vector<Particle> ps = {left_particle(-0.3), right_particle(0.2)};
    const Fluid f = make_fluid(ps);
    const PairForce out = pair_force(term, f, state_of(f, false));
    CHECK(out.force == 0.0);
    CHECK(out.heat_i == 0.0);
    CHECK(out.heat_j == 0.0);
  }
  SECTION("an approaching pair: the closed form, dissipative, heat split equally") {
    const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
    const Fluid f = make_fluid(ps);
    const PairForce out = pair_force(term, f, state_of(f, false));
    const double pi = pi_of(ps[0], ps[1], alpha_ij);
    REQUIRE(pi > 0.0);
    const Expected e = viscous_pair(ps[0], ps[1], pi);
    CHECK(out.force == Approx(e.force).epsilon(kRoundOff));
    CHECK(out.heat_i == Approx(e.heat).epsilon(kRoundOff));
    CHECK(out.heat_j == Approx(e.heat).epsilon(kRoundOff));
    // dv_i = -m_j force < 0 decelerates i (moving right, into j): the kinetic
    // energy lost, m_i m_j force v_ij, is the heat gained, m_i m_j (heat_i + heat_j)
    const double v_ij = ps[0].v - ps[1].v;
    CHECK(out.force > 0.0);
    CHECK(out.heat_i > 0.0);
    CHECK(out.heat_i + out.heat_j == Approx(out.force * v_ij).epsilon(kRoundOff));
  }
  SECTION("symmetric in i, j: the mirrored pair gives the same force and heat") {
    const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
    const Fluid f = make_fluid(ps);
    const Fluid g = make_fluid(mirrored(ps));
    const PairForce a = pair_force(term, f, state_of(f, false));
    const PairForce b = pair_force(term, g, state_of(g, true));
    CHECK(b.force == Approx(a.force).epsilon(kRoundOff));
    CHECK(b.heat_i == Approx(a.heat_j).epsilon(kRoundOff));
    CHECK(b.heat_j == Approx(a.heat_i).epsilon(kRoundOff));
  }
}

// alpha_i, alpha_j of the switch cases: their mean is 0.7; the constant
// case uses 0.8.
const std::vector<double> kAlphaPair = {0.4, 1.0};
constexpr double kAlphaMean = 0.7;  // (alpha_i + alpha_j) / 2
constexpr double kAlphaConstant = 0.8;
constexpr double kBeta = 2.0;
constexpr double kBetaWorksheet = 1.5;
constexpr double kEpsilon = 0.5;  // larger than the worksheet's 0.1, so that it matters here

}  // namespace

TEST_CASE("Monaghan (1997) viscosity with a constant alpha", "[unit][terms]") {
  Monaghan97Viscosity<ConstantAlpha> visc;
  visc.alpha.alpha = kAlphaConstant;
  visc.beta = kBeta;
  check_viscosity(visc, kAlphaPair, kAlphaConstant,
                  [](const Particle& a, const Particle& b, double alpha) { return monaghan97_pi(a, b, alpha, kBeta); });
}

TEST_CASE("Monaghan (1997) viscosity with a switch's alpha per particle", "[unit][terms]") {
  Monaghan97Viscosity<ParticleAlpha> visc;
  visc.beta = kBeta;
  check_viscosity(visc, kAlphaPair, kAlphaMean,
                  [](const Particle& a, const Particle& b, double alpha) { return monaghan97_pi(a, b, alpha, kBeta); });
}

TEST_CASE("Monaghan & Gingold (1983) worksheet viscosity with a constant alpha", "[unit][terms]") {
  WorksheetViscosity<ConstantAlpha> visc;
  visc.alpha.alpha = kAlphaConstant;
  visc.beta = kBetaWorksheet;
  visc.epsilon = kEpsilon;
  check_viscosity(visc, kAlphaPair, kAlphaConstant, [](const Particle& a, const Particle& b, double alpha) {
    return worksheet_pi(a, b, alpha, kBetaWorksheet, kEpsilon);
  });
}

TEST_CASE("Monaghan & Gingold (1983) worksheet viscosity with a switch's alpha per particle", "[unit][terms]") {
  WorksheetViscosity<ParticleAlpha> visc;
  visc.beta = kBetaWorksheet;
  visc.epsilon = kEpsilon;
  check_viscosity(visc, kAlphaPair, kAlphaMean, [](const Particle& a, const Particle& b, double alpha) {
    return worksheet_pi(a, b, alpha, kBetaWorksheet, kEpsilon);
  });
}

TEST_CASE("Price (2008) conductivity: the formula, antisymmetric, hot to cold, zero for equal u",
          "[unit][terms]") {
  constexpr double kAlphaU = 0.7;
  Price08Conductivity cond;
  cond.alpha_u = kAlphaU;
  const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};  // u 2.5 | 1.6
  const Fluid f = make_fluid(ps);
  const ParticleState s = make_state(f);
  const PairForce out = pair_force(cond, f, s);
  // du_i/dt = m_j alpha_u v_sig,u (u_i - u_j) / rhobar dWbar/dr,
  // v_sig,u = sqrt(|p_i - p_j| / rhobar), dWbar/dr = (dW/dr(h_i) + dW/dr(h_j)) / 2
  const Particle &a = ps[0], &b = ps[1];
  const double rho = (a.rho + b.rho) / 2.0;
  const double r = b.x - a.x;
  const double dw_dr = (m4_dw_dr(r, a.h) + m4_dw_dr(r, b.h)) / 2.0;
  const double expected = kAlphaU * std::sqrt(std::abs(a.p - b.p) / rho) * (a.u - b.u) / rho * dw_dr;
  CHECK(out.heat_i == Approx(expected).epsilon(kRoundOff));
  CHECK(out.heat_j == Approx(-out.heat_i).epsilon(kRoundOff));
  CHECK(out.heat_i < 0.0);  // i is the hotter: it loses heat, j gains it
  CHECK(out.heat_j > 0.0);
  CHECK(out.force == 0.0);

  std::vector<Particle> equal_u = ps;
  equal_u[1].u = equal_u[0].u;
  const Fluid g = make_fluid(equal_u);
  const PairForce none = pair_force(cond, g, make_state(g));
  CHECK(none.heat_i == 0.0);
  CHECK(none.heat_j == 0.0);

  // the mirrored pair: the same flux the other way round
  const Fluid m = make_fluid(mirrored(ps));
  const PairForce back = pair_force(cond, m, make_state(m));
  CHECK(back.heat_j == Approx(out.heat_i).epsilon(kRoundOff));
}

namespace {

// The momentum and energy equations per particle, written out for the
// pair alone (Price 2012, JCP 231, 759, sect. 2.4), with P = p / (Omega rho^2):
//   grad-h:  dv_i = -m_j (P_i dW_ij(h_i)/dx_i + P_j dW_ij(h_j)/dx_i)
//            du_i =  m_j P_i v_ij dW_ij(h_i)/dx_i
//   fixed h: dv_i = -m_j (P_i + P_j) dWbar_ij/dx_i
//            du_i = 1/2 m_j (P_i + P_j) v_ij dWbar_ij/dx_i
// and the same for j with i and j swapped (dW_ji/dx_j = -dW_ij/dx_i).
struct Rates2 {
  double dv_i, dv_j, du_i, du_j;
};
Rates2 pressure_rates(const Particle& a, const Particle& b, bool grad_h) {
  const double p_a = a.p / (a.omega * a.rho * a.rho), p_b = b.p / (b.omega * b.rho * b.rho);
  auto one = [&](const Particle& s, const Particle& t, double p_s, double p_t) {
    const double g_s = m4_grad(s.x, t.x, s.h), g_t = m4_grad(s.x, t.x, t.h);
    const double v_st = s.v - t.v;
    if (grad_h) return std::pair{-t.m * (p_s * g_s + p_t * g_t), t.m * p_s * v_st * g_s};
    const double g = (g_s + g_t) / 2.0;
    return std::pair{-t.m * (p_s + p_t) * g, t.m * (p_s + p_t) * v_st * g / 2.0};
  };
  const auto [dv_i, du_i] = one(a, b, p_a, p_b);
  const auto [dv_j, du_j] = one(b, a, p_b, p_a);
  return {dv_i, dv_j, du_i, du_j};
}

template <class Term>
void check_pressure_force(const Term& term, bool grad_h) {
  std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
  if (!grad_h) ps[0].omega = ps[1].omega = 1.0;
  const Fluid f = make_fluid(ps);
  const PairForce out = pair_force(term, f, make_state(f));
  const Rates2 e = pressure_rates(ps[0], ps[1], grad_h);
  const double m_i = ps[0].m, m_j = ps[1].m;
  // what the pass deposits: dv_i -= m_j force, dv_j += m_i force, du += m heat
  const double dv_i = -m_j * out.force, dv_j = m_i * out.force;
  CHECK(dv_i == Approx(e.dv_i).epsilon(kRoundOff));
  CHECK(dv_j == Approx(e.dv_j).epsilon(kRoundOff));
  CHECK(m_j * out.heat_i == Approx(e.du_i).epsilon(kRoundOff));
  CHECK(m_i * out.heat_j == Approx(e.du_j).epsilon(kRoundOff));
  // momentum: the written-out rates cancel; energy: the work is the heat
  CHECK(m_i * e.dv_i + m_j * e.dv_j == Approx(0.0).margin(kRoundOff));
  CHECK(m_i * ps[0].v * e.dv_i + m_j * ps[1].v * e.dv_j + m_i * e.du_i + m_j * e.du_j ==
        Approx(0.0).margin(kRoundOff));
  CHECK(out.force > 0.0);  // the pressure pushes the pair apart: dv_i = -m_j force < 0
}

}  // namespace

TEST_CASE("grad-h pressure force: the equations of motion and energy per particle", "[unit][terms]") {
  check_pressure_force(GradHForce{}, true);
}

TEST_CASE("fixed-h pressure force: the equations of motion and energy per particle", "[unit][terms]") {
  check_pressure_force(FixedHForce{}, false);
}

namespace {

// Pressure-energy SPH (Hopkins 2013, MNRAS 428, 2840, sect. 2, in 1D) for
// the pair alone, with Pbar the fluid's p and G its p_grad_h:
//   dv_i = -(gamma-1)^2 m_j [u_i (u_j - G_i/m_j)/Pbar_i dW_ij(h_i)/dx_i
//                          + u_j (u_i - G_j/m_i)/Pbar_j dW_ij(h_j)/dx_i]
//   du_i =  (gamma-1)^2 m_j u_i (u_j - G_i/m_j)/Pbar_i v_ij dW_ij(h_i)/dx_i
constexpr double kGammaPe = 1.4;
Rates2 pressure_energy_rates(const Particle& a, const Particle& b, double g_a, double g_b) {
  const double c = (kGammaPe - 1.0) * (kGammaPe - 1.0);
  auto one = [&](const Particle& s, const Particle& t, double g_s, double g_t) {
    const double grad_s = m4_grad(s.x, t.x, s.h), grad_t = m4_grad(s.x, t.x, t.h);
    const double own = c * s.u * (t.u - g_s / t.m) / s.p * grad_s;
    const double other = c * t.u * (s.u - g_t / s.m) / t.p * grad_t;
    return std::pair{-t.m * (own + other), t.m * own * (s.v - t.v)};
  };
  const auto [dv_i, du_i] = one(a, b, g_a, g_b);
  const auto [dv_j, du_j] = one(b, a, g_b, g_a);
  return {dv_i, dv_j, du_i, du_j};
}

Fluid with_grad_h_term(Fluid f, double g_i, double g_j) {
  f.p_grad_h = {g_i, g_j};
  return f;
}

}  // namespace

TEST_CASE("pressure-energy force: the written-out equations per particle, conserved per pair",
          "[unit][terms]") {
  const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
  const double g_i = 0.04, g_j = -0.03;  // of the size of m u (Omega - 1)
  const Fluid f = with_grad_h_term(make_fluid(ps), g_i, g_j);
  const PairForce out = pair_force(PressureEnergyForce<true>{{}, kGammaPe}, f, make_state(f));
  const Rates2 e = pressure_energy_rates(ps[0], ps[1], g_i, g_j);
  const double m_i = ps[0].m, m_j = ps[1].m;
  CHECK(-m_j * out.force == Approx(e.dv_i).epsilon(kRoundOff));
  CHECK(m_i * out.force == Approx(e.dv_j).epsilon(kRoundOff));
  CHECK(m_j * out.heat_i == Approx(e.du_i).epsilon(kRoundOff));
  CHECK(m_i * out.heat_j == Approx(e.du_j).epsilon(kRoundOff));
  CHECK(m_i * e.dv_i + m_j * e.dv_j == Approx(0.0).margin(kRoundOff));
  CHECK(m_i * ps[0].v * e.dv_i + m_j * ps[1].v * e.dv_j + m_i * e.du_i + m_j * e.du_j ==
        Approx(0.0).margin(kRoundOff));
}

TEST_CASE("pressure-energy force: with equal u and m it is the grad-h force", "[unit][terms]") {
  // u and m the same, Pbar = (gamma-1) rho u and G = m u (Omega - 1) / Omega:
  // then u_j - G_i/m_j = u / Omega_i and the pair is grad_h_force.hpp's.
  std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
  for (Particle& q : ps) {
    q.m = 0.25;
    q.u = 1.7;
    q.p = (kGammaPe - 1.0) * q.rho * q.u;
  }
  auto g = [](const Particle& q) { return q.m * q.u * (q.omega - 1.0) / q.omega; };
  const Fluid f = with_grad_h_term(make_fluid(ps), g(ps[0]), g(ps[1]));
  const PairForce pe = pair_force(PressureEnergyForce<true>{{}, kGammaPe}, f, make_state(f));
  const PairForce standard = pair_force(GradHForce{}, f, make_state(f));
  CHECK(pe.force == Approx(standard.force).epsilon(kRoundOff));
  CHECK(pe.heat_i == Approx(standard.heat_i).epsilon(kRoundOff));
  CHECK(pe.heat_j == Approx(standard.heat_j).epsilon(kRoundOff));
}

namespace {

// A uniform lattice of n particles, spacing dx, rho = 1 (m = dx), h = eta dx,
// v = a x; rho is the lattice's summation density, Omega = 1.
constexpr std::size_t kLatticeN = 21;
constexpr std::size_t kCentre = kLatticeN / 2;  // its support (2.4 dx) lies well inside
constexpr double kDx = 0.05, kEtaLattice = 1.2, kVelocityGradient = 0.3;

Fluid make_lattice(double h) {
  std::vector<Particle> ps;
  for (std::size_t k = 0; k < kLatticeN; ++k) {
    const double x = kDx * (static_cast<double>(k) - static_cast<double>(kCentre));
    ps.push_back({x, kVelocityGradient * x, kDx, h, 1.0, 1.0, 1.0, 1.0, 1.0});
  }
  Fluid f = make_fluid(ps);
  for (std::size_t k = 0; k < kLatticeN; ++k) {
    double rho = 0.0;
    for (std::size_t j = 0; j < kLatticeN; ++j) rho += f.m[j] * m4_w(f.layer.x[k] - f.layer.x[j], h);
    f.rho[k] = rho;
  }
  return f;
}

// rho_sum(h) of particle k: sum_j m_j W(|x_kj|, h), self term included.
double lattice_rho(const Fluid& f, std::size_t k, double h) {
  double rho = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j) rho += f.m[j] * m4_w(f.layer.x[k] - f.layer.x[j], h);
  return rho;
}

}  // namespace

TEST_CASE("velocity divergence: div v = a for v = a x on a lattice, and dh/dt = h div v", "[unit][terms]") {
  const Fluid f = make_lattice(kEtaLattice * kDx);
  ParticleState s = make_state(f);
  Rates rates;
  rates.resize(s.size());
  VelocityDivergence div;
  div.h_rate = true;
  div.init(s);
  std::vector<VelocityDivergence::Sum> sums(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j) {
      VelocityDivergence::Sum sum_i, sum_j;
      PairForce unused;
      div.pair(make_pair<KernelM4>(f, i, j), {}, {}, unused, sum_i, sum_j);
      sums[i].merge(sum_i);
      sums[j].merge(sum_j);
    }
  TermContext ctx{s, rates, f, 0, f.size()};
  div.end_range(f, sums, ctx, 0, f.size());
  // (div v)_i = -1 / (Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)/dx_i, which for
  // v = a x on a lattice is a sum_j m_j |x_ij| |dW/dr| / sum_j m_j W: a to the
  // lattice's discretisation error, measured 2.05e-2 relative (M4, eta 1.2:
  // 0.30616 for a = 0.3). 3e-2 leaves room; a wrong factor or sign is off by
  // 100% or more.
  constexpr double kLatticeTolerance = 3e-2;
  const double div_v = div.div_v[kCentre];
  INFO("div v at the centre " << div_v);
  CHECK(div_v == Approx(kVelocityGradient).epsilon(kLatticeTolerance));
  // and the written-out sum, exactly
  double sum = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j)
    if (j != kCentre)
      sum += f.m[j] * (f.v[kCentre] - f.v[j]) * m4_grad(f.layer.x[kCentre], f.layer.x[j], f.h[kCentre]);
  CHECK(div_v == Approx(-sum / (f.omega[kCentre] * f.rho[kCentre])).epsilon(kRoundOff));
  // dh/dt = h div v (h = eta m / rho in 1D)
  for (std::size_t i = 0; i < f.size(); ++i) CHECK(rates.dh_dt[i] == Approx(s.h[i] * div.div_v[i]).epsilon(kRoundOff));
  CHECK(rates.dh_dt[kCentre] > 0.0);  // an expanding flow: h grows

  // The flags' other two settings, each with rates of its own: without a
  // switch to read it div v is not kept, and dh/dt is the same; with fixed
  // h and a switch, div v is kept and no dh/dt written.
  const auto with_flags = [&](bool h_rate, bool keep) {
    VelocityDivergence term{{}, h_rate, keep, {}};
    term.init(s);
    Rates own;
    own.resize(s.size());
    TermContext own_ctx{s, own, f, 0, f.size()};
    term.end_range(f, sums, own_ctx, 0, f.size());
    return std::pair{term.div_v, own.dh_dt};
  };
  const auto [rate_div_v, rate_dh_dt] = with_flags(true, false);
  CHECK(rate_div_v.empty());
  CHECK(rate_dh_dt == rates.dh_dt);
  const auto [kept_div_v, kept_dh_dt] = with_flags(false, true);
  CHECK(kept_div_v == div.div_v);
  CHECK(std::all_of(kept_dh_dt.begin(), kept_dh_dt.end(), [](double r) { return r == 0.0; }));
}

namespace {

// Runs a switch's end_step with the given div v (and v_sig) per particle.
void switch_step(AlphaSwitch& sw, double dt, ParticleState& s, const Fluid& f, const std::vector<double>& div_v,
                 const std::vector<double>& v_sig = {}) {
  Rates rates;
  rates.resize(s.size());
  TermContext ctx{s, rates, f, 0, s.size()};
  sw.end_step(dt, ctx, PassOutputs{div_v, v_sig});
}

// Morris & Monaghan (1997) JCP 136, 41: tau = h / (l cs) with l = 0.1.
constexpr double kMorrisMonaghanL = 0.1;
constexpr double kAlphaMax = 1.0, kAlphaMin = 0.1;

}  // namespace

TEST_CASE("Morris-Monaghan switch: the implicit update, its fixed point and the decay rate", "[unit][terms]") {
  SECTION("relax() is the backward-Euler step and stays at the fixed point") {
    const double alpha = 0.6, dt = 0.05, inv_tau = 3.0, source = 2.0;
    // alpha' = (alpha + dt (alpha_min / tau + S alpha_max)) / (1 + dt (1 / tau + S))
    const double expected = (alpha + dt * (kAlphaMin * inv_tau + source * kAlphaMax)) / (1.0 + dt * (inv_tau + source));
    CHECK(MorrisMonaghanSwitch::relax(alpha, dt, inv_tau, source, kAlphaMin, kAlphaMax) ==
          Approx(expected).epsilon(kRoundOff));
    // d alpha/dt = 0 at alpha* = (alpha_min / tau + S alpha_max) / (1 / tau + S)
    const double fixed = (kAlphaMin * inv_tau + source * kAlphaMax) / (inv_tau + source);
    CHECK(MorrisMonaghanSwitch::relax(fixed, dt, inv_tau, source, kAlphaMin, kAlphaMax) ==
          Approx(fixed).epsilon(kRoundOff));
    CHECK(MorrisMonaghanSwitch::relax(alpha, 1e9, inv_tau, source, kAlphaMin, kAlphaMax) ==
          Approx(fixed).epsilon(1e-8));
  }
  // Two particles with cs / h = 2 and 4 (their positions play no part).
  const std::vector<Particle> ps = {{0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 1.0}, {1.0, 0.0, 1.0, 0.25, 1.0, 1.0, 1.0, 1.0}};
  const Fluid f = make_fluid(ps);
  MorrisMonaghanSwitch mm(kAlphaMax, kAlphaMin);
  SECTION("away from compression alpha decays to alpha_min at the rate l cs / h") {
    ParticleState s = make_state(f);
    s.alpha = {0.8, 0.5};
    const std::vector<double> alpha0 = s.alpha;
    // a step short against tau (dt / tau = 2e-6): the change is
    // -(alpha - alpha_min) l cs / h dt to first order, relative error dt / tau
    const double dt = 1e-5;
    switch_step(mm, dt, s, f, {0.5, 0.0});  // expansion and no flow: no source
    for (std::size_t i = 0; i < 2; ++i) {
      const double rate = kMorrisMonaghanL * f.cs[i] / f.h[i];
      CHECK(s.alpha[i] - alpha0[i] == Approx(-(alpha0[i] - kAlphaMin) * rate * dt).epsilon(1e-4));
    }
  }
  SECTION("under compression the source S = -div v drives alpha to the fixed point") {
    ParticleState s = make_state(f);
    s.alpha = {0.2, 0.9};
    const std::vector<double> alpha0 = s.alpha;
    const std::vector<double> div_v = {-3.0, -0.1};
    const double dt = 0.05;
    switch_step(mm, dt, s, f, div_v);
    for (std::size_t i = 0; i < 2; ++i) {
      const double inv_tau = kMorrisMonaghanL * f.cs[i] / f.h[i], source = -div_v[i];
      const double expected =
          (alpha0[i] + dt * (kAlphaMin * inv_tau + source * kAlphaMax)) / (1.0 + dt * (inv_tau + source));
      CHECK(s.alpha[i] == Approx(expected).epsilon(kRoundOff));
    }
    CHECK(s.alpha[0] > alpha0[0]);  // a strong compression raises alpha
  }
}

namespace {

// Cullen & Dehnen (2010) MNRAS 408, 669, sect. 3: l = 0.05,
// tau = H / (2 l v_sig), alpha_loc = max(alpha_min, alpha_max H^2 A / (v_sig^2 + H^2 A)).
constexpr double kCullenDehnenL = 0.05;
double alpha_loc(double h2a, double v_sig) {
  return std::max(kAlphaMin, kAlphaMax * h2a / (v_sig * v_sig + h2a));
}

}  // namespace

TEST_CASE("Cullen-Dehnen switch: the jump to alpha_loc, the decay time and the indicator", "[unit][terms]") {
  const double support_h = 1.0, v_sig = 2.0;
  SECTION("alpha_loc, and alpha jumps to it from below") {
    const double h2a = 3.0;  // alpha_loc = 3 / 7
    const double loc = alpha_loc(h2a, v_sig);
    REQUIRE(loc == Approx(3.0 / 7.0));
    CHECK(CullenDehnenSwitch::update(0.2, 0.01, h2a, support_h, v_sig, kAlphaMin, kAlphaMax) ==
          Approx(loc).epsilon(kRoundOff));
    // no compression: alpha_loc is alpha_min
    CHECK(CullenDehnenSwitch::update(0.05, 0.01, 0.0, support_h, v_sig, kAlphaMin, kAlphaMax) ==
          Approx(kAlphaMin).epsilon(kRoundOff));
  }
  SECTION("from above, alpha decays to alpha_loc on tau = H / (2 l v_sig)") {
    const double h2a = 0.5, alpha = 0.9;
    const double loc = alpha_loc(h2a, v_sig);
    const double tau = support_h / (2.0 * kCullenDehnenL * v_sig);  // 5
    for (const double dt : {0.1, 1.0, 5.0}) {
      const double expected = loc + (alpha - loc) * std::exp(-dt / tau);
      CHECK(CullenDehnenSwitch::update(alpha, dt, h2a, support_h, v_sig, kAlphaMin, kAlphaMax) ==
            Approx(expected).epsilon(kRoundOff));
    }
  }
  SECTION("end_step: A = -d(div v)/dt where div v < 0, with H = support h") {
    const std::vector<Particle> ps = {{0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 1.0}, {1.0, 0.0, 1.0, 0.25, 1.0, 1.0, 1.0, 1.0}};
    const Fluid f = make_fluid(ps);
    ParticleState s = make_state(f);
    s.alpha = {0.15, 0.8};
    CullenDehnenSwitch cd(kAlphaMax, kAlphaMin, KernelM4::kSupport);
    cd.div_v_previous() = {-1.0, 0.5};
    const std::vector<double> div_v = {-3.0, 0.2};
    const std::vector<double> alpha0 = s.alpha;
    const double dt = 0.1;
    switch_step(cd, dt, s, f, div_v, {1.5, 2.5});
    // particle 0 compresses faster: A = 20, alpha rises to alpha_loc
    const double big_h0 = KernelM4::kSupport * ps[0].h;
    const double a0 = -(div_v[0] - (-1.0)) / dt;
    CHECK(s.alpha[0] == Approx(alpha_loc(big_h0 * big_h0 * a0, 1.5)).epsilon(kRoundOff));
    // particle 1 expands: A = 0, alpha decays to alpha_min
    const double big_h1 = KernelM4::kSupport * ps[1].h;
    const double tau1 = big_h1 / (2.0 * kCullenDehnenL * 2.5);
    CHECK(s.alpha[1] == Approx(kAlphaMin + (alpha0[1] - kAlphaMin) * std::exp(-dt / tau1)).epsilon(kRoundOff));
    CHECK(cd.div_v_previous() == div_v);
  }
  SECTION("the signal velocity over the support: cbar_ij - min(w_ij, 0)") {
    const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
    const Fluid f = make_fluid(ps);
    CullenDehnenSignal cd;
    CullenDehnenSignal::Sum sum_i, sum_j;
    PairForce unused;
    cd.pair(make_pair<KernelM4>(f, 0, 1), {}, {}, unused, sum_i, sum_j);
    const double w = (ps[0].v - ps[1].v) * (ps[0].x - ps[1].x) / std::abs(ps[0].x - ps[1].x);
    const double expected = (ps[0].cs + ps[1].cs) / 2.0 - std::min(w, 0.0);
    CHECK(sum_i.v_sig == Approx(expected).epsilon(kRoundOff));
    CHECK(sum_j.v_sig == Approx(expected).epsilon(kRoundOff));
  }
}

namespace {

// Price et al. (2018) PASA 35, e031 (Phantom's form of the Cullen-Dehnen
// switch, 1D): alpha_loc = max(alpha_min, min(alpha_max, 10 h^2 A / cs^2)),
// A = max(-d(div v)/dt, 0), decay on tau = h / (0.1 cs), implicit.
constexpr double kPrice18L = 0.1;
double price18_loc(double h, double a, double cs) {
  return std::max(kAlphaMin, std::min(kAlphaMax, 10.0 * h * h * a / (cs * cs)));
}

}  // namespace

TEST_CASE("Price (2018) switch: alpha_loc from 10 h^2 A / cs^2, the jump and the implicit decay", "[unit][terms]") {
  // Particles with h = 0.5, cs = 2 and h = 0.25, cs = 1 (positions play no part).
  const std::vector<Particle> ps = {{0.0, 0.0, 1.0, 0.5, 1.0, 1.0, 1.0, 2.0}, {1.0, 0.0, 1.0, 0.25, 1.0, 1.0, 1.0, 1.0}};
  const Fluid f = make_fluid(ps);
  Price18Switch sw(kAlphaMax, kAlphaMin);
  SECTION("alpha_loc: proportional to A below alpha_max, capped at it, alpha_min without compression") {
    CHECK(Price18Switch::alpha_loc(10.0 * 0.25 * 0.4, 4.0, kAlphaMin, kAlphaMax) == Approx(0.25).epsilon(kRoundOff));
    CHECK(Price18Switch::alpha_loc(10.0 * 0.25 * 4.0, 4.0, kAlphaMin, kAlphaMax) == kAlphaMax);
    CHECK(Price18Switch::alpha_loc(0.0, 4.0, kAlphaMin, kAlphaMax) == kAlphaMin);
    CHECK(Price18Switch::alpha_loc(1e-3, 4.0, kAlphaMin, kAlphaMax) == kAlphaMin);
    CHECK(Price18Switch::alpha_loc(1.0, 0.0, kAlphaMin, kAlphaMax) == kAlphaMax);  // cold gas
  }
  SECTION("end_step: a rising compression lifts alpha to alpha_loc, at either sign of div v") {
    ParticleState s = make_state(f);
    s.alpha = {0.1, 0.1};
    sw.div_v_previous() = {-1.0, 0.6};
    const double dt = 0.1;
    const std::vector<double> div_v = {-1.02, 0.5};  // A = 0.2 and 1
    switch_step(sw, dt, s, f, div_v);
    CHECK(s.alpha[0] == Approx(price18_loc(0.5, 0.2, 2.0)).epsilon(kRoundOff));  // 0.125
    CHECK(s.alpha[1] == Approx(price18_loc(0.25, 1.0, 1.0)).epsilon(kRoundOff));  // 0.625, where div v > 0
    CHECK(s.alpha[1] > 0.6);
    CHECK(sw.div_v_previous() == div_v);
  }
  SECTION("end_step: above alpha_loc, the backward-Euler decay on tau = h / (0.1 cs)") {
    ParticleState s = make_state(f);
    const double alpha0[] = {0.9, 0.6};
    s.alpha = {alpha0[0], alpha0[1]};
    sw.div_v_previous() = {0.0, 0.0};
    const double dt = 0.05;
    const std::vector<double> div_v = {0.5, -0.01};  // A = 0 and 0.2
    switch_step(sw, dt, s, f, div_v);
    const double loc[] = {kAlphaMin, price18_loc(0.25, 0.2, 1.0)};  // 0.1, 0.125
    for (std::size_t i = 0; i < 2; ++i) {
      const double inv_tau = kPrice18L * ps[i].cs / ps[i].h;
      CHECK(s.alpha[i] == Approx((alpha0[i] + dt * loc[i] * inv_tau) / (1.0 + dt * inv_tau)).epsilon(kRoundOff));
    }
    // a short step decays at the rate (alpha - alpha_loc) / tau
    ParticleState t = make_state(f);
    t.alpha = {0.9, 0.6};
    sw.div_v_previous() = {0.5, 0.5};
    switch_step(sw, 1e-6, t, f, {0.5, 0.5});
    CHECK(0.9 - t.alpha[0] == Approx((0.9 - kAlphaMin) * kPrice18L * 2.0 / 0.5 * 1e-6).epsilon(1e-5));
  }
}

TEST_CASE("Courant and force conditions against their formulas", "[unit][terms]") {
  // Three particles: an approaching pair (0, 1) and a receding one (1, 2).
  const std::vector<Particle> ps = {{0.0, 0.4, 1.0, 0.5, 1.0, 1.0, 1.0, 1.2},
                                    {0.6, -0.3, 1.0, 0.4, 1.0, 1.0, 1.0, 0.8},
                                    {1.2, 0.5, 1.0, 0.7, 1.0, 1.0, 1.0, 1.5}};
  const Fluid f = make_fluid(ps);
  ParticleState s = make_state(f);
  Rates rates;
  rates.resize(s.size());
  rates.dv_dt = {-2.0, 0.5, 8.0};
  const TermContext ctx{s, rates, f, 0, s.size()};
  constexpr double kCourant = 0.3, kBetaSignal = 2.0;

  auto run = [&](const CourantCondition& cc) {
    std::vector<CourantCondition::Sum> sums;
    for (std::size_t k = 0; k < f.size(); ++k) sums.push_back(cc.start(f, k));
    for (std::size_t i = 0; i + 1 < f.size(); ++i) {
      CourantCondition::Sum sum_i, sum_j;
      PairForce unused;
      cc.pair(make_pair<KernelM4>(f, i, i + 1), {}, {}, unused, sum_i, sum_j);
      sums[i].merge(sum_i);
      sums[i + 1].merge(sum_j);
    }
    CourantCondition::Limit acc;
    cc.limit_range(f, sums, ctx, 0, f.size(), acc);
    return cc.dt(acc);
  };
  SECTION("signal: dt = C min_i h_i / max_j (cs_i + cs_j - beta min(w_ij, 0))") {
    CourantCondition cc;
    cc.courant = kCourant;
    cc.beta = kBetaSignal;
    cc.sound = false;
    const double w01 = -(ps[0].v - ps[1].v);  // x_01 < 0: w = -v_01 = -0.7
    const double v_sig_01 = ps[0].cs + ps[1].cs - kBetaSignal * w01;
    const double v_sig_12 = ps[1].cs + ps[2].cs;  // receding
    const double expected =
        kCourant * std::min({ps[0].h / v_sig_01, ps[1].h / std::max(v_sig_01, v_sig_12), ps[2].h / v_sig_12});
    CHECK(run(cc) == Approx(expected).epsilon(kRoundOff));
  }
  SECTION("sound: dt = C min_i h_i / max_i cs_i") {
    CourantCondition cc;
    cc.courant = kCourant;
    cc.beta = kBetaSignal;
    cc.sound = true;
    CHECK(run(cc) == Approx(kCourant * 0.4 / 1.5).epsilon(kRoundOff));
  }
  SECTION("force: dt = C_F sqrt(min_i h_i / |dv_dt,i|), off at C_F = 0") {
    ForceCondition fc;
    fc.factor = 0.25;
    ForceCondition::Limit acc;
    fc.limit_range(f, std::vector<TermBase::Sum>(f.size()), ctx, 0, f.size(), acc);
    const double expected = 0.25 * std::sqrt(std::min({0.5 / 2.0, 0.4 / 0.5, 0.7 / 8.0}));
    CHECK(fc.dt(acc) == Approx(expected).epsilon(kRoundOff));
    fc.factor = 0.0;
    ForceCondition::Limit none;
    fc.limit_range(f, std::vector<TermBase::Sum>(f.size()), ctx, 0, f.size(), none);
    CHECK(std::isinf(fc.dt(none)));
  }
}

TEST_CASE("the end and limit loops read each real particle at its extended index", "[unit][terms]") {
  // Three ghosts, then a whole block of kPairBlock real particles (the
  // loops' constant count) and five more, called block by block as the
  // pass calls them. Every value differs from its neighbours', so a sum
  // or a fluid value read at the real index instead of the extended one
  // (first_real = 3 apart), or a block's start taken wrongly, shows.
  constexpr std::size_t kGhosts = 3, kReal = kPairBlock + 5, kMovingFirst = 2, kMovingLast = kReal - 2;
  std::vector<Particle> ps;
  for (std::size_t k = 0; k < kGhosts + kReal; ++k) {
    const auto at = [k](std::size_t mul, std::size_t mod) { return static_cast<double>((k * mul) % mod); };
    // cs rising with k, so that the largest of a shifted range differs
    ps.push_back({0.1 * static_cast<double>(k), 0.0, 1.0, 0.5 + 0.01 * at(5, 13), 1.0 + 0.02 * at(3, 7), 1.0, 1.0,
                  1.0 + 0.01 * static_cast<double>(k), 1.0 + 0.005 * at(2, 9)});
  }
  Fluid f = make_fluid(ps);
  f.layer.first_real = kGhosts;
  f.layer.n_real = kReal;
  ParticleState s;
  s.resize(kReal);
  Rates rates;
  rates.resize(kReal);
  for (std::size_t i = 0; i < kReal; ++i) {
    s.h[i] = 0.4 + 0.01 * static_cast<double>((i * 4) % 17);
    rates.dv_dt[i] = static_cast<double>((i * 3) % 8) - 3.0;  // one in eight is 0
  }
  std::vector<VelocityDivergence::Sum> div_sums(f.size());
  std::vector<CourantCondition::Sum> signal(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    div_sums[k].sum = 0.1 * static_cast<double>((k * 5) % 9) - 0.4;
    signal[k].v_sig = 1.0 + 0.1 * static_cast<double>((k * 3) % 7);
  }
  TermContext ctx{s, rates, f, kMovingFirst, kMovingLast};
  const auto by_block = [&](std::size_t first, std::size_t last, auto&& loop) {
    for (std::size_t i0 = 0; i0 < kReal; i0 += kPairBlock) {
      const std::size_t i1 = std::min(i0 + kPairBlock, kReal);
      loop(std::clamp(first, i0, i1), std::clamp(last, i0, i1));
    }
  };

  VelocityDivergence div{{}, true, true, {}};
  div.init(s);
  by_block(0, kReal, [&](std::size_t i0, std::size_t i1) { div.end_range(f, div_sums, ctx, i0, i1); });
  for (std::size_t i = 0; i < kReal; ++i) {
    const std::size_t k = i + kGhosts;
    const double expected = -div_sums[k].sum / (f.omega[k] * f.rho[k]);
    INFO("particle " << i);
    CHECK(div.div_v[i] == expected);
    CHECK(rates.dh_dt[i] == s.h[i] * expected);
  }

  double h_over_v_sig = std::numeric_limits<double>::infinity(), h_min = h_over_v_sig, h_over_a = h_over_v_sig;
  double cs_max = 0.0;
  for (std::size_t i = kMovingFirst; i < kMovingLast; ++i) {
    const std::size_t k = i + kGhosts;
    h_over_v_sig = std::min(h_over_v_sig, s.h[i] / signal[k].v_sig);
    h_min = std::min(h_min, s.h[i]);
    cs_max = std::max(cs_max, f.cs[k]);
    if (rates.dv_dt[i] != 0.0) h_over_a = std::min(h_over_a, s.h[i] / std::abs(rates.dv_dt[i]));
  }
  for (const bool sound : {false, true}) {
    const CourantCondition cc{{}, 0.3, 2.0, sound};
    CourantCondition::Limit acc;
    by_block(kMovingFirst, kMovingLast,
             [&](std::size_t m0, std::size_t m1) { cc.limit_range(f, signal, ctx, m0, m1, acc); });
    INFO((sound ? "sound" : "signal"));
    CHECK(cc.dt(acc) == (sound ? 0.3 * h_min / cs_max : 0.3 * h_over_v_sig));
  }
  const ForceCondition fc{{}, 0.25};
  ForceCondition::Limit acc;
  const std::vector<TermBase::Sum> none(f.size());
  by_block(kMovingFirst, kMovingLast,
           [&](std::size_t m0, std::size_t m1) { fc.limit_range(f, none, ctx, m0, m1, acc); });
  CHECK(fc.dt(acc) == 0.25 * std::sqrt(h_over_a));
}

TEST_CASE("the conditions' folds: the extreme in any lane and the tail, NaN passed over", "[unit][terms]") {
  // fold_min and fold_max keep four lanes, then a tail of up to three: the
  // extreme put at every place of ranges from 0 to 11 long, from offsets 0
  // and 3, must come out, and a NaN anywhere must change nothing.
  std::vector<double> values(16);
  for (std::size_t i0 : {0, 3})
    for (std::size_t n = 0; n <= 11; ++n)
      for (std::size_t at = i0; at < i0 + n; ++at) {
        for (std::size_t i = 0; i < values.size(); ++i) values[i] = 10.0 + static_cast<double>((i * 7) % 5);
        values[at] = 1.0;
        double least = 100.0;
        fold_min(i0, i0 + n, least, [&](std::size_t i) { return values[i]; });
        INFO("min, from " << i0 << ", " << n << " long, the least at " << at);
        CHECK(least == 1.0);
        values[at] = 50.0;
        double most = 0.0;
        fold_max(i0, i0 + n, most, [&](std::size_t i) { return values[i]; });
        INFO("max");
        CHECK(most == 50.0);
        values[at] = std::numeric_limits<double>::quiet_NaN();
        double expected = 12.5;
        for (std::size_t i = i0; i < i0 + n; ++i)
          if (i != at) expected = std::min(expected, values[i]);
        double start = 12.5;
        fold_min(i0, i0 + n, start, [&](std::size_t i) { return values[i]; });
        INFO("NaN");
        CHECK(start == expected);
      }
  // an empty range leaves the start as it was
  double least = 2.0;
  fold_min(5, 5, least, [](std::size_t) { return 0.0; });
  CHECK(least == 2.0);
  // an extreme just outside the range, on either side, is not read
  for (std::size_t i0 : {1, 4})
    for (std::size_t n = 1; n <= 9; ++n) {
      for (std::size_t i = 0; i < values.size(); ++i) values[i] = 10.0 + static_cast<double>((i * 7) % 5);
      double want_low = 100.0, want_high = 0.0;
      for (std::size_t i = i0; i < i0 + n; ++i) {
        want_low = std::min(want_low, values[i]);
        want_high = std::max(want_high, values[i]);
      }
      values[i0 - 1] = values[i0 + n] = 1.0;
      double low = 100.0, high = 0.0;
      fold_min(i0, i0 + n, low, [&](std::size_t i) { return values[i]; });
      values[i0 - 1] = values[i0 + n] = 50.0;
      fold_max(i0, i0 + n, high, [&](std::size_t i) { return values[i]; });
      INFO("from " << i0 << ", " << n << " long");
      CHECK(low == want_low);
      CHECK(high == want_high);
    }
}

TEST_CASE("summation density and h = eta m / rho on a lattice, Omega against a finite difference",
          "[unit][terms]") {
  const double h_guess = kEtaLattice * kDx * 1.3;  // a poor start for the solve
  const Fluid f = make_lattice(h_guess);
  SECTION("density_sum: the lattice sum and its h derivative") {
    const double h = kEtaLattice * kDx;
    const auto [rho, drho_dh] = density_sum<KernelM4>(f, kCentre, h);
    CHECK(rho == Approx(lattice_rho(f, kCentre, h)).epsilon(kRoundOff));
    // central difference, error (dh)^2 rho''' / 6: about 1e-8 relative here
    const double dh = 1e-5 * h;
    const double fd = (lattice_rho(f, kCentre, h + dh) - lattice_rho(f, kCentre, h - dh)) / (2.0 * dh);
    CHECK(drho_dh == Approx(fd).epsilon(1e-6));
  }
  SECTION("AdaptiveSmoothing::solve: rho = rho_sum(h), h = eta m / rho, Omega = 1 + h / rho drho/dh") {
    const AdaptiveSmoothing<KernelM4> rule{kEtaLattice, 1e-5};  // h to about 1e-10
    const double m = f.m[kCentre];
    const DensityResult res = rule.solve(f, kCentre, h_guess, m);
    REQUIRE(res.ok);
    const double rho_sum = lattice_rho(f, kCentre, res.h);
    CHECK(res.rho == Approx(rho_sum).epsilon(1e-9));
    CHECK(res.h == Approx(kEtaLattice * m / res.rho).epsilon(1e-9));
    // on a lattice rho is close to m / dx, so h is close to eta dx
    CHECK(res.h == Approx(kEtaLattice * kDx).epsilon(1e-2));
    const double dh = 1e-5 * res.h;
    const double fd = (lattice_rho(f, kCentre, res.h + dh) - lattice_rho(f, kCentre, res.h - dh)) / (2.0 * dh);
    // Omega = 1 - (dh/drho) sum m dW/dh, dh/drho = -h / rho
    INFO("Omega " << res.omega << ", h / rho drho/dh " << res.h / rho_sum * fd);
    CHECK(res.omega == Approx(1.0 + res.h / rho_sum * fd).epsilon(1e-6));
  }
  SECTION("FixedSmoothing keeps h, sums rho and has Omega = 1") {
    const FixedSmoothing<KernelM4> rule;
    const DensityResult res = rule.solve(f, kCentre, h_guess, f.m[kCentre]);
    CHECK(res.h == h_guess);
    CHECK(res.rho == Approx(lattice_rho(f, kCentre, h_guess)).epsilon(kRoundOff));
    CHECK(res.omega == 1.0);
  }
}

namespace {

constexpr double kGammaGsph = 1.4;
constexpr double kWeakJump = 0.05;

// Riemann problems (rho, v, p left | right) for the star-state checks:
// Sod, Toro (2009) tests 1-5's states, a strong shock and two weak jumps.
struct StatePair {
  riemann::State left, right;
};
const StatePair kStarCases[] = {
    {{1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}},           // Sod
    {{1.0, 0.75, 1.0}, {0.125, 0.0, 0.1}},          // Toro test 1
    {{1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}},            // test 2, two rarefactions
    {{1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}},         // test 3
    {{5.99924, 19.5975, 460.894}, {5.99242, -6.19633, 46.095}},  // test 5
    {{1.0, 0.3, 1.0}, {0.5, -0.2, 0.32}},           // the pair of left_particle / right_particle
    {{1.0, 0.0, 1.0}, {1.01, -0.005, 1.02}},        // weak
    {{1.0, 0.01, 1.0}, {0.99, 0.0, 0.985}},         // weak
};

// Godunov SPH's pair, written out (terms/godunov_force.hpp's header),
// with the exact star state of riemann::Solver for the first-order states:
//   force = p* (P_i grad_i + P_j grad_j), P = 1 / (Omega rho^2),
//   heat_i = force (v_i - v*), heat_j = force (v* - v_j)
PairForce gsph_pair_expected(const Particle& a, const Particle& b) {
  const riemann::Solver exact({a.rho, a.v, a.p}, {b.rho, b.v, b.p}, kGammaGsph);
  const double p_star = exact.star().p_star, v_star = exact.star().v_star;
  const double force = p_star * (m4_grad(a.x, b.x, a.h) / (a.omega * a.rho * a.rho) +
                                 m4_grad(a.x, b.x, b.h) / (b.omega * b.rho * b.rho));
  return {force, force * (a.v - v_star), force * (v_star - b.v)};
}

template <class Term>
void check_gsph_pair_conserves(const Term& term) {
  const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
  const Fluid f = make_fluid(ps);
  const PairForce out = pair_force(term, f, make_state(f));
  const double m_i = ps[0].m, m_j = ps[1].m;
  const double dv_i = -m_j * out.force, dv_j = m_i * out.force;
  const double du_i = m_j * out.heat_i, du_j = m_i * out.heat_j;
  CHECK(m_i * dv_i + m_j * dv_j == Approx(0.0).margin(kRoundOff));
  // the pair's kinetic energy change plus its heating: zero
  CHECK(m_i * ps[0].v * dv_i + m_j * ps[1].v * dv_j + m_i * du_i + m_j * du_j == Approx(0.0).margin(kRoundOff));
  CHECK(out.force > 0.0);  // p* > 0 pushes the pair apart
  // the pair's net heating is its compression work: v_ij > 0 here
  CHECK(out.heat_i + out.heat_j > 0.0);
  // mirrored (j's particle on the left): the same force, the heats swapped
  const Fluid g = make_fluid(mirrored(ps));
  const PairForce back = pair_force(term, g, make_state(g));
  CHECK(back.force == Approx(out.force).epsilon(kRoundOff));
  CHECK(back.heat_i == Approx(out.heat_j).epsilon(kRoundOff));
  CHECK(back.heat_j == Approx(out.heat_i).epsilon(kRoundOff));
}

}  // namespace

TEST_CASE("exact star state: riemann::Solver's p_star and v_star for every pair of states", "[unit][terms][gsph]") {
  const ExactStar star{kGammaGsph};
  for (const StatePair& c : kStarCases) {
    const riemann::Solver exact(c.left, c.right, kGammaGsph);
    const riemann::StarState s = star(c.left, c.right);
    INFO("left " << c.left.rho << " " << c.left.v << " " << c.left.p << " | right " << c.right.rho << " "
                 << c.right.v << " " << c.right.p);
    CHECK(s.status == riemann::StarStatus::kOk);
    CHECK(s.p_star == exact.star().p_star);  // one implementation: the same bits
    CHECK(s.v_star == exact.star().v_star);
  }
  // vacuum generated (Toro 2009, sect. 4.6: v_R - v_L = 8 > 2 (a_L + a_R) / (gamma - 1) = 7.5)
  const riemann::StarState apart = star({1.0, -4.0, 0.4}, {1.0, 4.0, 0.4});
  CHECK(apart.vacuum);
  CHECK(apart.p_star == 0.0);
  CHECK(apart.v_star == Approx(0.0).margin(kRoundOff));
}

TEST_CASE("HLLC star state: close to the exact one, closer on weak jumps, p* = 0 for vacuum", "[unit][terms][gsph]") {
  const HllcStar star{kGammaGsph};
  for (const StatePair& c : kStarCases) {
    const riemann::Solver exact(c.left, c.right, kGammaGsph);
    const riemann::StarState s = star(c.left, c.right);
    const double p_exact = exact.star().p_star, v_exact = exact.star().v_star;
    INFO("left " << c.left.rho << " " << c.left.v << " " << c.left.p << " | right " << c.right.rho << " "
                 << c.right.v << " " << c.right.p << ": p* " << s.p_star << " (exact " << p_exact << "), v* "
                 << s.v_star << " (exact " << v_exact << ")");
    // The scale of velocities here: the larger sound speed; a weak problem
    // has jumps of a few per cent in rho, p and v / a.
    const double a = std::sqrt(kGammaGsph * std::max(c.left.p / c.left.rho, c.right.p / c.right.rho));
    const double jump = std::max({std::abs(c.left.p - c.right.p) / std::min(c.left.p, c.right.p),
                                  std::abs(c.left.rho - c.right.rho) / std::min(c.left.rho, c.right.rho),
                                  std::abs(c.left.v - c.right.v) / a});
    CHECK(s.p_star >= 0.0);
    if (jump < kWeakJump) {
      // the error is second order in the jump: measured 1.0e-5 and 5.5e-7
      // relative in p*, 7.4e-6 a and 4.2e-7 a in v* (jumps 2% and 1.5%)
      CHECK(s.p_star == Approx(p_exact).epsilon(1e-4));
      CHECK(s.v_star == Approx(v_exact).margin(1e-5 * a));
    } else {
      // HLLC's star state is an average over the fans, not theirs: measured
      // worst 27% in p* (Toro's test 5), 0.27 a in v* (Sod), and p* = 0 for
      // the 123 problem's 0.0019 (a margin of 1% of the larger pressure).
      CHECK(s.p_star == Approx(p_exact).epsilon(0.3).margin(0.01 * std::max(c.left.p, c.right.p)));
      CHECK(s.v_star == Approx(v_exact).margin(0.3 * a));
    }
  }
  const riemann::StarState apart = star({1.0, -4.0, 0.4}, {1.0, 4.0, 0.4});
  CHECK(apart.p_star == 0.0);
  CHECK(apart.v_star == Approx(0.0).margin(kRoundOff));
}

TEST_CASE("Godunov SPH pair with the exact solver: the written-out force and heating", "[unit][terms][gsph]") {
  const std::vector<Particle> ps = {left_particle(0.3), right_particle(-0.2)};
  const Fluid f = make_fluid(ps);
  const PairForce e = gsph_pair_expected(ps[0], ps[1]);
  const PairForce out = pair_force(GodunovForce<ExactStar, FirstOrder, true>{{}, {kGammaGsph}}, f, make_state(f));
  CHECK(out.force == Approx(e.force).epsilon(kRoundOff));
  CHECK(out.heat_i == Approx(e.heat_i).epsilon(kRoundOff));
  CHECK(out.heat_j == Approx(e.heat_j).epsilon(kRoundOff));
}

TEST_CASE("Godunov SPH pair: momentum and energy conserved per pair for each solver and order",
          "[unit][terms][gsph]") {
  SECTION("exact first") { check_gsph_pair_conserves(GodunovForce<ExactStar, FirstOrder, true>{{}, {kGammaGsph}}); }
  SECTION("exact second") { check_gsph_pair_conserves(GodunovForce<ExactStar, SecondOrder, true>{{}, {kGammaGsph}}); }
  SECTION("hllc first") { check_gsph_pair_conserves(GodunovForce<HllcStar, FirstOrder, false>{{}, {kGammaGsph}}); }
  SECTION("hllc second") { check_gsph_pair_conserves(GodunovForce<HllcStar, SecondOrder, false>{{}, {kGammaGsph}}); }
}

namespace {

// The rates of lattice particle k from all its pairs, as the pass sums them.
template <class Term>
std::pair<double, double> lattice_rates(const Term& term, const Fluid& f, std::size_t k) {
  const ParticleState s = make_state(f);
  double dv = 0.0, du = 0.0;
  for (std::size_t j = 0; j < f.size(); ++j) {
    if (j == k) continue;
    const std::size_t left = std::min(j, k), right = std::max(j, k);
    const Pair pr = make_pair<KernelM4>(f, left, right);
    PairForce out;
    typename Term::Sum sum_i{}, sum_j{};
    term.pair(pr, input_of(term, s, left, f, left), input_of(term, s, right, f, right), out, sum_i, sum_j);
    const double m_other = f.m[j];
    dv += k == left ? -m_other * out.force : m_other * out.force;
    du += m_other * (k == left ? out.heat_i : out.heat_j);
  }
  return {dv, du};
}

}  // namespace

TEST_CASE("Godunov SPH on a uniform state: no force or heating, first and second order alike",
          "[unit][terms][gsph]") {
  Fluid f = make_lattice(kEtaLattice * kDx);
  for (std::size_t k = 0; k < f.size(); ++k) {
    f.rho[k] = 1.0;
    f.v[k] = 0.2;
    f.p[k] = 0.7;
  }
  const GodunovForce<ExactStar, FirstOrder, false> first{{}, {kGammaGsph}};
  const GodunovForce<ExactStar, SecondOrder, false> second{{}, {kGammaGsph}};
  const SecondOrder::Slopes slopes = SecondOrder::slopes(f, kCentre);
  CHECK(slopes.rho == 0.0);
  CHECK(slopes.v == 0.0);
  CHECK(slopes.p == 0.0);
  const auto [dv_first, du_first] = lattice_rates(first, f, kCentre);
  const auto [dv_second, du_second] = lattice_rates(second, f, kCentre);
  // p* = p and v* = v for equal states: the kernel's odd gradient cancels
  // pair by pair on the symmetric lattice, and v_i - v* = 0.
  CHECK(dv_first == Approx(0.0).margin(kRoundOff));
  CHECK(du_first == 0.0);
  CHECK(dv_second == dv_first);
  CHECK(du_second == du_first);
}

TEST_CASE("second-order slopes: van Leer's limiter, zero at an extremum, exact on a line", "[unit][terms][gsph]") {
  // three particles 0.1 apart; rho differences 0.1 and 0.3 to the left and
  // right of the middle one: d_- = 1, d_+ = 3, s = 2 d_- d_+ / (d_- + d_+) = 1.5
  std::vector<Particle> ps = {left_particle(0.0), left_particle(0.0), left_particle(0.0)};
  for (std::size_t k = 0; k < ps.size(); ++k) ps[k].x = 0.1 * static_cast<double>(k);
  ps[0].rho = 1.0;
  ps[1].rho = 1.1;
  ps[2].rho = 1.4;
  // v: a maximum at the middle (an extremum): slope 0
  ps[0].v = 0.1;
  ps[1].v = 0.5;
  ps[2].v = 0.2;
  // p: on a line, slope 2 on both sides: the limited slope is the line's
  ps[0].p = 1.0;
  ps[1].p = 1.2;
  ps[2].p = 1.4;
  const Fluid f = make_fluid(ps);
  const SecondOrder::Slopes s = SecondOrder::slopes(f, 1);
  CHECK(s.rho == Approx(1.5).epsilon(kRoundOff));
  CHECK(s.v == 0.0);
  CHECK(s.p == Approx(2.0).epsilon(kRoundOff));
  // the ends of the extended particles (an open end) have none
  CHECK(SecondOrder::slopes(f, 0).rho == 0.0);
  CHECK(SecondOrder::slopes(f, 2).p == 0.0);
  // a face value: half the spacing along the slope, kept between the two particles
  CHECK(SecondOrder::face(1.1, 1.5, 1.4, 0.05) == Approx(1.175).epsilon(kRoundOff));
  CHECK(SecondOrder::face(1.1, 1.5, 1.4, 0.5) == 1.4);
  CHECK(SecondOrder::face(1.1, 1.5, 1.0, 0.05) == 1.1);
}

TEST_CASE("second-order gsph pair: the Riemann problem between the limited states at the midpoint",
          "[unit][terms][gsph]") {
  // Four particles 0.1 apart; each profile's differences 1 : 2 : 1, so the
  // middle pair's particles have van Leer slopes 2 d_- d_+ / (d_- + d_+) =
  // 4/3 of the unit difference, and their states at the midpoint, 0.05 away:
  //   rho 1, 1.1, 1.3, 1.4:   left 1.1 + 0.05 (4/3),  right 1.3 - 0.05 (4/3)
  //   v 0.5, 0.4, 0.2, 0.1:   left 0.4 - 0.05 (4/3),  right 0.2 + 0.05 (4/3)
  //   p 1, 1.2, 1.6, 1.8:     left 1.2 + 0.1 (4/3),   right 1.6 - 0.1 (4/3)
  const double rho[] = {1.0, 1.1, 1.3, 1.4}, v[] = {0.5, 0.4, 0.2, 0.1}, p[] = {1.0, 1.2, 1.6, 1.8};
  std::vector<Particle> ps;
  for (int k = 0; k < 4; ++k) ps.push_back({0.1 * k, v[k], 0.1, 0.1, rho[k], 1.0, p[k], 1.0, 1.0});
  const Fluid f = make_fluid(ps);
  const ParticleState s = make_state(f);
  const GodunovForce<ExactStar, SecondOrder, false> term{{}, {kGammaGsph}};
  const Pair pr = make_pair<KernelM4>(f, 1, 2);
  PairForce out;
  GodunovForce<ExactStar, SecondOrder, false>::Sum sum_i{}, sum_j{};
  term.pair(pr, input_of(term, s, 1, f, 1), input_of(term, s, 2, f, 2), out, sum_i, sum_j);
  const double third = 4.0 / 3.0;
  const riemann::Solver exact({1.1 + 0.05 * third, 0.4 - 0.05 * third, 1.2 + 0.1 * third},
                              {1.3 - 0.05 * third, 0.2 + 0.05 * third, 1.6 - 0.1 * third}, kGammaGsph);
  const double p_star = exact.star().p_star, v_star = exact.star().v_star;
  const Particle &a = ps[1], &b = ps[2];
  const double force =
      p_star * (m4_grad(a.x, b.x, a.h) / (a.rho * a.rho) + m4_grad(a.x, b.x, b.h) / (b.rho * b.rho));
  CHECK(out.force == Approx(force).epsilon(1e-10));
  CHECK(out.heat_i == Approx(force * (a.v - v_star)).epsilon(1e-10));
  CHECK(out.heat_j == Approx(force * (v_star - b.v)).epsilon(1e-10));
  // first order solves the particles' own states instead: a different p*
  const GodunovForce<ExactStar, FirstOrder, false> first{{}, {kGammaGsph}};
  PairForce own;
  first.pair(pr, input_of(first, s, 1, f, 1), input_of(first, s, 2, f, 2), own, sum_i, sum_j);
  CHECK(std::abs(own.force - out.force) > 1e-3 * out.force);
}

namespace {

// Four particles 0.1 apart for the reconstructed dissipation of the middle
// pair (1, 2), h_1 = 0.1 and h_2 = 0.12, so that r / max(h) = 0.1 / 0.12.
// v and u with differences chosen so that the two particles' van Leer
// slopes differ (a limiter that took their plain mean would show):
//   v 0.5, 0.4, 0.2, 0.15: d = -1, -2, -0.5 per unit x
//     s_1 = 2 (-1)(-2) / (-3) = -4/3,  s_2 = 2 (-2)(-0.5) / (-2.5) = -0.8
//   u 1.0, 1.3, 1.9, 2.0:  d = 3, 6, 1
//     s_1 = 2 (3)(6) / 9 = 4,           s_2 = 2 (6)(1) / 7 = 12/7
std::vector<Particle> reconstruction_particles() {
  const double v[] = {0.5, 0.4, 0.2, 0.15}, u[] = {1.0, 1.3, 1.9, 2.0}, h[] = {0.1, 0.1, 0.12, 0.12};
  const double rho[] = {1.0, 1.1, 0.9, 0.8}, p[] = {1.0, 1.2, 0.7, 0.6}, cs[] = {1.1, 1.2, 1.0, 0.9};
  std::vector<Particle> ps;
  for (int k = 0; k < 4; ++k) ps.push_back({0.1 * k, v[k], 0.1, h[k], rho[k], u[k], p[k], cs[k], 1.0});
  return ps;
}

// The reconstructed jump of the middle pair written out (Rosswog 2020,
// MNRAS 498, 4230, eqs. 17 and 21-23, in 1D): q_1 - q_2 + r D L, with L the
// harmonic mean of the slopes and D = exp(-((eta_12 - eta_crit) / 0.2)^2)
// for eta_12 = r / max(h_1, h_2) < eta_crit; kept between 0 and q_1 - q_2.
double written_jump(double q_1, double s_1, double q_2, double s_2, double eta_crit) {
  const double r = 0.1, eta_12 = 0.1 / 0.12;
  const double harmonic = s_1 * s_2 > 0.0 ? 2.0 * s_1 * s_2 / (s_1 + s_2) : 0.0;
  const double d = eta_12 < eta_crit ? std::exp(-std::pow((eta_12 - eta_crit) / 0.2, 2)) : 1.0;
  const double own = q_1 - q_2;
  return std::clamp(own + r * d * harmonic, std::min(own, 0.0), std::max(own, 0.0));
}

// Those particles, their fluid and state; the pair is (1, 2).
struct ReconstructionCase {
  std::vector<Particle> ps = reconstruction_particles();
  Fluid f = make_fluid(ps);
  ParticleState s = make_state(f);
};

template <class Term>
PairForce middle_pair(const Term& term, const Fluid& f, const ParticleState& s) {
  return pair_force(term, f, s, 1, 2);
}

// eta_crit above r / max(h) = 0.833, so that the close-pair damping acts:
// D = exp(-((0.833 - 1) / 0.2)^2) = 0.50
constexpr double kEtaCritDamped = 1.0;
// eta_crit below it: D = 1
constexpr double kEtaCritOff = 0.5;

}  // namespace

TEST_CASE("reconstructed jump: none on a line, all of it at a step, never reversed or larger",
          "[unit][terms][reconstruction]") {
  const std::vector<Particle> ps = {left_particle(0.0), right_particle(0.0)};  // r = 0.7, h 0.5 and 0.6
  const Fluid f = make_fluid(ps);
  const Pair pr = make_pair<KernelM4>(f, 0, 1);
  const LinearJump jump{kEtaCritOff};
  // q on a line of slope -1: q_i - q_j = 0.7, and r L = -0.7 takes it all
  CHECK(jump.jump(pr, 0.7, -1.0, 0.0, -1.0) == Approx(0.0).margin(kRoundOff));
  // a step: the slopes 0 (an extremum of the differences) leave the jump
  CHECK(jump.jump(pr, 0.7, 0.0, 0.0, 0.0) == 0.7);
  // slopes of opposite signs: L = 0
  CHECK(jump.jump(pr, 0.7, -1.0, 0.0, 2.0) == 0.7);
  // steeper than the pair's own difference: the jump goes to 0, not past it
  CHECK(jump.jump(pr, 0.7, -3.0, 0.0, -3.0) == 0.0);
  // slopes that would enlarge the jump: kept at the particles' own
  CHECK(jump.jump(pr, 0.7, 1.0, 0.0, 1.0) == 0.7);
  // part of it: L = 2 (-0.5)(-0.25) / (-0.75) = -1/3, r L = -0.7/3
  CHECK(jump.jump(pr, 0.7, -0.5, 0.0, -0.25) == Approx(0.7 - 0.7 / 3.0).epsilon(kRoundOff));
  // the damping: r / max(h) = 0.7 / 0.6; eta_crit 1.5: D = exp(-((7/6 - 1.5) / 0.2)^2)
  const LinearJump damped{1.5};
  const double d = std::exp(-std::pow((0.7 / 0.6 - 1.5) / 0.2, 2));
  CHECK(damped.damping(pr) == Approx(d).epsilon(kRoundOff));
  CHECK(damped.jump(pr, 0.7, -1.0, 0.0, -1.0) == Approx(0.7 * (1.0 - d)).epsilon(kRoundOff));
  CHECK(jump.damping(pr) == 1.0);
}

TEST_CASE("reconstructed Monaghan (1997) viscosity: the two-particle checks, where slopes are 0",
          "[unit][terms][reconstruction]") {
  // Two particles are the ends of the extended array: slope 0, so the
  // reconstructed jump is the particles' own and Pi_ij the plain one.
  ReconstructedMonaghan97Viscosity<ConstantAlpha> visc{{}, {kAlphaConstant}, kBeta, LinearJump{kEtaCritOff}};
  check_viscosity(visc, kAlphaPair, kAlphaConstant,
                  [](const Particle& a, const Particle& b, double alpha) { return monaghan97_pi(a, b, alpha, kBeta); });
}

TEST_CASE("reconstructed Monaghan (1997) viscosity: Pi_ij of the jump between the states at the midpoint",
          "[unit][terms][reconstruction]") {
  const ReconstructionCase c;
  const std::vector<Particle>& ps = c.ps;
  const Fluid& f = c.f;
  const Particle &a = ps[1], &b = ps[2];
  for (const double eta_crit : {kEtaCritOff, kEtaCritDamped}) {
    ReconstructedMonaghan97Viscosity<ConstantAlpha> visc{{}, {kAlphaConstant}, kBeta, LinearJump{eta_crit}};
    INFO("eta_crit " << eta_crit);
    const PairForce out = middle_pair(visc, f, c.s);
    // w = (v^_1 - v^_2) x_12 / |x_12| = -(v^_1 - v^_2); Monaghan (1997) with it
    const double w = -written_jump(a.v, -4.0 / 3.0, b.v, -0.8, eta_crit);
    REQUIRE(w < 0.0);
    REQUIRE(w > b.v - a.v + 1e-3);  // slower than the particles' own approach, -0.2
    const double pi = -kAlphaConstant / 2.0 * (a.cs + b.cs - kBeta * w) * w / ((a.rho + b.rho) / 2.0);
    const Expected e = viscous_pair(a, b, pi);
    CHECK(out.force == Approx(e.force).epsilon(kRoundOff));
    CHECK(out.heat_i == Approx(e.heat).epsilon(kRoundOff));
    CHECK(out.heat_j == Approx(e.heat).epsilon(kRoundOff));
  }
  // v linear across the pair (slope -1 everywhere): no viscosity at all,
  // though the pair approaches and the plain viscosity acts
  std::vector<Particle> line = ps;
  for (int k = 0; k < 4; ++k) line[k].v = 0.3 - 0.1 * k;
  const Fluid g = make_fluid(line);
  ReconstructedMonaghan97Viscosity<ConstantAlpha> visc{{}, {kAlphaConstant}, kBeta, LinearJump{kEtaCritOff}};
  const PairForce none = middle_pair(visc, g, make_state(g));
  CHECK(none.force == Approx(0.0).margin(kRoundOff));
  Monaghan97Viscosity<ConstantAlpha> plain{{}, {kAlphaConstant}, kBeta};
  CHECK(middle_pair(plain, g, make_state(g)).force > 0.0);
  // the tube mirrored (x -> -x, v -> -v, order reversed): the same pair force
  std::vector<Particle> mirror;
  for (int k = 3; k >= 0; --k) mirror.push_back({-ps[k].x, -ps[k].v, ps[k].m, ps[k].h, ps[k].rho, ps[k].u, ps[k].p,
                                                 ps[k].cs, ps[k].omega});
  const Fluid m = make_fluid(mirror);
  ReconstructedMonaghan97Viscosity<ConstantAlpha> damped{{}, {kAlphaConstant}, kBeta, LinearJump{kEtaCritDamped}};
  const PairForce there = middle_pair(damped, f, c.s);
  const PairForce back = middle_pair(damped, m, make_state(m));
  CHECK(back.force == Approx(there.force).epsilon(kRoundOff));
  CHECK(back.heat_i == Approx(there.heat_j).epsilon(kRoundOff));
}

TEST_CASE("reconstructed Price (2008) conductivity: the flux of the jump in u at the midpoint",
          "[unit][terms][reconstruction]") {
  constexpr double kAlphaU = 0.7;
  const ReconstructionCase c;
  const Particle &a = c.ps[1], &b = c.ps[2];
  for (const double eta_crit : {kEtaCritOff, kEtaCritDamped}) {
    const ReconstructedPrice08Conductivity cond{{}, kAlphaU, LinearJump{eta_crit}};
    const PairForce out = middle_pair(cond, c.f, c.s);
    INFO("eta_crit " << eta_crit);
    const double u_jump = written_jump(a.u, 4.0, b.u, 12.0 / 7.0, eta_crit);
    REQUIRE(u_jump < 0.0);
    REQUIRE(u_jump > a.u - b.u + 1e-3);  // less than the particles' own difference, -0.6
    const double rho = (a.rho + b.rho) / 2.0;
    const double dw_dr = (m4_dw_dr(0.1, a.h) + m4_dw_dr(0.1, b.h)) / 2.0;
    const double expected = kAlphaU * std::sqrt(std::abs(a.p - b.p) / rho) * u_jump / rho * dw_dr;
    CHECK(out.heat_i == Approx(expected).epsilon(kRoundOff));
    CHECK(out.heat_j == Approx(-expected).epsilon(kRoundOff));
    CHECK(out.heat_i > 0.0);  // j is the hotter: i gains heat
    CHECK(out.force == 0.0);
  }
  // u linear across the pair: no conduction
  std::vector<Particle> line = c.ps;
  for (int k = 0; k < 4; ++k) line[k].u = 1.0 + 0.2 * k;
  const Fluid g = make_fluid(line);
  const ReconstructedPrice08Conductivity cond{{}, kAlphaU, LinearJump{kEtaCritOff}};
  const PairForce none = middle_pair(cond, g, make_state(g));
  CHECK(none.heat_i == Approx(0.0).margin(kRoundOff));
}
