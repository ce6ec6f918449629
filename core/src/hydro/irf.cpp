#include "seaway/hydro/irf.h"

#include <algorithm>
#include <cmath>

#include "seaway/check.h"
#include "seaway/error.h"

namespace seaway::hydro {
namespace {

struct Node {
  double omega;
  Mat6 b;
};

// A_inf of the response: Ogilvie's from A(omega) and the kernel, or the direct one.
void addedMassLimits(const CoefficientDatabase& db, const ImpulseResponseOptions& options,
                     ImpulseResponse& irf);

// Decay power of the tail per mode: the log-slope of the diagonal term B_jj at the last two
// frequencies where it is steeper than the floor (the tail then joins B_jj with a continuous
// slope), else the floor, for the whole column j; or the powers given. One power per column
// keeps the transform additive over the hull's panels: the pressure of mode j on every panel
// decays alike, so the panels' kernels sum to the body's (hydro/panel_pressure.h); an
// off-diagonal term's own log-slope is ill-defined where it crosses zero anyway.
Mat6 tailPowersOf(const std::vector<double>& omegas, const std::vector<Mat6>& damping,
                  const ImpulseResponseOptions& o) {
  if (o.tailPowers)
    return *o.tailPowers;
  Mat6 power = Mat6::Constant(o.tailPower);
  const std::size_t n = omegas.size();
  const Mat6& bN = damping[n - 1];
  const Mat6& bPrev = damping[n - 2];
  const double lw = std::log(omegas[n - 1] / omegas[n - 2]);
  for (int j = 0; j < 6; ++j) {
    if (bN(j, j) * bPrev(j, j) > 0.0) {
      const double slope = -std::log(bN(j, j) / bPrev(j, j)) / lw;
      power.col(j).setConstant(std::clamp(slope, o.tailPower, 12.0));
    }
  }
  return power;
}

// B nodes: B(0) = 0, the solved values, then the power-law tail.
std::vector<Node> dampingNodes(const std::vector<double>& omegas, const std::vector<Mat6>& damping,
                               const ImpulseResponseOptions& o) {
  std::vector<Node> nodes;
  if (omegas.front() > 0.0)
    nodes.push_back({0.0, Mat6::Zero()});
  for (std::size_t i = 0; i < omegas.size(); ++i)
    nodes.push_back({omegas[i], damping[i]});
  const double wN = omegas.back();
  const Mat6 bN = damping.back();
  if (o.tailFactor > 1.0) {
    const Mat6 power = tailPowersOf(omegas, damping, o);
    const int steps = 48;
    for (int k = 1; k <= steps; ++k) {
      const double w = wN * std::pow(o.tailFactor, double(k) / steps);
      Mat6 b;
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          b(i, j) = bN(i, j) * std::pow(wN / w, power(i, j));
      nodes.push_back({w, b});
    }
  }
  return nodes;
}

// int_a^b f(x) cos(x t) dx and int_a^b f(x) sin(x t) dx for f linear from fa to fb.
template <class T>
T linearCos(double a, double b, const T& fa, const T& fb, double t) {
  if (t == 0.0)
    return 0.5 * (b - a) * (fa + fb);
  const T s = (fb - fa) / (b - a);
  return (fb * std::sin(b * t) - fa * std::sin(a * t)) / t +
         s * ((std::cos(b * t) - std::cos(a * t)) / (t * t));
}
template <class T>
T linearSin(double a, double b, const T& fa, const T& fb, double t) {
  const T s = (fb - fa) / (b - a);
  return -(fb * std::cos(b * t) - fa * std::cos(a * t)) / t +
         s * ((std::sin(b * t) - std::sin(a * t)) / (t * t));
}

void checkDatabase(const std::vector<double>& omegas, const std::vector<Mat6>& damping) {
  if (omegas.size() < 3 || damping.size() != omegas.size())
    throw InputError("an impulse response needs damping at three or more frequencies");
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    if (!(omegas[i] > 0.0) || (i > 0 && !(omegas[i] > omegas[i - 1])))
      throw InputError("impulse response: the frequencies must be positive and ascending");
  }
}

// sum over the kernel's linear pieces of piece(a, b, K_a, K_b, omega): the exact cosine or
// sine transform of the piecewise-linear K.
template <class Piece>
Mat6 kernelTransform(const ImpulseResponse& irf, double omega, Piece piece) {
  Mat6 s = Mat6::Zero();
  for (std::size_t j = 0; j + 1 < irf.kernel.size(); ++j) {
    s += piece(double(j) * irf.dt, double(j + 1) * irf.dt, irf.kernel[j], irf.kernel[j + 1], omega);
  }
  return s;
}

Mat6 sineTransform(const ImpulseResponse& irf, double omega) {
  return kernelTransform(irf, omega, linearSin<Mat6>);
}

}  // namespace

