// Scenes (parsing, errors with file and line, overrides) and initial
// particles (jump exactly at x0, summation density equal to the intended).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "sphtube/eos.hpp"
#include "sphtube/error.hpp"
#include "sphtube/ini.hpp"
#include "sphtube/init.hpp"
#include "sphtube/kernel.hpp"
#include "sphtube/scene.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/state.hpp"

using namespace sphtube;

TEST_CASE("built-in scenes parse and round-trip through their INI", "[unit][scene]") {
  for (const auto& builtin : builtin_scenes()) {
    const Scene scene = Scene::load(builtin.name);
    const Scene again = Scene::parse(scene.to_ini(), "round-trip");
    CHECK(again.entries() == scene.entries());
  }
  const Scene worksheet = Scene::load("worksheet");
  const auto& w = worksheet.params();
  CHECK(w.xmin == -0.5);
  CHECK(w.right.p == Approx(0.4 * 0.25 * 1.795));  // p = (gamma - 1) rho u
  CHECK(w.smoothing == SmoothingRule::kFixed);
  CHECK(w.beta == 1.0);
  CHECK(Scene::load("sod").params().beta == 2.0);
}

TEST_CASE("every lib/scenes file is built in, with its text", "[unit][scene]") {
  // A file that lib/scenes/index does not name would be left out silently.
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SPHTUBE_SOURCE_DIR) + "/lib/scenes")) {
    if (entry.path().extension() != ".ini") continue;
    ++files;
    const std::string name = entry.path().stem().string();
    const auto& scenes = builtin_scenes();
    const auto builtin = std::find_if(scenes.begin(), scenes.end(),
                                      [&](const BuiltinScene& b) { return b.name == name; });
    REQUIRE(builtin != scenes.end());
    std::ifstream file(entry.path());
    const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    CHECK(text == builtin->ini);
  }
  CHECK(files == builtin_scenes().size());
}

TEST_CASE("scene errors name the file, the line and the key", "[unit][scene]") {
  const std::string text = "[scene]\ngamma = 1.4\n[left]\nrho = -1\n";
  try {
    Scene::parse(text, "tube.ini");
    FAIL("negative density accepted");
  } catch (const ConfigError& e) {
    CHECK(std::string(e.what()).find("tube.ini:4: left.rho: must be > 0") != std::string::npos);
  }
  CHECK_THROWS_WITH(Scene::parse("[scene]\ngamma = 1.4\nbogus = 3\n", "t.ini"),
                    Catch::Contains("t.ini:3") && Catch::Contains("unknown scene key 'scene.bogus'"));
  CHECK_THROWS_WITH(Scene::parse("[domain]\nx0 = 0.5\nx0 = 0.6\n", "t.ini"), Catch::Contains("t.ini:3"));
  CHECK_THROWS_WITH(Scene::parse("[scene]\ngamma = abc\n", "t.ini"), Catch::Contains("t.ini:2: scene.gamma"));
  CHECK_THROWS_WITH(Scene::parse("[scene\n", "t.ini"), Catch::Contains("t.ini:1"));
  CHECK_THROWS_WITH(Scene::parse("[domain]\nleft = periodic\n", "t.ini"), Catch::Contains("periodic"));
  CHECK_THROWS_AS(Scene::load("no-such-scene-or-file"), ConfigError);
}

TEST_CASE("the INI reader: comments, blanks, headers with spaces, errors with file:line", "[unit][scene]") {
  const auto entries = parse_ini("; a comment\n[ scene ]\n  gamma = 1.5  # why\n\nname=x ; y\n", "t.ini");
  REQUIRE(entries.size() == 2);
  CHECK(entries[0].key == "scene.gamma");
  CHECK(entries[0].value == "1.5");
  CHECK(entries[0].line == 3);
  CHECK(entries[1].key == "scene.name");
  CHECK(entries[1].value == "x ; y");  // `;` opens a comment only at the start of a line
  CHECK(entries[1].line == 5);
  CHECK(Scene::parse("[ scene ]\ngamma = 1.5\n", "t.ini").params().gamma == 1.5);
  CHECK_THROWS_WITH(parse_ini("[scene]\n\ngamma\n", "t.ini"), Catch::Contains("t.ini:3: expected 'key = value'"));
  CHECK_THROWS_WITH(parse_ini("[scene]\n= 3\n", "t.ini"), Catch::Contains("t.ini:2: expected 'key = value'"));
  CHECK_THROWS_WITH(parse_ini("[ ]\n", "t.ini"), Catch::Contains("t.ini:1: empty section header"));
  CHECK_THROWS_WITH(parse_ini("[a]\nk = 1\n[a]\nk = 2\n", "t.ini"),
                    Catch::Contains("t.ini:4: a.k: given twice (first on line 2)"));
}

