#include "sphtube/init.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sphtube/eos.hpp"
#include "sphtube/error.hpp"
#include "sphtube/kernel.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/version.hpp"

namespace sphtube {
namespace {

// One region of uniform (or sinusoidally perturbed) gas between two jumps.
struct Region {
  double a, b;  // [a, b)
  PrimitiveState state;
  bool perturbed;
};

// Newton-Raphson on the cumulative mass stops here: relative to the spacing.
constexpr double kPlacementTolerance = 1e-14;
constexpr int kMaxPlacementIterations = 50;

// Particle k of a placement: position, state and mass m (already divided by
// the lattice density factor), with h and the thermodynamics that follow.
void set_particle(ParticleState& s, std::size_t k, const SceneParams& scene, double factor, double x, double rho,
                  double v, double p, double m) {
  const double local_dx = m * factor / rho;
  s.x[k] = x;
  s.v[k] = v;
  s.m[k] = m;
  s.rho[k] = rho;
  // adaptive: h = eta m / rho_sum with rho_sum = rho; fixed: h = eta dx
  s.h[k] = scene.smoothing == SmoothingRule::kAdaptive ? scene.eta * m / rho : scene.eta * local_dx;
  const IdealGas eos{scene.gamma};
  s.u[k] = eos.internal_energy(rho, p);
  s.p[k] = p;
  s.cs[k] = eos.sound_speed(rho, p);
  s.omega[k] = 1.0;
}

// ln(1 + e^s) without overflow for large s
double softplus(double s) { return s > 0.0 ? s + std::log1p(std::exp(-s)) : std::log1p(std::exp(s)); }

// A smoothed jump between two gas states, in the style of Monaghan (1997,
// JCP 136, 298) and Price (2012, JCP 231, 759); this Fermi-function profile
// and its width unit (the mean of the sides' spacings) are our own choice:
//   A(x) = A_R + (A_L - A_R) F(x),  F(x) = 1 / (1 + exp((x - x0) / width))
// for A = rho, v, p, with the integral of F, x - width ln(1 + exp((x - x0) / width)),
// giving the cumulative mass in closed form for equal-mass placement.
ParticleState place_smoothed(const SceneParams& scene, double factor) {
  const PrimitiveState& left = scene.left;
  const PrimitiveState& right = scene.right;
  const double length = scene.xmax - scene.xmin;
  const auto n = static_cast<std::size_t>(scene.n);
  const auto count = static_cast<double>(scene.n);
  const bool equal_mass = scene.placement == Placement::kEqualMass;
  // The mean of the two sides' spacings of the sharp jump sets the width.
  const double m_sharp = (left.rho * (scene.x0 - scene.xmin) + right.rho * (scene.xmax - scene.x0)) / count;
  const double mean_dx = equal_mass ? 0.5 * (m_sharp / left.rho + m_sharp / right.rho) : length / count;
  const double width = scene.jump_width * mean_dx;
  auto fermi = [&](double x) { return 1.0 / (1.0 + std::exp((x - scene.x0) / width)); };
  auto blend = [&](double a_left, double a_right, double x) { return a_right + (a_left - a_right) * fermi(x); };
  auto density = [&](double x) { return blend(left.rho, right.rho, x); };
  auto fermi_integral = [&](double x) { return x - width * softplus((x - scene.x0) / width); };
  // M(x) = int_xmin^x rho
  auto cumulative_mass = [&](double x) {
    return right.rho * (x - scene.xmin) + (left.rho - right.rho) * (fermi_integral(x) - fermi_integral(scene.xmin));
  };
  const double m = cumulative_mass(scene.xmax) / count;  // equal mass
  const double dx = length / count;                          // equal spacing
  ParticleState s;
  s.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double jc = static_cast<double>(k) + 0.5;
    double x = scene.xmin + jc * dx;
    if (equal_mass) {
      // M(x) = (k + 1/2) m: Newton-Raphson (M' = rho > 0) kept inside a
      // shrinking bracket, bisecting when a step would leave it.
      const double target = jc * m;
      double lo = scene.xmin, hi = scene.xmax;
      for (int it = 0; it < kMaxPlacementIterations; ++it) {
        const double f = cumulative_mass(x) - target;
        (f > 0.0 ? hi : lo) = x;
        double next = x - f / density(x);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        const double step = next - x;
        x = next;
        if (std::abs(step) < kPlacementTolerance * mean_dx) break;
      }
    }
    const double rho = density(x);
    set_particle(s, k, scene, factor, x, rho, blend(left.v, right.v, x), blend(left.p, right.p, x),
                 (equal_mass ? m : rho * dx) / factor);
  }
  return s;
}



// The regions left to right; vacuum regions hold no particles.
std::vector<Region> regions_of(const SceneParams& scene) {
  const Perturbation& perturb = scene.perturb;
  const bool any_perturbation = perturb.kind != PerturbKind::kNone;
  std::vector<Region> regions;
  if (any_perturbation && perturb.region == PerturbRegion::kAll) {
    regions.push_back({scene.xmin, scene.xmax, scene.left, true});
    return regions;
  }
  const double right_end = scene.x1 ? *scene.x1 : scene.xmax;
  regions.push_back({scene.xmin, scene.x0, scene.left, any_perturbation && perturb.region == PerturbRegion::kLeft});
  regions.push_back({scene.x0, right_end, scene.right, any_perturbation && perturb.region == PerturbRegion::kRight});
  if (scene.x1) regions.push_back({*scene.x1, scene.xmax, scene.third, false});
  return regions;
}

// S = sin(k x + phase) and its integral, for rho = rho0 (1 + A S):
// M(x) = rho0 [(x - a) - (A / k) (cos(k x + phase) - cos(k a + phase))]
struct Profile {
  const Perturbation& perturb;
  double shape(double x) const { return std::sin(perturb.wavenumber * x + perturb.phase); }
  double density(const Region& r, double x) const {
    return r.perturbed ? r.state.rho * (1.0 + perturb.amplitude * shape(x)) : r.state.rho;
  }
  double cumulative_mass(const Region& r, double x) const {
    if (!r.perturbed) return r.state.rho * (x - r.a);
    const double k = perturb.wavenumber;
    return r.state.rho *
           ((x - r.a) - perturb.amplitude / k * (std::cos(k * x + perturb.phase) - std::cos(k * r.a + perturb.phase)));
  }
};

// Particles per region from the regions' weights (mass or length).
// Cumulative rounding keeps the count exact and, for two regions, gives the
// lround(n w_left / w) of a single split; every region with gas gets at
// least one particle.
std::vector<long> particle_counts(const std::vector<double>& weight, long n) {
  double total = 0.0;
  for (const double w : weight) total += w;
  std::vector<long> count(weight.size());
  double so_far = 0.0;
  long placed = 0;
  for (std::size_t r = 0; r < weight.size(); ++r) {
    so_far += weight[r];
    long upto = r + 1 == weight.size() ? n : std::lround(static_cast<double>(n) * so_far / total);
    long later_with_gas = 0;
    for (std::size_t q = r + 1; q < weight.size(); ++q) later_with_gas += weight[q] > 0.0;
    if (weight[r] > 0.0) upto = std::max(upto, placed + 1);
    upto = std::min(upto, n - later_with_gas);
    count[r] = weight[r] > 0.0 ? upto - placed : 0;
    placed += count[r];
  }
  return count;
}

// The `count` particles of one region of weight `weight`, from index k_out.
void place_region(ParticleState& s, std::size_t k_out, const SceneParams& scene, const Profile& profile,
                  const Region& region, double weight, long count, double factor) {
  const bool equal_mass = scene.placement == Placement::kEqualMass;
  const double n_r = static_cast<double>(count);
  const double dx = (region.b - region.a) / n_r;  // equal spacing, or the mean spacing
  const double m_region = weight / n_r;            // equal mass: the mass per particle
  for (long j = 0; j < count; ++j) {
    const double jc = static_cast<double>(j) + 0.5;
    // Cell-centred: particle j at the centre of its share of the region,
    // so no particle sits on a jump and each jump stays exactly at its x.
    double x = region.a + jc * dx;
    if (region.perturbed && equal_mass) {
      // Invert the cumulative mass, M(x) = (j + 1/2) m, by Newton-Raphson
      // (M' = rho > 0: monotone) from the uniform lattice position.
      const double target = jc * m_region;
      for (int it = 0; it < kMaxPlacementIterations; ++it) {
        const double step = (profile.cumulative_mass(region, x) - target) / profile.density(region, x);
        x -= step;
        if (std::abs(step) < kPlacementTolerance * dx) break;
      }
    }
    const double rho = profile.density(region, x);
    double v = region.state.v, p = region.state.p;
    if (region.perturbed && profile.perturb.kind == PerturbKind::kAcoustic) {
      // The right-moving eigenvector of the linearised Euler equations:
      // drho / rho0 = dv / cs0 = dp / (gamma p0) = A S
      const double cs0 = IdealGas{scene.gamma}.sound_speed(region.state.rho, region.state.p);
      v += cs0 * profile.perturb.amplitude * profile.shape(x);
      p *= 1.0 + scene.gamma * profile.perturb.amplitude * profile.shape(x);
    }
    // Equal mass: m = M_region / n_region (rho dx when uniform); equal
    // spacing: m = rho(x) dx.
    set_particle(s, k_out++, scene, factor, x, rho, v, p, (equal_mass && region.perturbed ? m_region : rho * dx) / factor);
  }
}

// The regions of a scene with jumps, each with its weight (mass or length)
// and its particle count.
struct Split {
  std::vector<Region> regions;
  std::vector<double> weight;
  std::vector<long> count;
};

Split split(const SceneParams& scene, const Profile& profile) {
  Split out{regions_of(scene), {}, {}};
  // Each region's share: by mass for equal mass, by length for equal
  // spacing (vacuum has neither).
  const bool equal_mass = scene.placement == Placement::kEqualMass;
  out.weight.resize(out.regions.size());
  for (std::size_t r = 0; r < out.regions.size(); ++r) {
    const Region& region = out.regions[r];
    out.weight[r] = is_vacuum(region.state) ? 0.0
                    : equal_mass           ? profile.cumulative_mass(region, region.b)
                                           : region.b - region.a;
  }
  out.count = particle_counts(out.weight, scene.n);
  return out;
}

}  // namespace

