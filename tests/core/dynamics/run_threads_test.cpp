// Runs in threads, as the sweep's parallel jobs and the studio's run worker use them: runs of
// one case built and stepped in parallel give the serial run's numbers (no shared state
// between them: caches, tables and statics are safe to share), and a run in a worker thread
// stops when another thread raises its cancel flag, as the studio's Cancel does. Under
// ThreadSanitizer (bash packaging/bootstrap.sh tsan) these are the core's race checks.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const char* const kCase = "resources/cases/stabilisers_s175_fins.yaml";

std::vector<std::vector<double>> runRows(const std::vector<std::string>& overrides) {
  const Case c = loadCase(test::sourcePath(kCase), overrides);
  build::Run run(c);
  build::MemoryRecorder recorder;
  const build::RunSummary s = run.execute(recorder);
  EXPECT_EQ(s.reason, dynamics::StopReason::kCompleted) << s.message;
  return recorder.rows();
}

TEST(RunThreads, ParallelRunsGiveTheSerialRunsNumbers) {
  const std::vector<std::string> a = {"simulation.duration=30 s", "ship.hull.panels=300",
                                      "control.roll_stabiliser.mode=active_fins"};
  const std::vector<std::string> b = {"simulation.duration=30 s", "ship.hull.panels=300",
                                      "control.roll_stabiliser.mode=no_fins"};
  const auto serialA = runRows(a);
  const auto serialB = runRows(b);
  ASSERT_GT(serialA.size(), 10u);
  std::vector<std::vector<double>> parallel[4];
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { parallel[i] = runRows(i % 2 == 0 ? a : b); });
  for (auto& t : threads)
    t.join();
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(parallel[i], i % 2 == 0 ? serialA : serialB) << "thread " << i;
  // The two cases differ (the fins act), so equal rows are not a trivial agreement.
  EXPECT_NE(serialA, serialB);
}

TEST(RunThreads, CancelFromAnotherThreadStopsTheRun) {
  const Case c =
      loadCase(test::sourcePath(kCase), {"simulation.duration=100000 s", "ship.hull.panels=300"});
  std::atomic<bool> cancel{false};
  std::atomic<double> reached{0.0};
  build::RunSummary summary;
  std::thread worker([&] {
    build::Run run(c);
    build::MemoryRecorder recorder;
    build::RunOptions options;
    options.cancel = &cancel;
    options.progressInterval = 0.01;
    options.progress = [&](double t, double) { reached = t; };
    summary = run.execute(recorder, options);
  });
  const auto start = std::chrono::steady_clock::now();
  while (reached.load() <= 0.0 &&
         std::chrono::steady_clock::now() - start < std::chrono::minutes(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  cancel = true;
  worker.join();
  EXPECT_GT(reached.load(), 0.0);
  EXPECT_EQ(summary.reason, dynamics::StopReason::kCancelled) << summary.message;
  EXPECT_LT(summary.simulatedTime, 100000.0);
}

}  // namespace
}  // namespace seaway
