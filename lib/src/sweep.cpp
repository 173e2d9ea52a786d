#include "sphtube/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "sphtube/error.hpp"
#include "sphtube/init.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/text.hpp"
#include "sphtube/version.hpp"

namespace sphtube {
namespace {

// A ladder longer than this is a typo, not a sweep.
constexpr std::size_t kMaxLadder = 64;
// Threads of one run beyond this are a typo (as the commands' --threads).
constexpr long kMaxRunThreads = 256;

// The fields of a norm and of a row, in table order.
constexpr const char* kNormNames[] = {"L1", "L2", "Linf"};
constexpr const char* kFieldNames[] = {"rho", "v", "p", "u"};
constexpr std::size_t kFields = std::size(kFieldNames);
constexpr std::size_t kNorms = std::size(kNormNames);

constexpr std::size_t kMetrics = std::size(kMetricColumns);
// L1_spatial of each field, then the contact metrics.
constexpr std::size_t kExtras = kFields + kMetrics;

constexpr std::string_view kResultMagic = "# sphtube-sweep-run 1";
constexpr std::string_view kResultRunPrefix = "# run ";

long parse_count(std::string_view text, const std::string& ladder) {
  const auto value = parse_double(text);
  if (!value || *value < 1 || *value != std::floor(*value))
    throw ConfigError("--n '" + ladder + "': '" + std::string(text) + "' is not a particle count");
  return static_cast<long>(*value);
}

bool is_builtin_scene(const std::string& name) {
  for (const auto& builtin : builtin_scenes())
    if (name == builtin.name) return true;
  return false;
}

// The scene of one run: the sweep's scene with its overrides and n.
Scene scene_of(const SweepRun& run) {
  std::vector<std::string> all = run.overrides;
  all.push_back("particles.n=" + std::to_string(run.n));
  return is_builtin_scene(run.scene) ? Scene::load(run.scene, all) : Scene::parse(run.scene_text, run.scene, all);
}

// A name that is safe in a file name and a shell word.
bool is_plain_name(std::string_view name) {
  if (name.empty()) return false;
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '+' && c != '-') return false;
  return true;
}

// %XX for what would split a plan line or a CSV field.
std::string escape(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '%' || c == ',' || byte <= ' ' || byte == 0x7f) {
      out += '%';
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

std::string unescape(std::string_view text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] != '%') {
      out += text[k];
      continue;
    }
    int byte = 0;
    if (k + 2 >= text.size() || !std::isxdigit(static_cast<unsigned char>(text[k + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(text[k + 2])))
      throw ConfigError("'" + std::string(text) + "': '%' is not followed by two hexadecimal digits");
    for (std::size_t d = 1; d <= 2; ++d) {
      const char h = static_cast<char>(std::tolower(static_cast<unsigned char>(text[k + d])));
      byte = byte * 16 + (h <= '9' ? h - '0' : h - 'a' + 10);
    }
    out += static_cast<char>(byte);
    k += 2;
  }
  return out;
}

std::string run_id(const std::string& variant, long n) { return variant + "-n" + std::to_string(n); }

// A whole number in [least, most] from a plan line's field.
long plan_number(std::string_view key, std::string_view text, long least, long most) {
  const auto value = parse_double(text);
  if (!value || *value != std::floor(*value) || *value < static_cast<double>(least) ||
      *value > static_cast<double>(most))
    throw ConfigError(std::string(key) + "=" + std::string(text) + ": expected a whole number from " +
                      std::to_string(least) + " to " + std::to_string(most));
  return static_cast<long>(*value);
}

// L1_spatial of each field and the contact metrics (empty where n/a or
// for a run without norms): the columns after the norms, added after the
// older columns so that a reader by position finds those where it did.
void append_extras(std::string& out, const SweepRow& row) {
  const auto& norms = row.comparison.norms;
  for (std::size_t f = 0; f < kFields; ++f) out += "," + (f < norms.size() ? format_double(norms[f].l1_spatial) : "");
  for (const auto& column : kMetricColumns) {
    const Metric& metric = row.comparison.contact.*column.metric;
    out += "," + (!norms.empty() && metric.value ? format_double(*metric.value) : std::string());
  }
}

// steps,wall_seconds,ns_per_particle_step, the twelve norms, the spatial
// means and the contact metrics (empty for a run without them): the
// measured part of a table row and a result row.
void append_measurements(std::string& out, const SweepRow& row) {
  out += std::to_string(row.steps) + "," + format_double(row.wall_seconds) + "," +
         format_double(row.ns_per_particle_step);
  for (std::size_t norm = 0; norm < kNorms; ++norm)
    for (std::size_t f = 0; f < kFields; ++f) {
      out += ",";
      if (f < row.comparison.norms.size()) {
        const auto& n = row.comparison.norms[f];
        out += format_double(norm == 0 ? n.l1 : norm == 1 ? n.l2 : n.linf);
      }
    }
  append_extras(out, row);
}

std::string norm_columns() {
  std::string out;
  for (const char* norm : kNormNames)
    for (const char* field : kFieldNames) out += std::string(",") + norm + "_" + field;
  return out;
}

std::string extra_columns() {
  std::string out;
  for (const char* field : kFieldNames) out += std::string(",L1_spatial_") + field;
  for (const auto& column : kMetricColumns) out += std::string(",") + column.name;
  return out;
}

// The status is the last field; a comma in a message would split it.
std::string status_field(std::string status) {
  std::replace(status.begin(), status.end(), ',', ';');
  return status;
}

const std::string& result_header() {
  static const std::string header =
      "id,variant,n,steps,wall_seconds,ns_per_particle_step" + norm_columns() + extra_columns() + ",status";
  return header;
}

// A run of the plan and the result rows found for it.
struct Found {
  SweepRow row;
  std::string where;  // FILE:LINE
};

// Whether two results of one run agree in everything but timing.
bool same_result(const SweepRow& a, const SweepRow& b) {
  if (a.steps != b.steps || a.status != b.status || a.comparison.norms.size() != b.comparison.norms.size())
    return false;
  for (std::size_t f = 0; f < a.comparison.norms.size(); ++f) {
    const auto &x = a.comparison.norms[f], &y = b.comparison.norms[f];
    if (x.l1 != y.l1 || x.l2 != y.l2 || x.linf != y.linf || x.l1_spatial != y.l1_spatial) return false;
  }
  for (const auto& column : kMetricColumns)
    if ((a.comparison.contact.*column.metric).value != (b.comparison.contact.*column.metric).value) return false;
  return true;
}

// The row of one result line (after its header), checked against its run.
SweepRow parse_result_row(std::string_view line, const SweepRun& run, const std::string& where) {
  const auto fields = split(line, ',');
  constexpr std::size_t kColumns = 6 + kNorms * kFields + kExtras + 1;  // id ... ns, the norms, the extras, status
  if (fields.size() != kColumns)
    throw InputError(where + ": expected " + std::to_string(kColumns) + " fields, found " +
                     std::to_string(fields.size()));
  SweepRow row;
  row.variant = std::string(fields[1]);
  const auto whole = [](std::string_view text) {
    long value = -1;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size() ? value : -1;
  };
  const auto wall = parse_double(fields[4]);
  const auto ns = parse_double(fields[5]);
  if (fields[0] != run.id || row.variant != run.variant || whole(fields[2]) != run.n)
    throw InputError(where + ": the row is not that of run " + run.id);
  row.steps = whole(fields[3]);
  if (row.steps < 0 || !wall || !ns)
    throw InputError(where + ": steps, wall_seconds and ns_per_particle_step must be numbers");
  row.n = run.n;
  row.wall_seconds = *wall;
  row.ns_per_particle_step = *ns;
  row.status = std::string(fields.back());
  // The norms and the spatial means: all given, or (a failed run) none;
  // a contact metric may be empty (n/a).
  constexpr std::size_t kFirstNorm = 6, kFirstMetric = kFirstNorm + kNorms * kFields + kFields;
  std::size_t given = 0;
  for (std::size_t k = kFirstNorm; k < kFirstMetric; ++k) given += fields[k].empty() ? 0 : 1;
  if (given == 0 && row.status != "ok") return row;
  if (given != kFirstMetric - kFirstNorm)
    throw InputError(where + ": a norm is empty in a row of status '" + row.status + "'");
  const auto number = [&](std::string_view text) {
    const auto value = parse_double(text);
    if (!value) throw InputError(where + ": '" + std::string(text) + "' is not a number");
    return *value;
  };
  row.comparison.norms.resize(kFields);
  for (std::size_t f = 0; f < kFields; ++f) {
    auto& norms = row.comparison.norms[f];
    norms.field = kFieldNames[f];
    double* const slots[] = {&norms.l1, &norms.l2, &norms.linf, &norms.l1_spatial};
    for (std::size_t k = 0; k <= kNorms; ++k) *slots[k] = number(fields[kFirstNorm + k * kFields + f]);
  }
  row.comparison.contact = no_contact_metrics("n/a in the run's result");
  row.comparison.contact.why_not.clear();
  for (std::size_t k = 0; k < kMetrics; ++k)
    if (!fields[kFirstMetric + k].empty())
      (row.comparison.contact.*kMetricColumns[k].metric).value = number(fields[kFirstMetric + k]);
  return row;
}

// Reads the result blocks of one file into found (by plan line), noting
// what it ignores in problems.
void read_results(const std::filesystem::path& file, const std::map<std::string, std::size_t>& index,
                  const std::vector<SweepRun>& plan, const std::vector<std::string>& plan_lines,
                  std::vector<std::vector<Found>>& found, std::vector<std::string>& problems) {
  std::ifstream in(file);
  if (!in) throw IoError("cannot read '" + file.string() + "'");
  LineReader lines(in);
  std::string line;
  std::string planned;  // the plan line of the block being read
  bool header_seen = false;
  while (lines.next(line)) {
    const std::string where = file.string() + ":" + std::to_string(lines.number());
    if (line.empty() || line == kResultMagic) continue;
    if (line.rfind(kResultRunPrefix, 0) == 0) {
      planned = line.substr(kResultRunPrefix.size());
      header_seen = false;
      continue;
    }
    if (line[0] == '#') continue;
    if (planned.empty()) throw InputError(where + ": a row without its '# run' line before it");
    if (!header_seen) {
      if (line != result_header()) throw InputError(where + ": expected the header '" + result_header() + "'");
      header_seen = true;
      continue;
    }
    if (lines.unterminated()) throw InputError(where + ": the last line is incomplete");
    const std::string id(split(line, ',').front());
    const auto at = index.find(id);
    if (at == index.end()) {
      problems.push_back(where + ": run " + id + " is not in the plan; ignored");
    } else if (plan_lines[at->second] != planned) {
      problems.push_back(where + ": run " + id + " comes from another plan (" + planned + "); ignored");
    } else {
      found[at->second].push_back({parse_result_row(line, plan[at->second], where), where});
    }
    planned.clear();
  }
  if (lines.failed()) throw IoError("cannot read '" + file.string() + "'");
}

}  // namespace

