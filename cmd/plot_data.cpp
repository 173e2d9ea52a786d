// sphtube plot-data: plot-ready data blocks, or a self-contained gnuplot
// script, from snapshots (profiles beside the solution compare measures them
// against, compare's window shaded; the evolution when there are several) or
// from run tables (the work-precision diagram, one panel per field).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.hpp"
#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/plot.hpp"
#include "sphtube/snapshot.hpp"
#include "sphtube/temp_file.hpp"
#include "sphtube/text.hpp"
#include "sphtube/version.hpp"

namespace sphtube::cli {

namespace {

// Samples of a solution drawn on a grid (exact, linear wave): a
// 1200-pixel-wide figure has about 600 pixels per panel, so 1001 points draw
// the waves as sharp as the pixels. A stored reference is drawn at its own x.
constexpr long kSolutionPointsDefault = 1001;
constexpr long kSolutionPointsMinimum = 2;
constexpr long kSolutionPointsMaximum = 10'000'000;  // as riemann --points: 0.6 GB per snapshot

// --size defaults: pixels for png and svg, inches for pdfcairo.
struct FigureSize {
  double width, height;
};
constexpr FigureSize kProfilePixels{1200, 900};
constexpr FigureSize kProfileInches{8, 6};
// Runs: two rows (against n, against wall time) of one panel per field.
constexpr FigureSize kRunsPixels{1600, 900};
constexpr FigureSize kRunsInches{11, 6.2};

// Headroom above the data (fraction of the panel height) for the key, so the
// key, drawn at the top, never hides a curve whatever the scene.
constexpr double kKeyHeadroomSingle = 0.2;
constexpr double kKeyHeadroomEvolution = 0.35;
constexpr double kBottomMargin = 0.05;

// Evolution colours: earliest time blue, through green and orange, to red.
constexpr std::array<std::array<double, 3>, 4> kEvolutionGradient = {{
    {0x2c, 0x7b, 0xb6}, {0x1a, 0x96, 0x41}, {0xfd, 0xae, 0x61}, {0xd7, 0x19, 0x1c}}};
constexpr double kColourChannelMax = 255.0;
// One colour, point and dash type per variant of a work-precision diagram.
const std::array<const char*, 5> kVariantColours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};
constexpr std::array<int, 5> kVariantPointTypes = {7, 5, 9, 11, 13};
constexpr int kDashTypes = 5;  // gnuplot's dt 1 to 5 are distinct patterns

// Line and point styles, as gnuplot takes them. One snapshot: the solution
// a black line, the particles open circles (a paper's figure). The
// evolution: filled dots, smaller, so that several times stay readable, and
// each time's solution a line in that time's colour.
const char* const kFont = "font \"sans,10\"";
const char* const kSolutionStyle = "with lines lw 1.5 lc rgb \"black\"";
const char* const kSphStyle = "with points pt 6 ps 0.5 lc rgb \"#1f77b4\"";
const char* const kEvolutionSolutionStyle = "with lines lw 1";
const char* const kEvolutionSphStyle = "with points pt 7 ps 0.3";
const char* const kEvolutionKeyStyle = "with linespoints lw 1 pt 7 ps 0.6";  // a time's line and dot together
const char* const kRunStyle = "with linespoints lw 1.5";
// What compare leaves out of its window, shaded light grey behind the data.
const char* const kShadeColour = "#e4e4e4";
// Reference slopes of a work-precision diagram: thin grey, order 1 dashed,
// order 1/2 dotted.
const char* const kSlopeStyle = "with lines lw 1 lc rgb \"#606060\"";
// Columns of a runs datablock: n, wall_seconds, then one L1 per field.
constexpr std::size_t kFirstErrorColumn = 3;

// Significant digits of numbers in titles and keys (data keep every digit).
constexpr int kLabelDigits = 6;

struct Panel {
  const char* field;  // the glossary name, as --log and the L1_ columns name it
  int column;         // in x rho v p u, 1-based for gnuplot's `using`
  const char* label;
};
// ρ as UTF-8: cairo and svg terminals draw it with `set encoding utf8`.
const std::array<Panel, 4> kPanels = {{{"rho", 2, "density \xcf\x81"},
                                       {"v", 3, "velocity v"},
                                       {"p", 4, "pressure p"},
                                       {"u", 5, "specific internal energy u"}}};

const Panel& panel_of(const std::string& field) {
  return *std::find_if(kPanels.begin(), kPanels.end(), [&](const Panel& p) { return field == p.field; });
}

enum class Terminal { kPng, kSvg, kPdfCairo };

struct ScriptOptions {
  Terminal terminal = Terminal::kPng;
  std::optional<FigureSize> size;
  std::string command_line;
  std::vector<std::string> log_fields;  // --log: panels with a logarithmic y axis
};

std::string label_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", kLabelDigits, value);
  return text;
}