namespace {

// Every name of Enum's table reads back to a value that writes as that
// name, and the help of `key` (a key holding an Enum) names each choice.
template <class Enum>
void check_enum_table(const std::string& key) {
  const auto& keys = scene_keys();
  const auto row = std::find_if(keys.begin(), keys.end(), [&](const SceneKey& k) { return k.name == key; });
  REQUIRE(row != keys.end());
  for (const auto& entry : enum_names(Enum{})) {
    const auto value = enum_from_name<Enum>(entry.name);
    REQUIRE(value);
    CHECK(enum_name(*value) == entry.name);
    CHECK(std::string(row->help).find(entry.name) != std::string::npos);
  }
  CHECK_FALSE(enum_from_name<Enum>("bogus"));
}

}  // namespace

TEST_CASE("each enum has one name table, read and written alike", "[unit][scene]") {
  check_enum_table<Boundary>("domain.left");
  check_enum_table<Boundary>("domain.right");
  check_enum_table<PerturbKind>("perturb.kind");
  check_enum_table<PerturbRegion>("perturb.region");
  check_enum_table<Placement>("particles.placement");
  check_enum_table<SmoothingRule>("sph.h");
  check_enum_table<ViscosityForm>("viscosity.form");
  check_enum_table<ViscositySwitch>("viscosity.switch");
  check_enum_table<ConductivityForm>("conductivity.form");
  check_enum_table<CourantSpeed>("time.courant_speed");
  CHECK(enum_choices<Boundary>() == "wall, frozen, periodic, open");
  const Scene open = Scene::load("sod", {"domain.left=open", "time.courant_speed=sound"});
  CHECK(open.params().boundary_left == Boundary::kOpen);
  CHECK(open.params().courant_speed == CourantSpeed::kSound);
  CHECK_THROWS_WITH(Scene::load("sod", {"sph.h=bogus"}),
                    Catch::Contains("--set sph.h: sph.h: 'bogus' is not one of adaptive, fixed"));
  // a switch sets the alpha of a viscosity: without one it would change nothing
  CHECK_THROWS_WITH(Scene::load("sound-wave", {"viscosity.switch=morris-monaghan"}),
                    Catch::Contains("viscosity.switch: sets the alpha of a viscosity, and viscosity.form is none"));
}

TEST_CASE("scene: --set overrides win over the scene file", "[unit][scene]") {
  const Scene scene = Scene::parse("[left]\nrho = 2\n", "t.ini", {"left.rho=5", "particles.n=100"});
  CHECK(scene.params().left.rho == 5.0);
  CHECK(scene.params().n == 100);
  CHECK_THROWS_WITH(Scene::parse("", "t.ini", {"left.bogus=1"}), Catch::Contains("unknown scene key"));
}

namespace {

// Largest relative deviation of the summation density from the intended one
// over particles more than `margin` from the jump and the ends.
double density_error(const Snapshot& s, double margin) {
  const auto& p = s.scene.params();
  double worst = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double x = s.particles.x[i];
    if (std::abs(x - p.x0) < margin || x - p.xmin < margin || p.xmax - x < margin) continue;
    if (p.x1 && std::abs(x - *p.x1) < margin) continue;
    const double intended = x < p.x0 ? p.left.rho : (p.x1 && x > *p.x1) ? p.third.rho : p.right.rho;
    worst = std::max(worst, std::abs(s.particles.rho[i] / intended - 1.0));
  }
  return worst;
}

}  // namespace

