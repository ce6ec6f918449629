#include "seaway/dynamics/simulator.h"

#include <array>
#include <cmath>

#include "seaway/forces/roll_damping.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway_test.h"

namespace seaway::dynamics {

using system::eulerRateMatrix;
using system::eulerRateMatrixDot;
namespace {

using test::CsvTable;
using test::dataPath;
using test::readCsv;

// A ship reduced to roll: rigid body with given roll inertia, linear restoring and damping.
std::unique_ptr<Model> rollOnlyModel(double w0, double zeta, double inertia = 1e8) {
  auto m = std::make_unique<Model>();
  m->body.mass = 1e6;
  m->body.inertiaCog = Vec3(inertia, 2 * inertia, 2 * inertia).asDiagonal();
  m->freeDofs = {false, false, false, true, false, false};
  Mat6 C = Mat6::Zero();
  C(kRoll, kRoll) = inertia * w0 * w0;
  m->add(std::make_unique<hydro::LinearRestoringForce>(C, Vec6::Zero(), Vec6::Zero()));
  m->add(std::make_unique<forces::RollDampingForce>(2 * zeta * w0 * inertia, 0.0, 0.0));
  return m;
}

// Steps the simulator to time t exactly (a shorter last step).
void advanceTo(Simulator& sim, State& s, double t, double dt) {
  while (s.t < t - 1e-12) {
    const double h = std::min(dt, t - s.t);
    ASSERT_TRUE(sim.step(s, h).ok);
  }
}

// Reference: tests/data/reference/roll_decay_analytic.csv (closed-form linear decay).
TEST(Simulator, LinearRollDecayMatchesClosedFormTo1e4Deg) {
  const CsvTable t = readCsv(dataPath("reference/roll_decay_analytic.csv"));
  ASSERT_FALSE(t.rows.empty());
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.text(i, "case") != "linear")
      continue;
    const double w0 = t.number(i, "w0_rad_s");
    const double zeta = t.number(i, "zeta");
    const double phi0 = deg2rad(t.number(i, "phi0_deg"));
    const double time = t.number(i, "t_s");
    const double expected = t.number(i, "phi_deg_exact");
    for (IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kAbm4}) {
      auto m = rollOnlyModel(w0, zeta);
      Simulator sim(*m, kind);
      Vec6 eta0 = Vec6::Zero();
      eta0[kRoll] = phi0;
      State s = sim.initialState(eta0, Vec6::Zero());
      const double dt = (2 * kPi / w0) / 200.0;
      // ABM4 keeps a fixed step: land on the output time with whole steps of a nearby dt.
      const double h = kind == IntegratorKind::kAbm4 && time > 0 ? time / std::ceil(time / dt) : dt;
      advanceTo(sim, s, time, h);
      EXPECT_NEAR(rad2deg(s.eta()[kRoll]), expected, 1e-4)
          << "w0 " << w0 << " zeta " << zeta << " t " << time << " integrator "
          << (kind == IntegratorKind::kRk4 ? "rk4" : "abm4");
    }
  }
}

// A test-only force model: roll restoring with a periodically varying GM (Mathieu).
class ParametricRestoring : public ForceModel {
 public:
  ParametricRestoring(double c44, double h, double we) : m_c(c44), m_h(h), m_we(we) {}
  std::string name() const override { return "parametric restoring"; }
  void evaluate(const StageContext& ctx, StageOutput& out) const override {
    out.f[kRoll] -= m_c * (1.0 + m_h * std::cos(m_we * ctx.ship.t)) * ctx.ship.eta[kRoll];
  }

 private:
  double m_c, m_h, m_we;
};

// Largest Floquet multiplier of phi'' + 2 zeta w0 phi' + w0^2 (1 + h cos(we t)) phi = 0 over one
// forcing period, integrated by the engine (two independent initial conditions).
double floquetMultiplier(double zeta, double ratio, double h) {
  const double w0 = 1.0, inertia = 1.0e6, we = ratio * w0;
  const double period = 2 * kPi / we;
  Eigen::Matrix2d mono;
  for (int col = 0; col < 2; ++col) {
    Model m;
    m.body.mass = 1.0;
    m.body.inertiaCog = Vec3(inertia, inertia, inertia).asDiagonal();
    m.freeDofs = {false, false, false, true, false, false};
    m.add(std::make_unique<ParametricRestoring>(inertia * w0 * w0, h, we));
    m.add(std::make_unique<forces::RollDampingForce>(2 * zeta * w0 * inertia, 0.0, 0.0));
    Simulator sim(m, IntegratorKind::kRk4);
    Vec6 eta0 = Vec6::Zero(), nu0 = Vec6::Zero();
    (col == 0 ? eta0 : nu0)[kRoll] = 1.0;
    State s = sim.initialState(eta0, nu0);
    const int n = 2000;
    for (int i = 0; i < n; ++i)
      sim.step(s, period / n);
    mono(0, col) = s.eta()[kRoll];
    mono(1, col) = s.nu()[kRoll];
  }
  return mono.eigenvalues().cwiseAbs().maxCoeff();
}