std::vector<long> parse_resolution_ladder(const std::string& text) {
  std::vector<long> ns;
  const auto bounds = split_once(text, ":");  // FIRST and LAST:STEP
  if (!bounds) {
    for (const auto piece : split(text, ',')) ns.push_back(parse_count(piece, text));
  } else {
    const auto last_step = split_once(bounds->second, ":");
    if (!last_step || last_step->second.empty())
      throw ConfigError("--n '" + text + "': expected N1,N2,... or FIRST:LAST:xFACTOR or FIRST:LAST:+STEP");
    const long first = parse_count(bounds->first, text);
    const long last = parse_count(last_step->first, text);
    const char kind = last_step->second.front();
    const auto step = parse_double(last_step->second.substr(1));
    if ((kind != 'x' && kind != '+') || !step || (kind == 'x' && !(*step > 1.0)) || (kind == '+' && !(*step >= 1.0)))
      throw ConfigError("--n '" + text + "': the step must be xFACTOR (FACTOR > 1) or +STEP (STEP >= 1)");
    for (double n = static_cast<double>(first); n <= static_cast<double>(last) * (1.0 + 1e-12);
         n = kind == 'x' ? n * *step : n + *step) {
      ns.push_back(std::lround(n));
      if (ns.size() > kMaxLadder) break;
    }
  }
  if (ns.empty() || ns.size() > kMaxLadder)
    throw ConfigError("--n '" + text + "': between 1 and " + std::to_string(kMaxLadder) + " resolutions");
  return ns;
}

