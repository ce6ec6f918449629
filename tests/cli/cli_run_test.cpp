// The run, roll-decay and sweep subcommands through the real executable.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("seaway_cli_run_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const char* const kBoxCase = kBeamSeasBox;

TEST(CliRun, WritesTimeSeriesAndSummary) {
  const fs::path dir = scratch("ok");
  writeText(dir / "box.yaml", kBoxCase);
  const RunResult r = runSeaway("run " + (dir / "box.yaml").string() + " --out " +
                                (dir / "out").string() + " --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = readText(dir / "out" / "timeseries.csv");
  EXPECT_EQ(csv.rfind("time_s,surge_m,sway_m,heave_m,roll_deg,pitch_deg,yaw_deg,"
                      "wave_elevation_m",
                      0),
            0u);
  const std::string json = readText(dir / "out" / "summary.json");
  for (const char* key : {"max_abs_roll_deg", "rms_roll_deg", "max_abs_pitch_deg",
                          "simulated_time_s", "wall_time_s", "realtime_factor", "stop_reason"}) {
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
  }
  EXPECT_NE(json.find("\"stop_reason\": \"completed\""), std::string::npos);
  // Beam seas on a box: it rolls.
  EXPECT_EQ(json.find("\"max_abs_roll_deg\": 0,"), std::string::npos);
}

// --stats-from leaves the start out of the statistics: a box let go at 15 deg of heel in calm
// water has that heel as its largest roll over the whole run, and much less after 40 s (the
// free decay at 0.05 of critical damping); significant_roll_deg is twice the standard
// deviation of roll. A start outside the run is bad input naming --stats-from.
TEST(CliRun, StatsFromLeavesTheStartOutOfTheStatistics) {
  const fs::path dir = scratch("stats_from");
  std::string yaml = kBoxCase;
  const std::string waves = "waves: {type: regular, height: 2 m, period: 9 s, heading: 90 deg}";
  yaml.replace(yaml.find(waves), waves.size(), "waves: calm");
  yaml.replace(yaml.find("  kg: 6 m"), 9, "  kg: 6 m\n  initial: {roll: 15 deg}");
  writeText(dir / "box.yaml", yaml);
  auto maxRoll = [&](const std::string& extra, const std::string& out) {
    const RunResult r = runSeaway("run " + (dir / "box.yaml").string() + " --out " +
                                  (dir / out).string() + " --quiet " + extra);
    EXPECT_EQ(r.status, 0) << r.output;
    const std::string json = readText(dir / out / "summary.json");
    const auto at = json.find("\"max_abs_roll_deg\": ");
    EXPECT_NE(json.find("\"significant_roll_deg\": "), std::string::npos);
    return at == std::string::npos ? -1.0 : std::stod(json.substr(at + 20));
  };
  const double all = maxRoll("", "all");
  const double late = maxRoll("--stats-from 40s", "late");
  EXPECT_NEAR(all, 15.0, 0.2);
  EXPECT_GT(late, 0.0);
  EXPECT_LT(late, 0.6 * all);
  EXPECT_NE(readText(dir / "late" / "summary.json").find("\"stats_from_s\": 40"),
            std::string::npos);
  const RunResult bad = runSeaway("run " + (dir / "box.yaml").string() + " --out " +
                                  (dir / "bad").string() + " --stats-from 90s");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--stats-from"), std::string::npos) << bad.output;
}

// --threads: the body-nonlinear pressure integration and wave kernel on two threads write the
// same time series, byte for byte, as on one; a count out of range is bad input.
TEST(CliRun, ThreadsDoNotChangeTheResult) {
  const fs::path dir = scratch("threads");
  std::string yaml = kBoxCase;
  yaml.replace(yaml.find("body-linear"), 11, "body-nonlinear-fk");
  yaml.replace(yaml.find("60 s"), 4, "20 s");
  yaml.replace(yaml.find("type: regular, height: 2 m, period: 9 s"), 39,
               "type: irregular, spectrum: jonswap, hs: 3 m, tp: 9 s, components: 80");
  writeText(dir / "box.yaml", yaml);
  for (const char* n : {"1", "2"}) {
    const RunResult r = runSeaway("run " + (dir / "box.yaml").string() + " --out " +
                                  (dir / n).string() + " --quiet --threads " + n);
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const std::string one = readText(dir / "1" / "timeseries.csv");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(one, readText(dir / "2" / "timeseries.csv"));
  const RunResult bad = runSeaway("run " + (dir / "box.yaml").string() + " --out " +
                                  (dir / "bad").string() + " --threads 0");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("--threads"), std::string::npos) << bad.output;
}

TEST(CliRun, BadInputExitsWith2AndKeepsEarlierResults) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir / "out");
  writeText(dir / "out" / "timeseries.csv", "earlier result\n");
  std::string yaml = kBoxCase;
  yaml.replace(yaml.find("kg: 6 m"), 7, "kg: six");
  writeText(dir / "bad.yaml", yaml);
  const RunResult r =
      runSeaway("run " + (dir / "bad.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ship.kg"), std::string::npos) << r.output;
  EXPECT_EQ(readText(dir / "out" / "timeseries.csv"), "earlier result\n");
  // An unknown --set key and a missing file are bad input too.
  writeText(dir / "box.yaml", kBoxCase);
  EXPECT_EQ(runSeaway("run " + (dir / "box.yaml").string() + " --set ship.colour=red").status, 2);
  EXPECT_EQ(runSeaway("run " + (dir / "missing.yaml").string()).status, 2);
}

