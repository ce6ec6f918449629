// seaway spectral (frequency domain: RAOs times the wave spectrum) against the time domain
// (seaway run over seeds, then seaway stats) for a body-linear case in a long-crested sea: the
// S175 at zero speed in JONSWAP Hs 2 m, Tp 11 s from 30 deg off the bow, frequency-dependent
// radiation from the panel method (impulse-response memory in the time domain), linear roll
// damping. The RMS of roll, pitch, heave and the vertical acceleration at the origin agree within
// 3 %, and so do the vertical motion and acceleration and the lateral force per unit mass (with
// gravity's component) at a point on the bridge and at a container on the starboard side, the
// time domain's from the exact rigid-body position of the point (R_EB r) differenced twice.
// The crew criteria too: the motion sickness dose (Wf in the frequency domain, the digital
// filter over the records in the time domain), O'Hanlon and McCauley's incidence and the
// tipping interruptions (Rice's rate against the tips counted by seaway stats).
// Both use the same coefficient database, so this is a consistency check of the two
// methods (spectral integration, the sea's discretisation, the radiation memory), not a
// verification of the coefficients (the panel method has its own, tests/verification).

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "seaway/analysis/time_series_csv.h"
#include "seaway/frames.h"
#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

const char* kCase = R"(name: s175_oblique_irregular
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: irregular, spectrum: jonswap, hs: 2 m, tp: 11 s, heading: 150 deg, components: 200}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 1900 s, dt: 0.05 s, integrator: rk4, dofs: [sway, heave, roll, pitch],
             wave_ramp: 30 s}
output: {every: 0.1 s, points: [{name: bridge, position: [-60 m, 0 m, 20 m]},
                                {name: box, position: [40 m, -12 m, 15 m]}]}
)";

double channelRms(const std::string& json, const std::string& name) {
  const std::regex re("\"" + name + "\": \\{\"rms\": ([-+0-9.eE]+)");
  std::smatch m;
  return std::regex_search(json, m, re) ? std::stod(m[1]) : std::nan("");
}

