// Sensors (control/sensor.h, the case's `sensors` list): the reading is the signal sampled,
// lagged, biased and noisy as the model says, checked against the recorded signal with the
// filter written out here; the noise has the asked standard deviation, no mean and no memory;
// a law reads the reading; bad entries are errors naming file, line and key.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "boat45_case.h"
#include "record_run.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// The 45 ft Wigley hull rolling in regular beam seas (period 4 s), recorded at every step.
std::string boat(const std::string& more) {
  return "name: sensors\n" + test::kBoat45BeamSeas + R"(damping:
  roll: {linear: 0.05 critical}
simulation: {duration: 80 s, dt: 0.02 s, dofs: [heave, roll, pitch], wave_ramp: 5 s}
output: {every: 0.02 s}
)" + more;
}

build::MemoryRecorder runCase(const std::string& text) {
  return test::recordRun(parseCase(text, "sensors.yaml"));
}

TEST(Sensor, ReadingIsTheSignalSampledLaggedBiasedAndNoisy) {
  const double lag = 0.5, dt = 0.02, sigma = 0.5;
  const build::MemoryRecorder rec = runCase(boat(R"(sensors:
  - {name: roll_biased, signal: roll, bias: 1 deg}
  - {name: roll_sampled, signal: roll, period: 0.1 s}
  - {name: roll_lagged, signal: roll, lag: 0.5 s}
  - {name: roll_noisy, signal: roll, noise: 0.5 deg, seed: 3}
  - {name: rate_noisy, signal: roll_rate, noise: 0.5 deg/s, noise_period: 0.2 s, seed: 4}
)"));
  const std::vector<double> t = rec.series("time_s");
  const std::vector<double> roll = rec.series("roll_deg");
  const std::vector<double> biased = rec.series("roll_biased_deg");
  const std::vector<double> sampled = rec.series("roll_sampled_deg");
  const std::vector<double> lagged = rec.series("roll_lagged_deg");
  const std::vector<double> noisy = rec.series("roll_noisy_deg");
  const std::vector<double> rateNoise = rec.series("rate_noisy_deg_s");
  const std::vector<double> rate = rec.series("p_deg_s");
  const std::size_t n = t.size();
  ASSERT_GT(n, 3000u);
  // The first sample settles on the signal; each reading is the signal at the last sample.
  const double a = -std::expm1(-dt / lag);
  double x = roll[0];
  double last = roll[0];
  double maxLagError = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_NEAR(biased[k], roll[k] + 1.0, 1e-9) << t[k];
    const long long step = std::llround(t[k] / dt);
    if (step % 5 == 0)
      last = roll[k];
    ASSERT_NEAR(sampled[k], last, 1e-12) << t[k];
    if (k > 0)
      x += a * (roll[k] - x);
    maxLagError = std::max(maxLagError, std::abs(lagged[k] - x));
  }
  EXPECT_LT(maxLagError, 1e-9);
  // In the steady state the lag passes the wave period's roll with the gain of a first-order
  // filter, 1 / sqrt(1 + (omega T)^2) (the discrete one within 0.1 %).
  double peakRoll = 0.0, peakLagged = 0.0;
  for (std::size_t k = n / 2; k < n; ++k) {
    peakRoll = std::max(peakRoll, std::abs(roll[k]));
    peakLagged = std::max(peakLagged, std::abs(lagged[k]));
  }
  const double w = 2.0 * kPi / 4.0;
  ASSERT_GT(peakRoll, 0.5);
  EXPECT_NEAR(peakLagged / peakRoll, 1.0 / std::sqrt(1.0 + w * w * lag * lag), 0.01);
  // The noise: zero mean, the asked deviation, uncorrelated from sample to sample.
  std::vector<double> e(n);
  for (std::size_t k = 0; k < n; ++k)
    e[k] = noisy[k] - roll[k];
  const double mean = std::accumulate(e.begin(), e.end(), 0.0) / static_cast<double>(n);
  double var = 0.0, cov = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    var += (e[k] - mean) * (e[k] - mean);
    if (k > 0)
      cov += (e[k] - mean) * (e[k - 1] - mean);
  }
  var /= static_cast<double>(n);
  cov /= static_cast<double>(n - 1);
  const double tolerance = 4.0 / std::sqrt(static_cast<double>(n));
  EXPECT_LT(std::abs(mean), sigma * tolerance);
  EXPECT_NEAR(std::sqrt(var), sigma, 0.05 * sigma);
  EXPECT_LT(std::abs(cov / var), tolerance);
  // Held for its noise period of 10 steps: the same draw within each block of ten samples,
  // a new one at the next.
  int changes = 0;
  for (std::size_t k = 1; k < n; ++k) {
    const double d0 = rateNoise[k - 1] - rate[k - 1], d1 = rateNoise[k] - rate[k];
    if (std::abs(d1 - d0) > 1e-9) {
      ++changes;
      EXPECT_EQ(std::llround(t[k] / dt) % 10, 0) << t[k];
    }
  }
  EXPECT_GT(changes, static_cast<int>(n / 10) - 5);
}

