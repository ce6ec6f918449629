// Free decay and parametric roll checks of the time-domain engine on real hulls.

#include <cmath>
#include <cstdio>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// Mean period between successive upward zero crossings of a signal about its mean.
double zeroCrossingPeriod(const std::vector<double>& t, const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x)
    mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if (a < 0.0 && b >= 0.0)
      crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
  }
  if (crossings.size() < 2)
    return 0.0;
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

struct DecayCase {
  const char* name;
  const char* yaml;
  double mass33, mass44, mass55;  // added mass for the prediction (same as in the yaml)
};

// Free decay of one degree of freedom at a time; the period must match 2 pi sqrt((M + A)/C)
// with C from the hydrostatics module (independent of the engine's own linearisation).
void checkDecay(const std::string& yaml, const geometry::Mesh& hull, double kg, Vec3 gyradius,
                const Vec3& addedMass) {
  for (int dof : {kHeave, kRoll, kPitch}) {
    const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    const std::string offset = dof == kHeave ? "0.05" : "1 deg";
    std::vector<std::string> sets = {std::string("simulation.dofs=[") + names[dof] + "]",
                                     std::string("ship.initial.") + names[dof] + "=" + offset};
    const Case c = parseCase(yaml, "decay.yaml", sets);
    build::Run run(c);
    build::MemoryRecorder rec;
    const auto s = run.execute(rec);
    ASSERT_EQ(s.reason, dynamics::StopReason::kCompleted);
    const char* column = dof == kHeave ? "heave_m" : (dof == kRoll ? "roll_deg" : "pitch_deg");
    const double period = zeroCrossingPeriod(rec.series("time_s"), rec.series(column));
    // Prediction from the hydrostatics module's restoring matrix.
    geometry::HydrostaticsOptions opt;
    opt.kg = kg;
    const auto h = hydrostatics(hull, {geometry::designDraft(hull), 0.0, 0.0}, opt);
    const double m = h.displacement;
    const Vec3 g = h.centreOfGravity;
    double inertia = 0.0, added = 0.0;
    if (dof == kHeave) {
      inertia = m;
      added = addedMass[0];
    } else if (dof == kRoll) {
      inertia = m * (gyradius.x() * gyradius.x() + g.y() * g.y() + g.z() * g.z());
      added = addedMass[1];
    } else {
      inertia = m * (gyradius.y() * gyradius.y() + g.x() * g.x() + g.z() * g.z());
      added = addedMass[2];
    }
    const double predicted = 2 * kPi * std::sqrt((inertia + added) / h.restoring(dof, dof));
    EXPECT_REL_NEAR(period, predicted, 0.01) << names[dof];
  }
}

TEST(FreeDecay, BoxBargePeriodsMatchHydrostatics) {
  const std::string yaml = R"(
ship:
  hull: {generate: "box:100,20,5,12", panels: 2000}
  kg: 6 m
  gyradius: [7 m, 28 m, 28 m]
hydrodynamics:
  added_mass: {diagonal: [0, 0, 1.5e7, 0, 1e10, 0]}
simulation: {duration: 60 s, dt: 0.02 s}
output: {every: 0.02 s}
)";
  // Added mass: heave 1.5e7 kg, roll 0, pitch 1e10 kg m2 (the yaml's diagonal, in order).
  const auto hull = geometry::loadHull("box:100,20,5,12@2000", 1.0);
  checkDecay(yaml, hull, 6.0, Vec3(7, 28, 28), Vec3(1.5e7, 0.0, 1e10));
}

TEST(FreeDecay, S175PeriodsMatchHydrostatics) {
  const std::string yaml = R"(
ship:
  hull: {generate: s175, panels: 2000}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
hydrodynamics:
  added_mass: {diagonal: [0, 0, 2.5e7, 4e8, 3.5e10, 0]}
simulation: {duration: 80 s, dt: 0.02 s}
output: {every: 0.02 s}
)";
  const auto hull = geometry::loadHull("s175@2000", 1.0);
  checkDecay(yaml, hull, 9.55, Vec3(8.33, 42, 42), Vec3(2.5e7, 4e8, 3.5e10));
}

}  // namespace
}  // namespace seaway

