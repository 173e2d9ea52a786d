// sphtube sweep: one scene at a ladder of resolutions and scheme variants,
// as a work-precision table; run here, or planned for GNU parallel or a
// Slurm job array and collected afterwards (docs/SCALING.md).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "sphtube/error.hpp"
#include "sphtube/sweep.hpp"
#include "sphtube/temp_file.hpp"
#include "sphtube/text.hpp"
#include "sphtube/version.hpp"

namespace sphtube::cli {

namespace {

namespace fs = std::filesystem;

// "name:key=value,key=value" (the name alone is the default scheme)
SweepVariant parse_variant(const std::string& text) {
  SweepVariant variant;
  const auto name_items = split_once(text, ":");
  variant.name = name_items ? std::string(name_items->first) : text;
  if (variant.name.empty() || variant.name.find(',') != std::string::npos)
    throw UsageError("--variant '" + text + "': expected NAME:section.key=value,...");
  if (!name_items || name_items->second.empty()) return variant;
  std::string_view items = name_items->second;
  if (items.back() == ',') items.remove_suffix(1);  // a trailing comma ends the list
  for (const auto item : split(items, ',')) {
    if (!split_once(item, "="))
      throw UsageError("--variant '" + text + "': '" + std::string(item) + "' is not section.key=value");
    variant.overrides.emplace_back(item);
  }
  return variant;
}

// The options that describe a sweep, and those that only some modes take.
constexpr const char* kSweepOptions[] = {"scene", "n", "variant", "set", "threads", "repeat"};

bool given(const po::variables_map& vm, const char* name) { return vm.count(name) && !vm[name].defaulted(); }

// A usage error if an option is given that `mode` does not take.
void refuse(const po::variables_map& vm, const std::string& mode, std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (given(vm, name)) throw UsageError("--" + std::string(name) + " cannot be used with " + mode);
}

// The runs the options describe, every scene checked.
std::vector<SweepRun> plan_of(const po::variables_map& vm) {
  const int threads = static_cast<int>(bounded_option(vm, "threads", 1, kMaxThreads));
  const int repeat = vm["repeat"].as<int>();
  if (repeat < 1) throw UsageError("--repeat must be at least 1");
  std::vector<long> ns;
  std::vector<SweepVariant> variants;
  if (vm.count("variant"))
    for (const auto& text : vm["variant"].as<std::vector<std::string>>()) variants.push_back(parse_variant(text));
  if (variants.empty()) variants.push_back({"default", {}});
  try {
    ns = parse_resolution_ladder(vm["n"].as<std::string>());
    check_sweep_names(variants, ns);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();
  return plan_sweep(vm["scene"].as<std::string>(), overrides, variants, ns, threads, repeat);
}

// Writes each run's final snapshot to DIR/ID.csv.
std::function<void(const SweepRun&, const Snapshot&)> snapshot_keeper(const Context& ctx, const std::string& dir) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) throw IoError("cannot create '" + dir + "': " + error.message());
  return [&ctx, dir](const SweepRun& run, const Snapshot& snapshot) {
    Snapshot kept = snapshot;
    kept.history.push_back(history_line(ctx));
    auto writer = open_snapshot_writer((fs::path(dir) / (run.id + ".csv")).string(), {});
    writer->write(kept);
    writer->commit();
  };
}

// Writes text to path, whole or not at all (docs/INTERFACES.md, Output files).
void write_file(const std::string& path, const std::string& text) {
  TempFile file(path);
  file.write_all(text);
  file.commit();
}

int run_one(const Context& ctx, const po::variables_map& vm) {
  SweepRun run;
  try {
    run = parse_plan_line(vm["one"].as<std::string>());
  } catch (const ConfigError& e) {
    throw UsageError("--one: " + std::string(e.what()));
  }
  // Another version may compute other numbers: the table would mix them.
  if (run.version != version())
    throw ConfigError("run " + run.id + " was planned by sphtube " + run.version + ", this is sphtube " +
                      version() + ": its results would not match the rest of the sweep");
  std::function<void(const Snapshot&)> keep;
  if (vm.count("snapshots")) {
    const auto keeper = snapshot_keeper(ctx, vm["snapshots"].as<std::string>());
    keep = [keeper, &run](const Snapshot& snapshot) { keeper(run, snapshot); };
  }
  ctx.log->debug("run {}", run.id);
  const SweepRow row = run_planned(run, keep);
  const std::string result = format_run_result(run, row);
  const std::string output = vm["output"].as<std::string>();
  if (output == "-")
    std::cout << result << std::flush;
  else
    write_file(output, result);
  return 0;  // a run that failed is a result too: its row says so
}

// The lines of the plan, as --plan prints them and DIR/plan holds them.
std::string plan_text(const std::vector<SweepRun>& runs) {
  std::string out;
  for (const auto& run : runs) out += format_plan_line(run) + "\n";
  return out;
}

// The cost of a run in wall time is its particle-steps at a budget per
// particle-step: sod runs at 136 ns per particle-step at n = 10^4 and 156
// at 10^5 alone on one core, and at 390 with two runs on two busy cores
// (run's log line, sweep's table; docs/SCALING.md). With the margin of two
// on the steps (estimate_cost) the request is five times what a run takes
// alone.
constexpr double kBudgetNsPerParticleStep = 400.0;
// Slurm counts time in minutes; one more for starting and writing.
constexpr double kSecondsPerMinute = 60.0;
constexpr double kBytesPerMegabyte = 1e6;

// "D-HH:MM:00", the form Slurm's --time reads.
std::string slurm_time(long minutes) {
  constexpr long kMinutesPerDay = 24 * 60, kMinutesPerHour = 60;
  char text[32];
  std::snprintf(text, sizeof text, "%ld-%02ld:%02ld:00", minutes / kMinutesPerDay,
                (minutes % kMinutesPerDay) / kMinutesPerHour, minutes % kMinutesPerHour);
  return text;
}

// A word for the shell: 'text' with each ' written as '\''.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// What one array task asks Slurm for, from its run's estimated cost.
struct TaskRequest {
  long minutes = 0;
  long megabytes = 0;
  bool operator==(const TaskRequest&) const = default;
};

// Each run's request, and a comment line per run with its estimate.
std::vector<TaskRequest> task_requests(const std::vector<SweepRun>& runs, std::string& estimates) {
  std::vector<TaskRequest> requests;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunCost cost = estimate_cost(runs[k]);
    const double particle_steps = cost.steps * static_cast<double>(runs[k].n) * runs[k].repeat;
    const double seconds = particle_steps * kBudgetNsPerParticleStep * 1e-9;
    requests.push_back({static_cast<long>(std::ceil(seconds / kSecondsPerMinute)) + 1,
                        static_cast<long>(std::ceil(cost.bytes / kBytesPerMegabyte))});
    char line[160];
    std::snprintf(line, sizeof line, "#   task %zu, %s: %.2g particle-steps, %.2g s, %ld MB\n", k + 1,
                  runs[k].id.c_str(), particle_steps, seconds, requests.back().megabytes);
    estimates += line;
  }
  return requests;
}

