// The SLURM engine of seaway sweep on a real one-node cluster (Debian's slurmctld, slurmd and
// munge, started by tests/cluster/slurm.sh as a ctest fixture): an array job's merged table
// equals the local engine's byte for byte; a task killed mid-case (kill -9 of its process) and
// a job cancelled (scancel) leave no partial result taken as done, and the resubmission
// computes exactly the missing cases.

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <thread>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(SEAWAY_BINARY_DIR) / "cluster-scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::size_t countFiles(const fs::path& dir, const std::string& ext) {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec))
    n += f.path().extension() == ext;
  return n;
}

long countBefore(const std::string& output, const std::string& word) {
  const std::regex re("([0-9]+) " + word);
  std::smatch m;
  return std::regex_search(output, m, re) ? std::stol(m[1]) : -1;
}

// The cluster's environment (SLURM_CONF) before each command, or skip when it is not running
// (the fixture exits 77 where SLURM is not installed).
std::string clusterEnv() {
  const fs::path env = fs::path(SEAWAY_SLURM_DIR) / "env";
  return fs::exists(env) ? ". " + env.string() + " && " : std::string();
}

RunResult inCluster(const std::string& command) {
  return runCommand("bash -c '" + clusterEnv() + command + "'");
}

const char* const kBoxCase = kBeamSeasBox;

void writeSweep(const fs::path& dir, const std::string& duration, int cases) {
  writeText(dir / "box.yaml", kBoxCase);
  std::string periods;
  for (int i = 0; i < cases; ++i)
    periods += (i ? ", " : "") + std::to_string(6 + i) + " s";
  writeText(dir / "sweep.yaml", "case: box.yaml\nset: {simulation.duration: " + duration +
                                    "}\ngrid: {waves.period: [" + periods +
                                    "]}\nmetrics: [max_abs_roll_deg, roll_deg.rms]\n");
}

std::string seaway() {
  return std::string(SEAWAY_CLI);
}

TEST(SlurmSweep, ArrayJobEqualsTheLocalEngine) {
  if (clusterEnv().empty())
    GTEST_SKIP() << "no cluster (tests/cluster/slurm.sh start did not run)";
  const fs::path dir = scratch("equal");
  writeSweep(dir, "1000 s", 6);
  const std::string sweep = (dir / "sweep.yaml").string();
  const RunResult local =
      runCommand(seaway() + " sweep " + sweep + " --jobs 2 --out " + (dir / "local").string());
  ASSERT_EQ(local.status, 0) << local.output;
  const std::string out = (dir / "slurm").string();
  ASSERT_EQ(runCommand(seaway() + " sweep plan " + sweep + " --out " + out).status, 0);
  const auto start = std::chrono::steady_clock::now();
  const RunResult job =
      inCluster(seaway() + " sweep run " + out + " --engine slurm --chunk 2 --wait");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(job.status, 0) << job.output;
  EXPECT_NE(job.output.find("3 array tasks of 2 cases"), std::string::npos) << job.output;
  EXPECT_NE(job.output.find("6 done, 0 failed, 0 missing"), std::string::npos) << job.output;
  std::cout << "the array job of 3 tasks (6 cases) took " << seconds
            << " s from submission to its end\n";
  ASSERT_EQ(runCommand(seaway() + " sweep merge " + out).status, 0);
  EXPECT_EQ(readText(dir / "slurm" / "sweep.csv"), readText(dir / "local" / "sweep.csv"));
  // Every task logged what it ran.
  EXPECT_EQ(countFiles(dir / "slurm" / "slurm", ".out"), 3u);
}

TEST(SlurmSweep, KilledTaskAndCancelledJobThenResubmission) {
  if (clusterEnv().empty())
    GTEST_SKIP() << "no cluster (tests/cluster/slurm.sh start did not run)";
  const fs::path dir = scratch("faults");
  writeSweep(dir, "4000 s", 8);
  const std::string sweep = (dir / "sweep.yaml").string();
  const std::string out = (dir / "slurm").string();
  ASSERT_EQ(runCommand(seaway() + " sweep plan " + sweep + " --out " + out).status, 0);
  // One task at a time, two cases each.
  const RunResult job =
      inCluster(seaway() + " sweep run " + out + " --engine slurm --chunk 2 --max-parallel 1");
  ASSERT_EQ(job.status, 0) << job.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(job.output, m, std::regex("job ([0-9]+):"))) << job.output;
  const std::string id = m[1];
  const fs::path results = dir / "slurm" / "results";
  const fs::path running = dir / "slurm" / "running";
  // The first case's lock names the task's process: kill -9 it in the middle of the case.
  long victim = 0;
  for (int i = 0; i < 6000 && victim == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(running, ec)) {
      std::ifstream lock(f.path());
      std::string host;
      long pid = 0;
      if (lock >> host >> pid && pid > 0)
        victim = pid;
    }
  }
  ASSERT_GT(victim, 0) << "no task started";
  ASSERT_EQ(::kill(static_cast<pid_t>(victim), SIGKILL), 0);
  // The next task runs; when it has written a result and started another case, cancel the job.
  bool cancelled = false;
  for (int i = 0; i < 6000 && !cancelled; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::error_code ec;
    if (countFiles(results, ".json") >= 1 && !fs::is_empty(running, ec)) {
      ASSERT_EQ(inCluster("scancel " + id).status, 0);
      cancelled = true;
    }
  }
  ASSERT_TRUE(cancelled);
  for (int i = 0; i < 600; ++i) {
    if (inCluster("squeue -h -j " + id).output.find(id) == std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::size_t done = countFiles(results, ".json");
  ASSERT_GE(done, 1u);
  ASSERT_LT(done, 8u);
  // Every result there is whole (none was taken from a partial file), the rest are missing.
  const RunResult status = runCommand(seaway() + " sweep status " + out);
  EXPECT_NE(status.output.find(std::to_string(done) + " done, 0 failed, 0 running, " +
                               std::to_string(8 - done) + " missing"),
            std::string::npos)
      << status.output;
  const RunResult again =
      inCluster(seaway() + " sweep run " + out + " --engine slurm --chunk 2 --wait");
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_EQ(countBefore(again.output, "cases\\) ->"), static_cast<long>(8 - done)) << again.output;
  EXPECT_NE(again.output.find("8 done, 0 failed, 0 missing"), std::string::npos) << again.output;
  ASSERT_EQ(runCommand(seaway() + " sweep merge " + out).status, 0);
  const RunResult local =
      runCommand(seaway() + " sweep " + sweep + " --jobs 2 --out " + (dir / "local").string());
  ASSERT_EQ(local.status, 0) << local.output;
  EXPECT_EQ(readText(dir / "slurm" / "sweep.csv"), readText(dir / "local" / "sweep.csv"));
}

}  // namespace
}  // namespace seaway::test