// A gnuplot double-quoted string.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string read_stream(std::istream& in) {
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// "sphtube X.Y.Z", as snapshots name their source.
std::string product() { return std::string("sphtube ") + version(); }

struct Inputs {
  std::vector<Snapshot> snapshots;
  std::vector<RunRecord> runs;
};

template <typename T>
void append(std::vector<T>& to, std::vector<T> from) {
  std::move(from.begin(), from.end(), std::back_inserter(to));
}

void read_input(const std::string& path, Inputs& inputs) {
  if (path == "-") {
    const std::string text = read_stream(std::cin);
    std::istringstream head(text);
    if (classify_input(head) != InputKind::kSnapshots) return append(inputs.runs, parse_runs(text, "<stdin>"));
    // A copy of stdin in a file, so the snapshot readers (which take a path,
    // and may be plugins) read it as any other file, after the kind was
    // sniffed; never committed, it is removed on the way out.
    TempFile copy = TempFile::scratch((std::filesystem::temp_directory_path() / "sphtube-plot-data").string());
    copy.write_all(text);
    try {
      return append(inputs.snapshots, read_all_snapshots(copy.path()));
    } catch (const Error& e) {
      // Name stdin, not the copy, in the message.
      std::string what = e.what();
      for (std::size_t at; (at = what.find(copy.path())) != std::string::npos;)
        what.replace(at, copy.path().size(), "<stdin>");
      throw Error(what);
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
  if (classify_input(in) == InputKind::kSnapshots) return append(inputs.snapshots, read_all_snapshots(path));
  in.clear();
  in.seekg(0);
  append(inputs.runs, parse_runs(read_stream(in), path));
}

// What the profiles of one snapshot hold: the particles, compare's window,
// and the solution compare measures against, where the scene has one at the
// snapshot's time.
struct SnapshotData {
  const Snapshot* snapshot;
  Profile sph;
  std::pair<double, double> window;
  std::optional<Profile> solution;
  std::string against;  // scene_solution's words: "the exact Riemann solution", ...
  std::string label;    // and its key: "exact", "linear wave", "reference"
};

// How profiles() draws: the solution or not (--no-exact), and its grid.
struct ProfileChoices {
  bool solution = true;
  std::size_t points = kSolutionPointsDefault;
};

// The snapshots in time order (the evolution's colours run with time, and
// inputs may come in any order: plot-data init.csv every.csv).
std::vector<SnapshotData> profiles(const std::vector<Snapshot>& snapshots, const ProfileChoices& choices,
                                   spdlog::logger& log) {
  std::vector<SnapshotData> out;
  for (const auto& s : snapshots) {
    SnapshotData d{&s, sph_profile(s), default_window(s), std::nullopt, {}, {}};
    if (choices.solution) {
      try {
        const SceneSolution solution = scene_solution(s);
        Profile drawn = solution_profile(s, solution, choices.points);
        if (drawn.size() >= 2) {
          d.solution = std::move(drawn);
          d.against = solution.against;
          d.label = solution.label;
        } else {
          log.warn("t = {}: {} holds no two points in the tube's range; not drawn", format_double(s.time),
                   solution.against);
        }
      } catch (const ConfigError& e) {
        // As compare would refuse it: a scene or time without a solution.
        log.warn("t = {}: no solution drawn: {}", format_double(s.time), e.what());
      }
    }
    out.push_back(std::move(d));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SnapshotData& a, const SnapshotData& b) { return a.snapshot->time < b.snapshot->time; });
  return out;
}

// Runs grouped into curves by variant (in order of first appearance), each
// sorted by n, with the error fields any of them has.
struct Curve {
  std::string variant;
  std::vector<const RunRecord*> runs;
};

std::vector<Curve> curves(const std::vector<RunRecord>& runs) {
  std::vector<Curve> out;
  for (const auto& run : runs) {
    auto it = std::find_if(out.begin(), out.end(), [&](const Curve& c) { return c.variant == run.variant; });
    if (it == out.end()) it = out.insert(out.end(), Curve{run.variant, {}});
    it->runs.push_back(&run);
  }
  for (auto& c : out)
    std::stable_sort(c.runs.begin(), c.runs.end(), [](const RunRecord* a, const RunRecord* b) { return a->n < b->n; });
  return out;
}

std::vector<std::string> error_fields_present(const std::vector<RunRecord>& runs) {
  std::vector<std::string> fields;
  for (const char* field : {"rho", "v", "p", "u"})
    for (const auto& run : runs)
      if (std::any_of(run.l1.begin(), run.l1.end(), [&](const auto& e) { return e.first == field; })) {
        fields.emplace_back(field);
        break;
      }
  return fields;
}

// A run's L1 of a field; NaN (gnuplot's missing value) where it has none.
double l1_of(const RunRecord& run, const std::string& field) {
  for (const auto& [name, value] : run.l1)
    if (name == field) return value;
  return std::nan("");
}

// A profile's columns, in profile_columns() order.
std::array<const std::vector<double>*, 5> columns_of(const Profile& profile) {
  return {&profile.x, &profile.rho, &profile.v, &profile.p, &profile.u};
}

// Rows of numbers, separated by `separator`.
void append_profile_rows(std::string& out, const Profile& profile, char separator) {
  const auto columns = columns_of(profile);
  for (std::size_t i = 0; i < profile.size(); ++i) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out += separator;
      append_double(out, (*columns[c])[i]);
    }
    out += '\n';
  }
}

