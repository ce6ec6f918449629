// The roll gyrostabiliser (devices/gyrostabiliser.h) against the linear coupled roll and
// precession equations of Perez & Steinmann (2009):
//   I44 phi'' + B44 phi' + C44 phi = M cos(w t) - h alpha',
//   I_p alpha'' + B_p alpha' + C_p alpha = h phi',
// whose steady response is phi / M = Z_p / (Z_phi Z_p - w^2 h^2), alpha / phi = i w h / Z_p
// (Z = C - I w^2 + i w B): the time-domain amplitudes below, above and at the roll resonance,
// on a roll-only ship of the size of the 45 ft boat of resources/cases/boat45_*.yaml. Also
// the energy of the undamped coupled pair is conserved (the gyroscopic moments do no work),
// and bad input names its key.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <memory>

#include "seaway/case/case.h"
#include "seaway/devices/gyrostabiliser.h"
#include "seaway/dynamics/simulator.h"
#include "seaway/error.h"
#include "seaway/forces/roll_damping.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway_test.h"

namespace seaway::devices {
namespace {

using dynamics::Simulator;
using system::Model;
using system::State;

// A harmonic roll moment M cos(w t).
class HarmonicRollMoment : public system::ForceModel {
 public:
  HarmonicRollMoment(double amplitude, double omega) : m_a(amplitude), m_w(omega) {}
  std::string name() const override { return "harmonic roll moment"; }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override {
    out.f[kRoll] += m_a * std::cos(m_w * ctx.ship.t);
  }

