// The radiation and diffraction pressure per panel in the time domain (hydro/panel_pressure.h,
// build/hull_pressure.h): integrated over the wetted panels, at every accepted step of an
// irregular-sea run, they are the force models' radiation force (Cummins: A_inf and the memory
// integral of the ship's impulse response) and scattering force, to rounding (the issue asks
// 1e-6 relative); with the time-domain loads the scattering is interpolated slab by slab and the
// panels' pressure follows it. The transform's weights against retardationFunction itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "barge60_case.h"
#include "seaway/build/hull_pressure.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/irf.h"
#include "seaway/hydro/panel_pressure.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/hydro/radiation_forces.h"
#include "seaway/system/force_model.h"
#include "seaway_test.h"

namespace seaway {
namespace {

TEST(PanelPressure, TheTransformsWeightsAreItsOwn) {
  // A damping curve with a peak, as a heave term; its tail power 3.
  const std::vector<double> w = {0.2, 0.4, 0.6, 0.8, 1.0, 1.3, 1.6, 2.0};
  std::vector<Mat6> B(w.size(), Mat6::Zero());
  Eigen::VectorXd b(Eigen::Index(w.size()));
  for (std::size_t i = 0; i < w.size(); ++i) {
    b[Eigen::Index(i)] = 1e5 * w[i] * w[i] * std::exp(-2.0 * (w[i] - 0.7) * (w[i] - 0.7));
    B[i](2, 2) = b[Eigen::Index(i)];
  }
  hydro::ImpulseResponseOptions o;
  o.tailPowers = Mat6::Constant(3.0);
  std::vector<double> times;
  for (int j = 0; j < 400; ++j)
    times.push_back(0.05 * j);
  const std::vector<Mat6> K = hydro::retardationFunction(w, B, times, o);
  const Eigen::VectorXd k = hydro::retardationWeights(w, times, 3.0) * b;
  double largest = 0.0, worst = 0.0;
  for (std::size_t j = 0; j < times.size(); ++j) {
    largest = std::max(largest, std::abs(K[j](2, 2)));
    worst = std::max(worst, std::abs(K[j](2, 2) - k[Eigen::Index(j)]));
  }
  EXPECT_GT(largest, 1e4);
  EXPECT_LT(worst, 1e-11 * largest);
  // Sine weights: int_0^T t sin(omega t) dt of the linear kernel K(t) = t, exactly.
  const double dt = 0.01, om = 1.3;
  const Eigen::VectorXd s = hydro::kernelSineWeights(501, dt, om);
  double sum = 0.0;
  for (Eigen::Index l = 0; l < s.size(); ++l)
    sum += s[l] * dt * double(l);
  const double T = 5.0;
  const double exact = (std::sin(om * T) - om * T * std::cos(om * T)) / (om * om);
  EXPECT_NEAR(sum, exact, 1e-12);
}

TEST(PanelPressure, OneTailPowerPerMode) {
  // The impulse response's tail decays alike for every term of a column (the panels' kernels
  // then sum to the body's).
  const std::vector<double> w = {0.3, 0.6, 0.9, 1.2};
  hydro::CoefficientDatabase db;
  db.omegas = w;
  for (double x : w) {
    Mat6 B = Mat6::Identity() * (1e4 / (x * x * x * x));
    B(2, 4) = B(4, 2) = 1e3 / (x * x);
    db.damping.push_back(B);
    db.addedMass.push_back(Mat6::Identity() * 1e5);
  }
  const hydro::ImpulseResponse irf = hydro::impulseResponse(db);
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i)
      EXPECT_EQ(irf.tailPowers(i, j), irf.tailPowers(j, j));
  EXPECT_NEAR(irf.tailPowers(2, 2), 4.0, 1e-9);  // the diagonal's log-slope
  EXPECT_NEAR(irf.tailPowers(4, 2), 4.0, 1e-9);  // not the coupling's own 2
}

// The panels' pressure in time against the panel method's own pressure per panel: the
// hemisphere (radius 1 m, 300 panels, 30 frequencies to K a = 3.7) in steady heave
// u = cos(omega t) at a solved frequency; after 40 s the panels' A_inf and memory pressure is
// Re[(b_f + i omega a_f) e^{i omega t}] = b_f cos(omega t) - omega a_f sin(omega t) with a_f, b_f
// from the panel's potential: the transform, its truncation and Ogilvie's A_inf applied to one
// panel (the body's round trip holds B and A within 2 % of their peaks, irf_test.cpp).
TEST(PanelPressure, SteadyHeaveGivesEachPanelsFrequencyDomainPressure) {
  const geometry::Mesh wetted = hydro::wettedSurface(geometry::makeHemisphere(1.0, 300));
  hydro::BemOptions o;
  o.rho = 1000.0;
  o.keepPanelPotentials = true;
  std::vector<double> w;
  for (int i = 1; i <= 30; ++i)
    w.push_back(0.2 * i);
  const hydro::BemResult r = hydro::solveBem(wetted, w, {0.0}, o);
  const hydro::PanelPressureTable table = hydro::panelPressureTable(wetted, r, o);
  const hydro::CoefficientDatabase db = hydro::makeDatabase(r, Mat6::Zero(), o.rho, o.g, 1.0);
  const hydro::ImpulseResponse irf = hydro::impulseResponse(db);
  const double dt = 0.01, tEnd = 40.0;
  const std::size_t k = 11;  // 2.4 rad/s
  const double om = w[k];
  const hydro::RadiationMemoryForce memory(irf, dt);
  const hydro::RadiationPanelPressure panels(table, irf, dt);
  Eigen::VectorXd empty(0);
  const std::unique_ptr<system::ModelData> history = memory.makeData();
  system::ShipKinematics kin;
  for (int i = 1; i <= std::lround(tEnd / dt); ++i) {
    kin.t = i * dt;
    kin.nu = Vec6::Zero();
    kin.nu[kHeave] = std::cos(om * kin.t);
    memory.afterStep(system::StageContext{kin, empty, empty, empty, history.get()}, dt);
  }
  Vec6 uDot = Vec6::Zero();
  uDot[kHeave] = -om * std::sin(om * tEnd);
  const Eigen::VectorXd p = panels.pressure(
      memory, static_cast<const hydro::RadiationMemoryForce::History&>(*history), uDot);
  const Eigen::VectorXcd fd = table.radiation[k].col(kHeave);
  double peak = 0.0, worst = 0.0;
  for (Eigen::Index f = 0; f < p.size(); ++f) {
    const double expect = (fd[f] * std::polar(1.0, om * tEnd)).real();
    peak = std::max(peak, std::abs(fd[f]));
    worst = std::max(worst, std::abs(p[f] - expect));
  }
  std::printf("heave at %.1f rad/s: largest panel pressure %.4g Pa per m/s, worst %.3g of it\n", om,
              peak, worst / peak);
  EXPECT_GT(peak, 100.0);
  EXPECT_LT(worst, 0.005 * peak);  // measured 0.1 %
  // The kernels of the panels sum to the body's at every step.
  double kWorst = 0.0, kPeak = 0.0;
  for (std::size_t m = 0; m <= panels.steps(); m += 7) {
    Mat6 sum = Mat6::Zero();
    for (Eigen::Index f = 0; f < table.faces(); ++f)
      sum += table.normals.col(f) * panels.kernel(f, m);
    const Mat6 body = irf.at(dt * double(m));
    kPeak = std::max(kPeak, body.cwiseAbs().maxCoeff());
    kWorst = std::max(kWorst, (sum - body).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(kWorst, 1e-10 * kPeak);
}

// The barge of tests/support/barge60_case.h, 40 s.
const std::string kBarge = "name: barge_panel_pressure\n" + test::kBarge60IrregularSea + R"(
simulation: {duration: 40 s, dt: 0.05 s, integrator: rk4, wave_ramp: 10 s}
)";

class PanelPressureRun : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  }
  // Steps the run to its end; at the start and every accepted step the panels' integrals
  // against the force models'. Returns the worst difference per component relative to the
  // component's largest force over the run, radiation then scattering.
  std::pair<Vec6, Vec6> worstDifference(const Case& c) {
    build::Run run(c);
    const build::HullPressureParts parts(run);
    EXPECT_TRUE(parts.hasDiffraction());
    Vec6 largestR = Vec6::Zero(), largestS = Vec6::Zero(), diffR = Vec6::Zero(),
         diffS = Vec6::Zero();
    const double dt = c.simulation.dt;
    const long steps = std::lround(c.simulation.duration / dt);
    for (long n = 0; n <= steps; ++n) {
      if (n > 0) {
        EXPECT_TRUE(run.simulator().step(run.state(), dt).ok);
      }
      const build::HullPressureParts::Instant i = parts.at(run);
      largestR = largestR.cwiseMax(i.radiationForce.cwiseAbs());
      largestS = largestS.cwiseMax(i.scatteringForce.cwiseAbs());
      diffR = diffR.cwiseMax((i.radiationIntegral - i.radiationForce).cwiseAbs());
      diffS = diffS.cwiseMax((i.scatteringIntegral - i.scatteringForce).cwiseAbs());
      EXPECT_EQ(i.radiation.size(), Eigen::Index(parts.wetted().faceCount()));
    }
    Vec6 r, s;
    for (int d = 0; d < 6; ++d) {
      // A component the symmetric barge does not carry (below a millionth of the largest of
      // its kind) is measured against that.
      const double fr = d < 3 ? largestR.head<3>().maxCoeff() : largestR.tail<3>().maxCoeff();
      const double fs = d < 3 ? largestS.head<3>().maxCoeff() : largestS.tail<3>().maxCoeff();
      r[d] = diffR[d] / std::max(largestR[d], 1e-6 * fr);
      s[d] = diffS[d] / std::max(largestS[d], 1e-6 * fs);
      std::printf(
          "dof %d: radiation largest %.4g, worst %.2g of it; scattering largest %.4g, "
          "worst %.2g\n",
          d + 1, largestR[d], r[d], largestS[d], s[d]);
    }
    EXPECT_GT(largestR[kHeave], 1e4);
    EXPECT_GT(largestS[kHeave], 1e4);
    return {r, s};
  }
};

