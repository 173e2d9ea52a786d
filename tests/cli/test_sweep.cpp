// sweep beyond one process: --plan, --one, --collect and --slurm through the
// real binary, and GNU parallel running a plan (docs/SCALING.md).
#include <catch2/catch.hpp>
#include <algorithm>
#include <sstream>

#include "shell.hpp"
#include "sphtube/text.hpp"

using sphtube::test::contains;
using sphtube::test::count_lines;
using sphtube::test::Scratch;

namespace {

// Six runs: two variants at three resolutions.
const std::string kSweep = "--n 100:400:x2 --variant fixed --variant mm:viscosity.switch=morris-monaghan";
// The cells of a table row that a run without norms leaves empty: 12
// norms, 4 spatial means, 7 contact metrics, 4 orders; and the fields of a
// result row: id, variant, n, steps, wall, ns, the 23 measured, status.
constexpr std::size_t kEmptyCells = 12 + 4 + 7 + 4;
constexpr std::size_t kResultFields = 6 + 12 + 4 + 7 + 1;

// A table without its timing columns (wall_seconds and ns_per_particle_step,
// the fourth and fifth): what must be the same however the runs ran.
std::string untimed(const std::string& table) {
  std::istringstream in(table);
  std::string line, out;
  while (std::getline(in, line)) {
    const auto fields = sphtube::split(line, ',');
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (k != 3 && k != 4) out += std::string(k ? "," : "") + std::string(fields[k]);
    out += "\n";
  }
  return out;
}

// The particle rows of a snapshot file, without its '#' metadata (which
// holds the command line and the run's wall time).
std::string particle_rows(const Scratch& s, const std::string& file) {
  return s.sh("grep -v '^#' " + file).out;
}

}  // namespace

TEST_CASE("sweep --plan prints one line per run with a stable id", "[cli][sweep]") {
  Scratch s;
  const auto plan = s.sh("SPHTUBE sweep " + kSweep + " --plan");
  REQUIRE(plan.status == 0);
  REQUIRE(count_lines(plan.out) == 6);
  // In the table's order: variant by variant, n by n.
  const char* ids[] = {"fixed-n100", "fixed-n200", "fixed-n400", "mm-n100", "mm-n200", "mm-n400"};
  std::istringstream lines(plan.out);
  std::string line;
  for (const char* id : ids) {
    std::getline(lines, line);
    CHECK(line.rfind(std::string(id) + " version=", 0) == 0);
  }
  CHECK(contains(plan.out, "mm-n400 version=" SPHTUBE_VERSION " scene=sod n=400 threads=1 repeat=1 variant=mm "
                           "set=viscosity.switch=morris-monaghan\n"));
  // The same sweep plans the same lines: the ids do not depend on when or
  // where it is planned.
  CHECK(s.sh("SPHTUBE sweep " + kSweep + " --plan").out == plan.out);
  // --set comes first, then the variant's own keys; a blank or comma in a
  // value is escaped, so a line splits at its blanks only.
  s.write("a b,c.ini", "");
  const auto escaped =
      s.sh("SPHTUBE sweep --scene 'a b,c.ini' --n 100 --set time.force=0.2 --variant v:time.courant=0.2 --plan");
  REQUIRE(escaped.status == 0);
  CHECK(contains(escaped.out, " scene=a%20b%2Cc.ini n=100 "));
  CHECK(contains(escaped.out, " set=time.force=0.2 set=time.courant=0.2 ini=\n"));
}

TEST_CASE("sweep --one and --collect give the table of a local sweep", "[cli][sweep]") {
  Scratch s;
  const auto local = s.sh("SPHTUBE -q sweep " + kSweep + " --jobs 2 --snapshots local");
  REQUIRE(local.status == 0);
  REQUIRE(count_lines(local.out) == 7);
  REQUIRE(s.sh("mkdir -p study/runs && SPHTUBE sweep " + kSweep + " --plan > study/plan").status == 0);
  // Each line by hand, as a scheduler would: one process per run.
  const auto ran = s.sh(
      "k=0; while IFS= read -r row; do k=$((k + 1)); "
      "SPHTUBE -q sweep --one \"$row\" -o study/runs/$k.csv --snapshots one || exit 1; done < study/plan");
  REQUIRE(ran.status == 0);
  CHECK(ran.err.empty());
  const auto result = s.read(s.path("study/runs/4.csv"));
  CHECK(result.rfind("# sphtube-sweep-run 1\n# run mm-n100 version=", 0) == 0);
  CHECK(contains(result, "\nid,variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,"));
  CHECK(contains(result, "\nmm-n100,mm,100,"));
  const auto collected = s.sh("SPHTUBE sweep --collect study");
  REQUIRE(collected.status == 0);
  CHECK(collected.err.empty());
  CHECK(untimed(collected.out) == untimed(local.out));
  // The timing columns are there, and are the runs' own.
  CHECK(collected.out.rfind("variant,n,steps,wall_seconds,ns_per_particle_step,", 0) == 0);
  // The particles too: each run's final snapshot, row for row.
  for (const char* id : {"fixed-n100", "fixed-n400", "mm-n200", "mm-n400"}) {
    INFO(id);
    const auto rows = particle_rows(s, std::string("local/") + id + ".csv");
    CHECK(count_lines(rows) > 100);
    CHECK(rows == particle_rows(s, std::string("one/") + id + ".csv"));
  }
}

