// The real binary through real pipes: pipelines, usage and bad input.
#include <catch2/catch.hpp>
#include <algorithm>
#include <regex>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "shell.hpp"
#include "sphtube/text.hpp"

using sphtube::test::contains;
using sphtube::test::count_lines;
using sphtube::test::Scratch;

namespace {

// The value of field,L1 from `compare --format csv` output.
double csv_l1(const std::string& csv, const std::string& field) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line))
    if (const auto fields = sphtube::split(line, ','); fields.size() > 1 && fields[0] == field)
      return sphtube::parse_double(fields[1]).value_or(-1.0);
  return -1.0;
}


}  // namespace

TEST_CASE("init | run | compare works with no arguments", "[cli]") {
  Scratch s;
  const auto r = s.sh("SPHTUBE init --scene sod | SPHTUBE run | SPHTUBE compare --format csv");
  REQUIRE(r.status == 0);
  // The columns of old first, where readers by position find them.
  CHECK(r.out.rfind("field,L1,L2,Linf,L1_spatial,contact,plateau,head,collision,wall\n", 0) == 0);
  // Same number as the library regression test (2.942e-3 at n = 450).
  CHECK(csv_l1(r.out, "rho") == Approx(2.942e-3).epsilon(0.01));
  CHECK(r.err.find("energy drift") != std::string::npos);  // the run's log line
  const auto table = s.sh("SPHTUBE init | SPHTUBE -q run | SPHTUBE compare");
  REQUIRE(table.status == 0);
  CHECK(table.out.find("particles 450") != std::string::npos);
  CHECK(table.out.find("ns per particle-step") != std::string::npos);
  CHECK(table.err.empty());  // -q: nothing on stderr
}

TEST_CASE("compare --format run carries the spatial means and contact metrics of --format csv", "[cli]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE -q init -n 200 | SPHTUBE -q run -o run.csv").status == 0);
  const auto csv = s.sh("SPHTUBE compare run.csv --format csv");
  const auto run = s.sh("SPHTUBE compare run.csv --format run");
  REQUIRE(csv.status == 0);
  REQUIRE(run.status == 0);
  // field -> its row of the csv table
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(csv.out);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    auto fields = sphtube::split(line, ',');
    rows[std::string(fields.at(0))] = std::vector<std::string>(fields.begin(), fields.end());
  }
  const auto lines = sphtube::split(run.out, '\n');
  REQUIRE(lines.size() >= 2);
  const auto header = sphtube::split(lines[0], ',');
  const auto row = sphtube::split(lines[1], ',');
  REQUIRE(header.size() == row.size());
  // run's column -> (csv row, csv column): field,L1,L2,Linf,L1_spatial,contact,plateau,head,collision,wall
  const std::map<std::string, std::pair<std::string, std::size_t>> where = {
      {"L1_rho", {"rho", 1}},         {"L1_spatial_rho", {"rho", 4}}, {"L1_spatial_v", {"v", 4}},
      {"L1_spatial_p", {"p", 4}},     {"L1_spatial_u", {"u", 4}},     {"contact_p", {"p", 5}},
      {"contact_u", {"u", 5}},        {"plateau_v", {"v", 6}},        {"head_rho", {"rho", 7}},
      {"head_v", {"v", 7}},           {"collision_rho", {"rho", 8}},  {"wall_rho", {"rho", 9}}};
  std::size_t found = 0;
  for (std::size_t k = 0; k < header.size(); ++k)
    if (const auto it = where.find(std::string(header[k])); it != where.end()) {
      ++found;
      INFO(header[k]);
      const auto& [field, column] = it->second;
      CHECK(row[k] == std::string_view(rows.at(field).at(column)));
    }
  CHECK(found == where.size());
  // Sod has a contact and a rarefaction head, no collision and no wall shock.
  const auto cell = [&](std::string_view name) {
    return row[static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin())];
  };
  CHECK_FALSE(cell("contact_p").empty());
  CHECK_FALSE(cell("head_rho").empty());
  CHECK(cell("collision_rho").empty());
  CHECK(cell("wall_rho").empty());
}