TEST(CliSpectral, FrequencyDomainRmsEqualsTheTimeDomains) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_spectral_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeText(dir / "s175.yaml", kCase);
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  const RunResult fd = runCommand(cache + SEAWAY_CLI + " spectral " + (dir / "s175.yaml").string() +
                                  " --point bridge=-60,0,20 --point box=40m,-12m,15m --json");
  ASSERT_EQ(fd.status, 0) << fd.output;
  // The time domain: 6 seeds of 1,800 s after 100 s; the vertical acceleration at the origin by
  // the second difference of heave (0.1 s rows: (w dt)^2 / 12 < 0.1 % at 1 rad/s).
  const int seeds = 6;
  double roll = 0.0, pitch = 0.0, heave = 0.0, acc = 0.0;
  long rows = 0, accRows = 0;
  const std::vector<std::pair<std::string, Vec3>> points{{"bridge", Vec3(-60.0, 0.0, 20.0)},
                                                         {"box", Vec3(40.0, -12.0, 15.0)}};
  std::vector<double> pointVertical(2), pointAcc(2), pointLateral(2);
  for (int s = 1; s <= seeds; ++s) {
    const fs::path out = dir / ("seed" + std::to_string(s));
    const RunResult td =
        runCommand(cache + SEAWAY_CLI + " run " + (dir / "s175.yaml").string() + " --quiet --out " +
                   out.string() + " --set waves.seed=" + std::to_string(s));
    ASSERT_EQ(td.status, 0) << td.output;
    const auto table = analysis::readTimeSeriesCsv((out / "timeseries.csv").string());
    const std::string path = (out / "timeseries.csv").string();
    const auto& t = table.columns.front();
    const auto& r = table.column("roll_deg", path);
    const auto& p = table.column("pitch_deg", path);
    const auto& h = table.column("heave_m", path);
    const auto& y = table.column("sway_m", path);
    const auto& yaw = table.column("yaw_deg", path);
    // Each point's position in E at every row, from the pose.
    const double deg = 3.14159265358979323846 / 180.0;
    std::vector<std::vector<Vec3>> position(points.size(), std::vector<Vec3>(t.size()));
    std::vector<Mat3> rotation(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      rotation[i] = (Eigen::AngleAxisd(yaw[i] * deg, Vec3::UnitZ()) *
                     Eigen::AngleAxisd(p[i] * deg, Vec3::UnitY()) *
                     Eigen::AngleAxisd(r[i] * deg, Vec3::UnitX()))
                        .toRotationMatrix();
      for (std::size_t q = 0; q < points.size(); ++q)
        position[q][i] = Vec3(0.0, y[i], h[i]) + rotation[i] * points[q].second;
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < 100.0 - 1e-9)
        continue;
      roll += r[i] * r[i];
      pitch += p[i] * p[i];
      heave += h[i] * h[i];
      ++rows;
      if (i > 0 && i + 1 < t.size()) {
        const double dt = t[i + 1] - t[i];
        const double a = (h[i + 1] - 2.0 * h[i] + h[i - 1]) / (dt * dt);
        acc += a * a;
        ++accRows;
        for (std::size_t q = 0; q < points.size(); ++q) {
          const auto& x = position[q];
          const Vec3 aE = (x[i + 1] - 2.0 * x[i] + x[i - 1]) / (dt * dt);
          // The force per unit mass, a - g, along the body's y axis.
          const Vec3 f = rotation[i].transpose() * (aE - Vec3(0.0, 0.0, -9.81));
          pointVertical[q] += (x[i].z() - points[q].second.z()) * (x[i].z() - points[q].second.z());
          pointAcc[q] += aE.z() * aE.z();
          pointLateral[q] += f.y() * f.y();
        }
      }
    }
  }
  const double n = static_cast<double>(rows);
  EXPECT_REL_NEAR(std::sqrt(roll / n), channelRms(fd.output, "roll_deg"), 0.03) << fd.output;
  EXPECT_REL_NEAR(std::sqrt(pitch / n), channelRms(fd.output, "pitch_deg"), 0.03) << fd.output;
  EXPECT_REL_NEAR(std::sqrt(heave / n), channelRms(fd.output, "heave_m"), 0.03) << fd.output;
  EXPECT_REL_NEAR(std::sqrt(acc / static_cast<double>(accRows)),
                  channelRms(fd.output, "vertical_acceleration_m_s2"), 0.03)
      << fd.output;
  for (std::size_t q = 0; q < points.size(); ++q) {
    const double m = static_cast<double>(accRows);
    const std::string& name = points[q].first;
    EXPECT_REL_NEAR(std::sqrt(pointVertical[q] / m), channelRms(fd.output, name + "_vertical_m"),
                    0.03)
        << name;
    EXPECT_REL_NEAR(std::sqrt(pointAcc[q] / m),
                    channelRms(fd.output, name + "_vertical_acceleration_m_s2"), 0.03)
        << name;
    EXPECT_REL_NEAR(std::sqrt(pointLateral[q] / m),
                    channelRms(fd.output, name + "_lateral_acceleration_m_s2"), 0.03)
        << name << "\n"
        << fd.output;
  }
  // Crew criteria: seaway stats over the 6 records (after 100 s) against the frequency domain.
  std::string records;
  for (int s = 1; s <= seeds; ++s)
    records += " " + (dir / ("seed" + std::to_string(s)) / "timeseries.csv").string();
  const double duration = seeds * 1800.0;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      fd.output, m,
      std::regex("\"bridge_vertical_acceleration_m_s2\": \\{\"rms\": ([-+0-9.eE]+), \"tz_s\": "
                 "([-+0-9.eE]+), \"wf_rms\": ([-+0-9.eE]+), \"msdv_2h\": ([-+0-9.eE]+), "
                 "\"msi_2h_pct\": ([-+0-9.eE]+)")))
      << fd.output;
  const double fdWf = std::stod(m[3]), fdMsi = std::stod(m[5]);
  EXPECT_REL_NEAR(std::stod(m[4]), fdWf * std::sqrt(7200.0), 1e-6);
  const RunResult sick = runCommand(std::string(SEAWAY_CLI) + " stats" + records +
                                    " --column bridge_vertical_acceleration_m_s2 --from 100 "
                                    "--sickness --json");
  ASSERT_EQ(sick.status, 0) << sick.output;
  std::smatch d;
  ASSERT_TRUE(std::regex_search(
      sick.output, d, std::regex("\"msdv\": ([-+0-9.eE]+).*\"msi_2h_pct\": ([-+0-9.eE]+)")))
      << sick.output;
  EXPECT_REL_NEAR(std::stod(d[1]), fdWf * std::sqrt(duration), 0.03) << sick.output;
  EXPECT_REL_NEAR(std::stod(d[2]), fdMsi, 0.10) << sick.output << fd.output;
  // Tipping at 1.5 sigma of the container's lateral force: Rice's rate from the frequency
  // domain's RMS and Tz against the tips counted in the records.
  const double lateral = channelRms(fd.output, "box_lateral_acceleration_m_s2");
  ASSERT_TRUE(std::regex_search(
      fd.output, m,
      std::regex("\"box_lateral_acceleration_m_s2\": \\{\"rms\": [-+0-9.eE]+, \"tz_s\": "
                 "([-+0-9.eE]+)")));
  const double tz = std::stod(m[1]);
  const double kappa = 1.5 * lateral / 9.80665;
  const double rice = 2.0 / tz * std::exp(-1.125) * 60.0;  // per minute
  std::ostringstream tipCmd;
  tipCmd.precision(17);
  tipCmd << SEAWAY_CLI << " stats" << records
         << " --column box_lateral_acceleration_m_s2 --from 100 --json --tipping " << kappa;
  const RunResult tip = runCommand(tipCmd.str());
  ASSERT_EQ(tip.status, 0) << tip.output;
  ASSERT_TRUE(std::regex_search(tip.output, d,
                                std::regex("\"tips\": ([0-9]+), \"per_minute\": ([-+0-9.eE]+)")))
      << tip.output;
  EXPECT_GT(std::stol(d[1]), 300) << tip.output;
  EXPECT_REL_NEAR(std::stod(d[2]), rice, 0.12) << tip.output;
  // Cases it cannot take: a regular sea; no frequency-domain coefficients.
  const RunResult regular =
      runCommand(cache + SEAWAY_CLI + " spectral " + (dir / "s175.yaml").string() +
                 " --set 'waves={type: regular, height: 1 m, period: 10 s}'");
  EXPECT_EQ(regular.status, 2) << regular.output;
  EXPECT_NE(regular.output.find("waves.type"), std::string::npos) << regular.output;
  const RunResult none =
      runCommand(cache + SEAWAY_CLI + " spectral " + (dir / "s175.yaml").string() +
                 " --set hydrodynamics.radiation=none");
  EXPECT_EQ(none.status, 2) << none.output;
  for (const char* bad : {"bridge=1,2", "=1,2,3", "bri dge=1,2,3", "bridge=1,2,x"}) {
    const RunResult point = runCommand(cache + SEAWAY_CLI + " spectral " +
                                       (dir / "s175.yaml").string() + " --point '" + bad + "'");
    EXPECT_EQ(point.status, 2) << bad << "\n" << point.output;
    EXPECT_NE(point.output.find("--point"), std::string::npos) << point.output;
  }
}

