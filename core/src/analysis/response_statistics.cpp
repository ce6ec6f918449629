#include "seaway/analysis/response_statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "seaway/error.h"

namespace seaway::analysis {

namespace {

// The mean of the largest `fraction` of the values (at least one).
double meanOfHighest(std::vector<double> v, double fraction) {
  if (v.empty())
    return 0.0;
  std::sort(v.begin(), v.end(), std::greater<>());
  const std::size_t n = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::floor(fraction * static_cast<double>(v.size()))));
  return std::accumulate(v.begin(), v.begin() + static_cast<long>(n), 0.0) / static_cast<double>(n);
}

// The largest value near sample j of y, refined by the parabola through j - 1, j, j + 1.
double refinedPeak(const std::vector<double>& y, std::size_t j) {
  if (j == 0 || j + 1 >= y.size())
    return y[j];
  const double a = y[j - 1], b = y[j], c = y[j + 1];
  const double curvature = a - 2.0 * b + c;
  if (!(curvature < 0.0))
    return b;
  return b - (c - a) * (c - a) / (8.0 * curvature);
}

// Covariance of a two-parameter maximum likelihood estimate: the inverse of the observed
// information, the log-likelihood's Hessian by central differences at the estimate.
struct Covariance {
  double aa = 0.0, bb = 0.0, ab = 0.0;
};
Covariance observedCovariance(const std::function<double(double, double)>& logLikelihood, double a,
                              double b) {
  const double ha = 1e-4 * std::abs(a), hb = 1e-4 * std::abs(b);
  const double f0 = logLikelihood(a, b);
  const double faa = (logLikelihood(a + ha, b) - 2.0 * f0 + logLikelihood(a - ha, b)) / (ha * ha);
  const double fbb = (logLikelihood(a, b + hb) - 2.0 * f0 + logLikelihood(a, b - hb)) / (hb * hb);
  const double fab = (logLikelihood(a + ha, b + hb) - logLikelihood(a + ha, b - hb) -
                      logLikelihood(a - ha, b + hb) + logLikelihood(a - ha, b - hb)) /
                     (4.0 * ha * hb);
  // Information I = -H; covariance = I^-1.
  const double i11 = -faa, i22 = -fbb, i12 = -fab;
  const double det = i11 * i22 - i12 * i12;
  if (!(det > 0.0))
    return {};
  return {i22 / det, i11 / det, -i12 / det};
}

// A root of f in [lo, hi] where f(lo) < 0 < f(hi), by bisection to the last bits.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::abs(hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double normalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0))
    throw InputError("a probability strictly between 0 and 1 is needed");
  // Phi(x) = erfc(-x / sqrt 2) / 2; Newton from 0 converges for every p in (0, 1) but slowly
  // in the far tails, so start from the tail's asymptote there.
  double x = 0.0;
  if (p < 1e-3 || p > 1.0 - 1e-3) {
    const double q = std::min(p, 1.0 - p);
    const double t = std::sqrt(-2.0 * std::log(q));
    x = (p < 0.5 ? -1.0 : 1.0) * (t - std::log(t) / t);
  }
  for (int i = 0; i < 100; ++i) {
    const double phi = 0.5 * std::erfc(-x / std::sqrt(2.0));
    const double density = std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::acos(-1.0));
    const double step = (phi - p) / density;
    x -= step;
    if (std::abs(step) < 1e-15 * std::max(1.0, std::abs(x)))
      break;
  }
  return x;
}

