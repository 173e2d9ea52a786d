// sphtube sweep: one scene at a ladder of resolutions and scheme variants,
// as a work-precision table.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "sphtube/error.hpp"
#include "sphtube/text.hpp"
#include "sphtube/sweep.hpp"

namespace sphtube::cli {

namespace {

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
      ("help,h", "print this help and exit");
  const auto vm = parse_options(args, options);
  if (vm.count("help")) {
    print_help("sphtube sweep [--scene NAME|FILE] [--n LADDER] [--variant NAME:key=value,...] [--set key=value]\n"
               "                     [--jobs N] [--threads N] [--repeat N]",
               "Runs init | run | compare for every resolution and variant, in one process, and writes a CSV\n"
               "table to stdout: variant,n,steps,wall_seconds,ns_per_particle_step, the L1, L2 and Linf of\n"
               "rho, v, p and u against the exact solution (compare's default window), and order_rho ...\n"
               "order_u, the observed L1 order between successive resolutions of a variant,\n"
               "log(L1(n_prev) / L1(n)) / log(n / n_prev), and status: ok, or 'failed: ...' for a run that\n"
               "became unphysical (its norms empty). 'sphtube plot-data --gnuplot' draws it as the\n"
               "work-precision diagram and the convergence plot. Runs share the cores, so wall times of\n"
               "concurrent runs are slower than alone; use --jobs 1 for timings.",
               options);
    return 0;
  }
  const int jobs = static_cast<int>(bounded_option(vm, "jobs", 1, kMaxThreads));
  const int threads = static_cast<int>(bounded_option(vm, "threads", 1, kMaxThreads));
  const int repeat = vm["repeat"].as<int>();
  if (repeat < 1) throw UsageError("--repeat must be at least 1");
  std::vector<long> ns;
  try {
    ns = parse_resolution_ladder(vm["n"].as<std::string>());
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
  std::vector<SweepVariant> variants;
  if (vm.count("variant"))
    for (const auto& text : vm["variant"].as<std::vector<std::string>>()) variants.push_back(parse_variant(text));
  if (variants.empty()) variants.push_back({"default", {}});
  std::vector<std::string> overrides;
  if (vm.count("set")) overrides = vm["set"].as<std::vector<std::string>>();

  ctx.log->info("{} runs, {} at a time", variants.size() * ns.size(), jobs);
  const auto rows = run_sweep(vm["scene"].as<std::string>(), overrides, variants, ns, jobs, threads, repeat);
  std::string out = "variant,n,steps,wall_seconds,ns_per_particle_step";
  for (const char* norm : {"L1", "L2", "Linf"})
    for (const char* field : {"rho", "v", "p", "u"}) out += std::string(",") + norm + "_" + field;
  for (const char* field : {"rho", "v", "p", "u"}) out += std::string(",order_") + field;
  out += ",status\n";
  for (const auto& row : rows) {
    out += row.variant + "," + std::to_string(row.n) + "," + std::to_string(row.steps) + "," +
           format_double(row.wall_seconds) + "," + format_double(row.ns_per_particle_step);
    constexpr std::size_t kFields = 4;  // rho, v, p, u
    for (int norm = 0; norm < 3; ++norm)
      for (std::size_t f = 0; f < kFields; ++f) {
        out += ",";
        if (f < row.comparison.norms.size()) {
          const auto& n = row.comparison.norms[f];
          out += format_double(norm == 0 ? n.l1 : norm == 1 ? n.l2 : n.linf);
        }
      }
    for (std::size_t f = 0; f < kFields; ++f)
      out += "," + (row.order_l1.size() > f ? format_double(row.order_l1[f]) : std::string());
    // The status is the last field; a comma in a message would split it.
    std::string status = row.status;
    std::replace(status.begin(), status.end(), ',', ';');
    out += "," + status + "\n";
  }
  std::cout << out << std::flush;
  return 0;  // main checks that stdout took it all
}

}  // namespace sphtube::cli