// "1-3,7,9-12": the tasks (counted from 1) whose request is `request`.
std::string array_of(const std::vector<TaskRequest>& requests, const TaskRequest& request) {
  std::string out;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    if (!(requests[k] == request) || (k > 0 && requests[k - 1] == request)) continue;
    std::size_t last = k;
    while (last + 1 < requests.size() && requests[last + 1] == request) ++last;
    out += (out.empty() ? "" : ",") + std::to_string(k + 1) + (last > k ? "-" + std::to_string(last + 1) : "");
  }
  return out;
}

std::string slurm_script(const std::vector<SweepRun>& runs, const std::string& dir,
                         const std::vector<TaskRequest>& requests, const std::string& estimates) {
  TaskRequest most;
  for (const auto& request : requests) {
    most.minutes = std::max(most.minutes, request.minutes);
    most.megabytes = std::max(most.megabytes, request.megabytes);
  }
  const std::string binary = fs::read_symlink("/proc/self/exe").string();
  return "#!/bin/bash\n"
         "# A Slurm job array written by 'sphtube sweep --slurm' (sphtube " + std::string(version()) + "):\n"
         "# task K runs line K of " + dir + "/plan with 'sphtube sweep --one', its\n"
         "# result in runs/ID.csv, its final snapshot in snapshots/ID.csv and its\n"
         "# stdout and stderr in logs/K.out and logs/K.err. Afterwards\n"
         "#   sphtube sweep --collect " + dir + "\n"
         "# prints the table, naming any run without a result; rerun those with\n"
         "#   sbatch --array=K,... " + dir + "/sweep.sbatch\n"
         "# The #SBATCH lines ask for the largest run's time and memory, for all;\n"
         "# the sbatch lines 'sweep --slurm' printed ask each run's own, from its\n"
         "# estimated particle-steps at " + format_double(kBudgetNsPerParticleStep) +
         " ns each and its particles' memory:\n" + estimates +
         "#SBATCH --job-name=sphtube-sweep\n"
         "#SBATCH --array=1-" + std::to_string(runs.size()) + "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=" + std::to_string(runs.front().threads) + "\n"
         "#SBATCH --time=" + slurm_time(most.minutes) + "\n"
         "#SBATCH --mem=" + std::to_string(most.megabytes) + "M\n"
         "#SBATCH --output=" + dir + "/logs/%a.out\n"
         "#SBATCH --error=" + dir + "/logs/%a.err\n"
         "set -euo pipefail\n"
         "dir=" + shell_quote(dir) + "\n"
         "row=$(sed -n \"${SLURM_ARRAY_TASK_ID}p\" \"$dir/plan\")\n"
         "id=${row%% *}\n"
         "exec \"${SPHTUBE:-" + binary + "}\" -q sweep --one \"$row\" -o \"$dir/runs/$id.csv\" "
         "--snapshots \"$dir/snapshots\"\n";
}