 private:
  double m_a, m_w;
};

// A 20 t boat, roll period 4 s, 5 % of critical roll damping; a gyro of h = 12 kN m s.
constexpr double kMass = 2.0e4, kI44 = 2.0e4 * 1.6 * 1.6, kTroll = 4.0, kZeta = 0.05;
constexpr double kH = 1.2e4, kIp = 300.0;

double c44() {
  return kI44 * std::pow(2.0 * kPi / kTroll, 2);
}

void makeBoat(Model& m, double b44) {
  m.body.mass = kMass;
  m.body.cog = Vec3::Zero();
  m.body.inertiaCog = Vec3(kI44, 4.0 * kI44, 4.0 * kI44).asDiagonal();
  m.freeDofs = {false, false, false, true, false, false};
  Mat6 C = Mat6::Zero();
  C(kRoll, kRoll) = c44();
  m.add(std::make_unique<hydro::LinearRestoringForce>(C, Vec6::Zero(), Vec6::Zero()));
  if (b44 > 0.0)
    m.add(std::make_unique<forces::RollDampingForce>(b44, 0.0, 0.0));
}

struct Amplitudes {
  std::complex<double> roll, precession;  // complex amplitudes against cos(w t)
};

// Runs to a steady state and projects the last 10 periods onto cos and sin.
Amplitudes steadyResponse(const GyrostabiliserParams* gyro, double moment, double omega) {
  Model m;
  const double b44 = 2.0 * kZeta * std::sqrt(c44() * kI44);
  makeBoat(m, b44);
  m.add(std::make_unique<HarmonicRollMoment>(moment, omega));
  if (gyro)
    m.add(std::make_unique<Gyrostabiliser>("gyro", *gyro));
  Simulator sim(m, IntegratorKind::kRk4);
  State s = sim.initialState(Vec6::Zero(), Vec6::Zero());
  const double period = 2.0 * kPi / omega;
  const double dt = period / 400.0;
  const int settle = static_cast<int>(std::ceil(60.0 * kTroll / period));  // 12 decay times
  Amplitudes a{};
  const int cycles = 10;
  for (int k = 0; k < (settle + cycles) * 400; ++k) {
    EXPECT_TRUE(sim.step(s, dt).ok);
    if (k >= settle * 400) {
      const std::complex<double> e = std::exp(std::complex<double>(0.0, -omega * s.t));
      a.roll += s.x[kRoll] * e;
      if (gyro)
        a.precession += s.x[6] * e;
    }
  }
  const double n = cycles * 400.0 / 2.0;
  a.roll /= n;
  a.precession /= n;
  return a;
}

TEST(Gyrostabiliser, SteadyResponseMatchesTheLinearCoupledEquations) {
  const double wn = 2.0 * kPi / kTroll;
  GyrostabiliserParams g;
  g.angularMomentum = kH;
  g.gimbalInertia = kIp;
  g.stiffness = kIp * wn * wn;  // precession tuned to the roll
  g.damping = 2.0 * 0.3 * std::sqrt(g.stiffness * kIp);
  g.maxPrecession = 0.0;  // linear: no stops
  const double b44 = 2.0 * kZeta * std::sqrt(c44() * kI44);
  const double moment = 0.002 * c44();  // 0.11 deg of static heel: small angles
  for (const double ratio : {0.7, 1.0, 1.4}) {
    SCOPED_TRACE(ratio);
    const double w = ratio * wn;
    using C = std::complex<double>;
    const C zRoll(c44() - kI44 * w * w, w * b44);
    const C zGyro(g.stiffness - kIp * w * w, w * g.damping);
    const C roll = moment * zGyro / (zRoll * zGyro - w * w * kH * kH);
    const C precession = C(0.0, w * kH) / zGyro * roll;
    const Amplitudes td = steadyResponse(&g, moment, w);
    EXPECT_REL_NEAR(std::abs(td.roll), std::abs(roll), 2e-3);
    EXPECT_REL_NEAR(std::abs(td.precession), std::abs(precession), 2e-3);
    EXPECT_NEAR(std::arg(td.roll / roll), 0.0, 2e-3);
    // Without the gyro: the bare boat's response, larger at resonance.
    if (ratio == 1.0) {
      const Amplitudes bare = steadyResponse(nullptr, moment, w);
      EXPECT_REL_NEAR(std::abs(bare.roll), std::abs(moment / zRoll), 2e-3);
      EXPECT_LT(std::abs(td.roll), 0.5 * std::abs(bare.roll));  // the gyro halves it at least
    }
  }
}

TEST(Gyrostabiliser, UndampedRollAndPrecessionConserveEnergy) {
  Model m;
  makeBoat(m, 0.0);
  GyrostabiliserParams g;
  g.angularMomentum = kH;
  g.gimbalInertia = kIp;
  g.stiffness = 0.5 * kIp * std::pow(2.0 * kPi / kTroll, 2);
  g.maxPrecession = 0.0;
  m.add(std::make_unique<Gyrostabiliser>("gyro", g));
  Simulator sim(m, IntegratorKind::kRk4);
  Vec6 eta0 = Vec6::Zero();
  eta0[kRoll] = deg2rad(8.0);
  State s = sim.initialState(eta0, Vec6::Zero());
  const double e0 = sim.totalEnergy(s);
  double worst = 0.0, most = 0.0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_TRUE(sim.step(s, 0.005).ok);
    worst = std::max(worst, std::abs(sim.totalEnergy(s) - e0));
    most = std::max(most, std::abs(s.x[6]));
  }
  EXPECT_LT(worst / e0, 1e-6);
  EXPECT_GT(most, deg2rad(5.0));  // the gimbal swung: energy went back and forth
}

TEST(Gyrostabiliser, BadInputNamesTheKey) {
  const std::string base = R"(
name: bad
ship: {hull: {generate: "wigley:45 ft,4.2 m,1.1 m,0.2,0,1,2.4 m", panels: 300}, kg: 1.25 m,
       gyradius: [1.7 m, 3.4 m, 3.4 m]}
devices:
)";
  const auto error = [&](const std::string& entry) -> std::string {
    try {
      parseCase(base + "  - " + entry + "\n", "g.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << entry;
    return {};
  };
  EXPECT_NE(error("{type: gyrostabiliser, gimbal_inertia: 300}").find("angular_momentum"),
            std::string::npos);
  EXPECT_NE(error("{type: gyrostabiliser, angular_momentum: 1e4, gimbal_inertia: 300, "
                  "max_precession: 95 deg}")
                .find("devices.0.max_precession"),
            std::string::npos);
  EXPECT_NE(error("{type: gyrostabiliser, angular_momentum: 1e4, gimbal_inertia: 300, "
                  "max_torque: 5 kN m}")
                .find("control: torque"),
            std::string::npos);
  EXPECT_NE(error("{type: gyrostabiliser, angular_momentum: -1, gimbal_inertia: 300}")
                .find("devices.0.angular_momentum"),
            std::string::npos);
  // Spin inertia and rate give h.
  const Case c = parseCase(base +
                               "  - {type: gyrostabiliser, spin_inertia: 10, spin_rate: "
                               "6000 rpm, gimbal_inertia: 300}\n",
                           "g.yaml");
  ASSERT_EQ(c.devices.entries.size(), 1u);
  const auto* gyro = dynamic_cast<const GyrostabiliserEntry*>(c.devices.entries[0].get());
  ASSERT_NE(gyro, nullptr);
  EXPECT_REL_NEAR(gyro->params.angularMomentum, 10.0 * 6000.0 * 2.0 * kPi / 60.0, 1e-12);
}

}  // namespace
}  // namespace seaway::devices