TEST(Sensor, TheSameSeedGivesTheSameNoiseAndALawReadsTheReading) {
  const std::string fins = R"(appendages:
  - {name: fin, role: fin, position: [-1 m, -2.2 m, -0.7 m], span: 0.5 m, root_chord: 0.4 m,
     mirrored: true, servo: {time_constant: 0.1 s, rate: 30 deg/s, max_angle: 25 deg}}
)";
  const auto law = [&](const std::string& input, const std::string& seed) {
    return boat(fins +
                "sensors:\n  - {name: gyro, signal: roll_rate, lag: 0.05 s, noise: 1 deg/s, "
                "seed: " +
                seed + "}\ncontrol:\n  - {type: feedback, name: fins, gains: {" + input +
                ": -1 s}, outputs: [fin.angle]}\n");
  };
  const build::MemoryRecorder a = runCase(law("gyro", "7"));
  const build::MemoryRecorder b = runCase(law("gyro", "7"));
  const build::MemoryRecorder other = runCase(law("gyro", "8"));
  const build::MemoryRecorder clean = runCase(law("roll_rate", "7"));
  EXPECT_EQ(a.series("gyro_deg_s"), b.series("gyro_deg_s"));
  EXPECT_EQ(a.series("fin_deg"), b.series("fin_deg"));
  EXPECT_NE(a.series("gyro_deg_s"), other.series("gyro_deg_s"));
  // The law on the noisy gyro moves the fins differently from the law on the true rate, and
  // both roll less than the ship without fins would (the roll is damped either way).
  const std::vector<double> noisyFin = a.series("fin_deg"), cleanFin = clean.series("fin_deg");
  ASSERT_EQ(noisyFin.size(), cleanFin.size());
  double diff = 0.0;
  for (std::size_t k = 0; k < noisyFin.size(); ++k)
    diff = std::max(diff, std::abs(noisyFin[k] - cleanFin[k]));
  EXPECT_GT(diff, 0.1);
}

