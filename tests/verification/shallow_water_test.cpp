// The shallow-water solver of green water on deck against analytic solutions that share none
// of its code:
// - Ritter's dam break on a dry bed (Ritter 1892, "Die Fortpflanzung der Wasserwellen",
//   Z. Ver. Deutsch. Ing. 36): for a dam at x = 0 with depth h0 behind it, c0 = sqrt(g h0),
//   h = (2 c0 - x/t)^2 / (9 g) for -c0 t < x < 2 c0 t.
// - Stoker's dam break on a wet bed (Stoker 1957, "Water Waves", ch. 10.8): a rarefaction
//   (the same characteristic relation u + 2c = 2 c_l), a constant middle state and a bore;
//   the middle depth from the Rankine-Hugoniot conditions of the bore, solved here by
//   bisection (derivation in the helper).
// - A lake at rest on a heeled, cambered deck with dry cells stays at rest (well balanced).
// - Mass is conserved through wetting, drying, heel, rotation and walls.
// - The first sloshing period of a rectangular basin, 2 L / sqrt(g h) (long waves).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "seaway/forces/shallow_water.h"

namespace seaway::forces {
namespace {

constexpr double g = 9.81;

ShallowWater channel(int nx, double length) {
  ShallowWaterGrid gr;
  gr.nx = nx;
  gr.ny = 1;
  gr.dx = length / nx;
  gr.dy = 1.0;
  gr.x0 = -0.5 * length;
  return ShallowWater(gr, std::vector<std::uint8_t>(static_cast<std::size_t>(nx), 1));
}

void runTo(ShallowWater& sw, double t, const ShallowWaterForcing& f) {
  double now = 0.0;
  while (now < t - 1e-12) {
    const double dt = std::min(sw.maxStableStep(f.gn, 0.45), t - now);
    sw.step(dt, f);
    now += dt;
  }
}

// Relative L1 difference over [a, b] and the positions where the depth crosses `level`
// (the last crossing from above, seen from x = a).
double l1Error(const ShallowWater& sw, double a, double b, double (*exact)(double, const double*),
               const double* p) {
  double err = 0.0, norm = 0.0;
  for (int i = 0; i < sw.grid().nx; ++i) {
    const double x = sw.grid().cellX(i);
    if (x < a || x > b)
      continue;
    const double he = exact(x, p);
    err += std::abs(sw.h()[static_cast<std::size_t>(i)] - he);
    norm += he;
  }
  return err / norm;
}

double crossing(const ShallowWater& sw, double level) {
  double x = sw.grid().cellX(0);
  for (int i = 0; i + 1 < sw.grid().nx; ++i) {
    const double h0 = sw.h()[static_cast<std::size_t>(i)];
    const double h1 = sw.h()[static_cast<std::size_t>(i + 1)];
    if (h0 >= level && h1 < level)
      x = sw.grid().cellX(i) + (h0 - level) / (h0 - h1) * sw.grid().dx;
  }
  return x;
}

// p = {h0, t}
double ritter(double x, const double* p) {
  const double c0 = std::sqrt(g * p[0]);
  const double xi = x / p[1];
  if (xi <= -c0)
    return p[0];
  if (xi >= 2.0 * c0)
    return 0.0;
  return (2.0 * c0 - xi) * (2.0 * c0 - xi) / (9.0 * g);
}

TEST(ShallowWaterVerification, RitterDryBedDamBreak) {
  const double h0 = 1.0, t = 6.0;
  // 1,600 cells over 200 m (dx = 0.125 m, 1/300 of the front's travel).
  ShallowWater sw = channel(1600, 200.0);
  for (int i = 0; i < 1600; ++i)
    sw.h()[static_cast<std::size_t>(i)] = sw.grid().cellX(i) < 0.0 ? h0 : 0.0;
  runTo(sw, t, {});
  const double c0 = std::sqrt(g * h0);
  const double p[2] = {h0, t};
  const double err = l1Error(sw, -c0 * t, 2.0 * c0 * t, ritter, p);
  // The front where the depth is 1 % of h0: analytic 2 c0 - x/t = 3 sqrt(0.01 g h0). The
  // very tip, where the depth is below 0.1 % of h0, lags further behind (6 % of the front's
  // travel at this resolution, 3 % at twice it), as the tips of finite-volume schemes do.
  const double frontExact = (2.0 * c0 - 0.3 * c0) * t;
  const double front = crossing(sw, 0.01 * h0);
  std::printf("Ritter: L1 depth error %.4f, 1 %% front %.3f m against %.3f m\n", err, front,
              frontExact);
  EXPECT_LT(err, 0.02);
  EXPECT_NEAR(front, frontExact, 0.02 * 2.0 * c0 * t);
  // The rarefaction near its tail at -c0 t, where the depth is 90 % of h0.
  const double tailExact = (2.0 * c0 - 3.0 * std::sqrt(0.9) * c0) * t;
  EXPECT_NEAR(crossing(sw, 0.9 * h0), tailExact, 0.02 * c0 * t);
}

// The middle state of Stoker's problem: u_m = 2 (c_l - c_m) from the rarefaction, and the
// bore between (h_m, u_m) and (h_r, 0): mass s (h_m - h_r) = h_m u_m, momentum
// s h_m u_m = h_m u_m^2 + g (h_m^2 - h_r^2) / 2, so u_m = (h_m - h_r) sqrt(g (h_m + h_r) /
// (2 h_m h_r)). Returns h_m and the bore speed.
void stokerMiddle(double hl, double hr, double& hm, double& s) {
  auto f = [&](double h) {
    return 2.0 * (std::sqrt(g * hl) - std::sqrt(g * h)) -
           (h - hr) * std::sqrt(g * (h + hr) / (2.0 * h * hr));
  };
  double a = hr, b = hl;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (a + b);
    (f(m) > 0.0 ? a : b) = m;
  }
  hm = 0.5 * (a + b);
  const double um = 2.0 * (std::sqrt(g * hl) - std::sqrt(g * hm));
  s = hm * um / (hm - hr);
}

// p = {hl, hr, t, hm, s}
double stoker(double x, const double* p) {
  const double cl = std::sqrt(g * p[0]);
  const double cm = std::sqrt(g * p[3]);
  const double xi = x / p[2];
  if (xi <= -cl)
    return p[0];
  if (xi <= 2.0 * cl - 3.0 * cm)
    return (2.0 * cl - xi) * (2.0 * cl - xi) / (9.0 * g);
  if (xi <= p[4])
    return p[3];
  return p[1];
}

TEST(ShallowWaterVerification, StokerWetBedDamBreak) {
  const double hl = 1.0, hr = 0.1, t = 6.0;
  double hm = 0.0, s = 0.0;
  stokerMiddle(hl, hr, hm, s);
  ShallowWater sw = channel(800, 200.0);
  for (int i = 0; i < 800; ++i)
    sw.h()[static_cast<std::size_t>(i)] = sw.grid().cellX(i) < 0.0 ? hl : hr;
  runTo(sw, t, {});
  const double p[5] = {hl, hr, t, hm, s};
  const double cl = std::sqrt(g * hl);
  const double err = l1Error(sw, -cl * t, s * t + 10.0, stoker, p);
  const double bore = crossing(sw, 0.5 * (hm + hr));
  std::printf(
      "Stoker: middle depth %.5f m, bore %.3f m/s; L1 error %.4f, bore at %.3f m "
      "against %.3f m\n",
      hm, s, err, bore, s * t);
  EXPECT_LT(err, 0.02);
  EXPECT_NEAR(bore, s * t, 0.02 * s * t);
  // The middle state's depth itself, in the middle of its span.
  const double xMid = 0.5 * ((2.0 * cl - 3.0 * std::sqrt(g * hm)) * t + s * t);
  const int iMid = static_cast<int>((xMid - sw.grid().x0) / sw.grid().dx);
  EXPECT_NEAR(sw.h()[static_cast<std::size_t>(iMid)], hm, 0.02 * hm);
}

ShallowWater deck(int nx, int ny, double length, double breadth, double camber) {
  ShallowWaterGrid gr;
  gr.nx = nx;
  gr.ny = ny;
  gr.dx = length / nx;
  gr.dy = breadth / ny;
  gr.x0 = -0.5 * length;
  gr.y0 = -0.5 * breadth;
  std::vector<double> bed(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double y = gr.cellY(j) / (0.5 * breadth);
      bed[static_cast<std::size_t>(gr.index(i, j))] = camber * (1.0 - y * y);
    }
  return ShallowWater(gr, std::vector<std::uint8_t>(static_cast<std::size_t>(nx * ny), 1), bed);
}

TEST(ShallowWaterVerification, ALakeAtRestOnAHeeledCamberedDeckStaysAtRest) {
  const double heel = 20.0 * 3.14159265358979323846 / 180.0;
  ShallowWater sw = deck(40, 16, 20.0, 8.0, 0.15);
  ShallowWaterForcing f;
  f.gn = g * std::cos(heel);
  f.a0 = Eigen::Vector2d(0.0, -g * std::sin(heel));  // downhill towards -y
  // The level: wet up to y = 1 m, dry above.
  const double level = 0.15 * (1.0 - 0.25 * 0.25) + std::tan(heel) * 1.0;
  int dry = 0;
  for (int j = 0; j < 16; ++j)
    for (int i = 0; i < 40; ++i) {
      const auto k = static_cast<std::size_t>(sw.grid().index(i, j));
      const double beff = sw.bed()[k] + std::tan(heel) * sw.grid().cellY(j);
      sw.h()[k] = std::max(0.0, level - beff);
      dry += sw.h()[k] == 0.0;
    }
  ASSERT_GT(dry, 40);
  const double v0 = sw.volume();
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {  // 100 s
    sw.advance(0.05, f);
    worst = std::max(worst, sw.maxSpeed());
  }
  std::printf(
      "lake at rest on a 20 deg heel: largest speed in 100 s %.3g m/s, volume change "
      "%.3g\n",
      worst, std::abs(sw.volume() - v0) / v0);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(std::abs(sw.volume() - v0) / v0, 1e-12);
}

TEST(ShallowWaterVerification, MassIsConservedThroughWettingDryingRotationAndWalls) {
  ShallowWater sw = deck(30, 12, 15.0, 6.0, 0.1);
  // A breakwater across part of the deck.
  for (int j = 3; j < 9; ++j)
    sw.setWallX(20, j);
  // A column of water in one corner, dry elsewhere.
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 30; ++i)
      if (i < 8 && j < 5)
        sw.h()[static_cast<std::size_t>(sw.grid().index(i, j))] = 0.8;
  const double v0 = sw.volume();
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {  // 50 s of rolling, pitching and turning
    const double t = 0.05 * n;
    ShallowWaterForcing f;
    f.gn = g * (1.0 + 0.2 * std::sin(0.9 * t));
    f.a0 = Eigen::Vector2d(1.5 * std::sin(0.7 * t), -3.0 * std::sin(0.5 * t));
    f.gradient << 0.02 * std::cos(0.5 * t), -0.05, 0.05, 0.03;
    f.omegaNormal = 0.05 * std::sin(0.3 * t);
    sw.advance(0.05, f);
    worst = std::max(worst, std::abs(sw.volume() - v0) / v0);
    for (double h : sw.h())
      ASSERT_GE(h, 0.0);
  }
  std::printf("mass: worst relative change in 50 s %.3g\n", worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(sw.maxSpeed(), 0.1);  // it did move
}

TEST(ShallowWaterVerification, ABreakwaterHoldsTheWaterBehindIt) {
  ShallowWater sw = deck(20, 4, 10.0, 2.0, 0.0);
  for (int j = 0; j < 4; ++j)
    sw.setWallX(10, j);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 10; ++i)
      sw.h()[static_cast<std::size_t>(sw.grid().index(i, j))] = 0.5;
  runTo(sw, 20.0, {});
  double behind = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 10; i < 20; ++i)
      behind += sw.h()[static_cast<std::size_t>(sw.grid().index(i, j))];
  EXPECT_EQ(behind, 0.0);
  EXPECT_NEAR(sw.volume(), 0.5 * 5.0 * 2.0, 1e-12);
}