TEST(CliRollDecay, SimulatedDecayFitsBackTheDampingRatio) {
  const fs::path dir = scratch("decay");
  std::string yaml = kBoxCase;
  yaml.replace(yaml.find("dofs: [sway, heave, roll, pitch]"), 32, "dofs: [roll]");
  yaml.replace(yaml.find("duration: 60 s"), 14, "duration: 120 s");
  writeText(dir / "box.yaml", yaml);
  const RunResult sim = runSeaway("roll-decay simulate " + (dir / "box.yaml").string() +
                                  " --roll 8deg --out " + (dir / "decay.csv").string());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const RunResult fit =
      runSeaway("roll-decay fit " + (dir / "decay.csv").string() + " --model linear --json");
  ASSERT_EQ(fit.status, 0) << fit.output;
  const auto pos = fit.output.find("\"zeta\":");
  ASSERT_NE(pos, std::string::npos) << fit.output;
  const double zeta = std::stod(fit.output.substr(pos + 7));
  EXPECT_REL_NEAR(zeta, 0.05, 0.01);
}

TEST(CliSweep, WritesOneRowPerPoint) {
  const fs::path dir = scratch("sweep");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 20 s}
grid:
  waves.period: [7 s, 9 s, 11 s]
metrics: [max_abs_roll_deg, heave_m.std]
)");
  const RunResult r = runSeaway("sweep " + (dir / "sweep.yaml").string() + " --jobs 2 --out " +
                                (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string csv = readText(dir / "out" / "sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_NE(csv.find("waves.period,wave_frequency_rad_s,encounter_frequency_rad_s,"
                     "max_abs_roll_deg,heave_m.std,stop_reason"),
            std::string::npos)
      << csv;
}

// A baseline point: each row's reduction against the row with the same period and the
// baseline's damping. The box in beam seas with 5 times the roll damping rolls less, so its
// reduction is positive, the baseline rows' reductions are 0, and the columns follow the
// metrics. A baseline key that is not a grid key is bad input naming it.
TEST(CliSweep, ReductionColumnsAgainstTheBaselinePoint) {
  const fs::path dir = scratch("sweep_baseline");
  writeText(dir / "box.yaml", kBoxCase);
  writeText(dir / "sweep.yaml", R"(case: box.yaml
set: {simulation.duration: 30 s}
grid:
  waves.period: [8 s, 10 s]
  damping.roll.linear: [0.05 critical, 0.25 critical]
baseline: {damping.roll.linear: 0.05 critical}
metrics: [max_abs_roll_deg, roll_deg.std]
)");
  const RunResult r = runSeaway("sweep " + (dir / "sweep.yaml").string() + " --jobs 2 --out " +
                                (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "out" / "sweep.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_NE(header.find("max_abs_roll_deg,roll_deg.std,max_abs_roll_deg_reduction_pct,"
                        "roll_deg.std_reduction_pct,stop_reason"),
            std::string::npos)
      << header;
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    // period, damping, wave and encounter frequency, 2 metrics, 2 reductions, stop reason
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');)
      cells.push_back(c);
    ASSERT_EQ(cells.size(), 9u) << line;
    const double reduction = std::stod(cells[6]);
    if (cells[1] == "\"0.05 critical\"")
      EXPECT_NEAR(reduction, 0.0, 1e-9) << line;
    else
      EXPECT_GT(reduction, 10.0) << line;
  }
  EXPECT_EQ(rows, 4);
  writeText(dir / "bad.yaml", R"(case: box.yaml
grid: {waves.period: [8 s]}
baseline: {ship.speed: 0 kn}
)");
  const RunResult bad =
      runSeaway("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("bad.yaml:3"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("not one"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace seaway::test
