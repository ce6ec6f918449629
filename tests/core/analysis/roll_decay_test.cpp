#include "seaway/analysis/roll_decay.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

const char* const kReference = "reference/roll_decay_analytic.csv";

// Closed form of the linear decay (the reference file's header): phi(0) = phi0, phi'(0) = 0,
// phi(t) = phi0 e^{-zeta w0 t} [cos(wd t) + zeta / sqrt(1 - zeta^2) sin(wd t)].
double linearDecay(double w0, double zeta, double phi0, double t) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  const double wd = w0 * s;
  return phi0 * std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta / s * std::sin(wd * t));
}

// A record of the closed form, sampled every dt from t0 to t1 (roll in rad).
RollRecord linearRecord(double w0, double zeta, double phi0Deg, double dt, double t1,
                        double t0 = 0.0) {
  RollRecord r;
  const int n = static_cast<int>(std::round((t1 - t0) / dt));
  for (int i = 0; i <= n; ++i) {
    const double t = t0 + i * dt;
    r.time.push_back(t);
    r.roll.push_back(linearDecay(w0, zeta, deg2rad(phi0Deg), t));
  }
  return r;
}

// phi'' + b1 phi' + b2 phi'|phi'| + b3 phi'^3 + w0^2 phi = 0 integrated here with a fixed
// small RK4 step (independent of the library's integrator), sampled every dt.
RollRecord nonlinearRecord(double w0, double b1, double b2, double b3, double phi0, double dt,
                           double t1) {
  auto acc = [&](double x, double v) {
    return -b1 * v - b2 * v * std::abs(v) - b3 * v * v * v - w0 * w0 * x;
  };
  constexpr int kSub = 20;
  const double h = dt / kSub;
  double x = phi0;
  double v = 0.0;
  RollRecord r;
  const int n = static_cast<int>(std::round(t1 / dt));
  for (int i = 0; i <= n; ++i) {
    r.time.push_back(i * dt);
    r.roll.push_back(x);
    for (int s = 0; s < kSub; ++s) {
      const double ax = v, av = acc(x, v);
      const double bx = v + 0.5 * h * av, bv = acc(x + 0.5 * h * ax, bx);
      const double cx = v + 0.5 * h * bv, cv = acc(x + 0.5 * h * bx, cx);
      const double dx = v + h * cv, dv = acc(x + h * cx, dx);
      x += h / 6.0 * (ax + 2.0 * bx + 2.0 * cx + dx);
      v += h / 6.0 * (av + 2.0 * bv + 2.0 * cv + dv);
    }
  }
  return r;
}

// Deterministic Gaussian noise (xorshift and Box-Muller), so results do not depend on the
// standard library's distributions.
class Noise {
 public:
  explicit Noise(std::uint64_t seed) : m_state(seed) {}
  double uniform() {
    m_state ^= m_state << 13;
    m_state ^= m_state >> 7;
    m_state ^= m_state << 17;
    return (static_cast<double>(m_state >> 11) + 0.5) / 9007199254740992.0;
  }
  double gaussian() {
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * kPi * uniform());
  }

 private:
  std::uint64_t m_state;
};

// The distinct (w0, zeta, phi0) cases of the reference file.
struct Case {
  double w0, zeta, phi0;
};
std::vector<Case> referenceCases() {
  const test::CsvTable t = test::readCsv(test::dataPath(kReference));
  std::vector<Case> cases;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const Case c{t.number(i, "w0_rad_s"), t.number(i, "zeta"), t.number(i, "phi0_deg")};
    bool seen = false;
    for (const Case& o : cases)
      seen = seen || (o.w0 == c.w0 && o.zeta == c.zeta);
    if (!seen)
      cases.push_back(c);
  }
  return cases;
}

TEST(RollDecay, ClosedFormReproducesTheReferenceTable) {
  const test::CsvTable t = test::readCsv(test::dataPath(kReference));
  ASSERT_GE(t.rows.size(), 8u);
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    EXPECT_NEAR(linearDecay(t.number(i, "w0_rad_s"), t.number(i, "zeta"), t.number(i, "phi0_deg"),
                            t.number(i, "t_s")),
                t.number(i, "phi_deg_exact"), 1e-7)
        << "row " << i;
  }
}

