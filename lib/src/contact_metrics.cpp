// Contact metrics against the exact Riemann solution (contact_metrics.hpp;
// the definitions in man/sphtube-compare.1, CONTACT METRICS).
#include "sphtube/contact_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "sphtube/boundary.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/riemann.hpp"
#include "sphtube/text.hpp"

namespace sphtube {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// |v*| below this fraction of the problem's largest speed is v* = 0 (the
// solver's v* of a symmetric collision is 0 only to round-off).
constexpr double kZeroSpeedFraction = 1e-12;

// Particle indices in x order (a snapshot is sorted; a hand-made one need not be).
std::vector<std::size_t> x_order(const std::vector<double>& x) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!std::is_sorted(x.begin(), x.end()))
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
  return order;
}

bool inside(double x, std::pair<double, double> window) { return x >= window.first && x <= window.second; }

// A wave that moves the gas: a shock, or a rarefaction of some width (the
// solver reports a wave of zero strength as a rarefaction with head == tail).
bool is_wave(const riemann::Wave& w) {
  return w.kind == riemann::WaveKind::kShock || (w.kind == riemann::WaveKind::kRarefaction && w.head != w.tail);
}

std::string side_name(bool left) { return left ? "left" : "right"; }

// A value, or the reason there is none.
Metric measured(double value, double x) { return Metric{value, "", x}; }
Metric not_applicable(std::string why, double x = 0.0) { return Metric{std::nullopt, std::move(why), x}; }

struct Problem {
  const SceneParams& p;
  const ParticleState& s;
  std::pair<double, double> window;
  double t;
  riemann::Solver solver;
  double x_contact;

  // The exact state at a particle.
  riemann::State exact(double x) const { return solver.sample(x, p.x0, t); }
};

// Pressure blip and u spike over the particles within kFeatureWidthH h of the contact.
void measure_contact(const Problem& pr, ContactMetrics& out) {
  const riemann::StarRegion& st = pr.solver.star();
  // u = p / ((gamma - 1) rho) on either side of the contact
  const double u_left = st.p_star / ((pr.p.gamma - 1.0) * st.rho_star_left);
  const double u_right = st.p_star / ((pr.p.gamma - 1.0) * st.rho_star_right);
  const double u_lo = std::min(u_left, u_right), u_hi = std::max(u_left, u_right);
  double blip = 0.0, spike = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < pr.s.size(); ++i) {
    const double x = pr.s.x[i];
    if (!inside(x, pr.window) || std::abs(x - pr.x_contact) > kFeatureWidthH * pr.s.h[i]) continue;
    ++count;
    // |p - p*| / p*
    blip = std::max(blip, std::abs(pr.s.p[i] - st.p_star) / st.p_star);
    // u outside [u_lo, u_hi], relative to the bound it passes
    spike = std::max({spike, (pr.s.u[i] - u_hi) / u_hi, (u_lo - pr.s.u[i]) / u_lo});
  }
  if (count == 0) {
    const std::string why = "no particle within " + format_double(kFeatureWidthH) + " h of the contact in the window";
    out.pressure_blip = not_applicable(why, pr.x_contact);
    out.u_spike = not_applicable(why, pr.x_contact);
    return;
  }
  out.pressure_blip = measured(blip, pr.x_contact);
  out.u_spike = measured(spike, pr.x_contact);
}

// The inner edge of a wave (next to the star region): a shock's front, a
// rarefaction's tail; or the contact itself where there is no wave.
double inner_edge(const Problem& pr, const riemann::Wave& w) {
  if (!is_wave(w)) return pr.x_contact;
  return pr.p.x0 + (w.kind == riemann::WaveKind::kShock ? w.speed : w.tail) * pr.t;
}

// max |v - v*| / |v*| on the star plateaus.
void measure_plateaus(const Problem& pr, ContactMetrics& out) {
  const riemann::StarRegion& st = pr.solver.star();
  const double scale = std::max({std::abs(pr.p.left.v), std::abs(pr.p.right.v), std::abs(st.left.head),
                                 std::abs(st.right.head)});
  if (std::abs(st.v_star) <= kZeroSpeedFraction * scale) {
    out.v_oscillation = not_applicable("v* = 0: |v - v*| / |v*| has no scale", pr.x_contact);
    return;
  }
  const double left_edge = inner_edge(pr, st.left), right_edge = inner_edge(pr, st.right);
  double oscillation = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < pr.s.size(); ++i) {
    const double x = pr.s.x[i], margin = kFeatureWidthH * pr.s.h[i], edge = kWaveEdgeWidthH * pr.s.h[i];
    if (!inside(x, pr.window)) continue;
    const bool on_left = x > left_edge + edge && x < pr.x_contact - margin;
    const bool on_right = x > pr.x_contact + margin && x < right_edge - edge;
    if (!on_left && !on_right) continue;
    ++count;
    oscillation = std::max(oscillation, std::abs(pr.s.v[i] - st.v_star) / std::abs(st.v_star));
  }
  if (count == 0) {
    out.v_oscillation = not_applicable("no particle on the star plateaus in the window", pr.x_contact);
    return;
  }
  out.v_oscillation = measured(oscillation, pr.x_contact);
}