// A passive U-tube tank in the frequency domain (linearised from the time-domain model,
// build/linear_devices.h) against the time domain (the nonlinear Kane model of the fluid) on
// the S175 in beam swell at its roll period: the share of the roll the tank takes out and the
// tank's angle per roll agree within 3 % (6 % for the tank with quadratic losses, linearised
// statistically: measured 4.7 %, the time domain's fluid moving 4.3 % more than the Gaussian
// linearisation gives), and the RMS roll within 3 %, over 6 seeds of 2,400 s. (The roll agreed
// only within 6 % while the time domain integrated the Froude-Krylov pressure on triangles but
// added the panel method's scattering; FroudeKrylov.ThePanelMethodsIsTheCentroidRuleOnItsPanels.)
const char* kTankShip = R"(name: s175_beam_tank
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 10.01 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: irregular, spectrum: jonswap, hs: 1 m, tp: 24 s, gamma: 1, heading: 90 deg,
        components: 300}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
damping: {roll: {linear: 0.03 critical}}
simulation: {duration: 2500 s, dt: 0.1 s, integrator: rk4, dofs: [sway, heave, roll, pitch],
             wave_ramp: 50 s}
output: {every: 0.5 s}
)";

const char* kTank = R"(devices:
  - type: u-tube-tank
    name: tank
    position: [-10 m, 0 m, -7 m]
    centre_distance: 16 m
    reservoir_width: 2 m
    fill_height: 2 m
    tank_length: 3 m
    natural_period: 24 s
)";

