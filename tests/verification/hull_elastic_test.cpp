// The hull girder's elastic modes in a run (build/hull_modes.h, ModalResponse), against what
// does not share its code:
// - the oscillator's step against the closed-form response of a damped oscillator to a force
//   linear in time and its steady state under a harmonic force;
// - the still-water deflection: a box barge with a cargo block amidships (sagging), the
//   2-node mode's static deflection from the run's loads at the stations (the work of the
//   section loads in the mode's strains) against the beam's net load rho g B T - g m(x),
//   from the mass items alone, projected on the mode's deflection (int q w dx / K);
// - springing: in regular head waves at the wet 2-node frequency the mode's response is
//   1 / (2 zeta) times its quasi-static one, at 0.6 of it 1 / sqrt((1 - r^2)^2 + (2 zeta r)^2)
//   (the single-degree-of-freedom oscillator), and the bending moment amidships with the mode
//   is the rigid ship's plus the mode's dynamic part; the load RAOs' modes at the same
//   frequencies give the run's response (a consistency check).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "seaway/analysis/load_raos.h"
#include "seaway/build/build.h"
#include "seaway/build/hull_modes.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

TEST(ModalOscillator, StepIsExactForALinearForce) {
  // x'' + 2 zeta w x' + w^2 x = a + b t from rest at x0: the closed form, stepped in pieces.
  const double w = 3.0, zeta = 0.05, a = 2.0, b = -0.5, x0 = 0.3;
  double x = x0, v = 0.0;
  const double h = 0.37;
  for (int i = 0; i < 20; ++i)
    build::stepOscillator(w, zeta, h, a + b * i * h, a + b * (i + 1) * h, x, v);
  const double t = 20 * h, wd = w * std::sqrt(1 - zeta * zeta);
  const double c1 = b / (w * w), c0 = (a - 2 * zeta * w * c1) / (w * w);
  const double A = x0 - c0, B = (0.0 - c1 + zeta * w * A) / wd;
  const double exact =
      std::exp(-zeta * w * t) * (A * std::cos(wd * t) + B * std::sin(wd * t)) + c0 + c1 * t;
  EXPECT_NEAR(x, exact, 1e-12);
  // A harmonic force at resonance, sampled finely: the steady amplitude F / (2 zeta w^2).
  x = v = 0.0;
  const double dt = 0.005;
  double peak = 0.0;
  for (int i = 0; i < 40000; ++i) {
    build::stepOscillator(w, zeta, dt, std::sin(w * i * dt), std::sin(w * (i + 1) * dt), x, v);
    if (i > 36000)
      peak = std::max(peak, std::abs(x));
  }
  EXPECT_NEAR(peak * 2 * zeta * w * w, 1.0, 1e-3);
}

class HullElastic : public test::ScratchFolderTest {};

// 60 x 12 m, draft 4 m: 1,952 t spread evenly and 1,000 t of cargo over the middle 20 m; a
// hull girder whose wet 2-node frequency lies near 2.5 rad/s. The neutral axis at two thirds
// of the draft, where the end faces' hydrostatic thrust acts: their axial force then puts no
// moment into the girder, which the beam's net vertical load leaves out.
constexpr const char* kBarge = R"(name: barge_elastic
ship:
  hull: {generate: "box:60,12,4,8", panels: 600}
  kg: 4 m
  gyradius: [4.4 m, 15.0 m, 15.0 m]
waves: calm
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omegas: [0.3, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4, 2.7, 3.0], heading_step: 30 deg}}
damping:
  roll: {linear: 0.05 critical}
simulation: {duration: 1 s, dt: 0.05 s, integrator: rk4}
output: {every: 0.1 s}
loads:
  time_series: true
  stations: [-27 m, -24 m, -21 m, -18 m, -15 m, -12 m, -9 m, -6 m, -3 m, 0 m, 3 m, 6 m, 9 m,
             12 m, 15 m, 18 m, 21 m, 24 m, 27 m]
  neutral_axis: -2.666667 m
  mass_items:
    - {name: lightship, mass: 1952 t, x: [-30 m, 30 m], z: 0 m, roll_radius: 4.4 m}
    - {name: cargo, mass: 1000 t, x: [-10 m, 10 m], z: 0 m, roll_radius: 4.4 m}
  elastic:
    stiffness: [[0 m, 1.4e10, 1.0e12, 5.0e10, 1.0e12]]
    modes: 1
    damping: 0.05
)";

