// Outputs that never replace what is not a file, stdout whose errors are
// reported, and runs that stop cleanly on a signal (issue 11). Device nodes
// are made in the scratch directory (never a real /dev entry), so these
// checks need root; without it they are skipped with a warning.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "shell.hpp"
#include "sphtube/text.hpp"

using sphtube::test::contains;
using sphtube::test::count_lines;
using sphtube::test::Scratch;

namespace {


// A character device node `name` in the scratch directory with the numbers
// of a real one (mem(4): 1,3 is null, 1,7 is full); false without root, or
// where the file system refuses device nodes.
bool make_device(const Scratch& s, const std::string& name, unsigned minor) {
  constexpr unsigned kMemMajor = 1;
  if (geteuid() != 0) return false;
  const std::string path = s.path(name).string();
  if (mknod(path.c_str(), S_IFCHR | 0666, makedev(kMemMajor, minor)) != 0) return false;
  const int fd = open(path.c_str(), O_WRONLY);  // a nodev mount refuses it
  if (fd < 0) return false;
  close(fd);
  return true;
}

bool is_char_device(const Scratch& s, const std::string& name) {
  struct stat info {};
  return lstat(s.path(name).c_str(), &info) == 0 && S_ISCHR(info.st_mode);
}

// The shell's bound on the memory of the command after it: 2 GB of address
// space; where sphtube is built with AddressSanitizer, which reserves
// terabytes of address space at start (scripts/sanitize.sh), no single
// allocation over 500 MB instead (a column of 10^8 doubles is 800 MB).
std::string memory_bound() {
#if defined(__SANITIZE_ADDRESS__)
  return "ASAN_OPTIONS=${ASAN_OPTIONS:-}:max_allocation_size_mb=500 ";
#else
  return "ulimit -v 2000000; ";
#endif
}

std::size_t temporaries(const Scratch& s) {
  std::size_t n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(s.dir()))
    if (contains(entry.path().filename().string(), ".tmp.")) ++n;
  return n;
}

}  // namespace

TEST_CASE("output onto a FIFO (-o FIFO) writes into it and leaves the FIFO", "[cli][safe-io]") {
  Scratch s;
  // The reader is bounded: with the FIFO replaced by a file it would wait
  // for a writer forever.
  const auto r = s.sh("mkfifo pipe && { timeout 10 cat pipe > got.csv & } && SPHTUBE init -n 20 -o pipe; rc=$?; wait; "
                      "test -p pipe || echo replaced; exit $rc");
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK(Scratch::read(s.path("got.csv")).rfind("# sphtube-snapshot 1\n", 0) == 0);
  CHECK(temporaries(s) == 0);
}

TEST_CASE("output onto a character device (-o NODE) writes to it and leaves the node", "[cli][safe-io]") {
  Scratch s;
  if (!make_device(s, "null", 3)) {
    WARN("skipped: making a device node needs root and a file system that allows them");
    return;
  }
  // n = 50: fewer leave Sod's light side with less than a kernel support,
  // and init warns of it (init.hpp, placement_warnings).
  for (const std::string command : {"init -n 50 -o null", "init -n 50 | SPHTUBE -q run --t-end 0.01 -o null",
                                    "init -n 50 | SPHTUBE convert -o null"}) {
    INFO(command);
    const auto r = s.sh("SPHTUBE " + command);
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    CHECK(is_char_device(s, "null"));
  }
  // netCDF still refuses it, and leaves it alone.
  const auto r = s.sh("SPHTUBE init -n 20 -o null --format netcdf");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "which is not a regular file"));
  CHECK(is_char_device(s, "null"));
  CHECK(temporaries(s) == 0);
}

