// seaway assess through the real executable: the S175 (panel-method coefficients) over a small
// made-up scatter diagram at two headings. Each limiting Hs is where the response reaches its
// limit: seaway spectral in that sea (Hs = the limiting height, Tp from Tz) gives the limit as its
// RMS; the operable share is the diagram's probability below the limiting heights, summed here
// from the two tables.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "seaway/analysis/operability.h"
#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

const char* kShip = R"(name: s175_assess
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: irregular, spectrum: jonswap, hs: 2 m, tp: 11 s, heading: 150 deg}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 100 s, dt: 0.05 s, dofs: [sway, heave, roll, pitch]}
)";

std::vector<std::vector<std::string>> readCsv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');)
      cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(CliAssess, LimitingHeightsAndTheOperableShare) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_assess_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeText(dir / "s175.yaml", kShip);
  // Hs 1, 3, 5 m x Tz 6, 8, 10 s; counts (normalised by the reader).
  writeText(dir / "scatter.csv",
            "# made up for this test\nhs_m\\tz_s,6,8,10\n1,10,20,10\n3,5,30,15\n5,0,5,5\n");
  writeText(dir / "assess.yaml", R"(case: s175.yaml
scatter: scatter.csv
speeds: [0 kn]
headings: [90 deg, 150 deg]
points: {bridge: [-60 m, 0 m, 20 m]}
criteria: {roll_deg: 1.0, bridge_vertical_acceleration_m_s2: 0.3}
)");
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string out = (dir / "out").string();
  const RunResult r = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "assess.yaml").string() +
                                 " --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const auto limits = readCsv(dir / "out" / "limiting_hs.csv");
  ASSERT_EQ(limits.size(), 1u + 2 * 3);
  EXPECT_EQ(limits[0].front(), "speed_kn");
  // Heading 150 deg, Tz 8 s: spectral at the roll's limiting height gives RMS roll 1.0 deg.
  const auto& row = limits[5];
  ASSERT_EQ(row[1], "150");
  ASSERT_EQ(row[2], "8");
  const double hs = std::stod(row[3]);
  const double tp = analysis::peakPeriodForTz(waves::SpectrumType::kJonswap, 3.3, 8.0);
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << cache << SEAWAY_CLI << " spectral " << (dir / "s175.yaml").string()
      << " --frequencies 1000 --json --set waves.heading=150deg --set waves.hs=" << hs
      << " --set waves.tp=" << tp << " --point bridge=-60,0,20";
  const RunResult check = runCommand(cmd.str());
  ASSERT_EQ(check.status, 0) << check.output;
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(check.output, m, std::regex("\"roll_deg\": \\{\"rms\": ([0-9.eE+-]+)")))
      << check.output;
  EXPECT_NEAR(std::stod(m[1]), 1.0, 1e-4) << check.output;
  // The operable share from the two tables.
  const double p[3][3] = {{10, 20, 10}, {5, 30, 15}, {0, 5, 5}};
  const double hsClass[3] = {1, 3, 5};
  const auto share = readCsv(dir / "out" / "operability.csv");
  ASSERT_EQ(share.size(), 3u);
  for (int h = 0; h < 2; ++h) {
    double roll = 0.0, all = 0.0;
    for (int j = 0; j < 3; ++j) {
      const auto& l = limits[1 + 3 * h + j];
      for (int i = 0; i < 3; ++i) {
        roll += hsClass[i] <= std::stod(l[3]) ? p[i][j] / 100.0 : 0.0;
        all += hsClass[i] <= std::stod(l[5]) ? p[i][j] / 100.0 : 0.0;
      }
    }
    EXPECT_NEAR(std::stod(share[1 + h][2]), 100.0 * roll, 1e-4) << h;
    EXPECT_NEAR(std::stod(share[1 + h][4]), 100.0 * all, 1e-4) << h;
  }
  // Beam seas roll more: less operable by roll than at 150 deg.
  EXPECT_LE(std::stod(share[1][2]), std::stod(share[2][2]));
  // Bad input: a criterion on a response that does not exist; a damaged scatter diagram.
  writeText(dir / "bad.yaml", R"(case: s175.yaml
scatter: scatter.csv
speeds: [0 kn]
headings: [90 deg]
criteria: {rol_deg: 1.0}
)");
  const RunResult bad = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "bad.yaml").string() +
                                   " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("no response 'rol_deg'"), std::string::npos) << bad.output;
  writeText(dir / "scatter.csv", "hs_m\\tz_s,6,8\n1,1,-1\n");
  const RunResult damaged = runCommand(cache + SEAWAY_CLI + " assess " +
                                       (dir / "assess.yaml").string() + " --out " + out);
  EXPECT_EQ(damaged.status, 2) << damaged.output;
  EXPECT_NE(damaged.output.find("scatter.csv:2"), std::string::npos) << damaged.output;
}

