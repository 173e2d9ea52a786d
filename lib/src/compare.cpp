#include "sphtube/compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>

#include "sphtube/boundary.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/error.hpp"
#include "sphtube/kernel.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/riemann.hpp"
#include "sphtube/text.hpp"

namespace sphtube {
namespace {

Comparison accumulate(const Snapshot& snapshot, std::pair<double, double> window,
                      const std::function<SolutionValues(double x)>& reference) {
  const ParticleState& s = snapshot.particles;
  Comparison c;
  c.window_min = window.first;
  c.window_max = window.second;
  c.norms = {{"rho"}, {"v"}, {"p"}, {"u"}};
  const std::vector<double> widths = cell_widths(s.x, window);
  double width_sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.x[i] < window.first || s.x[i] > window.second) continue;
    const SolutionValues ref = reference(s.x[i]);
    const double errors[] = {s.rho[i] - ref.rho, s.v[i] - ref.v, s.p[i] - ref.p, s.u[i] - ref.u};
    for (std::size_t f = 0; f < c.norms.size(); ++f) {
      const double e = std::abs(errors[f]);
      c.norms[f].l1 += e;
      c.norms[f].l2 += e * e;
      c.norms[f].linf = std::max(c.norms[f].linf, e);
      c.norms[f].l1_spatial += widths[i] * e;
    }
    width_sum += widths[i];
    ++c.n_window;
  }
  if (c.n_window == 0)
    throw EmptyWindowError("no particle lies in the window " + format_double(window.first) + ":" +
                           format_double(window.second));
  for (auto& norm : c.norms) {
    norm.l1 /= static_cast<double>(c.n_window);
    norm.l2 = std::sqrt(norm.l2 / static_cast<double>(c.n_window));
    // sum w_i |e_i| / sum w_i; cells of no width (particles on top of each
    // other at a window edge) leave only the particle mean.
    norm.l1_spatial = width_sum > 0.0 ? norm.l1_spatial / width_sum : norm.l1;
  }
  return c;
}

}  // namespace

std::pair<double, double> default_window(const Snapshot& snapshot) {
  const SceneParams& p = snapshot.scene.params();
  if (p.window) return *p.window;
  const ParticleState& s = snapshot.particles;
  const double support = kernel_support(snapshot.scene.get("sph.kernel"));
  const std::size_t n = s.size();
  double a = left_end(p).window_edge(s, p, tube_end(p, true), support, p.left);
  double b = right_end(p).window_edge(s, p, tube_end(p, false), support, p.right);
  // Gas moving at a wall or an open end sends a wave of its own into the
  // tube (the end's Riemann problem, scene.hpp); the exact solution of the
  // central problem does not hold behind that wave's head.
  // The margin is one kernel support of the particle at the head (the gas
  // at the tube's end may be rarefied, with a much larger h).
  auto h_at = [&](double x) {
    const auto it = std::lower_bound(s.x.begin(), s.x.end(), x);
    return s.h[std::min(static_cast<std::size_t>(it - s.x.begin()), n - 1)];
  };
  if (is_riemann_problem(p) && n > 0) {
    const double head_left = p.xmin + end_wave_speed(p, true) * snapshot.time;
    const double head_right = p.xmax + end_wave_speed(p, false) * snapshot.time;
    if (end_wave_speed(p, true) != 0.0) a = std::max(a, head_left + support * h_at(head_left));
    if (end_wave_speed(p, false) != 0.0) b = std::min(b, head_right - support * h_at(head_right));
  }
  return {a, b};
}

namespace {

// The linear acoustic wave of perturb.kind = acoustic, moved by (v0 + cs0) t:
// rho = rho0 (1 + A S), v = v0 + cs0 A S, p = p0 (1 + gamma A S),
// S = sin(k (x - (v0 + cs0) t) + phase).
std::function<SolutionValues(double)> linear_wave(const Snapshot& snapshot) {
  const SceneParams& p = snapshot.scene.params();
  const PrimitiveState base = p.right;
  const IdealGas eos{p.gamma};
  const double cs0 = eos.sound_speed(base.rho, base.p);
  const double shift = (base.v + cs0) * snapshot.time;
  return [base, eos, cs0, shift, perturb = p.perturb, gamma = p.gamma](double x) {
    const double a_s = perturb.amplitude * std::sin(perturb.wavenumber * (x - shift) + perturb.phase);
    const double rho = base.rho * (1.0 + a_s);
    const double pressure = base.p * (1.0 + gamma * a_s);
    return SolutionValues{rho, base.v + cs0 * a_s, pressure, eos.internal_energy(rho, pressure)};
  };
}

}  // namespace

