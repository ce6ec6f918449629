#include "seaway/analysis/roll_decay.h"

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../common/text_fields.h"
#include "seaway/error.h"
#include "seaway/frames.h"

namespace seaway::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Peaks below this fraction of the largest one end the analysis.
constexpr double kMinPeakFraction = 0.01;
// Peaks must stand this many noise standard deviations above zero.
constexpr double kMinPeakNoiseRatio = 8.0;
// RK4 steps per natural period in simulateRollDecay.
constexpr double kStepsPerPeriod = 200.0;

using text::parseNumber;
using text::splitFields;
using text::trim;

// Throws InputError unless the record has matching finite columns, enough samples and
// strictly increasing time.
void validateRecord(const RollRecord& r) {
  if (r.time.size() != r.roll.size()) {
    throw InputError("time and roll have different lengths", r.source, 0, "roll");
  }
  if (r.time.size() < static_cast<std::size_t>(kMinRollSamples)) {
    throw InputError("too few samples (" + std::to_string(r.time.size()) + "; at least " +
                         std::to_string(kMinRollSamples) + " needed)",
                     r.source, 0, "roll");
  }
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (!std::isfinite(r.time[i]) || !std::isfinite(r.roll[i])) {
      throw InputError("sample " + std::to_string(i) + " is not finite", r.source, 0, "roll");
    }
    if (i > 0 && !(r.time[i] > r.time[i - 1])) {
      throw InputError("time does not increase at sample " + std::to_string(i), r.source, 0,
                       "time");
    }
  }
}

// Noise standard deviation from the median absolute fourth difference (a smooth, finely
// sampled signal contributes little to it; white noise of deviation s gives sqrt(70) s).
double estimateNoise(const std::vector<double>& y) {
  if (y.size() < 5)
    return 0.0;
  std::vector<double> d;
  d.reserve(y.size() - 4);
  for (std::size_t i = 2; i + 2 < y.size(); ++i) {
    d.push_back(std::abs(y[i - 2] - 4.0 * y[i - 1] + 6.0 * y[i] - 4.0 * y[i + 1] + y[i + 2]));
  }
  const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return *mid / (0.6745 * std::sqrt(70.0));
}

// Least-squares parabola y = c0 + c1 x + c2 x^2 through (x, y), x already centred and scaled.
Eigen::Vector3d fitParabola(const std::vector<double>& x, const std::vector<double>& y) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Eigen::Vector3d row(1.0, x[i], x[i] * x[i]);
    a += row * row.transpose();
    b += row * y[i];
  }
  return a.colPivHouseholderQr().solve(b);
}

// Refines the extremum at sample k (sign s) with a least-squares parabola over the samples
// within halfWidth seconds of it (at least its two neighbours).
RollPeak refinePeak(const RollRecord& r, std::size_t k, int s, double halfWidth) {
  const std::size_t n = r.time.size();
  std::size_t lo = k;
  std::size_t hi = k;
  while (lo > 0 && r.time[k] - r.time[lo - 1] <= halfWidth)
    --lo;
  while (hi + 1 < n && r.time[hi + 1] - r.time[k] <= halfWidth)
    ++hi;
  if (lo == k && k > 0)
    --lo;
  if (hi == k && k + 1 < n)
    ++hi;
  RollPeak raw{r.time[k], r.roll[k]};
  if (hi - lo < 2)
    return raw;
  const double scale = std::max(r.time[hi] - r.time[k], r.time[k] - r.time[lo]);
  std::vector<double> x;
  std::vector<double> y;
  for (std::size_t j = lo; j <= hi; ++j) {
    x.push_back((r.time[j] - r.time[k]) / scale);
    y.push_back(r.roll[j]);
  }
  const Eigen::Vector3d c = fitParabola(x, y);
  // Keep the vertex only when the parabola bends the right way and its vertex is in the window.
  if (!(c[2] * s < 0.0))
    return raw;
  const double xv = -c[1] / (2.0 * c[2]);
  if (std::abs(xv) > 1.0)
    return raw;
  return RollPeak{r.time[k] + xv * scale, c[0] - c[1] * c[1] / (4.0 * c[2])};
}

// Half cycles of the record: the samples from where the signal enters one side of the
// hysteresis band [-h, h] until it enters the other side.
struct HalfCycle {
  std::size_t begin = 0;
  std::size_t end = 0;  // one past the last sample
  int sign = 0;
};

