// Sweeps as a manifest of cases through the real executable: plan, run (local engine), merge,
// status; a kill in the middle of a case and the resume; what changes a case's hash; the errors
// that stop a sweep before anything runs; Monte Carlo seeds. The SLURM engine's own tests are in
// tests/cluster (they need the cluster that tests/cluster/slurm.sh starts).

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("seaway_cli_sweep_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const char* const kBoxCase = kBeamSeasBox;

std::size_t countResults(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir / "results", ec))
    n += f.path().extension() == ".json";
  return n;
}

// The number a line of the output gives before `word` ("4 cases run").
long countBefore(const std::string& output, const std::string& word) {
  const std::regex re("([0-9]+) " + word);
  std::smatch m;
  if (!std::regex_search(output, m, re))
    return -1;
  return std::stol(m[1]);
}

// plan + run + merge give the table of the one-step sweep byte for byte; a rerun runs nothing;
// status counts the cases.
TEST(CliSweepManifest, StagesGiveTheOneStepTable) {
  const fs::path dir = scratch("stages");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 20 s}
grid:
  waves.period: [7 s, 9 s, 11 s]
  damping.roll.linear: [0.05 critical, 0.2 critical]
baseline: {damping.roll.linear: 0.05 critical}
metrics: [max_abs_roll_deg, heave_m.std]
)");
  const std::string sweep = (dir / "sweep.yaml").string();
  const RunResult one = runSeaway("sweep " + sweep + " --jobs 2 --out " + (dir / "one").string());
  ASSERT_EQ(one.status, 0) << one.output;
  const RunResult plan = runSeaway("sweep plan " + sweep + " --out " + (dir / "staged").string());
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(plan.output.find("6 cases"), std::string::npos) << plan.output;
  const std::string staged = (dir / "staged").string();
  const RunResult before = runSeaway("sweep status " + staged);
  EXPECT_NE(before.output.find("0 done, 0 failed, 0 running, 6 missing"), std::string::npos)
      << before.output;
  const RunResult run = runSeaway("sweep run " + staged + " --jobs 1");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_EQ(countBefore(run.output, "cases run"), 6) << run.output;
  const RunResult merge = runSeaway("sweep merge " + staged);
  ASSERT_EQ(merge.status, 0) << merge.output;
  const std::string table = readText(dir / "one" / "sweep.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 7) << table;
  EXPECT_EQ(readText(dir / "staged" / "sweep.csv"), table);
  const RunResult again = runSeaway("sweep run " + staged + " --jobs 2");
  EXPECT_EQ(countBefore(again.output, "cases run"), 0) << again.output;
  EXPECT_EQ(countBefore(again.output, "already done"), 6) << again.output;
  const RunResult after = runSeaway("sweep status " + staged);
  EXPECT_NE(after.output.find("6 done, 0 failed, 0 running, 0 missing"), std::string::npos)
      << after.output;
  // The one-step form resumes too.
  const RunResult oneAgain =
      runSeaway("sweep " + sweep + " --jobs 2 --out " + (dir / "one").string());
  EXPECT_NE(oneAgain.output.find("6 of 6 cases already done"), std::string::npos)
      << oneAgain.output;
  EXPECT_EQ(readText(dir / "one" / "sweep.csv"), table);
}

// kill -9 while a case runs: every result file present is a whole one, the killed case's lock
// shows as left by a process that is gone, the rerun computes exactly the missing cases, and
// the merged table is the uninterrupted one.
TEST(CliSweepManifest, KillMidCaseThenResume) {
  const fs::path dir = scratch("kill");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 12000 s}
grid:
  waves.period: [6 s, 7 s, 8 s, 9 s, 10 s, 11 s]
