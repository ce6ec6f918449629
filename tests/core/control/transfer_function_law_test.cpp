// The transfer-function law (control/transfer_function_law.h, case type transfer_function):
// its steady response to a sinusoid, integrated here with an RK4 of the test's own, is
// gain x G(i omega) evaluated by Horner's rule on the coefficients (independent of the law's
// state-space realisation) for strictly proper, biproper and static G; in a run a static G is
// the feedback law bit for bit; a pole beyond the time step's reach and improper or malformed
// coefficients are refused, naming the entry.

#include "seaway/control/transfer_function_law.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "record_run.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

std::complex<double> horner(const std::vector<double>& c, std::complex<double> s) {
  std::complex<double> v = 0.0;
  for (double x : c)
    v = v * s + x;
  return v;
}

// y of u = gain sin(omega t) after `settle` s, fitted as A sin + B cos over whole periods.
std::complex<double> measuredResponse(const control::TransferFunctionLaw& law, double gain,
                                      double omega, double settle) {
  const int n = law.stateCount();
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n), k1(n), k2(n), k3(n), k4(n), zs(n);
  const double period = 2.0 * kPi / omega;
  const int perPeriod = 2000;
  const double h = period / perPeriod;
  const int settleSteps = static_cast<int>(std::ceil(settle / period)) * perPeriod;
  const int fitSteps = 4 * perPeriod;
  double t = 0.0, a = 0.0, b = 0.0;
  const auto in = [&](double time) { return std::sin(omega * time); };
  for (int step = 0; step < settleSteps + fitSteps; ++step) {
    if (step >= settleSteps) {
      // Rectangle rule over whole periods: exact for the harmonics of a periodic signal.
      double y = 0.0;
      const double u = in(t);
      law.compute(t, &u, z, nullptr, &y);
      a += y * std::sin(omega * t);
      b += y * std::cos(omega * t);
    }
    double u = in(t);
    law.rates(t, &u, z, k1);
    u = in(t + 0.5 * h);
    zs = z + 0.5 * h * k1;
    law.rates(t + 0.5 * h, &u, zs, k2);
    zs = z + 0.5 * h * k2;
    law.rates(t + 0.5 * h, &u, zs, k3);
    u = in(t + h);
    zs = z + h * k3;
    law.rates(t + h, &u, zs, k4);
    z += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t += h;
  }
  return std::complex<double>(2.0 * a / fitSteps, 2.0 * b / fitSteps) / gain;
}

TEST(TransferFunctionLaw, SteadyResponseIsGOfIOmega) {
  struct Case_ {
    const char* what;
    std::vector<double> num, den;
    double settle;
  };
  const std::vector<Case_> cases = {
      {"(2 s + 3) / (s^2 + 0.8 s + 4)", {2.0, 3.0}, {1.0, 0.8, 4.0}, 60.0},
      {"lead 2 (0.5 s + 1) / (0.05 s + 1)", {1.0, 2.0}, {0.05, 1.0}, 5.0},
      {"notch (s^2 + 0.01 s + 1) / (s^2 + 0.5 s + 1)", {1.0, 0.01, 1.0}, {1.0, 0.5, 1.0}, 120.0},
      {"third order 6 / (2 s^3 + 6 s^2 + 8 s + 4)", {6.0}, {2.0, 6.0, 8.0, 4.0}, 60.0},
      {"static 3", {3.0}, {1.0}, 0.0},
  };
  for (const Case_& c : cases) {
    TransferFunctionSettings s;
    s.input = {{"u", 1.5}};
    s.numerator = c.num;
    s.denominator = c.den;
    const control::TransferFunctionLaw law("tf", s);
    EXPECT_EQ(law.stateCount(), static_cast<int>(c.den.size()) - 1) << c.what;
    EXPECT_EQ(law.inputNames(), std::vector<std::string>{"u"});
    for (double omega : {0.3, 1.0, 2.2, 6.0}) {
      const std::complex<double> iw(0.0, omega);
      const std::complex<double> G = horner(c.num, iw) / horner(c.den, iw);
      const std::complex<double> got = measuredResponse(law, 1.5, omega, c.settle);
      std::printf(
          "%-46s omega %.1f: |G| %.5f phase %+.4f rad, measured %.5f %+.4f (|error| %.1e)\n",
          c.what, omega, std::abs(G), std::arg(G), std::abs(got), std::arg(got), std::abs(got - G));
      EXPECT_LT(std::abs(got - G), 1e-6 * std::max(1.0, std::abs(G))) << c.what << " " << omega;
    }
  }
}

// The poles, sorted by real then imaginary part, against those written down.
void expectPoles(const TransferFunctionSettings& s, std::vector<std::complex<double>> want) {
  std::vector<std::complex<double>> got = control::TransferFunctionLaw("tf", s).poles();
  const auto order = [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() < b.real() - 1e-12 ||
           (std::abs(a.real() - b.real()) <= 1e-12 && a.imag() < b.imag());
  };
  std::sort(got.begin(), got.end(), order);
  std::sort(want.begin(), want.end(), order);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    EXPECT_LT(std::abs(got[i] - want[i]), 1e-9) << got[i] << " " << want[i];
}