TEST_CASE("sweep --collect names a missing run and its rerun completes the table", "[cli][sweep]") {
  Scratch s;
  REQUIRE(s.sh("mkdir -p study/runs && SPHTUBE sweep " + kSweep + " --plan > study/plan").status == 0);
  // All results in one file, as `parallel ... > FILE` leaves them.
  REQUIRE(s.sh("while IFS= read -r row; do SPHTUBE -q sweep --one \"$row\" || exit 1; done < study/plan"
               " > study/all.csv").status == 0);
  const auto all = s.read(s.path("study/all.csv"));
  const auto lost_at = all.find("# sphtube-sweep-run 1\n# run fixed-n200 ");
  const auto next_at = all.find("# sphtube-sweep-run 1", lost_at + 1);
  REQUIRE(lost_at != std::string::npos);
  s.write("study/runs/all.csv", all.substr(0, lost_at) + all.substr(next_at));
  const auto gap = s.sh("SPHTUBE sweep --collect study");
  CHECK(gap.status == 1);
  CHECK(contains(gap.err, "sphtube sweep: run fixed-n200 (plan line 2): no result in study/runs\n"));
  CHECK(contains(gap.err, "1 of 6 runs have no result"));
  // The table marks it, and loses nothing else: the run after it has no
  // order (its predecessor is missing), every other row is whole.
  CHECK(contains(gap.out, "\nfixed,200,0,0,0" + std::string(kEmptyCells + 1, ',') + "missing\n"));
  CHECK(contains(gap.out, "\nfixed,400,"));
  CHECK(count_lines(gap.out) == 7);
  // Rerunning only that id completes the table.
  REQUIRE(s.sh("SPHTUBE -q sweep --one \"$(sed -n 2p study/plan)\" -o study/runs/2.csv").status == 0);
  const auto whole = s.sh("SPHTUBE sweep --collect study");
  CHECK(whole.status == 0);
  CHECK(whole.err.empty());
  const auto local = s.sh("SPHTUBE -q sweep " + kSweep);
  CHECK(untimed(whole.out) == untimed(local.out));
  // The same result twice (a rerun of a run that had finished) is one row.
  REQUIRE(s.sh("cp study/all.csv study/runs/again.csv").status == 0);
  CHECK(untimed(s.sh("SPHTUBE sweep --collect study").out) == untimed(local.out));
}

TEST_CASE("sweep --collect names a failed run and keeps its row", "[cli][sweep]") {
  Scratch s;
  // Ten times the stable Courant factor, as the sweep test in test_cli.cpp.
  const std::string sweep = "--n 200 --variant fine --variant wild:time.courant=3,time.force=0";
  REQUIRE(s.sh("mkdir -p study/runs && SPHTUBE sweep " + sweep + " --plan > study/plan").status == 0);
  REQUIRE(s.sh("parallel --will-cite -a study/plan SPHTUBE -q sweep --one {} > study/runs/all.csv").status == 0);
  const auto collected = s.sh("SPHTUBE sweep --collect study");
  CHECK(collected.status == 0);
  CHECK(collected.err.rfind("sphtube sweep: run wild-n200 (plan line 2): failed: step ", 0) == 0);
  CHECK(count_lines(collected.err) == 1);
  CHECK(untimed(collected.out) == untimed(s.sh("SPHTUBE -q sweep " + sweep).out));
  CHECK(contains(collected.out, "\nwild,200,0,0,0" + std::string(kEmptyCells + 1, ',') + "failed: step "));
}