// The crew criteria of an assessment: at each one's limiting height, seaway spectral in that sea
// gives the limit: the two-hour motion sickness dose and incidence at the bridge, and Rice's
// tipping rate from the container's lateral force (its RMS and Tz) for the coefficient given.
TEST(CliAssess, CrewCriteriaHoldAtTheirLimitingHeights) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_assess_crew_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeText(dir / "s175.yaml", kShip);
  writeText(dir / "scatter.csv", "# made up for this test\nhs_m\\tz_s,8\n1,10\n3,5\n5,1\n");
  writeText(dir / "assess.yaml", R"(case: s175.yaml
scatter: scatter.csv
speeds: [0 kn]
headings: [150 deg]
points: {bridge: [-60 m, 0 m, 20 m], box: [40 m, -12 m, 15 m]}
criteria:
  bridge_msi_pct: 5
  bridge_msdv: {limit: 20, hours: 2}
  box_mii_per_min: {limit: 0.5, tipping: 0.05}
)");
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const RunResult r = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "assess.yaml").string() +
                                 " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto limits = readCsv(dir / "out" / "limiting_hs.csv");
  ASSERT_EQ(limits.size(), 2u);
  ASSERT_EQ(limits[0].size(), 7u);
  EXPECT_EQ(limits[0][3], "bridge_msi_pct_hs_m");
  EXPECT_EQ(limits[0][5], "box_mii_per_min_hs_m");
  const double tp = analysis::peakPeriodForTz(waves::SpectrumType::kJonswap, 3.3, 8.0);
  auto spectral = [&](double hs) {
    std::ostringstream cmd;
    cmd.precision(17);
    cmd << cache << SEAWAY_CLI << " spectral " << (dir / "s175.yaml").string()
        << " --frequencies 1000 --json --set waves.heading=150deg --set waves.hs=" << hs
        << " --set waves.tp=" << tp << " --point bridge=-60,0,20 --point box=40,-12,15";
    const RunResult check = runCommand(cmd.str());
    EXPECT_EQ(check.status, 0) << check.output;
    return check.output;
  };
  auto field = [](const std::string& json, const std::string& channel, const std::string& key) {
    std::smatch m;
    const std::regex re("\"" + channel + "\": \\{[^}]*\"" + key + "\": ([-+0-9.eE]+)");
    return std::regex_search(json, m, re) ? std::stod(m[1]) : std::nan("");
  };
  const std::string atMsi = spectral(std::stod(limits[1][3]));
  EXPECT_NEAR(field(atMsi, "bridge_vertical_acceleration_m_s2", "msi_2h_pct"), 5.0, 1e-3);
  const std::string atMsdv = spectral(std::stod(limits[1][4]));
  EXPECT_NEAR(field(atMsdv, "bridge_vertical_acceleration_m_s2", "msdv_2h"), 20.0, 1e-3);
  const std::string atMii = spectral(std::stod(limits[1][5]));
  const double rms = field(atMii, "box_lateral_acceleration_m_s2", "rms");
  const double tz = field(atMii, "box_lateral_acceleration_m_s2", "tz_s");
  const double level = 0.05 * 9.80665;
  EXPECT_NEAR(60.0 * 2.0 / tz * std::exp(-level * level / (2.0 * rms * rms)), 0.5, 1e-4);
  // The overall limit is the least of the three.
  const double least =
      std::min({std::stod(limits[1][3]), std::stod(limits[1][4]), std::stod(limits[1][5])});
  EXPECT_DOUBLE_EQ(std::stod(limits[1][6]), least);
  // Bad crew criteria, named by line: no tipping coefficient; an incidence of 100 %.
  for (const char* bad : {"  box_mii_per_min: 1\n", "  bridge_msi_pct: 100\n",
                          "  bridge_msdv: {limit: 20, hour: 2}\n"}) {
    writeText(dir / "bad.yaml", std::string(R"(case: s175.yaml
scatter: scatter.csv
speeds: [0 kn]
headings: [150 deg]
points: {bridge: [-60 m, 0 m, 20 m], box: [40 m, -12 m, 15 m]}
criteria:
)") + bad);
    const RunResult b = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "bad.yaml").string() +
                                   " --out " + (dir / "bad").string());
    EXPECT_EQ(b.status, 2) << bad << b.output;
    EXPECT_NE(b.output.find("bad.yaml:7"), std::string::npos) << bad << b.output;
  }
}