TEST_CASE("init puts the jump exactly at x0", "[unit][init]") {
  for (const char* placement : {"equal-mass", "equal-spacing"}) {
    const Scene scene = Scene::load("sod", {std::string("particles.placement=") + placement, "particles.n=333"});
    const ParticleState s = place_particles(scene.params());
    std::size_t n_left = 0;
    for (double x : s.x) n_left += x < 0.5;
    // Cell-centred lattices: the last left particle and the first right one
    // sit half a spacing from x0 on their own side.
    const double dx_left = s.x[1] - s.x[0];
    const double dx_right = s.x[s.size() - 1] - s.x[s.size() - 2];
    CHECK(s.x[n_left - 1] + 0.5 * dx_left == Approx(0.5).epsilon(1e-14));
    CHECK(s.x[n_left] - 0.5 * dx_right == Approx(0.5).epsilon(1e-14));
    CHECK(s.x.front() - 0.5 * dx_left == Approx(0.0).margin(1e-15));
    CHECK(s.x.back() + 0.5 * dx_right == Approx(1.0).epsilon(1e-14));
    CHECK(s.size() == 333);
  }
}

TEST_CASE("init makes the summation density the intended density to 1e-5", "[unit][init]") {
  // The reference codes' lattices are 0.18% (NDSPMHD) and 0.015% (SWIFT) off;
  // the mass correction leaves only round-off (seen: below 1e-14).
  for (const char* kernel : {"m4", "m6", "wendland-c4"})
    for (const char* eta : {"auto", "1.0", "1.2348", "1.5"})
      for (const char* placement : {"equal-mass", "equal-spacing"}) {
        const Scene scene = Scene::load("sod", {std::string("sph.kernel=") + kernel, std::string("sph.eta=") + eta,
                                                std::string("particles.placement=") + placement});
        const Snapshot s = make_initial_snapshot(scene);
        // Kernel support at the coarse side: 3 h, h about 1.5 dx, dx = 0.01.
        INFO(kernel << " eta " << eta << " " << placement);
        CHECK(density_error(s, 0.06) < 1e-5);
      }
  const Snapshot w = make_initial_snapshot(Scene::load("worksheet"));
  CHECK(density_error(w, 0.02) < 1e-5);
}

TEST_CASE("a kernel support over half the periodic box is an error, found from every particle's h", "[unit][init]") {
  // 64 particles of a unit periodic box, h = eta dx: support 2 eta / 64,
  // so eta 12 gives 0.375 and eta 20 gives 0.625 (past half the box, where
  // a pair would count twice, particle and image). Two whole blocks of the
  // banded density sums (kDensityBlock = 32) of nearly uniform gas (the
  // scene's wave is 1e-4): where those sums run (x86-64-v3), the largest h
  // comes from their first Newton step, not from solve() (taking the
  // largest h from solve()'s particles alone fails here, and passed every
  // other test).
  const auto load = [](const char* eta) {
    return Scene::load("sound-wave", {"particles.n=64", std::string("sph.eta=") + eta});
  };
  CHECK_NOTHROW(make_initial_snapshot(load("12")));
  CHECK_THROWS_WITH(make_initial_snapshot(load("20")), Catch::Contains("exceeds half the periodic box"));
}