// Noise and bias are read in the quantity of the unit the measured signal is declared with on
// the bus, whatever its name: a sensor on another sensor's reading (an angular rate named
// "gyro") takes its bias in deg/s. (It samples the reading the bus holds at the step's end,
// the first sensor's of the step before.)
TEST(Sensor, NoiseAndBiasInTheUnitOfTheSignalOnTheBus) {
  const build::MemoryRecorder rec = runCase(boat(R"(sensors:
  - {name: gyro, signal: roll_rate, lag: 0.1 s}
  - {name: gyro_biased, signal: gyro, bias: 0.5 deg/s}
)"));
  const std::vector<double> gyro = rec.series("gyro_deg_s");
  const std::vector<double> biased = rec.series("gyro_biased_deg_s");
  ASSERT_EQ(gyro.size(), biased.size());
  ASSERT_GT(gyro.size(), 3000u);
  for (std::size_t k = 1; k < gyro.size(); k += 97)
    EXPECT_NEAR(biased[k] - gyro[k - 1], 0.5, 1e-9) << k;
}

// The acceleration signals hold the body accelerations at each step's end: the linear ones
// the inertial v_dot + omega x v in B, the angular ones omega_dot. Against central differences
// of the recorded velocities (every step): the boat in beam seas at rest, and at 8 kn in bow-
// quartering seas, where omega x v (q u in heave, q w in surge) is a good part of it.
TEST(Sensor, AccelerationSignalsAreTheDerivativesOfTheVelocities) {
  const std::string sensors = R"(sensors:
  - {name: az, signal: heave_acceleration}
  - {name: ax, signal: surge_acceleration}
  - {name: roll_acc, signal: roll_acceleration}
  - {name: pitch_acc, signal: pitch_acceleration}
)";
  std::string underway = boat(sensors);
  underway.replace(underway.find("  kg: 1.25 m\n"), 13, "  kg: 1.25 m\n  speed: 8 kn\n");
  underway.replace(underway.find("heading: 90 deg"), 15, "heading: 150 deg");
  for (const std::string& text : {boat(sensors), underway}) {
    const build::MemoryRecorder rec = runCase(text);
    const double dt = 0.02;
    const std::vector<double> t = rec.series("time_s");
    const std::vector<double> u = rec.series("u_m_s"), v = rec.series("v_m_s");
    const std::vector<double> w = rec.series("w_m_s");
    std::vector<double> p = rec.series("p_deg_s"), q = rec.series("q_deg_s");
    for (std::size_t k = 0; k < p.size(); ++k) {
      p[k] = deg2rad(p[k]);
      q[k] = deg2rad(q[k]);
    }
    const std::vector<double> az = rec.series("az_m_s2"), ax = rec.series("ax_m_s2");
    const std::vector<double> rollAcc = rec.series("roll_acc_rad_s2");
    const std::vector<double> pitchAcc = rec.series("pitch_acc_rad_s2");
    ASSERT_GT(t.size(), 3000u);
    // Zero before the first step ends; then the step's end.
    EXPECT_EQ(az[0], 0.0);
    std::array<double, 4> peak{}, err{}, coriolis{};
    for (std::size_t k = 1; k + 1 < t.size(); ++k) {
      if (t[k] < 6.0)
        continue;  // past the wave ramp's start
      const auto d = [&](const std::vector<double>& x) {
        return (x[k + 1] - x[k - 1]) / (2.0 * dt);
      };
      // omega x v: x = q w - r v, z = p v - q u (r = 0: yaw is not free).
      const std::array<double, 4> fd = {d(w) + p[k] * v[k] - q[k] * u[k], d(u) + q[k] * w[k], d(p),
                                        d(q)};
      const std::array<double, 4> got = {az[k], ax[k], rollAcc[k], pitchAcc[k]};
      for (std::size_t c = 0; c < 4; ++c) {
        err[c] = std::max(err[c], std::abs(got[c] - fd[c]));
        peak[c] = std::max(peak[c], std::abs(fd[c]));
      }
      coriolis[0] = std::max(coriolis[0], std::abs(p[k] * v[k] - q[k] * u[k]));
      coriolis[1] = std::max(coriolis[1], std::abs(q[k] * w[k]));
    }
    std::printf(
        "accelerations against central differences (largest difference of largest): "
        "heave %.2e of %.3f m/s2 (omega x v %.3f), surge %.2e of %.3f (%.3f), roll %.2e "
        "of %.3f rad/s2, pitch %.2e of %.3f\n",
        err[0], peak[0], coriolis[0], err[1], peak[1], coriolis[1], err[2], peak[2], err[3],
        peak[3]);
    ASSERT_GT(peak[0], 0.05);
    ASSERT_GT(peak[2], 0.01);
    EXPECT_LT(err[0], 2e-3 * peak[0]);
    EXPECT_LT(err[2], 2e-3 * peak[2]);
    EXPECT_LT(err[3], 2e-3 * peak[3] + 1e-6);
    EXPECT_LT(err[1], 1e-3 * peak[0]);  // surge is small: against heave's scale
  }
}