TEST_CASE("output through a symbolic link (-o LINK) replaces the file it names, not the link", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 20 -o file.csv && ln -s file.csv link.csv && ln -s new.csv dangling.csv").status == 0);
  REQUIRE(s.sh("SPHTUBE init -n 30 -o link.csv && SPHTUBE init -n 40 -o dangling.csv").status == 0);
  CHECK(std::filesystem::is_symlink(s.path("link.csv")));
  CHECK(std::filesystem::is_symlink(s.path("dangling.csv")));
  CHECK(contains(Scratch::read(s.path("file.csv")), "# particles = 30\n"));
  CHECK(contains(Scratch::read(s.path("new.csv")), "# particles = 40\n"));
  // The replaced file keeps its permissions.
  REQUIRE(s.sh("chmod 600 file.csv && SPHTUBE init -n 20 -o file.csv").status == 0);
  CHECK((std::filesystem::status(s.path("file.csv")).permissions() & std::filesystem::perms::all) ==
        (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
  CHECK(temporaries(s) == 0);
}

TEST_CASE("output to /proc/self/fd/1 or /dev/fd/1 is stdout itself, so >> appends", "[cli][safe-io]") {
  Scratch s;
  const auto r = s.sh("echo kept > log && SPHTUBE init -n 20 -o /proc/self/fd/1 >> log && SPHTUBE init -n 20 -o "
                      "/dev/fd/1 >> log && cat log");
  CHECK(r.status == 0);
  CHECK(r.out.rfind("kept\n# sphtube-snapshot 1\n", 0) == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '#') > 2 * 20);
}

TEST_CASE("every command reports a stdout it could not write, with the cause", "[cli][safe-io]") {
  Scratch s;
  if (!make_device(s, "full", 7)) {
    WARN("skipped: making a device node needs root and a file system that allows them");
    return;
  }
  REQUIRE(s.sh("SPHTUBE init -n 40 --no-history > in.csv").status == 0);
  const std::string kFull = ": error: cannot write <stdout>: No space left on device\n";
  for (const std::string command :
       {"compare in.csv", "compare in.csv --format csv", "plugins", "init --print-scene sod", "init --list",
        "riemann", "plot-data in.csv", "sweep --n 40:80:x2 --variant fixed", "init -n 20", "convert in.csv",
        "run --help"}) {
    INFO(command);
    const auto r = s.sh("SPHTUBE -q " + command + " > full");
    CHECK(r.status == 1);
    const std::string name = command.substr(0, command.find(' '));
    CHECK(r.err.rfind("sphtube " + name + ": error: cannot write <stdout>: No space left on device", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  const auto r = s.sh("SPHTUBE --version > full");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube" + kFull);
}

TEST_CASE("an output file on a full device is an error naming it, and a failed table leaves no output",
          "[cli][safe-io]") {
  Scratch s;
  if (!make_device(s, "full", 7)) {
    WARN("skipped: making a device node needs root and a file system that allows them");
    return;
  }
  REQUIRE(s.sh("SPHTUBE -q init -n 50 --no-history > in.csv").status == 0);
  // The snapshot writers fail in a write; the tables (a few rows, inside
  // stdio's buffer) only when they are flushed and closed at the end.
  for (const std::string command :
       {"init -n 50 -o full", "convert in.csv -o full", "run in.csv --t-end 0.01 -o full",
        "run in.csv --t-end 0.01 -o out.csv --totals full", "run in.csv --t-end 0.01 -o out.csv --probes full --probe 0.5",
        "run in.csv --t-end 0.01 -o out.csv --totals totals.csv --probes full --probe 0.5"}) {
    INFO(command);
    const auto r = s.sh("SPHTUBE -q " + command);
    CHECK(r.status == 1);
    const std::string name = command.substr(0, command.find(' '));
    CHECK(r.err == "sphtube " + name + ": error: cannot write 'full': No space left on device\n");
    CHECK(is_char_device(s, "full"));
    CHECK(!std::filesystem::exists(s.path("out.csv")));
    CHECK(!std::filesystem::exists(s.path("totals.csv")));
  }
  CHECK(temporaries(s) == 0);
}

TEST_CASE("a table that outgrows the file size limit names the file asked for, not its temporary",
          "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE -q init -n 50 --no-history > in.csv").status == 0);
  // ulimit -f 1: no file past 1 kB, and with SIGXFSZ ignored a write past
  // it fails with EFBIG. The snapshot goes to /dev/null; the totals (a row
  // per step, about 100 steps) outgrow the limit when they are flushed.
  const auto r = s.sh("trap '' XFSZ; ulimit -f 1; SPHTUBE -q run in.csv -o /dev/null --totals totals.csv");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube run: error: cannot write 'totals.csv': File too large\n");
  CHECK(!std::filesystem::exists(s.path("totals.csv")));
  CHECK(temporaries(s) == 0);
}

namespace {

// Starts `command` (a shell line, SPHTUBE the binary) with SIGINT, SIGTERM
// and SIGHUP at their defaults: a shell's background job would start with
// SIGINT ignored, which sphtube rightly keeps.
pid_t start(const Scratch& s, const std::string& command) {
  const std::string line = "cd '" + s.dir().string() + "' && exec " + std::string(SPHTUBE_BINARY) + " " + command;
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  pid_t pid = -1;
  const int error = posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char* const*>(argv), environ);
  posix_spawnattr_destroy(&attr);
  return error == 0 ? pid : -1;
}

}  // namespace

TEST_CASE("a signal stops run after a step, with the last state written and no temporary left", "[cli][safe-io]") {
  Scratch s;
  // Long enough not to end before the signal: measured about 4 s to t = 0.2.
  REQUIRE(s.sh("SPHTUBE init -n 4000 > in.csv").status == 0);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << sig);
    std::filesystem::remove(s.path("out.csv"));
    const pid_t pid = start(s, "-q run in.csv -o out.csv 2> err");
    REQUIRE(pid > 0);
    // Signal once the run has its temporary file, and a few steps more.
    constexpr auto kPoll = std::chrono::milliseconds(10), kSteps = std::chrono::milliseconds(100);
    for (int k = 0; k < 1000 && temporaries(s) == 0; ++k) std::this_thread::sleep_for(kPoll);
    std::this_thread::sleep_for(kSteps);
    REQUIRE(kill(pid, sig) == 0);
    int raw = 0;
    REQUIRE(waitpid(pid, &raw, 0) == pid);
    CHECK(WIFEXITED(raw));
    CHECK(WEXITSTATUS(raw) == 128 + sig);
    CHECK(temporaries(s) == 0);
    REQUIRE(s.exists("out.csv"));
    const std::string out = Scratch::read(s.path("out.csv"));
    CHECK(contains(out, "# status = interrupted\n"));
    CHECK_FALSE(contains(out, "# time = 0.2\n"));
    const auto last = s.sh("SPHTUBE compare out.csv --format csv");
    CHECK(last.status == 0);
    const std::string err = Scratch::read(s.path("err"));
    CHECK(contains(err, "stopped by SIG"));
  }
}

