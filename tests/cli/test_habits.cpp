// What users of samtools, gmx and git expect of a command line (issue 12):
// log flags after the command, -v that shows something, "did you mean",
// usage errors for bad option values, no silent wait on a terminal, tables
// with the digits people read.
#include <catch2/catch.hpp>
#include <initializer_list>
#include <regex>

#include "shell.hpp"

using sphtube::test::Scratch;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The number of significant digits written in a decimal number, "0.0418" -> 3.
std::size_t significant_digits(const std::string& number) {
  const std::string mantissa = number.substr(0, number.find_first_of("eE"));
  const auto first = mantissa.find_first_of("123456789");
  if (first == std::string::npos) return 1;
  std::size_t digits = 0;
  for (std::size_t i = first; i < mantissa.size(); ++i) digits += std::isdigit(static_cast<unsigned char>(mantissa[i])) ? 1 : 0;
  return digits;
}

}  // namespace

TEST_CASE("the log flags are taken after the command as well as before", "[cli]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 50 -o sod.csv").status == 0);
  auto r = s.sh("SPHTUBE run sod.csv -o out.csv");
  REQUIRE(r.status == 0);
  CHECK(has(r.err, "steps to t = "));  // the default log line
  for (const char* quiet : {"SPHTUBE run -q sod.csv -o out.csv", "SPHTUBE run sod.csv --quiet -o out.csv",
                            "SPHTUBE -q run sod.csv -o out.csv"}) {
    r = s.sh(quiet);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
  }
  // -v adds debug lines: what was written, and where compare measured.
  for (const char* verbose : {"SPHTUBE run sod.csv -v -o out.csv", "SPHTUBE -v run sod.csv -o out.csv"}) {
    r = s.sh(verbose);
    CHECK(r.status == 0);
    CHECK(has(r.err, "wrote the snapshot at t = 0.2"));
  }
  CHECK(has(s.sh("SPHTUBE compare out.csv -v").err, "particles in the window"));
  CHECK_FALSE(has(s.sh("SPHTUBE compare out.csv").err, "particles in the window"));
  // --progress after the command draws the bar though stderr is a file.
  r = s.sh("SPHTUBE run sod.csv -o out.csv --progress");
  CHECK(has(r.err, "100%"));
  // After "--" a word is the command's, not a log flag.
  r = s.sh("SPHTUBE init -- -q");
  CHECK(r.status == 2);
}

namespace {

// A command line, the exit status it must give and a part of its stderr.
struct Failure {
  const char* command;
  int status;
  const char* message;
};

void check_failures(const Scratch& s, std::initializer_list<Failure> failures) {
  for (const Failure& f : failures) {
    INFO(f.command);
    const auto r = s.sh(f.command);
    CHECK(r.status == f.status);
    CHECK(has(r.err, f.message));
  }
}

}  // namespace

TEST_CASE("did you mean: a mistyped command, scene or scene key", "[cli]") {
  Scratch s;
  s.write("typo.ini", "[viscosity]\nalpah = 1\n");
  check_failures(s, {
      {"SPHTUBE innit", 2, "'innit' is not a sphtube command; did you mean 'init'?"},
      // Not a built-in, and no file by that name: a runtime error.
      {"SPHTUBE init --scene sodd", 1, "did you mean 'sod'?"},
      {"SPHTUBE init --set viscosity.alpah=1", 2, "did you mean 'viscosity.alpha'?"},
      {"SPHTUBE init --scene typo.ini", 1,
       "typo.ini:2: unknown scene key 'viscosity.alpah'; did you mean 'viscosity.alpha'?"},
  });
  // Nothing near: no guess.
  CHECK_FALSE(has(s.sh("SPHTUBE init --scene quite-unlike-any-scene").err, "did you mean"));
}