void append_run_rows(std::string& out, const Curve& curve, const std::vector<std::string>& fields, char separator) {
  for (const RunRecord* run : curve.runs) {
    append_double(out, run->n);
    out += separator;
    append_double(out, run->wall_seconds);
    for (const auto& field : fields) {
      out += separator;
      append_double(out, l1_of(*run, field));
    }
    out += '\n';
  }
}

std::string join(const std::vector<std::string>& names, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? separator : "") + names[i];
  return out;
}

std::vector<std::string> run_columns(const std::vector<std::string>& fields) {
  std::vector<std::string> columns = {"n", "wall_seconds"};
  for (const auto& field : fields) columns.push_back("L1_" + field);
  return columns;
}

std::string describe(const SnapshotData& d) {
  return "scene " + d.snapshot->scene.params().name + ", t = " + format_double(d.snapshot->time) + ", step " +
         std::to_string(d.snapshot->step);
}

std::string window_text(std::pair<double, double> window) {
  return format_double(window.first) + ":" + format_double(window.second);
}

// ---- data blocks ----------------------------------------------------------

const char* const kBlockSeparator = "\n\n";  // gnuplot's `index` counts datasets split by two blank lines

std::string profile_blocks(const std::vector<SnapshotData>& data) {
  std::string out = "# " + product() + " plot-data: comma-separated blocks, two blank lines apart\n";
  const std::string header = join(profile_columns(), ",") + "\n";
  std::size_t block = 0;
  for (const auto& d : data) {
    if (block) out += kBlockSeparator;
    out += "# block " + std::to_string(block++) + ": sph, " + describe(d) + ", " + std::to_string(d.sph.size()) +
           " particles, compare window " + window_text(d.window) + "\n" + header;
    append_profile_rows(out, d.sph, ',');
    if (!d.solution) continue;
    out += kBlockSeparator;
    out += "# block " + std::to_string(block++) + ": " + d.label + ", " + d.against + ", " + describe(d) + ", " +
           std::to_string(d.solution->size()) + " points from " + format_double(d.solution->x.front()) + " to " +
           format_double(d.solution->x.back()) + "\n" + header;
    append_profile_rows(out, *d.solution, ',');
  }
  return out;
}

std::string run_blocks(const std::vector<RunRecord>& runs) {
  std::string out = "# " + product() + " plot-data: comma-separated blocks, two blank lines apart\n";
  const auto fields = error_fields_present(runs);
  std::size_t block = 0;
  for (const auto& curve : curves(runs)) {
    if (block) out += kBlockSeparator;
    out += "# block " + std::to_string(block++) + ": runs, variant " +
           (curve.variant.empty() ? std::string("(none)") : curve.variant) + ", sorted by n\n" +
           join(run_columns(fields), ",") + "\n";
    append_run_rows(out, curve, fields, ',');
  }
  return out;
}

// ---- gnuplot scripts ------------------------------------------------------

std::string terminal_line(const ScriptOptions& options, FigureSize pixels, FigureSize inches) {
  switch (options.terminal) {
    case Terminal::kPng: {
      const FigureSize s = options.size.value_or(pixels);
      return "set terminal pngcairo size " + label_number(s.width) + "," + label_number(s.height) +
             " noenhanced " + kFont + "\n";
    }
    case Terminal::kSvg: {
      const FigureSize s = options.size.value_or(pixels);
      return "set terminal svg size " + label_number(s.width) + "," + label_number(s.height) + " noenhanced " +
             kFont + " background rgb \"white\"\n";
    }
    case Terminal::kPdfCairo: {
      const FigureSize s = options.size.value_or(inches);
      return "set terminal pdfcairo size " + label_number(s.width) + "in," + label_number(s.height) +
             "in noenhanced " + kFont + "\n";
    }
  }
  return {};
}