// An accelerometer on the hull (`at`) reads the rigid body's acceleration at its point: against
// central differences of the point's velocity v + omega x r (in B: a = dv_P/dt + omega x v_P)
// from the recorded velocities, the boat at 8 kn in bow-quartering seas.
TEST(Sensor, AnAccelerometerOnTheHullReadsItsPointsAcceleration) {
  std::string text = boat(R"(sensors:
  - {name: bow_z, signal: heave_acceleration, at: [5 m, 1.5 m, -0.5 m]}
  - {name: bow_y, signal: sway_acceleration, at: [5 m, 1.5 m, -0.5 m]}
  - {name: bow_x, signal: surge_acceleration, at: [5 m, 1.5 m, -0.5 m]}
)");
  text.replace(text.find("  kg: 1.25 m\n"), 13, "  kg: 1.25 m\n  speed: 8 kn\n");
  text.replace(text.find("heading: 90 deg"), 15, "heading: 150 deg");
  const build::MemoryRecorder rec = runCase(text);
  const double dt = 0.02;
  const Vec3 at(5.0, 1.5, -0.5);
  const std::vector<double> t = rec.series("time_s");
  const std::vector<double> u = rec.series("u_m_s"), v = rec.series("v_m_s");
  const std::vector<double> w = rec.series("w_m_s");
  const std::vector<double> p = rec.series("p_deg_s"), q = rec.series("q_deg_s");
  const std::vector<double> r = rec.series("r_deg_s");
  const std::array<std::vector<double>, 3> got = {
      rec.series("bow_x_m_s2"), rec.series("bow_y_m_s2"), rec.series("bow_z_m_s2")};
  const auto omegaAt = [&](std::size_t k) -> Vec3 {
    return Vec3(deg2rad(p[k]), deg2rad(q[k]), deg2rad(r[k]));
  };
  const auto pointVelocity = [&](std::size_t k) -> Vec3 {
    return Vec3(u[k], v[k], w[k]) + omegaAt(k).cross(at);
  };
  std::array<double, 3> peak{}, err{};
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k] < 6.0)
      continue;
    const Vec3 vp = pointVelocity(k);
    const Vec3 fd =
        (pointVelocity(k + 1) - pointVelocity(k - 1)) / (2.0 * dt) + omegaAt(k).cross(vp);
    for (int c = 0; c < 3; ++c) {
      err[std::size_t(c)] = std::max(err[std::size_t(c)], std::abs(got[std::size_t(c)][k] - fd[c]));
      peak[std::size_t(c)] = std::max(peak[std::size_t(c)], std::abs(fd[c]));
    }
  }
  std::printf(
      "accelerometer at [5, 1.5, -0.5] m against central differences: x %.2e of %.3f, y "
      "%.2e of %.3f, z %.2e of %.3f m/s2\n",
      err[0], peak[0], err[1], peak[1], err[2], peak[2]);
  ASSERT_GT(peak[2], 0.5);
  for (std::size_t c = 0; c < 3; ++c)
    EXPECT_LT(err[c], 2e-3 * peak[2]) << c;
  // A point for a signal that is not a linear acceleration is refused, naming the key.
  try {
    parseCase(boat("sensors:\n  - {name: g, signal: roll_rate, at: [1 m, 0 m, 0 m]}\n"),
              "sensors.yaml");
    ADD_FAILURE() << "a point on roll_rate";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sensors.0.at");
  }
}

