// The contact metrics and the spatial mean of compare on synthetic
// snapshots whose answer is known: the exact solution itself (every metric
// 0), and the exact solution with one planted error.
#include <catch2/catch.hpp>

#include <cmath>

#include "sphtube/compare.hpp"
#include "sphtube/contact_metrics.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/riemann.hpp"

using namespace sphtube;

namespace {

// Particles per snapshot, and h in particle spacings (3 h is then 6 of them).
constexpr std::size_t kParticles = 1000;
constexpr double kHSpacings = 2.0;

// The exact solution of a scene at time t on kParticles equally spaced
// particles, (k + 1/2) dx over the domain.
Snapshot exact_snapshot(const std::string& scene, double t) {
  Snapshot s;
  s.scene = Scene::load(scene);
  s.time = t;
  const SceneParams& p = s.scene.params();
  const riemann::Solver solver({p.left.rho, p.left.v, p.left.p}, {p.right.rho, p.right.v, p.right.p}, p.gamma);
  const double dx = (p.xmax - p.xmin) / static_cast<double>(kParticles);
  ParticleState& ps = s.particles;
  ps.resize(kParticles);
  for (std::size_t i = 0; i < kParticles; ++i) {
    ps.x[i] = p.xmin + (static_cast<double>(i) + 0.5) * dx;
    const riemann::State st = solver.sample(ps.x[i], p.x0, t);
    ps.rho[i] = st.rho;
    ps.v[i] = st.v;
    ps.p[i] = st.p;
    ps.u[i] = riemann::specific_internal_energy(st, p.gamma);
    ps.h[i] = kHSpacings * dx;
    ps.m[i] = st.rho * dx;
  }
  return s;
}

std::pair<double, double> whole_tube(const Snapshot& s) {
  return {s.scene.params().xmin, s.scene.params().xmax};
}

riemann::StarRegion star_of(const Snapshot& s) {
  const SceneParams& p = s.scene.params();
  return riemann::Solver({p.left.rho, p.left.v, p.left.p}, {p.right.rho, p.right.v, p.right.p}, p.gamma).star();
}

// The particle nearest x (kParticles equally spaced: x_k = xmin + (k + 1/2) dx).
std::size_t nearest(const Snapshot& s, double x) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.particles.size(); ++i)
    if (std::abs(s.particles.x[i] - x) < std::abs(s.particles.x[best] - x)) best = i;
  return best;
}

// Over the whole tube.
ContactMetrics metrics_of(const Snapshot& s) { return contact_metrics(s, whole_tube(s)); }

double contact_of(const Snapshot& s) { return s.scene.params().x0 + star_of(s).v_star * s.time; }

constexpr double kSodTime = 0.2;
constexpr double kRoundOff = 1e-12;

}  // namespace

TEST_CASE("contact metrics: the exact solution itself has no blip and no spike", "[unit][contact]") {
  const Snapshot s = exact_snapshot("sod", kSodTime);
  const ContactMetrics c = metrics_of(s);
  REQUIRE(c.measured());
  REQUIRE(c.pressure_blip.value);
  CHECK(*c.pressure_blip.value == Approx(0.0).margin(kRoundOff));
  CHECK(c.pressure_blip.x == Approx(contact_of(s)));
  REQUIRE(c.u_spike.value);
  CHECK(*c.u_spike.value == Approx(0.0).margin(kRoundOff));
  REQUIRE(c.v_oscillation.value);
  CHECK(*c.v_oscillation.value == Approx(0.0).margin(kRoundOff));
  REQUIRE(c.head_rho.value);
  CHECK(*c.head_rho.value == Approx(0.0).margin(kRoundOff));
  REQUIRE(c.head_v.value);
  CHECK(*c.head_v.value == Approx(0.0).margin(kRoundOff));
  // Sod: a rarefaction on the left, no stream meets another, none runs into a wall.
  CHECK_FALSE(c.collision_rho.value);
  CHECK(c.collision_rho.why_not == "no collision: the left wave is not a shock");
  CHECK_FALSE(c.wall_rho.value);
  CHECK(c.wall_rho.why_not == "no wall that the gas runs into");
}

