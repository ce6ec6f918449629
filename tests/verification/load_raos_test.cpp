// Linear hull-girder loads (hydro/section_loads.h, analysis/load_raos.h):
// - against the quasi-static wave loads of geometry/girder_loads.h, which share none of the
//   linear code (the pose balanced on the wave, the hull clipped at the cut and at the wave
//   surface, the pressure to the local surface integrated exactly): the box barge with a cargo
//   block aft of amidships on a static wave of 0.8 L, whose balance heaves and trims it. The
//   linear loads of the wave's pressure rho g eta(x) on the still-water wetted panels, with the
//   balance's heave and trim as the motion at omega = 0, against the difference of the two
//   quasi-static calculations for +a and -a (the even orders cancel), per metre of amplitude;
// - the closure of the load RAOs past the bow: the residual of the ship's equation of motion
//   through the loads, with the mass matrix of the distribution, the restoring of the hull's
//   hydrostatics (its own code), the panel method's A, B and X (its force integration) and the
//   viscous roll damping: in oblique seas all six components.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "seaway/analysis/load_raos.h"
#include "seaway/case/case.h"
#include "seaway/geometry/generators.h"
#include "seaway/geometry/girder_loads.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/section_loads.h"
#include "seaway_test.h"

namespace seaway {
namespace {

using hydro::Vec6c;

constexpr double rho = 1025.0, g = 9.81;
constexpr double L = 100.0, B = 20.0, T = 5.0, D = 12.0, zna = 1.0;

TEST(LoadRaos, StaticWaveAsTheQuasiStaticLoads) {
  const geometry::Mesh box = geometry::makeBox(L, B, T, D, 6000);
  // 10,250 t: a lightship of 6,170 t evenly, 1,700 t of cargo over [-30, -5] and 2,380 t over
  // [0, 25]: the centre lies at x = 0 (no trim in still water), the loading is not symmetric.
  const std::vector<geometry::MassItem> items = {{"lightship", 6.17e6, -50.0, 50.0, 0.0, 2.0},
                                                 {"aft cargo", 1.7e6, -30.0, -5.0, 0.0, 3.0},
                                                 {"fore cargo", 2.38e6, 0.0, 25.0, 0.0, 3.0}};
  const std::vector<double> stations = {-35.0, -20.0, -10.0, 0.0, 12.0, 25.0, 40.0};
  geometry::FloatOptions fo;
  fo.rho = rho;
  fo.g = g;
  const double lambda = 0.8 * L, a = 0.02, crest = 15.0;
  const geometry::StaticWave still{lambda, 0.0, 0.0};
  const geometry::StaticWave up{lambda, 2.0 * a, crest}, down{lambda, 2.0 * a, crest + lambda / 2};
  const geometry::GirderLoads r0 =
      geometry::quasiStaticGirderLoads(box, items, stations, zna, still, fo);
  const geometry::GirderLoads rp =
      geometry::quasiStaticGirderLoads(box, items, stations, zna, up, fo);
  const geometry::GirderLoads rm =
      geometry::quasiStaticGirderLoads(box, items, stations, zna, down, fo);
  ASSERT_NEAR(r0.position.trim, 0.0, 1e-9);
  // The still-water pose in the panel method's axes: q = R p, the surface at q_z = zw.
  const Mat3 R = rotationEB(0.0, r0.position.trim, 0.0);
  geometry::Mesh posed = box;
  posed.transform(R, Vec3(0.0, 0.0, -r0.pressure.zw));
  const geometry::Mesh wetted = hydro::wettedSurface(posed);
  const Vec3 origin(0.0, 0.0, -r0.pressure.zw);
  const hydro::SectionCuts cuts(wetted, R, origin, stations, zna);
  std::vector<hydro::Moments> mass(std::size_t(cuts.cuts()));
  for (std::size_t s = 0; s < mass.size(); ++s) {
    const double x = s < stations.size() ? stations[s] : std::numeric_limits<double>::infinity();
    for (const geometry::MassItem& m : items)
      mass[s] += hydro::massAft(m, x);
    mass[s] = mass[s].rotated(R);
  }
  // Per metre of amplitude: the wave's pressure at the centroids, the balance's heave and trim.
  hydro::LinearLoadInput in;
  in.rho = rho;
  in.g = g;
  in.facePressure = Eigen::VectorXcd::Zero(cuts.faces());
  const geometry::StaticWave unit{lambda, 2.0, crest};
  const std::vector<Vec3> centroids = hydro::panelCentroids(wetted);
  for (int f = 0; f < cuts.faces(); ++f)
    in.facePressure[f] = rho * g * unit.elevation(centroids[std::size_t(f)].x());
  in.motion[2] = -(rp.pressure.zw - rm.pressure.zw) / (2.0 * a);
  in.motion[4] = (rp.position.trim - rm.position.trim) / (2.0 * a);
  EXPECT_GT(std::abs(in.motion[4]), 1e-4);  // the wave trims the barge
  const std::vector<Vec6c> linear = hydro::linearSectionLoads(cuts, mass, in);
  double peakShear = 0.0, peakMoment = 0.0;
  for (std::size_t s = 0; s < stations.size(); ++s) {
    peakShear =
        std::max(peakShear, std::abs(rp.stations[s].shear - rm.stations[s].shear) / (2 * a));
    peakMoment =
        std::max(peakMoment, std::abs(rp.stations[s].moment - rm.stations[s].moment) / (2 * a));
  }
  for (std::size_t s = 0; s < stations.size(); ++s) {
    const double shear = (rp.stations[s].shear - rm.stations[s].shear) / (2.0 * a);
    const double moment = (rp.stations[s].moment - rm.stations[s].moment) / (2.0 * a);
    EXPECT_NEAR(linear[s][2].real(), shear, 2e-3 * peakShear) << "x = " << stations[s];
    EXPECT_NEAR(linear[s][4].real(), moment, 2e-3 * peakMoment) << "x = " << stations[s];
    EXPECT_NEAR(linear[s][2].imag(), 0.0, 1e-9 * peakShear);
  }
  // Past the bow: balanced in heave; the static wave's push along the ship, which the balance
  // in heave and trim leaves, bends the whole ship about the cut past the bow as in the
  // quasi-static calculation.
  EXPECT_LT(std::abs(linear.back()[2]), 1e-3 * peakShear);
  EXPECT_NEAR(linear.back()[4].real(), (rp.endMoment - rm.endMoment) / (2.0 * a),
              2e-3 * peakMoment);
}

// A uniformly loaded box barge with the mass distribution's radii of gyration, free in all six
// degrees of freedom, in oblique and beam seas.
class LoadRaoCase : public test::ScratchFolderTest {};

TEST_F(LoadRaoCase, BoxBargeClosesInObliqueSeas) {
  // kxx = the item's roll radius 6 m; kyy = kzz = sqrt(L^2 / 12 + 6^2 / 2) = 29.1776 m.
  const std::string file = write("barge.yaml", R"(name: barge_loads
ship:
  hull: {generate: "box:100,20,5,12", panels: 1200}
  kg: 6 m
  gyradius: [6 m, 29.1776 m, 29.1776 m]
waves: {type: regular, amplitude: 1 m, period: 8 s, heading: 135 deg}
hydrodynamics:
  radiation: {bem: {omegas: [0.35, 0.6, 0.8, 1.0, 1.3], heading_step: 45 deg}}
damping:
  roll: {linear: 0.05 critical}
loads:
  stations: [-40 m, -25 m, -10 m, 0 m, 10 m, 25 m, 40 m]
  neutral_axis: 1 m
  mass_items:
    - {name: ship, mass: 10250 t, x: [-50 m, 50 m], roll_radius: 6 m}
)");
  const Case c = loadCase(file);
  const analysis::CaseLoadRaos r = analysis::caseLoadRaos(c, {deg2rad(135.0), deg2rad(90.0)});
  ASSERT_EQ(r.points.size(), 10u);
  EXPECT_NEAR(r.radii.x(), r.shipRadii.x(), 1e-6 * r.shipRadii.x());
  EXPECT_NEAR(r.radii.y(), r.shipRadii.y(), 1e-5 * r.shipRadii.y());
  for (int d = 0; d < 6; ++d) {
    EXPECT_LT(r.closure[d], 1e-4) << "component " << d;
    std::printf("closure of component %d: %.3g of the largest load\n", d, r.closure[d]);
  }
  // Every component carries load in oblique seas.
  Vec6 largest = Vec6::Zero();
  for (const analysis::LoadRaoPoint& p : r.points)
    for (const Vec6c& l : p.stations)
      largest = largest.cwiseMax(l.cwiseAbs());
  for (int d = 0; d < 6; ++d)
    EXPECT_GT(largest[d], 1e3) << "component " << d;
}

}  // namespace
}  // namespace seaway