std::vector<HalfCycle> halfCycles(const std::vector<double>& y, double h) {
  std::vector<HalfCycle> cycles;
  int state = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const int s = y[i] > h ? 1 : (y[i] < -h ? -1 : 0);
    if (s == 0 || s == state)
      continue;
    if (!cycles.empty())
      cycles.back().end = i;
    cycles.push_back(HalfCycle{i, y.size(), s});
    state = s;
  }
  return cycles;
}

// Peak refinement, acceptance and ordering: the alternating peaks of a record.
std::vector<RollPeak> findPeaks(const RollRecord& r, double noise, double& halfPeriod) {
  const std::vector<double>& y = r.roll;
  const std::vector<double>& t = r.time;
  double maxAbs = 0.0;
  for (double v : y)
    maxAbs = std::max(maxAbs, std::abs(v));
  const double h = std::max(4.0 * noise, 1e-3 * maxAbs);
  const std::vector<HalfCycle> cycles = halfCycles(y, h);
  if (cycles.size() < 3) {
    throw InputError("no oscillation: the roll angle changes sign " +
                         std::to_string(cycles.empty() ? 0 : cycles.size() - 1) +
                         " times (a decay record needs at least 3 peaks)",
                     r.source, 0, "roll");
  }

  // Half period from the median spacing of the entries into the band's sides.
  std::vector<double> spacing;
  for (std::size_t i = 1; i < cycles.size(); ++i) {
    spacing.push_back(t[cycles[i].begin] - t[cycles[i - 1].begin]);
  }
  const auto mid = spacing.begin() + static_cast<std::ptrdiff_t>(spacing.size() / 2);
  std::nth_element(spacing.begin(), mid, spacing.end());
  halfPeriod = *mid;

  // The extremum of each half cycle; open half cycles at the ends count only when the
  // extremum lies well inside the record.
  std::vector<RollPeak> candidates;
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const HalfCycle& hc = cycles[c];
    std::size_t k = hc.begin;
    for (std::size_t i = hc.begin; i < hc.end; ++i) {
      if (hc.sign * y[i] > hc.sign * y[k])
        k = i;
    }
    const bool openStart = c == 0 && std::abs(y.front()) > h;
    const bool openEnd = c + 1 == cycles.size();
    if (openStart && (k == 0 || t[k] - t.front() < 0.25 * halfPeriod))
      continue;
    if (openEnd && (k + 1 == y.size() || t.back() - t[k] < 0.25 * halfPeriod))
      continue;
    candidates.push_back(refinePeak(r, k, hc.sign, 0.1 * halfPeriod));
  }

  // Keep peaks from the first one until the first that is too small.
  double maxPeak = 0.0;
  for (const RollPeak& p : candidates)
    maxPeak = std::max(maxPeak, std::abs(p.roll));
  const double floor = std::max(kMinPeakFraction * maxPeak, kMinPeakNoiseRatio * noise);
  std::vector<RollPeak> peaks;
  for (const RollPeak& p : candidates) {
    if (std::abs(p.roll) < floor)
      break;
    peaks.push_back(p);
  }
  if (peaks.size() < 3) {
    throw InputError("no oscillation: only " + std::to_string(peaks.size()) +
                         " clear peaks (a decay record needs at least 3)",
                     r.source, 0, "roll");
  }
  return peaks;
}

// Roll acceleration of eq. (1).
double rollAcceleration(const RollDecayParameters& p, double phi, double rate) {
  return -p.b1 * rate - p.b2 * rate * std::abs(rate) - p.b3 * rate * rate * rate -
         p.omega0 * p.omega0 * phi;
}

// Unknowns of the least-squares fit, scaled to order one.
struct FitLayout {
  int count = 4;  // roll0, rollRate0, omega0, b1 [, b2 [, b3]]
  Eigen::VectorXd scale;
};

RollDecayParameters toParameters(const Eigen::VectorXd& theta, const FitLayout& layout) {
  RollDecayParameters p;
  p.omega0 = theta[2] * layout.scale[2];
  p.b1 = theta[3] * layout.scale[3];
  if (layout.count > 4)
    p.b2 = theta[4] * layout.scale[4];
  if (layout.count > 5)
    p.b3 = theta[5] * layout.scale[5];
  return p;
}

