// sphtube: one binary, one command table (git style). Global options come
// before the subcommand (-v, -q, --progress, --version, --help); -v, -q and
// --progress are also taken after it, as samtools and gmx users write them.
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <iostream>

#include "checked_stdout.hpp"
#include "commands.hpp"
#include "sphtube/error.hpp"
#include "sphtube/text.hpp"
#include "sphtube/version.hpp"

namespace sphtube::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"init", "write the initial particles of a scene", cmd_init},
      {"run", "evolve a snapshot to the scene's end time", cmd_run},
      {"riemann", "the exact Riemann solution (sampled, or its star state)", cmd_riemann},
      {"compare", "error norms against the exact or a reference solution, or another snapshot", cmd_compare},
      {"convert", "copy snapshots from one format to another (csv, netcdf, ...)", cmd_convert},
      {"plugins", "list the format plugins and where they were looked for", cmd_plugins},
      {"plot-data", "plot-ready data, or a gnuplot script, from snapshots or run tables", cmd_plot_data},
      {"sweep", "a scene at a ladder of resolutions and variants: a work-precision table", cmd_sweep},
      {"help", "show the manual page of a subcommand", cmd_help},
  };
  return table;
}

namespace {

constexpr int kExitRuntime = 1;
constexpr int kExitUsage = 2;

void print_usage(std::ostream& out) {
  out << "Usage: sphtube [-v | -q] [--progress] <command> [<args>]\n"
         "       sphtube --version | --help\n\n"
         "One-dimensional SPH shock tubes, with the exact Riemann solution to compare against.\n\n"
         "Commands:\n";
  for (const auto& c : commands()) {
    std::string name = c.name;
    name.resize(10, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\nGlobal options:\n"
         "  -v, --verbose   also debug lines on stderr (what was read, chosen and written)\n"
         "  -q, --quiet     only errors on stderr; no progress bar\n"
         "  --progress      a progress bar even when stderr is not a terminal\n"
         "  --version       print the version and exit\n"
         "  -h, --help      print this help and exit\n"
         "-v, -q and --progress may also follow the command, up to a '--'.\n\n"
         "'sphtube CMD --help' lists a command's options; 'sphtube help CMD' shows its manual.\n"
         "Example: sphtube init --scene sod | sphtube run | sphtube compare\n";
}

// rc, or 1 with the message if stdout lost some of what was written to it:
// every command's output is checked once, here.
int with_stdout_checked(const std::string& prefix, int rc) {
  const std::string problem = stdout_problem();
  if (problem.empty()) return rc;
  std::cerr << prefix << ": error: " << problem << "\n";
  return rc == 0 ? kExitRuntime : rc;
}

std::shared_ptr<spdlog::logger> make_logger(const std::string& name, int verbosity) {
  auto sink = std::make_shared<spdlog::sinks::stderr_sink_mt>();
  auto log = std::make_shared<spdlog::logger>(name, sink);
  log->set_pattern("%n: %v");
  // Two levels above the default, not three: nothing logs at trace.
  log->set_level(verbosity < 0 ? spdlog::level::warn : verbosity == 0 ? spdlog::level::info : spdlog::level::debug);
  return log;
}

// Applies a verbosity or progress flag to ctx; false if arg is none of them.
// "-vv" stays accepted for the scripts that used it, and means -v.
bool take_log_flag(const std::string& arg, Context& ctx) {
  if (arg == "-v" || arg == "--verbose" || arg == "-vv")
    ctx.verbosity = 1;
  else if (arg == "-q" || arg == "--quiet")
    ctx.verbosity = -1;
  else if (arg == "--progress")
    ctx.progress = true;
  else
    return false;
  return true;
}

// The subcommand's arguments less the log flags, which are taken into ctx;
// a "--" ends the search (and stays, for the subcommand's parser).
Args take_log_flags(char** first, char** last, Context& ctx) {
  Args args;
  bool searching = true;
  for (char** arg = first; arg != last; ++arg) {
    if (std::string(*arg) == "--") searching = false;
    if (!(searching && take_log_flag(*arg, ctx))) args.emplace_back(*arg);
  }
  return args;
}

}  // namespace
}  // namespace sphtube::cli

int main(int argc, char** argv) {
  using namespace sphtube::cli;
  check_stdout_writes();
  using sphtube::did_you_mean;
  Context ctx;
  for (int i = 0; i < argc; ++i) ctx.command_line += (i ? " " : "") + std::string(i ? argv[i] : "sphtube");
  int i = 1;
  for (; i < argc; ++i) {
    const std::string arg = argv[i];
    if (take_log_flag(arg, ctx)) {
      continue;
    } else if (arg == "--version") {
      std::cout << "sphtube " << sphtube::version() << "\n";
      return with_stdout_checked("sphtube", 0);
    } else if (arg == "-h" || arg == "--help") {
      print_usage(std::cout);
      return with_stdout_checked("sphtube", 0);
    } else if (!arg.empty() && arg[0] == '-') {
      std::cerr << "sphtube: unrecognised option '" << arg << "'\nTry 'sphtube --help'.\n";
      return kExitUsage;
    } else {
      break;
    }
  }
  if (i == argc) {
    print_usage(std::cerr);
    return kExitUsage;
  }
  ctx.command = argv[i];
  const Command* command = nullptr;
  for (const auto& c : commands())
    if (ctx.command == c.name) command = &c;
  if (!command) {
    std::vector<std::string_view> names;
    for (const auto& c : commands()) names.emplace_back(c.name);
    std::cerr << "sphtube: '" << ctx.command << "' is not a sphtube command" << did_you_mean(ctx.command, names)
              << "\nTry 'sphtube --help'.\n";
    return kExitUsage;
  }
  const Args args = take_log_flags(argv + i + 1, argv + argc, ctx);
  const std::string prefix = "sphtube " + ctx.command;
  ctx.log = make_logger(prefix, ctx.verbosity);
  try {
    return with_stdout_checked(prefix, command->run(ctx, args));
  } catch (const UsageError& e) {
    std::cerr << prefix << ": " << e.what() << "\nTry '" << prefix << " --help'.\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << prefix << ": error: " << e.what() << "\n";
    return kExitRuntime;
  }
}
