#include "seaway/analysis/run_statistics.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"

namespace seaway::analysis {
namespace {

int columnOf(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

}  // namespace

RunStatistics runStatistics(const std::vector<std::string>& columns,
                            const std::vector<std::vector<double>>& rows, double from) {
  if (!std::isfinite(from))
    throw InputError("the statistics' start time is not finite", {}, 0, "stats_from");
  const int t = columnOf(columns, "time_s");
  const int roll = columnOf(columns, "roll_deg");
  if (t < 0 || roll < 0)
    throw InputError("the run has no time_s or roll_deg column");
  RunStatistics s;
  s.from = from;
  std::size_t first = 0;
  while (first < rows.size() && rows[first][static_cast<std::size_t>(t)] + 1e-9 < from)
    ++first;
  const std::size_t n = rows.size() - first;
  s.samples = static_cast<long>(n);
  if (n == 0)
    return s;
  auto at = [&](std::size_t i, int c) { return rows[i][static_cast<std::size_t>(c)]; };
  double sum = 0.0, sumSq = 0.0;
  for (std::size_t i = first; i < rows.size(); ++i) {
    const double r = at(i, roll);
    s.maxRoll = std::max(s.maxRoll, std::abs(r));
    sum += r;
    sumSq += r * r;
  }
  const double count = static_cast<double>(n);
  s.rmsRoll = std::sqrt(sumSq / count);
  const double mean = sum / count;
  s.significantRoll = 2.0 * std::sqrt(std::max(0.0, sumSq / count - mean * mean));
  // Largest |angle| and |rate| of an angle column over the window.
  auto angleAndRate = [&](const std::string& name, std::optional<double>& maxAngle,
                          std::optional<double>* maxRate) {
    const int c = columnOf(columns, name);
    if (c < 0)
      return;
    double a = 0.0, rate = 0.0;
    for (std::size_t i = first; i < rows.size(); ++i) {
      a = std::max(a, std::abs(at(i, c)));
      if (maxRate && i > first && i + 1 < rows.size()) {
        const double dt = at(i + 1, t) - at(i - 1, t);
        if (dt > 0.0)
          rate = std::max(rate, std::abs(at(i + 1, c) - at(i - 1, c)) / dt);
      }
    }
    maxAngle = a;
    if (maxRate)
      *maxRate = rate;
  };
  angleAndRate("fin_deg", s.maxFin, &s.maxFinRate);
  angleAndRate("rudder_deg", s.maxRudder, &s.maxRudderRate);
  angleAndRate("tank_tau_deg", s.maxTankAngle, nullptr);
  const int force = columnOf(columns, "mass_force_n");
  const int velocity = columnOf(columns, "mass_velocity_m_s");
  if (force >= 0 && velocity >= 0) {
    double p = 0.0;
    for (std::size_t i = first; i < rows.size(); ++i)
      p += std::abs(at(i, force) * at(i, velocity));
    s.meanMassPower = p / count;
  }
  return s;
}

std::optional<double> reductionPercent(double value, double baseline) {
  if (!(baseline > 0.0) || !std::isfinite(value))
    return std::nullopt;
  return 100.0 * (1.0 - value / baseline);
}

}  // namespace seaway::analysis