// Residuals simulated minus recorded for scaled unknowns theta; false when the simulation
// diverges or omega0 is not positive.
bool residuals(const RollRecord& r, const Eigen::VectorXd& theta, const FitLayout& layout,
               Eigen::VectorXd& res) {
  const RollDecayParameters p = toParameters(theta, layout);
  if (!(p.omega0 > 0.0))
    return false;
  const std::vector<double> sim =
      simulateRollDecay(p, theta[0] * layout.scale[0], theta[1] * layout.scale[1], r.time);
  res.resize(static_cast<Eigen::Index>(sim.size()));
  for (std::size_t i = 0; i < sim.size(); ++i) {
    if (!std::isfinite(sim[i]))
      return false;
    res[static_cast<Eigen::Index>(i)] = sim[i] - r.roll[i];
  }
  return true;
}

}  // namespace

RollRecord parseRollRecord(std::istream& in, const std::string& source) {
  RollRecord rec;
  rec.source = source;
  std::string line;
  int lineNo = 0;
  bool firstLine = true;
  int timeCol = -1;
  int rollCol = -1;
  bool degrees = true;
  std::string timeName = "time";
  std::string rollName = "roll";
  // Read line by line: comments and blanks skipped, the header resolved on the first line.
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string text = trim(line);
    if (text.empty() || text[0] == '#')
      continue;
    const std::vector<std::string> fields = splitFields(text);
    if (firstLine) {
      firstLine = false;
      bool anyNumeric = false;
      double dummy = 0.0;
      for (const std::string& f : fields)
        anyNumeric = anyNumeric || parseNumber(f, dummy);
      if (!anyNumeric) {
        // A header: use the named columns when present.
        for (std::size_t i = 0; i < fields.size(); ++i) {
          const int col = static_cast<int>(i);
          if (fields[i] == "time_s")
            timeCol = col;
          if (fields[i] == "roll_deg" || fields[i] == "roll_rad") {
            rollCol = col;
            degrees = fields[i] == "roll_deg";
          }
        }
        if (timeCol >= 0 && rollCol >= 0) {
          timeName = fields[static_cast<std::size_t>(timeCol)];
          rollName = fields[static_cast<std::size_t>(rollCol)];
        } else {
          timeCol = rollCol = -1;
          degrees = true;
        }
        continue;
      }
    }
    // Without named columns, the first two numeric fields of the first data row decide.
    if (timeCol < 0) {
      double dummy = 0.0;
      for (std::size_t i = 0; i < fields.size() && rollCol < 0; ++i) {
        if (!parseNumber(fields[i], dummy))
          continue;
        if (timeCol < 0) {
          timeCol = static_cast<int>(i);
        } else {
          rollCol = static_cast<int>(i);
        }
      }
      if (rollCol < 0) {
        throw InputError("a data row needs two numeric columns (time in s, roll in deg)", source,
                         lineNo);
      }
    }
    // One sample: both fields present and numeric, time increasing.
    const std::size_t need = static_cast<std::size_t>(std::max(timeCol, rollCol)) + 1;
    if (fields.size() < need) {
      throw InputError("expected at least " + std::to_string(need) + " fields, found " +
                           std::to_string(fields.size()),
                       source, lineNo);
    }
    double t = 0.0;
    double phi = 0.0;
    const std::string& tf = fields[static_cast<std::size_t>(timeCol)];
    const std::string& pf = fields[static_cast<std::size_t>(rollCol)];
    if (!parseNumber(tf, t)) {
      throw InputError("'" + tf + "' is not a finite number", source, lineNo, timeName);
    }
    if (!parseNumber(pf, phi)) {
      throw InputError("'" + pf + "' is not a finite number", source, lineNo, rollName);
    }
    if (!rec.time.empty() && !(t > rec.time.back())) {
      throw InputError("time does not increase", source, lineNo, timeName);
    }
    rec.time.push_back(t);
    rec.roll.push_back(degrees ? deg2rad(phi) : phi);
  }
  if (rec.time.size() < static_cast<std::size_t>(kMinRollSamples)) {
    throw InputError("too few samples (" + std::to_string(rec.time.size()) + "; at least " +
                         std::to_string(kMinRollSamples) + " needed)",
                     source, 0);
  }
  return rec;
}