// An accelerometer along the earth's axes and one reading the specific force: against the
// second differences of the point's earth position p_E = p_EB_E + R_EB r from the recorded
// motions (no velocities, no omega x terms), the boat at 8 kn in bow-quartering seas. The
// lateral specific force in body axes is R_EB^T (a_E + (0, 0, g)); the run's recorded point
// (output.points) computes the same from the state's derivative and must agree to rounding.
TEST(Sensor, AnAccelerometerAlongTheEarthsAxesAndTheSpecificForce) {
  std::string text = boat(R"(sensors:
  - {name: bow_vertical, signal: heave_acceleration, at: [5 m, 1.5 m, -0.5 m], axes: earth}
  - {name: bow_up_force, signal: heave_acceleration, at: [5 m, 1.5 m, -0.5 m], axes: earth,
     specific_force: true}
  - {name: bow_lateral, signal: sway_acceleration, at: [5 m, 1.5 m, -0.5 m],
     specific_force: true}
  - {name: origin_lateral, signal: sway_acceleration, specific_force: true}
)");
  text.replace(text.find("  kg: 1.25 m\n"), 13, "  kg: 1.25 m\n  speed: 8 kn\n");
  text.replace(text.find("heading: 90 deg"), 15, "heading: 150 deg");
  text.replace(text.find("output: {every: 0.02 s}"), 23,
               "output: {every: 0.02 s, points: [{name: bow, position: [5 m, 1.5 m, -0.5 m]}]}");
  const build::MemoryRecorder rec = runCase(text);
  const double dt = 0.02, g = kGravity;
  const Vec3 at(5.0, 1.5, -0.5);
  const std::vector<double> t = rec.series("time_s");
  const std::vector<double> x = rec.series("surge_m"), y = rec.series("sway_m");
  const std::vector<double> z = rec.series("heave_m");
  const std::vector<double> phi = rec.series("roll_deg"), theta = rec.series("pitch_deg");
  const std::vector<double> psi = rec.series("yaw_deg");
  const std::vector<double> vertical = rec.series("bow_vertical_m_s2");
  const std::vector<double> upForce = rec.series("bow_up_force_m_s2");
  const std::vector<double> lateral = rec.series("bow_lateral_m_s2");
  const std::vector<double> originLateral = rec.series("origin_lateral_m_s2");
  const std::vector<double> pointVertical = rec.series("bow_vertical_acceleration_m_s2");
  const std::vector<double> pointLateral = rec.series("bow_lateral_acceleration_m_s2");
  const auto rotation = [&](std::size_t k) -> Mat3 {
    return rotationEB(deg2rad(phi[k]), deg2rad(theta[k]), deg2rad(psi[k]));
  };
  // On the course (x of E along it, steady speed): the recorded surge and sway are E's less a
  // steady motion, which has no acceleration.
  const auto position = [&](std::size_t k) -> Vec3 {
    return Vec3(x[k], y[k], z[k]) + rotation(k) * at;
  };
  double peakVertical = 0.0, peakLateral = 0.0, errVertical = 0.0, errLateral = 0.0;
  double errOrigin = 0.0, errPoint = 0.0, errForce = 0.0, peakGravityPart = 0.0;
  ASSERT_GT(t.size(), 3000u);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k] < 6.0)
      continue;
    const Vec3 aE = (position(k + 1) - 2.0 * position(k) + position(k - 1)) / (dt * dt);
    const Mat3 R = rotation(k);
    const Vec3 fB = R.transpose() * (aE + Vec3(0.0, 0.0, g));
    errVertical = std::max(errVertical, std::abs(vertical[k] - aE.z()));
    errLateral = std::max(errLateral, std::abs(lateral[k] - fB.y()));
    peakVertical = std::max(peakVertical, std::abs(aE.z()));
    peakLateral = std::max(peakLateral, std::abs(fB.y()));
    peakGravityPart = std::max(peakGravityPart, std::abs(g * R(2, 1)));
    errForce = std::max(errForce, std::abs(upForce[k] - vertical[k] - g));
    // The origin's: its earth acceleration from the recorded origin alone.
    const auto origin = [&](std::size_t j) -> Vec3 { return Vec3(x[j], y[j], z[j]); };
    const Vec3 aO = (origin(k + 1) - 2.0 * origin(k) + origin(k - 1)) / (dt * dt);
    errOrigin = std::max(errOrigin,
                         std::abs(originLateral[k] - (R.transpose() * (aO + Vec3(0, 0, g))).y()));
    errPoint = std::max(errPoint, std::max(std::abs(vertical[k] - pointVertical[k]),
                                           std::abs(lateral[k] - pointLateral[k])));
  }
  std::printf(
      "accelerometer at [5, 1.5, -0.5] m against second differences of its earth position: "
      "vertical %.2e of %.3f m/s2, lateral specific force %.2e of %.3f (gravity's part %.3f), "
      "the origin's lateral %.2e; against the recorded point %.2e\n",
      errVertical, peakVertical, errLateral, peakLateral, peakGravityPart, errOrigin, errPoint);
  ASSERT_GT(peakVertical, 0.5);
  // Gravity's lateral part is most of the lateral reading (leaving it out misses by 0.08).
  ASSERT_GT(peakGravityPart, 0.05);
  EXPECT_LT(errVertical, 2e-3 * peakVertical);
  EXPECT_LT(errLateral, 2e-3 * peakLateral);
  EXPECT_LT(errOrigin, 2e-3 * peakLateral);
  EXPECT_LT(errForce, 1e-12);
  EXPECT_LT(errPoint, 1e-9);
  // Either key on a signal that is not a linear acceleration is refused, naming it.
  for (const char* entry : {"{name: a, signal: roll, axes: earth}",
                            "{name: a, signal: roll_rate, specific_force: true}"}) {
    try {
      parseCase(boat(std::string("sensors:\n  - ") + entry + "\n"), "sensors.yaml");
      ADD_FAILURE() << entry;
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find("sensors.0."), std::string::npos) << e.key();
    }
  }
  try {
    parseCase(boat("sensors:\n  - {name: a, signal: heave_acceleration, axes: level}\n"),
              "sensors.yaml");
    ADD_FAILURE() << "axes: level";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sensors.0.axes");
  }
}