std::string script_preamble(const ScriptOptions& options, FigureSize pixels, FigureSize inches) {
  return "# A self-contained gnuplot script (data inline), made by " + product() +
         ":\n#   " + options.command_line + "\n# Draw it with: gnuplot THIS-FILE > FIGURE\n" +
         terminal_line(options, pixels, inches) + "set encoding utf8\n";
}

void append_datablock(std::string& out, const std::string& name, const std::string& columns,
                      const std::string& rows) {
  out += "$" + name + " << EOD\n# " + columns + "\n" + rows + "EOD\n";
}

std::string hex_colour(double fraction) {
  const double scaled = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(kEvolutionGradient.size() - 1);
  const auto lower = std::min(static_cast<std::size_t>(scaled), kEvolutionGradient.size() - 2);
  const double t = scaled - static_cast<double>(lower);
  char text[8];
  std::array<int, 3> rgb{};
  for (std::size_t c = 0; c < rgb.size(); ++c) {
    const double value = kEvolutionGradient[lower][c] + t * (kEvolutionGradient[lower + 1][c] - kEvolutionGradient[lower][c]);
    rgb[c] = static_cast<int>(std::lround(std::clamp(value, 0.0, kColourChannelMax)));
  }
  std::snprintf(text, sizeof text, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return text;
}

// The scheme the scene sets, for titles: "m4 kernel, monaghan97 viscosity
// alpha 1", the switch in place of alpha when one is on, conductivity when
// on, and "no viscosity" for viscosity.form = none.
std::string scheme_label(const Snapshot& snapshot) {
  const Scene& scene = snapshot.scene;
  const SceneParams& p = scene.params();
  std::string out = scene.get("sph.kernel") + " kernel, ";
  if (p.viscosity == ViscosityForm::kNone)
    out += "no viscosity";
  else if (p.viscosity_switch == ViscositySwitch::kNone)
    out += scene.get("viscosity.form") + " viscosity alpha " + scene.get("viscosity.alpha");
  else
    out += scene.get("viscosity.form") + " viscosity, " + scene.get("viscosity.switch") + " switch";
  if (p.conductivity != ConductivityForm::kNone) out += ", " + scene.get("conductivity.form") + " conductivity";
  return out;
}

// The solution the figure draws, in compare's words: the latest snapshot's
// that has one (an evolution's earlier times may have none, as a reference
// holds one time).
const SnapshotData* drawn_solution(const std::vector<SnapshotData>& data) {
  for (auto it = data.rbegin(); it != data.rend(); ++it)
    if (it->solution) return &*it;
  return nullptr;
}

std::string profile_title(const std::vector<SnapshotData>& data) {
  const Snapshot& first = *data.front().snapshot;
  const Snapshot& last = *data.back().snapshot;
  const SnapshotData* solution = drawn_solution(data);
  std::string title = first.scene.params().name + ": SPH (" + std::to_string(first.particles.size()) +
                      " particles, " + scheme_label(first) + ")";
  if (data.size() == 1)
    return title + (solution ? " and " + solution->against : std::string()) + " at t = " + label_number(first.time);
  return title + (solution ? ", dots, and " + solution->against + ", lines of the same colour" : std::string()) +
         ", t = " + label_number(first.time) + " to " + label_number(last.time);
}

// Grey behind what compare leaves out of its window, from the panel's edges
// to the window's (nothing where the window reaches past the particles), and
// a key entry saying so (with the time, in an evolution); the lines set it
// up for every panel.
std::string window_shading(const SnapshotData& d, bool evolution, std::vector<std::string>& key) {
  // The x the panels span: the particles', and the solution's where drawn.
  const auto [lowest_particle, highest_particle] = std::minmax_element(d.sph.x.begin(), d.sph.x.end());
  double lowest = *lowest_particle, highest = *highest_particle;
  if (d.solution) {
    lowest = std::min(lowest, d.solution->x.front());
    highest = std::max(highest, d.solution->x.back());
  }
  const auto [a, b] = d.window;
  std::string out;
  int object = 0;
  const auto shade = [&](const std::string& from, const std::string& to) {
    out += "set object " + std::to_string(++object) + " rect from " + from + ", graph 0 to " + to +
           ", graph 1 behind fc rgb \"" + kShadeColour + "\" fs solid 1.0 noborder\n";
  };
  if (a > lowest) shade("graph 0", "first " + format_double(a));
  if (b < highest) shade("first " + format_double(b), "graph 1");
  if (object > 0)
    key.push_back(std::string("keyentry with boxes fs solid 1.0 noborder fc rgb \"") + kShadeColour + "\" title " +
                  quoted("outside compare's window" +
                         (evolution ? " at t = " + label_number(d.snapshot->time) : std::string())));
  return out;
}

std::string profile_script(const std::vector<SnapshotData>& data, const ScriptOptions& options) {
  std::string out = script_preamble(options, kProfilePixels, kProfileInches);
  const std::string columns = join(profile_columns(), " ");
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::string rows;
    append_profile_rows(rows, data[k].sph, ' ');
    append_datablock(out, "sph_" + std::to_string(k), columns, rows);
    if (!data[k].solution) continue;
    rows.clear();
    append_profile_rows(rows, *data[k].solution, ' ');
    append_datablock(out, "solution_" + std::to_string(k), columns, rows);
  }
  const bool evolution = data.size() > 1;
  out += "set multiplot layout 2,2 title " + quoted(profile_title(data)) + "\n";
  out += "set key top center horizontal reverse Left samplen 2\n";
  out += "set offsets 0, 0, graph " + label_number(evolution ? kKeyHeadroomEvolution : kKeyHeadroomSingle) +
         ", graph " + label_number(kBottomMargin) + "\n";
  out += "set xlabel \"x\"\n";
  // The window compare measures the last snapshot in (its default input).
  std::vector<std::string> shading_key;
  out += window_shading(data.back(), evolution, shading_key);
  for (const auto& panel : kPanels) {
    const std::string using_ = " using 1:" + std::to_string(panel.column);
    const bool log = std::find(options.log_fields.begin(), options.log_fields.end(), panel.field) !=
                     options.log_fields.end();
    // On a log axis "%g" (1e-06, 0.01, 1), not the many zeros of gnuplot's default there.
    out += std::string(log ? "set logscale y\nset format y \"%g\"\n" : "unset logscale y\nset format y \"% h\"\n") +
           "set ylabel " + quoted(std::string(panel.label) + (log ? " (log)" : "")) + "\n";
    std::vector<std::string> plots;
    if (!evolution) {
      const SnapshotData& d = data.front();
      if (d.solution) plots.push_back("$solution_0" + using_ + " " + kSolutionStyle + " title " + quoted(d.label));
      plots.push_back("$sph_0" + using_ + " " + kSphStyle + " title \"SPH\"");
    } else {
      for (std::size_t k = 0; k < data.size(); ++k) {
        const std::string colour =
            "lc rgb \"" + hex_colour(static_cast<double>(k) / static_cast<double>(data.size() - 1)) + "\"";
        const std::string id = std::to_string(k);
        // One key entry per time, its line and dot in its colour; the data untitled.
        plots.push_back(std::string("keyentry ") + (data[k].solution ? kEvolutionKeyStyle : kEvolutionSphStyle) +
                        " " + colour + " title " + quoted("t = " + label_number(data[k].snapshot->time)));
        if (data[k].solution)
          plots.push_back("$solution_" + id + using_ + " " + kEvolutionSolutionStyle + " " + colour + " notitle");
        plots.push_back("$sph_" + id + using_ + " " + kEvolutionSphStyle + " " + colour + " notitle");
      }
    }
    plots.insert(plots.end(), shading_key.begin(), shading_key.end());
    out += "plot " + join(plots, ", \\\n     ") + "\n";
  }
  return out + "unset multiplot\n";
}