TEST_CASE("sweep --collect rejects results that do not belong to the plan", "[cli][sweep]") {
  Scratch s;
  REQUIRE(s.sh("mkdir -p study/runs && SPHTUBE sweep --n 100 --plan > study/plan").status == 0);
  // A result of another sweep with the same id is not taken for this one's.
  REQUIRE(s.sh("SPHTUBE -q sweep --one \"$(SPHTUBE sweep --n 100 --set time.courant=0.2 --plan)\""
               " -o study/runs/other.csv").status == 0);
  auto r = s.sh("SPHTUBE sweep --collect study");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "study/runs/other.csv:4: run default-n100 comes from another plan ("));
  CHECK(contains(r.out, "\ndefault,100,0,0,0" + std::string(kEmptyCells + 1, ',') + "missing\n"));
  // A malformed result or plan is an error naming its file and line.
  s.write("study/runs/bad.csv", "# sphtube-sweep-run 1\n# run x\nvariant,n\n");
  r = s.sh("SPHTUBE sweep --collect study");
  CHECK(r.status == 1);
  CHECK(r.err.rfind("sphtube sweep: error: study/runs/bad.csv:3: expected the header 'id,variant,n,", 0) == 0);
  CHECK(count_lines(r.err) == 1);
  CHECK(r.out.empty());
  const auto plan_line = s.read(s.path("study/plan"));
  s.write("study/runs/bad.csv", "# run " + plan_line + s.sh("SPHTUBE sweep --one \"$(cat study/plan)\" | sed -n 3p").out +
                                    "default-n100,default,100,1.5\n");
  r = s.sh("SPHTUBE sweep --collect study");
  CHECK(r.err == "sphtube sweep: error: study/runs/bad.csv:3: expected 30 fields, found 4\n");
  s.write("study/plan", "default-n100 version=1 scene=sod n=100 variant=default\nnot-a-run\n");
  r = s.sh("SPHTUBE sweep --collect study");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube sweep: error: study/plan:2: a run needs version=, scene=, n= and variant=\n");
  r = s.sh("SPHTUBE sweep --collect nowhere");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "cannot read 'nowhere/plan'"));
}

TEST_CASE("sweep --one runs a self-contained line and refuses a bad one", "[cli][sweep]") {
  Scratch s;
  // A scene file's text travels in the line: the run needs no copy of it.
  s.write("tube.ini", "[scene]\nt_end = 0.1\n");
  const auto plan = s.sh("SPHTUBE sweep --scene tube.ini --n 100 --plan");
  REQUIRE(plan.status == 0);
  CHECK(contains(plan.out, " ini=[scene]%0At_end%20=%200.1%0A\n"));
  const auto local = s.sh("SPHTUBE -q sweep --scene tube.ini --n 100");
  REQUIRE(s.sh("rm tube.ini").status == 0);
  s.write("plan", plan.out);
  const auto one = s.sh("SPHTUBE sweep --one \"$(cat plan)\"");
  REQUIRE(one.status == 0);
  const std::string result_line = one.out.substr(one.out.rfind("\ndefault-n100,") + 1);
  const std::string table_line = local.out.substr(local.out.find("\ndefault,") + 1);
  const auto row = sphtube::split(result_line, ',');
  const auto table_row = sphtube::split(table_line, ',');
  REQUIRE(row.size() == kResultFields);
  CHECK(row[6] == table_row[5]);    // L1_rho
  CHECK(row[17] == table_row[16]);  // Linf_u
  for (std::size_t k = 18; k < 29; ++k) CHECK(row[k] == table_row[k - 1]);  // L1_spatial_rho ... wall_rho
  // A line of another version, or no line at all.
  auto r = s.sh("SPHTUBE sweep --one \"$(sed 's/version=[^ ]*/version=0.0.1/' plan)\"");
  CHECK(r.status == 1);
  CHECK(contains(r.err, "run default-n100 was planned by sphtube 0.0.1, this is sphtube " SPHTUBE_VERSION));
  r = s.sh("SPHTUBE sweep --one 'default-n100 version=1 n=100 colour=red'");
  CHECK(r.status == 2);
  CHECK(r.err.rfind("sphtube sweep: --one: unknown field 'colour'\n", 0) == 0);
  r = s.sh("SPHTUBE sweep --one \"$(sed 's/n=100/n=1e400/' plan)\" -o out.csv");
  CHECK(r.status == 2);
  CHECK_FALSE(s.exists("out.csv"));
  // A snapshot that cannot be written is an error, not a failed run, and
  // no result is written.
  REQUIRE(s.sh("mkdir -p keep/default-n100.csv").status == 0);
  r = s.sh("SPHTUBE sweep --one \"$(cat plan)\" --snapshots keep -o out.csv");
  CHECK(r.status == 1);
  CHECK(r.err == "sphtube sweep: error: cannot open 'keep/default-n100.csv': Is a directory\n");
  CHECK_FALSE(s.exists("out.csv"));
}