void check_sweep_names(const std::vector<SweepVariant>& variants, const std::vector<long>& ns) {
  for (std::size_t r = 0; r < ns.size(); ++r)
    for (std::size_t s = 0; s < r; ++s)
      if (ns[r] == ns[s]) throw ConfigError("--n: " + std::to_string(ns[r]) + " is in the ladder twice");
  for (std::size_t v = 0; v < variants.size(); ++v) {
    if (!is_plain_name(variants[v].name))
      throw ConfigError("--variant '" + variants[v].name + "': a name is letters, digits and . _ + - only");
    for (std::size_t w = 0; w < v; ++w)
      if (variants[w].name == variants[v].name)
        throw ConfigError("--variant '" + variants[v].name + "' is given twice");
  }
}

std::vector<SweepRun> plan_sweep(const std::string& scene, const std::vector<std::string>& overrides,
                                 const std::vector<SweepVariant>& variants, const std::vector<long>& ns, int threads,
                                 int repeat) {
  check_sweep_names(variants, ns);
  SweepRun base;
  base.version = version();
  base.scene = scene;
  base.threads = threads;
  base.repeat = repeat;
  if (!is_builtin_scene(scene)) {
    // The file's text goes into every run, so that a run on another
    // machine needs no copy of it.
    std::ifstream file(scene);
    if (!file) Scene::load(scene);  // throws the error naming the scene
    std::ostringstream text;
    text << file.rdbuf();
    base.scene_text = text.str();
  }
  std::vector<SweepRun> runs;
  for (const auto& variant : variants) {
    SweepRun run = base;
    run.variant = variant.name;
    run.overrides = overrides;
    run.overrides.insert(run.overrides.end(), variant.overrides.begin(), variant.overrides.end());
    // Every variant's scene is checked before any run starts.
    run.n = ns.front();
    scene_of(run);
    for (const long n : ns) {
      run.n = n;
      run.id = run_id(run.variant, n);
      runs.push_back(run);
    }
  }
  return runs;
}