double jsonRms(const std::string& json, const std::string& name) {
  const std::regex re("\"" + name + "\": \\{\"rms\": ([-+0-9.eE]+)");
  std::smatch m;
  return std::regex_search(json, m, re) ? std::stod(m[1]) : std::nan("");
}

TEST(CliSpectral, APassiveTankTakesOutTheSameShareOfRollAsInTheTimeDomain) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_spectral_tank_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cache = "SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " ";
  struct Variant {
    std::string name, devices;
    double fdRoll = 0.0, fdTank = 0.0, tdRoll = 0.0, tdTank = 0.0;
  };
  std::vector<Variant> v{
      {"bare", ""},
      {"linear", std::string(kTank) + "    damping_ratio: 0.1\n    wall_friction: false\n"
                                      "    elbow_loss: 0\n"},
      {"lossy", std::string(kTank) + "    wall_friction: true\n    elbow_loss: 1.5\n"}};
  const int seeds = 6;
  for (Variant& x : v) {
    const fs::path file = dir / (x.name + ".yaml");
    writeText(file, std::string(kTankShip) + x.devices);
    const RunResult fd = runCommand(cache + SEAWAY_CLI + " spectral " + file.string() + " --json");
    ASSERT_EQ(fd.status, 0) << fd.output;
    x.fdRoll = jsonRms(fd.output, "roll_deg");
    x.fdTank = x.devices.empty() ? 0.0 : jsonRms(fd.output, "tank_tau_deg");
    for (int s = 1; s <= seeds; ++s) {
      const fs::path out = dir / (x.name + std::to_string(s));
      const RunResult td = runCommand(cache + SEAWAY_CLI + " run " + file.string() +
                                      " --quiet --stats-from 100s --out " + out.string() +
                                      " --set waves.seed=" + std::to_string(s));
      ASSERT_EQ(td.status, 0) << td.output;
      const std::string summary = readText(out / "summary.json");
      const std::regex roll("\"rms_roll_deg\": ([-+0-9.eE]+)");
      std::smatch m;
      ASSERT_TRUE(std::regex_search(summary, m, roll));
      x.tdRoll += std::pow(std::stod(m[1]), 2) / seeds;
      if (!x.devices.empty()) {
        const std::regex tank("\"tank_tau_deg\": \\{[^}]*\"rms\": ([-+0-9.eE]+)");
        ASSERT_TRUE(std::regex_search(summary, m, tank)) << summary;
        x.tdTank += std::pow(std::stod(m[1]), 2) / seeds;
      }
    }
    x.tdRoll = std::sqrt(x.tdRoll);
    x.tdTank = std::sqrt(x.tdTank);
    RecordProperty(x.name + "_roll_fd_td",
                   std::to_string(x.fdRoll) + " / " + std::to_string(x.tdRoll));
    if (!x.devices.empty())
      RecordProperty(x.name + "_tank_fd_td",
                     std::to_string(x.fdTank) + " / " + std::to_string(x.tdTank));
  }
  const Variant& bare = v[0];
  for (std::size_t k = 1; k < v.size(); ++k) {
    const Variant& x = v[k];
    SCOPED_TRACE(x.name);
    EXPECT_LT(x.fdRoll, 0.7 * bare.fdRoll);  // the tank matters here
    EXPECT_REL_NEAR(x.fdRoll / bare.fdRoll, x.tdRoll / bare.tdRoll, 0.03);
    EXPECT_REL_NEAR(x.fdTank / x.fdRoll, x.tdTank / x.tdRoll, k == 1 ? 0.03 : 0.06);
    EXPECT_REL_NEAR(x.fdRoll, x.tdRoll, 0.03);
  }
  EXPECT_REL_NEAR(bare.fdRoll, bare.tdRoll, 0.03);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace seaway::test