TEST_CASE("sweep refuses ids that would clash and options a mode does not take", "[cli][sweep]") {
  Scratch s;
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"--n 100,200,100 --plan", "--n: 100 is in the ladder twice"},
      {"--n 100 --variant a --variant a --plan", "--variant 'a' is given twice"},
      {"--n 100 --variant 'a b' --plan", "--variant 'a b': a name is letters, digits and . _ + - only"},
      {"--n 100 --variant a/b", "--variant 'a/b': a name is letters, digits and . _ + - only"},
      {"--plan --collect dir", "--plan, --one, --slurm and --collect exclude each other"},
      {"--collect dir --n 100", "--n cannot be used with --collect (the plan says it)"},
      {"--one row --threads 2", "--threads cannot be used with --one (the plan says it)"},
      {"--plan --jobs 2", "--jobs cannot be used with --plan"},
      {"--slurm dir --snapshots keep", "--snapshots cannot be used with --slurm (its tasks keep them in DIR/snapshots)"},
      {"--n 100 -o table.csv", "--output is for --one only: the other modes write to stdout"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const auto r = s.sh(std::string("SPHTUBE sweep ") + c.args);
    CHECK(r.status == 2);
    CHECK(r.err.rfind(std::string("sphtube sweep: ") + c.message + "\n", 0) == 0);
    CHECK(r.out.empty());
  }
}

TEST_CASE("sweep --slurm writes a job array whose tasks run the plan", "[cli][sweep]") {
  Scratch s;
  const auto r = s.sh("SPHTUBE -q sweep " + kSweep + " --slurm study");
  REQUIRE(r.status == 0);
  const std::string dir = s.path("study").string();
  // The sbatch line that submits it: here one, as the six runs' requests
  // are the same.
  CHECK(r.out == "sbatch --array=1-6 --time=0-00:02:00 --mem=17M " + dir + "/sweep.sbatch\n");
  CHECK(s.read(s.path("study/plan")) == s.sh("SPHTUBE sweep " + kSweep + " --plan").out);
  const auto script = s.read(s.path("study/sweep.sbatch"));
  CHECK(script.rfind("#!/bin/bash\n", 0) == 0);
  CHECK(contains(script, "\n#SBATCH --array=1-6\n"));
  CHECK(contains(script, "\n#SBATCH --cpus-per-task=1\n"));
  CHECK(contains(script, "\n#SBATCH --output=" + dir + "/logs/%a.out\n"));
  CHECK(contains(script, "\n#SBATCH --error=" + dir + "/logs/%a.err\n"));
  // Resources from the largest run: sod at n = 400 takes about 3000 steps
  // of 400 particles, well under a minute at the budget, so the least Slurm
  // grants plus one minute; its memory is the base and 2 kB a particle.
  CHECK(contains(script, "\n#SBATCH --time=0-00:02:00\n"));
  CHECK(contains(script, "\n#SBATCH --mem=17M\n"));
  CHECK(contains(script, "\n#   task 6, mm-n400: "));
  CHECK(s.sh("bash -n study/sweep.sbatch").status == 0);
  // Task 5 as Slurm would start it: its result and snapshot under the
  // directory.
  REQUIRE(s.sh("SLURM_ARRAY_TASK_ID=5 bash study/sweep.sbatch").status == 0);
  CHECK(contains(s.read(s.path("study/runs/mm-n200.csv")), "\nmm-n200,mm,200,"));
  CHECK(s.exists("study/snapshots/mm-n200.csv"));
  // Planning the same sweep into it again is harmless; another is refused.
  CHECK(s.sh("SPHTUBE -q sweep " + kSweep + " --slurm study").status == 0);
  const auto other = s.sh("SPHTUBE sweep --n 100 --slurm study");
  CHECK(other.status == 1);
  CHECK(contains(other.err, "study/plan' holds another sweep's plan"));
  CHECK(s.sh("SPHTUBE sweep --n 100 --slurm 'a b'").status == 2);
  // Runs of different n ask for their own memory (and time): one array per
  // request, tasks counted from 1 as the plan's lines.
  const auto two = s.sh("SPHTUBE -q sweep --n 1000,20000 --variant a --variant b --slurm two");
  REQUIRE(two.status == 0);
  const std::string two_script = s.path("two/sweep.sbatch").string();
  CHECK(two.out == "sbatch --array=1,3 --time=0-00:02:00 --mem=18M " + two_script + "\n" +
                       "sbatch --array=2,4 --time=0-00:08:00 --mem=56M " + two_script + "\n");
}