RollRecord readRollRecord(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open the roll record", path);
  return parseRollRecord(in, path);
}

RollDecayAnalysis analyseRollDecay(const RollRecord& record) {
  validateRecord(record);
  RollDecayAnalysis a;
  a.noise = estimateNoise(record.roll);
  double halfPeriod = 0.0;
  a.peaks = findPeaks(record, a.noise, halfPeriod);
  const std::size_t n = a.peaks.size();

  // Damped period: twice the least-squares slope of peak time against peak number.
  double meanI = 0.0;
  double meanT = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    meanI += static_cast<double>(i);
    meanT += a.peaks[i].time;
  }
  meanI /= static_cast<double>(n);
  meanT /= static_cast<double>(n);
  double sxy = 0.0;
  double sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double di = static_cast<double>(i) - meanI;
    sxy += di * (a.peaks[i].time - meanT);
    sxx += di * di;
  }
  a.dampedPeriod = 2.0 * sxy / sxx;
  a.omegaDamped = 2.0 * kPi / a.dampedPeriod;

  // Log decrements between same-sign peaks, eq. (2), and the damping ratio they give.
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < n; ++i) {
    a.logDecrements.push_back(std::log(std::abs(a.peaks[i].roll) / std::abs(a.peaks[i + 2].roll)));
    sum += a.logDecrements.back();
  }
  a.meanLogDecrement = sum / static_cast<double>(a.logDecrements.size());
  const double lambda = a.meanLogDecrement;
  a.zeta = lambda / std::sqrt(4.0 * kPi * kPi + lambda * lambda);
  a.omega0 = a.omegaDamped / std::sqrt(1.0 - a.zeta * a.zeta);

  // Extinction curve and its least-squares fit dphi = a phi + b phi^2, eq. (3).
  double s2 = 0.0;
  double s3 = 0.0;
  double s4 = 0.0;
  double sd1 = 0.0;
  double sd2 = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double p0 = std::abs(a.peaks[i].roll);
    const double p1 = std::abs(a.peaks[i + 1].roll);
    ExtinctionPoint e{0.5 * (p0 + p1), p0 - p1};
    a.extinction.push_back(e);
    s2 += e.amplitude * e.amplitude;
    s3 += e.amplitude * e.amplitude * e.amplitude;
    s4 += e.amplitude * e.amplitude * e.amplitude * e.amplitude;
    sd1 += e.decrement * e.amplitude;
    sd2 += e.decrement * e.amplitude * e.amplitude;
  }
  const double det = s2 * s4 - s3 * s3;
  ExtinctionFit& f = a.extinctionFit;
  if (a.extinction.size() >= 2 && det > 1e-12 * s2 * s4) {
    f.a = (sd1 * s4 - sd2 * s3) / det;
    f.b = (s2 * sd2 - s3 * sd1) / det;
  } else {
    f.a = sd1 / s2;
    f.b = 0.0;
  }
  f.b1 = 2.0 * a.omega0 * f.a / kPi;
  f.b2 = 0.75 * f.b;
  return a;
}

DampingModel parseDampingModel(std::string_view name) {
  if (name == "linear")
    return DampingModel::kLinear;
  if (name == "quadratic")
    return DampingModel::kQuadratic;
  if (name == "cubic")
    return DampingModel::kCubic;
  throw InputError("unknown damping model '" + std::string(name) + "' (linear, quadratic or cubic)",
                   "", 0, "--model");
}

const char* dampingModelName(DampingModel model) {
  switch (model) {
    case DampingModel::kLinear:
      return "linear";
    case DampingModel::kQuadratic:
      return "quadratic";
    case DampingModel::kCubic:
      return "cubic";
  }
  return "linear";
}

double equivalentLinearDamping(const RollDecayParameters& p, double amplitude) {
  const double w = p.omega0;
  return p.b1 + 8.0 / (3.0 * kPi) * w * amplitude * p.b2 +
         0.75 * w * w * amplitude * amplitude * p.b3;
}