TEST_CASE("contact metrics: a planted 10% pressure bump at the contact is a blip of 0.10", "[unit][contact]") {
  Snapshot s = exact_snapshot("sod", kSodTime);
  const double p_star = star_of(s).p_star;
  s.particles.p[nearest(s, contact_of(s))] = 1.1 * p_star;
  const ContactMetrics c = metrics_of(s);
  REQUIRE(c.pressure_blip.value);
  CHECK(*c.pressure_blip.value == Approx(0.10).epsilon(1e-9));
  // p*, not the left state's p: the same bump on p_L would read 0.10 nowhere.
  CHECK(*c.u_spike.value == Approx(0.0).margin(kRoundOff));
  // A bump more than 3 h from the contact is not the contact's.
  Snapshot far = exact_snapshot("sod", kSodTime);
  const std::size_t beyond = nearest(far, contact_of(far)) + 7;  // 7 dx = 3.5 h
  far.particles.p[beyond] = 1.1 * p_star;
  CHECK(*metrics_of(far).pressure_blip.value == Approx(0.0).margin(kRoundOff));
}

TEST_CASE("contact metrics: u beyond the exact range at the contact is the u spike", "[unit][contact]") {
  Snapshot s = exact_snapshot("sod", kSodTime);
  const riemann::StarRegion st = star_of(s);
  const double gamma = s.scene.params().gamma;
  const double u_hot = st.p_star / ((gamma - 1.0) * st.rho_star_right);  // the light side is hotter
  const std::size_t i = nearest(s, contact_of(s)) + 1;
  REQUIRE(s.particles.x[i] > contact_of(s));
  s.particles.u[i] = 1.1 * u_hot;
  CHECK(*metrics_of(s).u_spike.value == Approx(0.10).epsilon(1e-9));
  // A value between u*_L and u*_R (a smeared contact) is no spike.
  Snapshot smeared = exact_snapshot("sod", kSodTime);
  const double u_cold = st.p_star / ((gamma - 1.0) * st.rho_star_left);
  smeared.particles.u[i] = 0.5 * (u_cold + u_hot);
  CHECK(*metrics_of(smeared).u_spike.value == Approx(0.0).margin(kRoundOff));
  // Below the cold side's u, relative to it.
  smeared.particles.u[i] = 0.95 * u_cold;
  CHECK(*metrics_of(smeared).u_spike.value == Approx(0.05).epsilon(1e-9));
}

TEST_CASE("contact metrics: v off v* on a plateau is the post-shock oscillation", "[unit][contact]") {
  Snapshot s = exact_snapshot("sod", kSodTime);
  const riemann::StarRegion st = star_of(s);
  const SceneParams& p = s.scene.params();
  // Midway between the contact and the shock, on the right plateau.
  const double shock = p.x0 + st.right.speed * s.time;
  s.particles.v[nearest(s, 0.5 * (contact_of(s) + shock))] = 1.05 * st.v_star;
  ContactMetrics c = metrics_of(s);
  REQUIRE(c.v_oscillation.value);
  CHECK(*c.v_oscillation.value == Approx(0.05).epsilon(1e-9));
  // Within 6 h of the shock front it is the shock's profile, not an
  // oscillation (h is 2 spacings: 11 particles back is 5.5 h).
  Snapshot front = exact_snapshot("sod", kSodTime);
  front.particles.v[nearest(front, shock) - 11] = 1.05 * st.v_star;
  CHECK(*metrics_of(front).v_oscillation.value == Approx(0.0).margin(kRoundOff));
  // Beyond it, the plateau's (13 particles back: 6.5 h).
  front.particles.v[nearest(front, shock) - 13] = 1.05 * st.v_star;
  CHECK(*metrics_of(front).v_oscillation.value == Approx(0.05).epsilon(1e-9));
  // No v*, no relative oscillation: a stationary contact.
  const Snapshot still = exact_snapshot("stationary-contact", 1.0);
  c = metrics_of(still);
  CHECK_FALSE(c.v_oscillation.value);
  CHECK(c.v_oscillation.why_not == "v* = 0: |v - v*| / |v*| has no scale");
}

