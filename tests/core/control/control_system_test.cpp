// Control laws as components on the signal bus (dynamics/control_system.h): several laws at
// once on the S175 stabiliser case (resources/cases/stabilisers_s175_fins.yaml), the rudder's
// command the sum of the autopilot and rudder roll stabilisation, the fins' their own law;
// the list form of the case equal to the shorthand it replaces; the laws on the devices; and
// the errors of a law that names a signal or command the ship does not have.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "record_run.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/control/controller.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const char* const kCase = "resources/cases/stabilisers_s175_fins.yaml";

struct Recorded {
  build::MemoryRecorder rec;
  std::vector<std::string> columns;
  double rmsRoll = 0.0;
};

Recorded runCase(const std::string& path, std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"simulation.duration=200 s", "ship.hull.panels=600"});
  build::RunOptions options;
  options.statsFrom = 100.0;
  build::RunSummary s;
  Recorded r;
  r.rec = test::recordRun(loadCase(test::sourcePath(path), overrides), options, &s);
  r.columns = r.rec.columns();
  r.rmsRoll = s.stats.at("roll_deg").rms();
  return r;
}

// The autopilot of the case without its integral (so its command follows from the recorded
// heading error and yaw rate), then the laws under test.
const std::string kAutopilot = "{type: autopilot, heading: 0 deg, kp: 2.0, kd: 5 s}";
const std::string kRudderRoll =
    "{type: feedback, name: rrs, gains: {roll_rate: -5 s}, outputs: [rudder.angle]}";
const std::string kActiveFins =
    "{type: feedback, name: fins, gains: {roll_rate: -4 s}, outputs: fin.angle}";

std::string controlList(const std::vector<std::string>& laws) {
  std::string s = "control=[";
  for (std::size_t i = 0; i < laws.size(); ++i)
    s += (i ? ", " : "") + laws[i];
  return s + "]";
}

TEST(ControlSystem, RudderRollStabilisationAndActiveFinsTogether) {
  const Recorded autopilot = runCase(kCase, {controlList({kAutopilot})});
  const Recorded rudder = runCase(kCase, {controlList({kAutopilot, kRudderRoll})});
  const Recorded fins = runCase(kCase, {controlList({kAutopilot, kActiveFins})});
  const Recorded both = runCase(kCase, {controlList({kAutopilot, kRudderRoll, kActiveFins})});
  // Each law adds roll damping; both together take more roll out than either alone.
  EXPECT_LT(rudder.rmsRoll, 0.95 * autopilot.rmsRoll);
  EXPECT_LT(fins.rmsRoll, 0.8 * autopilot.rmsRoll);
  EXPECT_LT(both.rmsRoll, 0.97 * std::min(rudder.rmsRoll, fins.rmsRoll));
  // The commands at every recorded instant, from the recorded motions: the rudder's the sum of
  // the autopilot (saturated at the rudder's 30 deg) and -5 s p; the fins' -4 s p; each
  // clamped by its servo's limit.
  const auto& rec = both.rec;
  const auto psiErr = rec.series("heading_error_deg"), r = rec.series("r_deg_s"),
             p = rec.series("p_deg_s"), rudderCmd = rec.series("rudder_command_deg"),
             finCmd = rec.series("fin_command_deg");
  ASSERT_GT(p.size(), 300u);
  for (const auto* column : {&psiErr, &r, &rudderCmd, &finCmd})
    ASSERT_EQ(column->size(), p.size());
  double pMax = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ap = std::clamp(2.0 * psiErr[i] + 5.0 * r[i], -30.0, 30.0);
    EXPECT_NEAR(rudderCmd[i], std::clamp(ap - 5.0 * p[i], -30.0, 30.0), 1e-9) << "row " << i;
    EXPECT_NEAR(finCmd[i], std::clamp(-4.0 * p[i], -25.0, 25.0), 1e-9) << "row " << i;
    pMax = std::max(pMax, std::abs(p[i]));
  }
  EXPECT_GT(pMax, 0.3);  // the ship rolls: the check above is not one of zeros
}

// Two laws on one fin add up: two halves of a gain give the whole gain's run, to the bit.
TEST(ControlSystem, LawsOnOneActuatorAddUp) {
  const Recorded whole = runCase(kCase, {controlList({kAutopilot, kActiveFins})});
  const std::string half =
      "{type: feedback, name: half_a, gains: {roll_rate: -2 s}, outputs: [fin.angle]}";
  const std::string otherHalf =
      "{type: feedback, name: half_b, gains: {roll_rate: -2}, outputs: [fin.angle]}";
  const Recorded halves = runCase(kCase, {controlList({kAutopilot, half, otherHalf})});
  EXPECT_EQ(whole.columns, halves.columns);
  EXPECT_EQ(whole.rec.rows(), halves.rec.rows());
}

