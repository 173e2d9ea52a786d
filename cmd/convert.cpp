// sphtube convert: a snapshot file or stream from one format to another.
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube::cli {

int cmd_convert(const Context& ctx, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("input", po::value<std::string>()->default_value("-"), "input snapshots, - for stdin (positional)")
      ("help,h", "print this help and exit");
  add_output_options(options);
  add_selection_options(options);
  po::positional_options_description positional;
  positional.add("input", 1);
  const auto vm = parse_options(args, options, positional);
  if (vm.count("help")) {
    print_help("sphtube convert [FILE|-] [-o FILE|-] [--format NAME] [--snapshot K | --time T]",
               "Copies every snapshot of the input (or the one chosen) to the output in another format, e.g.\n"
               "a CSV stream from 'sphtube run --every' to one netCDF file. Numbers are copied bit for bit.\n"
               "The input format is found from the file's extension or its first bytes (stdin is CSV).",
               options);
    return 0;
  }
  const std::string input = vm["input"].as<std::string>();
  refuse_terminal_input(ctx, input);
  // A signal also ends a read of a pipe that waits for the next snapshot.
  const SignalGuard stop(SignalGuard::Reads::kInterrupt);
  auto writer = open_snapshot_writer(vm["output"].as<std::string>(), write_options(vm));
  // One history line for the whole stream, taken once: the clock may tick
  // between snapshots, and a netCDF file has one history for all of them.
  const std::string history = history_line(ctx);
  struct Stopped {};
  try {
    // One snapshot at a time: a long run's stream need not fit in memory.
    for_each_snapshot(input, selection_of(vm), [&](Snapshot& snapshot) {
      if (!vm.count("no-history")) snapshot.history.push_back(history);
      writer->write(snapshot);
      ctx.log->debug("copied the snapshot at t = {}, step {}", format_double(snapshot.time), snapshot.step);
      if (SignalGuard::signal()) throw Stopped{};
    });
  } catch (...) {
    // The read or write the signal interrupted failed: the signal is the news.
    if (SignalGuard::signal()) return exit_status_after(ctx, SignalGuard::signal());
    throw;
  }
  // Uncommitted, the writer removes its temporary file.
  if (SignalGuard::signal()) return exit_status_after(ctx, SignalGuard::signal());
  writer->commit();
  return 0;
}

}  // namespace sphtube::cli