TEST_CASE("a run from converged gas finds a support over half the periodic box", "[unit][init]") {
  // Uniform gas of 64 particles at h = eta dx, its summation density: the
  // M4 sum over a periodic lattice is 1 / dx to round-off when h / dx is a
  // whole number (the Fourier transform of the cubic B-spline vanishes at
  // every harmonic of the lattice). Every first Newton step of the banded
  // sums is then final, and the largest h must still count those blocks
  // (leaving the blocks with every first step final out of it passed every
  // other test, on x86-64-v3 where the banded sums run; the init test above
  // starts from a placement whose first steps are not all final).
  const auto prepared = [](const char* eta) {
    const Scene scene = Scene::load("sound-wave", {"particles.n=64", std::string("sph.eta=") + eta});
    const auto& p = scene.params();
    const IdealGas gas{p.gamma};
    const std::size_t n = 64;
    const double dx = 1.0 / static_cast<double>(n);
    ParticleState s;
    s.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      s.x[i] = (static_cast<double>(i) + 0.5) * dx;
      s.v[i] = 0.0;
      s.m[i] = p.left.rho * dx;
      s.h[i] = p.eta * dx;
      s.rho[i] = p.left.rho;
      s.u[i] = gas.internal_energy(p.left.rho, p.left.p);
      s.p[i] = p.left.p;
      s.cs[i] = gas.sound_speed(p.left.rho, p.left.p);
      s.omega[i] = 1.0;
    }
    auto sim = make_simulation(scene, s, 0.0, 0, ThreadSetting(1, true));
    sim->prepare();
    return sim;
  };
#if defined(__x86_64__)
  if (!__builtin_cpu_supports("x86-64-v3")) WARN("not x86-64-v3: no banded sums, so no block is all final here");
#endif
  // support 2 eta / 64: 0.375 at eta 12, 0.625 at eta 20
  const auto fine = prepared("12");
  const auto& s = fine->state();
  for (std::size_t i = 0; i < s.size(); ++i) CHECK(s.rho[i] == Approx(1.0).epsilon(1e-12));
  CHECK_THROWS_WITH(prepared("20"), Catch::Contains("exceeds half the periodic box"));
}

TEST_CASE("the new scenes' uniform regions have the intended summation density to 1e-5", "[unit][init]") {
  // Margins: 3 kernel supports of the coarser side's h from each jump and
  // end (M4, eta 1.2).
  for (const char* name : {"lax", "toro-1", "toro-2", "toro-3", "toro-4", "toro-5", "stationary-contact", "peak",
                           "noh", "vacuum-generation", "sjogreen", "blast-wave", "leblanc"}) {
    const Snapshot s = make_initial_snapshot(Scene::load(name));
    const auto& p = s.scene.params();
    double h_max = 0.0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double x = s.particles.x[i];
      // the low-density side of leblanc holds only a few particles: skip it
      if (p.right.rho < 1e-2 && x > p.x0) continue;
      h_max = std::max(h_max, s.particles.h[i]);
    }
    INFO(name << ", h_max " << h_max);
    Snapshot left_only = s;
    if (p.right.rho < 1e-2) {
      // keep the dense side only
      auto& q = left_only.particles;
      std::size_t keep = 0;
      while (keep < q.size() && q.x[keep] < p.x0) ++keep;
      for (auto* f : {&q.x, &q.v, &q.m, &q.h, &q.rho, &q.u, &q.p, &q.cs, &q.omega}) f->resize(keep);
    }
    CHECK(density_error(left_only, 6.0 * h_max) < 1e-5);
  }
}

TEST_CASE("a vacuum side holds no particles and needs p = 0 with rho = 0", "[unit][init]") {
  const Scene scene = Scene::load("vacuum");
  const ParticleState s = place_particles(scene.params());
  CHECK(s.size() == static_cast<std::size_t>(scene.params().n));
  CHECK(s.x.back() < scene.params().x0);
  CHECK(s.x.back() + 0.5 * (s.x[1] - s.x[0]) == Approx(scene.params().x0).epsilon(1e-14));
  CHECK_THROWS_WITH(Scene::load("sod", {"right.rho=0"}), Catch::Contains("right.rho: must be > 0 (or 0 with p = 0"));
  CHECK_THROWS_WITH(Scene::load("sod", {"right.p=0"}), Catch::Contains("right.p: must be > 0"));
  CHECK_THROWS_WITH(Scene::load("sod", {"right.rho=0", "right.p=0", "left.rho=0", "left.p=0"}),
                    Catch::Contains("both be vacuum"));
  CHECK_THROWS_WITH(Scene::load("blast-wave", {"third.rho=0", "third.p=0"}), Catch::Contains("third.rho: must be > 0"));
}

