#pragma once
// Short-term statistics of a response (roll, an acceleration) over one or several records (the
// seeds of one condition, each an independent realisation of the same sea): moments, the
// mean zero-up-crossing period, the peaks one per cycle (the largest value between two
// successive up-crossings of the mean), significant (1/3) and 1/10 amplitudes, exceedance
// probabilities of thresholds with their confidence intervals, and extreme values: a Weibull
// fit of the peaks and a Gumbel fit of block maxima (maximum likelihood, standard errors from
// the observed information), each giving the most probable maximum in a duration with its
// standard error (delta method).
//
// The records of several seeds are combined by pooling: one mean over all samples, the
// crossings, peaks and durations of every record together (no cycle spans two records).

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace seaway::analysis {

// One record: uniformly sampled values (at least 3) and the sampling interval.
struct Record {
  std::vector<double> values;
  double dt = 0.0;  // s
};

struct Interval {
  double low = 0.0, high = 0.0;
};

// P(peak > threshold) estimated by the fraction of peaks above it, with the Wilson score
// interval at the confidence asked (the peaks of a stationary record taken as independent).
struct Exceedance {
  double threshold = 0.0;
  long above = 0, peaks = 0;
  double probability = 0.0;
  Interval interval;
};

// Weibull distribution of the peaks, P(peak > a) = exp(-(a / scale)^shape): shape 2 with
// scale sqrt(2 m0) is Rayleigh.
struct WeibullFit {
  double shape = 0.0, scale = 0.0;
  double shapeStd = 0.0, scaleStd = 0.0, covariance = 0.0;
  long n = 0;
};

// Gumbel distribution of block maxima, P(max < y) = exp(-exp(-(y - location) / scale)).
struct GumbelFit {
  double location = 0.0, scale = 0.0;
  double locationStd = 0.0, scaleStd = 0.0, covariance = 0.0;
  double block = 0.0;  // s, the block length
  long n = 0;
};

struct Estimate {
  double value = 0.0, std = 0.0;
};

struct ResponseStatistics {
  long records = 0, samples = 0;
  double duration = 0.0;  // s, all records
  double mean = 0.0, rms = 0.0, std = 0.0, min = 0.0, max = 0.0, maxAbs = 0.0;
  long upCrossings = 0;
  double tz = 0.0;  // s, mean zero-up-crossing period (about the mean); 0 with no crossing
  // Crest amplitudes above the mean, one per complete cycle (between two up-crossings), each
  // refined by a parabola through the largest sample and its neighbours.
  std::vector<double> peaks;
  double significant = 0.0;  // mean of the highest third of the peaks
  double oneTenth = 0.0;     // mean of the highest tenth
  double maxPeak = 0.0;
};

// Throws InputError when there is no record, a record has fewer than 3 values or a sampling
// interval that is not positive, or a value is not finite.
ResponseStatistics responseStatistics(const std::vector<Record>& records);

std::vector<Exceedance> exceedances(const ResponseStatistics& s,
                                    const std::vector<double>& thresholds,
                                    double confidence = 0.95);

// Maximum likelihood; throws InputError with fewer than 10 positive peaks.
WeibullFit fitWeibull(const std::vector<double>& peaks);
// Block maxima of the records (blocks of `block` seconds, whole blocks only, about the mean as
// the peaks are) and their maximum likelihood Gumbel fit; throws InputError with fewer than
// 5 blocks.
GumbelFit fitGumbel(const std::vector<Record>& records, double mean, double block);
GumbelFit fitGumbelMaxima(const std::vector<double>& maxima, double block);

// The most probable maximum (the mode of the largest value's distribution) in `seconds`:
// from the peaks' Weibull fit, with seconds / tz peaks: scale (ln N)^(1 / shape), for large N;
// from the block maxima's Gumbel fit: location + scale ln(seconds / block).
Estimate mostProbableMaximum(const WeibullFit& w, double tz, double seconds);
Estimate mostProbableMaximum(const GumbelFit& g, double seconds);

// The standard normal quantile (Newton's method on erfc), for confidence intervals; p in (0, 1).
double normalQuantile(double p);

}  // namespace seaway::analysis