TEST(TransferFunctionLaw, PolesAreTheDenominatorsRoots) {
  TransferFunctionSettings s;
  s.input = {{"u", 1.0}};
  s.numerator = {1.0};
  s.denominator = {1.0, 11.0, 10.0};  // poles -1 and -10
  expectPoles(s, {-1.0, -10.0});
  s.denominator = {0.5, 0.0, 2.0};  // s^2 + 4: poles +-2i
  expectPoles(s, {{0.0, 2.0}, {0.0, -2.0}});
  s.numerator = {1.0, 0.0, 0.0, 0.0};
  EXPECT_THROW(control::TransferFunctionLaw("tf", s), std::invalid_argument);  // improper
}

const std::string kBoat = test::sourcePath("resources/cases/boat45_beam_seas_fins.yaml");

build::MemoryRecorder run(const std::string& control) {
  return test::recordRun(loadCase(kBoat, {"simulation.duration=40 s", "control=" + control}));
}

// A static G is the feedback law; a filtered law differs from it and reduces roll too.
TEST(TransferFunctionLaw, InARunAStaticGIsTheFeedbackLaw) {
  const auto feedback =
      run("[{type: feedback, name: law, gains: {roll_rate: -4 s}, outputs: [fin.angle]}]");
  const auto tf =
      run("[{type: transfer_function, name: law, input: {roll_rate: -1 s}, numerator: [4], "
          "denominator: [1], outputs: [fin.angle]}]");
  ASSERT_GT(feedback.rows().size(), 100u);
  EXPECT_EQ(tf.rows(), feedback.rows());  // bit for bit
  // A lag of 0.2 s on the same law: the fins act later, the motions differ.
  const auto lagged =
      run("[{type: transfer_function, name: law, input: {roll_rate: -1 s}, numerator: [4], "
          "denominator: [0.2, 1], outputs: [fin.angle]}]");
  ASSERT_EQ(lagged.rows().size(), feedback.rows().size());
  EXPECT_NE(lagged.series("roll_deg"), feedback.series("roll_deg"));
}

TEST(TransferFunctionLaw, BadEntriesNameTheKey) {
  const auto keyOf = [](const std::string& entry) -> std::string {
    try {
      const Case c = loadCase(kBoat, {"control=[" + entry + "]"});
      build::Run r(c);
    } catch (const InputError& e) {
      return e.key() + ": " + e.what();
    }
    ADD_FAILURE() << entry;
    return {};
  };
  const std::string base =
      "{type: transfer_function, input: {roll_rate: -1}, outputs: [fin.angle], ";
  EXPECT_EQ(
      keyOf(base + "numerator: [1, 0, 0], denominator: [1, 1]}").rfind("control.0.numerator", 0),
      0u);
  EXPECT_EQ(
      keyOf(base + "numerator: [1], denominator: [0, 1]}").rfind("control.0.denominator.0", 0), 0u);
  EXPECT_EQ(keyOf(base + "numerator: [], denominator: [1]}").rfind("control.0.numerator", 0), 0u);
  // A pole at -1000 1/s with a time step of 0.02 s: beyond RK4's reach.
  const std::string fast = keyOf(base + "numerator: [1], denominator: [0.001, 1]}");
  EXPECT_EQ(fast.rfind("control.0", 0), 0u) << fast;
  EXPECT_NE(fast.find("too fast for the time step"), std::string::npos) << fast;
  // A pole at -75 1/s (lambda dt = 1.5 with dt 0.02 s): within RK4's reach (2.79), beyond the
  // Adams-Bashforth-Moulton's (1.28).
  const std::string lag = base + "numerator: [1], denominator: [0.01333333, 1]}";
  EXPECT_NO_THROW(build::Run(loadCase(kBoat, {"control=[" + lag + "]"})));
  // The message of building the boat with a law under abm4 (empty when it builds).
  const auto withAbm4 = [&](const std::string& law) -> std::string {
    try {
      build::Run r(loadCase(kBoat, {"control=[" + law + "]", "simulation.integrator=abm4"}));
    } catch (const InputError& e) {
      return e.key() + ": " + e.what();
    }
    return {};
  };
  const std::string abm = withAbm4(lag);
  EXPECT_NE(abm.find("too fast for the time step"), std::string::npos) << abm;
  // A lightly damped resonance, omega 40 rad/s, zeta 0.002 (|lambda| dt = 0.8 with dt 0.02 s,
  // within both reaches along the real axis): RK4 takes it; the PECE scheme grows by 0.5 % a
  // step there (Integrators.AmplificationIsTheGrowthOfTheSteppedTestEquation), refused with the
  // time step that would do (0.0101 s).
  const std::string ring = base + "numerator: [1], denominator: [0.000625, 0.0001, 1]}";
  EXPECT_NO_THROW(build::Run(loadCase(kBoat, {"control=[" + ring + "]"})));
  const std::string rings = withAbm4(ring);
  EXPECT_NE(rings.find("too fast for the time step"), std::string::npos) << rings;
  EXPECT_NE(rings.find("at most 0.010"), std::string::npos) << rings;
  // A law unstable by design (a pole at +0.5 1/s): the schemes follow its growth, taken by both.
  const std::string unstable = base + "numerator: [1], denominator: [1, -0.5]}";
  EXPECT_NO_THROW(build::Run(loadCase(kBoat, {"control=[" + unstable + "]"})));
  EXPECT_EQ(withAbm4(unstable), "");
}

}  // namespace
}  // namespace seaway