metrics: [max_abs_roll_deg, roll_deg.rms]
)");
  const std::string sweep = (dir / "sweep.yaml").string();
  const std::string killed = (dir / "killed").string();
  ASSERT_EQ(runSeaway("sweep plan " + sweep + " --out " + killed).status, 0);
  // In the background, one case at a time; its pid from the shell.
  const RunResult start =
      runCommand(std::string(SEAWAY_CLI) + " sweep run " + killed + " --jobs 1 > " +
                 (dir / "log.txt").string() + " 2>&1 & echo $!");
  const pid_t pid = static_cast<pid_t>(std::stol(start.output));
  // Kill it while the third case runs (two results written, a lock present).
  bool killedMidCase = false;
  for (int i = 0; i < 6000 && !killedMidCase; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (countResults(killed) >= 2) {
      std::error_code ec;
      if (!fs::is_empty(dir / "killed" / "running", ec)) {
        // While it runs, status sees the case as running (its process is alive).
        const RunResult live = runSeaway("sweep status " + killed);
        ::kill(pid, SIGKILL);
        killedMidCase = true;
        EXPECT_NE(live.output.find("1 running"), std::string::npos) << live.output;
      }
    }
  }
  ASSERT_TRUE(killedMidCase) << readText(dir / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::size_t done = countResults(killed);
  ASSERT_LT(done, 6u);
  const RunResult status = runSeaway("sweep status " + killed);
  EXPECT_NE(status.output.find(std::to_string(done) + " done, 0 failed, 0 running, " +
                               std::to_string(6 - done) +
                               " missing (1 of them left by a "
                               "process that is gone)"),
            std::string::npos)
      << status.output;
  const RunResult merged = runSeaway("sweep merge " + killed);
  EXPECT_NE(merged.output.find(std::to_string(done) + " of 6 cases"), std::string::npos)
      << merged.output;
  EXPECT_NE(readText(dir / "killed" / "sweep.csv").find(",missing\n"), std::string::npos);
  const RunResult rerun = runSeaway("sweep run " + killed + " --jobs 2");
  ASSERT_EQ(rerun.status, 0) << rerun.output;
  EXPECT_EQ(countBefore(rerun.output, "cases run"), static_cast<long>(6 - done)) << rerun.output;
  ASSERT_EQ(runSeaway("sweep merge " + killed).status, 0);
  const RunResult whole =
      runSeaway("sweep " + sweep + " --jobs 2 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.status, 0) << whole.output;
  EXPECT_EQ(readText(dir / "killed" / "sweep.csv"), readText(dir / "whole" / "sweep.csv"));
}

// What a result belongs to: planned again with one value changed, only that case runs; a file
// the case refers to changed after planning stops the run (plan again); a damaged result is
// not done and is computed again.
TEST(CliSweepManifest, ChangedCasesAreRecomputed) {
  const fs::path dir = scratch("changed");
  writeText(dir / "box.yaml", kBoxCase);
  const std::string out = (dir / "out").string();
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 20 s}
grid: {waves.period: [7 s, 9 s, 11 s]}
)");
  ASSERT_EQ(runSeaway("sweep " + (dir / "sweep.yaml").string() + " --out " + out).status, 0);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 20 s}
grid: {waves.period: [7 s, 9 s, 12 s]}
)");
  const RunResult changed = runSeaway("sweep " + (dir / "sweep.yaml").string() + " --out " + out);
  ASSERT_EQ(changed.status, 0) << changed.output;
  EXPECT_NE(changed.output.find("2 of 3 cases already done"), std::string::npos) << changed.output;
  // A damaged result (a file cut short by hand) is not done: the 12 s case's (the 11 s result
  // of the first sweep is still there, in no manifest; the files' order is their hashes').
  fs::path victim;
  for (const auto& f : fs::directory_iterator(dir / "out" / "results"))
    if (readText(f.path()).find("\"wave_frequency\": 0.52359877") != std::string::npos)
      victim = f.path();
  ASSERT_FALSE(victim.empty());
  const std::string whole = readText(victim);
  writeText(victim, whole.substr(0, whole.size() / 2));
  const RunResult status = runSeaway("sweep status " + out);
  EXPECT_NE(status.output.find("1 missing"), std::string::npos) << status.output;
  const RunResult rerun = runSeaway("sweep run " + out);
  EXPECT_EQ(countBefore(rerun.output, "cases run"), 1) << rerun.output;
  // The same result again, but for the wall time.
  const std::regex wall("\"wall_time\": [^,]*,");
  EXPECT_EQ(std::regex_replace(readText(victim), wall, ""), std::regex_replace(whole, wall, ""));

  // A case that refers to a file (the hull as an STL): its bytes are part of the hash.
  const RunResult mesh = runSeaway(
      "mesh generate box --length 100 --beam 20 --draft 5 --depth 12 --panels 600 --out " +
      (dir / "hull.stl").string());
  ASSERT_EQ(mesh.status, 0) << mesh.output;
  std::string stlCase = kBoxCase;
  stlCase.replace(stlCase.find("{generate: \"box:100,20,5,12\", panels: 600}"),
                  std::string("{generate: \"box:100,20,5,12\", panels: 600}").size(),
                  "{file: hull.stl}");
  writeText(dir / "stl.yaml", stlCase);
  writeText(dir / "stl_sweep.yaml", R"(case: stl.yaml
set: {simulation.duration: 20 s}
grid: {waves.period: [7 s, 9 s]}
)");
  const std::string stlOut = (dir / "stl_out").string();
  const RunResult plan =
      runSeaway("sweep plan " + (dir / "stl_sweep.yaml").string() + " --out " + stlOut);
  ASSERT_EQ(plan.status, 0) << plan.output;
  EXPECT_NE(readText(dir / "stl_out" / "manifest.json").find("\"hull.stl\": \""),
            std::string::npos);
  {
    std::ofstream app(dir / "hull.stl", std::ios::app);
    app << "\n";
  }
  const RunResult stale = runSeaway("sweep run " + stlOut);
  EXPECT_EQ(stale.status, 2) << stale.output;
  EXPECT_NE(stale.output.find("hull.stl"), std::string::npos) << stale.output;
  EXPECT_NE(stale.output.find("plan it again"), std::string::npos) << stale.output;
  EXPECT_EQ(countResults(dir / "stl_out"), 0u);
}