// rho overshoot and v dip in the undisturbed gas ahead of each
// rarefaction head, all of it in the window: the bump the start of the
// run sends ahead of the head travels with it some 10 to 40 h ahead (Sod,
// n = 450: its peak 11 h ahead of the exact head), beyond any few h.
void measure_heads(const Problem& pr, ContactMetrics& out) {
  const riemann::StarRegion& st = pr.solver.star();
  const IdealGas eos{pr.p.gamma};
  std::optional<double> rho_most, v_most;
  double x_head = 0.0;
  std::string why = "no rarefaction";
  for (const bool left : {true, false}) {
    const riemann::Wave& w = left ? st.left : st.right;
    if (w.kind != riemann::WaveKind::kRarefaction || !is_wave(w)) continue;
    const PrimitiveState& gas = left ? pr.p.left : pr.p.right;
    const double head = pr.p.x0 + w.head * pr.t;
    const double cs = eos.sound_speed(gas.rho, gas.p);
    // The undisturbed gas lies beyond the head: x < head on the left.
    const double ahead = left ? -1.0 : 1.0;
    const double sign = left ? 1.0 : -1.0;  // mirror image: the same number
    std::size_t count = 0;
    for (std::size_t i = 0; i < pr.s.size(); ++i) {
      const double x = pr.s.x[i];
      if (!inside(x, pr.window) || ahead * (x - head) < 0.0) continue;
      ++count;
      // (rho - rho_s) / rho_s, signed; (v - v_s) / cs_s
      const double rho_rel = (pr.s.rho[i] - gas.rho) / gas.rho;
      const double v_rel = sign * (pr.s.v[i] - gas.v) / cs;
      if (!rho_most || rho_rel > *rho_most) {
        rho_most = rho_rel;
        x_head = head;
      }
      if (!v_most || std::abs(v_rel) > std::abs(*v_most)) v_most = v_rel;
    }
    if (count == 0)
      why = "no particle ahead of the " + side_name(left) + " rarefaction's head in the window";
  }
  if (!rho_most) {
    out.head_rho = not_applicable(why);
    out.head_v = not_applicable(why);
    return;
  }
  out.head_rho = measured(*rho_most, x_head);
  out.head_v = measured(*v_most, x_head);
}

// Of the candidates nearest x_point on either side, the
// relative density error of larger magnitude against rho_at.
template <class DensityAt>
std::optional<double> nearest_error(const ParticleState& s, const std::vector<std::size_t>& candidates,
                                    double x_point, const DensityAt& rho_at) {
  std::optional<std::size_t> below, above;
  for (const std::size_t i : candidates) {
    if (s.x[i] <= x_point && (!below || s.x[i] > s.x[*below])) below = i;
    if (s.x[i] > x_point && (!above || s.x[i] < s.x[*above])) above = i;
  }
  std::optional<double> worst;
  for (const auto& i : {below, above}) {
    if (!i) continue;
    const double rho = rho_at(s.x[*i]);
    const double error = (s.rho[*i] - rho) / rho;  // (rho_i - rho(x_i)) / rho(x_i)
    if (!worst || std::abs(error) > std::abs(*worst)) worst = error;
  }
  return worst;
}

// Two streams colliding at the contact: both waves are shocks.
void measure_collision(const Problem& pr, const std::vector<std::size_t>& order, ContactMetrics& out) {
  const riemann::StarRegion& st = pr.solver.star();
  if (st.left.kind != riemann::WaveKind::kShock || st.right.kind != riemann::WaveKind::kShock) {
    const bool left_not = st.left.kind != riemann::WaveKind::kShock;
    out.collision_rho =
        not_applicable("no collision: the " + side_name(left_not) + " wave is not a shock", pr.x_contact);
    return;
  }
  std::vector<std::size_t> in_window;
  for (const std::size_t i : order)
    if (inside(pr.s.x[i], pr.window)) in_window.push_back(i);
  const auto error = nearest_error(pr.s, in_window, pr.x_contact, [&](double x) { return pr.exact(x).rho; });
  if (!error) {
    out.collision_rho = not_applicable("no particle in the window", pr.x_contact);
    return;
  }
  out.collision_rho = measured(*error, pr.x_contact);
}

