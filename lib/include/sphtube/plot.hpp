// Plot-ready data for `sphtube plot-data`: the SPH profiles of a snapshot
// beside the solution `compare` measures it against (scene_solution: exact,
// linear wave or stored reference) at its time, and the error,
// particle count and wall time of several runs (the work-precision diagram).
// Formatting (data blocks, gnuplot scripts) is the command's business.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sphtube/compare.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube {

// Columns of a profile, in output order (the glossary names).
struct Profile {
  std::vector<double> x, rho, v, p, u;
  std::size_t size() const noexcept { return x.size(); }
};

// The fields of a profile, as they head its columns: x, rho, v, p, u.
const std::vector<std::string>& profile_columns();

// The particles' x, rho, v, p, u.
Profile sph_profile(const Snapshot& snapshot);

// `points` equally spaced positions from a to b, both ends included exactly:
// the grid of `sphtube riemann --xmin a --xmax b --points N`.
std::vector<double> linear_grid(double a, double b, std::size_t points);

// `solution` (scene_solution of the snapshot) at points a line through them
// draws it by, over the tube: from the lower of domain.xmin and the lowest
// particle x to the higher of domain.xmax and the highest (a rarefied
// state, as LeBlanc's, may hold hardly a particle; open ends let particles
// out). A solution with nodes (a stored reference) at its nodes in that
// range, where a line is exactly what compare interpolates; any other on
// linear_grid over it. The values are solution.at(x), the very numbers
// compare measures against. Throws ConfigError when the snapshot has fewer
// than two particles or points < 2.
Profile solution_profile(const Snapshot& snapshot, const SceneSolution& solution, std::size_t points);

// What an input of plot-data holds, told from its first line that is neither
// blank nor a '#' comment.
enum class InputKind {
  kSnapshots,      // anything else: a snapshot stream, read by the snapshot readers
  kReportTable,    // CSV whose header has n, wall_seconds (or wall_s) and L1_<field> columns
  kCompareReport,  // the default report of `sphtube compare` ("scene NAME at t = ..."): for people, refused
  kCompareCsv,     // `sphtube compare --format csv` (field,L1,L2,Linf): no n or wall time, refused
};

// Reads lines of `in` up to the first that decides the kind.
InputKind classify_input(std::istream& in);

// One run of a work-precision diagram.
struct RunRecord {
  std::string variant;  // the curve it belongs to: the table's variant column (compare --format run: the scene)
  double n = 0.0;       // particle count
  double wall_seconds = 0.0;
  std::vector<std::pair<std::string, double>> l1;  // field -> L1, of rho, v, p, u those present, in that order
};

// The runs in a text made of report tables, one after another (each starts
// with its header line, as every `compare --format run` does; '#' lines and
// blank lines are skipped). Throws InputError naming origin and line on a
// missing column, a value that is not a positive number ("-": a snapshot not
// made by `run`), compare's default report or its --format csv table, or a
// text with no run.
std::vector<RunRecord> parse_runs(std::string_view text, const std::string& origin);

}  // namespace sphtube
