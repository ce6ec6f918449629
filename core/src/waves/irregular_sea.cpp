#include "seaway/waves/irregular_sea.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>

#include "quadrature.h"
#include "seaway/error.h"

namespace seaway::waves {

namespace {

// Uniform draw in [0, 1) from the top 53 bits (the same on every standard library, unlike
// std::uniform_real_distribution).
double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Cumulative energy E(omega) = integral_lo^omega S on [lo, hi], tabulated at cell edges
// (the peak is a cell edge) with one Kronrod rule per cell, and its inverse.
class CumulativeEnergy {
 public:
  CumulativeEnergy(const Spectrum& s, double lo, double hi) : m_s(s) {
    constexpr int kCells = 4096;
    const double wp = s.peakFrequency();
    for (int i = 0; i <= kCells; ++i) {
      m_nodes.push_back(lo + (hi - lo) * i / kCells);
    }
    if (wp > lo && wp < hi) {
      m_nodes.push_back(wp);
      std::sort(m_nodes.begin(), m_nodes.end());
    }
    m_table.assign(m_nodes.size(), 0.0);
    for (std::size_t i = 1; i < m_nodes.size(); ++i) {
      m_table[i] = m_table[i - 1] + partial(i - 1, m_nodes[i]);
    }
  }

  double total() const { return m_table.back(); }

  // The omega with E(omega) = e, by bisection inside the tabulated cell.
  double inverse(double e) const {
    e = std::clamp(e, 0.0, total());
    const auto it = std::upper_bound(m_table.begin(), m_table.end(), e);
    std::size_t cell = static_cast<std::size_t>(std::max<std::ptrdiff_t>(
        0, std::min<std::ptrdiff_t>(it - m_table.begin() - 1,
                                    static_cast<std::ptrdiff_t>(m_nodes.size()) - 2)));
    double a = m_nodes[cell];
    double b = m_nodes[cell + 1];
    for (int i = 0; i < 80 && b - a > 1e-14 * b; ++i) {
      const double c = 0.5 * (a + b);
      if (m_table[cell] + partial(cell, c) < e) {
        a = c;
      } else {
        b = c;
      }
    }
    return 0.5 * (a + b);
  }

 private:
  double partial(std::size_t cell, double omega) const {
    return detail::kronrod15([this](double w) { return m_s.density(w); }, m_nodes[cell], omega);
  }

  const Spectrum& m_s;
  std::vector<double> m_nodes;
  std::vector<double> m_table;
};

}  // namespace

std::vector<WaveComponent> discretiseSpectrum(const Spectrum& spectrum,
                                              const IrregularSeaParams& params) {
  if (params.componentCount < 1) {
    throw InputError("an irregular sea needs at least one component");
  }
  if (params.directionCount < 1) {
    throw InputError("an irregular sea needs at least one direction");
  }
  if (!std::isfinite(params.meanDirection)) {
    throw InputError("the mean wave direction must be finite");
  }
  const auto [lo, hi] = spectrumRange(spectrum, params.tailFraction);
  const int n = params.componentCount;
  const Spreading& spreading = params.spreading;
  const bool longCrested = spreading.longCrested();
  const bool doubleSum =
      !longCrested && params.directionalMethod == DirectionalMethod::kDoubleSummation;
  const int m = doubleSum ? params.directionCount : 1;
  std::mt19937_64 rng(params.seed);

  // Band edges: equal width, or equal energy from the cumulative energy.
  std::vector<double> edges(static_cast<std::size_t>(n) + 1);
  const bool equalEnergy = params.discretisation == FrequencyDiscretisation::kEqualEnergyRandom;
  std::unique_ptr<CumulativeEnergy> cumulative;
  if (equalEnergy) {
    cumulative = std::make_unique<CumulativeEnergy>(spectrum, lo, hi);
  }
  for (int i = 0; i <= n; ++i) {
    edges[static_cast<std::size_t>(i)] =
        equalEnergy ? cumulative->inverse(cumulative->total() * i / n) : lo + (hi - lo) * i / n;
  }
  edges.front() = lo;
  edges.back() = hi;

  // Single summation: one stratum of the spreading distribution per frequency, shuffled.
  std::vector<int> strata(static_cast<std::size_t>(n));
  std::iota(strata.begin(), strata.end(), 0);
  if (!longCrested && !doubleSum) {
    for (int i = n - 1; i > 0; --i) {
      const int j = std::min(i, static_cast<int>(uniform01(rng) * (i + 1)));
      std::swap(strata[static_cast<std::size_t>(i)], strata[static_cast<std::size_t>(j)]);
    }
  }

  // Direction bins of the double summation and their probabilities.
  const double hw = spreading.halfWidth();
  std::vector<double> binLo(static_cast<std::size_t>(m));
  std::vector<double> binP(static_cast<std::size_t>(m));
  for (int b = 0; b < m; ++b) {
    const double t0 = -hw + 2.0 * hw * b / m;
    const double t1 = -hw + 2.0 * hw * (b + 1) / m;
    binLo[static_cast<std::size_t>(b)] = spreading.cumulative(t0);
    binP[static_cast<std::size_t>(b)] = spreading.cumulative(t1) - spreading.cumulative(t0);
  }

  std::vector<WaveComponent> out;
  out.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(m));
  for (int i = 0; i < n; ++i) {
    const double w0 = edges[static_cast<std::size_t>(i)];
    const double w1 = edges[static_cast<std::size_t>(i) + 1];
    const double energy = spectralIntegral(spectrum, 0, w0, w1);
    // Frequency inside the band.
    double omega = 0.5 * (w0 + w1);
    if (params.discretisation == FrequencyDiscretisation::kEqualWidthRandom) {
      omega = w0 + uniform01(rng) * (w1 - w0);
    } else if (equalEnergy) {
      omega = cumulative->inverse(cumulative->total() * (i + uniform01(rng)) / n);
    }
    for (int b = 0; b < m; ++b) {
      WaveComponent c;
      c.omega = omega;
      double probability = 1.0;
      double relative = 0.0;
      if (doubleSum) {
        probability = binP[static_cast<std::size_t>(b)];
        relative =
            spreading.quantile(binLo[static_cast<std::size_t>(b)] + uniform01(rng) * probability);
      } else if (!longCrested) {
        relative = spreading.quantile((strata[static_cast<std::size_t>(i)] + uniform01(rng)) / n);
      }
      c.direction = params.meanDirection + relative;
      c.phase = 2.0 * kPi * uniform01(rng);
      c.amplitude = std::sqrt(2.0 * energy * probability);
      if (doubleSum && probability < params.tailFraction) {
        continue;
      }
      out.push_back(c);
    }
  }
  return out;
}