// A wall the gas runs into: the density of the particle nearest it against
// the star density of the wall's Riemann problem (gas | mirror image).
void measure_walls(const Problem& pr, const std::vector<std::size_t>& order, ContactMetrics& out) {
  const riemann::StarRegion& central = pr.solver.star();
  std::optional<Metric> worst;
  std::string why = "no wall that the gas runs into";
  for (const bool left : {true, false}) {
    const BoundaryEnd& end = left ? left_end(pr.p) : right_end(pr.p);
    const PrimitiveState& gas = left ? pr.p.left : pr.p.right;
    if (!end.confines() || is_vacuum(gas) || pr.s.size() == 0) continue;
    const auto beyond = end.outside(gas);
    if (!beyond) continue;
    const riemann::State in{gas.rho, gas.v, gas.p}, mirror{beyond->rho, beyond->v, beyond->p};
    const riemann::Solver wall = left ? riemann::Solver(mirror, in, pr.p.gamma) : riemann::Solver(in, mirror, pr.p.gamma);
    const riemann::StarRegion& ws = wall.star();
    if (ws.left.kind != riemann::WaveKind::kShock || ws.right.kind != riemann::WaveKind::kShock) continue;
    const double x_wall = left ? pr.p.xmin : pr.p.xmax;
    // The wall's shock, x_wall + s t, and the central wave on its side,
    // x0 + s_c t: beyond their meeting the wall's star state no longer holds.
    const double reflected = x_wall + (left ? ws.right.speed : ws.left.speed) * pr.t;
    const riemann::Wave& toward = left ? central.left : central.right;
    const double central_front = pr.p.x0 + (is_wave(toward) ? toward.head : central.v_star) * pr.t;
    if (left ? reflected >= central_front : reflected <= central_front) {
      why = "the " + side_name(left) + " wall's reflected shock has met the central waves by t = " +
            format_double(pr.t);
      continue;
    }
    const double rho_wall = left ? ws.rho_star_right : ws.rho_star_left;
    const std::size_t nearest = left ? order.front() : order.back();
    const double error = (pr.s.rho[nearest] - rho_wall) / rho_wall;  // (rho_i - rho*_wall) / rho*_wall
    if (!worst || std::abs(error) > std::abs(*worst->value)) worst = measured(error, x_wall);
  }
  out.wall_rho = worst ? *worst : not_applicable(why);
}

}  // namespace

ContactMetrics no_contact_metrics(std::string why) {
  ContactMetrics out;
  out.why_not = why;
  for (Metric* m : {&out.pressure_blip, &out.u_spike, &out.v_oscillation, &out.head_rho, &out.head_v,
                    &out.collision_rho, &out.wall_rho})
    *m = not_applicable(why);
  return out;
}

ContactMetrics contact_metrics(const Snapshot& snapshot, std::pair<double, double> window) {
  const SceneParams& p = snapshot.scene.params();
  if (!is_riemann_problem(p)) return no_contact_metrics("the scene is not a Riemann problem of two states");
  if (!(snapshot.time > 0.0)) return no_contact_metrics("t = 0: the waves have not formed");
  const ParticleState& s = snapshot.particles;
  if (s.size() == 0) return no_contact_metrics("no particles");
  const riemann::Solver solver({p.left.rho, p.left.v, p.left.p}, {p.right.rho, p.right.v, p.right.p}, p.gamma);
  if (solver.star().vacuum) return no_contact_metrics("vacuum in the solution: there is no star region");
  const Problem pr{p, s, window, snapshot.time, solver, p.x0 + solver.star().v_star * snapshot.time};
  const std::vector<std::size_t> order = x_order(s.x);
  ContactMetrics out;
  out.why_not.clear();
  measure_contact(pr, out);
  measure_plateaus(pr, out);
  measure_heads(pr, out);
  measure_collision(pr, order, out);
  measure_walls(pr, order, out);
  return out;
}

std::vector<double> cell_widths(const std::vector<double>& x, std::pair<double, double> window) {
  const std::vector<std::size_t> order = x_order(x);
  std::vector<double> w(x.size(), 0.0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t i = order[k];
    if (!inside(x[i], window)) continue;
    // [(x_{i-1} + x_i) / 2, (x_i + x_{i+1}) / 2] clipped to the window
    const double lo = k > 0 ? 0.5 * (x[order[k - 1]] + x[i]) : -kInfinity;
    const double hi = k + 1 < order.size() ? 0.5 * (x[i] + x[order[k + 1]]) : kInfinity;
    w[i] = std::max(0.0, std::min(hi, window.second) - std::max(lo, window.first));
  }
  return w;
}

}  // namespace sphtube