std::string format_plan_line(const SweepRun& run) {
  std::string line = run.id + " version=" + escape(run.version) + " scene=" + escape(run.scene) +
                     " n=" + std::to_string(run.n) + " threads=" + std::to_string(run.threads) +
                     " repeat=" + std::to_string(run.repeat) + " variant=" + escape(run.variant);
  for (const auto& item : run.overrides) line += " set=" + escape(item);
  if (!is_builtin_scene(run.scene)) line += " ini=" + escape(run.scene_text);
  return line;
}

SweepRun parse_plan_line(std::string_view line) {
  const auto words = split(trim(line), ' ');
  SweepRun run;
  run.id = std::string(words.front());
  bool has_n = false, has_variant = false, has_scene = false, has_version = false;
  for (std::size_t k = 1; k < words.size(); ++k) {
    const auto key_value = split_once(words[k], "=");
    if (!key_value) throw ConfigError("'" + std::string(words[k]) + "' is not key=value");
    const auto [key, text] = *key_value;
    if (key == "version") {
      run.version = unescape(text);
      has_version = true;
    } else if (key == "scene") {
      run.scene = unescape(text);
      has_scene = true;
    } else if (key == "n") {
      run.n = plan_number(key, text, 1, std::numeric_limits<int>::max());  // the scene bounds it further
      has_n = true;
    } else if (key == "threads") {
      run.threads = static_cast<int>(plan_number(key, text, 1, kMaxRunThreads));
    } else if (key == "repeat") {
      run.repeat = static_cast<int>(plan_number(key, text, 1, std::numeric_limits<int>::max()));
    } else if (key == "variant") {
      run.variant = unescape(text);
      has_variant = true;
    } else if (key == "set") {
      run.overrides.push_back(unescape(text));
    } else if (key == "ini") {
      run.scene_text = unescape(text);
    } else {
      throw ConfigError("unknown field '" + std::string(key) + "'");
    }
  }
  if (!has_version || !has_scene || !has_n || !has_variant)
    throw ConfigError("a run needs version=, scene=, n= and variant=");
  if (run.id != run_id(run.variant, run.n))
    throw ConfigError("the id '" + run.id + "' is not variant-nN ('" + run_id(run.variant, run.n) + "')");
  return run;
}

