// sphtube run: evolve a snapshot to the scene's end time.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <utility>

#include "commands.hpp"
#include "sphtube/compare.hpp"
#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/temp_file.hpp"
#include "sphtube/text.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/snapshot.hpp"
#include "sphtube/version.hpp"

namespace sphtube::cli {

namespace {

// A one-line progress bar on stderr, redrawn at most this often.
constexpr double kProgressInterval = 0.1;  // seconds
constexpr int kBarWidth = 30;

class ProgressBar {
 public:
  ProgressBar(bool enabled, double t_start, double t_end) : enabled_(enabled), t_start_(t_start), t_end_(t_end) {}
  void update(double t, long step) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < kProgressInterval && t < t_end_) return;
    last_ = now;
    const double fraction = std::clamp((t - t_start_) / (t_end_ - t_start_), 0.0, 1.0);
    const int filled = static_cast<int>(fraction * kBarWidth);
    std::fprintf(stderr, "\r[%s%s] %3d%%  t = %-10.4g step %ld", std::string(filled, '#').c_str(),
                 std::string(kBarWidth - filled, ' ').c_str(), static_cast<int>(100 * fraction), t, step);
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }

 private:
  bool enabled_;
  double t_start_, t_end_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// Snapshots one run may write with --every: a longer list of output times is
// a typo in DT, and would hold the run building it.
constexpr long kMaxOutputs = 100'000;

// Whether a --set key changes what the scheme computes, so that the input's
// last pass is not this run's: all but the names, the end time, outputs and
// compare's window.
bool changes_scheme(const std::string& key) {
  return key != "scene.name" && key != "scene.t_end" && key.rfind("output.", 0) != 0 && key.rfind("compare.", 0) != 0;
}

// FILE.checkpoint.EXT beside FILE.EXT: the extension stays last, so the
// checkpoint has the output's format.
std::string checkpoint_path(const std::string& output) {
  const auto slash = output.rfind('/');
  const auto dot = output.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == slash + 1)
    return output + ".checkpoint";
  return output.substr(0, dot) + ".checkpoint" + output.substr(dot);
}

// run --checkpoint-every: a whole snapshot of the latest state, replaced
// (by rename, so always whole) every interval of simulated time, for a run
// that is killed outright (SIGKILL, a lost machine) to restart from.
class Checkpoint {
 public:
  Checkpoint(std::string path, double interval, double t_start)
      : path_(std::move(path)), interval_(interval), t_start_(t_start), next_(t_start + interval) {}
  bool due(double t) const { return t >= next_; }
  void write(const Snapshot& header, const ParticleState& particles, const LastPass& last,
             const WriteOptions& options) {
    auto writer = open_snapshot_writer(path_, options);
    writer->write(header, particles, last);
    writer->commit();
    // The next multiple of the interval after this time, computed afresh so
    // that no sum of small intervals stalls on a large time.
    next_ = t_start_ + (std::floor((header.time - t_start_) / interval_) + 1.0) * interval_;
  }
  void remove() const { std::remove(path_.c_str()); }

 private:
  std::string path_;
  double interval_, t_start_, next_;
};

// run --totals FILE and --probes FILE: a time series, one CSV row each
// under one header (pandas reads it as it is), whole once the run ends,
// however it ends.
class TableFile {
 public:
  TableFile(const std::string& path, const std::string& header) : path_(path), temp_(path), text_(header + "\n") {
    file_ = fdopen(temp_.take_fd(), "w");
    if (!file_) fail();
  }
  TableFile(const TableFile&) = delete;
  TableFile& operator=(const TableFile&) = delete;
  ~TableFile() {
    if (file_) std::fclose(file_);
  }
  void add(std::initializer_list<double> row) {
    const char* separator = "";
    for (const double value : row) {
      text_ += separator;
      append_double(text_, value);
      separator = ",";
    }
    text_ += '\n';
    if (text_.size() >= kFlushBytes) flush();
  }
  // Written out and closed, not yet in place: a table that cannot be
  // written fails the run before any output is renamed into place.
  void close() {
    if (!file_) return;
    flush();
    if (!temp_.close_stream(std::exchange(file_, nullptr))) fail();
  }
  void commit() {
    close();
    temp_.commit();
  }

 private:
  static constexpr std::size_t kFlushBytes = 1 << 16;
  void flush() {
    if (std::fwrite(text_.data(), 1, text_.size(), file_) != text_.size()) fail();
    text_.clear();
  }
  // Names the user's path, not the temporary (gone once the run fails).
  [[noreturn]] void fail() const { throw IoError("cannot write '" + path_ + "': " + std::strerror(errno)); }
  std::string path_;
  TempFile temp_;
  std::FILE* file_ = nullptr;
  std::string text_;
};