// A fresh folder with the ship (s175.yaml) and the same with three times its roll damping
// (s175_damped.yaml).
fs::path twoVariants(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_assess_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeText(dir / "s175.yaml", kShip);
  std::string damped = kShip;
  damped.replace(damped.find("linear: 0.05 critical"), 21, "linear: 0.15 critical");
  writeText(dir / "s175_damped.yaml", damped);
  return dir;
}

// Variants of one assessment (cases:): their rows in the tables under a variant column, and the
// report's one table of the overall operable share with each variant's gain over the first,
// the same numbers as operability.csv. The second variant is the ship with more roll damping:
// never less operable by roll.
TEST(CliAssess, VariantsInOneReport) {
  const fs::path dir = twoVariants("variants");
  writeText(dir / "scatter.csv",
            "# made up for this test\nhs_m\\tz_s,6,8,10\n1,10,20,10\n3,5,30,15\n5,0,5,5\n");
  writeText(dir / "assess.yaml", R"(cases: {bare: s175.yaml, damped: s175_damped.yaml}
scatter: scatter.csv
speeds: [0 kn]
headings: [90 deg, 150 deg]
criteria: {roll_deg: 1.0}
)");
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const RunResult r = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "assess.yaml").string() +
                                 " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const auto share = readCsv(dir / "out" / "operability.csv");
  ASSERT_EQ(share.size(), 5u);
  EXPECT_EQ(share[0][0], "variant");
  EXPECT_EQ(share[1][0], "bare");
  EXPECT_EQ(share[3][0], "damped");
  EXPECT_EQ(readCsv(dir / "out" / "limiting_hs.csv").size(), 1u + 2 * 2 * 3);
  const std::string report = fileText((dir / "out" / "report.md").string());
  for (int h = 0; h < 2; ++h) {
    const double bare = std::stod(share[1 + h][4]), more = std::stod(share[3 + h][4]);
    EXPECT_GE(more, bare) << h;
    // "| 0 | 90 | bare | damped | damped - bare |" with the numbers to 4 digits.
    std::ostringstream row;
    row << std::setprecision(4) << "| 0 | " << share[1 + h][2] << " | " << bare << " | " << more
        << " | " << std::showpos << more - bare << " |";
    EXPECT_NE(report.find(row.str()), std::string::npos) << row.str() << "\n" << report;
  }
  EXPECT_NE(report.find("made up for this test"), std::string::npos) << report;
  const std::string json = fileText((dir / "out" / "report.json").string());
  EXPECT_NE(json.find("\"name\": \"damped\""), std::string::npos) << json;
  // Both case: and cases:, or neither, is bad input naming the file.
  writeText(dir / "both.yaml",
            "case: s175.yaml\ncases: {a: s175.yaml}\nscatter: scatter.csv\n"
            "speeds: [0 kn]\nheadings: [90 deg]\ncriteria: {roll_deg: 1}\n");
  const RunResult both = runCommand(cache + SEAWAY_CLI + " assess " + (dir / "both.yaml").string() +
                                    " --out " + (dir / "bad").string());
  EXPECT_EQ(both.status, 2) << both.output;
  EXPECT_NE(both.output.find("both.yaml"), std::string::npos) << both.output;
}