// A work-precision diagram's x axes: the particle count, and the wall time,
// which grows as n^2 (n particles times a step count that the Courant
// condition makes proportional to n), so that order q in n is q / 2 in it.
struct RunAxis {
  std::size_t column;  // in a runs datablock, 1-based
  const char* label;
  double cost_exponent;  // the axis grows as n^this
  const char* slope_note;
};
const std::array<RunAxis, 2> kRunAxes = {{{1, "particles n", 1.0, ""},
                                          {2, "wall time [s]", 2.0, " at wall \xe2\x88\x9d n\xc2\xb2"}}};

// Reference slopes: order 1, what a shock's L1 error falls by, in every
// panel; order 1/2 in the fields that jump at a contact, rho and u (v and p
// are continuous across it): a first-order scheme smears a contact over a
// width that grows as sqrt(h t), not as h, so its L1 error falls as h^(1/2).
struct ReferenceSlope {
  double order;
  const char* title;
  const char* dash;
  bool contacts_only;
};
const std::array<ReferenceSlope, 2> kReferenceSlopes = {{{1.0, "order 1", "dt 2", false},
                                                         {0.5, "order 1/2", "dt 3", true}}};
bool jumps_at_contact(const std::string& field) { return field == "rho" || field == "u"; }

// The column of a run: n or its wall time.
double axis_value(const RunRecord& run, const RunAxis& axis) { return axis.column == 1 ? run.n : run.wall_seconds; }

