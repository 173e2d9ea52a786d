#include "common.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string_view>
#include <unistd.h>

#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/text.hpp"

namespace sphtube::cli {

namespace {

// Boost fills the placeholders of its messages (%value%, %canonical_option%,
// ...) with the arguments until none is left (Boost 1.74,
// error_with_option_name::replace_token), so an argument holding one, as
// '--time %value%' does, made what() loop forever. Such an argument is shown
// with a backslash before each %.
class PlaceholderFree : public po::error_with_option_name {
 public:
  static void defuse(po::error_with_option_name& e) {
    for (auto& [name, text] : e.*(&PlaceholderFree::m_substitutions))
      if (holds_placeholder(text)) text = escaped(text);
  }

 private:
  static bool holds_placeholder(const std::string& text) {
    for (auto open = text.find('%'); open != std::string::npos; open = text.find('%', open + 1)) {
      const auto close = text.find('%', open + 1);
      if (close == std::string::npos) return false;
      const auto name = std::string_view(text).substr(open + 1, close - open - 1);
      if (!name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string_view::npos) return true;
    }
    return false;
  }
  static std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) out += c == '%' ? std::string("\\%") : std::string(1, c);
    return out;
  }
};

}  // namespace

po::variables_map parse_options(const Args& args, const po::options_description& options,
                                const po::positional_options_description& positional) {
  po::variables_map vm;
  try {
    const int style = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(args).options(options).positional(positional).style(style).run(), vm);
    po::notify(vm);
  } catch (po::error_with_option_name& e) {
    PlaceholderFree::defuse(e);
    throw UsageError(e.what());
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  // Boost reads "nan" and "inf" as numbers; no option means either.
  for (const auto& [name, value] : vm)
    if (const auto* number = boost::any_cast<double>(&value.value()); number && !std::isfinite(*number))
      throw UsageError("option '--" + name + "': '" + format_double(*number) + "' is not a finite number");
  return vm;
}

void print_help(const std::string& usage, const std::string& description, const po::options_description& options,
                const std::string& epilog) {
  std::cout << "Usage: " << usage << "\n\n" << description << "\n\n" << options;
  std::cout << "\nGlobal options, before or after the command: -v (debug lines), -q (errors only), --progress;\n"
               "see 'sphtube --help'.\n";
  if (!epilog.empty()) std::cout << "\n" << epilog;
}

namespace {

// The time a history line records: now, or SOURCE_DATE_EPOCH when it is
// set (the reproducible-builds.org convention that Debian's tools follow),
// so that one pipeline run twice writes the same bytes. A malformed value
// is an error, as the convention asks.
std::time_t history_time() {
  const char* epoch = std::getenv("SOURCE_DATE_EPOCH");
  if (!epoch || !*epoch) return std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  const std::string text = epoch;
  constexpr double kMaxEpoch = 253402300799.0;  // 9999-12-31T23:59:59Z, the last time the stamp can show
  const auto seconds = parse_double(text);
  if (text.find_first_not_of("0123456789") != std::string::npos || !seconds || *seconds > kMaxEpoch)
    throw ConfigError("SOURCE_DATE_EPOCH: '" + text + "' is not a whole number of seconds since 1970 (at most " +
                     format_double(kMaxEpoch) + ")");
  return static_cast<std::time_t>(*seconds);
}

// text with its control characters written as C escapes.
std::string escape_controls(const std::string& text) {
  constexpr unsigned char kFirstPrintable = 0x20, kDelete = 0x7f;
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= kFirstPrintable && byte != kDelete) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char code[8];
      std::snprintf(code, sizeof code, "\\x%02x", static_cast<unsigned>(byte));
      out += code;
    }
  }
  return out;
}

volatile std::sig_atomic_t stop_signal = 0;

extern "C" void note_stop_signal(int signal) { stop_signal = signal; }

}  // namespace

std::string history_line(const Context& ctx) {
  const std::time_t now = history_time();
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return std::string(stamp) + ": " + escape_controls(ctx.command_line);
}

SignalGuard::SignalGuard(Reads reads) {
  struct sigaction action {};
  action.sa_handler = note_stop_signal;
  action.sa_flags = static_cast<int>(SA_RESETHAND | (reads == Reads::kRestart ? SA_RESTART : 0u));
  sigemptyset(&action.sa_mask);
  for (std::size_t k = 0; k < kSignals.size(); ++k) {
    sigaction(kSignals[k], nullptr, &previous_[k]);
    if (previous_[k].sa_handler != SIG_IGN) sigaction(kSignals[k], &action, nullptr);
  }
}

SignalGuard::~SignalGuard() {
  for (std::size_t k = 0; k < kSignals.size(); ++k) sigaction(kSignals[k], &previous_[k], nullptr);
}

int SignalGuard::signal() noexcept { return stop_signal; }

int exit_status_after(const Context& ctx, int signal) {
  constexpr int kExitSignalBase = 128;
  ctx.log->warn("stopped by SIG{}: no output written", sigabbrev_np(signal));
  return kExitSignalBase + signal;
}

Scene load_scene(const std::string& name_or_file, const std::vector<std::string>& overrides) {
  const Scene alone = Scene::load(name_or_file);
  if (overrides.empty()) return alone;
  try {
    return Scene::load(name_or_file, overrides);
  } catch (const ConfigError& e) {
    throw UsageError(e.what());
  }
}

