// The model builder's calm-water equilibrium (build/build.cpp findEquilibrium): the hull's
// free-floating equilibrium (geometry::equilibrium, balancing the pressure on the wetted faces
// the run integrates, with no second solver). Checked against the wall-sided formula for a box
// barge, which the builder does not use: GZ = sin(phi) (GM + BM tan^2(phi) / 2) (e.g. Biran &
// Lopez-Pulido, Ship Hydrostatics and Stability, the wall-sided formula), so with GM < 0
// upright the ship lolls to tan(phi) = sqrt(-2 GM / BM), where its metacentric height is
// -2 GM / cos(phi).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "record_run.h"
#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/units.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// A box barge L 100 m, B 20 m, T 5 m, D 12 m: KB 2.5 m, BM = B^2 / (12 T) = 6.667 m.
std::string barge(double kg, const std::string& more = "") {
  return "name: loll\nship:\n  hull: \"box:100,20,5,12@3000\"\n  draft: 5 m\n  kg: " +
         std::to_string(kg) +
         " m\n  gyradius: [7 m, 28 m, 28 m]\nsimulation: {duration: 20 s, dt: 0.05 s}\n" + more;
}

TEST(BuiltEquilibrium, ANegativeUprightGmFloatsAtTheAngleOfLoll) {
  const double bm = 20.0 * 20.0 / (12.0 * 5.0), kb = 2.5;
  for (double kg : {9.5, 9.8}) {
    SCOPED_TRACE(kg);
    const double gm = kb + bm - kg;  // negative: unstable upright
    ASSERT_LT(gm, 0.0);
    const build::BuiltModel built = build::buildModel(parseCase(barge(kg), "loll.yaml"));
    const double loll = std::atan(std::sqrt(-2.0 * gm / bm));
    // Either side; the wedges of a wall-sided box are equal, so the waterplane still passes
    // through the body origin (z 0 at the design waterline) and the trim stays zero.
    EXPECT_NEAR(std::abs(built.equilibrium[kRoll]), loll, 1e-7);
    EXPECT_NEAR(built.equilibrium[kHeave], 0.0, 1e-6);
    EXPECT_NEAR(built.equilibrium[kPitch], 0.0, 1e-9);
    const double gmLoll = -2.0 * gm / std::cos(loll);
    EXPECT_NEAR(built.gmt, gmLoll, 1e-5 * gmLoll);
    // A calm-water run starts at rest there and stays: within the roll the equilibrium's
    // tolerance leaves (a moment of 1e-9 of the weight times the hull's size over C44: 1.5e-7
    // rad at kg 9.5 m).
    const build::MemoryRecorder rec = test::recordRun(parseCase(barge(kg), "loll.yaml"));
    double roll = 0.0;
    for (double r : rec.series("roll_deg"))
      roll = std::max(roll, std::abs(deg2rad(r) - built.equilibrium[kRoll]));
    EXPECT_LT(roll, 1.5e-7);
  }
}

TEST(BuiltEquilibrium, AShipStableAtNoHeelIsRefusedNamingItsCentreOfGravity) {
  // kg 30 m on a 12 m deep box: GZ negative at every heel.
  try {
    build::buildModel(parseCase(barge(30.0), "capsizes.yaml"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ship.kg");
    EXPECT_NE(std::string(e.what()).find("no stable heel"), std::string::npos) << e.what();
  }
}

TEST(BuiltEquilibrium, APositiveGmFloatsUpright) {
  const build::BuiltModel built = build::buildModel(parseCase(barge(6.0), "upright.yaml"));
  EXPECT_NEAR(built.equilibrium[kRoll], 0.0, 1e-9);
  EXPECT_NEAR(built.equilibrium[kHeave], 0.0, 1e-6);
  EXPECT_NEAR(built.gmt, 2.5 + 20.0 * 20.0 / 60.0 - 6.0, 1e-3);
}

// An imported shell that is not closed under water (the KCS model STL of resources/hulls, SIMMAN
// 2008; its transom is open) floats where the pressure on its faces balances its weight, the
// force the run integrates (hydro::NonlinearPressureForce, a code path of its own), so that a
// calm run starts at rest. The centre of the volume the divergence theorem gives is not that
// point on an open shell: a balance of moments about it would leave a pitch moment of about
// 2e-6 of the weight times the hull's size (measured), which the builder used to remove with
// its own Newton on the pressure force.
TEST(BuiltEquilibrium, AnOpenShellFloatsWhereThePressureOnItsFacesBalancesItsWeight) {
  const std::string text =
      "name: kcs\nship:\n  hull: {file: \"" + test::sourcePath("resources/hulls/kcs_model_mm.stl") +
      "\", scale: 0.03789, origin: [115 m, 0 m, 0 m]}\n  draft: 10.8 m\n  kg: 7.28 m\n"
      "  gyradius: [9 m, 57 m, 57 m]\n"
      "simulation: {duration: 20 s, dt: 0.05 s, dofs: [heave, roll, pitch]}\n";
  const Case c = parseCase(text, "kcs.yaml");
  const build::BuiltModel built = build::buildModel(c);
  const system::Model& m = *built.model;
  const double weight = m.body.mass * m.g;
  const double size = m.hull.bounds().extent().norm();
  const Vec6 tau =
      build::calmWaterForce(m.hull, m.rho, m.g, m.body.mass, m.body.cog, built.equilibrium);
  EXPECT_LT(std::abs(tau[kHeave]), 1e-9 * weight);
  EXPECT_LT(std::abs(tau[kRoll]), 1e-9 * weight * size);
  EXPECT_LT(std::abs(tau[kPitch]), 1e-9 * weight * size);
  // The shell is open under water there, and the volume's centre is off the pressure's line.
  geometry::HydrostaticsOptions opt;
  opt.rho = m.rho;
  opt.g = m.g;
  opt.cog = m.body.cog;
  const double zBase = m.hull.bounds().min.z();
  const double heel = built.equilibrium[kRoll], trim = built.equilibrium[kPitch];
  const double draft = -built.equilibrium[kHeave] / (std::cos(heel) * std::cos(trim)) - zBase;
  const geometry::Hydrostatics h = geometry::hydrostatics(m.hull, {draft, heel, trim}, opt);
  EXPECT_GT(h.closureError, 1e-5 * h.waterplaneArea);
  const Mat3 R = rotationEB(heel, trim, 0.0);
  const double volumePitch =
      -(m.rho * m.g * h.volume * (R * h.centreOfBuoyancy).x() - weight * (R * m.body.cog).x());
  EXPECT_GT(std::abs(volumePitch), 1e-7 * weight * size);
  // A calm run stays at rest: within 1e-7 rad of its trim and heel. Heave, roll and pitch only:
  // the opening leaves a net horizontal force of the pressure, which would set the shell
  // moving ahead (0.03 m in 10 s).
  const build::MemoryRecorder rec = test::recordRun(c);
  double angle = 0.0;
  const std::vector<double> roll = rec.series("roll_deg"), pitch = rec.series("pitch_deg");
  for (std::size_t i = 0; i < roll.size(); ++i) {
    angle = std::max(angle, std::abs(deg2rad(roll[i]) - heel));
    angle = std::max(angle, std::abs(deg2rad(pitch[i]) - trim));
  }
  EXPECT_LT(angle, 1e-7);
}

}  // namespace
}  // namespace seaway