TEST_CASE("a bad option value is a usage error (2), a bad scene file a runtime error (1)", "[cli]") {
  Scratch s;
  s.write("bad.ini", "[left]\nrho = -1\n");
  REQUIRE(s.sh("SPHTUBE init -n 50 -o sod.csv").status == 0);
  check_failures(s, {
      {"SPHTUBE init -n -5", 2, "particles.n"},
      {"SPHTUBE init -n -5", 2, "Try 'sphtube init --help'."},
      {"SPHTUBE init --set left.rho=-1", 2, "left.rho"},
      {"SPHTUBE init --set sph.kernel=m9", 2, "unknown kernel 'm9'"},
      {"SPHTUBE init --scene bad.ini", 1, "bad.ini:2: left.rho"},
      // The file is bad by itself, whatever the overrides.
      {"SPHTUBE init --scene bad.ini --set right.rho=2", 1, "bad.ini:2: left.rho"},
      {"SPHTUBE run sod.csv --set sph.kernel=m9", 2, "--set 'sph.kernel=m9'"},
      {"SPHTUBE run sod.csv --set viscosity.bogus=1", 2, "unknown scene key 'viscosity.bogus'"},
  });
}

TEST_CASE("a command reading a snapshot from a terminal says so instead of waiting", "[cli]") {
  Scratch s;
  // script(1) gives the command a terminal on stdin; timeout stops a silent wait.
  // A build without pseudo-terminals (some chroots) cannot show it.
  if (s.sh("timeout 20 script -qec true /dev/null").status != 0) {
    WARN("script(1) cannot open a pseudo-terminal here: not checked");
    return;
  }
  for (const char* cmd : {"compare", "run", "convert"}) {
    const auto r = s.sh(std::string("timeout 20 script -qec 'SPHTUBE ") + cmd + "' /dev/null");
    CHECK(r.status == 2);
    CHECK(has(r.out, "standard input is a terminal"));  // script copies the terminal's output to stdout
  }
  // A pipe is not a terminal.
  CHECK(s.sh("SPHTUBE init -n 50 | SPHTUBE -q run | SPHTUBE compare").status == 0);
}

TEST_CASE("compare's table shows the digits people read; --format csv keeps them all", "[cli]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 100 | SPHTUBE -q run -o out.csv").status == 0);
  const auto r = s.sh("SPHTUBE compare out.csv");
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "against the exact Riemann solution"));
  std::smatch m;
  const std::regex wall("wall ([-0-9.e+]+) s, ([-0-9.e+]+) ns per particle-step");
  REQUIRE(std::regex_search(r.out, m, wall));
  CHECK(significant_digits(m[1]) <= 3);
  CHECK(significant_digits(m[2]) <= 5);  // 4, or the integer part of a larger number
  const std::regex window("window ([-0-9.e+]+):([-0-9.e+]+)");
  REQUIRE(std::regex_search(r.out, m, window));
  CHECK(significant_digits(m[1]) <= 6);
  CHECK(significant_digits(m[2]) <= 6);
  // The snapshot itself keeps the full round-trip form.
  const auto recorded = s.sh("grep -E '^# *wall_seconds' out.csv");
  REQUIRE(std::regex_search(recorded.out, m, std::regex("([0-9.e+-]+)\\s*$")));
  CHECK(significant_digits(m[1]) > 3);
}

TEST_CASE("compare names what it measures against: the linear wave, a stored reference", "[cli]") {
  Scratch s;
  auto r = s.sh("SPHTUBE init --scene sound-wave -n 64 | SPHTUBE -q run --t-end 0.05 | SPHTUBE compare");
  REQUIRE(r.status == 0);
  CHECK(has(r.out, "against the linear sound wave"));
}

TEST_CASE("history is oldest first, in CSV and netCDF alike, as convert(1) says", "[cli][formats]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 50 -o a.csv && SPHTUBE convert a.csv -o a.nc && SPHTUBE convert a.nc -o b.csv")
              .status == 0);
  const std::string text = Scratch::read(s.path("b.csv"));
  const auto init = text.find(": sphtube init -n 50 -o a.csv");
  const auto first = text.find(": sphtube convert a.csv -o a.nc");
  const auto second = text.find(": sphtube convert a.nc -o b.csv");
  REQUIRE(init != std::string::npos);
  REQUIRE(first != std::string::npos);
  REQUIRE(second != std::string::npos);
  CHECK(init < first);
  CHECK(first < second);
}
