// The model builder's calm-water equilibrium (build/build.cpp findEquilibrium): the hull's
// free-floating equilibrium (geometry::equilibrium) converged on the pressure force the run
// integrates. Checked against the wall-sided formula for a box barge, which the builder does
// not use: GZ = sin(phi) (GM + BM tan^2(phi) / 2) (e.g. Biran & Lopez-Pulido, Ship Hydrostatics
// and Stability, the wall-sided formula), so with GM < 0 upright the ship lolls to
// tan(phi) = sqrt(-2 GM / BM), where its metacentric height is -2 GM / cos(phi).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "record_run.h"
#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/units.h"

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

}  // namespace
}  // namespace seaway