TEST_CASE("global options, help and usage errors", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE --version");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("sphtube " SPHTUBE_VERSION "\n", 0) == 0);
  for (const char* cmd : {"init", "run", "riemann", "compare"}) {
    r = s.sh(std::string("SPHTUBE ") + cmd + " --help");
    CHECK(r.status == 0);
    CHECK(r.out.rfind("Usage: sphtube " + std::string(cmd), 0) == 0);
    CHECK(r.err.empty());
    r = s.sh(std::string("SPHTUBE ") + cmd + " --bogus");
    CHECK(r.status == 2);
    CHECK(r.err == "sphtube " + std::string(cmd) + ": unrecognised option '--bogus'\nTry 'sphtube " + cmd +
                       " --help'.\n");
  }
  // No prefix guessing: --out is not --output.
  r = s.sh("SPHTUBE init --out x.csv");
  CHECK(r.status == 2);
  CHECK_FALSE(s.exists("x.csv"));
  r = s.sh("SPHTUBE frobnicate");
  CHECK(r.status == 2);
  r = s.sh("SPHTUBE --help");
  CHECK(r.status == 0);
  CHECK(r.out.find("compare") != std::string::npos);
  // init --help documents every scene key.
  r = s.sh("SPHTUBE init --help");
  for (const char* key : {"scene.gamma", "domain.left", "sph.eta", "viscosity.beta", "time.courant", "compare.window"})
    CHECK(r.out.find(key) != std::string::npos);
}

TEST_CASE("help shows the manual page beside the binary, or --help text without man", "[cli]") {
  Scratch s;
  // The build tree mirrors the install layout (man/CMakeLists.txt), so the
  // uninstalled binary finds its own page; man writes plain text to a pipe.
  auto r = s.sh("command -v man >/dev/null || exit 77; SPHTUBE help run");
  if (r.status != 77) {
    CHECK(r.status == 0);
    CHECK(r.out.find("sphtube-run - evolve a snapshot") != std::string::npos);
    CHECK(r.out.find("EXIT STATUS") != std::string::npos);
    r = s.sh("SPHTUBE help scene");
    CHECK(r.status == 0);
    CHECK(r.out.find("viscosity.beta") != std::string::npos);
  }
  // With no man on PATH: the command's own --help, exit 0.
  r = s.sh("PATH=/nonexistent SPHTUBE help run");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("Usage: sphtube run", 0) == 0);
  r = s.sh("PATH=/nonexistent SPHTUBE help scene");
  CHECK(r.status == 0);
  CHECK(r.out.find("Scene keys") != std::string::npos);
  r = s.sh("SPHTUBE help frobnicate");
  CHECK(r.status == 2);
  CHECK(r.err.find("'frobnicate' is not a sphtube command") != std::string::npos);
}

TEST_CASE("riemann writes the sampled solution and the star state", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE riemann --left 1,0,1 --right 0.125,0,0.1 --gamma 1.4 --x0 0.5 --time 0.2 "
                "--xmin 0 --xmax 1 --points 11");
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("x,rho,v,p,u\n0,1,0,1,2.5", 0) == 0);
  CHECK(count_lines(r.out) == 12);
  CHECK(r.out.find("\n1,0.125,0,0.1,") != std::string::npos);  // last point: x = 1, undisturbed
  r = s.sh("SPHTUBE riemann --scene sod --star");
  REQUIRE(r.status == 0);
  const auto row = r.out.substr(r.out.find('\n') + 1);
  // Toro (2009) table 4.2, test 1 (Sod states): p* = 0.30313, u* = 0.92745
  CHECK(sphtube::parse_double(sphtube::split(row, ',')[0]).value() == Approx(0.30313).epsilon(2e-5));
  CHECK(r.out.rfind("p_star,v_star,rho_star_left,rho_star_right,", 0) == 0);
  // A state the solver rejects is a bad option value: a usage error.
  r = s.sh("SPHTUBE riemann --left 1,0,-1");
  CHECK(r.status == 2);
  CHECK(r.err.find("sphtube riemann: riemann: left pressure must be >= 0") == 0);
  r = s.sh("SPHTUBE riemann --left 1,0");
  CHECK(r.status == 2);
}