// The time domain's check (--time): two variants in one condition, 3 seeds of 1,000 s. The roll
// RMS of the simulation against the frequency domain's at the same sea state (this ship is
// body-linear: the two agree, within the seeds' sampling); the runs' records are kept and a
// second call reads them back (no run), one record removed (a kill before it was written) or
// damaged is run again, and the table comes out byte for byte the same.
TEST(CliAssess, TimeDomainConditionsResumeToTheSameTable) {
  const fs::path dir = twoVariants("time");
  writeText(dir / "time.yaml", R"(cases: {bare: s175.yaml, damped: s175_damped.yaml}
conditions: [{speed: 0 kn, heading: 120 deg, hs: 2 m, tz: 8 s}]
seeds: 3
duration: 1000 s
transient: 100 s
points: {bridge: [-60 m, 0 m, 20 m]}
criteria:
  roll_deg: 1.0
  bridge_msdv: {limit: 30, hours: 2}
  bridge_mii_per_min: {limit: 1, tipping: 0.02}
)");
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string cmd = cache + SEAWAY_CLI + " assess " + (dir / "time.yaml").string() +
                          " --time --jobs 2 --out " + (dir / "out").string();
  const RunResult r = runCommand(cmd);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("6 runs made"), std::string::npos) << r.output;
  const auto table = readCsv(dir / "out" / "conditions.csv");
  ASSERT_EQ(table.size(), 3u);
  ASSERT_EQ(table[0][5], "roll_deg_td");
  for (int v = 1; v <= 2; ++v) {
    const double td = std::stod(table[v][5]), fd = std::stod(table[v][6]);
    EXPECT_REL_NEAR(td, fd, 0.10) << table[v][0];
    EXPECT_REL_NEAR(std::stod(table[v][7]), std::stod(table[v][8]), 0.10) << "MSDV";
  }
  // More damping, less roll.
  EXPECT_LT(std::stod(table[2][5]), std::stod(table[1][5]));
  const std::string first = fileText((dir / "out" / "conditions.csv").string());
  const RunResult again = runCommand(cmd);
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("0 runs made"), std::string::npos) << again.output;
  fs::remove(dir / "out" / "runs" / "bare_c1_s2.csv");
  writeText(dir / "out" / "runs" / "damped_c1_s3.csv", "# seaway assess run 0 completed\n");
  const RunResult resumed = runCommand(cmd);
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("2 runs made"), std::string::npos) << resumed.output;
  EXPECT_EQ(fileText((dir / "out" / "conditions.csv").string()), first);
  // A real kill: SIGKILL once two of the six runs are saved; the same command then makes the
  // others and writes the same table.
  const fs::path killed = dir / "killed";
  const std::string cacheDir = (dir / "cache").string(), file = (dir / "time.yaml").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("SEAWAY_CACHE_DIR", cacheDir.c_str(), 1);
    ::execl(SEAWAY_CLI, SEAWAY_CLI, "assess", file.c_str(), "--time", "--jobs", "1", "--quiet",
            "--out", killed.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  auto saved = [&] {
    int n = 0;
    if (fs::exists(killed / "runs")) {
      for (const auto& e : fs::directory_iterator(killed / "runs"))
        n += e.path().extension() == ".csv" ? 1 : 0;
    }
    return n;
  };
  for (int i = 0; i < 100000 && saved() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const int before = saved();
  ASSERT_GE(before, 2);
  ASSERT_LT(before, 6) << "the assessment finished before the kill";
  EXPECT_FALSE(fs::exists(killed / "conditions.csv"));
  const RunResult after = runCommand(cache + SEAWAY_CLI + " assess " + file +
                                     " --time --jobs 2 --out " + killed.string());
  ASSERT_EQ(after.status, 0) << after.output;
  EXPECT_NE(after.output.find(std::to_string(6 - before) + " runs made"), std::string::npos)
      << after.output;
  EXPECT_EQ(fileText((killed / "conditions.csv").string()), first);
  // A criterion on a channel the time domain does not record: bad input before any run.
  writeText(dir / "origin.yaml", R"(case: s175.yaml
conditions: [{speed: 0 kn, heading: 120 deg, hs: 2 m, tz: 8 s}]
criteria: {vertical_acceleration_m_s2: 1.0}
)");
  const RunResult origin =
      runCommand(cache + SEAWAY_CLI + " assess " + (dir / "origin.yaml").string() +
                 " --time --out " + (dir / "origin").string());
  EXPECT_EQ(origin.status, 2) << origin.output;
  EXPECT_NE(origin.output.find("name one at"), std::string::npos) << origin.output;
  EXPECT_FALSE(fs::exists(dir / "origin" / "runs" / "s175_assess_c1_s1.csv"));
  // Conditions only, no scatter: the frequency domain's assessment says what it needs.
  const RunResult screening =
      runCommand(cache + SEAWAY_CLI + " assess " + (dir / "origin.yaml").string() + " --out " +
                 (dir / "origin").string());
  EXPECT_EQ(screening.status, 2) << screening.output;
  EXPECT_NE(screening.output.find("--time"), std::string::npos) << screening.output;
}

}  // namespace
}  // namespace seaway::test