TEST_CASE("three states: both jumps exactly at x0 and x1", "[unit][init]") {
  const Scene scene = Scene::load("blast-wave", {"particles.n=333"});
  const ParticleState s = place_particles(scene.params());
  std::size_t first_middle = 0, first_third = 0;
  while (s.x[first_middle] < 0.1) ++first_middle;
  while (s.x[first_third] < 0.9) ++first_third;
  const double dx = s.x[first_middle + 1] - s.x[first_middle];
  CHECK(s.x[first_middle] - 0.5 * dx == Approx(0.1).epsilon(1e-13));
  CHECK(s.x[first_third] - 0.5 * (s.x[first_third + 1] - s.x[first_third]) == Approx(0.9).epsilon(1e-13));
  CHECK(s.p[0] == 1000.0);
  CHECK(s.p[first_middle] == Approx(0.01));
  CHECK(s.p.back() == 100.0);
  CHECK_THROWS_WITH(Scene::load("blast-wave", {"domain.x1=0.05"}), Catch::Contains("x0 < x1 < xmax"));
}

TEST_CASE("a perturbed region: equal mass follows the profile, the jump stays at x0", "[unit][init]") {
  const Scene scene = Scene::load("shu-osher");
  const auto& p = scene.params();
  const Snapshot snap = make_initial_snapshot(scene);
  const ParticleState& s = snap.particles;
  std::size_t first_right = 0;
  while (s.x[first_right] < p.x0) ++first_right;
  // Cell-centred in mass: the first right particle sits half its mass
  // (in mass coordinate) right of x0.
  const double m = s.m[first_right];
  const double half_mass = p.right.rho * ((s.x[first_right] - p.x0) -
                                          0.2 / 5.0 * (std::cos(5.0 * s.x[first_right]) - std::cos(5.0 * p.x0)));
  CHECK(half_mass == Approx(0.5 * m * lattice_density_factor("m4", p.eta, true)).epsilon(1e-9));
  // Away from the jump and the wall the summation density follows
  // 1 + 0.2 sin(5 x) to the kernel's O((k h)^2) smoothing: measured 9.2e-4
  // relative at n = 2400 (k h = 0.12); a wrong inversion (uniform spacing)
  // is off by 20%.
  double worst = 0.0;
  for (std::size_t i = first_right; i < s.size(); ++i) {
    if (s.x[i] < p.x0 + 0.5 || s.x[i] > p.xmax - 0.5) continue;
    const double intended = 1.0 + 0.2 * std::sin(5.0 * s.x[i]);
    worst = std::max(worst, std::abs(s.rho[i] / intended - 1.0));
  }
  INFO("worst relative deviation " << worst);
  CHECK(worst < 1e-3);
  CHECK_THROWS_WITH(Scene::load("sound-wave", {"right.rho=2"}), Catch::Contains("equal left and right"));
  CHECK_THROWS_WITH(Scene::load("sound-wave", {"perturb.amplitude=0.7"}), Catch::Contains("|A| < 1"));
}

TEST_CASE("domain = auto: as long as the exact waves reach, only for Riemann problems with wall or open ends",
          "[unit][scene]") {
  // Sod at t = 0.2: rarefaction head -cs_L = -sqrt(1.4), shock 1.752155732
  // (Toro 2009 ch. 4, test 1).
  const Scene scene = Scene::load("sod", {"domain.xmin=auto", "domain.xmax=auto", "compare.window=auto"});
  const auto& p = scene.params();
  const double margin_left = 0.5 - std::sqrt(1.4) * 0.2 - p.xmin;
  const double margin_right = p.xmax - (0.5 + 1.752155732 * 0.2);
  // 2 x 1.5 kernel supports (2h each) of each side's h = eta m / rho:
  // margin_left / margin_right = rho_right / rho_left = 0.125.
  CHECK(margin_left > 0.0);
  CHECK(margin_left / margin_right == Approx(0.125).epsilon(1e-3));
  // n m = rho_L L_L + rho_R L_R and margin = 6 eta m / rho (M4: support 2).
  const double m = (1.0 * (0.5 - p.xmin) + 0.125 * (p.xmax - 0.5)) / 450.0;
  CHECK(margin_left == Approx(6.0 * p.eta * m / 1.0).epsilon(2e-3));
  CHECK_THROWS_WITH(Scene::load("blast-wave", {"domain.xmin=auto"}), Catch::Contains("exact solution"));
  CHECK_THROWS_WITH(Scene::load("worksheet", {"domain.xmin=auto"}), Catch::Contains("wall or open"));
  CHECK_THROWS_WITH(Scene::load("sound-wave", {"domain.xmin=auto"}), Catch::Contains("exact solution"));
}