TEST_CASE("sweep --plan runs under GNU parallel with the local sweep's results", "[cli][sweep]") {
  Scratch s;
  // GNU parallel is a test dependency (scripts/install-deps.sh, debian/control).
  REQUIRE(s.sh("command -v parallel").status == 0);
  const auto local = s.sh("SPHTUBE -q sweep " + kSweep + " --jobs 1 --snapshots local");
  REQUIRE(local.status == 0);
  REQUIRE(s.sh("mkdir -p study/runs && SPHTUBE sweep " + kSweep + " --plan > study/plan").status == 0);
  const auto ran = s.sh("parallel --will-cite -j2 -a study/plan SPHTUBE -q sweep --one {} "
                        "-o study/runs/{#}.csv --snapshots par");
  REQUIRE(ran.status == 0);
  CHECK(count_lines(s.sh("ls study/runs").out) == 6);
  const auto collected = s.sh("SPHTUBE sweep --collect study");
  REQUIRE(collected.status == 0);
  CHECK(untimed(collected.out) == untimed(local.out));
  for (const char* id : {"fixed-n100", "fixed-n200", "fixed-n400", "mm-n100", "mm-n200", "mm-n400"}) {
    INFO(id);
    CHECK(particle_rows(s, std::string("local/") + id + ".csv") == particle_rows(s, std::string("par/") + id + ".csv"));
  }
  // The plan piped in, the results on stdout: how it runs over ssh
  // (parallel --sshloginfile), where the results come back on stdout.
  REQUIRE(s.sh("mkdir -p piped/runs && SPHTUBE sweep " + kSweep + " --plan | tee piped/plan |"
               " parallel --will-cite -j2 SPHTUBE -q sweep --one {} > piped/runs/all.csv").status == 0);
  const auto piped = s.sh("SPHTUBE sweep --collect piped");
  REQUIRE(piped.status == 0);
  CHECK(untimed(piped.out) == untimed(local.out));
}

TEST_CASE("sweep carries compare's spatial means and contact metrics as columns", "[cli][sweep][contact]") {
  Scratch s;
  const auto table = s.sh("SPHTUBE -q sweep --n 200 --scene sod");
  REQUIRE(table.status == 0);
  const auto lines = sphtube::split(table.out, '\n');
  const auto names = sphtube::split(lines.at(0), ',');
  const auto row = sphtube::split(lines.at(1), ',');
  REQUIRE(row.size() == names.size());
  auto column = [&](const std::string& name) {
    const auto at = std::find(names.begin(), names.end(), name);
    REQUIRE(at != names.end());
    return std::string(row[static_cast<std::size_t>(at - names.begin())]);
  };
  // The same numbers as compare's CSV, to the last digit.
  const auto csv = s.sh("SPHTUBE init -n 200 | SPHTUBE -q run | SPHTUBE compare --format csv").out;
  auto cell = [&](const std::string& field, std::size_t k) {
    for (const auto line : sphtube::split(csv, '\n'))
      if (const auto fields = sphtube::split(line, ','); fields.size() > k && fields[0] == field)
        return std::string(fields[k]);
    return std::string("none");
  };
  CHECK(column("L1_spatial_rho") == cell("rho", 4));
  CHECK(column("L1_spatial_u") == cell("u", 4));
  CHECK(column("contact_p") == cell("p", 5));
  CHECK(column("contact_u") == cell("u", 5));
  CHECK(column("plateau_v") == cell("v", 6));
  CHECK(column("head_rho") == cell("rho", 7));
  CHECK(column("head_v") == cell("v", 7));
  CHECK_FALSE(column("contact_p").empty());
  // n/a is empty: Sod has no collision and no gas running into a wall.
  CHECK(column("collision_rho").empty());
  CHECK(column("wall_rho").empty());
  CHECK(names.back() == "status");
}

TEST_CASE("sweep records a run whose default window is empty as failed and goes on", "[cli][sweep]") {
  Scratch s;
  // The worksheet's fixed h of 5 spacings on leblanc at n = 1200: the one
  // equal-mass particle of its rarefied right state has so large an h that
  // the window's right edge (a kernel support in from the end's wave) falls
  // left of its left edge. The scene's own scheme measures as usual.
  const auto r = s.sh("SPHTUBE -q sweep --scene leblanc --n 1200 --variant scene "
                      "--variant worksheet:sph.h=fixed,sph.eta=5,viscosity.form=worksheet,time.force=0");
  CHECK(r.status == 0);
  CHECK(contains(r.out, "\nscene,1200,"));
  CHECK(contains(r.out, ",ok\n"));
  CHECK(contains(r.out, "\nworksheet,1200,0,0,0" + std::string(kEmptyCells + 1, ',') +
                            "failed: no particle lies in the window "));
}