TEST_CASE("counts, lengths and thread numbers have bounds named in the error", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 > in.csv").status == 0);
  struct Case {
    std::string command;
    int status;
    std::string message;  // in the one line on stderr
  };
  // timeout: before the bounds, --every 1e-300 built its list of output
  // times forever.
  const std::vector<Case> cases = {
      // a bad option value: exit 2, as for every usage error (sphtube(1))
      {"init -n 1000000000000 -o out.csv", 2, "particles.n: must be at most 100000000, got 1000000000000"},
      {"run in.csv --every 1e-300 -o out.csv", 2, "--every 1e-300 asks for more than 100000 snapshots"},
      {"run in.csv --threads 10000 -o out.csv", 2, "--threads must be at most 256, got 10000"},
      {"sweep --jobs 10000 > out.csv", 2, "--jobs must be at most 256, got 10000"},
      {"riemann --points 100000000 > out.csv", 2, "--points must be at most 10000000, got 100000000"},
      {"plot-data in.csv --points 100000000000 > out.csv", 2, "--points must be at most 10000000"},
  };
  for (const auto& c : cases) {
    INFO(c.command);
    const auto r = s.sh("timeout 20 SPHTUBE " + c.command);
    CHECK(r.status == c.status);
    const std::string name = c.command.substr(0, c.command.find(' '));
    CHECK(r.err.rfind("sphtube " + name + ": ", 0) == 0);
    CHECK(contains(r.err.substr(0, r.err.find('\n')), c.message));
    CHECK((!s.exists("out.csv") || std::filesystem::file_size(s.path("out.csv")) == 0));
    std::filesystem::remove(s.path("out.csv"));
  }
}

TEST_CASE("non-finite option values and init-only keys are usage errors", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 > in.csv").status == 0);
  for (const std::string command :
       {"run in.csv --every nan", "run in.csv --t-end inf", "run in.csv --time nan", "compare in.csv --time nan",
        "riemann --time nan", "riemann --left 1,0,nan", "riemann --gamma inf"}) {
    INFO(command);
    const auto r = s.sh("SPHTUBE " + command + " > out.csv");
    CHECK(r.status == 2);
    CHECK(contains(r.err, "is not a finite number\nTry 'sphtube "));
    CHECK(std::filesystem::file_size(s.path("out.csv")) == 0);
  }
  std::filesystem::remove(s.path("out.csv"));
  for (const std::string key : {"left.p=10", "right.rho=2", "particles.n=100", "domain.x0=0.3", "perturb.kind=none"}) {
    INFO(key);
    const auto r = s.sh("SPHTUBE run in.csv --set " + key + " -o out.csv");
    CHECK(r.status == 2);
    CHECK(contains(r.err, "sets the initial particles, which run does not place; use 'sphtube init --set " + key + "'"));
    CHECK_FALSE(s.exists("out.csv"));
  }
  // A key of the scheme is still the run's to change.
  CHECK(s.sh("SPHTUBE run in.csv --t-end 0.01 --set viscosity.alpha=0.5 -o out.csv").status == 0);
}