// A process stopped by signal N exits 128 + N (bash(1), EXIT STATUS).
constexpr int kExitSignalBase = 128;

}  // namespace

int cmd_run(const Context& ctx, const Args& args) {
  po::options_description options("Options");
  options.add_options()
      ("input", po::value<std::string>()->default_value("-"), "input snapshot, - for stdin (positional)")
      ("t-end", po::value<double>(), "evolve to this time instead of the scene's scene.t_end")
      ("every", po::value<double>(), "also write a snapshot every DT (instead of the scene's output.every)")
      ("set", po::value<std::vector<std::string>>()->composing(),
       "override a key of the snapshot's scene, e.g. --set viscosity.alpha=0.5 (repeatable)")
      ("threads", po::value<int>()->default_value(1),
       "threads for the run's particle loops (the same results for every N); each step goes on all N or on "
       "one, whichever the run measures faster")
      ("fixed-threads", "put every step on all --threads N threads, also where one measures faster")
      ("no-timing", "leave wall_seconds and ns_per_particle_step out of the output, so that it depends on the "
                    "input alone (with SOURCE_DATE_EPOCH or --no-history: the same bytes every time)")
      ("totals", po::value<std::string>(),
       "write the mass, momentum, energy and boundary impulse at the start and after every step to FILE (CSV)")
      ("probes", po::value<std::string>(),
       "write rho, v, p and u at each --probe X at the start and after every step to FILE (CSV)")
      ("probe", po::value<std::vector<double>>()->composing(),
       "a position for --probes (repeatable): the particles' values linearly interpolated at X")
      ("checkpoint-every", po::value<double>(),
       "keep the latest state every DT of simulated time in a snapshot beside -o FILE (FILE.checkpoint.EXT), "
       "removed when the run ends")
      ("help,h", "print this help and exit");
  add_output_options(options);
  add_selection_options(options);
  po::positional_options_description positional;
  positional.add("input", 1);
  const auto vm = parse_options(args, options, positional);
  if (vm.count("help")) {
    print_help("sphtube run [FILE|-] [--t-end T] [--every DT] [--set section.key=value ...]\n"
               "       [--threads N [--fixed-threads]] [-o FILE|-] [--checkpoint-every DT]\n"
               "       [--totals FILE] [--probes FILE --probe X ...]\n"
               "       [--no-timing] [--format NAME] [--snapshot K | --time T]",
               "Reads a snapshot (the last of a stream, or the one chosen), evolves it with the scheme of its\n"
               "scene to the end time and writes the final snapshot, and one every DT if asked. The output\n"
               "metadata records steps, wall_seconds, ns_per_particle_step and the relative energy and momentum drift. If the\n"
               "state becomes unphysical the run stops with an error naming step, time and particle, and\n"
               "still writes the last good snapshot.",
               options);
    return 0;
  }
  const int threads = static_cast<int>(bounded_option(vm, "threads", 1, kMaxThreads));
  const std::string input = vm["input"].as<std::string>();
  refuse_terminal_input(ctx, input);
  Snapshot snapshot = read_snapshot(input, selection_of(vm));
  if (vm.count("set"))
    for (const auto& assignment : vm["set"].as<std::vector<std::string>>()) {
      const auto key_value = split_once(assignment, "=");
      if (!key_value) throw UsageError("--set '" + assignment + "': expected section.key=value");
      // The particles were placed by init: such a key would only make the
      // metadata (and compare's exact solution) disagree with them.
      if (is_initial_condition_key(std::string(trim(key_value->first))))
        throw UsageError("--set '" + assignment + "': " + std::string(trim(key_value->first)) +
                         " sets the initial particles, which run does not place; use 'sphtube init --set " +
                         assignment + "'");
      set_scene_key(snapshot.scene, assignment);
      // The last pass is another scheme's: the run makes its own.
      if (changes_scheme(std::string(trim(key_value->first)))) snapshot.last_pass = {};
    }
  const SceneParams& params = snapshot.scene.params();
  const double t_end = vm.count("t-end") ? vm["t-end"].as<double>() : params.t_end;
  const double every = vm.count("every") ? vm["every"].as<double>() : params.every;
  if (!(t_end > snapshot.time))
    throw UsageError("the end time " + format_double(t_end) + " is not after the snapshot's time " +
                     format_double(snapshot.time));
  if (every < 0.0) throw UsageError("--every must be >= 0");
  if (every > 0.0 && (t_end - snapshot.time) / every > static_cast<double>(kMaxOutputs))
    throw UsageError(std::string(vm.count("every") ? "--every" : "the scene's output.every") + " " +
                     format_double(every) + " asks for more than " + std::to_string(kMaxOutputs) +
                     " snapshots before t = " + format_double(t_end));
  const std::string output = vm["output"].as<std::string>();
  std::optional<Checkpoint> checkpoint;
  if (vm.count("checkpoint-every")) {
    const double interval = vm["checkpoint-every"].as<double>();
    if (!(interval > 0.0)) throw UsageError("--checkpoint-every must be > 0");
    if (output == "-") throw UsageError("--checkpoint-every needs an output file (-o FILE) to keep it beside");
    if ((t_end - snapshot.time) / interval > static_cast<double>(kMaxOutputs))
      throw UsageError("--checkpoint-every " + format_double(interval) + " asks for more than " +
                       std::to_string(kMaxOutputs) + " checkpoints before t = " + format_double(t_end));
    checkpoint.emplace(checkpoint_path(output), interval, snapshot.time);
  }
  const auto table_path = [&](const char* option) {
    const std::string path = vm[option].as<std::string>();
    const bool shared = path == "-" || path == output ||
                        (vm.count("totals") && vm.count("probes") && vm["totals"].as<std::string>() == path &&
                         std::string(option) == "probes");
    if (shared) throw UsageError(std::string("--") + option + " needs a file of its own, not '" + path + "'");
    return path;
  };
  std::optional<TableFile> totals, probes;
  if (vm.count("totals")) totals.emplace(table_path("totals"), "time,step,mass,momentum,energy,boundary_impulse");
  const std::vector<double> probe_x = vm.count("probe") ? vm["probe"].as<std::vector<double>>() : std::vector<double>{};
  if (vm.count("probes") != (probe_x.empty() ? 0u : 1u))
    throw UsageError("--probes FILE and --probe X go together");
  for (const double x : probe_x)
    if (!(x >= params.xmin && x <= params.xmax))
      throw UsageError("--probe " + format_double(x) + " is outside the tube [" + format_double(params.xmin) + ", " +
                       format_double(params.xmax) + "]");
  if (vm.count("probes")) probes.emplace(table_path("probes"), "time,step,x,rho,v,p,u");
  // --t-end stops this run early; the scene keeps its own end time, so that
  // `run --t-end T | run` goes on to it.
  add_history(snapshot, ctx, vm);
  snapshot.source = std::string("sphtube ") + version();
  snapshot.info.clear();

  // SIGINT, SIGTERM and SIGHUP finish the current step: the run writes the
  // last completed state and removes its temporary file.
  const SignalGuard stop_on_signals;
  auto writer = open_snapshot_writer(output, write_options(vm));
  const long first_step = snapshot.step;
  const std::size_t n = snapshot.particles.size();
  // Mass, momentum and energy depend only on m, v and u, which the density
  // pass does not change: the input's totals are the run's initial totals.
  const Totals initial = totals_of(snapshot.particles);
  // The particles and the last pass move into the simulation: from here on
  // `snapshot` is the outputs' metadata, and each output is written from the
  // simulation's own arrays (no copy of the state per particle).
  auto sim = make_simulation(snapshot.scene, std::exchange(snapshot.particles, {}), snapshot.time, snapshot.step,
                             ThreadSetting(threads, vm.count("fixed-threads") > 0),
                             std::exchange(snapshot.last_pass, {}));
  const auto start = std::chrono::steady_clock::now();
  const bool timing = !vm.count("no-timing");
  // The metadata of an output of `state`: the input's and the run's figures.
  auto header_of = [&](const ParticleState& state, double time, long step, const char* status) {
    Snapshot out = snapshot;
    out.time = time;
    out.step = step;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const long steps = step - first_step;
    const Totals now = totals_of(state);
    out.set_info("status", status);
    out.set_info("steps", std::to_string(steps));
    if (timing) {
      out.set_info("wall_seconds", format_double(seconds));
      out.set_info("ns_per_particle_step", format_double(steps > 0 ? seconds * 1e9 / (static_cast<double>(steps) *
                                                                                      static_cast<double>(n))
                                                                    : 0.0));
    }
    // Relative drifts: energy against |E0|, momentum against sum m |v|.
    out.set_info("energy_drift", format_double((now.energy - initial.energy) / std::abs(initial.energy)));
    // Momentum less what the walls and frozen ends gave, against sum m |v|.
    const double p_scale = std::max(now.abs_momentum, initial.abs_momentum);
    const double p_drift = now.momentum - initial.momentum - sim->boundary_impulse();
    out.set_info("momentum_drift", format_double(p_scale > 0 ? p_drift / p_scale : 0.0));
    out.set_info("boundary_impulse", format_double(sim->boundary_impulse()));
    out.set_info("mass_drift", format_double((now.mass - initial.mass) / initial.mass));
    return out;
  };
  auto emit = [&](const Snapshot& header, const ParticleState& state, const LastPass& last) {
    writer->write(header, state, last);
    ctx.log->debug("wrote the snapshot at t = {}, step {} ({})", format_double(header.time), header.step,
                   header.info_value("status").value_or(""));
  };
  // The simulation's state now, with its last pass and a header of the
  // given status, to `sink`: the output or the checkpoint.
  auto with_current = [&](const char* status, const auto& sink) {
    sim->with_last_pass([&](const LastPass& last) {
      sink(header_of(sim->state(), sim->time(), sim->step_count(), status), sim->state(), last);
    });
  };
  auto emit_current = [&](const char* status) { with_current(status, emit); };
  auto checkpoint_current = [&] {
    with_current("checkpoint", [&](const Snapshot& header, const ParticleState& state, const LastPass& last) {
      checkpoint->write(header, state, last, write_options(vm));
    });
  };
  // The output is whole once committed: the checkpoint has done its job.
  // The tables are closed first, so that a run whose table fails (a full
  // disk) leaves no output at all, as one whose snapshot fails.
  auto commit = [&] {
    if (totals) totals->close();
    if (probes) probes->close();
    writer->commit();
    if (totals) totals->commit();
    if (probes) probes->commit();
    if (checkpoint) checkpoint->remove();
  };
  auto log_totals = [&] {
    const double t = sim->time(), step = static_cast<double>(sim->step_count());
    if (totals) {
      const Totals now = sim->totals();
      totals->add({t, step, now.mass, now.momentum, now.energy, sim->boundary_impulse()});
    }
    if (probes)
      for (const double x : probe_x) {
        const SolutionValues at = values_at(sim->state(), x);
        probes->add({t, step, x, at.rho, at.v, at.p, at.u});
      }
  };
  log_totals();

  ProgressBar bar(ctx.progress || (ctx.verbosity >= 0 && isatty(STDERR_FILENO)), snapshot.time, t_end);
  RunOptions opts;
  opts.t_end = t_end;
  opts.every = every;
  opts.on_output = [&](const ParticleState&, double, long) { emit_current("ok"); };
  opts.on_step = [&](double t, long step) {
    bar.update(t, step);
    log_totals();
    if (checkpoint && checkpoint->due(t)) checkpoint_current();
  };
  opts.on_failure = [&](const ParticleState& s, const LastPass& last, double t, long step) {
    bar.finish();
    emit(header_of(s, t, step, "failed"), s, last);
    commit();
  };
  opts.stop_requested = [] { return SignalGuard::signal() != 0; };
  const RunReport report = run(*sim, opts);
  bar.finish();
  if (report.interrupted) {
    emit_current("interrupted");
    commit();
    ctx.log->warn("stopped by SIG{} at t = {}, step {}: wrote the last completed step with status = interrupted",
                  sigabbrev_np(SignalGuard::signal()), format_double(sim->time()), sim->step_count());
    return kExitSignalBase + SignalGuard::signal();
  }
  commit();
  const double e_drift = (report.final.energy - report.initial.energy) / std::abs(report.initial.energy);
  const double p_scale = std::max(report.final.abs_momentum, report.initial.abs_momentum);
  const double p_drift = report.final.momentum - report.initial.momentum - sim->boundary_impulse();
  ctx.log->info("{} particles, {} steps to t = {} in {:.3f} s ({:.1f} ns per particle-step); energy drift {:.3e}, "
                "momentum drift {:.3e} (of sum m|v|, less the boundary impulse)",
                n, report.steps, format_double(t_end), report.wall_seconds, report.ns_per_particle_step, e_drift,
                p_scale > 0 ? p_drift / p_scale : 0.0);
  if (threads > 1 && !vm.count("fixed-threads"))
    ctx.log->info("{} threads: {} of the {} steps on one (the trials', and where one measured faster)", threads,
                  sim->steps_on_one_thread(), report.steps);
  return 0;
}

}  // namespace sphtube::cli
