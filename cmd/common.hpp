// What every subcommand shares: option parsing with the project's rules
// (docs/INTERFACES.md, Command line), the logger, provenance.
#pragma once

#include <signal.h>

#include <array>
#include <boost/program_options.hpp>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sphtube/scene.hpp"
#include "sphtube/snapshot.hpp"

namespace spdlog {
class logger;
}

namespace sphtube::cli {

namespace po = boost::program_options;

// A usage error: main prints it with "Try 'sphtube CMD --help'." and exits 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Context {
  std::string command;       // "run"
  std::string command_line;  // the whole invocation, for history
  int verbosity = 0;         // -1 quiet (-q), 0 default, 1 debug (-v)
  bool progress = false;     // --progress given
  std::shared_ptr<spdlog::logger> log;
};

using Args = std::vector<std::string>;

// Parses args against the options: no prefix guessing (so --out never means
// --output), boost's errors turned into UsageError.
po::variables_map parse_options(const Args& args, const po::options_description& options,
                                const po::positional_options_description& positional = {});

// Prints "Usage: ...", the options and a line on the global options to stdout.
void print_help(const std::string& usage, const std::string& description, const po::options_description& options,
                const std::string& epilog = "");

// "<ISO-8601 UTC time>: <command line>" (NCO and samtools style), on one
// line: a line break, tab or other control character in an argument (a file
// name may hold one) is written as \n, \r, \t or \xHH.
std::string history_line(const Context& ctx);

// While a SignalGuard lives, SIGINT, SIGTERM and SIGHUP only ask the command
// to stop (signal() says which came): it stops where its output is whole or
// absent, its temporary file removed, and exits 128 + N (exit_status_after).
// A second one kills as before (SA_RESETHAND), for a command stuck in a
// write. With Reads::kInterrupt a blocked read (of a pipe) fails with EINTR
// instead of waiting for more input, so that the command can stop at once.
// A signal ignored when sphtube started (nohup, a shell's background job)
// stays ignored.
class SignalGuard {
 public:
  enum class Reads { kRestart, kInterrupt };
  explicit SignalGuard(Reads reads = Reads::kRestart);
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;
  ~SignalGuard();
  // The signal that asked the command to stop, 0 if none.
  static int signal() noexcept;

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, kSignals.size()> previous_{};
};

// The exit status of a command stopped by `signal` (128 + N, bash(1), EXIT
// STATUS), after a warning that it wrote nothing.
int exit_status_after(const Context& ctx, int signal);

// The scene NAME_OR_FILE with --set overrides. A scene that is bad by itself
// is its file's error (exit 1); one that is good until the overrides are
// applied was given a bad option value, a UsageError (exit 2).
Scene load_scene(const std::string& name_or_file, const std::vector<std::string>& overrides);
// scene.set(key, value) for one --set assignment, its errors UsageErrors.
void set_scene_key(Scene& scene, const std::string& assignment);

// value with about `digits` significant digits, for tables people read
// (machine formats keep format_double's full round-trip form): 0.341, 1259,
// 0.041828, 0.2 (no trailing zeros); exponent form only below 1e-4 in size.
std::string format_significant(double value, int digits);

// A UsageError when input is "-" and stdin is a terminal: a command reading
// a snapshot would otherwise wait silently for one typed in (samtools
// prints its usage in the same case).
void refuse_terminal_input(const Context& ctx, const std::string& input);

// Splits "a,b,c" into numbers; throws UsageError naming the option.
std::vector<double> parse_number_list(const std::string& text, const std::string& option, std::size_t count);

// The options of every subcommand that writes snapshots: -o, --format,
// --deflate, --no-history; and the WriteOptions they stand for.
void add_output_options(po::options_description& options);
WriteOptions write_options(const po::variables_map& vm);
// The history entry to add for this command, or none with --no-history.
void add_history(Snapshot& snapshot, const Context& ctx, const po::variables_map& vm);

// --snapshot K and --time T, for subcommands that read one snapshot or a
// chosen one of a stream; a usage error if both are given.
void add_selection_options(po::options_description& options);
SnapshotSelection selection_of(const po::variables_map& vm);

// The value of a whole-number option, checked to be in [least, most]; a
// usage error naming the option otherwise.
long bounded_option(const po::variables_map& vm, const std::string& name, long least, long most);

// Threads (run --threads, sweep --threads and --jobs) beyond this are a typo:
// ten thousand threads stall a machine before the run starts.
inline constexpr long kMaxThreads = 256;

}  // namespace sphtube::cli
