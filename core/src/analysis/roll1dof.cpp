#include "seaway/analysis/roll1dof.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "../common/text_fields.h"
#include "seaway/error.h"
#include "seaway/frames.h"

namespace seaway::analysis {
namespace {

// Most samples a simulation keeps (the record is returned whole).
constexpr double kMaxSteps = 2e7;

void require(bool ok, const std::string& what, const std::string& key) {
  if (!ok)
    throw InputError(what, "", 0, key);
}

// GZ0(phi) of the table, odd in phi, linear between its points.
double tableArm(const std::vector<std::pair<double, double>>& t, double phi) {
  const double a = std::abs(phi);
  const auto it =
      std::lower_bound(t.begin(), t.end(), a,
                       [](const std::pair<double, double>& p, double x) { return p.first < x; });
  double gz;
  if (it == t.begin()) {
    gz = it->second * (it->first > 0.0 ? a / it->first : 1.0);
  } else if (it == t.end()) {
    gz = t.back().second;
  } else {
    const auto& [x1, y1] = *it;
    const auto& [x0, y0] = *(it - 1);
    gz = y0 + (y1 - y0) * (a - x0) / (x1 - x0);
  }
  return phi < 0.0 ? -gz : gz;
}

}  // namespace

Roll1DofResult simulateRoll1Dof(const Roll1DofSpec& s) {
  require(std::isfinite(s.naturalPeriod) && s.naturalPeriod > 0.0,
          "the natural roll period must be positive", "period");
  require(std::isfinite(s.gm0) && s.gm0 > 0.0, "GM must be positive", "gm");
  require(std::isfinite(s.gmAmplitude) && s.gmAmplitude >= 0.0,
          "the GM amplitude must be zero or positive", "gm-amplitude");
  require(s.gmAmplitude == 0.0 || (std::isfinite(s.modulationPeriod) && s.modulationPeriod > 0.0),
          "a GM variation needs a positive period", "gm-period");
  require(std::isfinite(s.modulationPhase), "the phase must be finite", "gm-phase");
  require(std::isfinite(s.zeta) && s.zeta >= 0.0, "the damping ratio must be zero or positive",
          "damping");
  require(std::isfinite(s.quadratic) && s.quadratic >= 0.0,
          "the quadratic damping must be zero or positive", "quadratic");
  require(
      std::isfinite(s.roll0) && std::abs(s.roll0) < s.capsizeAngle && std::isfinite(s.rollRate0),
      "the initial roll must be finite and below the capsize angle", "roll0");
  require(std::isfinite(s.duration) && s.duration > 0.0, "the duration must be positive",
          "duration");
  require(std::isfinite(s.dt) && s.dt > 0.0, "the time step must be positive", "dt");
  double finest = s.naturalPeriod;
  if (s.gmAmplitude > 0.0)
    finest = std::min(finest, s.modulationPeriod);
  require(s.dt <= finest / 20.0,
          "the time step must be at most 1/20 of the roll period and of the GM period (" +
              std::to_string(finest / 20.0) + " s)",
          "dt");
  require(s.duration / s.dt <= kMaxSteps,
          "more than " + std::to_string(static_cast<long>(kMaxSteps)) +
              " steps; shorten the duration or lengthen the time step",
          "duration");
  double capsize = s.capsizeAngle;
  if (s.restoring == Roll1DofRestoring::kTable) {
    require(s.gzTable.size() >= 2, "the GZ table needs at least two points", "gz-table");
    capsize = std::min(capsize, s.gzTable.back().first);
  }

  const double w0 = 2.0 * kPi / s.naturalPeriod;
  const double we = s.gmAmplitude > 0.0 ? 2.0 * kPi / s.modulationPeriod : 0.0;
  auto gmAt = [&](double t) {
    return s.gm0 + s.gmAmplitude * std::cos(we * t + s.modulationPhase);
  };
  auto arm = [&](double phi) {  // GZ0(phi) / GM0
    switch (s.restoring) {
      case Roll1DofRestoring::kLinear:
        return phi;
      case Roll1DofRestoring::kSine:
        return std::sin(phi);
      case Roll1DofRestoring::kTable:
        break;
    }
    return tableArm(s.gzTable, phi) / s.gm0;
  };
  auto accel = [&](double t, double phi, double p) {
    return -2.0 * s.zeta * w0 * p - s.quadratic * p * std::abs(p) -
           w0 * w0 * (gmAt(t) / s.gm0) * arm(phi);
  };

  Roll1DofResult r;
  const auto steps = static_cast<long>(std::ceil(s.duration / s.dt - 1e-9));
  r.time.reserve(static_cast<std::size_t>(steps) + 1);
  double phi = s.roll0, p = s.rollRate0;
  auto keep = [&](double t) {
    r.time.push_back(t);
    r.roll.push_back(phi);
    r.rollRate.push_back(p);
    r.gm.push_back(gmAt(t));
    r.maxAbsRoll = std::max(r.maxAbsRoll, std::abs(phi));
  };
  keep(0.0);
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * s.dt;
    const double h = std::min(s.dt, s.duration - t);
    const double k1x = p, k1v = accel(t, phi, p);
    const double k2x = p + 0.5 * h * k1v, k2v = accel(t + 0.5 * h, phi + 0.5 * h * k1x, k2x);
    const double k3x = p + 0.5 * h * k2v, k3v = accel(t + 0.5 * h, phi + 0.5 * h * k2x, k3x);
    const double k4x = p + h * k3v, k4v = accel(t + h, phi + h * k3x, k4x);
    phi += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    p += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    keep(t + h);
    if (!(std::abs(phi) <= capsize)) {
      r.capsized = true;
      r.capsizeTime = t + h;
      break;
    }
  }

