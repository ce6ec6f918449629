// seaway bem: WAMIT files from a generated hemisphere in deep and finite depth, and exit status
// 2 for bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "seaway/hydro/wamit.h"
#include "seaway_test.h"

namespace seaway::test {
namespace {

TEST(CliBem, WritesWamitFiles) {
  const std::string prefix = binaryPath("cli_bem_hemisphere");
  const RunResult r = runSeaway(
      "bem --hull hemisphere:1@200 --omega 2,3 --headings 0,90 --rho 1000 --out " + prefix);
  ASSERT_EQ(r.status, 0) << r.output;
  const hydro::CoefficientDatabase db = hydro::readWamit(prefix, 1000.0);
  ASSERT_EQ(db.omegas.size(), 2u);
  ASSERT_EQ(db.headings.size(), 2u);
  EXPECT_GT(db.damping[0](2, 2), 0.0);
  EXPECT_GT(db.addedMass[0](2, 2), 0.0);
  EXPECT_GT(std::abs(db.excitation[1][0][2]), 0.0);
  ASSERT_TRUE(db.addedMassZero.has_value());
}

// In finite depth the files hold the infinite-frequency row but no zero-frequency one.
class CliBemScratch : public ScratchFolderTest {};

TEST_F(CliBemScratch, FiniteDepth) {
  const std::string prefix = path("shallow");
  const auto r =
      runSeaway("bem --hull hemisphere:1@200 --omega 2,3 --depth 3m --rho 1000 --out " + prefix);
  ASSERT_EQ(r.status, 0) << r.output;
  const hydro::CoefficientDatabase db = hydro::readWamit(prefix, 1000.0);
  ASSERT_EQ(db.omegas.size(), 2u);
  EXPECT_GT(db.damping[0](2, 2), 0.0);
  EXPECT_FALSE(db.addedMassZero.has_value());
  EXPECT_TRUE(db.addedMassInfinite.has_value());
}

TEST(CliBem, BadInputIsStatus2) {
  EXPECT_EQ(runSeaway("bem --hull hemisphere:1@100 --omega 2 --depth 0.5 --out x").status, 2);
  EXPECT_EQ(runSeaway("bem --hull hemisphere:1@100 --omega 2 --depth deep --out x").status, 2);
  EXPECT_EQ(runSeaway("bem --hull hemisphere:1@100 --omega 2,abc --out x").status, 2);
  EXPECT_EQ(runSeaway("bem --hull hemisphere:1@100 --out x").status, 2);
}

}  // namespace
}  // namespace seaway::test