TEST(RollDecay, LinearFitRecoversTheAnalyticDecay) {
  for (const Case& c : referenceCases()) {
    const RollRecord r = linearRecord(c.w0, c.zeta, c.phi0, 0.01, 120.0);
    const RollDecayFit f = fitRollDecay(r);
    EXPECT_TRUE(f.converged);
    EXPECT_REL_NEAR(f.zeta, c.zeta, 0.01);
    EXPECT_REL_NEAR(f.parameters.omega0, c.w0, 0.001);
    // The target is much better than the required tolerance.
    EXPECT_REL_NEAR(f.zeta, c.zeta, 1e-5);
    EXPECT_REL_NEAR(f.parameters.omega0, c.w0, 1e-6);
    EXPECT_LT(f.rmsResidual, 1e-8);
    EXPECT_NEAR(f.roll0, deg2rad(c.phi0), 1e-8);
    // With b2 = b3 = 0 the equivalent damping ratio is zeta at any amplitude.
    EXPECT_REL_NEAR(f.equivalentZeta, f.zeta, 1e-12);
  }
}

TEST(RollDecay, LogDecrementMatchesTheReferenceFooter) {
  // Footer: "# log decrement values: zeta=0.05 -> 0.31455270 ; zeta=0.1 -> 0.63148388".
  std::ifstream in(test::dataPath(kReference));
  std::map<double, double> expected;
  const std::regex entry(R"(zeta=([0-9.]+)\s*->\s*([0-9.]+))");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# log decrement", 0) != 0)
      continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), entry);
         it != std::sregex_iterator(); ++it) {
      expected[std::stod((*it)[1])] = std::stod((*it)[2]);
    }
  }
  ASSERT_EQ(expected.size(), 2u);
  for (const Case& c : referenceCases()) {
    ASSERT_EQ(expected.count(c.zeta), 1u) << "zeta " << c.zeta;
    const double lambda = expected[c.zeta];
    const RollDecayAnalysis a = analyseRollDecay(linearRecord(c.w0, c.zeta, c.phi0, 0.01, 120.0));
    ASSERT_GE(a.logDecrements.size(), 5u);
    EXPECT_REL_NEAR(a.meanLogDecrement, lambda, 1e-5);
    for (double l : a.logDecrements)
      EXPECT_REL_NEAR(l, lambda, 1e-4);
    EXPECT_REL_NEAR(a.zeta, c.zeta, 1e-5);
    // Peaks alternate in sign and the damped period is 2 pi / wd.
    for (std::size_t i = 1; i < a.peaks.size(); ++i) {
      EXPECT_LT(a.peaks[i].roll * a.peaks[i - 1].roll, 0.0);
    }
    EXPECT_REL_NEAR(a.dampedPeriod, 2.0 * kPi / (c.w0 * std::sqrt(1.0 - c.zeta * c.zeta)), 1e-6);
    // Linear damping: the extinction fit has a = 2 tanh(Lambda / 4) and almost no b.
    EXPECT_REL_NEAR(a.extinctionFit.a, 2.0 * std::tanh(lambda / 4.0), 1e-3);
    EXPECT_LT(std::abs(a.extinctionFit.b) * deg2rad(c.phi0), 1e-3 * a.extinctionFit.a);
  }
}

TEST(RollDecay, SimulationMatchesTheClosedForm) {
  const RollRecord r = linearRecord(0.35, 0.05, 10.0, 0.25, 60.0);
  const RollDecayParameters p{0.35, 2.0 * 0.05 * 0.35, 0.0, 0.0};
  const std::vector<double> sim = simulateRollDecay(p, deg2rad(10.0), 0.0, r.time);
  ASSERT_EQ(sim.size(), r.time.size());
  for (std::size_t i = 0; i < sim.size(); ++i)
    EXPECT_NEAR(sim[i], r.roll[i], 1e-8);
}