TEST_CASE("a smoothed jump follows its profile and keeps the intended density away from it", "[unit][init]") {
  for (const char* placement : {"equal-mass", "equal-spacing"}) {
    INFO(placement);
    const Scene scene =
        Scene::load("sod", {std::string("particles.placement=") + placement, "particles.jump_width=2"});
    const SceneParams& p = scene.params();
    const Snapshot s = make_initial_snapshot(scene);
    // The placement's own values (the snapshot's hold the summation density
    // and the pressure from it).
    const ParticleState a = place_particles(p);
    // Width 2 mean spacings: equal mass 2 (1 + 8) / 2 / 800 = 0.01125, equal
    // spacing 2 / 450. Ten widths from x0 the profile is flat to e^-10.
    const double width = placement == std::string("equal-mass") ? 0.01125 : 2.0 / 450.0;
    CHECK(density_error(s, 10.0 * width + 0.06) < 1e-5);
    for (std::size_t i = 0; i < a.size(); ++i) {
      // A(x) = A_R + (A_L - A_R) / (1 + exp((x - x0) / width)), the
      // intended density and pressure of each particle.
      const double f = 1.0 / (1.0 + std::exp((a.x[i] - p.x0) / width));
      const double rho = p.right.rho + (p.left.rho - p.right.rho) * f;
      CHECK(a.rho[i] == Approx(rho).epsilon(1e-12));
      CHECK(a.p[i] == Approx(p.right.p + (p.left.p - p.right.p) * f).epsilon(1e-12));
      CHECK(a.u[i] == Approx(a.p[i] / (0.4 * rho)).epsilon(1e-12));
      if (i > 0) CHECK(a.rho[i] <= a.rho[i - 1]);  // monotone across the jump
    }
    // The profile is symmetric about x0 in F: equal mass puts M(x0) to the
    // left, rho_L (x0 - xmin) - (rho_L - rho_R) width ln 2.
    if (placement == std::string("equal-mass")) {
      double mass_left = 0.0, mass = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        mass += a.m[i];
        if (a.x[i] < p.x0) mass_left += a.m[i];
      }
      const double m_left = p.left.rho * 0.5 - (p.left.rho - p.right.rho) * width * std::log(2.0);
      const double m_all = m_left + p.right.rho * 0.5 + (p.left.rho - p.right.rho) * width * std::log(2.0);
      CHECK(std::abs(mass_left / mass - m_left / m_all) < 1.0 / static_cast<double>(a.size()));
    }
  }
  CHECK_THROWS_AS(Scene::load("vacuum", {"particles.jump_width=1"}), ConfigError);
  CHECK_THROWS_AS(Scene::load("sod", {"particles.jump_width=-1"}), ConfigError);
}