int write_slurm(const Context& ctx, const po::variables_map& vm) {
  const auto runs = plan_of(vm);
  std::error_code error;
  const std::string dir = fs::absolute(vm["slurm"].as<std::string>(), error).lexically_normal().string();
  // Slurm reads #SBATCH lines word by word and expands % in file names.
  if (error || dir.find_first_of(" \t\n%'\"\\") != std::string::npos)
    throw UsageError("--slurm '" + vm["slurm"].as<std::string>() +
                     "': a directory whose path has no blanks, quotes, backslashes or %");
  const std::string plan = plan_text(runs);
  const std::string plan_path = dir + "/plan";
  if (std::ifstream existing{plan_path}) {
    std::ostringstream text;
    text << existing.rdbuf();
    if (text.str() != plan)
      throw ConfigError("'" + plan_path + "' holds another sweep's plan: use a new directory for this one");
  }
  std::string estimates;
  const auto requests = task_requests(runs, estimates);
  for (const char* sub : {"runs", "logs", "snapshots"}) {
    fs::create_directories(fs::path(dir) / sub, error);
    if (error) throw IoError("cannot create '" + dir + "/" + sub + "': " + error.message());
  }
  write_file(plan_path, plan);
  write_file(dir + "/sweep.sbatch", slurm_script(runs, dir, requests, estimates));
  ctx.log->info("{} runs planned in {}; submit them with the sbatch lines below (| sh), or all with the "
                "largest run's request: sbatch {}/sweep.sbatch",
                runs.size(), plan_path, dir);
  // One array per distinct request, in the order of their first task.
  std::string commands;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    bool first = true;
    for (std::size_t j = 0; j < k; ++j) first = first && !(requests[j] == requests[k]);
    if (!first) continue;
    commands += "sbatch --array=" + array_of(requests, requests[k]) + " --time=" + slurm_time(requests[k].minutes) +
                " --mem=" + std::to_string(requests[k].megabytes) + "M " + dir + "/sweep.sbatch\n";
  }
  std::cout << commands << std::flush;
  return 0;
}

int collect(const Context& ctx, const po::variables_map& vm) {
  const std::string dir = vm["collect"].as<std::string>();
  const CollectedSweep collected = collect_sweep(dir);
  for (const auto& problem : collected.problems) ctx.log->warn("{}", problem);
  std::cout << format_sweep_table(collected.rows) << std::flush;
  if (collected.missing == 0) return 0;
  ctx.log->error("{} of {} runs have no result: the table marks them 'missing'", collected.missing,
                 collected.rows.size());
  return 1;
}

}  // namespace