TEST_CASE("riemann refuses states whose solution a double cannot hold", "[cli][safe-io]") {
  Scratch s;
  for (const std::string extra : {"", " --star"}) {
    INFO(extra);
    const auto r = s.sh("SPHTUBE riemann --left 1,0,1e308 --right 1,0,1e-308" + extra);
    CHECK(r.status == 1);
    CHECK(r.err.rfind("sphtube riemann: error: the solution is not finite", 0) == 0);
    CHECK(r.out.empty());
  }
}

namespace {

// text with the line `number` (from 1) replaced by `line`.
std::string with_line(const std::string& text, std::size_t number, const std::string& line) {
  std::size_t start = 0;
  for (std::size_t k = 1; k < number; ++k) start = text.find('\n', start) + 1;
  const std::size_t end = text.find('\n', start);
  return text.substr(0, start) + line + text.substr(end);
}

std::string line_of(const std::string& text, std::size_t number) {
  std::size_t start = 0;
  for (std::size_t k = 1; k < number; ++k) start = text.find('\n', start) + 1;
  return text.substr(start, text.find('\n', start) - start);
}

// The row with field `column` (from 0) set to value.
// A snapshot whose metadata declares `count` particles.
std::string edited_count(const std::string& text, const std::string& count = "1") {
  const std::string from = "# particles = ";
  const std::size_t at = text.find(from) + from.size();
  return text.substr(0, at) + count + text.substr(text.find('\n', at));
}

std::string with_field(const std::string& row, std::size_t column, const std::string& value) {
  std::string out;
  std::size_t k = 0;
  for (const auto field : sphtube::split(row, ',')) {
    out += (k ? "," : "") + (k == column ? value : std::string(field));
    ++k;
  }
  return out;
}

}  // namespace

TEST_CASE("every reader refuses negative u and p, rows the scene does not have, and unsorted x", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 --no-history > good.csv").status == 0);
  const std::string good = Scratch::read(s.path("good.csv"));
  const std::size_t header = count_lines(good.substr(0, good.find("x,v,m,h,rho,u,p,cs\n"))) + 1;
  const std::string row = std::to_string(header + 1);
  struct Case {
    const char* name;
    std::string text;
    std::string message;  // after "bad.csv:"
  };
  const std::string swapped = with_line(with_line(good, header + 6, line_of(good, header + 7)), header + 7,
                                        line_of(good, header + 6));
  const std::string one_row = good.substr(0, good.find('\n', good.find("x,v,m,h,rho,u,p,cs\n") + 20) + 1);
  const std::vector<Case> cases = {
      {"negative u", with_line(good, header + 1, with_field(line_of(good, header + 1), 5, "-1")),
       row + ":6: u must be >= 0, got -1"},
      {"negative p", with_line(good, header + 1, with_field(line_of(good, header + 1), 6, "-0.5")),
       row + ":7: p must be >= 0, got -0.5"},
      {"unsorted", swapped, std::to_string(header + 7) + ": particles are not sorted by x"},
      {"one row of 40", edited_count(one_row), std::to_string(header) +
                                                   ": 1 particle rows, but the scene's particles.n is 40"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    s.write("bad.csv", c.text);
    for (const std::string command : {"compare bad.csv", "convert bad.csv -o out.csv", "plot-data bad.csv"}) {
      INFO(command);
      const auto r = s.sh("SPHTUBE " + command);
      CHECK(r.status == 1);
      const std::string name = command.substr(0, command.find(' '));
      CHECK(r.err.rfind("sphtube " + name + ": error: bad.csv:" + c.message, 0) == 0);
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_FALSE(s.exists("out.csv"));
    }
  }
  // run used to meet unsorted rows only in the scheme, as "snapshot:7:" with
  // a particle index for a line; it reads through the same reader now.
  s.write("bad.csv", swapped);
  const auto r = s.sh("SPHTUBE run bad.csv -o out.csv");
  CHECK(r.status == 1);
  CHECK(r.err.rfind("sphtube run: error: bad.csv:" + std::to_string(header + 7) + ": particles are not sorted by x", 0) ==
        0);
}

TEST_CASE("a count in the metadata is not allocated before the rows are there", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 --no-history > good.csv").status == 0);
  s.write("big.csv", edited_count(Scratch::read(s.path("good.csv")), "100000000"));
  // 8 columns of 10^8 doubles are 6.4 GB; the bound is plenty for the
  // reader that grows with the rows.
  const auto r = s.sh(memory_bound() + "SPHTUBE compare big.csv");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "big.csv:"));
  CHECK(contains(r.err, "truncated stream: 40 of 100000000 particle rows"));
}

