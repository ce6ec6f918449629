// Short-term statistics against laws that share none of its code: the peaks of a narrow-band
// Gaussian process are Rayleigh distributed, P(peak > a) = exp(-a^2 / (2 m0)), and its mean
// zero-up-crossing period is Rice's 2 pi sqrt(m0 / m2) (Longuet-Higgins 1952; Rice 1944), with
// m0 and m2 the moments of the spectrum the process is built from; maximum likelihood fits that
// recover the parameters of samples drawn from known Weibull and Gumbel distributions, with
// standard errors that match the spread of the estimates over many samples; the most probable
// maximum of N Rayleigh peaks, sigma sqrt(2 ln N).

#include "seaway/analysis/response_statistics.h"

#include <cmath>
#include <random>

#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A Gaussian process from n components of equal amplitude spread evenly over [w1, w2] rad/s
// with random phases; m0 and m2 are its spectral moments.
struct Process {
  std::vector<double> omega, amplitude;
  double m0 = 0.0, m2 = 0.0;
};
Process narrowBand(double w1, double w2, int n, double sigma) {
  Process p;
  const double a = sigma * std::sqrt(2.0 / n);
  for (int i = 0; i < n; ++i) {
    const double w = w1 + (w2 - w1) * (i + 0.5) / n;
    p.omega.push_back(w);
    p.amplitude.push_back(a);
    p.m0 += 0.5 * a * a;
    p.m2 += 0.5 * a * a * w * w;
  }
  return p;
}
Record realisation(const Process& p, unsigned seed, double duration, double dt) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
  std::vector<double> phi(p.omega.size());
  for (double& f : phi)
    f = phase(rng);
  Record r;
  r.dt = dt;
  const auto steps = static_cast<std::size_t>(duration / dt);
  r.values.resize(steps + 1);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    double v = 0.0;
    for (std::size_t i = 0; i < phi.size(); ++i)
      v += p.amplitude[i] * std::cos(p.omega[i] * t + phi[i]);
    r.values[k] = v;
  }
  return r;
}

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}
double spreadOf(const std::vector<double>& v) {
  const double m = meanOf(v);
  double s = 0.0;
  for (const double x : v)
    s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

TEST(NormalQuantile, InvertsTheNormalDistribution) {
  EXPECT_NEAR(normalQuantile(0.975), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normalQuantile(0.5), 0.0, 1e-15);
  for (const double p : {1e-12, 1e-6, 0.01, 0.3, 0.9, 0.999999}) {
    const double x = normalQuantile(p);
    EXPECT_REL_NEAR(0.5 * std::erfc(-x / std::sqrt(2.0)), p, 1e-10);
  }
  EXPECT_THROW(normalQuantile(0.0), InputError);
  EXPECT_THROW(normalQuantile(1.0), InputError);
}

// 40 independent realisations (seeds) of a process in [0.9, 1.1] rad/s: the fraction of peaks
// above a, averaged over the seeds, is Rayleigh's within 3 standard errors of that average (the
// seeds are independent, the peaks of one record are not), at 1, 1.5, 2 and 2.5 sigma; Tz is
// Rice's within 0.5 %; the pooled statistics count every record's cycles.
TEST(ResponseStatistics, NarrowBandPeaksAreRayleighAndTzIsRices) {
  const Process p = narrowBand(0.9, 1.1, 100, 2.0);
  const double sigma = std::sqrt(p.m0);
  std::vector<Record> records;
  for (unsigned seed = 1; seed <= 40; ++seed)
    records.push_back(realisation(p, seed, 2000.0, 0.2));
  const std::vector<double> levels{1.0, 1.5, 2.0, 2.5};
  std::vector<std::vector<double>> fractions(levels.size());
  long peaks = 0;
  for (const Record& r : records) {
    const ResponseStatistics one = responseStatistics({r});
    peaks += static_cast<long>(one.peaks.size());
    for (std::size_t k = 0; k < levels.size(); ++k)
      fractions[k].push_back(exceedances(one, {levels[k] * sigma})[0].probability);
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const double rayleigh = std::exp(-0.5 * levels[k] * levels[k]);
    const double error = spreadOf(fractions[k]) / std::sqrt(40.0);
    EXPECT_NEAR(meanOf(fractions[k]), rayleigh, 3.0 * error) << levels[k] << " sigma";
  }
  const ResponseStatistics all = responseStatistics(records);
  EXPECT_EQ(all.records, 40);
  EXPECT_NEAR(all.duration, 40 * 2000.0, 1e-6);
  EXPECT_REL_NEAR(all.tz, 2.0 * kPi * std::sqrt(p.m0 / p.m2), 0.005);
  EXPECT_REL_NEAR(all.std, sigma, 0.01);
  // Pooled: the same cycles as the records one by one (give or take a cycle a record where the
  // common mean differs from a record's own).
  EXPECT_NEAR(static_cast<double>(all.peaks.size()), static_cast<double>(peaks), 40.0);
  // Rayleigh: significant amplitude 2.00 sigma, 1/10 amplitude 2.55 sigma (Longuet-Higgins).
  EXPECT_REL_NEAR(all.significant, 2.0 * sigma, 0.02);
  EXPECT_REL_NEAR(all.oneTenth, 2.546 * sigma, 0.02);
  // The Weibull fit of the peaks: shape 2 and scale sqrt(2) sigma.
  const WeibullFit w = fitWeibull(all.peaks);
  EXPECT_NEAR(w.shape, 2.0, 0.08);
  EXPECT_REL_NEAR(w.scale, std::sqrt(2.0) * sigma, 0.02);
  // The most probable maximum of the peaks in 3 h from it, and from a Gumbel fit of the maxima
  // of 200 s blocks, against sigma sqrt(2 ln N), N = 3 h / Tz.
  const double n = 3.0 * 3600.0 / all.tz;
  const double mpm = sigma * std::sqrt(2.0 * std::log(n));
  const Estimate fromWeibull = mostProbableMaximum(w, all.tz, 3.0 * 3600.0);
  EXPECT_NEAR(fromWeibull.value, mpm, 3.0 * fromWeibull.std + 0.01 * mpm);
  const GumbelFit g = fitGumbel(records, all.mean, 200.0);
  EXPECT_EQ(g.n, 400);
  const Estimate fromGumbel = mostProbableMaximum(g, 3.0 * 3600.0);
  EXPECT_NEAR(fromGumbel.value, mpm, 3.0 * fromGumbel.std + 0.03 * mpm);
}

// Exceedance intervals: Wilson's, which hold the true probability about 95 % of the time.
TEST(ResponseStatistics, ExceedanceIntervalsCoverTheTrueProbability) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int covered = 0;
  const int trials = 2000;
  for (int t = 0; t < trials; ++t) {
    ResponseStatistics s;
    for (int i = 0; i < 60; ++i)
      s.peaks.push_back(u(rng));  // uniform: P(peak > 0.9) = 0.1
    const Exceedance e = exceedances(s, {0.9})[0];
    covered += e.interval.low <= 0.1 && 0.1 <= e.interval.high;
  }
  const double coverage = static_cast<double>(covered) / trials;
  EXPECT_GT(coverage, 0.92);
  EXPECT_LT(coverage, 0.98);
}