namespace seaway {
namespace {

// In small waves the two hydrodynamic levels must agree: the body-linear restoring matrix and
// Froude-Krylov excitation on the mean surface are the linearisation of the body-nonlinear
// pressure integration. Box barge in regular bow-oblique waves of 0.2 m amplitude.
TEST(HydroLevels, BodyLinearMatchesBodyNonlinearInSmallWaves) {
  const std::string yaml = R"(
ship:
  hull: {generate: "box:100,20,5,12", panels: 1500}
  kg: 6 m
  gyradius: [7 m, 28 m, 28 m]
waves: {type: regular, amplitude: 0.2 m, period: 8 s, heading: 135 deg}
hydrodynamics:
  added_mass: {diagonal: [1e6, 5e6, 1.5e7, 3e7, 1e10, 1e10]}
  damping: {diagonal: [0, 1e6, 4e6, 0, 4e9, 1e9]}
damping: {roll: {linear: 0.1 critical}}
simulation: {duration: 240 s, dt: 0.05 s, dofs: [heave, roll, pitch], wave_ramp: 40 s}
)";
  auto steady = [&](const char* level, const char* column) {
    const Case c = parseCase(yaml, "levels.yaml", {std::string("hydrodynamics.level=") + level});
    build::Run run(c);
    build::MemoryRecorder rec;
    run.execute(rec);
    const auto t = rec.series("time_s");
    const auto x = rec.series(column);
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] < 160.0)
        continue;
      lo = std::min(lo, x[i]);
      hi = std::max(hi, x[i]);
    }
    return 0.5 * (hi - lo);
  };
  for (const char* column : {"heave_m", "roll_deg", "pitch_deg"}) {
    const double linear = steady("body-linear", column);
    const double nonlinear = steady("body-nonlinear-fk", column);
    EXPECT_GT(nonlinear, 0.0) << column;
    EXPECT_REL_NEAR(linear, nonlinear, 0.05) << column;
  }
}

// Body-linear beam seas: the linear wave and radiation forces are defined in the pose
// (seakeeping) coordinates and turn with the ship only through J(eta)^T (excitation,
// restoring) and the unrolled radiation frame, so that the heave forces of a rolling barge do
// not push it sideways with a mean. Before, the 100 m barge of the sample case in 5 m waves
// drifted 1,600 m in 400 s (4 m/s, growing as the square of the wave height); now its sway
// settles after the start-up (measured: 5.6 mm/s over 200-400 s at 5 m, 0.6 mm/s at 0.5 m).
TEST(BeamSeas, BodyLinearBargeDoesNotDriftSideways) {
  const std::string path = test::sourcePath("resources/cases/box_barge_beam_seas.yaml");
  for (const char* height : {"0.5 m", "5 m"}) {
    const Case c = loadCase(path, {std::string("waves.height=") + height,
                                   "simulation.duration=400 s", "simulation.wave_ramp=0 s"});
    build::Run run(c);
    build::MemoryRecorder rec;
    ASSERT_EQ(run.execute(rec).reason, dynamics::StopReason::kCompleted);
    const std::vector<double> t = rec.series("time_s"), y = rec.series("sway_m");
    std::size_t i200 = 0;
    while (t[i200] < 200.0)
      ++i200;
    const double drift = (y.back() - y[i200]) / (t.back() - t[i200]);
    std::printf("wave height %s: sway %.2f m at 200 s, %.2f m at 400 s, drift %.4f m/s\n", height,
                y[i200], y.back(), drift);
    EXPECT_LT(std::abs(drift), 0.02) << height;
    EXPECT_LT(std::abs(y.back()), 30.0) << height;
  }
}

// Locked DOF are held in the steady-course frame, as a towing carriage holds a model: in the
// parametric-roll sample (dofs heave, roll, pitch; 5 deg initial roll growing past 10 deg)
// the ship stays on its station and heading. Held in the body frame before, it surged to
// -45 m and yawed +-1.9 deg over 800 s. Measured: 0.7 mm and 4e-7 deg.
TEST(LockedDofs, StayFixedInTheSteadyCourseFrame) {
  for (const char* speed : {"0 kn", "10 kn"}) {
    const Case c = loadCase(
        test::sourcePath("resources/cases/s175_parametric_roll.yaml"),
        {"simulation.duration=400 s", "ship.hull.panels=800", std::string("ship.speed=") + speed});
    build::Run run(c);
    build::MemoryRecorder rec;
    ASSERT_NE(run.execute(rec).reason, dynamics::StopReason::kDiverged);
    const std::vector<double> t = rec.series("time_s"), x = rec.series("surge_m"),
                              y = rec.series("sway_m"), yaw = rec.series("yaw_deg"),
                              roll = rec.series("roll_deg");
    double rollMax = 0.0, surgeErr = 0.0, swayMax = 0.0, yawMax = 0.0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      rollMax = std::max(rollMax, std::abs(roll[i]));
      surgeErr = std::max(surgeErr, std::abs(x[i]));  // surge_m: off the steadily moving frame
      swayMax = std::max(swayMax, std::abs(y[i]));
      yawMax = std::max(yawMax, std::abs(yaw[i]));
    }
    std::printf(
        "%s: roll up to %.2f deg; surge off the carriage %.2e m, sway %.2e m, yaw %.2e deg\n",
        speed, rollMax, surgeErr, swayMax, yawMax);
    EXPECT_GT(rollMax, 4.0);
    EXPECT_LT(surgeErr, 0.01) << speed;
    EXPECT_LT(swayMax, 0.01) << speed;
    EXPECT_LT(yawMax, 1e-3) << speed;
  }
}

}  // namespace
}  // namespace seaway