Mat6 ImpulseResponse::at(double t) const {
  if (kernel.empty() || t < 0.0)
    return Mat6::Zero();
  const double x = t / dt;
  const auto j = static_cast<std::size_t>(x);
  if (j + 1 >= kernel.size())
    return j + 1 == kernel.size() && x == double(j) ? kernel.back() : Mat6::Zero();
  const double s = x - double(j);
  return (1.0 - s) * kernel[j] + s * kernel[j + 1];
}

std::vector<Mat6> retardationFunction(const std::vector<double>& omegas,
                                      const std::vector<Mat6>& damping,
                                      const std::vector<double>& times,
                                      const ImpulseResponseOptions& options) {
  checkDatabase(omegas, damping);
  const std::vector<Node> nodes = dampingNodes(omegas, damping, options);
  std::vector<Mat6> k(times.size(), Mat6::Zero());
  for (std::size_t i = 0; i < times.size(); ++i) {
    Mat6 sum = Mat6::Zero();
    for (std::size_t n = 0; n + 1 < nodes.size(); ++n)
      sum += linearCos(nodes[n].omega, nodes[n + 1].omega, nodes[n].b, nodes[n + 1].b, times[i]);
    k[i] = (2.0 / kPi) * sum;
  }
  return k;
}

ImpulseResponse impulseResponse(const CoefficientDatabase& db,
                                const ImpulseResponseOptions& options) {
  checkDatabase(db.omegas, db.damping);
  if (db.addedMass.size() != db.omegas.size())
    throw InputError("impulse response: added mass and damping differ in length");
  ImpulseResponse irf;
  irf.omegaMin = db.omegas.front();
  irf.omegaMax = db.omegas.back();
  double dwMax = 0.0;
  for (std::size_t i = 1; i < db.omegas.size(); ++i)
    dwMax = std::max(dwMax, db.omegas[i] - db.omegas[i - 1]);
  const double resolvable = 2.0 * kPi / dwMax;
  const double omegaTail = db.omegas.back() * std::max(options.tailFactor, 1.0);

  double duration = options.duration > 0.0 ? options.duration : resolvable;
  double dt = options.dt > 0.0 ? options.dt : std::min(kPi / (4.0 * omegaTail), duration / 2000.0);
  auto sample = [&](double tEnd) {
    const auto n = static_cast<std::size_t>(std::ceil(tEnd / dt)) + 1;
    std::vector<double> times(n);
    for (std::size_t j = 0; j < n; ++j)
      times[j] = double(j) * dt;
    return retardationFunction(db.omegas, db.damping, times, options);
  };
  std::vector<Mat6> k = sample(duration);
  if (options.duration <= 0.0) {
    // Truncate where every diagonal term has decayed below the tolerance of its peak.
    std::size_t last = 1;
    for (int d = 0; d < 6; ++d) {
      double peak = 0.0;
      for (const Mat6& m : k)
        peak = std::max(peak, std::abs(m(d, d)));
      if (peak <= 0.0)
        continue;
      for (std::size_t j = k.size(); j-- > 0;) {
        if (std::abs(k[j](d, d)) > options.tolerance * peak) {
          last = std::max(last, j);
          break;
        }
      }
    }
    const std::size_t keep = std::min(k.size(), last + 1 + last / 10 + 2);
    k.resize(keep);
  }
  irf.dt = dt;
  irf.kernel = std::move(k);
  irf.tailPowers = tailPowersOf(db.omegas, db.damping, options);
  addedMassLimits(db, options, irf);
  return irf;
}

ImpulseResponse impulseResponseOfPart(const CoefficientDatabase& part, const ImpulseResponse& whole,
                                      const ImpulseResponseOptions& options) {
  checkDatabase(part.omegas, part.damping);
  if (part.addedMass.size() != part.omegas.size())
    throw InputError("impulse response: added mass and damping differ in length");
  ImpulseResponseOptions o = options;
  o.tailPowers = whole.tailPowers;
  ImpulseResponse irf;
  irf.omegaMin = part.omegas.front();
  irf.omegaMax = part.omegas.back();
  irf.dt = whole.dt;
  std::vector<double> times(whole.kernel.size());
  for (std::size_t j = 0; j < times.size(); ++j)
    times[j] = double(j) * whole.dt;
  irf.kernel = retardationFunction(part.omegas, part.damping, times, o);
  irf.tailPowers = whole.tailPowers;
  addedMassLimits(part, o, irf);
  return irf;
}

