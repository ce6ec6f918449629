// seaway optimise through the real executable.
//
// A known optimum: the sample resources/cases/s175_tank_tuning_optimise.yaml tunes a passive
// U-tube tank (tank length held, the duct height from the period) on the S175 in long-crested
// beam swell for the least RMS roll, from a poorly tuned 38 s. The optimiser must find the
// tank's natural frequency at the ship's roll natural frequency, w = sqrt(C44 / (I44 + A44)),
// within 3 %, and at the optimum of the linear coupled roll-tank equations (Lloyd 1989,
// Seakeeping, ch. 13; Holden, Perez & Fossen 2011, Ocean Eng. 38, eq. 2) within 2 %: that
// optimum is computed here in the frequency domain from the case's numbers alone (no time
// domain, no optimiser), RMS roll^2 = int |phi / M|^2 S_M dw with the beam-sea roll moment of
// long waves C44 k zeta and the case's JONSWAP (gamma 1: the Pierson-Moskowitz shape).
//
// Resumption: an optimisation killed (SIGKILL) part way and run again ends with a history byte
// for byte the same as an uninterrupted one's, having replayed what was saved.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <filesystem>
#include <regex>
#include <sstream>
#include <thread>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

double jsonValue(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\": (-?[0-9.eE+-]+)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) {
    ADD_FAILURE() << "no " << key << " in\n" << json;
    return NAN;
  }
  return std::stod(m[1].str());
}

// The linear coupled roll-tank system of the sample's tank at natural period T.
struct RollTank {
  double inertia, damping, stiffness;  // ship roll: I44 + A44, B44, C44
  double tp;                           // the sea's peak period, s
  double rmsRoll(double tankPeriod) const {
    // The tank of the sample case: W 16 m, w_r 2 m, h_r 2 m, x_t 1.5 m, duct centreline 7 m
    // below the roll axis, 10 % of critical damping, water 1025 kg/m3. Lloyd's coefficients:
    // Q = rho w_r x_t W^2 / 2; a_tt = Q (W w_r / (2 h_d) + h_r), c_tt = Q g; a_tp = Q (h_r - z_d),
    // c_tp = Q g; the duct height from w_t^2 = c_tt / a_tt.
    const double g = 9.81, rho = 1025.0, w = 16.0, wr = 2.0, hr = 2.0, xt = 1.5, zd = -7.0;
    const double q = rho * wr * xt * w * w / 2.0;
    const double wt = 2.0 * M_PI / tankPeriod;
    const double ctt = q * g, att = ctt / (wt * wt), atp = q * (hr - zd), ctp = q * g;
    const double btt = 2.0 * 0.1 * std::sqrt(att * ctt);
    const double wp = 2.0 * M_PI / tp;
    double sum = 0.0;
    const double dw = 1e-4;
    for (double om = 0.05; om < 1.5; om += dw) {
      using C = std::complex<double>;
      const C ship(stiffness - inertia * om * om, om * damping);
      const C coupling(ctp - atp * om * om, 0.0);
      const C tank(ctt - att * om * om, om * btt);
      const C phi = 1.0 / (ship - coupling * coupling / tank);  // per unit moment
      const double k = om * om / g;
      // Pierson-Moskowitz shape (the constant does not move the optimum).
      const double s = std::pow(om, -5.0) * std::exp(-1.25 * std::pow(wp / om, 4.0));
      sum += std::norm(phi) * std::pow(stiffness * k, 2) * s * dw;
    }
    return std::sqrt(sum);
  }
};

TEST(CliOptimise, APassiveTankIsTunedToTheShipsRollFrequencyFromAPoorStart) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_optimise_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string opt = sourcePath("resources/cases/s175_tank_tuning_optimise.yaml");
  const RunResult r =
      runSeaway("optimise \"" + opt + "\" --out \"" + (dir / "o").string() + "\" --jobs 2 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string optimum = readText(dir / "o" / "optimum.json");
  const double tOpt = jsonValue(optimum, "devices.0.natural_period");
  EXPECT_NE(optimum.find("\"converged\": true"), std::string::npos) << optimum;

  // The ship: its mass, GM and roll damping as the run reports them; the case's gyradius and
  // added inertia.
  const RunResult s =
      runSeaway("run \"" + sourcePath("resources/cases/s175_tank_tuning.yaml") + "\" --out \"" +
                (dir / "r").string() + "\" --quiet --set simulation.duration=10s");
  ASSERT_EQ(s.status, 0) << s.output;
  const std::string summary = readText(dir / "r" / "summary.json");
  const double mass = 1000.0 * jsonValue(summary, "displacement_t");
  const double gm = jsonValue(summary, "gmt_m");
  RollTank sys{mass * 8.33 * 8.33 + 3.4e8, jsonValue(summary, "b1_nms"), mass * 9.81 * gm, 24.8};
  const double wShip = std::sqrt(sys.stiffness / sys.inertia);
  const double wTank = 2.0 * M_PI / tOpt;
  // The linear system's own optimum, by golden section on [18 s, 32 s] after a 0.25 s scan.
  double best = 18.0, bestRms = sys.rmsRoll(best);
  for (double t = 18.0; t <= 32.0; t += 0.25) {
    const double v = sys.rmsRoll(t);
    if (v < bestRms) {
      best = t;
      bestRms = v;
    }
  }
  double a = best - 0.25, b = best + 0.25;
  const double gr = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 40; ++i) {
    const double c = b - gr * (b - a), d = a + gr * (b - a);
    if (sys.rmsRoll(c) < sys.rmsRoll(d))
      b = d;
    else
      a = c;
  }
  const double tLinear = 0.5 * (a + b);
  RecordProperty("optimum_period_s", std::to_string(tOpt));
  RecordProperty("linear_optimum_period_s", std::to_string(tLinear));
  RecordProperty("ship_roll_period_s", std::to_string(2.0 * M_PI / wShip));
  EXPECT_NEAR(wTank / wShip, 1.0, 0.03)
      << "tank " << tOpt << " s, ship " << 2.0 * M_PI / wShip << " s";
  EXPECT_NEAR(tOpt / tLinear, 1.0, 0.02)
      << "optimiser " << tOpt << " s, linear " << tLinear << " s";
  // From the poor start: the first candidate's RMS roll well above the optimum's.
  const CsvTable h = readCsv((dir / "o" / "history.csv").string());
  ASSERT_GE(h.rows.size(), 3u);
  const double first = h.number(0, "objective");
  const double found = jsonValue(optimum, "objective");
  EXPECT_GT(first, 1.4 * found);
  EXPECT_LE(h.rows.size(), 30u);
  fs::remove_all(dir);
}