std::vector<std::string> placement_warnings(const SceneParams& scene) {
  std::vector<std::string> warnings;
  if (scene.jump_width > 0.0) return warnings;
  const Profile profile{scene.perturb};
  const Split parts = split(scene, profile);
  // One kernel support across: 2 kSupport h, with h = eta spacings.
  const double support = 2.0 * kernel_support(scene.kernel) * scene.eta;
  const auto needed = static_cast<long>(std::ceil(support));
  static constexpr const char* kSide[] = {"left", "right", "third"};
  for (std::size_t r = 0; r < parts.regions.size(); ++r) {
    const long count = parts.count[r];
    if (parts.weight[r] == 0.0 || count >= needed) continue;
    const Region& region = parts.regions[r];
    const std::string side = parts.regions.size() == 1 ? "the" : std::string("the ") + kSide[r];
    const std::string advice = scene.placement == Placement::kEqualMass
                                   ? "particles.placement = equal-spacing gives each state its share of the length"
                                   : "more particles";
    warnings.push_back(side + " state (rho " + format_double(region.state.rho) + ") gets " + std::to_string(count) +
                       (count == 1 ? " particle" : " particles") + ", fewer than the " + std::to_string(needed) +
                       " one kernel support spans (2 x " + format_double(kernel_support(scene.kernel)) +
                       " h, h = " + format_double(scene.eta) + " spacings), so its density is never resolved: " +
                       advice);
  }
  return warnings;
}

ParticleState place_particles(const SceneParams& scene) {
  // rho_sum = C m / dx on a uniform lattice (kernel.hpp): m = rho dx / C
  // makes the summation density the intended one.
  const double factor =
      lattice_density_factor(scene.kernel, scene.eta, scene.smoothing == SmoothingRule::kAdaptive);
  if (scene.jump_width > 0.0) return place_smoothed(scene, factor);
  const Profile profile{scene.perturb};
  const auto [regions, weight, count] = split(scene, profile);
  ParticleState s;
  s.resize(static_cast<std::size_t>(scene.n));
  std::size_t k_out = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (count[r] == 0) continue;
    place_region(s, k_out, scene, profile, regions[r], weight[r], count[r], factor);
    k_out += static_cast<std::size_t>(count[r]);
  }
  return s;
}

Snapshot make_initial_snapshot(const Scene& scene) {
  auto sim = make_simulation(scene, place_particles(scene.params()), 0.0, 0);
  sim->prepare();
  Snapshot snapshot;
  snapshot.scene = scene;
  snapshot.time = 0.0;
  snapshot.step = 0;
  snapshot.source = std::string("sphtube ") + version();
  snapshot.particles = sim->state();
  return snapshot;
}

}  // namespace sphtube
