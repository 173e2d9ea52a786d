#include "sphtube/plot.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <optional>
#include <sstream>

#include "sphtube/error.hpp"
#include "sphtube/text.hpp"

namespace sphtube {
namespace {

constexpr std::size_t kMinimumGridPoints = 2;  // both ends of the range

// The fields a run's L1 error may be given for, in plotting order.
const std::vector<std::string>& error_fields() {
  static const std::vector<std::string> fields = {"rho", "v", "p", "u"};
  return fields;
}

bool has(const std::vector<std::string_view>& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool skipped(std::string_view line) {
  return trim(line).empty() || line.front() == '#';
}

InputKind classify_line(std::string_view line) {
  if (line.rfind("field,L1,", 0) == 0) return InputKind::kCompareCsv;
  if (line.rfind("scene ", 0) == 0 && line.find(" at t = ") != std::string_view::npos)
    return InputKind::kCompareReport;
  const auto names = split(line, ',');
  const bool errors =
      std::any_of(error_fields().begin(), error_fields().end(), [&](const auto& f) { return has(names, "L1_" + f); });
  if (has(names, "n") && (has(names, "wall_seconds") || has(names, "wall_s")) && errors)
    return InputKind::kReportTable;
  return InputKind::kSnapshots;
}

// Where a report table keeps what a run needs.
struct TableColumns {
  std::size_t count = 0;
  std::optional<std::size_t> variant;
  std::optional<std::size_t> status;  // sweep's: rows not "ok" are failed runs, without norms
  std::size_t n = 0, wall_seconds = 0;
  std::vector<std::pair<std::string, std::size_t>> l1;  // field -> column
};

TableColumns table_columns(std::string_view header) {
  const auto names = split(header, ',');
  const auto index = [&](std::string_view name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return std::nullopt;
    return static_cast<std::size_t>(it - names.begin());
  };
  TableColumns c;
  c.count = names.size();
  c.variant = index("variant");
  c.status = index("status");
  c.n = *index("n");
  c.wall_seconds = index("wall_seconds") ? *index("wall_seconds") : *index("wall_s");
  for (const auto& field : error_fields())
    if (const auto at = index("L1_" + field)) c.l1.emplace_back(field, *at);
  return c;
}

class RunParser {
 public:
  explicit RunParser(const std::string& origin) : origin_(origin) {}

  void line(std::string_view text, std::size_t line_no) {
    line_no_ = line_no;
    switch (classify_line(text)) {
      case InputKind::kCompareCsv:
        fail("a 'compare --format csv' table has no particle count or wall time: give 'compare --format run', "
             "or a report table (see 'sphtube plot-data --help')");
      case InputKind::kCompareReport:
        fail("compare's default report is for reading: give 'compare --format run', a row of a report table");
      case InputKind::kReportTable:
        columns_ = table_columns(text);
        in_table_ = true;
        return;
      case InputKind::kSnapshots:
        break;
    }
    if (in_table_) return table_row(text);
    fail("expected a report table header (n, wall_seconds, L1_rho, ...), got '" + std::string(text) + "'");
  }

  std::vector<RunRecord> finish() {
    if (runs_.empty()) throw InputError(origin_, line_no_, "no run in the input (an empty table)");
    return std::move(runs_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(origin_, line_no_, what); }

  double number(std::string_view text, const std::string& what, bool positive) const {
    if (text == "-") fail("no " + what + " ('-'): the compared snapshot was not made by 'sphtube run'");
    const auto value = parse_double(text);
    if (!value || !std::isfinite(*value) || *value < 0.0 || (positive && *value == 0.0))
      fail(what + " '" + std::string(text) + "' is not a " + (positive ? "positive" : "non-negative") + " number");
    return *value;
  }

  void table_row(std::string_view text) {
    const auto fields = split(text, ',');
    if (fields.size() != columns_.count)
      fail("expected " + std::to_string(columns_.count) + " comma-separated fields as in the header, got " +
           std::to_string(fields.size()));
    if (columns_.status && fields[*columns_.status] != "ok") return;  // a failed run has nothing to plot
    RunRecord run;
    run.variant = columns_.variant ? std::string(fields[*columns_.variant]) : std::string();
    run.n = number(fields[columns_.n], "n", true);
    run.wall_seconds = number(fields[columns_.wall_seconds], "wall time", true);
    for (const auto& [field, column] : columns_.l1) run.l1.emplace_back(field, number(fields[column], "L1", false));
    runs_.push_back(std::move(run));
  }

  std::string origin_;
  std::size_t line_no_ = 0;
  bool in_table_ = false;
  TableColumns columns_;
  std::vector<RunRecord> runs_;
};

}  // namespace

const std::vector<std::string>& profile_columns() {
  static const std::vector<std::string> columns = {"x", "rho", "v", "p", "u"};
  return columns;
}

Profile sph_profile(const Snapshot& snapshot) {
  const ParticleState& s = snapshot.particles;
  return Profile{s.x, s.rho, s.v, s.p, s.u};
}

std::vector<double> linear_grid(double a, double b, std::size_t points) {
  if (points < kMinimumGridPoints) throw ConfigError("a grid needs at least two points");
  std::vector<double> x(points);
  for (std::size_t k = 0; k < points; ++k)
    x[k] = k + 1 == points ? b : a + (b - a) * static_cast<double>(k) / static_cast<double>(points - 1);
  return x;
}

Profile solution_profile(const Snapshot& snapshot, const SceneSolution& solution, std::size_t points) {
  const ParticleState& s = snapshot.particles;
  if (s.size() < kMinimumGridPoints) throw ConfigError("the snapshot has fewer than two particles");
  const auto [lowest_particle, highest_particle] = std::minmax_element(s.x.begin(), s.x.end());
  const SceneParams& scene = snapshot.scene.params();
  const double lowest = std::min(*lowest_particle, scene.xmin);
  const double highest = std::max(*highest_particle, scene.xmax);
  Profile out;
  if (solution.nodes.empty()) {
    out.x = linear_grid(lowest, highest, points);
  } else {
    const auto first = std::lower_bound(solution.nodes.begin(), solution.nodes.end(), lowest);
    const auto last = std::upper_bound(first, solution.nodes.end(), highest);
    out.x.assign(first, last);
  }
  for (const double x : out.x) {
    const SolutionValues at = solution.at(x);
    out.rho.push_back(at.rho);
    out.v.push_back(at.v);
    out.p.push_back(at.p);
    out.u.push_back(at.u);
  }
  return out;
}

InputKind classify_input(std::istream& in) {
  LineReader lines(in);
  std::string line;
  while (lines.next(line))
    if (!skipped(line)) return classify_line(line);
  return InputKind::kSnapshots;  // empty: the snapshot reader names the problem
}

std::vector<RunRecord> parse_runs(std::string_view text, const std::string& origin) {
  RunParser parser(origin);
  std::istringstream in{std::string(text)};
  LineReader lines(in);
  std::string line;
  while (lines.next(line))
    if (!skipped(line)) parser.line(line, lines.number());
  return parser.finish();
}

}  // namespace sphtube
