// Still-water and quasi-static wave hull-girder loads against hand calculations that share
// none of the code (the pressure clipping and integration on the mesh):
// - a box barge (100 x 20 m, draft 5 m) with a uniform lightship and a cargo block amidships:
//   the beam calculation of the load q(x) = w(x) - b(x) (weight less buoyancy per metre),
//   V(x) = int_aft^x q, M(x) = int_aft^x q (x - xi) d xi, plus the moment of the hydrostatic
//   pressure on the transom about the neutral axis (rho g B T^2 / 2 at 2T/3 below the
//   waterline), which a beam calculation of the vertical loads leaves out;
// - the same barge, uniformly loaded, poised on a cosine wave of its own length with the
//   crest amidships: the wave bending moment rho g B a L^2 / (2 pi^2) (a = H / 2; e.g. Lewis
//   (ed.), "Principles of Naval Architecture" vol. I, ch. IV, the quasi-static wave), again
//   with the change of the end pressure's moment (the ends lie in troughs).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "seaway/error.h"
#include "seaway/geometry/generators.h"
#include "seaway/geometry/girder_loads.h"

namespace seaway::geometry {
namespace {

constexpr double rho = 1025.0, g = 9.81;
constexpr double L = 100.0, B = 20.0, T = 5.0, D = 12.0, zna = 1.0;  // neutral axis: D/2 - T

// The beam calculation of the barge upright at draft T with weight w(x) and buoyancy b per
// metre: V = int_aft^x (w - b), M = int_aft^x (w - b)(x - xi) d xi, by the midpoint rule in
// 200,000 steps, plus the transom's pressure moment: its axial force rho g B T^2 / 2 acts 2T/3
// below the waterline, below the neutral axis: it hogs.
template <class Weight>
void beamCalculation(double x, const Weight& w, double b, double& V, double& M) {
  V = M = 0.0;
  const int n = 200000;
  const double dx = (x + 50.0) / n;
  for (int i = 0; i < n; ++i) {
    const double xi = -50.0 + (i + 0.5) * dx;
    const double q = w(xi) - b;
    V += q * dx;
    M += q * (x - xi) * dx;
  }
  M += rho * g * B * T * T / 2.0 * (zna + 2.0 * T / 3.0);
}

TEST(GirderLoads, BoxBargeInStillWaterAsTheBeamCalculation) {
  const Mesh box = makeBox(L, B, T, D, 4000);
  // Lightship 5,000 t evenly, cargo 5,250 t over [-20, 20]: 10,250 t, the displacement at 5 m.
  const double light = 5.0e6, cargo = 5.25e6;
  const std::vector<MassItem> items = {{"lightship", light, -50.0, 50.0, 0.0, 2.0},
                                       {"cargo", cargo, -20.0, 20.0, 0.0, 3.0}};
  std::vector<double> stations;
  for (double x = -40.0; x <= 40.0; x += 10.0)
    stations.push_back(x);
  const GirderLoads r = quasiStaticGirderLoads(box, items, stations, zna, StaticWave{100.0, 0.0});
  EXPECT_NEAR(r.position.draft, T, 1e-6);
  EXPECT_NEAR(r.position.trim, 0.0, 1e-9);
  // The hand calculation.
  const double b = rho * g * B * T;  // buoyancy per metre
  auto w = [&](double x) { return g * (light / L + (std::abs(x) < 20.0 ? cargo / 40.0 : 0.0)); };
  double worstV = 0.0, worstM = 0.0, peakV = 0.0, peakM = 0.0;
  for (const StationLoad& s : r.stations) {
    double V = 0.0, M = 0.0;
    beamCalculation(s.x, w, b, V, M);
    std::printf("x %6.1f  shear %10.1f kN (hand %10.1f)  moment %12.1f kN m (hand %12.1f)\n", s.x,
                s.shear / 1e3, V / 1e3, s.moment / 1e3, M / 1e3);
    worstV = std::max(worstV, std::abs(s.shear - V));
    worstM = std::max(worstM, std::abs(s.moment - M));
    peakV = std::max(peakV, std::abs(V));
    peakM = std::max(peakM, std::abs(M));
  }
  EXPECT_LT(worstV, 0.005 * peakV);
  EXPECT_LT(worstM, 0.005 * peakM);
  // Closure: nothing is left past the bow.
  EXPECT_LT(std::abs(r.endShear), 1e-6 * peakV);
  EXPECT_LT(std::abs(r.endMoment), 1e-6 * peakM);
}

// The lightship as a weight curve heavier at the ends (80 t/m at both ends, 20 t/m amidships,
// linear between: two items of linear density), the cargo as before: symmetric, so no trim.
TEST(GirderLoads, AWeightCurveAsTheBeamCalculation) {
  const Mesh box = makeBox(L, B, T, D, 4000);
  const double cargo = 5.25e6;
  const std::vector<MassItem> items = {{"aft", 2.5e6, -50.0, 0.0, 0.0, 2.0, -0.6},
                                       {"fore", 2.5e6, 0.0, 50.0, 0.0, 2.0, 0.6},
                                       {"cargo", cargo, -20.0, 20.0, 0.0, 3.0, 0.0}};
  EXPECT_NEAR(items[0].centreX(), -25.0 - 0.6 * 50.0 / 6.0, 1e-12);
  std::vector<double> stations = {-45.0, -30.0, -10.0, 0.0, 15.0, 35.0};
  const GirderLoads r = quasiStaticGirderLoads(box, items, stations, zna, StaticWave{100.0, 0.0});
  EXPECT_NEAR(r.position.trim, 0.0, 1e-9);
  const double b = rho * g * B * T;
  auto w = [&](double x) {
    return g * (20000.0 + 60000.0 * std::abs(x) / 50.0 + (std::abs(x) < 20.0 ? cargo / 40.0 : 0.0));
  };
  double worstM = 0.0, peakM = 0.0, worstV = 0.0, peakV = 0.0;
  for (const StationLoad& s : r.stations) {
    double V = 0.0, M = 0.0;
    beamCalculation(s.x, w, b, V, M);
    worstV = std::max(worstV, std::abs(s.shear - V));
    worstM = std::max(worstM, std::abs(s.moment - M));
    peakV = std::max(peakV, std::abs(V));
    peakM = std::max(peakM, std::abs(M));
  }
  std::printf("weight curve: worst shear error %.3g of %.0f kN, moment %.3g of %.0f kN m\n",
              worstV / 1e3, peakV / 1e3, worstM / 1e3, peakM / 1e3);
  EXPECT_LT(worstV, 0.005 * peakV);
  EXPECT_LT(worstM, 0.005 * peakM);
  EXPECT_LT(std::abs(r.endMoment), 1e-6 * peakM);
}

TEST(GirderLoads, BoxBargeOnACosineWaveOfItsLength) {
  const Mesh box = makeBox(L, B, T, D, 6000);
  const double mass = rho * L * B * T;
  const std::vector<MassItem> items = {{"uniform", mass, -50.0, 50.0, 0.0, 2.0}};
  const double H = 4.0, a = H / 2.0;
  const GirderLoads still = quasiStaticGirderLoads(box, items, {0.0}, zna, StaticWave{L, 0.0});
  const GirderLoads hog = quasiStaticGirderLoads(box, items, {0.0}, zna, StaticWave{L, H, 0.0});
  const GirderLoads sag = quasiStaticGirderLoads(box, items, {0.0}, zna, StaticWave{L, H, 50.0});
  // The wave part of the moment amidships, and the change of the ends' pressure moment: in
  // still water rho g B T^2 / 2 at 2T/3 below the waterline; in a trough (crest amidships) the
  // depth there is T - a and the force acts (T - a) 2/3 below the trough; at a crest T + a.
  auto endMoment = [&](double depth, double surface) {
    return rho * g * B * depth * depth / 2.0 * (zna - (surface - 2.0 * depth / 3.0));
  };
  const double wave = rho * g * B * a * L * L / (2.0 * kPi * kPi);
  const double hogExpected = wave + endMoment(T - a, -a) - endMoment(T, 0.0);
  const double sagExpected = -wave + endMoment(T + a, a) - endMoment(T, 0.0);
  const double hogWave = hog.stations[0].moment - still.stations[0].moment;
  const double sagWave = sag.stations[0].moment - still.stations[0].moment;
  std::printf(
      "wave bending moment amidships: hogging %.0f kN m (expected %.0f), sagging %.0f "
      "kN m (expected %.0f); rho g B a L^2 / (2 pi^2) = %.0f kN m\n",
      hogWave / 1e3, hogExpected / 1e3, sagWave / 1e3, sagExpected / 1e3, wave / 1e3);
  EXPECT_NEAR(hogWave, hogExpected, 0.01 * std::abs(hogExpected));
  EXPECT_NEAR(sagWave, sagExpected, 0.01 * std::abs(sagExpected));
  // The same draft on the wave as in still water (the wave's mean over the length is zero).
  EXPECT_NEAR(hog.position.draft, T, 1e-3);
  EXPECT_LT(std::abs(hog.endMoment), 1e-6 * std::abs(hogWave));
}

TEST(GirderLoads, BadMassItemsAreRefused) {
  const Mesh box = makeBox(L, B, T, D, 600);
  EXPECT_THROW(quasiStaticGirderLoads(box, {}, {0.0}, 0.0, StaticWave{L, 0.0}), InputError);
  EXPECT_THROW(quasiStaticGirderLoads(box, {{"x", -1.0, 0.0, 1.0}}, {0.0}, 0.0, StaticWave{L, 0.0}),
               InputError);
  EXPECT_THROW(quasiStaticGirderLoads(box, {{"x", 1e6, 5.0, 1.0}}, {0.0}, 0.0, StaticWave{L, 0.0}),
               InputError);
}

}  // namespace
}  // namespace seaway::geometry
