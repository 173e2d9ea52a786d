// Exact restart (docs/INTERFACES.md, Restart): a run stopped at T and
// restarted from its snapshot takes, to the last bit, the steps of one run
// with an output at T. Checked through real pipes, for every built-in scene
// and for each option of the scheme.
#include <catch2/catch.hpp>
#include <cmath>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "shell.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/scene.hpp"

using sphtube::test::contains;
using sphtube::test::Scratch;

namespace {

// Small enough that every scene's three runs take a fraction of a second,
// large enough for every scene's frozen ends and both states; a restart's
// identity does not depend on n.
constexpr int kParticles = 120;

// The last snapshot of a CSV stream from its header line on: the particle
// rows, every column (the restart columns too), and nothing that says when
// or how fast it ran.
std::string last_rows(const std::string& stream) {
  const std::size_t header = stream.rfind("\nx,");
  return header == std::string::npos ? "" : stream.substr(header + 1);
}

struct Pieces {
  std::string one, two, three;  // one run; stopped once; stopped twice
};

// One run to the scene's end with an output every quarter, the same run
// stopped at the first quarter and restarted, and stopped at the first and
// second quarters (three processes through pipes).
Pieces run_in_pieces(const Scratch& s, const std::string& init_args, double t_end) {
  const std::string e = sphtube::format_double(t_end / 4.0);
  const std::string e2 = sphtube::format_double(t_end / 2.0);
  const std::string run = "SPHTUBE -q run --every " + e;
  REQUIRE(s.sh("SPHTUBE init " + init_args + " -n " + std::to_string(kParticles) + " -o i.csv").status == 0);
  REQUIRE(s.sh(run + " i.csv -o one.csv").status == 0);
  REQUIRE(s.sh(run + " --t-end " + e + " i.csv | " + run + " - -o two.csv").status == 0);
  REQUIRE(s.sh(run + " --t-end " + e + " i.csv | " + run + " --t-end " + e2 + " - | " + run + " - -o three.csv")
              .status == 0);
  return {last_rows(Scratch::read(s.path("one.csv"))), last_rows(Scratch::read(s.path("two.csv"))),
          last_rows(Scratch::read(s.path("three.csv")))};
}

void check_identical(const Pieces& p) {
  REQUIRE(!p.one.empty());
  CHECK(p.two == p.one);
  CHECK(p.three == p.one);
}

}  // namespace

TEST_CASE("run --t-end T | run is the run with an output at T to the last bit for every built-in scene",
          "[cli][restart]") {
  for (const auto& scene : sphtube::builtin_scenes()) {
    INFO(scene.name);
    Scratch s;
    const std::string name = scene.name;
    check_identical(run_in_pieces(s, "--scene " + name, sphtube::Scene::load(name).params().t_end));
  }
}

TEST_CASE("a restart is exact for every kernel and each scheme option", "[cli][restart]") {
  const std::vector<std::string> variants = {
      "--set sph.kernel=m5",
      "--set sph.kernel=m6",
      "--set sph.kernel=wendland-c2",
      "--set sph.kernel=wendland-c4",
      "--set sph.kernel=wendland-c6",
      "--set sph.h=fixed",
      "--set sph.h=fixed --set viscosity.switch=cullen-dehnen",
      "--set viscosity.form=worksheet --set viscosity.switch=morris-monaghan",
      "--set viscosity.switch=cullen-dehnen --set conductivity.form=price08",
      "--set viscosity.form=none",
      "--set time.courant_speed=sound --set time.force=0",
      "--set domain.left=periodic --set domain.right=periodic",
      "--set domain.left=frozen --set domain.right=open",
  };
  for (const auto& variant : variants) {
    INFO(variant);
    Scratch s;
    check_identical(run_in_pieces(s, variant, 0.2));
  }
}