TEST(RollDecay, QuadraticDampingIsFittedBack) {
  const double w0 = 0.4;
  const double b1 = 0.01;
  const double b2 = 0.3;
  const RollRecord r = nonlinearRecord(w0, b1, b2, 0.0, deg2rad(15.0), 0.02, 150.0);
  RollDecayFitOptions o;
  o.model = DampingModel::kQuadratic;
  const RollDecayFit f = fitRollDecay(r, o);
  EXPECT_TRUE(f.converged);
  EXPECT_REL_NEAR(f.parameters.omega0, w0, 1e-3);
  EXPECT_REL_NEAR(f.parameters.b1, b1, 0.03);
  EXPECT_REL_NEAR(f.parameters.b2, b2, 0.03);
  EXPECT_EQ(f.parameters.b3, 0.0);
  // The first-order extinction relation dphi = (pi/2)(b1/w0) phi + (4/3) b2 phi^2.
  EXPECT_REL_NEAR(f.analysis.extinctionFit.b1, b1, 0.1);
  EXPECT_REL_NEAR(f.analysis.extinctionFit.b2, b2, 0.1);
  // Equivalent linear damping at 10 deg, eq. (4) of the header.
  const double a = deg2rad(10.0);
  RollDecayFitOptions at10 = o;
  at10.referenceAmplitude = a;
  const RollDecayFit g = fitRollDecay(r, at10);
  EXPECT_REL_NEAR(g.equivalentZeta, (b1 + 8.0 / (3.0 * kPi) * w0 * a * b2) / (2.0 * w0), 0.01);
  // A linear fit of the same record is worse.
  const RollDecayFit lin = fitRollDecay(r);
  EXPECT_GT(lin.rmsResidual, 10.0 * f.rmsResidual);
}

TEST(RollDecay, CubicDampingIsFittedBack) {
  const double w0 = 0.5;
  const double b1 = 0.02;
  const double b3 = 2.0;
  const RollRecord r = nonlinearRecord(w0, b1, 0.0, b3, deg2rad(20.0), 0.02, 120.0);
  RollDecayFitOptions o;
  o.model = DampingModel::kCubic;
  const RollDecayFit f = fitRollDecay(r, o);
  EXPECT_TRUE(f.converged);
  EXPECT_REL_NEAR(f.parameters.omega0, w0, 1e-3);
  EXPECT_REL_NEAR(f.parameters.b1, b1, 0.03);
  EXPECT_REL_NEAR(f.parameters.b3, b3, 0.03);
  // b2 is near zero on the scale of the other damping at the largest amplitude.
  const double a = deg2rad(20.0);
  EXPECT_LT(std::abs(8.0 / (3.0 * kPi) * w0 * a * f.parameters.b2), 0.02 * b1);
}

TEST(RollDecay, SmallNoiseStillGivesZeta) {
  // Noise of 0.05 deg (0.5 % of the initial 10 deg) on every sample.
  RollRecord r = linearRecord(0.35, 0.05, 10.0, 0.05, 120.0);
  Noise noise(12345);
  for (double& v : r.roll)
    v += deg2rad(0.05) * noise.gaussian();
  const RollDecayFit f = fitRollDecay(r);
  EXPECT_REL_NEAR(f.zeta, 0.05, 0.02);
  EXPECT_REL_NEAR(f.parameters.omega0, 0.35, 0.002);
  EXPECT_REL_NEAR(f.analysis.zeta, 0.05, 0.03);
  EXPECT_REL_NEAR(f.analysis.noise, deg2rad(0.05), 0.2);
  EXPECT_REL_NEAR(f.rmsResidual, deg2rad(0.05), 0.1);
  RollDecayFitOptions q;
  q.model = DampingModel::kQuadratic;
  EXPECT_REL_NEAR(fitRollDecay(r, q).equivalentZeta, 0.05, 0.05);
}

TEST(RollDecay, NonUniformSamplingAndAStartMidSwing) {
  // Jittered sample times, and a record that starts at t = 3 s while the roll is moving.
  RollRecord r;
  Noise jitter(7);
  for (double t = 3.0; t < 120.0; t += 0.03 + 0.04 * jitter.uniform()) {
    r.time.push_back(t);
    r.roll.push_back(linearDecay(0.35, 0.1, deg2rad(20.0), t));
  }
  const RollDecayFit f = fitRollDecay(r);
  EXPECT_REL_NEAR(f.zeta, 0.1, 1e-4);
  EXPECT_REL_NEAR(f.parameters.omega0, 0.35, 1e-5);
  EXPECT_NEAR(f.roll0, r.roll.front(), 1e-7);
  EXPECT_REL_NEAR(f.analysis.meanLogDecrement, 0.63148388, 1e-4);
}