SweepRow run_planned(const SweepRun& run, const std::function<void(const Snapshot&)>& keep) {
  const Scene scene = scene_of(run);
  SweepRow row;
  row.variant = run.variant;
  row.n = run.n;
  // A run that failed, or whose measurement did: its row without numbers.
  const auto failed = [&run](const std::string& why) {
    SweepRow out;
    out.variant = run.variant;
    out.n = run.n;
    out.status = "failed: " + why;
    return out;
  };
  std::optional<Snapshot> snapshot;
  try {
    const Snapshot initial = make_initial_snapshot(scene);
    snapshot = initial;
    // The same run `repeat` times (the same numbers each time: one thread
    // count, no timing in the physics), keeping the fastest wall time.
    for (int k = 0; k < run.repeat; ++k) {
      auto sim = make_simulation(scene, initial.particles, 0.0, 0, run.threads);
      RunOptions opts;
      opts.t_end = scene.params().t_end;
      opts.on_output = [&](const ParticleState& s, double t, long step) {
        snapshot->particles = s;
        snapshot->time = t;
        snapshot->step = step;
      };
      const RunReport report = sphtube::run(*sim, opts);
      row.steps = report.steps;
      if (k == 0 || report.wall_seconds < row.wall_seconds) {
        row.wall_seconds = report.wall_seconds;
        row.ns_per_particle_step = report.ns_per_particle_step;
      }
    }
    row.comparison = compare_to_exact(*snapshot, default_window(*snapshot));
  } catch (const EmptyWindowError& e) {
    // A variant's h can move the default window's edges (a kernel support
    // in from each end's wave) past each other, e.g. a fixed h of 5
    // spacings on leblanc's rarefied side: this run's measurement fails,
    // the other runs still count.
    return failed(e.what());
  } catch (const ConfigError&) {
    throw;
  } catch (const Error& e) {
    // The scene was good: what fails now is this run (an unphysical state),
    // and the other runs still count.
    return failed(e.what());
  }
  // Outside the try: a snapshot that cannot be written is an error of the
  // sweep, not a failure of the run.
  if (keep) keep(*snapshot);
  return row;
}

std::vector<SweepRow> run_plan(const std::vector<SweepRun>& runs, int jobs,
                               const std::function<void(const SweepRun&, const Snapshot&)>& keep) {
  const std::size_t total = runs.size();
  std::vector<SweepRow> rows(total);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex mutex;  // for failure and keep
  // Largest runs first (the plan's last of each variant), so the last to
  // finish is a short one.
  auto worker = [&] {
    while (true) {
      const std::size_t k = next++;
      if (k >= total) return;
      const std::size_t task = total - 1 - k;
      try {
        rows[task] = run_planned(runs[task], [&](const Snapshot& snapshot) {
          if (!keep) return;
          const std::lock_guard<std::mutex> lock(mutex);
          keep(runs[task], snapshot);
        });
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(total)));
  for (int t = 0; t < workers; ++t) pool.emplace_back(worker);
  for (auto& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  add_observed_orders(rows);
  return rows;
}

std::vector<SweepRow> run_sweep(const std::string& scene, const std::vector<std::string>& overrides,
                                const std::vector<SweepVariant>& variants, const std::vector<long>& ns, int jobs,
                                int threads, int repeat) {
  return run_plan(plan_sweep(scene, overrides, variants, ns, threads, repeat), jobs);
}

void add_observed_orders(std::vector<SweepRow>& rows) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const SweepRow& previous = rows[k - 1];
    SweepRow& row = rows[k];
    row.order_l1.clear();
    if (previous.variant != row.variant || previous.status != "ok" || row.status != "ok") continue;
    const double ratio = static_cast<double>(row.n) / static_cast<double>(previous.n);
    for (std::size_t f = 0; f < row.comparison.norms.size(); ++f)
      row.order_l1.push_back(std::log(previous.comparison.norms[f].l1 / row.comparison.norms[f].l1) /
                             std::log(ratio));
  }
}

std::string format_sweep_table(const std::vector<SweepRow>& rows) {
  std::string out = "variant,n,steps,wall_seconds,ns_per_particle_step" + norm_columns() + extra_columns();
  for (const char* field : kFieldNames) out += std::string(",order_") + field;
  out += ",status\n";
  for (const auto& row : rows) {
    out += row.variant + "," + std::to_string(row.n) + ",";
    append_measurements(out, row);
    for (std::size_t f = 0; f < kFields; ++f)
      out += "," + (row.order_l1.size() > f ? format_double(row.order_l1[f]) : std::string());
    out += "," + status_field(row.status) + "\n";
  }
  return out;
}