TEST_CASE("scenes: --list, --print-scene, --set, errors with file and line", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE init --list");
  CHECK(r.status == 0);
  CHECK(r.out.find("sod") != std::string::npos);
  CHECK(r.out.find("worksheet") != std::string::npos);
  // A printed scene read back gives the same snapshot as the built-in.
  r = s.sh("SPHTUBE init --print-scene worksheet > w.ini && SPHTUBE init --scene w.ini --no-history > a.csv && "
           "SPHTUBE init --scene worksheet --no-history > b.csv && cmp a.csv b.csv");
  CHECK(r.status == 0);
  // --set wins over the file.
  r = s.sh("SPHTUBE init --scene w.ini --set left.rho=5 | grep '^# left.rho'");
  CHECK(r.out == "# left.rho = 5\n");
  s.write("bad.ini", "[scene]\ngamma = 1.4\n\n[left]\nrho = zero\n");
  r = s.sh("SPHTUBE init --scene bad.ini -o out.csv");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube init: error: bad.ini:5: left.rho: 'zero' is not a number\n");
  CHECK_FALSE(s.exists("out.csv"));
}

TEST_CASE("run: output times, several snapshots, history", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE init -n 100 | SPHTUBE -q run --every 0.05 > all.csv && grep -c '^# time = ' all.csv && "
                "grep '^# time = ' all.csv && SPHTUBE compare all.csv --format csv");
  // Output times are the decimal multiples of DT (0.15, not 3 * 0.05).
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("4\n# time = 0.05\n# time = 0.1\n# time = 0.15\n# time = 0.2\n", 0) == 0);
  r = s.sh("grep -c '^# history = ' all.csv");
  CHECK(r.out == "8\n");  // init's and run's, in each of the 4 snapshots
  r = s.sh("SPHTUBE init -n 100 --no-history | SPHTUBE -q run --no-history | grep -c '^# history'");
  CHECK(r.out == "0\n");
  r = s.sh("SPHTUBE init -n 100 | SPHTUBE -q run -o final.csv && SPHTUBE compare final.csv --against final.csv "
           "--format csv");
  REQUIRE(r.status == 0);
  CHECK(csv_l1(r.out, "rho") == 0.0);
  CHECK(csv_l1(r.out, "u") == 0.0);
}

TEST_CASE("run --t-end stops early and leaves the scene's end time for a second run", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE init -n 100 | SPHTUBE -q run --t-end 0.1 > half.csv && grep -E '^# (time|scene.t_end) = ' "
                "half.csv && SPHTUBE -q run half.csv > full.csv && grep -E '^# (time|scene.t_end) = ' full.csv");
  REQUIRE(r.status == 0);
  CHECK(r.out == "# scene.t_end = 0.2\n# time = 0.1\n# scene.t_end = 0.2\n# time = 0.2\n");
  // Not the same steps as one run to 0.2, which does not land on 0.1 (the
  // run that does is the same to the last bit: test_restart.cpp): measured
  // L1(rho) 5.9e-6 at n = 100; viscosity.alpha 0.9 instead of 1 moves it by
  // 3.8e-4.
  r = s.sh("SPHTUBE init -n 100 | SPHTUBE -q run > one.csv && SPHTUBE compare full.csv --against one.csv --format csv");
  REQUIRE(r.status == 0);
  CHECK(csv_l1(r.out, "rho") < 1e-4);
}

TEST_CASE("compare --max-l1 gates scripts", "[cli]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 100 | SPHTUBE -q run > f.csv").status == 0);
  CHECK(s.sh("SPHTUBE compare f.csv --max-l1 rho=1,v=1").status == 0);
  const auto r = s.sh("SPHTUBE compare f.csv --max-l1 rho=1e-9");
  CHECK(r.status == 1);
  CHECK(r.err.find("L1(rho)") != std::string::npos);
  CHECK(s.sh("SPHTUBE compare f.csv --max-l1 density=1").status == 2);
  CHECK(s.sh("SPHTUBE compare f.csv --window 0.5:0.2").status == 2);
  // A window beyond the tube holds no particle: the scene's error, its
  // edges as given.
  const auto empty = s.sh("SPHTUBE compare f.csv --window 5:6");
  CHECK(empty.status == 1);
  CHECK(empty.err == "sphtube compare: error: no particle lies in the window 5:6\n");
}