// Errors before anything runs or is submitted: a metric that does not exist, a grid key the
// case schema does not know, a manifest of another version, an entry edited by hand.
TEST(CliSweepManifest, ErrorsBeforeAnythingRuns) {
  const fs::path dir = scratch("errors");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "metric.yaml", R"(case: box.yaml
grid: {waves.period: [7 s, 9 s]}
metrics: [roll_deg.rms, rol_deg.max]
)");
  const RunResult metric =
      runSeaway("sweep plan " + (dir / "metric.yaml").string() + " --out " + (dir / "m").string());
  EXPECT_EQ(metric.status, 2) << metric.output;
  EXPECT_NE(metric.output.find("rol_deg"), std::string::npos) << metric.output;
  EXPECT_NE(metric.output.find("metrics"), std::string::npos) << metric.output;
  EXPECT_FALSE(fs::exists(dir / "m" / "manifest.json"));

  writeText(dir / "key.yaml", R"(case: box.yaml
grid: {waves.perod: [7 s, 9 s]}
)");
  const RunResult key =
      runSeaway("sweep plan " + (dir / "key.yaml").string() + " --out " + (dir / "k").string());
  EXPECT_EQ(key.status, 2) << key.output;
  EXPECT_NE(key.output.find("perod"), std::string::npos) << key.output;
  EXPECT_FALSE(fs::exists(dir / "k" / "manifest.json"));

  writeText(dir / "ok.yaml", R"(case: box.yaml
set: {simulation.duration: 10 s}
grid: {waves.period: [7 s, 9 s]}
)");
  const std::string ok = (dir / "ok").string();
  ASSERT_EQ(runSeaway("sweep plan " + (dir / "ok.yaml").string() + " --out " + ok).status, 0);
  const std::string manifest = readText(dir / "ok" / "manifest.json");
  std::string other = manifest;
  const std::string version = "\"seaway_version\": \"";
  other.insert(other.find(version) + version.size(), "99.");
  writeText(dir / "ok" / "manifest.json", other);
  for (const char* verb : {"run", "status", "merge"}) {
    const RunResult r = runSeaway(std::string("sweep ") + verb + " " + ok);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("manifest.json:4"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("plan the sweep again"), std::string::npos) << r.output;
  }
  std::string edited = manifest;
  edited.replace(edited.find("waves.period=9 s"), 16, "waves.period=8 s");
  writeText(dir / "ok" / "manifest.json", edited);
  const RunResult e = runSeaway("sweep run " + ok);
  EXPECT_EQ(e.status, 2) << e.output;
  EXPECT_NE(e.output.find("does not match the plan"), std::string::npos) << e.output;
  EXPECT_EQ(countResults(dir / "ok"), 0u);
  const RunResult none = runSeaway("sweep status " + (dir / "nothing").string());
  EXPECT_EQ(none.status, 2) << none.output;
  EXPECT_NE(none.output.find("no sweep manifest"), std::string::npos) << none.output;
}

// Monte Carlo seeds: every point once per seed (a seed column), each seed another sea; the
// statistics over the seeds per point.
TEST(CliSweepManifest, SeedsAndTheirStatistics) {
  const fs::path dir = scratch("seeds");
  std::string irregular = kBoxCase;
  irregular.replace(
      irregular.find("{type: regular, height: 2 m, period: 9 s, heading: 90 deg}"),
      std::string("{type: regular, height: 2 m, period: 9 s, heading: 90 deg}").size(),
      "{type: irregular, spectrum: jonswap, hs: 3 m, tp: 9 s, components: 40, "
      "heading: 90 deg}");
  writeText(dir / "box.yaml", irregular);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 100 s}
