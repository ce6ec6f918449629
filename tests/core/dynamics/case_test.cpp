#include "seaway/case/case.h"

#include <cmath>

#include "seaway/build/build.h"
#include "seaway/build/loads_section.h"
#include "seaway/build/roll_damping_section.h"

#include "seaway/error.h"
#include "seaway/units.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const char* kMinimal = R"(ship:
  hull: "box:100,20,5,10"
  kg: 6 m
  gyradius: [7 m, 28 m, 28 m]
)";

// Parses and expects an InputError naming line and key.
void expectError(const std::string& yaml, int line, const std::string& key,
                 const std::vector<std::string>& sets = {}) {
  try {
    parseCase(yaml, "bad.yaml", sets);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    if (line > 0) {
      EXPECT_EQ(e.line(), line) << e.what();
    }
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(CaseFile, ReadsValuesWithUnitsAndDefaults) {
  const std::string yaml = std::string(kMinimal) + R"(  speed: 10 kn
  initial: {roll: 5 deg, heave: 0.2 m}
waves: {type: regular, height: 4 m, period: 10 s, heading: 150 deg}
damping: {roll: {linear: 0.05 critical, quadratic: 1e8}}
simulation: {duration: 10 min, dt: 0.05 s, integrator: abm4, dofs: [heave, roll, pitch]}
)";
  const Case c = parseCase(yaml, "case.yaml");
  EXPECT_DOUBLE_EQ(c.ship.speed, 10 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(c.ship.initialOffset[kRoll], deg2rad(5));
  EXPECT_DOUBLE_EQ(c.waves.amplitude, 2.0);
  EXPECT_DOUBLE_EQ(c.waves.period, 10.0);
  EXPECT_DOUBLE_EQ(c.waves.heading, deg2rad(150));
  EXPECT_DOUBLE_EQ(*build::rollDampingSpec(c).linearCriticalFraction, 0.05);
  EXPECT_DOUBLE_EQ(c.simulation.duration, 600.0);
  EXPECT_EQ(c.simulation.integrator, IntegratorKind::kAbm4);
  EXPECT_FALSE(c.simulation.freeDofs[kSurge]);
  EXPECT_TRUE(c.simulation.freeDofs[kRoll]);
  EXPECT_EQ(c.hydro.level, HydroLevel::kBodyNonlinearFk);
}

TEST(CaseFile, OverridesSetAnyKey) {
  const Case c = parseCase(kMinimal, "case.yaml",
                           {"ship.speed=12 kn", "simulation.dt=0.1", "waves.type=irregular",
                            "waves.spectrum=jonswap", "waves.hs=3 m", "waves.tp=9 s"});
  EXPECT_DOUBLE_EQ(c.ship.speed, 12 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(c.simulation.dt, 0.1);
  EXPECT_EQ(c.waves.type, waves::WaveType::kIrregular);
  EXPECT_DOUBLE_EQ(c.waves.hs, 3.0);
}

TEST(CaseFile, ErrorsNameFileLineAndKey) {
  expectError(std::string(kMinimal) + "  draft: -3 m\n", 5, "ship.draft");
  expectError(std::string(kMinimal) + "  speeed: 3 kn\n", 5, "ship.speeed");
  expectError(std::string(kMinimal) + "  speed: fast\n", 5, "ship.speed");
  expectError(std::string(kMinimal) + "  speed: 3 m\n", 5, "ship.speed");
  expectError(std::string(kMinimal) + "simulation: {integrator: euler}\n", 5,
              "simulation.integrator");
  expectError(std::string(kMinimal) + "waves: {type: regular, height: 2 m}\n", 5, "waves");
  // A missing key is reported at the start of its mapping.
  expectError("ship:\n  kg: 6 m\n  gyradius: [7 m, 28 m, 28 m]\n", 2, "ship.hull");
  expectError(kMinimal, 0, "ship.speed", {"ship.speed=-1 kn"});
  // A unit of another quantity: located, and its parts kept for the studio's languages.
  try {
    parseCase(std::string(kMinimal) + "  speed: 3 m\n", "unit.yaml");
    ADD_FAILURE();
  } catch (const QuantityError& e) {
    EXPECT_EQ(e.file(), "unit.yaml");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.key(), "ship.speed");
    EXPECT_EQ(e.problem().kind, QuantityProblem::Kind::kOtherQuantity);
    EXPECT_EQ(e.problem().found, Quantity::kLength);
    EXPECT_EQ(e.problem().expected, Quantity::kSpeed);
  }
  // Malformed YAML: the line of the syntax error.
  try {
    parseCase("ship: [1, 2\n  kg: 3\n", "bad.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(e.file(), "bad.yaml");
  }
}

}  // namespace
}  // namespace seaway

namespace seaway {
namespace {

// Ikeda's estimate from the S175 form (bilge keels 0.25 Lpp x 0.45 m): a few percent of
// critical, more with bilge keels than without.
TEST(CaseFile, IkedaRollDampingFromTheHullForm) {
  const std::string base = R"(ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
hydrodynamics: {added_mass: {diagonal: [0, 0, 2.5e7, 3.4e8, 3.5e10, 0]}}
)";
  const auto bare =
      build::buildModel(parseCase(base + "damping: {roll: {ikeda: true}}\n", "a.yaml"));
  const auto keels = build::buildModel(parseCase(
      base + "damping: {roll: {ikeda: {bilge_keel_length: 43.75 m, bilge_keel_breadth: 0.45 m}}}\n",
      "b.yaml"));
  const build::CaseRollDamping* b = build::rollDamping(*bare.model);
  const build::CaseRollDamping* k = build::rollDamping(*keels.model);
  ASSERT_TRUE(b && k);
  EXPECT_GT(b->b1(), 0.0);
  EXPECT_GT(k->b1() + k->b2(), b->b1() + b->b2());
  const double i44 = keels.model->body.massMatrix()(kRoll, kRoll) + 3.4e8;
  const double zeta = k->ikedaB44 / (2.0 * std::sqrt(i44 * keels.restoring(kRoll, kRoll)));
  EXPECT_GT(zeta, 0.01);
  EXPECT_LT(zeta, 0.10);
}

// The `damping` section is a registered force-model section (build/roll_damping_section.h):
// without it a case has the defaults and its model no roll damping; its fraction of critical
// is resolved against (I44 + A44) and C44 at the equilibrium; setting it on a case places it in
// the registry's order (after green_water), and the frequency domain's equivalent damping is
// the built model's.
TEST(CaseFile, RollDampingIsARegisteredSection) {
  const Case bare = parseCase(kMinimal, "bare.yaml");
  EXPECT_FALSE(build::rollDampingSpec(bare).ikeda);
  EXPECT_FALSE(build::rollDampingSpec(bare).linearCriticalFraction);
  const build::BuiltModel none = build::buildModel(bare);
  EXPECT_EQ(build::rollDamping(*none.model), nullptr);
  EXPECT_EQ(build::equivalentRollDamping(none, 0.5, 0.1), 0.0);

  Case c = parseCase(std::string(kMinimal) + "green_water: {}\n", "c.yaml");
  build::RollDampingSpec spec;
  spec.linearCriticalFraction = 0.05;
  spec.quadratic = 2e7;
  build::setRollDampingSpec(c, spec);
  ASSERT_EQ(c.sections.size(), 2u);
  EXPECT_EQ(c.sections[0]->key, "green_water");
  EXPECT_EQ(c.sections[1]->key, "damping");
  const build::BuiltModel built = build::buildModel(c);
  const build::CaseRollDamping* d = build::rollDamping(*built.model);
  ASSERT_NE(d, nullptr);
  const double i44 = built.model->body.massMatrix()(kRoll, kRoll);
  EXPECT_NEAR(d->b1(), 0.1 * std::sqrt(i44 * built.restoring(kRoll, kRoll)), 1e-9 * d->b1());
  EXPECT_EQ(d->b2(), 2e7);
  const double w = 0.6, a = 0.2;
  EXPECT_DOUBLE_EQ(build::equivalentRollDamping(built, w, a), d->equivalentLinear(a, w));
}

// The `loads` section too: the registry lists the four sections in the order their models are
// built (the loads last, after every model whose forces they place); without it the settings
// are off, with it they are the section's, and a program's settings take the section's place.
TEST(CaseFile, LoadsIsARegisteredSection) {
  std::vector<std::string> keys;
  for (const SectionType* t : sectionTypes())
    keys.push_back(t->key);
  EXPECT_EQ(keys, (std::vector<std::string>{"propulsion", "green_water", "damping", "loads"}));
  const Case bare = parseCase(kMinimal, "bare.yaml");
  EXPECT_FALSE(build::loadsSpec(bare).enabled);
  Case c = parseCase(std::string(kMinimal) +
                         "loads: {stations: [-20 m, 0 m, 20 m], time_series: true,\n"
                         "        mass_items: [{mass: 1000 t, x: [-50 m, 50 m]}]}\n"
                         "damping: {roll: {linear: 1e7}}\n",
                     "c.yaml");
  ASSERT_EQ(c.sections.size(), 2u);
  EXPECT_EQ(c.sections[0]->key, "damping");
  EXPECT_EQ(c.sections[1]->key, "loads");
  LoadsSpec spec = build::loadsSpec(c);
  ASSERT_TRUE(spec.enabled);
  EXPECT_EQ(spec.stations, (std::vector<double>{-20.0, 0.0, 20.0}));
  EXPECT_EQ(spec.line, 5);
  spec.timeSeries = false;
  build::setLoadsSpec(c, spec);
  ASSERT_EQ(c.sections.size(), 2u);
  EXPECT_EQ(c.sections[1]->key, "loads");
  EXPECT_FALSE(build::loadsSpec(c).timeSeries);
  Case d = parseCase(std::string(kMinimal) + "damping: {roll: {linear: 1e7}}\n", "d.yaml");
  build::setLoadsSpec(d, spec);
  ASSERT_EQ(d.sections.size(), 2u);
  EXPECT_EQ(d.sections[1]->key, "loads");
}

}  // namespace
}  // namespace seaway
