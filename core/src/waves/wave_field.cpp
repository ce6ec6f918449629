#include "seaway/waves/wave_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "seaway/check.h"
#include "seaway/error.h"
#include "seaway/parallel.h"
#include "wave_kernel.h"

namespace seaway::waves {

namespace {

// Above this kh the finite-depth factors equal e^{kz} to double precision (e^{-72} ~ 5e-32).
constexpr double kDeepKh = 36.0;

// Points times components below which WaveField::evaluate stays on the calling thread.
constexpr Eigen::Index kParallelWork = 8000;

// Throws InputError unless value > 0 (infinity allowed only where allowInfinite).
void requirePositive(double value, const char* what, bool allowInfinite = false) {
  if (!(value > 0.0) || (!allowInfinite && std::isinf(value))) {
    throw InputError(std::string("wave field: ") + what + " must be positive (got " +
                     std::to_string(value) + ")");
  }
}

}  // namespace

WaveField::WaveField(std::vector<WaveComponent> components, WaveFieldOptions options)
    : m_components(std::move(components)), m_options(options) {
  requirePositive(m_options.depth, "depth", true);
  requirePositive(m_options.gravity, "gravity");
  requirePositive(m_options.density, "density");
  const double h = m_options.depth;
  const bool deep = isDeepWater(h);
  const std::size_t n = m_components.size();
  m_amplitude.resize(n);
  m_kx.resize(n);
  m_ky.resize(n);
  m_k.resize(n);
  m_finiteScale.assign(n, 1.0);
  m_twoKh.assign(n, 0.0);
  m_finite.assign(n, 0);
  double kMax = 0.0;
  // Validate each component, solve its dispersion relation and fill the kernel arrays.
  for (std::size_t j = 0; j < n; ++j) {
    WaveComponent& c = m_components[j];
    if (!(c.amplitude >= 0.0) || !std::isfinite(c.amplitude) || !(c.omega >= 0.0) ||
        !std::isfinite(c.omega) || !std::isfinite(c.direction) || !std::isfinite(c.phase)) {
      throw InputError("wave component " + std::to_string(j) +
                       " needs a finite amplitude >= 0, frequency >= 0, direction and phase");
    }
    c.waveNumber = waveNumber(c.omega, h, m_options.gravity);
    m_amplitude[j] = c.amplitude;
    m_k[j] = c.waveNumber;
    m_kx[j] = c.waveNumber * std::cos(c.direction);
    m_ky[j] = c.waveNumber * std::sin(c.direction);
    kMax = std::max(kMax, c.waveNumber);
    if (!deep && c.waveNumber * h <= kDeepKh) {
      const double kh = c.waveNumber * h;
      m_finite[j] = 1;
      m_twoKh[j] = 2.0 * kh;
      m_finiteScale[j] = 1.0 / (1.0 + std::exp(-2.0 * kh));
    }
  }
  // Suffix sums of the amplitudes, and the leading components after which at most a fifth of
  // their sum is left: the partial elevation that proves dry blocks (PressureSkip).
  m_amplitudeTail.assign(n + 1, 0.0);
  for (std::size_t j = n; j-- > 0;) {
    m_amplitudeTail[j] = m_amplitudeTail[j + 1] + m_amplitude[j];
  }
  while (m_boundCount < n && m_amplitudeTail[m_boundCount] > 0.2 * m_amplitudeTail[0]) {
    ++m_boundCount;
  }
  if (2 * m_boundCount > n) {
    m_boundCount = 0;
  }
  // Clamps of z_s: the sea bed below; the surface above with Wheeler stretching, or where
  // e^{k z} would overflow in plain linear theory.
  m_zsMin = deep ? -1e300 : -h;
  if (m_options.stretching == Stretching::kWheeler) {
    m_zsMax = 0.0;
  } else {
    m_zsMax = kMax > 0.0 ? 600.0 / kMax : 1e300;
  }
  m_kMax = kMax;
}

double WaveField::variance() const {
  double v = 0.0;
  for (const WaveComponent& c : m_components) {
    v += 0.5 * c.amplitude * c.amplitude;
  }
  return v;
}

double WaveField::stretched(double z, double eta) const {
  double zs = z;
  if (m_options.stretching == Stretching::kWheeler) {
    if (isDeepWater(m_options.depth)) {
      zs = z - eta;
    } else {
      // z_s = h (z - eta) / (h + eta); a trough below the bed is not physical, so guard the
      // denominator.
      const double h = m_options.depth;
      zs = h * (z - eta) / std::max(h + eta, 1e-9 * h);
    }
  }
  return std::clamp(zs, m_zsMin, m_zsMax);
}

void WaveField::depthFactors(std::size_t j, double zs, double& f, double& g) const {
  const double k = m_k[j];
  const double e1 = std::exp(k * zs);
  if (m_finite[j] == 0) {
    f = e1;
    g = e1;
    return;
  }
  // cosh(k(z+h)) / cosh(kh) and sinh(k(z+h)) / cosh(kh) in overflow-free form.
  const double e2 = std::exp(-k * zs - m_twoKh[j]);
  f = m_finiteScale[j] * (e1 + e2);
  g = m_finiteScale[j] * (e1 - e2);
}

double WaveField::elevation(double t, double x, double y) const {
  double eta = 0.0;
  for (std::size_t j = 0; j < m_components.size(); ++j) {
    const WaveComponent& c = m_components[j];
    eta += c.amplitude * std::cos(c.omega * t - (m_kx[j] * x + m_ky[j] * y) + c.phase);
  }
  return eta;
}

double WaveField::pressure(double t, const Vec3& p_E) const {
  const double zs = stretched(p_E.z(), elevation(t, p_E.x(), p_E.y()));
  double p = 0.0;
  for (std::size_t j = 0; j < m_components.size(); ++j) {
    const WaveComponent& c = m_components[j];
    double f = 0.0;
    double g = 0.0;
    depthFactors(j, zs, f, g);
    p +=
        c.amplitude * f * std::cos(c.omega * t - (m_kx[j] * p_E.x() + m_ky[j] * p_E.y()) + c.phase);
  }
  return m_options.density * m_options.gravity * p;
}

Vec3 WaveField::velocity(double t, const Vec3& p_E) const {
  const double zs = stretched(p_E.z(), elevation(t, p_E.x(), p_E.y()));
  Vec3 v = Vec3::Zero();
  for (std::size_t j = 0; j < m_components.size(); ++j) {
    const WaveComponent& c = m_components[j];
    if (c.omega == 0.0) {
      continue;
    }
    double f = 0.0;
    double g = 0.0;
    depthFactors(j, zs, f, g);
    const double theta = c.omega * t - (m_kx[j] * p_E.x() + m_ky[j] * p_E.y()) + c.phase;
    // a g k / omega (= a omega in deep water).
    const double s = c.amplitude * m_options.gravity * m_k[j] / c.omega;
    const double horizontal = s * f * std::cos(theta);
    v.x() += horizontal * std::cos(c.direction);
    v.y() += horizontal * std::sin(c.direction);
    v.z() -= s * g * std::sin(theta);
  }
  return v;
}

Vec3 WaveField::acceleration(double t, const Vec3& p_E) const {
  const double zs = stretched(p_E.z(), elevation(t, p_E.x(), p_E.y()));
  Vec3 acc = Vec3::Zero();
  for (std::size_t j = 0; j < m_components.size(); ++j) {
    const WaveComponent& c = m_components[j];
    double f = 0.0;
    double g = 0.0;
    depthFactors(j, zs, f, g);
    const double theta = c.omega * t - (m_kx[j] * p_E.x() + m_ky[j] * p_E.y()) + c.phase;
    const double s = c.amplitude * m_options.gravity * m_k[j];
    const double horizontal = -s * f * std::sin(theta);
    acc.x() += horizontal * std::cos(c.direction);
    acc.y() += horizontal * std::sin(c.direction);
    acc.z() -= s * g * std::cos(theta);
  }
  return acc;
}

void WaveField::evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                         Eigen::Ref<Eigen::VectorXd> eta,
                         Eigen::Ref<Eigen::VectorXd> pressureDyn) const {
  thread_local WaveWorkspace workspace;
  evaluate(t, points_E, eta, pressureDyn, workspace);
}