TEST_F(HullElastic, StillWaterDeflectionIsTheBeamsUnderItsNetLoad) {
  const Case c = loadCase(write("barge.yaml", kBarge));
  const build::BuiltModel built = build::buildModel(c);
  const build::HullModes hm = build::caseHullModes(c, built);
  const geometry::BeamModes& m = hm.modes(0);
  // The net load per metre (up): the buoyancy of the level barge less the weight.
  const double rho = 1025.0, g = 9.81, B = 12.0, T = 2952.0e3 / (rho * 60.0 * B);
  double F = 0.0;
  const int n = 6000;
  for (int i = 0; i < n; ++i) {
    const double x = -30.0 + 60.0 * (i + 0.5) / n;
    const double weight = g * (1952.0e3 / 60.0 + (std::abs(x) < 10.0 ? 1000.0e3 / 20.0 : 0.0));
    F += (rho * g * B * T - weight) * geometry::modeAt(m, 2, x).w * 60.0 / n;
  }
  const double expected = F / m.stiffness[2];
  build::Run run(c, build::buildModel(c));
  build::MemoryRecorder rec;
  ASSERT_EQ(run.execute(rec).reason, build::StopReason::kCompleted);
  const std::vector<double> q = rec.series("elastic_vertical_2node_m");
  const std::vector<double> qs = rec.series("elastic_vertical_2node_static_m");
  ASSERT_FALSE(q.empty());
  std::printf("2-node static deflection: run %.6g m, beam under its net load %.6g m\n", q.front(),
              expected);
  // Sagging: the middle down against the mode's shape (w = 1 at the ends, negative amidships).
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(q.front() / expected, 1.0, 2e-3);
  // In calm water it stays there.
  EXPECT_NEAR(q.back() / expected, 1.0, 2e-3);
  EXPECT_NEAR(qs.back() / expected, 1.0, 2e-3);
  // The moment with the mode is the rigid ship's (nothing dynamic).
  const std::vector<double> my = rec.series("load_0m_My_kNm"),
                            mt = rec.series("load_0m_My_total_kNm");
  EXPECT_NEAR(mt.back(), my.back(), 1e-6 * std::abs(my.back()));
}

// The steady amplitude of a record's column over its last `span` seconds.
double amplitude(const build::MemoryRecorder& rec, const std::string& name, double span) {
  const std::vector<double> t = rec.series("time_s"), v = rec.series(name);
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t.back() - span) {
      lo = std::min(lo, v[i]);
      hi = std::max(hi, v[i]);
    }
  return 0.5 * (hi - lo);
}