std::string format_run_result(const SweepRun& run, const SweepRow& row) {
  std::string out = std::string(kResultMagic) + "\n" + std::string(kResultRunPrefix) + format_plan_line(run) + "\n" +
                    result_header() + "\n" + run.id + "," + row.variant + "," + std::to_string(row.n) + ",";
  append_measurements(out, row);
  return out + "," + status_field(row.status) + "\n";
}

CollectedSweep collect_sweep(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path plan_path = fs::path(dir) / "plan";
  std::ifstream plan_file(plan_path);
  if (!plan_file) throw IoError("cannot read '" + plan_path.string() + "': no plan (sweep --plan > DIR/plan)");
  std::vector<SweepRun> plan;
  std::vector<std::string> plan_lines;
  std::map<std::string, std::size_t> index;
  LineReader lines(plan_file);
  std::string line;
  while (lines.next(line)) {
    if (line.empty()) continue;
    try {
      plan.push_back(parse_plan_line(line));
    } catch (const ConfigError& e) {
      throw InputError(plan_path.string(), lines.number(), e.what());
    }
    if (!index.emplace(plan.back().id, plan.size() - 1).second)
      throw InputError(plan_path.string(), lines.number(), "run " + plan.back().id + " is planned twice");
    plan_lines.push_back(line);
  }
  if (plan.empty()) throw InputError(plan_path.string(), "no runs in the plan");

  std::vector<std::vector<Found>> found(plan.size());
  CollectedSweep out;
  const fs::path runs_dir = fs::path(dir) / "runs";
  std::vector<fs::path> files;
  std::error_code error;
  for (fs::directory_iterator it(runs_dir, error), end; !error && it != end; it.increment(error))
    if (it->path().extension() == ".csv" && it->is_regular_file()) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  for (const auto& file : files) read_results(file, index, plan, plan_lines, found, out.problems);

  for (std::size_t k = 0; k < plan.size(); ++k) {
    const std::string run = "run " + plan[k].id + " (plan line " + std::to_string(k + 1) + ")";
    const auto& results = found[k];
    bool conflict = false;
    for (std::size_t r = 1; r < results.size(); ++r)
      if (!same_result(results[0].row, results[r].row)) {
        out.problems.push_back(run + ": " + results[0].where + " and " + results[r].where +
                               " hold different results; neither is used");
        conflict = true;
      }
    if (results.empty() || conflict) {
      SweepRow missing;
      missing.variant = plan[k].variant;
      missing.n = plan[k].n;
      missing.status = "missing";
      out.rows.push_back(missing);
      ++out.missing;
      if (conflict) continue;
      std::string note = run + ": no result in " + runs_dir.string();
      // A Slurm task's log (sweep --slurm) says why, if it says anything.
      const fs::path log = fs::path(dir) / "logs" / (std::to_string(k + 1) + ".err");
      std::ifstream log_file(log);
      std::string log_line, last;
      while (std::getline(log_file, log_line))
        if (!trim(log_line).empty()) last = log_line;
      if (!last.empty()) note += "; " + log.string() + ": " + std::string(trim(last));
      out.problems.push_back(note);
      continue;
    }
    out.rows.push_back(results[0].row);
    if (results[0].row.status != "ok") out.problems.push_back(run + ": " + results[0].row.status);
  }
  add_observed_orders(out.rows);
  return out;
}

RunCost estimate_cost(const SweepRun& run) {
  // The maximum resident set of `sphtube init -n N | sphtube run` for sod
  // (/usr/bin/time -v): 14 MB at n = 10^3, 16 MB at 10^4, 92 MB at 10^5,
  // 0.85 kB a particle above the base; a sweep's run also holds its initial
  // snapshot, so twice that and more.
  constexpr double kBaseBytes = 16e6;
  constexpr double kBytesPerParticle = 2e3;
  // The time step at t = 0 need not be the smallest of the run: a shock
  // heats the gas and its signal speed grows. Sod at n = 10^3 takes 1319
  // steps where t_end / dt(0) is about 1300; twice is the margin.
  constexpr double kStepMargin = 2.0;
  const Scene scene = scene_of(run);
  const Snapshot initial = make_initial_snapshot(scene);
  auto sim = make_simulation(scene, initial.particles, 0.0, 0, run.threads);
  sim->prepare();
  RunCost cost;
  cost.steps = kStepMargin * scene.params().t_end / sim->allowed_dt();
  cost.bytes = kBaseBytes + kBytesPerParticle * static_cast<double>(run.n);
  return cost;
}

}  // namespace sphtube
