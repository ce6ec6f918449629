// Motion RAOs of the S175 (seaway rao's library path: buildModel, equivalentRollDamping,
// hydro::motionRaos) against limits that do not share the panel method's code path:
//  - long waves: a free ship follows the surface, heave -> 1, surge -> 1 (deep water: the
//    particles' horizontal excursion equals the wave amplitude), pitch -> k zeta in head seas
//    and roll -> k zeta in beam seas (the wave slope), at zero and forward speed (at speed
//    the motion's and the excitation's speed terms cancel in this limit);
//  - head seas of lambda / L = 3-16: heave is the ship balanced statically on the wave, the
//    wave averaged over the waterplane (the Smith effect), from a strip integration of the
//    offsets written here (the waterline breadths of resources/hulls/s175_offsets.csv);
//  - beam seas: heave within 2 % of 1 for lambda / L > 3 (no averaging along the length);
//  - roll at resonance with viscous damping linearised at the response: finite, and falling
//    with the wave amplitude (deg per m) as the damping grows.
// Before the fix of the diffraction force (the heave-type scattering had the wrong sign) the
// head-sea heave RAO was 1.045 at T = 60 s and 1.18 at 30 s; before the forward-speed
// diffraction term took the wave frequency, pitch tended to 0.89 k zeta at 20 kn.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "seaway/build/build.h"
#include "seaway/build/roll_damping_section.h"
#include "seaway/case/case.h"
#include "seaway/hydro/rao.h"
#include "seaway_test.h"

namespace seaway::build {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kCase = R"(name: s175_rao_limits
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
hydrodynamics:
  level: body-linear
  radiation: {bem: {omegas: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.36, 0.37, 0.38, 0.4, 0.45, 0.5, 0.6, 0.8, 1.0, 1.2], heading_step: 15 deg}}
)";

struct Raos {
  BuiltModel built;
  std::vector<hydro::RaoPoint> points;
};

Raos raos(const std::vector<std::string>& sets, double heading, double waveAmplitude = 1.0) {
  setenv("SEAWAY_CACHE_DIR", test::binaryPath("rao_limits_cache").c_str(), 1);
  const Case c = parseCase(kCase, "s175_rao_limits.yaml", sets);
  Raos r{buildModel(c), {}};
  hydro::RaoSpec spec;
  spec.mass = r.built.model->body.massMatrix() + c.hydro.addedMass;
  spec.restoring = r.built.restoring;
  spec.extraDamping = c.hydro.damping;
  spec.speed = r.built.model->speed;
  spec.freeDofs = c.simulation.freeDofs;
  spec.waveAmplitude = waveAmplitude;
  const BuiltModel* b = &r.built;
  spec.rollDamping = [b](double w, double a) { return equivalentRollDamping(*b, w, a); };
  r.points = hydro::motionRaos(*r.built.coefficients, spec, {heading});
  return r;
}

double slopeDeg(double omega) {
  return omega * omega / kGravity * 180.0 / kPi;
}

TEST(RaoLimits, LongHeadSeasAtZeroAndForwardSpeed) {
  for (const char* speed : {"0 kn", "20 kn"}) {
    const Raos r =
        raos({"simulation.dofs=[surge, heave, pitch]", std::string("ship.speed=") + speed}, kPi);
    for (const hydro::RaoPoint& p : r.points) {
      if (p.omega > 0.101)
        continue;
      const double heave = std::abs(p.motion[kHeave]);
      const double pitch = std::abs(p.motion[kPitch]) * 180.0 / kPi / slopeDeg(p.omega);
      std::printf("%s omega %.2f heave %.5f pitch/(k zeta) %.5f surge %.5f\n", speed, p.omega,
                  heave, pitch, std::abs(p.motion[kSurge]));
      // Measured: heave 0.9993-1.0009, pitch 0.9953-1.0004.
      EXPECT_NEAR(heave, 1.0, 0.003) << speed << " omega " << p.omega;
      EXPECT_NEAR(pitch, 1.0, 0.01) << speed << " omega " << p.omega;
      // At zero speed the ship moves with the particles (measured 0.998 and 0.994); at speed
      // it meets them at omega_e and its excursion falls as (omega / omega_e)^2.
      const double ratio = p.omega / p.omegaE;
      EXPECT_NEAR(std::abs(p.motion[kSurge]), ratio * ratio, 0.01) << speed;
    }
  }
}