ResponseStatistics responseStatistics(const std::vector<Record>& records) {
  if (records.empty())
    throw InputError("no record to take statistics of");
  ResponseStatistics s;
  s.records = static_cast<long>(records.size());
  double sum = 0.0, sumSq = 0.0;
  s.min = HUGE_VAL;
  s.max = -HUGE_VAL;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const Record& rec = records[r];
    if (rec.values.size() < 3)
      throw InputError("record " + std::to_string(r + 1) + " has fewer than 3 values");
    if (!(rec.dt > 0.0) || !std::isfinite(rec.dt))
      throw InputError("record " + std::to_string(r + 1) +
                       ": the sampling interval must be "
                       "positive");
    for (const double v : rec.values) {
      if (!std::isfinite(v))
        throw InputError("record " + std::to_string(r + 1) + " has a value that is not finite");
      sum += v;
      sumSq += v * v;
      s.min = std::min(s.min, v);
      s.max = std::max(s.max, v);
    }
    s.samples += static_cast<long>(rec.values.size());
    s.duration += rec.dt * static_cast<double>(rec.values.size() - 1);
  }
  const double n = static_cast<double>(s.samples);
  s.mean = sum / n;
  s.rms = std::sqrt(sumSq / n);
  s.std = std::sqrt(std::max(0.0, sumSq / n - s.mean * s.mean));
  s.maxAbs = std::max(std::abs(s.min), std::abs(s.max));
  for (const Record& rec : records) {
    std::vector<double> y(rec.values.size());
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] = rec.values[i] - s.mean;
    // Up-crossings of the mean: y[i - 1] < 0 <= y[i]. A peak is the largest value between two
    // successive ones (a complete cycle).
    std::size_t last = 0;
    bool started = false;
    for (std::size_t i = 1; i < y.size(); ++i) {
      if (!(y[i - 1] < 0.0 && y[i] >= 0.0))
        continue;
      ++s.upCrossings;
      if (started) {
        const auto top =
            std::max_element(y.begin() + static_cast<long>(last), y.begin() + static_cast<long>(i));
        const double peak = refinedPeak(y, static_cast<std::size_t>(top - y.begin()));
        if (peak > 0.0)
          s.peaks.push_back(peak);
      }
      last = i;
      started = true;
    }
  }
  s.tz = s.upCrossings ? s.duration / static_cast<double>(s.upCrossings) : 0.0;
  s.significant = meanOfHighest(s.peaks, 1.0 / 3.0);
  s.oneTenth = meanOfHighest(s.peaks, 0.1);
  s.maxPeak = s.peaks.empty() ? 0.0 : *std::max_element(s.peaks.begin(), s.peaks.end());
  return s;
}

std::vector<Exceedance> exceedances(const ResponseStatistics& s,
                                    const std::vector<double>& thresholds, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("the confidence must be between 0 and 1");
  const double z = normalQuantile(0.5 + 0.5 * confidence);
  std::vector<Exceedance> out;
  const auto n = static_cast<double>(s.peaks.size());
  for (const double a : thresholds) {
    Exceedance e;
    e.threshold = a;
    e.peaks = static_cast<long>(s.peaks.size());
    e.above = std::count_if(s.peaks.begin(), s.peaks.end(), [&](double p) { return p > a; });
    if (e.peaks > 0) {
      // Wilson's score interval: well behaved at 0 and 1 and for few peaks above.
      const double p = static_cast<double>(e.above) / n;
      const double z2n = z * z / n;
      const double centre = (p + 0.5 * z2n) / (1.0 + z2n);
      const double half = z / (1.0 + z2n) * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n));
      e.probability = p;
      e.interval = {std::max(0.0, centre - half), std::min(1.0, centre + half)};
    } else {
      e.interval = {0.0, 1.0};
    }
    out.push_back(e);
  }
  return out;
}

WeibullFit fitWeibull(const std::vector<double>& peaks) {
  std::vector<double> x;
  for (const double p : peaks) {
    if (p > 0.0 && std::isfinite(p))
      x.push_back(p);
  }
  if (x.size() < 10)
    throw InputError("a Weibull fit needs at least 10 positive peaks (" + std::to_string(x.size()) +
                     " here)");
  // In units of the largest peak (the shape does not depend on the unit; no overflow).
  const double top = *std::max_element(x.begin(), x.end());
  const auto n = static_cast<double>(x.size());
  double meanLog = 0.0;
  for (double& v : x) {
    v /= top;
    meanLog += std::log(v);
  }
  meanLog /= n;
  // The likelihood equation for the shape k, increasing in k:
  // sum x^k ln x / sum x^k - 1 / k - mean ln x = 0.
  auto g = [&](double k) {
    double a = 0.0, b = 0.0;
    for (const double v : x) {
      const double w = std::pow(v, k);
      a += w * std::log(v);
      b += w;
    }
    return a / b - 1.0 / k - meanLog;
  };
  double lo = 0.01, hi = 100.0;
  if (!(g(lo) < 0.0 && g(hi) > 0.0))
    throw InputError("the peaks admit no Weibull fit (all of one size?)");
  const double k = bisect(g, lo, hi);
  double sk = 0.0;
  for (const double v : x)
    sk += std::pow(v, k);
  const double scaled = std::pow(sk / n, 1.0 / k);
  WeibullFit w;
  w.n = static_cast<long>(x.size());
  w.shape = k;
  w.scale = scaled * top;
  auto logLikelihood = [&](double shape, double scale) {
    const double s = scale / top;
    double l = n * std::log(shape / s);
    for (const double v : x)
      l += (shape - 1.0) * std::log(v / s) - std::pow(v / s, shape);
    return l - n * std::log(top);
  };
  const Covariance c = observedCovariance(logLikelihood, w.shape, w.scale);
  w.shapeStd = std::sqrt(c.aa);
  w.scaleStd = std::sqrt(c.bb);
  w.covariance = c.ab;
  return w;
}

