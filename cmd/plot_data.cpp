// sphtube plot-data: plot-ready data blocks, or a self-contained gnuplot
// script, from snapshots (profiles beside the exact solution; the evolution
// when there are several) or from run tables (the work-precision diagram).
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
#include "sphtube/version.hpp"

namespace sphtube::cli {

namespace {

// Samples of the exact solution: a 1200-pixel-wide figure has about 600
// pixels per panel, so 1001 points draw the waves as sharp as the pixels.
constexpr long kExactPointsDefault = 1001;
constexpr long kExactPointsMinimum = 2;
constexpr long kExactPointsMaximum = 10'000'000;  // as riemann --points: 0.6 GB per snapshot

// --size defaults: pixels for png and svg, inches for pdfcairo.
struct FigureSize {
  double width, height;
};
constexpr FigureSize kProfilePixels{1200, 900};
constexpr FigureSize kProfileInches{8, 6};
constexpr FigureSize kRunsPixels{1200, 500};
constexpr FigureSize kRunsInches{8, 3.5};

// Headroom above the data (fraction of the panel height) for the key, so the
// key, drawn at the top, never hides a curve whatever the scene.
constexpr double kKeyHeadroomSingle = 0.2;
constexpr double kKeyHeadroomEvolution = 0.35;
constexpr double kBottomMargin = 0.05;

// Evolution colours: earliest time blue, through green and orange, to red.
constexpr std::array<std::array<double, 3>, 4> kEvolutionGradient = {{
    {0x2c, 0x7b, 0xb6}, {0x1a, 0x96, 0x41}, {0xfd, 0xae, 0x61}, {0xd7, 0x19, 0x1c}}};
constexpr double kColourChannelMax = 255.0;
// One colour per error field (rho, v, p, u), one point and dash type per variant.
const std::array<const char*, 4> kFieldColours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
constexpr std::array<int, 5> kVariantPointTypes = {7, 5, 9, 11, 13};
constexpr int kDashTypes = 5;  // gnuplot's dt 1 to 5 are distinct patterns

// Line and point styles, as gnuplot takes them. One snapshot: the exact
// solution a black line, the particles open circles (a paper's figure). The
// evolution: filled dots, smaller, so that several times stay readable.
const char* const kFont = "font \"sans,10\"";
const char* const kExactStyle = "with lines lw 1.5 lc rgb \"black\"";
const char* const kSphStyle = "with points pt 6 ps 0.5 lc rgb \"#1f77b4\"";
const char* const kEvolutionExactStyle = "with lines lw 1";
const char* const kEvolutionSphStyle = "with points pt 7 ps 0.3";
const char* const kRunStyle = "with linespoints lw 1.5";
// Columns of a runs datablock: n, wall_seconds, then one L1 per field.
constexpr std::size_t kFirstErrorColumn = 3;

// Significant digits of numbers in titles and keys (data keep every digit).
constexpr int kLabelDigits = 6;

struct Panel {
  int column;  // in x rho v p u, 1-based for gnuplot's `using`
  const char* label;
};
// ρ as UTF-8: cairo and svg terminals draw it with `set encoding utf8`.
const std::array<Panel, 4> kPanels = {{{2, "density \xcf\x81"},
                                       {3, "velocity v"},
                                       {4, "pressure p"},
                                       {5, "specific internal energy u"}}};

enum class Terminal { kPng, kSvg, kPdfCairo };

struct ScriptOptions {
  Terminal terminal = Terminal::kPng;
  std::optional<FigureSize> size;
  std::string command_line;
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

// What the profiles of one snapshot hold.
struct SnapshotData {
  const Snapshot* snapshot;
  Profile sph;
  std::optional<Profile> exact;
};

std::vector<SnapshotData> profiles(const std::vector<Snapshot>& snapshots, bool exact, std::size_t points) {
  std::vector<SnapshotData> out;
  for (const auto& s : snapshots) {
    SnapshotData d{&s, sph_profile(s), std::nullopt};
    if (exact) d.exact = exact_profile(s, points);
    out.push_back(std::move(d));
  }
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

// Rows of numbers, separated by `separator`.
void append_profile_rows(std::string& out, const Profile& profile, char separator) {
  const std::array<const std::vector<double>*, 5> columns = {&profile.x, &profile.rho, &profile.v, &profile.p,
                                                             &profile.u};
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

// ---- data blocks ----------------------------------------------------------

const char* const kBlockSeparator = "\n\n";  // gnuplot's `index` counts datasets split by two blank lines

std::string profile_blocks(const std::vector<SnapshotData>& data) {
  std::string out = "# " + product() + " plot-data: comma-separated blocks, two blank lines apart\n";
  const std::string header = join(profile_columns(), ",") + "\n";
  std::size_t block = 0;
  for (const auto& d : data) {
    if (block) out += kBlockSeparator;
    out += "# block " + std::to_string(block++) + ": sph, " + describe(d) + ", " + std::to_string(d.sph.size()) +
           " particles\n" + header;
    append_profile_rows(out, d.sph, ',');
    if (!d.exact) continue;
    out += kBlockSeparator;
    out += "# block " + std::to_string(block++) + ": exact, " + describe(d) + ", " + std::to_string(d.exact->size()) +
           " points from " + format_double(d.exact->x.front()) + " to " + format_double(d.exact->x.back()) + "\n" +
           header;
    append_profile_rows(out, *d.exact, ',');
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

std::string profile_title(const std::vector<SnapshotData>& data) {
  const Snapshot& first = *data.front().snapshot;
  const Snapshot& last = *data.back().snapshot;
  std::string title = first.scene.params().name + ": SPH (" + std::to_string(first.particles.size()) +
                      " particles, " + first.scene.get("sph.kernel") + " kernel, " +
                      first.scene.get("viscosity.form") + " viscosity)";
  if (data.size() == 1)
    title += (data.front().exact ? " and the exact solution at t = " : " at t = ") + label_number(first.time);
  else
    title += (data.front().exact ? " and the exact solution (lines), t = " : ", t = ") + label_number(first.time) +
             " to " + label_number(last.time);
  return title;
}

std::string profile_script(const std::vector<SnapshotData>& data, const ScriptOptions& options) {
  std::string out = script_preamble(options, kProfilePixels, kProfileInches);
  const std::string columns = join(profile_columns(), " ");
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::string rows;
    append_profile_rows(rows, data[k].sph, ' ');
    append_datablock(out, "sph_" + std::to_string(k), columns, rows);
    if (!data[k].exact) continue;
    rows.clear();
    append_profile_rows(rows, *data[k].exact, ' ');
    append_datablock(out, "exact_" + std::to_string(k), columns, rows);
  }
  const bool evolution = data.size() > 1;
  out += "set multiplot layout 2,2 title " + quoted(profile_title(data)) + "\n";
  out += "set key top center horizontal reverse Left samplen 2\n";
  out += "set offsets 0, 0, graph " + label_number(evolution ? kKeyHeadroomEvolution : kKeyHeadroomSingle) +
         ", graph " + label_number(kBottomMargin) + "\n";
  out += "set xlabel \"x\"\n";
  for (const auto& panel : kPanels) {
    const std::string using_ = " using 1:" + std::to_string(panel.column);
    out += "set ylabel " + quoted(panel.label) + "\n";
    std::vector<std::string> plots;
    if (!evolution) {
      if (data.front().exact)
        plots.push_back("$exact_0" + using_ + " " + kExactStyle + " title \"exact\"");
      plots.push_back("$sph_0" + using_ + " " + kSphStyle + " title \"SPH\"");
    } else {
      if (data.front().exact) plots.push_back(std::string("keyentry ") + kEvolutionExactStyle + " lc rgb \"black\" title \"exact\"");
      for (std::size_t k = 0; k < data.size(); ++k) {
        const std::string colour =
            "lc rgb \"" + hex_colour(static_cast<double>(k) / static_cast<double>(data.size() - 1)) + "\"";
        if (data[k].exact)
          plots.push_back("$exact_" + std::to_string(k) + using_ + " " + kEvolutionExactStyle + " " + colour + " notitle");
        plots.push_back("$sph_" + std::to_string(k) + using_ + " " + kEvolutionSphStyle + " " + colour + " title " +
                        quoted("t = " + label_number(data[k].snapshot->time)));
      }
    }
    out += "plot " + join(plots, ", \\\n     ") + "\n";
  }
  return out + "unset multiplot\n";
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
  out += "set multiplot layout 1,2 title \"Work precision: L1 error against particle count and wall time\"\n";
  out += "set logscale xy\nset key bottom left\nset ylabel \"L1 error\"\n";
  const std::array<std::pair<int, const char*>, 2> axes = {{{1, "particles n"}, {2, "wall time [s]"}}};
  for (const auto& [x_column, x_label] : axes) {
    out += "set xlabel " + quoted(x_label) + "\n";
    std::vector<std::string> plots;
    for (std::size_t k = 0; k < all.size(); ++k)
      for (std::size_t f = 0; f < fields.size(); ++f) {
        const std::string title = fields[f] + (all.size() > 1 ? " " + all[k].variant : std::string());
        plots.push_back("$runs_" + std::to_string(k) + " using " + std::to_string(x_column) + ":" +
                        std::to_string(f + kFirstErrorColumn) + " " + kRunStyle + " lc rgb \"" +
                        kFieldColours[f % kFieldColours.size()] + "\" pt " +
                        std::to_string(kVariantPointTypes[k % kVariantPointTypes.size()]) + " dt " +
                        std::to_string(k % kDashTypes + 1) + " title " + quoted(title));
      }
    out += "plot " + join(plots, ", \\\n     ") + "\n";
  }
  return out + "unset multiplot\n";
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
    "  snapshots       a snapshot stream (init, run, run --every), one or more snapshots; the\n"
    "                  exact solution comes from the scene in each snapshot (scene.gamma,\n"
    "                  domain.x0, left.*, right.*) at the snapshot's time\n"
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
    "For snapshots: block 2K holds snapshot K's particles (x,rho,v,p,u), block 2K+1 the exact\n"
    "solution (x,rho,v,p,u) on --points equally spaced points from the first to the last\n"
    "particle, the points of 'sphtube riemann --xmin A --xmax B --points N' (--no-exact: only\n"
    "the particle blocks). For runs: one block per variant, n,wall_seconds,L1_<field>..., sorted\n"
    "by n; NaN where a run lacks a field.\n\n"
    "With --gnuplot: one gnuplot script, data inline, that writes the figure to stdout:\n"
    "  one snapshot     panels rho, v, p, u (2x2): particles as points, exact solution as a line\n"
    "  several          the evolution: a colour per time, keyed by time, in every panel\n"
    "  runs             L1 error against n and against wall time, log-log (work precision)\n"
    "--size is in pixels for png (pngcairo) and svg, in inches for pdfcairo; defaults 1200,900\n"
    "and 8,6 for profiles, 1200,500 and 8,3.5 for runs.\n\n"
    "Examples:\n"
    "  sphtube init --scene sod | sphtube run | sphtube plot-data --gnuplot | gnuplot > sod.png\n"
    "  sphtube init | sphtube run --every 0.05 | sphtube plot-data --gnuplot | gnuplot > evolution.png\n"
    "  bash scripts/work-precision.sh | sphtube plot-data --gnuplot | gnuplot > work-precision.png\n"
    "  for n in 100 200 400; do sphtube init -n $n | sphtube run | sphtube compare --format run; done |\n"
    "    sphtube plot-data --gnuplot --terminal svg | gnuplot > work-precision.svg\n";

}  // namespace

int cmd_plot_data(const Context& ctx, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("input", po::value<std::vector<std::string>>(), "snapshot streams or run tables, - for stdin (positional; "
                                                       "default -)")
      ("gnuplot", "write a self-contained gnuplot script (data inline) instead of data blocks")
      ("terminal", po::value<std::string>()->default_value("png"), "with --gnuplot: png (pngcairo), svg or pdfcairo")
      ("size", po::value<std::string>(), "with --gnuplot: W,H of the figure (see below)")
      ("points", po::value<long>()->default_value(kExactPointsDefault),
       "points of the exact solution per snapshot")
      ("no-exact", "leave the exact solution out")
      ("help,h", "print this help and exit");
  po::positional_options_description positional;
  positional.add("input", -1);
  const auto vm = parse_options(args, options, positional);
  if (vm.count("help")) {
    print_help("sphtube plot-data [FILE|- ...] [--gnuplot [--terminal png|svg|pdfcairo] [--size W,H]]\n"
               "                         [--points N] [--no-exact]",
               "Writes plot-ready data from snapshots (the SPH values x, rho, v, p, u and the exact Riemann\n"
               "solution beside them) or from tables of runs (error, particle count and wall time), or with\n"
               "--gnuplot a complete gnuplot script drawing them as a paper's figure.",
               options, kEpilog);
    return 0;
  }
  ScriptOptions script;
  script.command_line = ctx.command_line;
  script.terminal = parse_terminal(vm["terminal"].as<std::string>());
  if (vm.count("size")) script.size = parse_size(vm["size"].as<std::string>(), script.terminal);
  const long points = bounded_option(vm, "points", kExactPointsMinimum, kExactPointsMaximum);
  const auto paths = vm.count("input") ? vm["input"].as<std::vector<std::string>>() : std::vector<std::string>{"-"};
  if (std::count(paths.begin(), paths.end(), "-") > 1) throw UsageError("stdin ('-') can be read only once");

  Inputs inputs;
  for (const auto& path : paths) read_input(path, inputs);
  if (!inputs.snapshots.empty() && !inputs.runs.empty())
    throw ConfigError("the inputs mix snapshots and run tables; plot them separately");

  std::string out;
  if (!inputs.runs.empty()) {
    out = vm.count("gnuplot") ? runs_script(inputs.runs, script) : run_blocks(inputs.runs);
    ctx.log->debug("{} runs", inputs.runs.size());
  } else {
    const auto data = profiles(inputs.snapshots, !vm.count("no-exact"), static_cast<std::size_t>(points));
    out = vm.count("gnuplot") ? profile_script(data, script) : profile_blocks(data);
    ctx.log->debug("{} snapshots", data.size());
  }
  std::cout << out << std::flush;
  return 0;  // main checks that stdout took it all
}

}  // namespace sphtube::cli