TEST_CASE("a restart through netCDF files and with two threads is exact", "[cli][restart]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 150 --set viscosity.switch=cullen-dehnen -o i.csv").status == 0);
  REQUIRE(s.sh("SPHTUBE -q run --every 0.1 i.csv -o one.csv").status == 0);
  REQUIRE(s.sh("SPHTUBE -q run --t-end 0.1 i.csv -o half.nc && SPHTUBE -q run half.nc -o two.nc && "
               "SPHTUBE convert two.nc -o two.csv")
              .status == 0);
  const std::string one = last_rows(Scratch::read(s.path("one.csv")));
  REQUIRE(contains(one, "alpha,dv_dt,du_dt,dh_dt,div_v\n"));
  CHECK(last_rows(Scratch::read(s.path("two.csv"))) == one);
  // The same with two threads (which give one thread's bits anyway).
  REQUIRE(s.sh("SPHTUBE -q run --threads 2 --every 0.1 i.csv -o one2.csv && SPHTUBE -q run --threads 2 --t-end 0.1 "
               "i.csv | SPHTUBE -q run --threads 2 - -o two2.csv")
              .status == 0);
  CHECK(last_rows(Scratch::read(s.path("two2.csv"))) == last_rows(Scratch::read(s.path("one2.csv"))));
}

TEST_CASE("run --set of a scheme key recomputes the last pass and of the end time keeps it", "[cli][restart]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 150 -o i.csv && SPHTUBE -q run --every 0.1 i.csv -o one.csv && "
               "SPHTUBE -q run --t-end 0.1 i.csv -o half.csv")
              .status == 0);
  const std::string one = last_rows(Scratch::read(s.path("one.csv")));
  REQUIRE(s.sh("SPHTUBE -q run --set scene.t_end=0.2 half.csv -o kept.csv").status == 0);
  CHECK(last_rows(Scratch::read(s.path("kept.csv"))) == one);
  // The walls' force at the restart is in the snapshot: momentum less the
  // boundary impulse stays at round-off (measured -6.1e-16 at n = 150;
  // 2.4e-3 with boundary_force = 0, the first half kick's impulse lost).
  const auto drift = s.sh("sed -n 's/^# momentum_drift = //p' kept.csv");
  CHECK(std::abs(sphtube::parse_double(drift.out.substr(0, drift.out.find('\n'))).value_or(1.0)) < 1e-13);
  // The value the scene already has: the scheme is the same, but a changed
  // key drops the last pass all the same, and a pass on the snapshot's
  // state (not the predicted one) moves the last bits.
  REQUIRE(s.sh("SPHTUBE -q run --set viscosity.alpha=1 half.csv -o dropped.csv").status == 0);
  const std::string dropped = last_rows(Scratch::read(s.path("dropped.csv")));
  CHECK(!dropped.empty());
  CHECK(dropped != one);
}

TEST_CASE("init writes no restart columns and run writes those of its scheme", "[cli][restart]") {
  Scratch s;
  auto r = s.sh("SPHTUBE init -n 60 | grep -E '^x,|^# (dt_allowed|boundary_force) ='");
  CHECK(r.out == "x,v,m,h,rho,u,p,cs\n");
  r = s.sh("SPHTUBE init -n 60 | SPHTUBE -q run | grep -E '^x,|^# (dt_allowed|boundary_force) ='");
  CHECK(std::regex_search(r.out, std::regex("^# dt_allowed = [0-9.e-]+\n# boundary_force = [-0-9.e]+\n"
                                            "x,v,m,h,rho,u,p,cs,dv_dt,du_dt,dh_dt\n$")));
  r = s.sh("SPHTUBE init -n 60 --set sph.h=fixed | SPHTUBE -q run | grep -E '^x,'");
  CHECK(r.out == "x,v,m,h,rho,u,p,cs,dv_dt,du_dt\n");
}

TEST_CASE("a restart value that is not a number is an error naming file line and key", "[cli][restart]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 60 | SPHTUBE -q run --t-end 0.05 > half.csv").status == 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"dt_allowed = -1", "dt_allowed: '-1' is not a finite number > 0"},
      {"boundary_force = nan", "boundary_force: 'nan' is not a finite number"},
  };
  for (const auto& [entry, message] : cases) {
    INFO(entry);
    const std::string key = entry.substr(0, entry.find(' '));
    const auto r = s.sh("sed 's/^# " + key + " = .*/# " + entry + "/' half.csv | SPHTUBE run - -o out.csv");
    CHECK(r.status == 1);
    CHECK(std::regex_search(r.err, std::regex("^sphtube run: error: <stdin>:[0-9]+: " + message + "\n$")));
    CHECK(!s.exists("out.csv"));
  }
}
