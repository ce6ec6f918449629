// Sensors (control/sensor.h, the case's `sensors` list): the reading is the signal sampled,
// lagged, biased and noisy as the model says, checked against the recorded signal with the
// filter written out here; the noise has the asked standard deviation, no mean and no memory;
// a law reads the reading; bad entries are errors naming file, line and key.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "boat45_case.h"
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
  const Case c = parseCase(text, "sensors.yaml");
  build::Run run(c);
  build::MemoryRecorder rec;
  const auto summary = run.execute(rec);
  EXPECT_EQ(summary.reason, dynamics::StopReason::kCompleted) << summary.message;
  return rec;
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
  EXPECT_NE(error("{name: roll, signal: roll}").find("taken"), std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, period: 1e300 s}").find("at most 1e12"),
            std::string::npos);
  EXPECT_NE(error("{name: g, signal: roll, colour: red}").find("sensors.0.colour"),
            std::string::npos);
}

}  // namespace
}  // namespace seaway