TEST_CASE("contact metrics: rho above the side state ahead of a rarefaction head, and v's dip", "[unit][contact]") {
  Snapshot s = exact_snapshot("sod", kSodTime);
  const SceneParams& p = s.scene.params();
  const double head = p.x0 + star_of(s).left.head * s.time;
  const double cs_left = IdealGas{p.gamma}.sound_speed(p.left.rho, p.left.p);
  std::size_t i = nearest(s, head);
  if (s.particles.x[i] > head) --i;  // in the undisturbed gas
  s.particles.rho[i] = 1.021 * p.left.rho;
  s.particles.v[i] = -0.025;
  ContactMetrics c = metrics_of(s);
  REQUIRE(c.head_rho.value);
  CHECK(*c.head_rho.value == Approx(0.021).epsilon(1e-9));
  CHECK(c.head_rho.x == Approx(head));
  REQUIRE(c.head_v.value);
  CHECK(*c.head_v.value == Approx(-0.025 / cs_left).epsilon(1e-9));
  // The mirror image (a right-facing rarefaction) gives the same numbers.
  Snapshot mirror;
  mirror.scene = Scene::load("sod", {"left.rho=0.125", "left.p=0.1", "right.rho=1", "right.p=1"});
  mirror.time = s.time;
  const std::size_t n = s.particles.size();
  mirror.particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = n - 1 - k;
    mirror.particles.x[k] = 1.0 - s.particles.x[j];
    mirror.particles.v[k] = -s.particles.v[j];
    for (auto field : {&ParticleState::rho, &ParticleState::p, &ParticleState::u, &ParticleState::h})
      (mirror.particles.*field)[k] = (s.particles.*field)[j];
  }
  c = metrics_of(mirror);
  REQUIRE(c.head_v.value);
  CHECK(*c.head_v.value == Approx(-0.025 / cs_left).epsilon(1e-9));
  CHECK(*c.head_rho.value == Approx(0.021).epsilon(1e-9));
  // The bump a run sends ahead of the head travels 10 to 40 h ahead of it: still the head's.
  Snapshot ahead = exact_snapshot("sod", kSodTime);
  ahead.particles.rho[nearest(ahead, head) - 40] = 1.03 * p.left.rho;
  CHECK(*metrics_of(ahead).head_rho.value == Approx(0.03).epsilon(1e-9));
  // Behind the head the exact solution is the fan, not the side state.
  ahead.particles.rho[nearest(ahead, head) - 40] = p.left.rho;
  ahead.particles.rho[nearest(ahead, head) + 3] = 1.03 * p.left.rho;
  CHECK(*metrics_of(ahead).head_rho.value == Approx(0.0).margin(kRoundOff));
  // No rarefaction, no head.
  const Snapshot noh = exact_snapshot("noh", 0.6);
  c = metrics_of(noh);
  CHECK_FALSE(c.head_rho.value);
  CHECK(c.head_rho.why_not == "no rarefaction");
}

TEST_CASE("contact metrics: the density where two streams collide, and at a wall", "[unit][contact]") {
  // Noh: both waves shocks, the gas meets at x0; 17% below rho* (4, to
  // the scene's small p) there.
  Snapshot s = exact_snapshot("noh", 0.6);
  ContactMetrics c = metrics_of(s);
  REQUIRE(c.collision_rho.value);
  CHECK(*c.collision_rho.value == Approx(0.0).margin(kRoundOff));
  const std::size_t i = nearest(s, contact_of(s));
  s.particles.rho[i] *= 0.83;
  c = metrics_of(s);
  REQUIRE(c.collision_rho.value);
  CHECK(*c.collision_rho.value == Approx(-0.17).epsilon(1e-9));
  // Open ends: no wall to reflect.
  CHECK_FALSE(c.wall_rho.value);

  // The peak problem: the right gas runs into the right wall, which
  // reflects a shock; the wall's exact density is that of gas | its mirror image.
  s = exact_snapshot("peak", 0.0039);
  const SceneParams& p = s.scene.params();
  const riemann::Solver wall({p.right.rho, p.right.v, p.right.p}, {p.right.rho, -p.right.v, p.right.p}, p.gamma);
  const double rho_wall = wall.star().rho_star_left;
  s.particles.rho.back() = 0.9 * rho_wall;
  c = metrics_of(s);
  INFO(c.wall_rho.why_not);
  REQUIRE(c.wall_rho.value);
  CHECK(*c.wall_rho.value == Approx(-0.10).epsilon(1e-9));
  CHECK(c.wall_rho.x == p.xmax);
  // Once the reflected shock has met the central waves, the wall's star state is gone.
  s.time = 1.0;
  CHECK(metrics_of(s).wall_rho.why_not ==
        "the right wall's reflected shock has met the central waves by t = 1");
  // Toro's test 5: the shocks of tests 3 and 4 collide at the contact, and
  // both gases move away from their walls.
  s = exact_snapshot("toro-5", 0.035);
  c = metrics_of(s);
  CHECK_FALSE(c.wall_rho.value);
  REQUIRE(c.collision_rho.value);
  CHECK(*c.collision_rho.value == Approx(0.0).margin(kRoundOff));
}