// A slope's two ends, "x e" rows, along the first curve with the field:
// from its first run (its smallest n) at (x0, e0), e = e0 (x / x0)^(-order /
// cost exponent), to its last run's x (a wall time, under load, need not
// grow with n); empty without two such runs apart.
std::string slope_rows(const std::vector<Curve>& all, const std::string& field, const RunAxis& axis, double order) {
  for (const auto& curve : all) {
    std::vector<std::pair<double, double>> points;  // x, L1
    for (const RunRecord* run : curve.runs) {
      const double e = l1_of(*run, field);
      if (e > 0.0) points.emplace_back(axis_value(*run, axis), e);  // NaN and 0 have no place on a log axis
    }
    if (points.empty()) continue;
    const auto [x0, e0] = points.front();
    const double x1 = points.back().first;
    if (x1 == x0) return {};
    std::string rows;
    for (const double x : {x0, x1}) {
      append_double(rows, x);
      rows += ' ';
      append_double(rows, e0 * std::pow(x / x0, -order / axis.cost_exponent));
      rows += '\n';
    }
    return rows;
  }
  return {};
}

std::string runs_script(const std::vector<RunRecord>& runs, const ScriptOptions& options) {
  std::string out = script_preamble(options, kRunsPixels, kRunsInches);
  const auto fields = error_fields_present(runs);
  const auto all = curves(runs);
  for (std::size_t k = 0; k < all.size(); ++k) {
    std::string rows;
    append_run_rows(rows, all[k], fields, ' ');
    append_datablock(out, "runs_" + std::to_string(k), join(run_columns(fields), " "), rows);
  }
  // The panels, their slopes' datablocks going before the multiplot with the runs'.
  std::string panels;
  for (const auto& axis : kRunAxes) {
    panels += "set xlabel " + quoted(axis.label) + "\n";
    for (std::size_t f = 0; f < fields.size(); ++f) {
      panels += "set title " + quoted(panel_of(fields[f]).label) + "\n";
      std::vector<std::string> plots;
      for (std::size_t k = 0; k < all.size(); ++k)
        plots.push_back("$runs_" + std::to_string(k) + " using " + std::to_string(axis.column) + ":" +
                        std::to_string(f + kFirstErrorColumn) + " " + kRunStyle + " lc rgb \"" +
                        kVariantColours[k % kVariantColours.size()] + "\" pt " +
                        std::to_string(kVariantPointTypes[k % kVariantPointTypes.size()]) + " dt " +
                        std::to_string(k % kDashTypes + 1) + " title " +
                        quoted(all[k].variant.empty() ? fields[f] : all[k].variant));
      for (std::size_t k = 0; k < kReferenceSlopes.size(); ++k) {
        const ReferenceSlope& slope = kReferenceSlopes[k];
        if (slope.contacts_only && !jumps_at_contact(fields[f])) continue;
        const std::string rows = slope_rows(all, fields[f], axis, slope.order);
        if (rows.empty()) continue;
        const std::string name = "slope_" + fields[f] + "_" + std::to_string(axis.column) + "_" + std::to_string(k);
        append_datablock(out, name, std::string(axis.column == 1 ? "n" : "wall_seconds") + " L1", rows);
        plots.push_back("$" + name + " using 1:2 " + kSlopeStyle + " " + slope.dash + " title " +
                        quoted(std::string(slope.title) + axis.slope_note));
      }
      panels += "plot " + join(plots, ", \\\n     ") + "\n";
    }
  }
  out += "set multiplot layout 2," + std::to_string(fields.size()) +
         " title \"Work precision: the L1 error of each field against particle count and wall time\"\n";
  out += "set logscale xy\nset key bottom left samplen 2\nset ylabel \"L1 error\"\n" + panels;
  return out + "unset title\nunset multiplot\n";
}

Terminal parse_terminal(const std::string& name) {
  if (name == "png") return Terminal::kPng;
  if (name == "svg") return Terminal::kSvg;
  if (name == "pdfcairo") return Terminal::kPdfCairo;
  throw UsageError("--terminal '" + name + "': expected png, svg or pdfcairo");
}

FigureSize parse_size(const std::string& text, Terminal terminal) {
  const auto values = parse_number_list(text, "--size", 2);
  for (const double value : values) {
    if (!(value > 0.0) || !std::isfinite(value)) throw UsageError("--size '" + text + "': expected W,H > 0");
    if (terminal != Terminal::kPdfCairo && value != std::floor(value))
      throw UsageError("--size '" + text + "': png and svg sizes are whole pixels");
  }
  return {values[0], values[1]};
}