TEST_CASE("an unphysical run stops with step, time and particle and keeps the last good snapshot", "[cli]") {
  Scratch s;
  // Ten times the stable Courant factor: the state blows up within a few
  // steps (measured: step 4, the smoothing length stops converging).
  const auto r = s.sh("SPHTUBE init -n 200 --set time.courant=3 --set time.force=0 | SPHTUBE run -o out.csv");
  CHECK(r.status == 1);
  CHECK(std::regex_search(r.err, std::regex("^sphtube run: error: step [0-9]+, t = [0-9.e-]+, particle [0-9]+ at "
                                            "x = [-0-9.e]+: [a-z]")));
  CHECK(count_lines(r.err) == 1);
  REQUIRE(s.exists("out.csv"));
  const std::string out = Scratch::read(s.path("out.csv"));
  CHECK(out.find("# status = failed\n") != std::string::npos);
  // The kept snapshot is whole: it reads back.
  CHECK(s.sh("SPHTUBE compare out.csv --format csv").status == 0);
}

namespace {

// A small valid snapshot, then the text with one edit applied.
std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  std::string out = text;
  const auto at = out.find(from);
  REQUIRE(at != std::string::npos);
  out.replace(at, from.size(), to);
  return out;
}

}  // namespace

TEST_CASE("the snapshot reader rejects bad input with file, line and column", "[cli]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 20 --no-history > good.csv").status == 0);
  const std::string good = Scratch::read(s.path("good.csv"));
  // The first data row follows the header; find its line number.
  const std::size_t header_line = count_lines(good.substr(0, good.find("x,v,m,h,rho,u,p,cs\n"))) + 1;
  const std::string row = std::to_string(header_line + 1);
  const std::size_t row_start = good.find("x,v,m,h,rho,u,p,cs\n") + 19;
  const std::string first_row = good.substr(row_start, good.find('\n', row_start) - row_start);
  const auto field = [&](int k) {  // the k-th field (0-based) of the first row
    return std::string(sphtube::split(first_row, ',').at(static_cast<std::size_t>(k)));
  };
  struct Case {
    const char* name;
    std::string text;
    std::string message;  // expected after "bad.csv:"
  };
  const std::vector<Case> cases = {
      {"missing column", edited(good, "x,v,m,h,rho,u,p,cs\n", "x,v,m,h,rho,u,p\n"),
       std::to_string(header_line) + ": header lacks the column 'cs'"},
      {"non-number", edited(good, first_row, edited(first_row, field(0) + ",", "abc,")),
       row + ":1: 'abc' is not a number"},
      {"NaN", edited(good, first_row, edited(first_row, "," + field(1) + ",", ",nan,")), row + ":2: 'nan' is not finite"},
      {"Inf", edited(good, first_row, edited(first_row, "," + field(1) + ",", ",inf,")), row + ":2: 'inf' is not finite"},
      {"non-positive mass", edited(good, first_row, edited(first_row, "," + field(2) + ",", ",0,")),
       row + ":3: m must be > 0"},
      {"negative density", edited(good, first_row, edited(first_row, "," + field(4) + ",", ",-1,")),
       row + ":5: rho must be > 0"},
      {"non-positive h", edited(good, first_row, edited(first_row, "," + field(3) + ",", ",0,")),
       row + ":4: h must be > 0"},
      {"unknown version", edited(good, "# sphtube-snapshot 1\n", "# sphtube-snapshot 7\n"),
       "1: unknown snapshot format version '7'"},
      {"truncated", good.substr(0, good.size() - 40), "truncated stream"},
      {"truncated rows", good.substr(0, good.rfind('\n', good.size() - 2) + 1), "truncated stream: 19 of 20"},
      {"extra row", good + first_row + "\n", "more rows than the 20 particles"},
      {"not a snapshot", "x,rho\n1,2\n", "1: not a sphtube snapshot"},
      {"bad scene value", edited(good, "# left.rho = 1\n", "# left.rho = -1\n"), "left.rho: must be > 0"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    s.write("bad.csv", c.text);
    const auto r = s.sh("SPHTUBE run bad.csv -o out.csv");
    CHECK(r.status == 1);
    CHECK(r.err.rfind("sphtube run: error: bad.csv:", 0) == 0);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(count_lines(r.err) == 1);
    CHECK_FALSE(s.exists("out.csv"));
    // Through a pipe too, named <stdin>.
    const auto p = s.sh("cat bad.csv | SPHTUBE compare");
    CHECK(p.status == 1);
    CHECK(p.err.rfind("sphtube compare: error: <stdin>:", 0) == 0);
  }
  // No temporary file is left behind either.
  CHECK(s.sh("ls | grep -c tmp").out == "0\n");
}

