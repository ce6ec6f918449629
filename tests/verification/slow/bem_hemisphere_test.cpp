// Heaving hemisphere against Hulme (1982), "The wave forces acting on a floating hemisphere
// undergoing forced periodic oscillations", J. Fluid Mech. 121:443-463 (the table in
// tests/data/reference/hulme1982_hemisphere_heave.csv), on two meshes with the lid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway_test.h"

namespace seaway::hydro {
namespace {

struct HulmeErrors {
  std::vector<double> k, errA, errB, errHaskind;
};

// Relative errors of A33 and B33 for 0.1 <= K <= 3 on a hemisphere of `panels`.
HulmeErrors hulmeErrors(int panels) {
  const test::CsvTable t =
      test::readCsv(test::dataPath("reference/hulme1982_hemisphere_heave.csv"));
  BemOptions o;
  o.rho = 1000.0;
  o.lid = true;
  const BemSolver solver(wettedSurface(geometry::makeHemisphere(1.0, panels)), o);
  const double mass = o.rho * 2.0 / 3.0 * std::numbers::pi;
  HulmeErrors e;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double k = t.number(r, "K");
    if (k < 0.1 - 1e-9 || k > 3.0 + 1e-9)
      continue;
    const double w = std::sqrt(k * o.g);
    const BemFrequency f = solver.solve(w, {0.0});
    e.k.push_back(k);
    e.errA.push_back(test::relErr(f.addedMass(2, 2) / mass, t.number(r, "A33_nd")));
    e.errB.push_back(test::relErr(f.damping(2, 2) / (mass * w), t.number(r, "B33_nd")));
    e.errHaskind.push_back(std::abs(f.haskind[0][2] - f.excitation[0][2]) /
                           std::abs(f.excitation[0][2]));
    std::printf("panels %d K %.2f A33 err %.4f B33 err %.4f Haskind-direct %.4f\n", solver.panels(),
                k, e.errA.back(), e.errB.back(), e.errHaskind.back());
  }
  return e;
}

TEST(BemHemisphere, HulmeHeaveConvergesWithRefinement) {
  const HulmeErrors coarse = hulmeErrors(500);
  const HulmeErrors fine = hulmeErrors(2000);
  ASSERT_EQ(coarse.k.size(), fine.k.size());
  for (std::size_t i = 0; i < fine.k.size(); ++i) {
    // Measured on 1936 panels (968 solved, the issue allows 2,000 on the half): A33 within
    // 1.42 % and B33 within 1.06 % for 0.1 <= K <= 3; on 484 panels 2.3 % and 3.1 %.
    EXPECT_LT(fine.errA[i], 0.02) << "K = " << fine.k[i];
    EXPECT_LT(fine.errB[i], 0.03) << "K = " << fine.k[i];
    EXPECT_LT(fine.errHaskind[i], 0.02) << "K = " << fine.k[i];
    // The error falls with refinement at every K.
    EXPECT_LT(fine.errA[i], 0.8 * coarse.errA[i]) << "K = " << fine.k[i];
    EXPECT_LT(fine.errB[i], 0.8 * coarse.errB[i]) << "K = " << fine.k[i];
  }
}

}  // namespace
}  // namespace seaway::hydro