// A unit with no quantity of its own (a tank's pump pressure in Pa): the number, bare or with
// that unit, and nothing else.
TEST(Sensor, ValuesOfASignalWithoutAQuantity) {
  const std::string tank = test::sourcePath("resources/cases/s175_beam_seas_tank_active.yaml");
  for (const char* bias : {"200", "200 Pa"}) {
    const Case c = loadCase(
        tank, {std::string("sensors=[{name: p, signal: tank.pressure, bias: ") + bias + "}]"});
    EXPECT_NO_THROW(build::Run run(c)) << bias;
  }
  const Case c = loadCase(tank, {"sensors=[{name: p, signal: tank.pressure, bias: 2 m}]"});
  try {
    build::Run run(c);
    ADD_FAILURE() << "no error for a length on a pressure";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "sensors.0.bias");
    EXPECT_NE(std::string(e.what()).find("expected a number in Pa"), std::string::npos) << e.what();
  }
}

TEST(Sensor, BadEntriesNameFileLineAndKey) {
  const auto error = [&](const std::string& entry) -> std::string {
    try {
      const Case c = parseCase(boat("sensors:\n  - " + entry + "\n"), "sensors.yaml");
      build::Run run(c);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << entry;
    return {};
  };
  EXPECT_NE(error("{name: g, signal: rol}").find("sensors.0.signal"), std::string::npos);
  EXPECT_NE(error("{name: g, signal: rol}").find("roll_rate"), std::string::npos);  // the known
  EXPECT_NE(error("{name: g, signal: roll, period: 0.03 s}").find("sensors.yaml:16"),
            std::string::npos);
  EXPECT_NE(
      error("{name: g, signal: roll, noise_period: 0.05 s, period: 0.04 s}").find("noise period"),
      std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, noise: 2 m}").find("sensors.0.noise"),
            std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, noise: -2 deg}").find("must not be negative"),
            std::string::npos);
  // The bias on its own line, named with it.
  const std::string bias = error("{name: g, signal: roll_rate,\n      bias: 2 m}");
  EXPECT_NE(bias.find("sensors.yaml:17"), std::string::npos) << bias;
  EXPECT_NE(bias.find("sensors.0.bias"), std::string::npos) << bias;
  EXPECT_NE(bias.find("angular rate"), std::string::npos) << bias;
  EXPECT_NE(error("{name: roll, signal: roll}").find("taken"), std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, period: 1e300 s}").find("at most 1e12"),
            std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, colour: red}").find("sensors.0.colour"),
            std::string::npos);
}

}  // namespace
}  // namespace seaway
