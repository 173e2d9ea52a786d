// A resolution ladder of one scene, for one or more scheme variants: the
// rows of a work-precision table. The sweep is a plan of independent runs,
// each described completely by one line of text, so that the runs can be
// handed to GNU parallel or a Slurm job array and their result rows merged
// into the table a local sweep prints (docs/SCALING.md).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sphtube/compare.hpp"
#include "sphtube/scene.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube {

struct SweepVariant {
  std::string name;                    // "default" when none is given
  std::vector<std::string> overrides;  // section.key=value
};

struct SweepRow {
  std::string variant;
  long n = 0;
  long steps = 0;
  double wall_seconds = 0.0;
  double ns_per_particle_step = 0.0;
  Comparison comparison;              // rho, v, p, u in that order
  std::vector<double> order_l1;       // observed L1 order against the previous n; empty for the first
  std::string status = "ok";          // or the failure of an unphysical run (no norms then), or "missing"
};

// One run of a sweep with everything it needs: what a plan line holds.
struct SweepRun {
  std::string id;                      // VARIANT-nN, unique in its plan
  std::string version;                 // of the sphtube that planned it
  std::string scene;                   // a built-in scene's name, or the scene file's name
  std::string scene_text;              // the scene file's content; empty for a built-in scene
  std::string variant;
  std::vector<std::string> overrides;  // the sweep's --set, then the variant's
  long n = 0;
  int threads = 1;
  int repeat = 1;
};

// Throws ConfigError for a variant name or n given twice, or a variant name
// that cannot be part of a file name (letters, digits and . _ + - only):
// a run's id is VARIANT-nN.
void check_sweep_names(const std::vector<SweepVariant>& variants, const std::vector<long>& ns);

// The runs of a sweep, variant by variant (in the given order) and n by n:
// the order of the table's rows. A scene file is read once, into every run.
// Throws ConfigError for a bad scene, variant or override (before any run),
// and as check_sweep_names.
std::vector<SweepRun> plan_sweep(const std::string& scene, const std::vector<std::string>& overrides,
                                 const std::vector<SweepVariant>& variants, const std::vector<long>& ns,
                                 int threads = 1, int repeat = 1);

// The run as one line of printable text without blanks inside its fields:
// "ID version=V scene=NAME n=N threads=T repeat=R variant=NAME set=KEY=VALUE ...
// [ini=TEXT]", each value with '%', blanks, commas and control characters
// written as %XX. parse_plan_line reads it back (throws ConfigError naming
// what is wrong).
std::string format_plan_line(const SweepRun& run);
SweepRun parse_plan_line(std::string_view line);

// Runs one planned run (`repeat` times for the fastest wall time) and
// measures it against the exact solution; keep, if given, is handed the
// final snapshot. A run that becomes unphysical or cannot be measured is a
// row with its status; a run whose scene is bad throws ConfigError.
SweepRow run_planned(const SweepRun& run, const std::function<void(const Snapshot&)>& keep = {});

// Every run of the plan, `jobs` at a time (largest first), the rows in plan
// order with their observed orders. keep is called from the worker threads,
// one call at a time.
std::vector<SweepRow> run_plan(const std::vector<SweepRun>& runs, int jobs,
                               const std::function<void(const SweepRun&, const Snapshot&)>& keep = {});

// plan_sweep and run_plan in one.
std::vector<SweepRow> run_sweep(const std::string& scene, const std::vector<std::string>& overrides,
                                const std::vector<SweepVariant>& variants, const std::vector<long>& ns, int jobs,
                                int threads = 1, int repeat = 1);

// The observed order p = log(L1(n_prev) / L1(n)) / log(n / n_prev) of each
// row against the row before it of the same variant, where both are ok.
void add_observed_orders(std::vector<SweepRow>& rows);

// The work-precision table: a header line
// "variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,...,Linf_u,L1_spatial_rho,...,L1_spatial_u,
// contact_p,contact_u,plateau_v,head_rho,head_v,collision_rho,wall_rho,order_rho,...,order_u,status"
// (the contact metrics empty where n/a) and one line per row.
std::string format_sweep_table(const std::vector<SweepRow>& rows);

// The result of one run as `sweep --one` writes it: "# sphtube-sweep-run 1",
// "# run <its plan line>", a header "id,variant,n,steps,...,Linf_u,L1_spatial_rho,...,wall_rho,status"
// and the row (no orders: they belong to the ladder).
std::string format_run_result(const SweepRun& run, const SweepRow& row);

// What `sweep --collect DIR` finds: the rows of DIR/plan in plan order, each
// with the result found for it under DIR/runs/ (every *.csv file there, each
// holding any number of run results), the orders recomputed. A run without
// a result is a row with status "missing"; problems names each such run and
// each failed one by id, and every result that was ignored and why.
struct CollectedSweep {
  std::vector<SweepRow> rows;
  std::vector<std::string> problems;
  std::size_t missing = 0;
};
CollectedSweep collect_sweep(const std::string& dir);

// What one planned run costs, estimated before it runs: its steps from the
// initial state's time step (the Courant and force limits at t = 0, with a
// margin for waves that speed up), and the memory of its particles.
struct RunCost {
  double steps = 0.0;
  double bytes = 0.0;
};
RunCost estimate_cost(const SweepRun& run);

// "100,200,400" or "100:12800:x2" (geometric, factor 2) or "100:1000:+100".
std::vector<long> parse_resolution_ladder(const std::string& text);

}  // namespace sphtube