TEST_CASE("init warns of a state with fewer particles than one kernel support", "[unit][init]") {
  // A contact of density ratio 1e3 at n = 450: equal masses give the light
  // side one particle (its share of the mass, 450 / 1001); equal spacing 225.
  const Scene contact = Scene::load("stationary-contact", {"right.rho=0.001", "particles.n=450"});
  const auto warnings = placement_warnings(contact.params());
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0].find("the right state (rho 0.001) gets 1 particle,") == 0);
  CHECK(warnings[0].find("fewer than the 5 ") != std::string::npos);  // 2 x 2 h x 1.2 = 4.8 spacings
  CHECK(warnings[0].find("particles.placement = equal-spacing") != std::string::npos);
  const auto spaced = Scene::load("stationary-contact", {"right.rho=0.001", "particles.n=450",
                                                         "particles.placement=equal-spacing"});
  CHECK(placement_warnings(spaced.params()).empty());
  CHECK(place_particles(spaced.params()).size() == 450);
  // The threshold is one support: Sod's right state (1/9 of the mass) gets
  // 5 of 45 particles and 4 of 36.
  CHECK(placement_warnings(Scene::load("sod", {"particles.n=45"}).params()).empty());
  const auto few = placement_warnings(Scene::load("sod", {"particles.n=36"}).params());
  REQUIRE(few.size() == 1);
  CHECK(few[0].find("the right state (rho 0.125) gets 4 particles,") == 0);
  // Vacuum holds no particles by design and is no warning; every built-in
  // scene at its own n resolves every state but LeBlanc's, whose light side
  // (rho 1e-3 of 1, a third of the length) gets 2 of 1200 equal masses.
  // Equal spacing resolves it (measured at n = 1200: L1(rho) 7.84e-4 over
  // a window that then reaches the shock, against 6.46e-4 over one that
  // stops short of it, and 5.5 times the steps); issue 9's choice of each
  // scene's scheme is to settle it.
  for (const auto& builtin : builtin_scenes()) {
    INFO(builtin.name);
    const auto scene_warnings = placement_warnings(Scene::load(builtin.name).params());
    if (std::string(builtin.name) == "leblanc") {
      REQUIRE(scene_warnings.size() == 1);
      CHECK(scene_warnings[0].find("the right state (rho 0.001) gets 2 particles,") == 0);
    } else {
      CHECK(scene_warnings.empty());
    }
  }
}

TEST_CASE("gsph refuses an artificial viscosity or conductivity and names the keys", "[unit][scene][gsph]") {
  // The Riemann solver is gsph's dissipation; sod's default viscosity is monaghan97.
  CHECK_THROWS_AS(Scene::load("sod", {"sph.force=gsph"}), ConfigError);
  CHECK_THROWS_WITH(Scene::load("sod", {"sph.force=gsph"}),
                    Catch::Contains("sph.force") && Catch::Contains("viscosity.form must be none"));
  CHECK_THROWS_WITH(Scene::load("sod", {"sph.force=gsph", "viscosity.form=none", "conductivity.form=price08"}),
                    Catch::Contains("sph.force") && Catch::Contains("conductivity.form must be none"));
  CHECK_NOTHROW(Scene::load("sod", {"sph.force=gsph", "viscosity.form=none"}));
  const SceneParams p = Scene::load("sod-gsph").params();
  CHECK(p.sph_force == ForceForm::kGsph);
  CHECK(p.riemann == RiemannSolverKind::kExact);
  CHECK(p.reconstruction == Reconstruction::kSecond);
  CHECK(Scene::load("sod").params().sph_force == ForceForm::kStandard);
  CHECK_THROWS_WITH(Scene::load("sod-gsph", {"sph.riemann=roe"}), Catch::Contains("exact, hllc"));
}

TEST_CASE("viscosity.reconstruction needs the monaghan97 viscosity and names the keys", "[unit][scene][reconstruction]") {
  CHECK(Scene::load("sod").params().dissipation_reconstruction == DissipationReconstruction::kNone);
  const SceneParams p = Scene::load("sod", {"viscosity.reconstruction=linear"}).params();
  CHECK(p.dissipation_reconstruction == DissipationReconstruction::kLinear);
  CHECK_THROWS_WITH(Scene::load("sod", {"viscosity.reconstruction=linear", "viscosity.form=worksheet"}),
                    Catch::Contains("viscosity.reconstruction") && Catch::Contains("worksheet"));
  CHECK_THROWS_WITH(Scene::load("sod-gsph", {"viscosity.reconstruction=linear"}),
                    Catch::Contains("viscosity.reconstruction") && Catch::Contains("none"));
  CHECK_THROWS_WITH(Scene::load("sod", {"viscosity.reconstruction=quadratic"}), Catch::Contains("none, linear"));
}
