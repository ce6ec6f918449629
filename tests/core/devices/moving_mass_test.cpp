#include "seaway/devices/moving_mass.h"

#include <cmath>
#include <memory>

#include "energy_test_ship.h"
#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/case/controller_types.h"
#include "seaway/control/controller.h"
#include "seaway/dynamics/simulator.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::devices {
namespace {

using dynamics::Simulator;
using system::Model;
using system::State;

// The S175 of the sample cases at the body-linear level with a locked mass moved 10 m to port
// and heavy roll damping, run to rest.
double staticHeel(double massTonnes, const std::string& level, double* expectedTan) {
  const std::string text = R"(
name: heel
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
hydrodynamics: {level: )" + level +
                           R"(}
damping:
  roll: {linear: 0.7 critical}
devices:
  - {type: moving-mass, mode: locked, mass: )" +
                           std::to_string(massTonnes) +
                           R"( t, position: [0 m, 0 m, 5 m], direction: [0, 1, 0],
     initial_position: 10 m}
simulation: {duration: 300 s, dt: 0.1 s, dofs: [heave, roll, pitch]}
)";
  const Case c = parseCase(text, "heel.yaml");
  build::BuiltModel built = build::buildModel(c);
  const double delta = built.model->body.mass;
  *expectedTan = massTonnes * 1e3 * 10.0 / (delta * built.gmt);
  Simulator sim(*built.model, IntegratorKind::kRk4);
  State s = sim.initialState(built.equilibrium, Vec6::Zero());
  while (s.t < 300.0) {
    if (!sim.step(s, 0.1).ok)
      return 0.0;
  }
  return s.eta()[kRoll] - built.equilibrium[kRoll];
}

// Static heel of a shifted mass: tan(heel) = m y / (Displacement GM) within 1 % (PHYSICS.md 6),
// heel to port (negative roll) for a mass moved to port. The S175 values of
// tests/data/reference/utube_tank_example.csv (100 t and 250 t moved 10 m) imply a
// displacement times GM 3 % below that of our S175 model at KG 9.55 m: checked within 4 %.
TEST(MovingMass, StaticHeelMatchesMetacentricFormula) {
  const test::CsvTable t = test::readCsv(test::dataPath("reference/utube_tank_example.csv"));
  double ref100 = 0.0, ref250 = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    if (t.text(i, "quantity") == "S175_heel_mass_100t_moved_10.0m_deg")
      ref100 = t.number(i, "value");
    if (t.text(i, "quantity") == "S175_heel_mass_250t_moved_10.0m_deg")
      ref250 = t.number(i, "value");
  }
  for (const auto& [tonnes, ref] : {std::pair{100.0, ref100}, std::pair{250.0, ref250}}) {
    double expectedTan = 0.0;
    const double heel = staticHeel(tonnes, "body-linear", &expectedTan);
    EXPECT_LT(heel, 0.0);
    EXPECT_REL_NEAR(std::tan(-heel), expectedTan, 0.01) << tonnes << " t";
    EXPECT_REL_NEAR(rad2deg(-heel), ref, 0.04) << tonnes << " t";
  }
}

// A ship with body-linear restoring and a passive mass on a spring across the deck, off the
// centre of gravity and above it, no damping and no waves: total energy conserved within
// 0.1 % over 100 roll periods.
TEST(MovingMass, ShipPlusMassConservesEnergy) {
  Model m;
  const double c44 = makeEnergyTestShip(m);
  const double tRoll = 2.0 * kPi * std::sqrt(m.body.inertiaOrigin()(0, 0) / c44);
  MovingMassParams p;
  p.mass = 0.01 * m.body.mass;
  p.origin = Vec3(30.0, 0.0, 8.0);
  p.direction = Vec3(0.1, 1.0, 0.05).normalized();
  p.stiffness = p.mass * std::pow(2.0 * kPi / tRoll, 2);
  p.initialPosition = 2.0;
  m.add(std::make_unique<MovingMass>("mm", p, kGravity));
  Simulator sim(m, IntegratorKind::kRk4);
  Vec6 eta0 = Vec6::Zero();
  eta0[kRoll] = deg2rad(5.0);
  State s = sim.initialState(eta0, Vec6::Zero());
  const double e0 = sim.totalEnergy(s);
  const double dt = tRoll / 400.0;
  double worst = 0.0, maxX = 0.0;
  while (s.t < 100.0 * tRoll) {
    ASSERT_TRUE(sim.step(s, dt).ok);
    worst = std::max(worst, std::abs(sim.totalEnergy(s) - e0));
    maxX = std::max(maxX, std::abs(s.x[6]));
  }
  EXPECT_LT(worst / e0, 1e-3);
  EXPECT_GT(maxX, 2.0);
}

// The active law (a PID law on the drive force, control/controller.h): target from roll angle
// and rate gains, clamped to the stroke; the mass keeps only its drive's lag as a state.
TEST(MovingMass, ActiveTargetIsClampedToStroke) {
  MovingMassParams p;
  p.mode = MovingMassParams::Mode::kActive;
  p.mass = 1e5;
  p.stroke = 5.0;
  MovingMass mm("mm", p, kGravity);
  EXPECT_EQ(mm.stateCount(), 1);
  ControllerSpec spec;
  spec.name = "mm";
  spec.type = "pid";
  auto pid = std::make_shared<PidSettings>();
  pid->setpoint = {{"roll", 100.0}, {"roll_rate", 10.0}};
  pid->setpointLimit = 5.0;
  pid->measured = "mm.position";
  pid->kp = 2.0;
  spec.settings = pid;
  const auto law = makeLaw(spec, 0.0);
  EXPECT_EQ(law->inputNames(), (std::vector<std::string>{"roll", "roll_rate", "mm.position"}));
  law->setInputUnits({"rad", "rad/s", "m"});
  EXPECT_EQ(law->columnNames(), std::vector<std::string>{"mm_target_m"});
  Eigen::VectorXd z = Eigen::VectorXd::Zero(1);
  double out = 0.0;
  const double small[3] = {0.01, 0.02, 0.2};
  law->compute(0.0, small, z, nullptr, &out);
  EXPECT_NEAR(out, 2.0 * (1.2 - 0.2), 1e-12);
  const double large[3] = {0.2, 0.02, 0.0};
  law->compute(0.0, large, z, nullptr, &out);
  EXPECT_NEAR(out, 2.0 * 5.0, 1e-12);
}

// Bad input names the key: a moving mass needs its mass; an active one has no spring.
TEST(MovingMass, BadInputThrowsInputError) {
  const std::string base = R"(
name: bad
ship: {hull: {generate: "s175:15.4"}, kg: 9.55 m, gyradius: [8.33 m, 42 m, 42 m]}
devices:
)";
  EXPECT_THROW(parseCase(base + "  - {type: moving-mass, position: [0, 0, 0]}\n", "b.yaml"),
               InputError);
  EXPECT_THROW(parseCase(base + "  - {type: moving-mass, mode: active, mass: 1 t, stiffness: 1,"
                                " target: {angle_gain: 1}, pid: {kp: 1}}\n",
                         "b.yaml"),
               InputError);
  EXPECT_THROW(parseCase(base + "  - {type: u-tube-tank, centre_distance: 20 m, "
                                "reservoir_width: 3 m, fill_height: 2 m, mass_fraction: 1 %}\n",
                         "b.yaml"),
               InputError);
  try {
    parseCase(base + "  - {type: moving-mass, mass: 1 t, strok: 2 m}\n", "b.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("strok"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seaway::devices