TEST_F(PanelPressureRun, IntegratesToTheForceModelsAtEveryStep) {
  const Case c = loadCase(write("barge.yaml", kBarge));
  const auto [r, s] = worstDifference(c);
  for (int d = 0; d < 6; ++d) {
    EXPECT_LT(r[d], 1e-6) << "radiation, dof " << d + 1;
    EXPECT_LT(s[d], 1e-6) << "scattering, dof " << d + 1;
  }
}

TEST_F(PanelPressureRun, FollowsTheLoadsSlabsScattering) {
  const Case c = loadCase(write("barge.yaml", kBarge + test::kBarge60Loads));
  const auto [r, s] = worstDifference(c);
  for (int d = 0; d < 6; ++d) {
    EXPECT_LT(r[d], 1e-6) << "radiation, dof " << d + 1;
    EXPECT_LT(s[d], 1e-6) << "scattering, dof " << d + 1;
  }
}

TEST_F(PanelPressureRun, RefusesForwardSpeed) {
  const Case c = loadCase(write("barge.yaml", kBarge), {"ship.speed=5 kn"});
  build::Run run(c);
  try {
    const build::HullPressureParts parts(run);
    FAIL() << "forward speed accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "ship.speed");
  }
}

// The panels' table is cached: the second case reads it (the same pressures, bit for bit); a
// file cut short or with a byte changed is solved again and replaced.
TEST_F(PanelPressureRun, TheCacheReadsBackAndRefusesADamagedFile) {
  const Case c = loadCase(write("barge.yaml", kBarge), {"simulation.duration=2 s"});
  auto fieldAfterSteps = [&](bool expectCache) {
    build::Run run(c);
    const build::HullPressureParts parts(run);
    EXPECT_EQ(parts.fromCache(), expectCache);
    for (int n = 0; n < 20; ++n)
      EXPECT_TRUE(run.simulator().step(run.state(), c.simulation.dt).ok);
    const build::HullPressureParts::Instant i = parts.at(run);
    Eigen::VectorXd both(2 * i.radiation.size());
    both << i.radiation, i.diffraction;
    return both;
  };
  const Eigen::VectorXd first = fieldAfterSteps(false);
  const Eigen::VectorXd again = fieldAfterSteps(true);
  EXPECT_EQ((first - again).cwiseAbs().maxCoeff(), 0.0);
  std::string file;
  for (const auto& e : std::filesystem::directory_iterator(path("cache")))
    if (e.path().string().find("-panels.bin") != std::string::npos)
      file = e.path().string();
  ASSERT_FALSE(file.empty());
  const auto size = std::filesystem::file_size(file);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(size / 2));
    f.put('\x5a');
  }
  EXPECT_EQ((fieldAfterSteps(false) - first).cwiseAbs().maxCoeff(), 0.0);
  std::filesystem::resize_file(file, size / 3);
  EXPECT_EQ((fieldAfterSteps(false) - first).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(std::filesystem::file_size(file), size);  // replaced whole
  EXPECT_EQ((fieldAfterSteps(true) - first).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
}  // namespace seaway