std::vector<double> simulateRollDecay(const RollDecayParameters& p, double roll0, double rollRate0,
                                      const std::vector<double>& time) {
  std::vector<double> out(time.size(), kNaN);
  if (time.empty())
    return out;
  // Longest step: a fraction of the natural period, and of the linear damping time.
  double hMax = kInf;
  if (p.omega0 > 0.0)
    hMax = 2.0 * kPi / p.omega0 / kStepsPerPeriod;
  if (p.b1 != 0.0)
    hMax = std::min(hMax, 0.05 / std::abs(p.b1));
  // Parameters whose natural period or damping time is shorter than the record's sampling
  // interval cannot be told from it, and take unbounded time to integrate (damaged records
  // drove fits there: 25 s and more under the fuzzer). Such a simulation is not attempted: the
  // samples stay NaN, which a fit takes as a failed step. The bound: 200 steps per sample
  // interval on the average (a period of one interval), and never fewer than 10^4 in all.
  const double maxSubsteps = std::max(1e4, 200.0 * static_cast<double>(time.size() - 1));
  double substeps = 0.0;
  for (std::size_t i = 1; i < time.size(); ++i)
    substeps += std::max(1.0, std::ceil((time[i] - time[i - 1]) / hMax));
  out[0] = roll0;
  if (!(substeps <= maxSubsteps))
    return out;
  double x = roll0;
  double v = rollRate0;
  const double limit = 1e6 * (std::abs(roll0) + std::abs(rollRate0) / std::max(p.omega0, 1e-9));
  // Classical RK4 over each sample interval, in equal substeps.
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double dt = time[i] - time[i - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(dt / hMax)));
    const double h = dt / steps;
    for (int s = 0; s < steps; ++s) {
      const double k1x = v;
      const double k1v = rollAcceleration(p, x, v);
      const double k2x = v + 0.5 * h * k1v;
      const double k2v = rollAcceleration(p, x + 0.5 * h * k1x, k2x);
      const double k3x = v + 0.5 * h * k2v;
      const double k3v = rollAcceleration(p, x + 0.5 * h * k2x, k3x);
      const double k4x = v + h * k3v;
      const double k4v = rollAcceleration(p, x + h * k3x, k4x);
      x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
      v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    }
    if (!std::isfinite(x) || !std::isfinite(v) || std::abs(x) > limit)
      return out;
    out[i] = x;
  }
  return out;
}