TEST(RollDecay, ReadsCsvRecordsInDegreesOrRadians) {
  std::ostringstream csv;
  csv << "# free decay, model scale\n"
      << "time_s,roll_deg\n";
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 0.05;
    csv << t << "," << linearDecay(0.35, 0.05, 10.0, t) << "\n";
  }
  std::istringstream in(csv.str());
  const RollRecord r = parseRollRecord(in, "decay.csv");
  ASSERT_EQ(r.time.size(), 2001u);
  EXPECT_NEAR(r.roll.front(), deg2rad(10.0), 1e-12);
  EXPECT_REL_NEAR(fitRollDecay(r).zeta, 0.05, 1e-4);

  // Named columns in another order, in radians, with an extra text column.
  std::istringstream named(
      "label,roll_rad,time_s\n"
      "a,0.1,0\n"
      "b,0.05,1\n");
  EXPECT_THROW(parseRollRecord(named, "few.csv"), InputError);
  std::ostringstream rad;
  rad << "label,roll_rad,time_s\n";
  for (int i = 0; i < 20; ++i)
    rad << "x," << 0.01 * i << "," << i << "\n";
  std::istringstream radIn(rad.str());
  const RollRecord rr = parseRollRecord(radIn, "rad.csv");
  EXPECT_DOUBLE_EQ(rr.roll[3], 0.03);
  EXPECT_DOUBLE_EQ(rr.time[3], 3.0);

  // No header: the first two numeric columns (after a text column) are time and roll in deg.
  std::ostringstream bare;
  for (int i = 0; i < 20; ++i)
    bare << "run1, " << i * 0.5 << ", " << i << ", 99\n";
  std::istringstream bareIn(bare.str());
  const RollRecord br = parseRollRecord(bareIn, "bare.csv");
  EXPECT_DOUBLE_EQ(br.time[4], 2.0);
  EXPECT_DOUBLE_EQ(br.roll[4], deg2rad(4.0));
}

// The InputError thrown when parsing text, with its line.
std::pair<bool, int> parseError(const std::string& text) {
  std::istringstream in(text);
  try {
    parseRollRecord(in, "bad.csv");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.csv");
    return {true, e.line()};
  }
  return {false, 0};
}

TEST(RollDecay, BadRecordsThrowInputError) {
  std::string good = "time_s,roll_deg\n";
  for (int i = 0; i < 30; ++i)
    good += std::to_string(i) + "," + std::to_string(i % 2) + "\n";
  EXPECT_FALSE(parseError(good).first);
  // Malformed rows: the line is named (header on line 1, samples from line 2).
  EXPECT_EQ(parseError(good + "30,abc\n"), std::make_pair(true, 32));
  EXPECT_EQ(parseError(good + "31\n"), std::make_pair(true, 32));
  EXPECT_EQ(parseError(good + "29,1\n"), std::make_pair(true, 32));
  EXPECT_EQ(parseError(good + "40,nan\n"), std::make_pair(true, 32));
  EXPECT_EQ(parseError("time_s,roll_deg\n0,1\n1,2\n"), std::make_pair(true, 0));
  EXPECT_TRUE(parseError("").first);
  EXPECT_THROW(readRollRecord("/nonexistent/roll.csv"), InputError);

  // No oscillation: an overdamped creep back to zero.
  RollRecord creep;
  for (int i = 0; i < 500; ++i) {
    creep.time.push_back(0.1 * i);
    creep.roll.push_back(0.2 * std::exp(-0.05 * i));
  }
  EXPECT_THROW(analyseRollDecay(creep), InputError);
  EXPECT_THROW(fitRollDecay(creep), InputError);
  // Too few samples, and time that runs backwards in memory.
  RollRecord few = linearRecord(0.35, 0.05, 10.0, 10.0, 100.0);
  EXPECT_THROW(fitRollDecay(few), InputError);
  RollRecord back = linearRecord(0.35, 0.05, 10.0, 0.1, 100.0);
  std::swap(back.time[10], back.time[11]);
  EXPECT_THROW(fitRollDecay(back), InputError);
  EXPECT_THROW(parseDampingModel("septic"), InputError);
  EXPECT_EQ(parseDampingModel("cubic"), DampingModel::kCubic);
  RollDecayFitOptions negative;
  negative.referenceAmplitude = -1.0;
  EXPECT_THROW(fitRollDecay(linearRecord(0.35, 0.05, 10.0, 0.1, 100.0), negative), InputError);
}

}  // namespace
}  // namespace seaway::analysis