TEST_F(HullElastic, SpringingInRegularWavesIsTheOscillatorsResonance) {
  const Case c0 = loadCase(write("barge.yaml", kBarge));
  const build::HullModes hm = build::caseHullModes(c0, build::buildModel(c0));
  const double w2 = hm.modes(0).omega[2], zeta = 0.05;
  std::printf("wet 2-node %.4f rad/s (dry %.4f)\n", w2, hm.dry[0].omega[2]);
  for (double r : {1.0, 0.6}) {
    char wave[160];
    std::snprintf(wave, sizeof wave,
                  "{type: regular, height: 0.2 m, frequency: %.9g rad/s, heading: 180 deg}",
                  r * w2);
    // The load RAOs are solved at the panel method's frequencies: the wave's among them for
    // the comparison (the run interpolates its scattering slab by slab).
    std::string omegas = "hydrodynamics.radiation.bem.omegas=[";
    std::vector<double> grid = {0.3, 0.6, 0.9, 1.2, 1.5, 1.8, 2.1, 2.4, 2.7, 3.0, r * w2};
    std::sort(grid.begin(), grid.end());
    for (std::size_t i = 0; i < grid.size(); ++i)
      omegas += (i ? ", " : "") + std::to_string(grid[i]);
    omegas += "]";
    const double omega = std::stod(std::to_string(r * w2));
    const Case c =
        loadCase(write("barge.yaml", kBarge),
                 {std::string("waves=") + wave, "simulation.duration=90 s",
                  "simulation.wave_ramp=10 s", "loads.elastic.damping=" + std::to_string(zeta)});
    build::Run run(c);
    build::MemoryRecorder rec;
    ASSERT_EQ(run.execute(rec).reason, build::StopReason::kCompleted);
    // The last 20 s: after 8 time constants 1 / (zeta omega) at resonance.
    const double q = amplitude(rec, "elastic_vertical_2node_m", 20.0);
    const double qs = amplitude(rec, "elastic_vertical_2node_static_m", 20.0);
    const double expected = 1.0 / std::sqrt((1 - r * r) * (1 - r * r) + 4 * zeta * zeta * r * r);
    std::printf(
        "omega / omega_2 = %.2f: dynamic %.4g m, quasi-static %.4g m, ratio %.4f "
        "(oscillator %.4f)\n",
        r, q, qs, q / qs, expected);
    EXPECT_NEAR(q / qs / expected, 1.0, 0.05);
    // The frequency domain's (seaway rao --loads with the modes) at this frequency: the
    // panel method's linear pressures against the run's body-nonlinear ones (a consistency
    // check of two of our outputs).
    const Case cf = loadCase(write("barge.yaml", kBarge), {omegas, "loads.time_series=false"});
    const analysis::CaseLoadRaos fd = analysis::caseLoadRaos(cf, {std::numbers::pi}, 0.1);
    ASSERT_EQ(fd.modeNames.front(), "elastic_vertical_2node");
    const auto at = std::find_if(fd.points.begin(), fd.points.end(),
                                 [&](const auto& p) { return std::abs(p.omega - omega) < 1e-9; });
    ASSERT_NE(at, fd.points.end());
    const double qf = 0.1 * std::abs(at->modes[0]);
    std::printf("  the load RAOs' 2-node deflection at 0.1 m amplitude: %.4g m (the run's %.4g)\n",
                qf, q);
    EXPECT_NEAR(qf / q, 1.0, 0.05);
    if (r == 1.0) {
      // The moment amidships with the mode: the rigid ship's and the mode's dynamic part.
      const double rigid = amplitude(rec, "load_0m_My_kNm", 20.0);
      const double total = amplitude(rec, "load_0m_My_total_kNm", 20.0);
      std::printf("VBM amidships: rigid %.4g kN m, with the 2-node mode %.4g kN m\n", rigid, total);
      EXPECT_GT(total, 1.5 * rigid);
    }
  }
}

// A run resumed from a checkpoint records the modes of the uninterrupted run bit for bit (their
// state is in the checkpoint).
TEST_F(HullElastic, AResumedRunRecordsTheSameModes) {
  const Case c =
      loadCase(write("barge.yaml", kBarge),
               {"waves={type: regular, height: 0.5 m, frequency: 2.4 rad/s, heading: 180 deg}",
                "simulation.duration=20 s", "simulation.wave_ramp=5 s"});
  build::RunOptions first;
  first.checkpointEvery = 12.0;
  first.checkpointPath = path("checkpoint.bin");
  build::MemoryRecorder whole;
  ASSERT_EQ(build::Run(c).execute(whole, first).reason, build::StopReason::kCompleted);
  ASSERT_TRUE(std::filesystem::exists(path("checkpoint.bin")));
  build::RunOptions again;
  again.resumeFrom = path("checkpoint.bin");
  build::MemoryRecorder resumed;
  ASSERT_EQ(build::Run(c).execute(resumed, again).reason, build::StopReason::kCompleted);
  ASSERT_EQ(resumed.rows().size(), whole.rows().size());
  const std::vector<double> q = whole.series("elastic_vertical_2node_m");
  EXPECT_GT(*std::max_element(q.begin(), q.end()) - *std::min_element(q.begin(), q.end()), 0.0);
  EXPECT_EQ(resumed.series("elastic_vertical_2node_m"), q);
  EXPECT_EQ(resumed.series("load_0m_My_total_kNm"), whole.series("load_0m_My_total_kNm"));
}

TEST_F(HullElastic, RefusesRowsTooFarApartForTheModes) {
  const Case c = loadCase(write("barge.yaml", kBarge), {"output.every=1 s"});
  try {
    build::Run run(c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "output.every");
  }
}

}  // namespace
}  // namespace seaway