WaveField makeIrregularSea(const Spectrum& spectrum, const IrregularSeaParams& params,
                           const WaveFieldOptions& options) {
  return WaveField(discretiseSpectrum(spectrum, params), options);
}

double repetitionTime(const std::vector<WaveComponent>& components, double horizon) {
  // Merge components of equal frequency (double summation, or repeated frequencies).
  std::vector<std::pair<double, double>> lines;
  for (const WaveComponent& c : components) {
    if (c.amplitude > 0.0) {
      lines.emplace_back(c.omega, 0.5 * c.amplitude * c.amplitude);
    }
  }
  std::sort(lines.begin(), lines.end());
  std::vector<double> omega;
  std::vector<double> power;
  for (const auto& [w, p] : lines) {
    if (!omega.empty() && std::abs(w - omega.back()) <= 1e-12 * std::max(1.0, w)) {
      power.back() += p;
    } else {
      omega.push_back(w);
      power.push_back(p);
    }
  }
  if (omega.size() < 2) {
    return 0.0;
  }
  const double total = std::accumulate(power.begin(), power.end(), 0.0);
  const double dtau = 2.0 * kPi / (16.0 * (omega.back() - omega.front()));
  const std::size_t n = omega.size();
  std::vector<double> re(n);
  std::vector<double> im(n);
  std::vector<double> rotRe(n);
  std::vector<double> rotIm(n);
  for (std::size_t j = 0; j < n; ++j) {
    rotRe[j] = std::cos(omega[j] * dtau);
    rotIm[j] = std::sin(omega[j] * dtau);
  }
  bool decorrelated = false;
  const long long steps = static_cast<long long>(std::ceil(horizon / dtau));
  for (long long s = 1; s <= steps; ++s) {
    const double tau = static_cast<double>(s) * dtau;
    // Phasors P_j e^{i omega_j tau}: rotated step by step, recomputed every 1024 steps to
    // keep the rounding drift negligible.
    double sumRe = 0.0;
    double sumIm = 0.0;
    if ((s - 1) % 1024 == 0) {
      for (std::size_t j = 0; j < n; ++j) {
        re[j] = power[j] * std::cos(omega[j] * tau);
        im[j] = power[j] * std::sin(omega[j] * tau);
        sumRe += re[j];
        sumIm += im[j];
      }
    } else {
      for (std::size_t j = 0; j < n; ++j) {
        const double r = re[j] * rotRe[j] - im[j] * rotIm[j];
        const double i = re[j] * rotIm[j] + im[j] * rotRe[j];
        re[j] = r;
        im[j] = i;
        sumRe += r;
        sumIm += i;
      }
    }
    const double envelope = std::hypot(sumRe, sumIm) / total;
    if (!decorrelated) {
      decorrelated = envelope < 0.5;
    } else if (envelope >= kRepeatCorrelation) {
      return tau;
    }
  }
  // Not back within the horizon (also when a run shorter than the correlation time ends
  // before the envelope has fallen): no repetition within it.
  return std::numeric_limits<double>::infinity();
}

bool repeatsWithin(const std::vector<WaveComponent>& components, double duration) {
  return repetitionTime(components, duration) <= duration;
}

}  // namespace seaway::waves