namespace {

// The cell of compare --format csv in the row of field and the column named column.
std::string csv_cell(const std::string& csv, const std::string& field, const std::string& column) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto names = sphtube::split(line, ',');
  const auto at = std::find(names.begin(), names.end(), column);
  if (at == names.end()) return "no column";
  while (std::getline(in, line))
    if (const auto fields = sphtube::split(line, ','); fields.size() == names.size() && fields[0] == field)
      return std::string(fields[static_cast<std::size_t>(at - names.begin())]);
  return "no row";
}

double csv_number(const std::string& csv, const std::string& field, const std::string& column) {
  return sphtube::parse_double(csv_cell(csv, field, column)).value_or(NAN);
}

}  // namespace

TEST_CASE("compare reports both means and the contact metrics in the table and in CSV", "[cli][contact]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 450 | SPHTUBE -q run -o sod.csv").status == 0);
  const auto csv = s.sh("SPHTUBE compare sod.csv --format csv");
  REQUIRE(csv.status == 0);
  // The default Sod run (docs/ACCURACY.md's scene row; the blip, spike and
  // overshoot as measured on this scheme: 0.1013, 0.0706, 0.0209).
  CHECK(csv_number(csv.out, "rho", "L1") == Approx(2.942e-3).epsilon(0.01));
  CHECK(csv_number(csv.out, "rho", "L1_spatial") == Approx(3.695e-3).epsilon(0.01));
  CHECK(csv_number(csv.out, "p", "contact") == Approx(0.1013).epsilon(0.02));
  CHECK(csv_number(csv.out, "u", "contact") == Approx(0.0706).epsilon(0.02));
  CHECK(csv_number(csv.out, "rho", "head") == Approx(0.0209).epsilon(0.02));
  CHECK(csv_number(csv.out, "v", "head") < 0.0);  // Sod's v dip
  CHECK(csv_number(csv.out, "v", "plateau") > 0.0);
  // n/a is an empty cell: no collision in Sod, no contact metric of rho.
  CHECK(csv_cell(csv.out, "rho", "collision").empty());
  CHECK(csv_cell(csv.out, "rho", "wall").empty());
  CHECK(csv_cell(csv.out, "rho", "contact").empty());
  const auto table = s.sh("SPHTUBE compare sod.csv");
  REQUIRE(table.status == 0);
  CHECK(contains(table.out, "L1 spatial\n"));
  CHECK(contains(table.out, "L1 is the mean over the particles in the window; L1 spatial the mean over x"));
  CHECK(std::regex_search(table.out, std::regex("pressure blip at the contact x = 0\\.685[0-9]* +max \\|p - p\\*\\| / p\\* +\\+1\\.01")));
  CHECK(contains(table.out, "rho error where streams collide                n/a: no collision: the left wave is not a shock\n"));
  // Against a snapshot the metrics are n/a, and the table says why.
  const auto against = s.sh("SPHTUBE compare sod.csv --against sod.csv");
  CHECK(contains(against.out, "contact metrics: n/a (measured against a snapshot)\n"));
  CHECK(csv_cell(s.sh("SPHTUBE compare sod.csv --against sod.csv --format csv").out, "p", "contact").empty());
  // Noh: two streams collide at x0; the density there is below rho*.
  const auto noh = s.sh("SPHTUBE init --scene noh -n 200 | SPHTUBE -q run | SPHTUBE compare --format csv");
  REQUIRE(noh.status == 0);
  CHECK(csv_number(noh.out, "rho", "collision") < 0.0);
  CHECK(csv_cell(noh.out, "v", "plateau").empty());  // v* = 0
}

