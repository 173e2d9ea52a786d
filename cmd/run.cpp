// sphtube run: evolve a snapshot to the scene's end time.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "sphtube/error.hpp"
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
       "threads for the run's particle loops (results differ from one thread's in the last bits)")
      ("help,h", "print this help and exit");
  add_output_options(options);
  add_selection_options(options);
  po::positional_options_description positional;
  positional.add("input", 1);
  const auto vm = parse_options(args, options, positional);
  if (vm.count("help")) {
    print_help("sphtube run [FILE|-] [--t-end T] [--every DT] [--set section.key=value ...] [--threads N]\n"
               "       [-o FILE|-] [--format NAME] [--snapshot K | --time T]",
               "Reads a snapshot (the last of a stream, or the one chosen), evolves it with the scheme of its\n"
               "scene to the end time and writes the final snapshot, and one every DT if asked. The output\n"
               "metadata records steps, wall_seconds, ns_per_particle_step and the relative energy and momentum drift. If the\n"
               "state becomes unphysical the run stops with an error naming step, time and particle, and\n"
               "still writes the last good snapshot.",
               options);
    return 0;
  }
  const int threads = vm["threads"].as<int>();
  if (threads < 1) throw UsageError("--threads must be at least 1");
  const std::string input = vm["input"].as<std::string>();
  refuse_terminal_input(ctx, input);
  Snapshot snapshot = read_snapshot(input, selection_of(vm));
  if (vm.count("set"))
    for (const auto& assignment : vm["set"].as<std::vector<std::string>>()) set_scene_key(snapshot.scene, assignment);
  const SceneParams& params = snapshot.scene.params();
  const double t_end = vm.count("t-end") ? vm["t-end"].as<double>() : params.t_end;
  const double every = vm.count("every") ? vm["every"].as<double>() : params.every;
  if (!(t_end > snapshot.time))
    throw UsageError("the end time " + format_double(t_end) + " is not after the snapshot's time " +
                     format_double(snapshot.time));
  if (every < 0.0) throw UsageError("--every must be >= 0");
  if (vm.count("t-end")) snapshot.scene.set("scene.t_end", format_double(t_end));
  add_history(snapshot, ctx, vm);
  snapshot.source = std::string("sphtube ") + version();
  snapshot.info.clear();

  auto writer = open_snapshot_writer(vm["output"].as<std::string>(), write_options(vm));
  auto sim = make_simulation(snapshot.scene, snapshot.particles, snapshot.time, snapshot.step, threads);
  const auto start = std::chrono::steady_clock::now();
  const long first_step = snapshot.step;
  const std::size_t n = snapshot.particles.size();
  // Mass, momentum and energy depend only on m, v and u, which the density
  // pass does not change: the input's totals are the run's initial totals.
  const Totals initial = totals_of(snapshot.particles);
  auto emit = [&](const ParticleState& state, double time, long step, const char* status) {
    Snapshot out = snapshot;
    out.particles = state;
    out.time = time;
    out.step = step;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const long steps = step - first_step;
    const Totals now = totals_of(state);
    out.set_info("status", status);
    out.set_info("steps", std::to_string(steps));
    out.set_info("wall_seconds", format_double(seconds));
    out.set_info("ns_per_particle_step",
                 format_double(steps > 0 ? seconds * 1e9 / (static_cast<double>(steps) * static_cast<double>(n)) : 0.0));
    // Relative drifts: energy against |E0|, momentum against sum m |v|.
    out.set_info("energy_drift", format_double((now.energy - initial.energy) / std::abs(initial.energy)));
    // Momentum less what the walls and frozen ends gave, against sum m |v|.
    const double p_scale = std::max(now.abs_momentum, initial.abs_momentum);
    const double p_drift = now.momentum - initial.momentum - sim->boundary_impulse();
    out.set_info("momentum_drift", format_double(p_scale > 0 ? p_drift / p_scale : 0.0));
    out.set_info("boundary_impulse", format_double(sim->boundary_impulse()));
    out.set_info("mass_drift", format_double((now.mass - initial.mass) / initial.mass));
    writer->write(out);
    ctx.log->debug("wrote the snapshot at t = {}, step {} ({})", format_double(time), step, status);
  };

  ProgressBar bar(ctx.progress || (ctx.verbosity >= 0 && isatty(STDERR_FILENO)), snapshot.time, t_end);
  RunOptions opts;
  opts.t_end = t_end;
  opts.every = every;
  opts.on_output = [&](const ParticleState& s, double t, long step) { emit(s, t, step, "ok"); };
  opts.on_step = [&](double t, long step) { bar.update(t, step); };
  opts.on_failure = [&](const ParticleState& s, double t, long step) {
    bar.finish();
    emit(s, t, step, "failed");
    writer->commit();
  };
  const RunReport report = run(*sim, opts);
  bar.finish();
  writer->commit();
  const double e_drift = (report.final.energy - report.initial.energy) / std::abs(report.initial.energy);
  const double p_scale = std::max(report.final.abs_momentum, report.initial.abs_momentum);
  const double p_drift = report.final.momentum - report.initial.momentum - sim->boundary_impulse();
  ctx.log->info("{} particles, {} steps to t = {} in {:.3f} s ({:.1f} ns per particle-step); energy drift {:.3e}, "
                "momentum drift {:.3e} (of sum m|v|, less the boundary impulse)",
                n, report.steps, format_double(t_end), report.wall_seconds, report.ns_per_particle_step, e_drift,
                p_scale > 0 ? p_drift / p_scale : 0.0);
  return 0;
}

}  // namespace sphtube::cli
