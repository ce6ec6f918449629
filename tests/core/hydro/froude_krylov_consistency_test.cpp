// The Froude-Krylov part of the panel method's excitation (the database's excitation minus its
// scattering) against the centroid-rule integral of the incident pressure (froudeKrylovUnit)
// that the time domain's body-linear Froude-Krylov force sums: on the panel method's own wetted
// panels, brought into the body frame and placed back by the equilibrium pose as the time domain
// does (build.cpp), they are the same sum (within 0.1 % in all six components), so the time
// domain's excitation (this force plus the database's scattering) is the frequency domain's.
// On the hull clipped in the body frame and split into triangles (what the time domain used
// before, and still uses without the panel method's coefficients) sway and heave agree within
// 0.2 % but the roll moment is 2-4 % above on this 800-panel S175 (recorded as roll_ratio_*:
// the triangle split samples the pressure's variation across the wide bottom panels
// otherwise); the scattering cancelling about half of it, the time domain's roll came out about
// 5 % above the frequency domain's in beam seas (doc/statistics.md).

#include <cmath>
#include <complex>
#include <string>

#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/frames.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/waves/dispersion.h"
#include "seaway_test.h"

namespace seaway {
namespace {

TEST(FroudeKrylov, ThePanelMethodsIsTheCentroidRuleOnItsPanels) {
  const Case c = parseCase(R"(name: s175_fk
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
waves: {type: irregular, spectrum: jonswap, hs: 1 m, tp: 18 s, heading: 90 deg}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
simulation: {duration: 10 s, dt: 0.05 s, dofs: [sway, heave, roll, pitch]}
)",
                           test::sourcePath("resources/cases/fk.yaml"));
  const build::BuiltModel built = build::buildModel(c);
  const auto& db = *built.coefficients;
  const Vec6& eq = built.equilibrium;
  const Mat3 R = rotationEB(eq[kRoll], eq[kPitch], 0.0);
  const Vec3 p0(0.0, 0.0, eq[kHeave]);
  const geometry::Mesh td = hydro::clipBelowWaterplane(built.model->hull, p0, R).triangulated();
  geometry::Mesh placed = built.model->hull;
  placed.transform(R, p0);
  geometry::Mesh inBody = hydro::wettedSurface(placed);
  inBody.transform(R.transpose(), -(R.transpose() * p0));
  for (const std::size_t i : {std::size_t(3), std::size_t(6), std::size_t(10)}) {
    const double w = db.omegas[i], k = waves::waveNumber(w, c.waves.depth, db.g);
    for (std::size_t j = 0; j < db.headings.size(); j += 3) {
      const double mu = db.headings[j];
      const hydro::Vec6c bem = db.excitation[i][j] - db.scattering[i][j];
      const hydro::Vec6c own =
          hydro::froudeKrylovUnit(inBody, R, p0, k, c.waves.depth, mu, db.rho, db.g, Vec3::Zero());
      const hydro::Vec6c mean =
          hydro::froudeKrylovUnit(td, R, p0, k, c.waves.depth, mu, db.rho, db.g, Vec3::Zero());
      const double scaleF = std::abs(bem[2]) + std::abs(bem[1]);
      const double scaleM = std::abs(bem[3]) + std::abs(bem[4]) + std::abs(bem[5]);
      for (int d = 0; d < 6; ++d) {
        const double scale = d < 3 ? scaleF : scaleM;
        EXPECT_LE(std::abs(own[d] - bem[d]), 1e-3 * scale) << "w " << w << " mu " << mu << " " << d;
      }
      EXPECT_LE(std::abs(mean[1] - bem[1]), 2e-3 * scaleF) << "sway, w " << w << " mu " << mu;
      EXPECT_LE(std::abs(mean[2] - bem[2]), 2e-3 * scaleF) << "heave, w " << w << " mu " << mu;
      if (std::abs(mu - kPi / 2.0) < 1e-9)
        RecordProperty("roll_ratio_" + std::to_string(w), std::abs(mean[3]) / std::abs(bem[3]));
    }
  }
}

}  // namespace
}  // namespace seaway
