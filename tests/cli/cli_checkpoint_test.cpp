// seaway run --checkpoint-every / --resume: a run killed with SIGKILL after a checkpoint and
// resumed writes the timeseries.csv of an uninterrupted run, byte for byte; a resume with
// other --set values is refused (exit 2).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const std::string kCase =
    std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/s175_beam_seas_tank_active.yaml";

class CliCheckpoint : public ScratchFolderTest {};

TEST_F(CliCheckpoint, KilledAndResumedRunWritesTheUninterruptedRecord) {
  const std::string sets = " --set simulation.duration=300 --set ship.hull.panels=600";
  const RunResult whole = runSeaway("run " + kCase + " --quiet" + sets + " --out " + path("whole"));
  ASSERT_EQ(whole.status, 0) << whole.output;
  // Started in the background, killed once its first checkpoint is on disk (or it ends: then
  // the resume starts from its last checkpoint, which is as good a test).
  const std::string cmd = std::string(SEAWAY_CLI) + " run " + kCase + " --quiet" + sets +
                          " --checkpoint-every 60 --out " + path("cut") + " > " + path("cut.log") +
                          " 2>&1 & echo $!";
  const RunResult started = runCommand(cmd);
  const std::string pid = started.output.substr(0, started.output.find('\n'));
  ASSERT_FALSE(pid.empty());
  const auto checkpoint = std::filesystem::path(path("cut")) / "checkpoint.bin";
  for (int i = 0; i < 3000 && !std::filesystem::exists(checkpoint); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  runCommand("kill -9 " + pid);
  runCommand("while kill -0 " + pid + " 2>/dev/null; do sleep 0.01; done");
  ASSERT_TRUE(std::filesystem::exists(checkpoint));
  const RunResult resumed = runSeaway("run " + kCase + " --quiet" + sets + " --resume " +
                                      checkpoint.string() + " --out " + path("resumed"));
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_EQ(readText(path("resumed/timeseries.csv")), readText(path("whole/timeseries.csv")));
  // Other --set values: another case; refused.
  const RunResult other =
      runSeaway("run " + kCase + " --quiet" + sets + " --set waves.height=2 --resume " +
                checkpoint.string() + " --out " + path("other"));
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("another case"), std::string::npos) << other.output;
}

}  // namespace
}  // namespace seaway::test