// Maximum likelihood on samples of known distributions: over 200 samples of 2,000, the mean
// estimate is the true value within 3 standard errors of that mean, and the reported standard
// error (from the observed information) is the spread of the estimates within 15 %.
TEST(ExtremeValueFits, WeibullAndGumbelRecoverTheirParameters) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(1e-12, 1.0);
  std::vector<double> shapes, scales, shapeStd, scaleStd;
  std::vector<double> locations, gscales, locationStd, gscaleStd;
  for (int rep = 0; rep < 200; ++rep) {
    std::vector<double> w(2000), g(2000);
    for (std::size_t i = 0; i < w.size(); ++i) {
      w[i] = 3.0 * std::pow(-std::log(u(rng)), 1.0 / 1.7);
      g[i] = 5.0 - 0.8 * std::log(-std::log(u(rng)));
    }
    const WeibullFit wf = fitWeibull(w);
    shapes.push_back(wf.shape);
    scales.push_back(wf.scale);
    shapeStd.push_back(wf.shapeStd);
    scaleStd.push_back(wf.scaleStd);
    const GumbelFit gf = fitGumbelMaxima(g, 60.0);
    locations.push_back(gf.location);
    gscales.push_back(gf.scale);
    locationStd.push_back(gf.locationStd);
    gscaleStd.push_back(gf.scaleStd);
  }
  const double root = std::sqrt(200.0);
  EXPECT_NEAR(meanOf(shapes), 1.7, 3.0 * spreadOf(shapes) / root);
  EXPECT_NEAR(meanOf(scales), 3.0, 3.0 * spreadOf(scales) / root);
  EXPECT_REL_NEAR(meanOf(shapeStd), spreadOf(shapes), 0.15);
  EXPECT_REL_NEAR(meanOf(scaleStd), spreadOf(scales), 0.15);
  EXPECT_NEAR(meanOf(locations), 5.0, 3.0 * spreadOf(locations) / root);
  EXPECT_NEAR(meanOf(gscales), 0.8, 3.0 * spreadOf(gscales) / root);
  EXPECT_REL_NEAR(meanOf(locationStd), spreadOf(locations), 0.15);
  EXPECT_REL_NEAR(meanOf(gscaleStd), spreadOf(gscales), 0.15);
}

// The most probable maximum: Rayleigh peaks (shape 2, scale sqrt 2 sigma) give sigma
// sqrt(2 ln N); a Gumbel of 60 s blocks moved to 3 h is location + scale ln(180).
TEST(ExtremeValueFits, MostProbableMaxima) {
  WeibullFit w;
  w.shape = 2.0;
  w.scale = std::sqrt(2.0) * 1.5;
  const Estimate e = mostProbableMaximum(w, 8.0, 3.0 * 3600.0);
  EXPECT_NEAR(e.value, 1.5 * std::sqrt(2.0 * std::log(3.0 * 3600.0 / 8.0)), 1e-12);
  EXPECT_EQ(e.std, 0.0);
  GumbelFit g;
  g.location = 4.0;
  g.scale = 0.5;
  g.block = 60.0;
  g.locationStd = 0.1;
  EXPECT_NEAR(mostProbableMaximum(g, 3.0 * 3600.0).value, 4.0 + 0.5 * std::log(180.0), 1e-12);
  EXPECT_NEAR(mostProbableMaximum(g, 3.0 * 3600.0).std, 0.1, 1e-12);
  EXPECT_THROW(mostProbableMaximum(w, 8.0, 10.0), InputError);
}

TEST(ResponseStatistics, BadRecordsAreInputErrors) {
  EXPECT_THROW(responseStatistics({}), InputError);
  EXPECT_THROW(responseStatistics({Record{{1.0, 2.0}, 0.1}}), InputError);
  EXPECT_THROW(responseStatistics({Record{{1.0, 2.0, 3.0}, 0.0}}), InputError);
  EXPECT_THROW(responseStatistics({Record{{1.0, std::nan(""), 3.0}, 0.1}}), InputError);
  EXPECT_THROW(fitWeibull({1.0, 2.0}), InputError);
  EXPECT_THROW(fitGumbelMaxima({1.0, 1.0, 1.0, 1.0, 1.0, 1.0}, 10.0), InputError);
}

}  // namespace
}  // namespace seaway::analysis
