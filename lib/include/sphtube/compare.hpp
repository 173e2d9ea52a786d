// Error norms of a snapshot against the solution of its own scene and time
// (exact, linear or a stored reference), or against another snapshot; and
// that solution itself, which plot-data draws.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sphtube/contact_metrics.hpp"
#include "sphtube/error.hpp"
#include "sphtube/snapshot.hpp"

namespace sphtube {

struct FieldNorms {
  std::string field;  // rho, v, p, u
  double l1 = 0.0;    // (1/N_w) sum |f_i - f_ref(x_i)|
  double l2 = 0.0;    // sqrt((1/N_w) sum (f_i - f_ref(x_i))^2)
  double linf = 0.0;  // max |f_i - f_ref(x_i)|
  // The spatial mean, as a grid code measures L1 (each cell by its width):
  // sum w_i |f_i - f_ref(x_i)| / sum w_i, w_i the particle's cell
  // (cell_widths, contact_metrics.hpp); l1 above is the particle mean.
  double l1_spatial = 0.0;
};

struct Comparison {
  std::vector<FieldNorms> norms;
  std::size_t n_window = 0;
  double window_min = 0.0, window_max = 0.0;
  // What the norms are against, for reports: "the exact Riemann solution",
  // "the linear sound wave", "the reference solution of NAME".
  std::string against;
  // Against the exact Riemann solution: the contact metrics; otherwise
  // each is n/a and contact.why_not says why.
  ContactMetrics contact = no_contact_metrics("not measured");
};

// No particle lies in the window compared over: the user's error for
// compare (a ConfigError), a failed run for sweep, where a variant's h can
// move the default window's edges past each other.
class EmptyWindowError : public ConfigError {
 public:
  using ConfigError::ConfigError;
};

// The scene's compare.window, or else the domain less the frozen particles,
// the kernel support next to each wall, frozen or open end, and, for a
// Riemann problem, the part the ends' own waves have reached by now (gas
// moving at a wall or an open end: scene.hpp, end_wave_speed).
std::pair<double, double> default_window(const Snapshot& snapshot);

// The fields of a solution at one x.
struct SolutionValues {
  double rho, v, p, u;
};

// The particles of a state (sorted by x) at x, linearly interpolated
// between the two that bracket it, constant beyond its ends: how compare
// --against reads a snapshot, and what run --probe records.
SolutionValues values_at(const ParticleState& state, double x);

// The solution of a snapshot's scene at the snapshot's time: what
// compare_to_exact measures against and plot-data draws, one function for both.
struct SceneSolution {
  // For reports: "the exact Riemann solution", "the linear sound wave",
  // "the reference solution of NAME".
  std::string against;
  // For a figure's key: "exact", "linear wave", "reference".
  std::string label;
  std::function<SolutionValues(double x)> at;
  // Where `at` is linear between neighbours (a reference's own x, sorted),
  // so that a line through these points is the solution; empty for a
  // solution to be sampled on a grid.
  std::vector<double> nodes;
};

// The exact Riemann solution for a two-state scene, the linear wave for an
// acoustic perturbation of the whole tube, or the reference solution built in
// for the scene's name (blast-wave, shu-osher) at its one time, linearly
// interpolated in x. Throws ConfigError for a scene without any of these, or
// a time the reference does not hold.
SceneSolution scene_solution(const Snapshot& snapshot);

// Against scene_solution(snapshot).
Comparison compare_to_exact(const Snapshot& snapshot, std::pair<double, double> window);

// A converged reference solution made by sphtube itself at high resolution
// (scripts/make-reference.sh) and built into the library from
// lib/data/<scene>-reference.csv; csv is "" if the file was missing at
// build time.
struct ReferenceSolution {
  const char* scene;
  const char* csv;
};
const std::vector<ReferenceSolution>& reference_solutions();
// The built-in reference of a scene name, or nullptr.
const ReferenceSolution* find_reference(const std::string& scene);
// Against another snapshot, linearly interpolated in x.
Comparison compare_to_snapshot(const Snapshot& snapshot, const Snapshot& reference,
                               std::pair<double, double> window);

}  // namespace sphtube