TEST(ShallowWaterVerification, FirstSloshingPeriodOfARectangularBasin) {
  const double L = 10.0, h = 0.5, a = 0.005;
  ShallowWater sw = channel(200, L);
  for (int i = 0; i < 200; ++i)
    sw.h()[static_cast<std::size_t>(i)] =
        h + a * std::cos(3.14159265358979323846 * (sw.grid().cellX(i) + 0.5 * L) / L);
  const double expected = 2.0 * L / std::sqrt(g * h);
  // Upward crossings of the mean level at the first cell.
  std::vector<double> ups;
  double t = 0.0, prev = sw.h()[0] - h;
  const double dt = 0.01;
  while (t < 5.5 * expected) {
    sw.advance(dt, {});
    t += dt;
    const double now = sw.h()[0] - h;
    if (prev < 0.0 && now >= 0.0)
      ups.push_back(t - dt * now / (now - prev));
    prev = now;
  }
  ASSERT_GE(ups.size(), 4u);
  const double period = (ups.back() - ups.front()) / static_cast<double>(ups.size() - 1);
  std::printf("sloshing: period %.4f s against 2 L / sqrt(g h) = %.4f s over %zu periods\n", period,
              expected, ups.size() - 1);
  EXPECT_NEAR(period, expected, 0.02 * expected);
}

}  // namespace
}  // namespace seaway::forces