GumbelFit fitGumbelMaxima(const std::vector<double>& maxima, double block) {
  if (maxima.size() < 5)
    throw InputError("a Gumbel fit needs at least 5 block maxima (" +
                     std::to_string(maxima.size()) + " here)");
  const auto n = static_cast<double>(maxima.size());
  const double mean = std::accumulate(maxima.begin(), maxima.end(), 0.0) / n;
  double var = 0.0;
  for (const double y : maxima)
    var += (y - mean) * (y - mean);
  const double sd = std::sqrt(var / (n - 1.0));
  if (!(sd > 0.0))
    throw InputError("the block maxima admit no Gumbel fit (all equal)");
  const double low = *std::min_element(maxima.begin(), maxima.end());
  // The likelihood equation for the scale b: b - mean + sum y w / sum w = 0, w = exp(-y / b)
  // (taken relative to the smallest maximum: no overflow).
  auto weighted = [&](double b) {
    double a = 0.0, s = 0.0;
    for (const double y : maxima) {
      const double w = std::exp(-(y - low) / b);
      a += y * w;
      s += w;
    }
    return std::pair<double, double>(a / s, s / n);
  };
  auto f = [&](double b) { return b - mean + weighted(b).first; };
  double lo = 1e-6 * sd, hi = 100.0 * sd;
  if (!(f(lo) < 0.0 && f(hi) > 0.0))
    throw InputError("the block maxima admit no Gumbel fit");
  GumbelFit g;
  g.n = static_cast<long>(maxima.size());
  g.block = block;
  g.scale = bisect(f, lo, hi);
  g.location = low - g.scale * std::log(weighted(g.scale).second);
  auto logLikelihood = [&](double location, double scale) {
    double l = -n * std::log(scale);
    for (const double y : maxima) {
      const double z = (y - location) / scale;
      l -= z + std::exp(-z);
    }
    return l;
  };
  const Covariance c = observedCovariance(logLikelihood, g.location, g.scale);
  g.locationStd = std::sqrt(c.aa);
  g.scaleStd = std::sqrt(c.bb);
  g.covariance = c.ab;
  return g;
}

GumbelFit fitGumbel(const std::vector<Record>& records, double mean, double block) {
  if (!(block > 0.0) || !std::isfinite(block))
    throw InputError("the block length must be positive");
  std::vector<double> maxima;
  for (const Record& rec : records) {
    const auto per = static_cast<std::size_t>(std::floor(block / rec.dt + 1e-9));
    if (per < 2)
      throw InputError("a block of " + std::to_string(block) + " s holds fewer than 2 samples");
    for (std::size_t first = 0; first + per <= rec.values.size(); first += per) {
      const auto top = std::max_element(rec.values.begin() + static_cast<long>(first),
                                        rec.values.begin() + static_cast<long>(first + per));
      maxima.push_back(*top - mean);
    }
  }
  return fitGumbelMaxima(maxima, block);
}

Estimate mostProbableMaximum(const WeibullFit& w, double tz, double seconds) {
  if (!(tz > 0.0) || !(seconds > tz * std::exp(1.0)))
    throw InputError("the duration must hold more than e mean zero-up-crossing periods");
  const double lnN = std::log(seconds / tz);
  const double x = w.scale * std::pow(lnN, 1.0 / w.shape);
  // Delta method: dx/dscale = x / scale, dx/dshape = -x ln(ln N) / shape^2.
  const double dScale = x / w.scale;
  const double dShape = -x * std::log(lnN) / (w.shape * w.shape);
  const double var = dScale * dScale * w.scaleStd * w.scaleStd +
                     dShape * dShape * w.shapeStd * w.shapeStd +
                     2.0 * dScale * dShape * w.covariance;
  return {x, std::sqrt(std::max(0.0, var))};
}

Estimate mostProbableMaximum(const GumbelFit& g, double seconds) {
  if (!(seconds > 0.0))
    throw InputError("the duration must be positive");
  const double l = std::log(seconds / g.block);
  const double x = g.location + g.scale * l;
  const double var =
      g.locationStd * g.locationStd + l * l * g.scaleStd * g.scaleStd + 2.0 * l * g.covariance;
  return {x, std::sqrt(std::max(0.0, var))};
}

}  // namespace seaway::analysis