grid: {damping.roll.linear: [0.05 critical, 0.2 critical]}
seeds: 3
metrics: [roll_deg.rms]
)");
  const RunResult r =
      runSeaway("sweep " + (dir / "sweep.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream table(dir / "out" / "sweep.csv");
  std::string header;
  std::getline(table, header);
  EXPECT_EQ(header.rfind("damping.roll.linear,seed,wave_frequency_rad_s", 0), 0u) << header;
  std::vector<double> rms;
  for (std::string line; std::getline(table, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');)
      cells.push_back(c);
    ASSERT_EQ(cells.size(), 6u) << line;
    EXPECT_EQ(cells[1], std::to_string(rms.size() % 3 + 1)) << line;
    rms.push_back(std::stod(cells[4]));
  }
  ASSERT_EQ(rms.size(), 6u);
  EXPECT_NE(rms[0], rms[1]);  // another seed, another sea
  EXPECT_NE(rms[1], rms[2]);
  std::ifstream stats(dir / "out" / "sweep_stats.csv");
  std::getline(stats, header);
  EXPECT_EQ(header,
            "damping.roll.linear,seeds_done,roll_deg.rms_mean,roll_deg.rms_std,"
            "roll_deg.rms_min,roll_deg.rms_max");
  std::string row;
  std::getline(stats, row);
  std::vector<std::string> cells;
  std::stringstream ss(row);
  for (std::string c; std::getline(ss, c, ',');)
    cells.push_back(c);
  ASSERT_EQ(cells.size(), 6u) << row;
  EXPECT_EQ(cells[1], "3");
  const double mean = (rms[0] + rms[1] + rms[2]) / 3.0;
  EXPECT_REL_NEAR(std::stod(cells[2]), mean, 1e-6);
  double var = 0.0;
  for (int i = 0; i < 3; ++i)
    var += (rms[i] - mean) * (rms[i] - mean);
  EXPECT_REL_NEAR(std::stod(cells[3]), std::sqrt(var / 2.0), 1e-6);
  EXPECT_REL_NEAR(std::stod(cells[4]), std::min({rms[0], rms[1], rms[2]}), 1e-6);
}

// The SLURM engine's script without a cluster: --dry-run prints it and submits nothing; the
// chunk makes the array, --max-parallel its limit, the options pass through; a value with
// shell characters is refused.
TEST(CliSweepManifest, SlurmScriptOfADryRun) {
  const fs::path dir = scratch("dry");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 10 s}
grid: {waves.period: [6 s, 7 s, 8 s, 9 s, 10 s]}
)");
  const std::string out = (dir / "out").string();
  ASSERT_EQ(runSeaway("sweep plan " + (dir / "sweep.yaml").string() + " --out " + out).status, 0);
  const RunResult r = runSeaway("sweep run " + out +
                                " --engine slurm --chunk 2 --max-parallel 2 --partition short "
                                "--time 00:30:00 --mem 2G --account naval --dry-run");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* line :
       {"#SBATCH --array=0-2%2\n", "#SBATCH --partition=short\n", "#SBATCH --time=00:30:00\n",
        "#SBATCH --mem=2G\n", "#SBATCH --account=naval\n", " sweep run-task ",
        "--index \"$SLURM_ARRAY_TASK_ID\" --chunk 2\n"})
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "slurm"));
  // An array no larger than the site allows: the chunk grows to fit.
  const RunResult fit =
      runSeaway("sweep run " + out + " --engine slurm --chunk 1 --max-array 2 --dry-run");
  EXPECT_NE(fit.output.find("#SBATCH --array=0-1\n"), std::string::npos) << fit.output;
  EXPECT_NE(fit.output.find("--chunk 3\n"), std::string::npos) << fit.output;
  // The chunk from a probe of the first case: long tasks take every case in one.
  const RunResult probe =
      runSeaway("sweep run " + out + " --engine slurm --task-minutes 1000 --dry-run");
  EXPECT_NE(probe.output.find("s a case: 5 cases a task"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("#SBATCH --array=0-0\n"), std::string::npos) << probe.output;
  EXPECT_EQ(countResults(dir / "out"), 0u);  // the probe is not a result
  const RunResult bad =
      runSeaway("sweep run " + out + " --engine slurm --chunk 2 --partition 'a;rm' --dry-run");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--partition"), std::string::npos) << bad.output;
  // No SLURM here (sbatch not on the PATH): a clear error, nothing submitted or run.
  const RunResult noSlurm = runCommand("PATH=/nonexistent " + std::string(SEAWAY_CLI) +
                                       " sweep run " + out + " --engine slurm --chunk 2");
  EXPECT_EQ(noSlurm.status, 2) << noSlurm.output;
  EXPECT_NE(noSlurm.output.find("sbatch is not available"), std::string::npos) << noSlurm.output;
  EXPECT_EQ(countResults(dir / "out"), 0u);
  const RunResult engine = runSeaway("sweep run " + out + " --engine pbs");
  EXPECT_EQ(engine.status, 2) << engine.output;
}

}  // namespace
}  // namespace seaway::test