const char* const kEpilog =
    "Inputs (the kind is told from the first line that is neither blank nor a '#' comment):\n"
    "  snapshots       snapshot streams (init, run, run --every), one or more snapshots, drawn in\n"
    "                  time order; beside each, the solution 'sphtube compare' measures it\n"
    "                  against, from the scene in the snapshot at the snapshot's time: the exact\n"
    "                  Riemann solution, the linear sound wave (sound-wave) or the reference\n"
    "                  stored in the binary (blast-wave, shu-osher, at their end time); none for\n"
    "                  a scene or time without one (a warning says so)\n"
    "  report table    CSV with a header line naming at least n, wall_seconds (or wall_s) and one\n"
    "                  of L1_rho, L1_v, L1_p, L1_u; an optional 'variant' column splits the runs\n"
    "                  into curves; other columns are ignored. The full form, as\n"
    "                  scripts/work-precision.sh writes it:\n"
    "                    variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,L1_v,L1_p,L1_u\n"
    "                  (scripts/bench.sh sod-ladder's n,steps,wall_s,... table is one too), and\n"
    "                  'sphtube compare --format run' writes it for one run, its scene the variant.\n"
    "                  Several tables may follow one another, each with its header.\n"
    "  compare's default report (for people) and its 'compare --format csv' table (field,L1,L2,\n"
    "  Linf: no particle count or wall time) are refused. All inputs of one call must be\n"
    "  snapshots, or all runs.\n\n"
    "Output without --gnuplot: comma-separated blocks, each headed by a '#' line naming it and a\n"
    "header line, two blank lines between blocks, so that gnuplot reads block K with\n"
    "  set datafile separator comma; plot 'FILE' index K using \"x\":\"rho\"\n"
    "For snapshots: each snapshot's particles (x,rho,v,p,u; the '#' line gives compare's window),\n"
    "then its solution where it has one (x,rho,v,p,u; the '#' line names it): the exact or linear\n"
    "solution on --points equally spaced points over the tube (domain.xmin to domain.xmax, or\n"
    "further to the particles outside it; for the exact one, the points of 'sphtube riemann\n"
    "--xmin A --xmax B --points N'), a stored reference at its own x in that range; the values\n"
    "are those compare measures against, to the last bit (--no-exact: only the particle\n"
    "blocks). For runs: one block per variant, n,wall_seconds,L1_<field>..., sorted by n; NaN\n"
    "where a run lacks a field.\n\n"
    "With --gnuplot: one gnuplot script, data inline, that writes the figure to stdout:\n"
    "  one snapshot     panels rho, v, p, u (2x2): particles as points, the solution as a black\n"
    "                   line keyed exact, linear wave or reference; grey where compare's window\n"
    "                   (the scene's compare.window or its default) leaves particles out\n"
    "  several          the evolution: a colour per time, the particles as dots and the solution\n"
    "                   as a line of the same colour; the grey is the last time's window\n"
    "  runs             one panel per field, L1 error against n (top) and wall time (bottom),\n"
    "                   log-log, with reference slopes through the first run: order 1, and 1/2\n"
    "                   (a contact's) for rho and u; in wall time as for wall ~ n^2\n"
    "--log FIELD,... draws those profile panels (rho, v, p, u) on a logarithmic y axis; points\n"
    "<= 0 are left out, with a warning. --size is in pixels for png (pngcairo) and svg, in inches\n"
    "for pdfcairo; defaults 1200,900 and 8,6 for profiles, 1600,900 and 11,6.2 for runs.\n\n"
    "Examples:\n"
    "  sphtube init --scene sod | sphtube run | sphtube plot-data --gnuplot | gnuplot > sod.png\n"
    "  sphtube init -o init.csv && sphtube run init.csv --every 0.05 |\n"
    "    sphtube plot-data init.csv - --gnuplot | gnuplot > evolution.png\n"
    "  sphtube init --scene leblanc | sphtube run | sphtube plot-data --gnuplot --log rho,p,u |\n"
    "    gnuplot > leblanc.png\n"
    "  bash scripts/work-precision.sh | sphtube plot-data --gnuplot | gnuplot > work-precision.png\n"
    "  for n in 100 200 400; do sphtube init -n $n | sphtube run | sphtube compare --format run; done |\n"
    "    sphtube plot-data --gnuplot --terminal svg | gnuplot > work-precision.svg\n";