// The list form reproduces the shorthand of the first versions bit for bit (the sample cases
// and sweeps keep `control.roll_stabiliser.mode`).
TEST(ControlSystem, ListFormEqualsTheShorthand) {
  const std::string autopilot =
      "{type: autopilot, heading: 0 deg, kp: 2.0, ki: 0.02, kd: 5 s, integral_limit: 5 deg}";
  const Recorded shorthand = runCase(kCase, {"control.roll_stabiliser.mode=active_fins"});
  const Recorded list = runCase(kCase, {controlList({autopilot, kActiveFins})});
  EXPECT_EQ(shorthand.rec.rows(), list.rec.rows());
  // Rudder roll stabilisation: the shorthand takes the fins off.
  const Recorded rrsShorthand = runCase(kCase, {"control.roll_stabiliser.mode=rudder"});
  const Recorded rrsList = runCase(
      kCase,
      {controlList({autopilot, kRudderRoll}),
       "appendages=[" + std::string("{name: rudder, role: rudder, position: [-86 m, 0 m, -1.5 m], "
                                    "dihedral: 90 deg, span: 7.5 m, root_chord: 4.8 m, "
                                    "tip_chord: 4.0 m, aspect_ratio: 3.4, servo: "
                                    "{time_constant: 0.3 s, rate: 6 deg/s, max_angle: 30 deg}}]")});
  EXPECT_EQ(rrsShorthand.rec.rows(), rrsList.rec.rows());
}

// A tank's pump and a moving mass's drive driven by laws of the list form equal their
// shorthands.
TEST(ControlSystem, DeviceLawsEqualTheirShorthands) {
  const Recorded tankShorthand = runCase("resources/cases/s175_beam_seas_tank_active.yaml", {});
  const Recorded tankList =
      runCase("resources/cases/s175_beam_seas_tank_active.yaml",
              {"devices.0.pump={time: 1 s, max_pressure: 1.0e5}",
               "control=[{type: feedback, name: tank_pump, gains: {roll: -1.0e5, roll_rate: 0}, "
               "outputs: [tank.pressure]}]"});
  EXPECT_EQ(tankShorthand.rec.rows(), tankList.rec.rows());
  EXPECT_NE(tankShorthand.rmsRoll, 0.0);
}

Case parseControl(const std::string& control) {
  return loadCase(test::sourcePath(kCase), {controlList({control})});
}

// Names a law reads or writes are checked when the model is built, with the case's file,
// line and key.
TEST(ControlSystem, UnknownSignalsAndCommandsAreInputErrors) {
  const auto buildError = [](const std::string& law) -> std::string {
    const Case c = parseControl(law);
    try {
      build::Run run(c);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.file()).find("stabilisers_s175_fins.yaml"), std::string::npos);
      EXPECT_EQ(e.key(), "control.0");
      return e.what();
    }
    ADD_FAILURE() << "no error for " << law;
    return {};
  };
  EXPECT_NE(buildError("{type: feedback, gains: {roll_accel: 1}, outputs: [fin.angle]}")
                .find("no signal 'roll_accel'"),
            std::string::npos);
  EXPECT_NE(buildError("{type: feedback, gains: {roll: 1}, outputs: [fins.angle]}")
                .find("no actuator command 'fins.angle'"),
            std::string::npos);
  // A sensor is not a command.
  EXPECT_NE(buildError("{type: feedback, gains: {roll: 1}, outputs: [roll_rate]}")
                .find("no actuator command 'roll_rate'"),
            std::string::npos);
  EXPECT_THROW(parseControl("{type: feedback, gains: {roll: 1}}"), InputError);
  EXPECT_THROW(parseControl("{type: pid, outputs: [fin.angle]}"), InputError);  // measured
  EXPECT_THROW(parseControl("{type: integral, outputs: [fin.angle]}"), InputError);
  EXPECT_THROW(parseControl("{type: feedback, gains: {roll: 1 m}, outputs: [fin.angle]}"),
               InputError);
  EXPECT_THROW(loadCase(test::sourcePath(kCase), {controlList({kActiveFins, kActiveFins})}),
               InputError);
}

}  // namespace
}  // namespace seaway