TEST_CASE("contact metrics are n/a without an exact Riemann solution and say why", "[unit][contact]") {
  Snapshot s = exact_snapshot("sod", kSodTime);
  s.time = 0.0;
  CHECK(metrics_of(s).why_not == "t = 0: the waves have not formed");
  Snapshot wave;
  wave.scene = Scene::load("sound-wave");
  wave.time = 0.1;
  wave.particles = s.particles;
  const ContactMetrics c = contact_metrics(wave, whole_tube(s));
  CHECK_FALSE(c.measured());
  CHECK(c.why_not == "the scene is not a Riemann problem of two states");
  CHECK_FALSE(c.pressure_blip.value);
  CHECK(c.pressure_blip.why_not == c.why_not);
  const Snapshot sod = exact_snapshot("sod", kSodTime);
  CHECK(compare_to_snapshot(sod, sod, whole_tube(sod)).contact.why_not ==
        "measured against a snapshot");
  CHECK(compare_to_exact(sod, whole_tube(sod)).contact.measured());
}

TEST_CASE("the spatial mean weights each particle by its spacing", "[unit][contact]") {
  // Against a reference of zeros, the error of each field is the field.
  Snapshot zero;
  zero.scene = Scene::load("sod");
  zero.particles.resize(2);
  zero.particles.x = {0.0, 1.0};
  for (auto field : {&ParticleState::rho, &ParticleState::v, &ParticleState::p, &ParticleState::u})
    zero.particles.*field = {0.0, 0.0};

  // Equal spacing, the window's edges midway: the two means agree.
  Snapshot even = zero;
  constexpr std::size_t kEven = 10;
  even.particles.resize(kEven);
  for (std::size_t i = 0; i < kEven; ++i) {
    even.particles.x[i] = (static_cast<double>(i) + 0.5) / kEven;
    even.particles.rho[i] = static_cast<double>(i * i);
  }
  const auto widths = cell_widths(even.particles.x, {0.0, 1.0});
  for (const double w : widths) CHECK(w == Approx(1.0 / kEven));
  Comparison c = compare_to_snapshot(even, zero, {0.0, 1.0});
  CHECK(c.norms[0].l1_spatial == Approx(c.norms[0].l1).epsilon(1e-14));
  CHECK(c.norms[0].l1 == Approx(28.5));  // (0 + 1 + ... + 81) / 10

  // Unequal spacing: cells [0, 0.15], [0.15, 0.4], [0.4, 1] in the window 0:1.
  Snapshot uneven = zero;
  uneven.particles.resize(3);
  uneven.particles.x = {0.1, 0.2, 0.6};
  uneven.particles.rho = {1.0, 2.0, 3.0};
  const auto cells = cell_widths(uneven.particles.x, {0.0, 1.0});
  CHECK(cells[0] == Approx(0.15));
  CHECK(cells[1] == Approx(0.25));
  CHECK(cells[2] == Approx(0.6));
  c = compare_to_snapshot(uneven, zero, {0.0, 1.0});
  CHECK(c.norms[0].l1 == Approx(2.0));
  CHECK(c.norms[0].l1_spatial == Approx(0.15 * 1.0 + 0.25 * 2.0 + 0.6 * 3.0));
  // Clipped to the window 0.15:0.7: the first particle is out, the cells
  // [0.15, 0.4] and [0.4, 0.7].
  c = compare_to_snapshot(uneven, zero, {0.15, 0.7});
  CHECK(c.norms[0].l1 == Approx(2.5));
  CHECK(c.norms[0].l1_spatial == Approx((0.25 * 2.0 + 0.3 * 3.0) / 0.55));
  // Order does not matter: the same particles unsorted.
  uneven.particles.x = {0.6, 0.1, 0.2};
  uneven.particles.rho = {3.0, 1.0, 2.0};
  c = compare_to_snapshot(uneven, zero, {0.0, 1.0});
  CHECK(c.norms[0].l1_spatial == Approx(2.45));
}