int cmd_sweep(const Context& ctx, const Args& args) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  po::options_description options("Options");
  options.add_options()
      ("scene,s", po::value<std::string>()->default_value("sod"), "built-in scene name or scene file")
      ("n,n", po::value<std::string>()->default_value("100:1600:x2"),
       "resolutions: N1,N2,... or FIRST:LAST:xFACTOR or FIRST:LAST:+STEP")
      ("variant", po::value<std::vector<std::string>>()->composing(),
       "NAME:section.key=value,... a scheme variant (repeatable); default: the scene's own scheme")
      ("set", po::value<std::vector<std::string>>()->composing(), "override a scene key for every run (repeatable)")
      ("jobs,j", po::value<int>()->default_value(static_cast<int>(cores)),
       "runs at once; default: the number of cores")
      ("threads", po::value<int>()->default_value(1), "threads of each run (as run --threads)")
      ("repeat", po::value<int>()->default_value(1), "run each point N times and report the fastest wall time")
      ("snapshots", po::value<std::string>(), "write each run's final snapshot to DIR/ID.csv")
      ("plan", "print the runs, one line each (ID and all the run needs), instead of running them")
      ("one", po::value<std::string>(), "run one line of a plan; print its result row")
      ("output,o", po::value<std::string>()->default_value("-"), "with --one: write the result to FILE")
      ("slurm", po::value<std::string>(),
       "write DIR/plan and DIR/sweep.sbatch, a Slurm job array of the runs, and print the sbatch lines that "
       "submit it, each run with its own time and memory")
      ("collect", po::value<std::string>(),
       "merge the results under DIR/runs into the table, for the runs of DIR/plan")
      ("help,h", "print this help and exit");
  const auto vm = parse_options(args, options);
  if (vm.count("help")) {
    print_help("sphtube sweep [--scene NAME|FILE] [--n LADDER] [--variant NAME:key=value,...] [--set key=value]\n"
               "                     [--jobs N] [--threads N] [--repeat N] [--snapshots DIR]\n"
               "       sphtube sweep [SWEEP OPTIONS] --plan | --slurm DIR\n"
               "       sphtube sweep --one ROW [-o FILE] [--snapshots DIR]\n"
               "       sphtube sweep --collect DIR",
               "Runs init | run | compare for every resolution and variant, in one process, and writes a CSV\n"
               "table to stdout: variant,n,steps,wall_seconds,ns_per_particle_step, the L1, L2 and Linf of\n"
               "rho, v, p and u against the exact solution (compare's default window), L1_spatial_rho ...\n"
               "L1_spatial_u (compare's mean over x), the contact metrics contact_p, contact_u, plateau_v,\n"
               "head_rho, head_v, collision_rho and wall_rho (compare's, empty where n/a), order_rho ...\n"
               "order_u, the observed L1 order between successive resolutions of a variant,\n"
               "log(L1(n_prev) / L1(n)) / log(n / n_prev), and status: ok, or 'failed: ...' for a run that\n"
               "became unphysical (its norms empty). 'sphtube plot-data --gnuplot' draws it as the\n"
               "work-precision diagram and the convergence plot. Runs share the cores, so wall times of\n"
               "concurrent runs are slower than alone; use --jobs 1 for timings.\n\n"
               "Beyond one machine: --plan prints each run as a line 'VARIANT-nN key=value ...' for\n"
               "'sweep --one ROW', e.g. under GNU parallel; --slurm DIR writes the plan and a job array;\n"
               "--collect DIR merges the results under DIR/runs into the same table, the orders\n"
               "recomputed, and names each run without a result (status 'missing', exit 1). A run's\n"
               "numbers are the same whichever way it ran; only the timing columns differ.",
               options);
    return 0;
  }
  int modes = 0;
  for (const char* mode : {"plan", "one", "slurm", "collect"}) modes += vm.count(mode) ? 1 : 0;
  if (modes > 1) throw UsageError("--plan, --one, --slurm and --collect exclude each other");
  if (!vm.count("one") && given(vm, "output"))
    throw UsageError("--output is for --one only: the other modes write to stdout");
  if (vm.count("one") || vm.count("collect")) {
    const std::string mode = vm.count("one") ? "--one" : "--collect";
    for (const char* name : kSweepOptions) refuse(vm, mode + " (the plan says it)", {name});
    refuse(vm, mode, {"jobs"});
    if (vm.count("collect")) {
      refuse(vm, mode, {"snapshots"});
      return collect(ctx, vm);
    }
    return run_one(ctx, vm);
  }
  if (vm.count("plan") || vm.count("slurm")) {
    const std::string mode = vm.count("plan") ? "--plan" : "--slurm";
    refuse(vm, mode, {"jobs"});
    refuse(vm, mode + (vm.count("plan") ? " (give it to --one)" : " (its tasks keep them in DIR/snapshots)"),
           {"snapshots"});
    if (vm.count("slurm")) return write_slurm(ctx, vm);
    std::cout << plan_text(plan_of(vm)) << std::flush;
    return 0;
  }
  const int jobs = static_cast<int>(bounded_option(vm, "jobs", 1, kMaxThreads));
  const auto runs = plan_of(vm);
  std::function<void(const SweepRun&, const Snapshot&)> keep;
  if (vm.count("snapshots")) keep = snapshot_keeper(ctx, vm["snapshots"].as<std::string>());
  ctx.log->info("{} runs, {} at a time", runs.size(), jobs);
  std::cout << format_sweep_table(run_plan(runs, jobs, keep)) << std::flush;
  return 0;  // main checks that stdout took it all
}

}  // namespace sphtube::cli