namespace {

void addedMassLimits(const CoefficientDatabase& db, const ImpulseResponseOptions& options,
                     ImpulseResponse& irf) {
  // Ogilvie: A_inf = A(omega) + (1/omega) int_0^Tc K(t) sin(omega t) dt, averaged.
  std::vector<Mat6> est(db.omegas.size());
  Mat6 sum = Mat6::Zero();
  for (std::size_t i = 0; i < db.omegas.size(); ++i) {
    est[i] = db.addedMass[i] + sineTransform(irf, db.omegas[i]) / db.omegas[i];
    sum += est[i];
  }
  irf.addedMassInfiniteOgilvie = sum / double(db.omegas.size());
  irf.addedMassInfiniteSpread = Mat6::Zero();
  for (const Mat6& e : est)
    irf.addedMassInfiniteSpread =
        irf.addedMassInfiniteSpread.cwiseMax((e - irf.addedMassInfiniteOgilvie).cwiseAbs());
  irf.addedMassInfiniteDirect = db.addedMassInfinite;
  irf.addedMassInfinite = options.preferDirectInfinite && db.addedMassInfinite
                              ? *db.addedMassInfinite
                              : irf.addedMassInfiniteOgilvie;
}

}  // namespace

std::vector<Mat6> kernelTailIntegrals(const ImpulseResponse& irf,
                                      const std::vector<double>& times) {
  const std::size_t n = irf.kernel.size();
  std::vector<Mat6> out(times.size(), Mat6::Zero());
  if (n < 2)
    return out;
  // tail[j] = int_{j dt}^{Tc} K, by the trapezoidal rule, exact for the piecewise-linear K.
  std::vector<Mat6> tail(n, Mat6::Zero());
  for (std::size_t j = n - 1; j-- > 0;)
    tail[j] = tail[j + 1] + 0.5 * irf.dt * (irf.kernel[j] + irf.kernel[j + 1]);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = std::max(times[i], 0.0);
    const auto j = static_cast<std::size_t>(t / irf.dt);
    if (j + 1 >= n)
      continue;
    // From t to the end of its piece, then the knots' tail.
    out[i] = tail[j + 1] + 0.5 * (double(j + 1) * irf.dt - t) * (irf.at(t) + irf.kernel[j + 1]);
  }
  return out;
}

Eigen::MatrixXd retardationWeights(const std::vector<double>& omegas,
                                   const std::vector<double>& times, double power,
                                   const ImpulseResponseOptions& options) {
  std::vector<Mat6> unit(omegas.size(), Mat6::Zero());
  checkDatabase(omegas, unit);
  // The nodes as weights of the values: B(0) = 0, each solved value, then the tail's.
  const std::size_t n = omegas.size();
  std::vector<double> nodeOmega;
  std::vector<std::pair<std::size_t, double>> nodeValue;  // (index, factor); factor 0: zero
  if (omegas.front() > 0.0) {
    nodeOmega.push_back(0.0);
    nodeValue.emplace_back(0, 0.0);
  }
  for (std::size_t i = 0; i < n; ++i) {
    nodeOmega.push_back(omegas[i]);
    nodeValue.emplace_back(i, 1.0);
  }
  if (options.tailFactor > 1.0) {
    const int steps = 48;
    for (int k = 1; k <= steps; ++k) {
      const double w = omegas.back() * std::pow(options.tailFactor, double(k) / steps);
      nodeOmega.push_back(w);
      nodeValue.emplace_back(n - 1, std::pow(omegas.back() / w, power));
    }
  }
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(Eigen::Index(times.size()), Eigen::Index(n));
  for (std::size_t m = 0; m < times.size(); ++m) {
    const double t = times[m];
    for (std::size_t q = 0; q + 1 < nodeOmega.size(); ++q) {
      const double a = nodeOmega[q], b = nodeOmega[q + 1];
      double wa = 0.5 * (b - a), wb = wa;
      if (t != 0.0) {
        const double c = (std::cos(b * t) - std::cos(a * t)) / ((b - a) * t * t);
        wa = -std::sin(a * t) / t - c;
        wb = std::sin(b * t) / t + c;
      }
      W(Eigen::Index(m), Eigen::Index(nodeValue[q].first)) += wa * nodeValue[q].second;
      W(Eigen::Index(m), Eigen::Index(nodeValue[q + 1].first)) += wb * nodeValue[q + 1].second;
    }
  }
  return (2.0 / kPi) * W;
}

Eigen::VectorXd kernelSineWeights(std::size_t samples, double dt, double omega) {
  Eigen::VectorXd s = Eigen::VectorXd::Zero(Eigen::Index(samples));
  for (std::size_t j = 0; j + 1 < samples; ++j) {
    const double a = double(j) * dt, b = double(j + 1) * dt;
    const double d = (std::sin(b * omega) - std::sin(a * omega)) / ((b - a) * omega * omega);
    s[Eigen::Index(j)] += std::cos(a * omega) / omega - d;
    s[Eigen::Index(j + 1)] += -std::cos(b * omega) / omega + d;
  }
  return s;
}

Mat6 dampingFromKernel(const ImpulseResponse& irf, double omega) {
  return kernelTransform(irf, omega, linearCos<Mat6>);
}

Mat6 addedMassFromKernel(const ImpulseResponse& irf, double omega) {
  SEAWAY_CHECK(omega > 0.0, "added mass from the kernel needs omega > 0");
  return irf.addedMassInfinite - sineTransform(irf, omega) / omega;
}

}  // namespace seaway::hydro