// In the frequency domain (method: frequency, each candidate seaway spectral with the tank
// linearised): the sample s175_tank_tuning_bem_optimise.yaml, the S175 with panel-method
// radiation, sway free, in beam swell. Its optimum must be one of the time domain's too: 3 seeds
// of 2,000 s of the nonlinear time domain at the optimum and 8 % either side, the optimum's RMS
// roll the least. (With sway free the optimum lies some 9 % below the roll period, in both domains:
// the fluid is driven by the lateral acceleration as well as by the roll; doc/statistics.md.)
// A crew criterion as a frequency-domain objective: the motion sickness incidence at a point of
// the case's output.points (the S175 with its tank, quartering seas). The value the
// optimisation keeps for its best candidate is seaway spectral's for that candidate and point.
TEST(CliOptimise, AMotionSicknessObjectiveIsTheSpectralIncidenceAtThePoint) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_optimise_msi_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string ship = sourcePath("resources/cases/s175_operability_tank.yaml");
  writeText(dir / "opt.yaml", "case: " + ship + R"(
set:
  output.points: [{name: bridge, position: [-70 m, 0 m, 22 m]}]
  waves.hs: 4 m
  waves.tp: 12 s
  waves.heading: 150 deg
method: frequency
parameters:
  devices.0.natural_period: {min: 12 s, max: 24 s, start: 18 s, step: 3 s}
objective: {bridge_vertical_acceleration_m_s2.msi_pct: 1, roll_deg.rms: 0.1}
max_evaluations: 4
)");
  const RunResult r = runCommand(cache + SEAWAY_CLI + " optimise \"" + (dir / "opt.yaml").string() +
                                 "\" --out \"" + (dir / "o").string() + "\" --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string optimum = readText(dir / "o" / "optimum.json");
  const double period = jsonValue(optimum, "devices.0.natural_period");
  const double msi = jsonValue(optimum, "bridge_vertical_acceleration_m_s2.msi_pct");
  EXPECT_GT(msi, 0.0) << optimum;
  std::ostringstream cmd;
  cmd.precision(17);
  cmd << cache << SEAWAY_CLI << " spectral \"" << ship << "\" --json --point bridge=-70,0,22"
      << " --set waves.hs=4m --set waves.tp=12s --set waves.heading=150deg"
      << " --set devices.0.natural_period=" << period << "s";
  const RunResult check = runCommand(cmd.str());
  ASSERT_EQ(check.status, 0) << check.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      check.output, m,
      std::regex("\"bridge_vertical_acceleration_m_s2\": \\{[^}]*\"msi_2h_pct\": ([-+0-9.eE]+)")))
      << check.output;
  EXPECT_NEAR(std::stod(m[1]), msi, 1e-6 * msi) << check.output;
}

