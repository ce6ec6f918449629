// A 3-hour irregular-sea run completes with flat memory: the time series is streamed to a file
// and the statistics are running sums, so resident memory does not grow with the run length.

#include <unistd.h>

#include <string>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// Resident set size of this process in bytes (Linux /proc).
long residentBytes() {
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f)
    return 0;
  if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    resident = 0;
  std::fclose(f);
  return resident * sysconf(_SC_PAGESIZE);
}

TEST(LongRun, ThreeHourIrregularSeaRunHasFlatMemory) {
  const char* yaml = R"(
ship:
  hull: {generate: "s175:15.4", panels: 400}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
waves: {type: irregular, spectrum: jonswap, hs: 5 m, tp: 12 s, gamma: 3.3, heading: 150 deg,
        components: 100, seed: 3}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1e6, 1.5e7, 2.5e7, 4e8, 3.5e10, 3.5e10]}
  damping: {diagonal: [0, 1e6, 2e7, 0, 2.5e10, 2e10]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 3 h, dt: 0.1 s, dofs: [heave, roll, pitch], wave_ramp: 60 s}
output: {every: 0.5 s}
)";
  const Case c = parseCase(yaml, "long.yaml");
  build::Run run(c);
  const auto path = std::filesystem::temp_directory_path() /
                    ("seaway_long_run_" + std::to_string(::getpid()) + ".csv");
  std::ofstream out(path);
  build::CsvRecorder rec(out);
  long rssEarly = 0, rssLate = 0;
  build::RunOptions opt;
  opt.progressInterval = 0.0;
  opt.progress = [&](double t, double) {
    if (rssEarly == 0 && t > 1800.0)
      rssEarly = residentBytes();
    rssLate = residentBytes();
  };
  const auto s = run.execute(rec, opt);
  out.close();
  EXPECT_EQ(s.reason, dynamics::StopReason::kCompleted) << s.message;
  EXPECT_NEAR(s.simulatedTime, 10800.0, 1e-6);
  ASSERT_GT(rssEarly, 0);
  // The record of 21,600 rows is on disk, not in memory: growth after the first half hour
  // stays under 1 MB.
  EXPECT_LT(rssLate - rssEarly, 1 << 20) << "early " << rssEarly << " late " << rssLate;
  EXPECT_GT(std::filesystem::file_size(path), 21600u * 50u);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace seaway