void WaveField::evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                         Eigen::Ref<Eigen::VectorXd> eta, Eigen::Ref<Eigen::VectorXd> pressureDyn,
                         WaveWorkspace& workspace) const {
  evaluate(t, points_E, eta, pressureDyn, workspace, PressureSkip{});
}

void WaveField::evaluate(double t, const Eigen::Ref<const Eigen::Matrix3Xd>& points_E,
                         Eigen::Ref<Eigen::VectorXd> eta, Eigen::Ref<Eigen::VectorXd> pressureDyn,
                         WaveWorkspace& workspace, const PressureSkip& skip) const {
  using detail::kBlock;
  const Eigen::Index n = points_E.cols();
  const bool withPressure = pressureDyn.size() > 0;
  SEAWAY_CHECK(eta.size() == n, "eta must have one entry per point");
  SEAWAY_CHECK(!withPressure || pressureDyn.size() == n,
               "pressureDyn must be empty or have one entry per point");
  const std::size_t nc = m_components.size();
  if (nc == 0) {
    eta.setZero();
    pressureDyn.setZero();
    return;
  }
  const Eigen::Index nBlocks = (n + kBlock - 1) / kBlock;
  // Threads only where the work (points times components) pays for waking them: a parallel
  // region costs a few microseconds, a point and component about 1.5 ns.
  const Eigen::Index work = n * static_cast<Eigen::Index>(nc);
  const int threads =
      static_cast<int>(std::min<Eigen::Index>({stageThreads(), nBlocks, work / kParallelWork + 1}));
  // Size the scratch once (a slice per thread); later calls with the same or fewer components
  // and threads do not allocate.
  if (workspace.m_phase.size() < nc) {
    workspace.m_phase.resize(nc);
  }
  const std::size_t slice = withPressure ? nc * kBlock : 0;
  if (workspace.m_scratch.size() < slice * static_cast<std::size_t>(threads)) {
    workspace.m_scratch.resize(slice * static_cast<std::size_t>(threads));
  }
  // Time part of each phase, omega t + eps, reduced to [-pi, pi] once per call.
  for (std::size_t j = 0; j < nc; ++j) {
    const WaveComponent& c = m_components[j];
    workspace.m_phase[j] = std::remainder(c.omega * t + c.phase, 2.0 * kPi);
  }
  const detail::KernelData data{
      m_amplitude.data(),   m_kx.data(),    m_ky.data(),     m_k.data(), workspace.m_phase.data(),
      m_finiteScale.data(), m_twoKh.data(), m_finite.data(), nc,         m_kMax};
  const double rhoG = m_options.density * m_options.gravity;
  const bool bound = withPressure && skip.skipped != nullptr && skip.boundElevation;
  // Blocks of kBlock points; a partial last block is padded with its last point. Each block
  // is independent of the others, so the result does not depend on how many threads share
  // them; each thread has its own cosine scratch.
  auto blocks = [&](Eigen::Index first, Eigen::Index last, double* scratch) {
    alignas(64) double x[kBlock];
    alignas(64) double y[kBlock];
    alignas(64) double zs[kBlock];
    alignas(64) double e[kBlock];
    alignas(64) double p[kBlock];
    for (Eigen::Index b = first; b < last; ++b) {
      const Eigen::Index start = b * kBlock;
      const Eigen::Index count = std::min<Eigen::Index>(kBlock, n - start);
      for (int i = 0; i < kBlock; ++i) {
        const Eigen::Index col = start + std::min<Eigen::Index>(i, count - 1);
        x[i] = points_E(0, col);
        y[i] = points_E(1, col);
        e[i] = 0.0;
      }
      std::size_t done = 0;
      if (bound) {
        // Above the wave whatever the components left: z - s (eta_K + rest) > 0 at every
        // point, with a margin far above the partial sum's rounding.
        auto provenDry = [&](double rest) {
          const double s = skip.etaScale;
          for (Eigen::Index i = 0; i < count; ++i) {
            if (!(points_E(2, start + i) - s * e[i] > s * rest * (1.0 + 1e-12) + 1e-12)) {
              return false;
            }
          }
          return true;
        };
        bool dry = provenDry(m_amplitudeTail[0]);
        if (!dry && m_boundCount > 0) {
          detail::elevationBlock(data, 0, m_boundCount, x, y, e, scratch);
          done = m_boundCount;
          dry = provenDry(m_amplitudeTail[m_boundCount]);
        }
        if (dry) {
          for (Eigen::Index i = 0; i < count; ++i) {
            skip.skipped[start + i] = 3;
            eta(start + i) = std::numeric_limits<double>::quiet_NaN();
            pressureDyn(start + i) = 0.0;
          }
          continue;
        }
      }
      detail::elevationBlock(data, done, nc, x, y, e, scratch);
      for (Eigen::Index i = 0; i < count; ++i) {
        eta(start + i) = e[i];
      }
      if (!withPressure) {
        continue;
      }
      if (skip.skipped != nullptr) {
        bool dry = true;
        for (Eigen::Index i = 0; i < count && dry; ++i) {
          dry = points_E(2, start + i) - skip.etaScale * e[i] > 0.0;
        }
        for (Eigen::Index i = 0; i < count; ++i) {
          skip.skipped[start + i] = dry ? 1 : 0;
        }
        if (dry) {
          for (Eigen::Index i = 0; i < count; ++i) {
            pressureDyn(start + i) = 0.0;
          }
          continue;
        }
      }
      for (int i = 0; i < kBlock; ++i) {
        const Eigen::Index col = start + std::min<Eigen::Index>(i, count - 1);
        zs[i] = stretched(points_E(2, col), e[i]);
      }
      detail::pressureBlock(data, zs, scratch, p);
      for (Eigen::Index i = 0; i < count; ++i) {
        pressureDyn(start + i) = rhoG * p[i];
      }
    }
  };
#if defined(_OPENMP)
  if (threads > 1) {
#pragma omp parallel num_threads(threads)
    {
      // Blocks dealt round-robin: neighbouring blocks cost alike (a caller's skipped blocks
      // come in runs), so each thread gets its share of each kind.
      const int team = omp_get_num_threads();
      const int me = omp_get_thread_num();
      double* scratch = withPressure
                            ? workspace.m_scratch.data() + slice * static_cast<std::size_t>(me)
                            : nullptr;
      for (Eigen::Index b = me; b < nBlocks; b += team)
        blocks(b, b + 1, scratch);
    }
    return;
  }
#endif
  blocks(0, nBlocks, withPressure ? workspace.m_scratch.data() : nullptr);
}

}  // namespace seaway::waves