TEST(CliOptimise, AFrequencyDomainOptimumIsTheTimeDomainsToo) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_optimise_fd_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const std::string opt = sourcePath("resources/cases/s175_tank_tuning_bem_optimise.yaml");
  const RunResult r = runCommand(cache + SEAWAY_CLI + " optimise \"" + opt + "\" --out \"" +
                                 (dir / "o").string() + "\" --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string optimum = readText(dir / "o" / "optimum.json");
  EXPECT_NE(optimum.find("\"converged\": true"), std::string::npos) << optimum;
  const double tOpt = jsonValue(optimum, "devices.0.natural_period");
  RecordProperty("frequency_domain_optimum_s", std::to_string(tOpt));
  std::vector<double> rms;
  for (double t : {tOpt / 1.08, tOpt, tOpt * 1.08}) {
    double sum = 0.0;
    for (int seed = 1; seed <= 3; ++seed) {
      const fs::path out = dir / ("td" + std::to_string(rms.size()) + std::to_string(seed));
      const RunResult td = runCommand(
          cache + SEAWAY_CLI + " run \"" + sourcePath("resources/cases/s175_tank_tuning_bem.yaml") +
          "\" --quiet --stats-from 100s --out \"" + out.string() +
          "\" --set waves.seed=" + std::to_string(seed) +
          " --set simulation.duration=2000s --set devices.0.natural_period=" + std::to_string(t) +
          "s");
      ASSERT_EQ(td.status, 0) << td.output;
      sum += std::pow(jsonValue(readText(out / "summary.json"), "rms_roll_deg"), 2);
    }
    rms.push_back(std::sqrt(sum / 3.0));
  }
  RecordProperty("time_domain_rms_deg", std::to_string(rms[0]) + " " + std::to_string(rms[1]) +
                                            " " + std::to_string(rms[2]));
  EXPECT_LT(rms[1], rms[0]);
  EXPECT_LT(rms[1], rms[2]);
  // The frequency domain's objective at its optimum, against the time domain's there (the
  // bare ship's beam-sea gap of about 5 %, doc/statistics.md).
  EXPECT_NEAR(jsonValue(optimum, "objective") / rms[1], 1.0, 0.08);
  fs::remove_all(dir);
}

TEST(CliOptimise, AKilledOptimisationResumesToTheSameHistory) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_optimise_kill_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string opt = (dir / "opt.yaml").string();
  writeText(opt,
            "case: " + sourcePath("resources/cases/s175_tank_tuning.yaml") +
                "\nset: {simulation.duration: 1500 s}\n"
                "parameters:\n  devices.0.natural_period: {min: 15 s, max: 40 s, start: 34 s}\n"
                "objective: {rms_roll_deg: 1}\nseeds: 2\nstats_from: 100 s\n"
                "max_evaluations: 14\ntolerance: 1e-4\n");
  const RunResult whole = runSeaway("optimise \"" + opt + "\" --out \"" + (dir / "whole").string() +
                                    "\" --jobs 1 --quiet");
  ASSERT_EQ(whole.status, 0) << whole.output;
  const std::string expected = readText(dir / "whole" / "history.csv");
  const int evaluations = static_cast<int>(std::count(expected.begin(), expected.end(), '\n')) - 2;

  // Killed once the history holds 3 evaluations (a comment, the columns, then a row each).
  const fs::path killed = dir / "killed";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(SEAWAY_CLI, SEAWAY_CLI, "optimise", opt.c_str(), "--out", killed.c_str(), "--jobs", "1",
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int rows = 0;
  for (int i = 0; i < 20000 && rows < 5; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::string t =
        fs::exists(killed / "history.csv") ? readText(killed / "history.csv") : "";
    rows = static_cast<int>(std::count(t.begin(), t.end(), '\n'));
  }
  ::kill(pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  const std::string part = readText(killed / "history.csv");
  const int saved = static_cast<int>(std::count(part.begin(), part.end(), '\n')) - 2;
  ASSERT_GE(saved, 3) << part;
  RecordProperty("evaluations", evaluations);
  RecordProperty("saved_when_killed", saved);
  EXPECT_EQ(expected.compare(0, part.size(), part), 0) << "the saved part differs:\n" << part;

  const RunResult resumed =
      runSeaway("optimise \"" + opt + "\" --out \"" + killed.string() + "\" --jobs 1");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  if (saved < evaluations) {
    EXPECT_NE(resumed.output.find("replaying " + std::to_string(saved) + " evaluation(s)"),
              std::string::npos)
        << resumed.output;
  }
  EXPECT_EQ(readText(killed / "history.csv"), expected);
  EXPECT_EQ(readText(killed / "optimum.json"), readText(dir / "whole" / "optimum.json"));

  // A larger budget goes on from the history; another start is another optimisation, refused
  // naming the history; --no-resume starts afresh.
  std::string text = readText(opt);
  text.replace(text.find("max_evaluations: 14"), 19, "max_evaluations: 15");
  writeText(opt, text);
  const RunResult more =
      runSeaway("optimise \"" + opt + "\" --out \"" + killed.string() + "\" --jobs 1");
  ASSERT_EQ(more.status, 0) << more.output;
  EXPECT_NE(more.output.find("replaying " + std::to_string(evaluations) + " evaluation(s)"),
            std::string::npos)
      << more.output;
  text.replace(text.find("start: 34 s"), 11, "start: 33 s");
  writeText(opt, text);
  const RunResult other =
      runSeaway("optimise \"" + opt + "\" --out \"" + killed.string() + "\" --quiet");
  EXPECT_EQ(other.status, 2) << other.output;
  EXPECT_NE(other.output.find("history.csv"), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("fingerprint"), std::string::npos) << other.output;
  const RunResult afresh =
      runSeaway("optimise \"" + opt + "\" --out \"" + killed.string() + "\" --quiet --no-resume");
  EXPECT_EQ(afresh.status, 0) << afresh.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seaway::test
