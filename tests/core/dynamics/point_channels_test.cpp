// The recorded points of a run (output.points): each point's vertical displacement is the
// earth height of R_EB r from the recorded pose (Euler angles composed here with Eigen's
// AngleAxis), and its vertical acceleration and lateral force per unit mass are the second
// differences of that position (the latter turned into the body and gravity taken off), for
// the S175 at 10 kn in an oblique irregular sea: the derivative the run differentiates against
// the motion it integrated, at forward speed (where w x v adds U q to the vertical).

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "record_run.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const char* kCase = R"(name: points
ship:
  hull: {generate: "s175:15.4", panels: 600}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
waves: {type: irregular, spectrum: jonswap, hs: 3 m, tp: 10 s, heading: 120 deg, components: 60,
        seed: 4}
hydrodynamics:
  level: body-linear
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 200 s, dt: 0.02 s, integrator: rk4, dofs: [sway, heave, roll, pitch, yaw],
             wave_ramp: 20 s}
output:
  every: 0.02 s
  points:
    - {name: bridge, position: [-60 m, 0 m, 20 m]}
    - {name: box, position: [40 m, -12 m, 15 m]}
)";

TEST(PointChannels, AreThePoseOfThePointAndItsSecondDifferences) {
  const build::MemoryRecorder rec = test::recordRun(parseCase(kCase, "points.yaml"));
  const double deg = kPi / 180.0, g = 9.81;
  const auto t = rec.series("time_s");
  const auto y = rec.series("sway_m"), z = rec.series("heave_m");
  const auto roll = rec.series("roll_deg"), pitch = rec.series("pitch_deg"),
             yaw = rec.series("yaw_deg");
  const std::vector<std::pair<std::string, Vec3>> points{{"bridge", Vec3(-60.0, 0.0, 20.0)},
                                                         {"box", Vec3(40.0, -12.0, 15.0)}};
  for (const auto& [name, r] : points) {
    SCOPED_TRACE(name);
    const auto vz = rec.series(name + "_vertical_m");
    const auto az = rec.series(name + "_vertical_acceleration_m_s2");
    const auto fy = rec.series(name + "_lateral_acceleration_m_s2");
    ASSERT_EQ(vz.size(), t.size());
    std::vector<Vec3> p(t.size());
    std::vector<Mat3> R(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      R[i] = (Eigen::AngleAxisd(yaw[i] * deg, Vec3::UnitZ()) *
              Eigen::AngleAxisd(pitch[i] * deg, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll[i] * deg, Vec3::UnitX()))
                 .toRotationMatrix();
      // The steady frame's x (U t) drops out of the second difference.
      p[i] = Vec3(0.0, y[i], z[i]) + R[i] * r;
    }
    // The equilibrium's heel and trim are those of the first row (the ship starts at rest).
    const double z0 = p[0].z() - vz[0];
    double errV = 0.0, errA = 0.0, errL = 0.0, sumA = 0.0, sumL = 0.0;
    long n = 0;
    for (std::size_t i = 1; i + 1 < t.size(); ++i) {
      errV = std::max(errV, std::abs(p[i].z() - z0 - vz[i]));
      if (t[i] < 30.0)
        continue;
      const double h = t[i + 1] - t[i];
      const Vec3 aE = (p[i + 1] - 2.0 * p[i] + p[i - 1]) / (h * h);
      const Vec3 f = R[i].transpose() * (aE - Vec3(0.0, 0.0, -g));
      errA += std::pow(aE.z() - az[i], 2);
      errL += std::pow(f.y() - fy[i], 2);
      sumA += az[i] * az[i];
      sumL += fy[i] * fy[i];
      ++n;
    }
    RecordProperty(name + "_vertical_acceleration_rel_err", std::to_string(std::sqrt(errA / sumA)));
    RecordProperty(name + "_lateral_rel_err", std::to_string(std::sqrt(errL / sumL)));
    EXPECT_LT(errV, 1e-9);
    // Second differences at 0.02 s: (w dt)^2 / 12 below 1e-4 at 1 rad/s; the recorded angles'
    // nine digits limit the rest.
    EXPECT_LT(std::sqrt(errA / sumA), 2e-3) << "RMS " << std::sqrt(sumA / n);
    EXPECT_LT(std::sqrt(errL / sumL), 2e-3) << "RMS " << std::sqrt(sumL / n);
    EXPECT_GT(std::sqrt(sumA / n), 0.05);  // a response worth comparing
  }
}

TEST(PointChannels, BadPointsNameTheLineAndKey) {
  auto refused = [](const std::string& points, const std::string& words) {
    const std::string text =
        std::string(kCase).substr(0, std::string(kCase).find("  points:")) + "  points:\n" + points;
    try {
      parseCase(text, "points.yaml");
      ADD_FAILURE() << points;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "points.yaml");
      EXPECT_GE(e.line(), 18) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused("    - {name: a b, position: [0, 0, 0]}\n", "letters");
  refused("    - {name: a, position: [0, 0, 0]}\n    - {name: a, position: [1, 0, 0]}\n", "twice");
  refused("    - {name: a, position: [0, 0]}\n", "position");
  refused("    - {name: a, position: [0, 0, 0], mass: 3}\n", "mass");
  refused("    {name: a}\n", "list");
}

}  // namespace
}  // namespace seaway