// --log's fields, each one of the profile panels'.
std::vector<std::string> parse_log_fields(const std::string& text) {
  std::vector<std::string> fields;
  for (const auto item : split(text, ',')) {
    if (std::none_of(kPanels.begin(), kPanels.end(), [&](const Panel& p) { return item == p.field; }))
      throw UsageError("--log '" + text + "': expected fields among rho, v, p, u, got '" + std::string(item) + "'");
    fields.emplace_back(item);
  }
  return fields;
}

// A warning for each --log field with values a log axis cannot show.
void warn_nonpositive(const std::vector<SnapshotData>& data, const std::vector<std::string>& fields,
                      spdlog::logger& log) {
  for (const auto& field : fields) {
    const std::size_t column = static_cast<std::size_t>(panel_of(field).column - 1);
    std::size_t count = 0;
    const auto tally = [&](const Profile& profile) {
      const std::vector<double>& values = *columns_of(profile)[column];
      count += static_cast<std::size_t>(std::count_if(values.begin(), values.end(), [](double f) { return !(f > 0.0); }));
    };
    for (const auto& d : data) {
      tally(d.sph);
      if (d.solution) tally(*d.solution);
    }
    if (count > 0) log.warn("--log {}: {} points with {} <= 0 are left out of the log axis", field, count, field);
  }
}

}  // namespace

int cmd_plot_data(const Context& ctx, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("input", po::value<std::vector<std::string>>(), "snapshot streams or run tables, - for stdin (positional; "
                                                       "default -)")
      ("gnuplot", "write a self-contained gnuplot script (data inline) instead of data blocks")
      ("terminal", po::value<std::string>()->default_value("png"), "with --gnuplot: png (pngcairo), svg or pdfcairo")
      ("size", po::value<std::string>(), "with --gnuplot: W,H of the figure (see below)")
      ("log", po::value<std::string>(), "with --gnuplot: FIELD,... (rho, v, p, u) on a logarithmic y axis")
      ("points", po::value<long>()->default_value(kSolutionPointsDefault),
       "points of an exact or linear solution per snapshot")
      ("no-exact", "leave the solution compare measures against out")
      ("help,h", "print this help and exit");
  po::positional_options_description positional;
  positional.add("input", -1);
  const auto vm = parse_options(args, options, positional);
  if (vm.count("help")) {
    print_help("sphtube plot-data [FILE|- ...] [--gnuplot [--terminal png|svg|pdfcairo] [--size W,H]\n"
               "                         [--log FIELD,...]] [--points N] [--no-exact]",
               "Writes plot-ready data from snapshots (the SPH values x, rho, v, p, u and beside them the\n"
               "solution 'sphtube compare' measures them against: exact, linear wave or stored reference)\n"
               "or from tables of runs (error, particle count and wall time), or with --gnuplot a complete\n"
               "gnuplot script drawing them as a paper's figure.",
               options, kEpilog);
    return 0;
  }
  ScriptOptions script;
  script.command_line = ctx.command_line;
  script.terminal = parse_terminal(vm["terminal"].as<std::string>());
  if (vm.count("size")) script.size = parse_size(vm["size"].as<std::string>(), script.terminal);
  if (vm.count("log")) {
    if (!vm.count("gnuplot")) throw UsageError("--log sets the axes of a figure: give it with --gnuplot");
    script.log_fields = parse_log_fields(vm["log"].as<std::string>());
  }
  ProfileChoices choices;
  choices.solution = !vm.count("no-exact");
  choices.points =
      static_cast<std::size_t>(bounded_option(vm, "points", kSolutionPointsMinimum, kSolutionPointsMaximum));
  const auto paths = vm.count("input") ? vm["input"].as<std::vector<std::string>>() : std::vector<std::string>{"-"};
  if (std::count(paths.begin(), paths.end(), "-") > 1) throw UsageError("stdin ('-') can be read only once");

  Inputs inputs;
  for (const auto& path : paths) read_input(path, inputs);
  if (!inputs.snapshots.empty() && !inputs.runs.empty())
    throw ConfigError("the inputs mix snapshots and run tables; plot them separately");

  std::string out;
  if (!inputs.runs.empty()) {
    if (!script.log_fields.empty())
      throw UsageError("--log is for profiles: a work-precision diagram is log-log already");
    out = vm.count("gnuplot") ? runs_script(inputs.runs, script) : run_blocks(inputs.runs);
    ctx.log->debug("{} runs", inputs.runs.size());
  } else {
    const auto data = profiles(inputs.snapshots, choices, *ctx.log);
    warn_nonpositive(data, script.log_fields, *ctx.log);
    out = vm.count("gnuplot") ? profile_script(data, script) : profile_blocks(data);
    ctx.log->debug("{} snapshots", data.size());
  }
  std::cout << out << std::flush;
  return 0;  // main checks that stdout took it all
}

}  // namespace sphtube::cli