RollDecayFit fitRollDecay(const RollRecord& record, const RollDecayFitOptions& options) {
  if (!(options.referenceAmplitude >= 0.0) || !std::isfinite(options.referenceAmplitude)) {
    throw InputError("the reference amplitude must be non-negative", record.source, 0,
                     "--amplitude");
  }
  RollDecayFit fit;
  fit.model = options.model;
  fit.analysis = analyseRollDecay(record);
  const RollDecayAnalysis& an = fit.analysis;
  double maxPeak = 0.0;
  for (const RollPeak& p : an.peaks)
    maxPeak = std::max(maxPeak, std::abs(p.roll));

  // Start: w0 and b1 from the log decrement (or b1, b2 from the extinction fit), the initial
  // condition from a parabola through the first tenth of a half period.
  const double w0 = an.omega0;
  double b1 = 2.0 * an.zeta * w0;
  double b2 = 0.0;
  if (options.model != DampingModel::kLinear && an.extinctionFit.b1 > 0.0 &&
      an.extinctionFit.b2 >= 0.0) {
    b1 = an.extinctionFit.b1;
    b2 = an.extinctionFit.b2;
  }
  std::vector<double> xs;
  std::vector<double> ys;
  const double window = 0.05 * an.dampedPeriod;
  for (std::size_t i = 0; i < record.time.size(); ++i) {
    if (i >= 3 && record.time[i] - record.time.front() > window)
      break;
    xs.push_back((record.time[i] - record.time.front()) / window);
    ys.push_back(record.roll[i]);
  }
  const Eigen::Vector3d c0 = fitParabola(xs, ys);
  const double roll0 = c0[0];
  const double rate0 = c0[1] / window;

  // Unknowns scaled to order one.
  FitLayout layout;
  layout.count = options.model == DampingModel::kLinear
                     ? 4
                     : (options.model == DampingModel::kQuadratic ? 5 : 6);
  const double dampScale = 2.0 * w0 * std::max(an.zeta, 0.01);
  layout.scale.resize(layout.count);
  layout.scale[0] = maxPeak;
  layout.scale[1] = w0 * maxPeak;
  layout.scale[2] = w0;
  layout.scale[3] = dampScale;
  if (layout.count > 4)
    layout.scale[4] = dampScale / (w0 * maxPeak);
  if (layout.count > 5)
    layout.scale[5] = dampScale / (w0 * w0 * maxPeak * maxPeak);
  Eigen::VectorXd theta(layout.count);
  theta[0] = roll0 / layout.scale[0];
  theta[1] = rate0 / layout.scale[1];
  theta[2] = 1.0;
  theta[3] = b1 / layout.scale[3];
  if (layout.count > 4)
    theta[4] = b2 / layout.scale[4];
  if (layout.count > 5)
    theta[5] = 0.0;

  Eigen::VectorXd res;
  if (!residuals(record, theta, layout, res)) {
    // The model started from the record's own peaks does not follow the record (found by
    // fuzz_roll_record: a damaged decay whose log decrements give a growing solution): the
    // record is not a free decay this model can fit, which is bad input, not a failed run.
    throw InputError(
        "cannot fit a free decay to this record: the estimate from its peaks "
        "diverges (is it a free roll decay from one release?)",
        record.source, 0, "roll");
  }
  double cost = res.squaredNorm();
  double lambda = 1e-3;
  const Eigen::Index m = res.size();
  Eigen::MatrixXd jac(m, layout.count);
  Eigen::VectorXd rPlus;
  Eigen::VectorXd rMinus;
  Eigen::VectorXd trialRes;

  // Levenberg-Marquardt iterations with a central-difference Jacobian.
  for (fit.iterations = 0; fit.iterations < options.maxIterations; ++fit.iterations) {
    constexpr double kDelta = 1e-6;
    bool jacobianOk = true;
    for (int j = 0; j < layout.count && jacobianOk; ++j) {
      Eigen::VectorXd tp = theta;
      Eigen::VectorXd tm = theta;
      tp[j] += kDelta;
      tm[j] -= kDelta;
      jacobianOk = residuals(record, tp, layout, rPlus) && residuals(record, tm, layout, rMinus);
      if (jacobianOk)
        jac.col(j) = (rPlus - rMinus) / (2.0 * kDelta);
    }
    if (!jacobianOk)
      break;
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd grad = jac.transpose() * res;
    const double diagFloor = 1e-12 * std::max(jtj.diagonal().maxCoeff(), 1e-300);

    // Damped steps until one lowers the cost (or the damping grows hopeless).
    bool improved = false;
    double stepNorm = 0.0;
    double newCost = cost;
    while (lambda < 1e12) {
      Eigen::MatrixXd lhs = jtj;
      for (int j = 0; j < layout.count; ++j) {
        lhs(j, j) += lambda * std::max(jtj(j, j), diagFloor);
      }
      const Eigen::VectorXd step = lhs.ldlt().solve(-grad);
      const Eigen::VectorXd trial = theta + step;
      if (step.allFinite() && residuals(record, trial, layout, trialRes) &&
          trialRes.squaredNorm() < cost) {
        newCost = trialRes.squaredNorm();
        stepNorm = step.norm();
        theta = trial;
        res = trialRes;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) {
      fit.converged = true;
      break;
    }
    const double drop = (cost - newCost) / std::max(cost, 1e-300);
    cost = newCost;
    if (drop < 1e-12 || stepNorm < 1e-10 * (1.0 + theta.norm())) {
      fit.converged = true;
      ++fit.iterations;
      break;
    }
  }

  // Results, with the equivalent linear damping at the reference amplitude, eq. (4).
  fit.parameters = toParameters(theta, layout);
  fit.roll0 = theta[0] * layout.scale[0];
  fit.rollRate0 = theta[1] * layout.scale[1];
  fit.zeta = fit.parameters.b1 / (2.0 * fit.parameters.omega0);
  fit.rmsResidual = std::sqrt(cost / static_cast<double>(m));
  fit.referenceAmplitude = options.referenceAmplitude > 0.0 ? options.referenceAmplitude : maxPeak;
  fit.equivalentDamping = equivalentLinearDamping(fit.parameters, fit.referenceAmplitude);
  fit.equivalentZeta = fit.equivalentDamping / (2.0 * fit.parameters.omega0);
  return fit;
}

}  // namespace seaway::analysis