// The S175 balanced statically on a head-sea wave of unit amplitude, heave and pitch free:
// strip integration of the waterline breadths b(x) of the offsets at the 9.5 m draft,
// [[Awp, -M1], [-M1, V GML]] [z, theta] = [int b e^{ikx} dx, -int b x e^{ikx} dx], with the
// VERES GML of the offsets' header (201.9 m by the header's own integration).
std::map<double, double> staticHeaveOnTheWave(const std::vector<double>& omegas) {
  std::ifstream in(test::sourcePath("resources/hulls/s175_offsets.csv"));
  std::string line;
  std::map<double, std::vector<std::pair<double, double>>> sections;  // x -> (z, y)
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#')
      continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<double> f;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ','))
      f.push_back(std::stod(cell));
    sections[f[2] - 87.5].emplace_back(f[4], f[3]);
  }
  std::vector<double> x, b;
  for (auto& [xs, pts] : sections) {
    std::sort(pts.begin(), pts.end());
    double y = 0.0;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const auto [z0, y0] = pts[i];
      const auto [z1, y1] = pts[i + 1];
      if (z0 <= 9.5 && 9.5 <= z1)
        y = z1 > z0 ? y0 + (y1 - y0) * (9.5 - z0) / (z1 - z0) : y1;
    }
    x.push_back(xs);
    b.push_back(2.0 * y);
  }
  auto integral = [&](auto f) {
    std::complex<double> s = 0.0;
    for (std::size_t i = 0; i + 1 < x.size(); ++i)
      s += 0.5 * (f(i) + f(i + 1)) * (x[i + 1] - x[i]);
    return s;
  };
  const double awp = integral([&](std::size_t i) { return std::complex<double>(b[i]); }).real();
  const double m1 =
      integral([&](std::size_t i) { return std::complex<double>(b[i] * x[i]); }).real();
  const double c55 = 24615.8 / 1.025 * 201.9;
  std::map<double, double> out;
  for (double w : omegas) {
    const double k = w * w / kGravity;
    const auto wave = [&](std::size_t i) { return std::polar(1.0, k * x[i]); };
    const std::complex<double> c = integral([&](std::size_t i) { return b[i] * wave(i); });
    const std::complex<double> m = integral([&](std::size_t i) { return b[i] * x[i] * wave(i); });
    const double det = awp * c55 - m1 * m1;
    out[w] = std::abs((c * c55 - m1 * m) / det);
  }
  return out;
}

TEST(RaoLimits, HeadSeaHeaveIsTheWaveAveragedOverTheWaterplane) {
  const Raos r = raos({"simulation.dofs=[heave, pitch]"}, kPi);
  std::vector<double> omegas;
  for (const hydro::RaoPoint& p : r.points)
    if (p.omega >= 0.15 - 1e-9 && p.omega <= 0.3 + 1e-9)
      omegas.push_back(p.omega);
  ASSERT_EQ(omegas.size(), 4u);
  const std::map<double, double> quasiStatic = staticHeaveOnTheWave(omegas);
  for (const hydro::RaoPoint& p : r.points) {
    if (!quasiStatic.count(p.omega))
      continue;
    const double heave = std::abs(p.motion[kHeave]);
    const double lambdaOverL = 2.0 * kPi * kGravity / (p.omega * p.omega) / 175.0;
    std::printf("lambda/L %.2f heave %.4f static on the wave %.4f\n", lambdaOverL, heave,
                quasiStatic.at(p.omega));
    // Measured: 0.9964/0.9960, 0.9885/0.9873, 0.9718/0.9692, 0.9415/0.9368 at lambda/L
    // 15.7, 8.8, 5.6, 3.9.
    EXPECT_REL_NEAR(heave, quasiStatic.at(p.omega), 0.01);
  }
}

TEST(RaoLimits, BeamSeasHeaveAndRoll) {
  for (const char* speed : {"0 kn", "20 kn"}) {
    const Raos r = raos({"simulation.dofs=[sway, heave, roll]", std::string("ship.speed=") + speed},
                        kPi / 2.0);
    for (const hydro::RaoPoint& p : r.points) {
      const double lambdaOverL = 2.0 * kPi * kGravity / (p.omega * p.omega) / 175.0;
      if (lambdaOverL > 3.0) {
        // Measured: within 0.8 % (1.0077 at lambda / L = 2.9).
        EXPECT_NEAR(std::abs(p.motion[kHeave]), 1.0, 0.02) << speed << " omega " << p.omega;
      }
      if (std::abs(p.omega - 0.1) < 1e-9) {
        // Roll follows the slope far below its resonance (0.36 rad/s): measured 0.9956.
        const double roll = std::abs(p.motion[kRoll]) * 180.0 / kPi / slopeDeg(p.omega);
        EXPECT_NEAR(roll, 1.0, 0.01) << speed;
      }
    }
  }
}

// Roll at resonance in beam seas with bilge keels and Ikeda's estimate linearised at the
// response: the peak is finite and of the size bilge keels allow, and larger waves give a
// smaller RAO (more damping at larger amplitude).
TEST(RaoLimits, RollResonanceWithEquivalentLinearDamping) {
  const std::vector<std::string> sets = {
      "simulation.dofs=[sway, heave, roll]",
      "damping.roll.ikeda={bilge_keel_length: 43.75 m, bilge_keel_breadth: 0.45 m}"};
  double peak[2] = {0.0, 0.0};
  const double amplitudes[2] = {0.5, 2.0};
  for (int i = 0; i < 2; ++i) {
    const Raos r = raos(sets, kPi / 2.0, amplitudes[i]);
    for (const hydro::RaoPoint& p : r.points) {
      EXPECT_TRUE(p.converged) << p.omega;
      EXPECT_GT(p.rollDamping, 0.0);
      peak[i] = std::max(peak[i], std::abs(p.motion[kRoll]) * 180.0 / kPi);
    }
  }
  std::printf("roll RAO peak %.3f deg/m at 0.5 m, %.3f deg/m at 2 m\n", peak[0], peak[1]);
  // Without viscous damping the peak is the potential damping's alone (the panel method's
  // B44 is 1e-4 of critical there): well above 50 deg/m.
  const Raos bare = raos({"simulation.dofs=[sway, heave, roll]"}, kPi / 2.0);
  double barePeak = 0.0;
  for (const hydro::RaoPoint& p : bare.points)
    barePeak = std::max(barePeak, std::abs(p.motion[kRoll]) * 180.0 / kPi);
  std::printf("without viscous damping %.3f deg/m\n", barePeak);
  EXPECT_GT(barePeak, 3.0 * peak[0]);
  EXPECT_LT(peak[0], 20.0);
  EXPECT_LT(peak[1], peak[0]);
}

}  // namespace
}  // namespace seaway::build
