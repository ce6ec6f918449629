#include "seaway/waves/measured_sea.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <string>

#include "../common/text_fields.h"
#include "seaway/error.h"
#include "seaway/units.h"
#include "seaway/waves/dispersion.h"
#include "seaway/waves/fft.h"

namespace seaway::waves {

namespace {

// Parses a whole field as a finite number.
bool parseNumber(const std::string& field, double& value) {
  if (field.empty()) {
    return false;
  }
  const auto number = leadingNumber(field);
  if (!number || !number->second.empty())
    return false;
  value = number->first;
  return std::isfinite(value);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Uniform step of a record; throws InputError if the sampling is not uniform.
double uniformStep(const ElevationRecord& r) {
  const std::size_t n = r.time.size();
  if (n < 2 || r.elevation.size() != n) {
    throw InputError("a measured wave record needs at least two samples of time and elevation");
  }
  const double dt = (r.time.back() - r.time.front()) / static_cast<double>(n - 1);
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError("a measured wave record needs increasing time");
  }
  for (std::size_t i = 1; i < n; ++i) {
    const double step = r.time[i] - r.time[i - 1];
    if (std::abs(step - dt) > 1e-4 * dt) {
      throw InputError("a measured wave record must be uniformly sampled: step " +
                       std::to_string(step) + " s at t = " + std::to_string(r.time[i]) +
                       " s differs from the mean step " + std::to_string(dt) + " s");
    }
  }
  return dt;
}

}  // namespace

ElevationRecord readElevationCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open the wave record", path);
  }
  ElevationRecord r;
  std::string line;
  int lineNo = 0;
  bool seenFirst = false;
  std::size_t timeCol = 0;
  std::size_t etaCol = 1;
  // One line at a time: comments and blank lines skipped, an optional header, then data.
  while (std::getline(in, line)) {
    ++lineNo;
    const std::string t = text::trim(line);
    if (t.empty() || t[0] == '#') {
      continue;
    }
    const std::vector<std::string> fields = text::splitFields(t);
    if (!seenFirst) {
      seenFirst = true;
      double dummy = 0.0;
      if (!parseNumber(fields[0], dummy)) {
        bool foundT = false;
        bool foundE = false;
        for (std::size_t i = 0; i < fields.size(); ++i) {
          const std::string name = lower(fields[i]);
          if (name == "time_s") {
            timeCol = i;
            foundT = true;
          } else if (name == "elevation_m") {
            etaCol = i;
            foundE = true;
          }
        }
        if (!foundT || !foundE) {
          throw InputError("the header must name the columns time_s and elevation_m", path, lineNo);
        }
        continue;
      }
    }
    double time = 0.0;
    double eta = 0.0;
    if (std::max(timeCol, etaCol) >= fields.size()) {
      throw InputError("expected " + std::to_string(std::max(timeCol, etaCol) + 1) +
                           " fields, found " + std::to_string(fields.size()),
                       path, lineNo);
    }
    if (!parseNumber(fields[timeCol], time)) {
      throw InputError("malformed time '" + fields[timeCol] + "'", path, lineNo);
    }
    if (!parseNumber(fields[etaCol], eta)) {
      throw InputError("malformed elevation '" + fields[etaCol] + "'", path, lineNo);
    }
    if (!r.time.empty() && !(time > r.time.back())) {
      throw InputError("time must increase (" + fields[timeCol] + " s follows " +
                           std::to_string(r.time.back()) + " s)",
                       path, lineNo);
    }
    r.time.push_back(time);
    r.elevation.push_back(eta);
  }
  if (r.time.size() < 2) {
    throw InputError("a wave record needs at least two samples", path, lineNo);
  }
  return r;
}

double recordPeriod(const ElevationRecord& record) {
  return uniformStep(record) * static_cast<double>(record.time.size());
}

std::vector<WaveComponent> measuredComponents(const ElevationRecord& record,
                                              const MeasuredSeaParams& params, double depth,
                                              double g) {
  const double dt = uniformStep(record);
  if (!(params.taperFraction >= 0.0 && params.taperFraction <= 1.0)) {
    throw InputError("the taper fraction must lie in [0, 1]");
  }
  if (!(params.minRelativeAmplitude >= 0.0 && params.minRelativeAmplitude < 1.0)) {
    throw InputError("the relative amplitude threshold must lie in [0, 1)");
  }
  if (!std::isfinite(params.direction) || !std::isfinite(params.x0) || !std::isfinite(params.y0)) {
    throw InputError("the measured wave direction and reference point must be finite");
  }
  const std::size_t n = record.time.size();
  std::vector<double> eta = record.elevation;
  const double t0 = record.time.front();

  // Detrend: remove the mean, or the least-squares line a + b (t - t0).
  if (params.detrend != Detrend::kNone) {
    double st = 0.0;
    double se = 0.0;
    double stt = 0.0;
    double ste = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = record.time[i] - t0;
      st += t;
      se += eta[i];
      stt += t * t;
      ste += t * eta[i];
    }
    const double nn = static_cast<double>(n);
    double slope = 0.0;
    if (params.detrend == Detrend::kLinear) {
      slope = (nn * ste - st * se) / (nn * stt - st * st);
    }
    const double intercept = (se - slope * st) / nn;
    for (std::size_t i = 0; i < n; ++i) {
      eta[i] -= intercept + slope * (record.time[i] - t0);
    }
  }

  // Tukey window: cosine ramps over taperFraction / 2 of the record at each end.
  const double alpha = params.taperFraction;
  if (alpha > 0.0) {
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(i) / static_cast<double>(n - 1);
      const double edge = std::min(x, 1.0 - x);
      if (edge < 0.5 * alpha) {
        eta[i] *= 0.5 * (1.0 - std::cos(2.0 * kPi * edge / alpha));
      }
    }
  }

  // One component per non-negative frequency bin.
  const std::vector<std::complex<double>> spectrum = fftReal(eta);
  const double nn = static_cast<double>(n);
  const double period = nn * dt;
  const double along =
      params.x0 * std::cos(params.direction) + params.y0 * std::sin(params.direction);
  std::vector<WaveComponent> out;
  double largest = 0.0;
  // The mean (bin 0) is kept only when it was not removed.
  const std::size_t first = params.detrend == Detrend::kNone ? 0 : 1;
  for (std::size_t m = first; m <= n / 2; ++m) {
    const bool single = m == 0 || (n % 2 == 0 && m == n / 2);
    WaveComponent c;
    c.amplitude = (single ? 1.0 : 2.0) * std::abs(spectrum[m]) / nn;
    c.omega = 2.0 * kPi * static_cast<double>(m) / period;
    if (c.amplitude == 0.0 || c.omega > params.omegaMax) {
      continue;
    }
    c.direction = params.direction;
    const double k = waveNumber(c.omega, depth, g);
    c.phase = std::remainder(std::arg(spectrum[m]) - c.omega * t0 + k * along, 2.0 * kPi);
    largest = std::max(largest, c.amplitude);
    out.push_back(c);
  }
  if (params.minRelativeAmplitude > 0.0) {
    const double cut = params.minRelativeAmplitude * largest;
    out.erase(std::remove_if(out.begin(), out.end(),
                             [cut](const WaveComponent& c) { return c.amplitude < cut; }),
              out.end());
  }
  return out;
}

WaveField makeMeasuredSea(const ElevationRecord& record, const MeasuredSeaParams& params,
                          const WaveFieldOptions& options) {
  return WaveField(measuredComponents(record, params, options.depth, options.gravity), options);
}

}  // namespace seaway::waves
