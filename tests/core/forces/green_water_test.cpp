// The green-water force model on its own (the deck flow is verified in
// tests/verification/shallow_water_test.cpp):
// - trapped water on a heeled deck: its heeling moment against the classical free-surface
//   relation K = rho g V sin(phi) (z_w + i_t / V), i_t = L B^3 / 12 the second moment of the
//   free surface (e.g. Rawson & Tupper, "Basic Ship Theory", 5th ed., sec. 4: free surface);
// - a deck draining through freeing ports against Torricelli's law for a tank emptying through
//   an orifice, h(t) = (sqrt(h0) - C_d A sqrt(2 g) t / (2 S))^2;
// - inflow and exit in waves balance the water on deck at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "seaway/forces/green_water.h"
#include "seaway/system/model.h"
#include "seaway/waves/wave_field.h"

namespace seaway::forces {
namespace {

constexpr double rho = 1025.0, g = 9.81;

// The ship's kinematics and the deck's run state (the water on it).
struct Ship {
  system::ShipKinematics kin;
  Eigen::VectorXd none = Eigen::VectorXd::Zero(0);
  std::unique_ptr<system::ModelData> data;
  system::StageContext ctx() const { return {kin, none, none, none, data.get()}; }
  GreenWaterForce::Water& water() const { return static_cast<GreenWaterForce::Water&>(*data); }
};

Ship heeled(double phi) {
  Ship s;
  s.kin.eta[kRoll] = phi;
  s.kin.R_EB = rotationEB(phi, 0.0, 0.0);
  return s;
}

TEST(GreenWater, TrappedWaterHeelsTheShipAsTheFreeSurfaceRelationSays) {
  const double L = 20.0, B = 10.0, zd = 5.0, h0 = 0.5;
  GreenWaterDeck deck = rectangularDeck(20, 40, -10.0, 10.0, B, zd, 0.0);
  deck.bulwark = 3.0;  // no water leaves
  deck.initialDepth = h0;
  GreenWaterForce gw(std::move(deck), rho, g);
  const double phi = 3.0 * kPi / 180.0;
  Ship s = heeled(phi);
  s.data = gw.makeData();
  // The lake at rest on the heeled deck (the flow has no friction to settle a slosh by): the
  // surface level, h = h0 - tan(phi) y; then 10 s with it.
  ShallowWater& w = s.water().sw;
  for (int j = 0; j < w.grid().ny; ++j)
    for (int i = 0; i < w.grid().nx; ++i)
      w.h()[static_cast<std::size_t>(w.grid().index(i, j))] =
          h0 - std::tan(phi) * w.grid().cellY(j);
  for (int n = 0; n < 200; ++n) {
    s.kin.t = 0.05 * n;
    gw.afterStep(s.ctx(), 0.05);
  }
  const double V = L * B * h0;
  EXPECT_NEAR(s.water().volume(), V, 1e-9 * V);
  const Vec6 f = gw.restingLoad(s.water(), s.kin);
  const double it = L * B * B * B / 12.0;
  const double expected = rho * g * V * std::sin(phi) * (zd + 0.5 * h0 + it / V);
  std::printf(
      "trapped water at 3 deg: K = %.1f kN m against %.1f kN m (%.2f %%); without the "
      "free surface %.1f kN m\n",
      f[kRoll] / 1e3, expected / 1e3, 100.0 * (f[kRoll] / expected - 1.0),
      rho * g * V * std::sin(phi) * (zd + 0.5 * h0) / 1e3);
  EXPECT_NEAR(f[kRoll], expected, 0.01 * expected);
  // Its weight, in body axes.
  EXPECT_NEAR(f[kSway], -rho * g * V * std::sin(phi), 1e-6 * rho * g * V);
  EXPECT_NEAR(f[kHeave], -rho * g * V * std::cos(phi), 1e-6 * rho * g * V);
}

TEST(GreenWater, ADeckDrainsThroughFreeingPortsAsTorricelliSays) {
  const double L = 20.0, B = 10.0, h0 = 0.5, A = 1.0, cd = 0.6;
  GreenWaterDeck deck = rectangularDeck(20, 10, -10.0, 10.0, B, 5.0, 0.0);
  deck.bulwark = 3.0;
  deck.initialDepth = h0;
  deck.ports.push_back({0, -10.0, 10.0, A, cd, false});  // A on each side
  GreenWaterForce gw(std::move(deck), rho, g);
  Ship s = heeled(0.0);
  s.data = gw.makeData();
  const GreenWaterForce::Water& w = s.water();
  const double S = L * B, t = 20.0;
  for (int n = 0; n < 400; ++n) {
    s.kin.t = 0.05 * n;
    gw.afterStep(s.ctx(), 0.05);
  }
  const double root = std::sqrt(h0) - cd * 2.0 * A * std::sqrt(2.0 * g) * t / (2.0 * S);
  const double expected = S * root * root;
  std::printf("draining: %.3f m3 left after %.0f s against Torricelli's %.3f m3 (%.2f %%)\n",
              w.volume(), t, expected, 100.0 * (w.volume() / expected - 1.0));
  EXPECT_NEAR(w.volume(), expected, 0.03 * expected);
  EXPECT_NEAR(w.volume() + w.outflow, S * h0, 1e-9 * S * h0);
  EXPECT_EQ(w.inflow, 0.0);
}

TEST(GreenWater, InflowAndExitBalanceTheWaterOnDeckAtEveryStep) {
  // A low deck in steep beam waves: water comes over one side and leaves over the other.
  std::vector<waves::WaveComponent> c(1);
  c[0].amplitude = 1.5;
  c[0].omega = 0.9;
  c[0].direction = 0.5 * kPi;
  const waves::WaveField field(c);
  GreenWaterDeck deck = rectangularDeck(30, 12, -15.0, 15.0, 12.0, 0.6, 0.1);
  deck.ports.push_back({-1, -5.0, 5.0, 0.5, 0.6, true});
  GreenWaterForce gw(std::move(deck), rho, g);
  Ship s = heeled(0.0);
  s.data = gw.makeData();
  const GreenWaterForce::Water& w = s.water();
  s.kin.waves = &field;
  double worst = 0.0, peak = 0.0;
  for (int n = 0; n < 1200; ++n) {
    s.kin.t = 0.05 * n;
    gw.afterStep(s.ctx(), 0.05);
    const double balance = w.inflow - w.outflow;
    worst = std::max(worst, std::abs(w.volume() - balance));
    peak = std::max(peak, w.volume());
  }
  std::printf(
      "waves: in %.2f m3, out %.2f m3, on deck at most %.2f m3; worst imbalance %.3g "
      "m3\n",
      w.inflow, w.outflow, peak, worst);
  EXPECT_GT(w.inflow, 10.0);
  EXPECT_GT(w.outflow, 5.0);
  EXPECT_LT(worst, 1e-9 * w.inflow);
}

TEST(GreenWater, ADeckFromAHullFollowsItsEdge) {
  // A box of 40 x 8 m, 5 m deep from z = -3: open deck cells only within |y| <= 4.
  std::vector<Vec3> v;
  std::vector<geometry::Face> f;
  auto quad = [&](Vec3 a, Vec3 b, Vec3 cc, Vec3 d) {
    const int i = static_cast<int>(v.size());
    v.insert(v.end(), {a, b, cc, d});
    f.push_back({{i, i + 1, i + 2, i + 3}});
  };
  quad({-20, -4, -3}, {20, -4, -3}, {20, -4, 2}, {-20, -4, 2});
  quad({-20, 4, -3}, {-20, 4, 2}, {20, 4, 2}, {20, 4, -3});
  quad({-20, -4, -3}, {-20, 4, -3}, {20, 4, -3}, {20, -4, -3});
  const geometry::Mesh hull(v, f);
  const double breadth = 10.0;
  const GreenWaterDeck d = deckFromHull(hull, 20, 10, 2.0, 0.0, nullptr, nullptr, &breadth);
  int open = 0;
  for (auto o : d.open)
    open += o;
  EXPECT_EQ(open, 200);  // the given breadth, all open
  const GreenWaterDeck e = deckFromHull(hull, 20, 10, 2.0, 0.0, nullptr, nullptr, nullptr);
  EXPECT_NEAR(e.grid.dy * e.grid.ny, 8.0, 1e-12);
  EXPECT_NEAR(e.grid.x0, -20.0, 1e-12);
}

}  // namespace
}  // namespace seaway::forces