// Reference: tests/data/reference/damped_mathieu_thresholds.csv (Floquet + bisection).
TEST(Simulator, DampedMathieuStabilityFlipsWithin2PercentOfThreshold) {
  const CsvTable t = readCsv(dataPath("reference/damped_mathieu_thresholds.csv"));
  ASSERT_GE(t.rows.size(), 20u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const double zeta = t.number(i, "zeta");
    const double ratio = t.number(i, "we_over_w0");
    const double hc = t.number(i, "h_crit");
    if (hc == 0.0) {
      EXPECT_GT(floquetMultiplier(zeta, ratio, 0.02), 1.0 + 1e-7);
      continue;
    }
    // Undamped and stable, the multipliers lie on the unit circle (to round-off).
    const double eps = 1e-7;
    EXPECT_LT(floquetMultiplier(zeta, ratio, 0.98 * hc), 1.0 + eps)
        << "zeta " << zeta << " ratio " << ratio;
    EXPECT_GT(floquetMultiplier(zeta, ratio, 1.02 * hc), 1.0 + eps)
        << "zeta " << zeta << " ratio " << ratio;
  }
}

TEST(Simulator, FixedDofsKeepTheirVelocityAndDivergenceIsReported) {
  auto m = rollOnlyModel(0.5, 0.0);
  m->speed = 5.0;
  Simulator sim(*m, IntegratorKind::kRk4);
  Vec6 eta0 = Vec6::Zero();
  eta0[kRoll] = 0.1;
  State s = sim.initialState(eta0, Vec6::Zero());
  for (int i = 0; i < 100; ++i)
    ASSERT_TRUE(sim.step(s, 0.05).ok);
  EXPECT_DOUBLE_EQ(s.nu()[kSurge], 5.0);
  EXPECT_NEAR(s.eta()[kSurge], 25.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.eta()[kHeave], 0.0);
  // Negative stiffness: roll runs away and the run stops at the capsize limit.
  auto bad = rollOnlyModel(0.5, 0.0);
  Mat6 C = Mat6::Zero();
  C(kRoll, kRoll) = -1e9;
  bad->add(std::make_unique<hydro::LinearRestoringForce>(C, Vec6::Zero(), Vec6::Zero()));
  Simulator sim2(*bad, IntegratorKind::kRk4);
  State s2 = sim2.initialState(eta0, Vec6::Zero());
  StepStatus st;
  for (int i = 0; i < 10000 && st.ok; ++i)
    st = sim2.step(s2, 0.05);
  EXPECT_FALSE(st.ok);
  EXPECT_EQ(st.reason, StopReason::kCapsized);
  EXPECT_EQ(st.dof, kRoll);
  EXPECT_TRUE(s2.x.allFinite());
}

TEST(Simulator, ConservesEnergyWithoutDamping) {
  auto m = rollOnlyModel(0.4, 0.0);
  m->freeDofs.fill(true);
  Mat6 C = Mat6::Zero();
  C(kHeave, kHeave) = 2e7;
  C(kPitch, kPitch) = 5e9;
  C(kHeave, kPitch) = C(kPitch, kHeave) = 1e7;
  m->add(std::make_unique<hydro::LinearRestoringForce>(C, Vec6::Zero(), Vec6::Zero()));
  m->body.cog = Vec3(1.0, 0.0, 0.5);
  Simulator sim(*m, IntegratorKind::kRk4);
  Vec6 eta0 = Vec6::Zero();
  eta0[kRoll] = 0.05;
  eta0[kHeave] = 0.3;
  State s = sim.initialState(eta0, Vec6::Zero());
  const double e0 = sim.totalEnergy(s);
  for (int i = 0; i < 4000; ++i)
    ASSERT_TRUE(sim.step(s, 0.02).ok);
  EXPECT_REL_NEAR(sim.totalEnergy(s), e0, 1e-4);
}

}  // namespace
// The analytic rate of the Euler-rate transform (the carriage constraint's T' omega) against a
// central difference along the same rates.
TEST(Kinematics, EulerRateMatrixDotMatchesADifference) {
  for (const auto& [phi, theta, dphi, dtheta] : {std::array<double, 4>{0.3, -0.2, 0.7, -0.4},
                                                 {-1.1, 0.9, -0.2, 0.5},
                                                 {0.0, 0.0, 1.0, 1.0}}) {
    const double h = 1e-6;
    const Mat3 fd = (eulerRateMatrix(phi + h * dphi, theta + h * dtheta) -
                     eulerRateMatrix(phi - h * dphi, theta - h * dtheta)) /
                    (2.0 * h);
    EXPECT_LT((eulerRateMatrixDot(phi, theta, dphi, dtheta) - fd).cwiseAbs().maxCoeff(), 1e-7);
  }
}

}  // namespace seaway::dynamics