TEST_CASE("sweep writes a work-precision table with observed orders", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE -q sweep --n 100:200:x2 --variant fixed --variant mm:viscosity.switch=morris-monaghan");
  REQUIRE(r.status == 0);
  std::istringstream lines(r.out);
  std::string header, line;
  std::getline(lines, header);
  CHECK(header.rfind("variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,L1_v,L1_p,L1_u,", 0) == 0);
  CHECK(header.find(",order_rho,order_v,order_p,order_u,status") != std::string::npos);
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  REQUIRE(rows.size() == 4);
  CHECK(rows[0].rfind("fixed,100,", 0) == 0);
  CHECK(rows[1].rfind("fixed,200,", 0) == 0);
  CHECK(rows[3].rfind("mm,200,", 0) == 0);
  // The field before the status of a second row is an order near 1 (first
  // order, as the regression test measures for L1 rho); the first row has
  // none.
  for (const auto& row : rows) CHECK(row.substr(row.size() - 3) == ",ok");
  const std::string second = rows[1].substr(0, rows[1].size() - 3);
  const auto order_u = sphtube::parse_double(sphtube::split(second, ',').back());
  REQUIRE(order_u);
  CHECK(*order_u > 0.5);
  CHECK(*order_u < 1.5);
  CHECK(rows[0].substr(rows[0].size() - 4) == ",,ok");
  // A run that blows up is a row with its failure, not the end of the sweep
  // (ten times the stable Courant factor, as in the run test above).
  r = s.sh("SPHTUBE -q sweep --n 200 --variant fine --variant wild:time.courant=3,time.force=0");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("\nfine,200,") != std::string::npos);
  // 27 empty cells: 12 norms, 4 spatial means, 7 contact metrics, 4 orders.
  CHECK(std::regex_search(r.out, std::regex("\nwild,200,0,0,0,{28}failed: step [0-9]+; t = ")));
  // plot-data draws the runs that worked and leaves the failed one out.
  s.write("table.csv", r.out);
  const auto data = s.sh("SPHTUBE plot-data table.csv");
  CHECK(data.status == 0);
  CHECK(data.out.find("variant fine") != std::string::npos);
  CHECK(data.out.find("variant wild") == std::string::npos);
  // The table reproduces a single init | run | compare of the same scene.
  const auto single = s.sh("SPHTUBE init -n 200 | SPHTUBE -q run | SPHTUBE compare --format csv");
  const double l1_rho = csv_l1(single.out, "rho");
  CHECK(sphtube::parse_double(sphtube::split(rows[1], ',').at(5)).value() == l1_rho);  // L1_rho
  CHECK(s.sh("SPHTUBE sweep --n 100:50:x2").status == 2);
  CHECK(s.sh("SPHTUBE sweep --n 100:400:x1").status == 2);
  CHECK(s.sh("SPHTUBE sweep --n 100 --variant bad:novalue").status == 2);
  CHECK(s.sh("SPHTUBE sweep --n 100 --variant v:viscosity.bogus=1").status == 1);
  // --repeat keeps the fastest wall time; the norms do not change.
  const auto once = s.sh("SPHTUBE -q sweep --n 100 | cut -d, -f1-3,6-");
  const auto thrice = s.sh("SPHTUBE -q sweep --n 100 --repeat 3 | cut -d, -f1-3,6-");
  REQUIRE(once.status == 0);
  CHECK(thrice.out == once.out);
  CHECK(s.sh("SPHTUBE sweep --n 100 --repeat 0").status == 2);
}

TEST_CASE("SOURCE_DATE_EPOCH and run --no-timing make a pipeline write the same bytes twice", "[cli]") {
  Scratch s;
  // One second apart, so that a clock or a timing in the output would show.
  const std::string pipeline =
      "SOURCE_DATE_EPOCH=1700000000 SPHTUBE init -n 80 | SOURCE_DATE_EPOCH=1700000000 SPHTUBE -q run --no-timing "
      "--every 0.1 ";
  REQUIRE(s.sh("mkdir a b && (cd a && " + pipeline + "> r.csv && " + pipeline + "-o r.nc) && sleep 1.1 && (cd b && " +
               pipeline + "> r.csv && " + pipeline + "-o r.nc)")
              .status == 0);
  const std::string csv = Scratch::read(s.path("a/r.csv"));
  CHECK(contains(csv, "# history = 2023-11-14T22:13:20Z: "));
  CHECK(!contains(csv, "wall_seconds"));
  CHECK(!contains(csv, "ns_per_particle_step"));
  CHECK(csv == Scratch::read(s.path("b/r.csv")));
  CHECK(Scratch::read(s.path("a/r.nc")) == Scratch::read(s.path("b/r.nc")));
  const auto r = s.sh("SOURCE_DATE_EPOCH=soon SPHTUBE init -n 10");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube init: error: SOURCE_DATE_EPOCH: 'soon' is not a whole number of seconds since 1970 (at most "
                 "253402300799)\n");
  CHECK(s.sh("SOURCE_DATE_EPOCH= SPHTUBE init -n 10 | grep -c '^# history = 20'").out == "1\n");
}