TEST_CASE("the netCDF reader refuses fill values, negative p, and dimensions the file cannot hold", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 20 --no-history -o good.nc && ncdump good.nc > good.cdl").status == 0);
  struct Case {
    const char* name;
    std::string make;     // shell commands making bad.nc from good.cdl
    std::string message;  // after "bad.nc: "
  };
  // In CDL, '_' is the fill value: a value never written.
  const std::vector<Case> cases = {
      {"fill value", "sed '/^ u =/,/;/s/^  [^,]*,/  _,/' good.cdl", "u[0,0]: never written (the fill value)"},
      {"negative p", "sed '/^ p =/,/;/s/^  [^,]*,/  -1,/' good.cdl", "p[0,0]: p must be >= 0, got -1"},
      // 10^8 particles declared, no field written: a 50 kB file.
      {"declared dimensions", "sed -e 's/particle = 20 ;/particle = 100000000 ;/' -e '/^ x =/,/^}/{/^}/!d}' good.cdl",
       "declares 1 snapshots of 100000000 particles, more than a file of"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    REQUIRE(s.sh(c.make + " | ncgen -4 -o bad.nc").status == 0);
    // The 6.4 GB of zeros a reader that trusted the dimensions would
    // allocate fail at once instead of filling the machine.
    const auto r = s.sh(memory_bound() + "SPHTUBE compare bad.nc");
    CHECK(r.status == 1);
    CHECK(r.err.rfind("sphtube compare: error: bad.nc: " + c.message, 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
}

TEST_CASE("run --checkpoint-every keeps a whole snapshot on disk while it runs", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 4000 > in.csv").status == 0);
  const pid_t pid = start(s, "-q run in.csv -o out.csv --checkpoint-every 0.0005");
  REQUIRE(pid > 0);
  constexpr auto kPoll = std::chrono::milliseconds(10);
  for (int k = 0; k < 1000 && !s.exists("out.checkpoint.csv"); ++k) std::this_thread::sleep_for(kPoll);
  // Killed outright, the run leaves its checkpoint, whole (it is renamed
  // into place), and nothing else that looks like an output.
  REQUIRE(kill(pid, SIGKILL) == 0);
  int raw = 0;
  REQUIRE(waitpid(pid, &raw, 0) == pid);
  CHECK(WIFSIGNALED(raw));
  CHECK_FALSE(s.exists("out.csv"));
  REQUIRE(s.exists("out.checkpoint.csv"));
  CHECK(contains(Scratch::read(s.path("out.checkpoint.csv")), "# status = checkpoint\n"));
  CHECK(s.sh("SPHTUBE compare out.checkpoint.csv --format csv").status == 0);
  // A run that ends removes it; without a file to keep it beside, it is a
  // usage error.
  REQUIRE(s.sh("SPHTUBE init -n 40 | SPHTUBE -q run --checkpoint-every 0.01 -o done.csv").status == 0);
  CHECK(s.exists("done.csv"));
  CHECK_FALSE(s.exists("done.checkpoint.csv"));
  const auto r = s.sh("SPHTUBE init -n 40 | SPHTUBE run --checkpoint-every 0.01");
  CHECK(r.status == 2);
  CHECK(contains(r.err, "--checkpoint-every needs an output file"));
}

namespace {

// Waits for `pid` and returns its exit status, -1 if a signal killed it.
int exit_status_of(pid_t pid) {
  int raw = 0;
  if (waitpid(pid, &raw, 0) != pid) return -1;
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// `command` fails with `status`, says `message` on stderr, and leaves no
// out.csv.
void expect_refused(const Scratch& s, const std::string& command, int status, const std::string& message) {
  const auto r = s.sh(command);
  CHECK(r.status == status);
  CHECK(contains(r.err, message));
  CHECK_FALSE(s.exists("out.csv"));
}

}  // namespace

TEST_CASE("a signal during init -o leaves no output and no temporary", "[cli][safe-io]") {
  Scratch s;
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << sig);
    // Rendering this many rows takes about a second (measured: 1.2 s for
    // 5e5 at -O2): the signal comes while the temporary is being written.
    const pid_t pid = start(s, "-q init -n 500000 -o out.csv 2> err");
    REQUIRE(pid > 0);
    constexpr auto kPoll = std::chrono::milliseconds(1);
    for (int k = 0; k < 20000 && temporaries(s) == 0; ++k) std::this_thread::sleep_for(kPoll);
    REQUIRE(temporaries(s) == 1);
    REQUIRE(kill(pid, sig) == 0);
    CHECK(exit_status_of(pid) == 128 + sig);
    CHECK(temporaries(s) == 0);
    CHECK_FALSE(s.exists("out.csv"));
    CHECK(contains(Scratch::read(s.path("err")), "stopped by SIG"));
  }
}

TEST_CASE("a signal stops convert waiting on a pipe with no output and no temporary", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 > one.csv").status == 0);
  const std::string snapshot = Scratch::read(s.path("one.csv"));
  REQUIRE(mkfifo(s.path("in.fifo").c_str(), 0600) == 0);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    INFO("signal " << sig);
    const pid_t pid = start(s, "-q convert -o out.nc < in.fifo 2> err");
    REQUIRE(pid > 0);
    // One snapshot in, and the pipe left open: convert waits for the next.
    const int fifo = open(s.path("in.fifo").c_str(), O_WRONLY);
    REQUIRE(fifo >= 0);
    REQUIRE(write(fifo, snapshot.data(), snapshot.size()) == static_cast<ssize_t>(snapshot.size()));
    constexpr auto kPoll = std::chrono::milliseconds(10), kRead = std::chrono::milliseconds(200);
    for (int k = 0; k < 1000 && temporaries(s) == 0; ++k) std::this_thread::sleep_for(kPoll);
    REQUIRE(temporaries(s) == 1);
    std::this_thread::sleep_for(kRead);
    REQUIRE(kill(pid, sig) == 0);
    CHECK(exit_status_of(pid) == 128 + sig);
    close(fifo);
    CHECK(temporaries(s) == 0);
    CHECK_FALSE(s.exists("out.nc"));
    CHECK(contains(Scratch::read(s.path("err")), "stopped by SIG"));
  }
}

TEST_CASE("a FIFO named NAME.so on the plugin path is passed over without being opened", "[cli][safe-io]") {
  Scratch s;
  std::filesystem::create_directory(s.path("plugins"));
  // One shadowing the built-in csv.so, one of a format of its own.
  for (const std::string name : {"csv.so", "fifo.so"})
    REQUIRE(mkfifo(s.path("plugins/" + name).c_str(), 0600) == 0);
  // timeout: dlopen waited forever on the FIFO for a writer.
  const auto listing = s.sh("SPHTUBE_PLUGIN_PATH=plugins: timeout 20 SPHTUBE plugins");
  CHECK(listing.status == 0);
  CHECK(contains(listing.out, "not a regular file"));
  const auto r = s.sh("SPHTUBE_PLUGIN_PATH=plugins: timeout 20 SPHTUBE init -n 40 -o out.csv");
  CHECK(r.status == 0);
  CHECK(s.sh("SPHTUBE_PLUGIN_PATH=plugins: timeout 20 SPHTUBE compare out.csv").status == 0);
}

TEST_CASE("init --scene names a directory or an endless file in its error", "[cli][safe-io]") {
  Scratch s;
  std::filesystem::create_directory(s.path("scenes"));
  struct Case {
    std::string scene, message;
  };
  // A directory read as no text at all, which was the default scene; and
  // /dev/zero (read, never written) never ended.
  for (const auto& c : {Case{"scenes", "no scene 'scenes': it is a directory, not a scene file"},
                        Case{"/dev/zero", "scene '/dev/zero': more than 1048576 bytes, which no scene file is"}}) {
    INFO(c.scene);
    expect_refused(s, "timeout 20 SPHTUBE init --scene " + c.scene + " -o out.csv", 1,
                   "sphtube init: error: " + c.message + "\n");
  }
  // A scene from a pipe is still a scene file.
  CHECK(s.sh("SPHTUBE init --print-scene sod | sed 's/^n = .*/n = 40/' > tube.ini").status == 0);
  CHECK(s.sh("cat tube.ini | SPHTUBE init --scene /dev/stdin -o out.csv").status == 0);
}

TEST_CASE("a line break in a --set value is refused naming the key", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 40 > in.csv").status == 0);
  // The value went into the metadata as two lines, and the snapshot did not
  // read back.
  for (const std::string command : {"init -n 40 --set", "run in.csv --set"}) {
    INFO(command);
    expect_refused(s, "SPHTUBE " + command + " \"$(printf 'scene.name=a\\nb')\" -o out.csv", 2,
                   "scene.name: the value holds a line break or NUL, which a snapshot cannot store\n");
  }
}

TEST_CASE("a line break in an argument stays within the one history line", "[cli][safe-io]") {
  Scratch s;
  // The file name is a good one; the history records it as the C escape.
  REQUIRE(s.sh("SPHTUBE init -n 40 -o \"$(printf 'a\\nb.csv')\"").status == 0);
  const std::string snapshot = Scratch::read(s.path("a\nb.csv"));
  CHECK(contains(snapshot, " -o a\\nb.csv\n"));
  CHECK(s.sh("SPHTUBE run --t-end 0.01 \"$(printf 'a\\nb.csv')\" -o out.csv").status == 0);
  CHECK(contains(Scratch::read(s.path("out.csv")), " -o a\\nb.csv\n"));
}

// Fuzz findings (tests/fuzz): each input is also in its target's corpus.

TEST_CASE("an argument holding a placeholder of the option parser is reported and not looped on", "[cli][safe-io]") {
  Scratch s;
  // Boost filled '%value%' with the value '%value%' forever (riemann_args).
  struct Case {
    std::string command, message;
  };
  const std::vector<Case> cases = {
      {"riemann -t %value%", "sphtube riemann: the argument ('\\%value\\%') for option '--time'"},
      {"init --%canonical_option%", "sphtube init: unrecognised option '--\\%canonical_option\\%'"},
      {"run --t-end 5%", "sphtube run: the argument ('5%') for option '--t-end'"}};
  for (const auto& c : cases) {
    INFO(c.command);
    const auto r = s.sh("timeout 20 SPHTUBE " + c.command + " < /dev/null");
    CHECK(r.status == 2);
    CHECK(r.err.rfind(c.message, 0) == 0);
  }
}

TEST_CASE("a CSV metadata line holding a NUL byte or a carriage return is refused", "[cli][safe-io]") {
  Scratch s;
  REQUIRE(s.sh("SPHTUBE init -n 20 --no-history -o good.csv").status == 0);
  const std::string good = Scratch::read(s.path("good.csv"));
  // The NUL cut the value short at the C ABI, so the snapshot did not read
  // back as it was read (csv_reader).
  for (const auto& bad : {std::string("sod\0x", 5), std::string("sod\rx")}) {
    const auto at = good.find("# scene.name = sod\n");
    REQUIRE(at != std::string::npos);
    s.write("bad.csv", good.substr(0, at) + "# scene.name = " + bad + "\n" + good.substr(at + 19));
    expect_refused(s, "SPHTUBE convert bad.csv -o out.csv", 1, "bad.csv:3:19: a metadata line cannot hold a ");
  }
}

TEST_CASE("a netCDF text attribute holding a line break is refused and not written as two CSV lines", "[cli][safe-io]") {
  Scratch s;
  // source = "a\nb" became two metadata lines of the CSV (netcdf_reader).
  REQUIRE(s.sh("SPHTUBE init -n 20 --no-history -o good.nc && ncdump good.nc > good.cdl").status == 0);
  const std::string with_newline = "sed 's/:source = \"sphtube [^\"]*\"/:source = \"a\\\\nb\"/' good.cdl";
  REQUIRE(s.sh(with_newline + " | ncgen -4 -o bad.nc").status == 0);
  REQUIRE(contains(s.sh("ncdump -h bad.nc").out, ":source = \"a\\n"));
  expect_refused(s, "SPHTUBE convert bad.nc -o out.csv", 1,
                 "sphtube convert: error: bad.nc: 'source' holds a line break or NUL byte, which a snapshot's "
                 "metadata cannot\n");
}