SolutionValues values_at(const ParticleState& r, double x) {
  const auto it = std::lower_bound(r.x.begin(), r.x.end(), x);
  if (it == r.x.begin()) return SolutionValues{r.rho.front(), r.v.front(), r.p.front(), r.u.front()};
  if (it == r.x.end()) return SolutionValues{r.rho.back(), r.v.back(), r.p.back(), r.u.back()};
  const auto j = static_cast<std::size_t>(it - r.x.begin());
  const double span = r.x[j] - r.x[j - 1];
  const double t = span > 0.0 ? (x - r.x[j - 1]) / span : 0.0;
  auto lerp = [&](const std::vector<double>& f) { return f[j - 1] + t * (f[j] - f[j - 1]); };
  return SolutionValues{lerp(r.rho), lerp(r.v), lerp(r.p), lerp(r.u)};
}

namespace {

// A built-in reference (lib/data/<scene>-reference.csv, built into the
// library): '#' lines, one of them "# time = T", then a header naming x, rho,
// v, p, u and rows sorted by x. Read with the CSV pieces the snapshot plugin
// uses, so both name file, line and column alike.
Snapshot parse_reference(const ReferenceSolution& ref) {
  Snapshot out;
  std::istringstream in(ref.csv);
  LineReader lines(in);
  const std::string origin = std::string(ref.scene) + "-reference.csv";
  const std::vector<std::string> columns = {"x", "rho", "v", "p", "u"};
  auto& r = out.particles;
  const std::array fields = {&r.x, &r.rho, &r.v, &r.p, &r.u};
  std::optional<CsvHeader> header;
  std::vector<double> row;
  bool have_time = false;
  std::string line;
  try {
    while (lines.next(line)) {
      if (line.empty()) continue;
      if (line[0] == '#') {
        const auto meta = split_key_value(std::string_view(line).substr(1));
        if (!meta || trim(meta->first) != "time") continue;
        const auto t = parse_double(meta->second);
        if (!t) throw TextError(0, "bad time '" + line + "'");
        out.time = *t;
        have_time = true;
      } else if (!header) {
        header.emplace(line, columns);
        row.resize(header->size());
      } else {
        parse_csv_row(line, row);
        for (std::size_t f = 0; f < fields.size(); ++f) fields[f]->push_back(row[header->column(f)]);
      }
    }
  } catch (const TextError& e) {
    if (e.column() == 0) throw InputError(origin, lines.number(), e.what());
    throw InputError(origin, lines.number(), e.column(), e.what());
  }
  if (!have_time || r.x.size() < 2)
    throw InputError(origin, lines.number(), "no '# time = T' line or fewer than two rows");
  return out;
}

}  // namespace

const ReferenceSolution* find_reference(const std::string& scene) {
  for (const auto& ref : reference_solutions())
    if (scene == ref.scene) return &ref;
  return nullptr;
}

SceneSolution scene_solution(const Snapshot& snapshot) {
  const SceneParams& p = snapshot.scene.params();
  if (is_riemann_problem(p)) {
    const riemann::Solver solver({p.left.rho, p.left.v, p.left.p}, {p.right.rho, p.right.v, p.right.p}, p.gamma);
    return {"the exact Riemann solution", "exact",
            [solver, x0 = p.x0, time = snapshot.time, gamma = p.gamma](double x) {
              const riemann::State st = solver.sample(x, x0, time);
              return SolutionValues{st.rho, st.v, st.p, riemann::specific_internal_energy(st, gamma)};
            },
            {}};
  }
  if (p.perturb.kind == PerturbKind::kAcoustic && p.perturb.region == PerturbRegion::kAll && !p.x1)
    return {"the linear sound wave", "linear wave", linear_wave(snapshot), {}};
  if (const ReferenceSolution* ref = find_reference(p.name)) {
    if (ref->csv[0] == '\0')
      throw ConfigError("scene '" + p.name + "': its reference solution was not built in (run scripts/make-reference.sh)");
    auto reference = std::make_shared<const Snapshot>(parse_reference(*ref));
    // The reference holds one time; a snapshot at another time has none.
    constexpr double kTimeTolerance = 1e-12;
    if (std::abs(snapshot.time - reference->time) > kTimeTolerance * std::max(1.0, reference->time))
      throw ConfigError("scene '" + p.name + "': the reference solution is at t = " + format_double(reference->time) +
                        ", the snapshot at t = " + format_double(snapshot.time));
    std::vector<double> nodes = reference->particles.x;
    return {"the reference solution of " + p.name, "reference",
            [reference](double x) { return values_at(reference->particles, x); }, std::move(nodes)};
  }
  throw ConfigError("scene '" + p.name + "' has no exact or reference solution; compare it against a snapshot");
}

Comparison compare_to_exact(const Snapshot& snapshot, std::pair<double, double> window) {
  const SceneSolution solution = scene_solution(snapshot);
  Comparison result = accumulate(snapshot, window, solution.at);
  result.against = solution.against;
  result.contact = contact_metrics(snapshot, window);
  return result;
}

Comparison compare_to_snapshot(const Snapshot& snapshot, const Snapshot& reference,
                               std::pair<double, double> window) {
  if (reference.particles.size() < 2) throw ConfigError("the reference snapshot has fewer than two particles");
  Comparison result = accumulate(snapshot, window, [&](double x) { return values_at(reference.particles, x); });
  result.contact = no_contact_metrics("measured against a snapshot");
  return result;
}

}  // namespace sphtube