TEST_CASE("run --totals writes the conserved totals at the start and after every step", "[cli]") {
  Scratch s;
  const auto r = s.sh("SPHTUBE init -n 100 | SPHTUBE -q run --totals totals.csv -o out.csv && "
                      "sed -n 's/^# steps = //p' out.csv");
  REQUIRE(r.status == 0);
  const long steps = std::stol(r.out);
  std::istringstream in(Scratch::read(s.path("totals.csv")));
  std::string line;
  std::getline(in, line);
  CHECK(line == "time,step,mass,momentum,energy,boundary_impulse");
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) rows.push_back(sphtube::parse_double_list(line).values);
  REQUIRE(static_cast<long>(rows.size()) == steps + 1);  // t = 0, then one a step
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == 0.2);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    INFO("row " << k);
    REQUIRE(rows[k].size() == 6);
    CHECK(rows[k][1] == static_cast<double>(k));
    CHECK(rows[k][2] == rows[0][2]);  // mass, exactly
    // Momentum less the walls' impulse: measured at most 2.2e-16.
    CHECK(std::abs(rows[k][3] - rows[k][5]) < 1e-14);
    // Energy: measured at most 2.1e-5 relative at n = 100.
    CHECK(std::abs(rows[k][4] - rows[0][4]) < 1e-4 * rows[0][4]);
  }
  CHECK(s.sh("SPHTUBE init -n 50 | SPHTUBE run --totals -").status == 2);
}

TEST_CASE("run --probes records the flow at given x: the exact star state at the end of Sod", "[cli]") {
  Scratch s;
  // n = 450: the table (128 kB) outgrows the 64 kB the writer buffers.
  const auto r = s.sh("SPHTUBE init -n 450 | SPHTUBE -q run --probes probes.csv --probe 0.5 --probe 0.8 > /dev/null && "
                      "tail -n 1 probes.csv && SPHTUBE riemann --xmin 0.7 --xmax 0.8 --points 2 | tail -n 1");
  REQUIRE(r.status == 0);
  std::istringstream lines(r.out);
  std::string probe_line, exact_line;
  std::getline(lines, probe_line);
  std::getline(lines, exact_line);
  const auto probe = sphtube::parse_double_list(probe_line).values;   // time,step,x,rho,v,p,u
  const auto exact = sphtube::parse_double_list(exact_line).values;   // x,rho,v,p,u
  REQUIRE(probe.size() == 7);
  REQUIRE(exact.size() == 5);
  CHECK(probe[0] == 0.2);
  CHECK(probe[2] == 0.8);
  // Between the contact and the shock: measured 0.04% (rho), 0.03% (v)
  // and 0.04% (p) from the exact solution at n = 450.
  for (int k = 0; k < 3; ++k) {
    INFO("field " << k);
    CHECK(std::abs(probe[3 + k] - exact[1 + k]) < 0.005 * std::abs(exact[1 + k]));
  }
  // Two probes a row each, at the start and after every step.
  CHECK(count_lines(Scratch::read(s.path("probes.csv"))) % 2 == 1);
  CHECK(s.sh("SPHTUBE init -n 20 | SPHTUBE run --probe 0.5").status == 2);
  CHECK(s.sh("SPHTUBE init -n 20 | SPHTUBE run --probes p.csv --probe 2").status == 2);
}

TEST_CASE("run gives the same bits with 1 2 and 3 threads", "[cli]") {
  Scratch s;
  // 3000 particles: six chunks of the pair pass, so every thread count
  // splits them differently (before the chunks were fixed by n, 7203 of
  // 7257 rows differed between one and two threads at n = 7200).
  for (const std::string scheme : {"", "--set viscosity.switch=cullen-dehnen --set conductivity.form=price08",
                                   "--scene sound-wave"}) {
    INFO(scheme);
    REQUIRE(s.sh("SPHTUBE init -n 3000 --set scene.t_end=0.02 " + scheme + " -o i.csv").status == 0);
    std::string first;
    // Measured (the steps in turns on one thread and on all) and fixed.
    for (const std::string threads : {"1", "2", "3", "2 --fixed-threads", "3 --fixed-threads"}) {
      INFO(threads << " threads");
      const auto r = s.sh("SPHTUBE -q run --threads " + threads + " --no-timing --no-history i.csv");
      REQUIRE(r.status == 0);
      if (threads == "1") first = r.out;
      CHECK(r.out == first);
    }
  }
}
