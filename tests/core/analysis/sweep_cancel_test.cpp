// A sweep cancelled from another thread (the studio's Cancel): the running points stop at their
// next step, the others do not start, and none of them reports statistics of a part of a run:
// their metric cells are empty and their stop reason says "cancelled". Under ThreadSanitizer
// (bash packaging/bootstrap.sh tsan) this is also a race check of the sweep's workers.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "seaway/analysis/sweep.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

class SweepCancel : public test::ScratchFolderTest {};

TEST_F(SweepCancel, StopsEveryPointAndReportsNoStatistics) {
  const std::string file = path("long_sweep.yaml");
  {
    std::ofstream out(file);
    out << "case: " << test::sourcePath("resources/cases/stabilisers_s175_fins.yaml") << "\n"
        << "set: {simulation.duration: 100000 s, ship.hull.panels: 300}\n"
        << "grid:\n  control.roll_stabiliser.mode: [no_fins, active_fins, fixed_fins, rudder]\n";
  }
  const SweepSpec spec = loadSweep(file);
  std::atomic<bool> cancel{false};
  std::atomic<int> reported{0};
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  const auto points = runSweep(
      spec, 2, [&](int, int) { ++reported; }, &cancel);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  canceller.join();
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(reported.load(), 4);
  for (const SweepPoint& p : points) {
    EXPECT_TRUE(p.error.empty()) << p.error;
    EXPECT_EQ(p.summary.reason, dynamics::StopReason::kCancelled);
    EXPECT_TRUE(p.summary.stats.empty());
    EXPECT_LT(p.summary.simulatedTime, 100000.0);
  }
  // 100000 s of four runs take hours; the cancel ends the sweep (bound generous for slow or
  // sanitized builds: this checks that it stops, not how fast).
  EXPECT_LT(wall, 600.0);
  std::ostringstream csv;
  writeSweepCsv(csv, spec, points);
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  int rows = 0;
  while (std::getline(lines, row)) {
    ++rows;
    const auto cells = test::splitCsvLine(row);
    ASSERT_EQ(cells.size(), 7u) << row;  // mode, 2 frequencies, 3 metrics, stop reason
    for (std::size_t k = 3; k < 6; ++k)
      EXPECT_TRUE(cells[k].empty()) << row;
    EXPECT_EQ(cells[6], "cancelled") << row;
  }
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace seaway::analysis