  // Growth: ln |peak| against time over the second half (peaks: local maxima of |roll|).
  const double from = 0.5 * r.time.back();
  double n = 0.0, st = 0.0, sy = 0.0, stt = 0.0, sty = 0.0, first = -1.0, last = 0.0;
  for (std::size_t i = 1; i + 1 < r.roll.size(); ++i) {
    const double a = std::abs(r.roll[i]);
    if (r.time[i] < from || !(a > 0.0) || a < std::abs(r.roll[i - 1]) ||
        a <= std::abs(r.roll[i + 1]))
      continue;
    const double y = std::log(a);
    if (first < 0.0)
      first = r.time[i];
    last = r.time[i];
    n += 1.0;
    st += r.time[i];
    sy += y;
    stt += r.time[i] * r.time[i];
    sty += r.time[i] * y;
  }
  r.peaksFitted = static_cast<int>(n);
  r.fitSpan = first >= 0.0 ? last - first : 0.0;
  const double det = n * stt - st * st;
  r.growthRate =
      n >= 3.0 && det > 0.0 ? (n * sty - st * sy) / det : std::numeric_limits<double>::quiet_NaN();
  if (r.capsized)
    r.growthRate = std::numeric_limits<double>::infinity();
  return r;
}

std::vector<std::pair<double, double>> readGzTable(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open the GZ table", path);
  std::vector<std::pair<double, double>> table;
  std::string line;
  int lineNo = 0;
  bool header = true;
  while (std::getline(in, line)) {
    ++lineNo;
    if (lineNo > 100000)
      throw InputError("more than 100000 lines; a GZ curve needs a few dozen", path, lineNo);
    const std::string t = text::trim(line);
    if (t.empty() || t[0] == '#')
      continue;
    const std::vector<std::string> f = text::splitFields(t);
    double heel = 0.0, gz = 0.0;
    const bool numeric =
        f.size() == 2 && text::parseNumber(f[0], heel) && text::parseNumber(f[1], gz);
    if (!numeric && header) {
      header = false;
      continue;
    }
    header = false;
    if (!numeric)
      throw InputError("expected two numbers: heel in degrees, GZ in metres", path, lineNo);
    if (heel < 0.0 || heel > 180.0)
      throw InputError("the heel must be between 0 and 180 degrees", path, lineNo);
    if (std::abs(gz) > 1000.0)
      throw InputError("a GZ of " + f[1] + " m is not a ship's", path, lineNo);
    if (!table.empty() && !(deg2rad(heel) > table.back().first))
      throw InputError("the heel must increase from row to row", path, lineNo);
    table.emplace_back(deg2rad(heel), gz);
  }
  if (table.size() < 2)
    throw InputError("a GZ table needs at least two rows", path, lineNo);
  return table;
}

}  // namespace seaway::analysis