void set_scene_key(Scene& scene, const std::string& assignment) {
  const auto key_value = split_once(assignment, "=");
  if (!key_value) throw UsageError("--set '" + assignment + "': expected section.key=value");
  try {
    scene.set(std::string(trim(key_value->first)), std::string(trim(key_value->second)));
  } catch (const ConfigError& e) {
    throw UsageError("--set '" + assignment + "': " + e.what());
  }
}

std::string format_significant(double value, int digits) {
  // Below this size fixed notation shows mostly zeros.
  constexpr double kSmallestFixed = 1e-4;
  char text[64];
  if (value == 0.0 || !std::isfinite(value)) {
    std::snprintf(text, sizeof text, "%g", value);
  } else if (std::abs(value) < kSmallestFixed) {
    std::snprintf(text, sizeof text, "%.*e", digits - 1, value);
  } else {
    const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
    std::snprintf(text, sizeof text, "%.*f", std::max(0, digits - 1 - magnitude), value);
    // 0.200000 -> 0.2: the zeros say nothing the digits before them do not.
    std::string shown = text;
    if (shown.find('.') != std::string::npos) {
      shown.erase(shown.find_last_not_of('0') + 1);
      if (shown.back() == '.') shown.pop_back();
    }
    return shown;
  }
  return text;
}

void refuse_terminal_input(const Context& ctx, const std::string& input) {
  if (input != "-" || !isatty(STDIN_FILENO)) return;
  std::string pipeline = "sphtube init | sphtube run";
  if (ctx.command != "run") pipeline += " | sphtube " + ctx.command;
  throw UsageError("standard input is a terminal, not a snapshot: name a file or pipe one in, e.g. '" + pipeline +
                   "'");
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option, std::size_t count) {
  const auto list = parse_double_list(text);
  if (list.bad) throw UsageError("option '" + option + "': '" + std::string(*list.bad) + "' is not a number");
  const std::vector<double>& out = list.values;
  for (const double value : out)
    if (!std::isfinite(value))
      throw UsageError("option '" + option + "': '" + format_double(value) + "' is not a finite number");
  if (out.size() != count)
    throw UsageError("option '" + option + "' takes " + std::to_string(count) + " comma-separated numbers, got '" +
                     text + "'");
  return out;
}

void add_output_options(po::options_description& options) {
  options.add_options()
      ("output,o", po::value<std::string>()->default_value("-"), "output file, - for stdout")
      ("format", po::value<std::string>(), "output format (a plugin: csv, netcdf, ...; 'sphtube plugins' lists "
                                           "them); default: from the file's extension, else csv")
      ("deflate", po::value<int>(), "compress with zlib at this level, 1 to 9 (netcdf)")
      ("tidy", "CSV: one table for every snapshot, time and step its first columns, which one pandas.read_csv "
               "loads (sphtube reads snapshot streams, not tables)")
      ("fields", po::value<std::string>(),
       "write only these columns, in this order, e.g. x,rho,p (for other programs: sphtube reads back only "
       "snapshots with x,v,m,h,rho,u,p,cs)")
      ("no-history", "leave this command out of the output's history");
}

WriteOptions write_options(const po::variables_map& vm) {
  WriteOptions out;
  if (vm.count("format")) out.format = vm["format"].as<std::string>();
  if (vm.count("deflate")) out.options.emplace_back("deflate", std::to_string(vm["deflate"].as<int>()));
  if (vm.count("tidy")) out.options.emplace_back("tidy", "1");
  if (vm.count("fields")) {
    std::vector<std::string> known = snapshot_columns();
    known.insert(known.end(), restart_columns().begin(), restart_columns().end());
    for (const auto piece : split(vm["fields"].as<std::string>(), ',')) {
      const std::string name(trim(piece));
      if (std::find(known.begin(), known.end(), name) == known.end())
        throw UsageError("--fields: no column '" + name + "'" + did_you_mean(name, known));
      if (std::find(out.fields.begin(), out.fields.end(), name) != out.fields.end())
        throw UsageError("--fields: '" + name + "' is named twice");
      out.fields.push_back(name);
    }
  }
  return out;
}

void add_history(Snapshot& snapshot, const Context& ctx, const po::variables_map& vm) {
  if (!vm.count("no-history")) snapshot.history.push_back(history_line(ctx));
}

void add_selection_options(po::options_description& options) {
  options.add_options()
      ("snapshot", po::value<long>(), "read the K-th snapshot of the input (0 is the first)")
      ("time", po::value<double>(), "read the snapshot whose time is nearest T");
}

long bounded_option(const po::variables_map& vm, const std::string& name, long least, long most) {
  const auto& value = vm[name].value();
  const long number = value.type() == typeid(int) ? boost::any_cast<int>(value) : boost::any_cast<long>(value);
  if (number < least) throw UsageError("--" + name + " must be at least " + std::to_string(least));
  if (number > most)
    throw UsageError("--" + name + " must be at most " + std::to_string(most) + ", got " + std::to_string(number));
  return number;
}

SnapshotSelection selection_of(const po::variables_map& vm) {
  if (vm.count("snapshot") && vm.count("time")) throw UsageError("give --snapshot or --time, not both");
  SnapshotSelection selection;
  if (vm.count("snapshot")) selection.index = vm["snapshot"].as<long>();
  if (vm.count("time")) selection.time = vm["time"].as<double>();
  if (selection.index && *selection.index < 0) throw UsageError("--snapshot must be >= 0");
  return selection;
}

}  // namespace sphtube::cli
