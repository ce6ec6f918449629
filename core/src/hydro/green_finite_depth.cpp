// Free-surface Green function in finite depth (green_finite_depth.h).
#include "seaway/hydro/green_finite_depth.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "green_detail.h"
#include "seaway/error.h"
#include "seaway/hydro/bessel.h"
#include "seaway/waves/dispersion.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
// The series serves R >= kSeriesR h; the tables span R <= kTableR h in kTableSteps steps, the
// sum table s = z + zeta in [-2 h, 0] and the difference table d = z - zeta in [0, h], in s
// steps of h / kTableSsteps, each with one node more beyond every edge (at R = -dR the mirror
// image of R = dR), so that the cubic stencil is centred wherever the tables are read. The image
// terms hold the k0 pole's e^{k0 s} Y0(k0 R), of amplitude up to e^{-k0 h}, which sets the steps:
// k0 dR = k0 ds = 0.11 at k0 h = 9.
constexpr double kSeriesR = 1.5;
constexpr double kTableR = 1.6;
constexpr int kTableSteps = 128;
constexpr int kTableSsteps = 80;
// Evanescent roots kept for the series, and the largest kn R it sums to (K0 ~ e^{-kn R}).
constexpr int kRoots = 64;
constexpr double kSeriesReach = 45.0;

using detail::kGaussW;
using detail::kGaussX;

// The root of x tan x = -y in ((n - 1/2) pi, n pi), by bisection on x sin x + y cos x.
double evanescentRoot(int n, double y) {
  double lo = (n - 0.5) * kPi, hi = n * kPi;
  auto g = [y](double x) { return x * std::sin(x) + y * std::cos(x); };
  const double glo = g(lo);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((g(mid) > 0.0) == (glo > 0.0)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// 1/|x - a| and its gradient with respect to x, added with weight `sign`.
void addRankine(const Vec3& x, const Vec3& a, double sign, PointGreen& g) {
  const Vec3 d = x - a;
  const double r = d.norm();
  g.value += sign / r;
  const Vec3 grad = -sign * d / (r * r * r);
  g.gradient += grad.cast<Complex>();
}

}  // namespace

FiniteDepthGreen::FiniteDepthGreen(double nu, double depth) : m_nu(nu), m_h(depth) {
  if (!(nu > 0.0) || !std::isfinite(nu))
    throw InputError("finite-depth Green function: the wave number nu must be positive", "", 0,
                     "omega");
  if (!(depth > 0.0) || !std::isfinite(depth))
    throw InputError("finite-depth Green function: the depth must be positive and finite", "", 0,
                     "depth");
  const double h = depth;
  m_k0 = waves::waveNumber(std::sqrt(nu), h, 1.0);
  const double e2 = std::exp(-2.0 * m_k0 * h);
  m_e2k0h = e2;
  m_k0MinusNu = m_k0 * 2.0 * e2 / (1.0 + e2);
  m_a0 = (m_k0 + nu) * 2.0 * m_k0 / (1.0 + e2) / (h * m_k0MinusNu * (m_k0 + nu) + nu);
  for (int n = 1; n <= kRoots; ++n) {
    const double kn = evanescentRoot(n, nu * h) / h;
    m_kn.push_back(kn);
    m_cn.push_back((kn * kn + nu * nu) / (h * (kn * kn + nu * nu) - nu));
  }
  // Pole treatment and the k range (the integrand decays at least like e^{-2kh}).
  double kmax = 20.0 / h;
  std::vector<double> breaks = {0.0};
  if (m_k0 * h <= 10.0) {
    m_poles = 2;
    breaks.insert(breaks.end(), {nu, m_k0, 2.0 * nu, 2.0 * m_k0});
    kmax = std::max(kmax, 2.0 * m_k0 + 1.0 / h);
  } else if (nu * h < 40.0) {
    m_poles = 1;
    breaks.insert(breaks.end(), {nu, 2.0 * nu});
    kmax = std::max(kmax, 2.0 * nu + 1.0 / h);
  } else {
    m_poles = 0;  // nu >= 40/h > 2 kmax: no pole in [0, kmax]
  }
  breaks.push_back(kmax);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  const double width = 0.5 / h;
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const double lo = breaks[b], hi = breaks[b + 1];
    const int pieces = std::max(1, int(std::ceil((hi - lo) / width - 1e-9)));
    const double step = (hi - lo) / pieces;
    for (int p = 0; p < pieces; ++p) {
      const double a = lo + p * step;
      for (int q = 0; q < 8; ++q) {
        m_k.push_back(a + 0.5 * step * (1.0 + kGaussX[q]));
        m_w.push_back(0.5 * step * kGaussW[q]);
      }
    }
  }
  // The quadrature's sums over the poles' windows (integrate subtracts the poles node by node,
  // fillTables as these sums times the residues).
  for (std::size_t q = 0; q < m_k.size(); ++q) {
    const double k = m_k[q];
    if (m_poles == 2) {
      if (k < 2.0 * nu)
        m_poleSum1 += m_w[q] / (k - nu);
      if (k < 2.0 * m_k0)
        m_poleSum2 += m_w[q] / (k - m_k0);
    } else if (m_poles == 1 && k < 2.0 * nu) {
      m_poleSum1 += m_w[q] / (k - nu);
      m_poleSum2 += m_w[q] / ((k - nu) * (k - nu));
    }
  }
  fillTables();
}

FiniteDepthGreen::Residues FiniteDepthGreen::residues(double r, double s) const {
  const double nu = m_nu, h = m_h, k0 = m_k0;
  const double sigma = s - 2.0 * h;
  Residues out;
  if (m_poles == 2) {
    const double jn0 = besselJ0(nu * r), jn1 = besselJ1(nu * r);
    const double a = -2.0 * nu * std::exp(nu * s);  // (2 nu)^2 e^{nu sigma} / Dn(nu)
    out.first = {a * jn0, -a * nu * jn1, a * nu * jn0};
    const double jk0 = besselJ0(k0 * r), jk1 = besselJ1(k0 * r);
    const double e2 = m_e2k0h;
    const double dnPrime = 1.0 - e2 + 2.0 * h * (k0 + nu) * e2;
    const double b = (k0 + nu) * (k0 + nu) * std::exp(k0 * s) * (1.0 + e2) / (2.0 * k0 * dnPrime);
    out.second = {b * jk0, -b * k0 * jk1, b * k0 * jk0};
  } else if (m_poles == 1) {
    const double jn0 = besselJ0(nu * r), jn1 = besselJ1(nu * r);
    // The numerators at nu, and dN/dk there: d[(k+nu)^2 e^{k sigma}] = (2 (k+nu) + sigma
    // (k+nu)^2) e^{k sigma}; X' = -R J1, -kR J0, J0 - kR J1.
    const double a = 4.0 * nu * nu * std::exp(nu * sigma);
    out.second = {a * jn0, -a * nu * jn1, a * nu * jn0};
    const double da = (4.0 * nu + sigma * 4.0 * nu * nu) * std::exp(nu * sigma);
    out.first = {da * jn0 - a * r * jn1, -da * nu * jn1 - a * nu * r * jn0,
                 da * nu * jn0 + a * (jn0 - nu * r * jn1)};
  }
  return out;
}

void FiniteDepthGreen::fillTables() {
  const double nu = m_nu, h = m_h;
  const double dr = kTableR * h / kTableSteps, ds = h / kTableSsteps;
  m_sum = {-dr, dr, -2.0 * h - ds, ds, kTableSteps + 3, 2 * kTableSsteps + 3, {}};
  m_difference = {-dr, dr, -ds, ds, kTableSteps + 3, kTableSsteps + 3, {}};
  m_sum.node.resize(std::size_t(m_sum.nr) * m_sum.ns);
  m_difference.node.resize(std::size_t(m_difference.nr) * m_difference.ns);
  // One column of dH in s at a time, s_i = -4 h - ds + i ds, i = 0 .. 4 kTableSsteps + 2: the
  // sum node j (s = -2 h - ds + j ds) reads i = kTableSsteps * 2 + j and its image term
  // -s - 4 h at i = 2 kTableSsteps + 2 - j; the difference node j (d = -ds + j ds) reads
  // d - 2 h at i = 2 kTableSsteps + j and -d - 2 h at i = 2 kTableSsteps + 2 - j.
  const int ns = 4 * kTableSsteps + 3, mid = 2 * kTableSsteps;
  const double s0 = -4.0 * h - ds;
  const std::size_t nk = m_k.size();
  // Per k node: w (k + nu)^2 / ((k - nu) Dn(k)), and e^{k ds} to step e^{k sigma} along s.
  std::vector<double> weight(nk), step(nk);
  for (std::size_t q = 0; q < nk; ++q) {
    const double k = m_k[q];
    const double dn = (k - nu) - (k + nu) * std::exp(-2.0 * k * h);
    weight[q] = m_w[q] * (k + nu) * (k + nu) / ((k - nu) * dn);
    step[q] = std::exp(k * ds);
  }
#pragma omp parallel for schedule(dynamic, 2)
  for (int ir = 0; ir < m_sum.nr; ++ir) {
    // A node at R < 0 holds the mirror image of -R (the value even in R, d/dR odd).
    const double r = std::abs(m_sum.r0 + ir * dr);
    const double mirror = m_sum.r0 + ir * dr < 0.0 ? -1.0 : 1.0;
    // The three numerators' factors X = J0(kR), -k J1(kR), k J0(kR) times the weights, and
    // e^{k sigma} from the lowest s up (it only grows: no underflow on the way).
    std::vector<double> x0(nk), x1(nk), x2(nk), e(nk);
    for (std::size_t q = 0; q < nk; ++q) {
      const double k = m_k[q];
      const double j0 = besselJ0(k * r), j1 = besselJ1(k * r);
      x0[q] = weight[q] * j0;
      x1[q] = -weight[q] * k * j1;
      x2[q] = weight[q] * k * j0;
      e[q] = std::exp(k * (s0 - 2.0 * h));
    }
    // dH along the column, and the image terms' whole H where s <= -h + ds.
    std::vector<Correction> dh(static_cast<std::size_t>(ns)), image(static_cast<std::size_t>(ns));
    for (int is = 0; is < ns; ++is) {
      double v0 = 0.0, v1 = 0.0, v2 = 0.0;
      for (std::size_t q = 0; q < nk; ++q) {
        v0 += e[q] * x0[q];
        v1 += e[q] * x1[q];
        v2 += e[q] * x2[q];
        e[q] *= step[q];
      }
      const double s = s0 + is * ds;
      const Residues res = residues(r, s);
      std::array<double, 3> v = {v0, v1, v2};
      for (int c = 0; c < 3; ++c) {
        if (m_poles == 2)
          v[c] -= res.first[c] * m_poleSum1 + res.second[c] * m_poleSum2;
        else if (m_poles == 1)
          v[c] -= res.second[c] * m_poleSum2 + res.first[c] * m_poleSum1 + 2.0 * res.second[c] / nu;
      }
      dh[std::size_t(is)] = {v[0], v[1], v[2]};
      if (is <= 3 * kTableSsteps + 2) {
        const Correction part = imageParts(r, s);
        image[std::size_t(is)] = {v[0] + part.value, v[1] + part.dr, v[2] + part.ds};
      }
    }
    // Sum table: dH(s) + H(-s - 4 h), d/ds of the second term reversed.
    for (int j = 0; j < m_sum.ns; ++j) {
      const Correction& a = dh[std::size_t(mid + j)];
      const Correction& b = image[std::size_t(mid + 2 - j)];
      m_sum.node[std::size_t(ir) * m_sum.ns + j] = {a.value + b.value, mirror * (a.dr + b.dr),
                                                    a.ds - b.ds};
    }
    // Difference table: H(d - 2 h) + H(-d - 2 h).
    for (int j = 0; j < m_difference.ns; ++j) {
      const Correction& a = image[std::size_t(mid + j)];
      const Correction& b = image[std::size_t(mid + 2 - j)];
      m_difference.node[std::size_t(ir) * m_difference.ns + j] = {
          a.value + b.value, mirror * (a.dr + b.dr), a.ds - b.ds};
    }
  }
}

FiniteDepthGreen::Correction FiniteDepthGreen::imageParts(double r, double s) const {
  const double nu = m_nu;
  const WaveTerm w = waveTerm(nu * r, std::min(nu * s, 0.0));
  const double rho = std::sqrt(r * r + s * s);
  const double rho3 = rho * rho * rho;
  return {nu * w.f.real() + 1.0 / rho, nu * nu * w.fx.real() - r / rho3,
          nu * nu * w.fy.real() - s / rho3};
}

FiniteDepthGreen::Correction FiniteDepthGreen::integrate(double r, double s,
                                                         const std::vector<double>& j0,
                                                         const std::vector<double>& j1) const {
  const double nu = m_nu, h = m_h, k0 = m_k0;
  const double sigma = s - 2.0 * h;
  // The three numerators N(k) = (k + nu)^2 e^{k sigma} X(k), X = J0(kR), -k J1(kR), k J0(kR).
  auto numerators = [&](double k, double jj0, double jj1) {
    const double a = (k + nu) * (k + nu) * std::exp(k * sigma);
    return std::array<double, 3>{a * jj0, -a * k * jj1, a * k * jj0};
  };
  const Residues res = residues(r, s);
  Correction out;
  std::array<double, 3> sum{};
  for (std::size_t q = 0; q < m_k.size(); ++q) {
    const double k = m_k[q];
    const double dn = (k - nu) - (k + nu) * std::exp(-2.0 * k * h);
    const auto n = numerators(k, j0[q], j1[q]);
    for (int c = 0; c < 3; ++c) {
      double v = n[c] / ((k - nu) * dn);
      if (m_poles == 2) {
        if (k < 2.0 * nu)
          v -= res.first[c] / (k - nu);
        if (k < 2.0 * k0)
          v -= res.second[c] / (k - k0);
      } else if (m_poles == 1 && k < 2.0 * nu) {
        v -= res.second[c] / ((k - nu) * (k - nu)) + res.first[c] / (k - nu);
      }
      sum[c] += m_w[q] * v;
    }
  }
  // Finite part of the double pole over its window [0, 2 nu]: int dk / (k - nu)^2 = -2 / nu.
  if (m_poles == 1) {
    for (int c = 0; c < 3; ++c)
      sum[c] -= 2.0 * res.second[c] / nu;
  }
  out.value = sum[0];
  out.dr = sum[1];
  out.ds = sum[2];
  return out;
}

FiniteDepthGreen::Correction FiniteDepthGreen::correctionDirect(double r, double s) const {
  std::vector<double> j0(m_k.size()), j1(m_k.size());
  for (std::size_t q = 0; q < m_k.size(); ++q) {
    j0[q] = besselJ0(m_k[q] * r);
    j1[q] = besselJ1(m_k[q] * r);
  }
  return integrate(r, s, j0, j1);
}

FiniteDepthGreen::Correction FiniteDepthGreen::lookup(const Table& t, double r, double s) {
  const double ur = (r - t.r0) / t.dr;
  const double us = (s - t.s0) / t.ds;
  const int i = std::clamp(int(ur) - 1, 0, t.nr - 4);
  const int j = std::clamp(int(us) - 1, 0, t.ns - 4);
  const auto wi = detail::cubicWeights(ur - i);
  const auto wj = detail::cubicWeights(us - j);
  std::array<double, 3> acc{};
  for (int a = 0; a < 4; ++a) {
    const std::array<double, 3>* row = &t.node[std::size_t(i + a) * t.ns + std::size_t(j)];
    std::array<double, 3> col{};
    for (int b = 0; b < 4; ++b) {
      for (int c = 0; c < 3; ++c)
        col[c] += wj[b] * row[b][c];
    }
    for (int c = 0; c < 3; ++c)
      acc[c] += wi[a] * col[c];
  }
  return {acc[0], acc[1], acc[2]};
}

FiniteDepthGreen::Correction FiniteDepthGreen::sumTermsDirect(double r, double s) const {
  const Correction a = correctionDirect(r, s);
  const Correction b = correctionDirect(r, -s - 4.0 * m_h);
  const Correction p = imageParts(r, -s - 4.0 * m_h);
  return {a.value + b.value + p.value, a.dr + b.dr + p.dr, a.ds - b.ds - p.ds};
}

FiniteDepthGreen::Correction FiniteDepthGreen::differenceTermsDirect(double r, double d) const {
  const double h = m_h;
  const Correction a = correctionDirect(r, d - 2.0 * h), pa = imageParts(r, d - 2.0 * h);
  const Correction b = correctionDirect(r, -d - 2.0 * h), pb = imageParts(r, -d - 2.0 * h);
  return {a.value + pa.value + b.value + pb.value, a.dr + pa.dr + b.dr + pb.dr,
          a.ds + pa.ds - b.ds - pb.ds};
}

FiniteDepthGreen::Correction FiniteDepthGreen::sumTerms(double r, double s) const {
  return lookup(m_sum, r, s);
}

FiniteDepthGreen::Correction FiniteDepthGreen::differenceTerms(double r, double d) const {
  return lookup(m_difference, r, d);
}

PointGreen FiniteDepthGreen::series(const Vec3& x, const Vec3& xi) const {
  const double h = m_h, k0 = m_k0;
  const double z = std::clamp(x.z(), -h, 0.0), zeta = std::clamp(xi.z(), -h, 0.0);
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double r = std::max(std::sqrt(dx * dx + dy * dy), 1e-300);
  // C0 cosh k0(z+h) cosh k0(zeta+h) = a0 e, written with decaying exponentials only.
  const double e1 = std::exp(k0 * (z + zeta)), e2 = std::exp(k0 * (z - zeta - 2.0 * h));
  const double e3 = std::exp(k0 * (zeta - z - 2.0 * h)), e4 = std::exp(-k0 * (z + zeta + 4.0 * h));
  const double e = 0.25 * m_a0 * (e1 + e2 + e3 + e4);
  const double ez = 0.25 * m_a0 * k0 * (e1 + e2 - e3 - e4);
  const double kr = k0 * r;
  const double y0 = besselY0(kr), y1 = besselY1(kr);
  const double j0 = besselJ0(kr), j1 = besselJ1(kr);
  double re = -2.0 * kPi * e * y0;
  double reR = 2.0 * kPi * e * k0 * y1;
  double reZ = -2.0 * kPi * ez * y0;
  const double im = -2.0 * kPi * e * j0;
  const double imR = 2.0 * kPi * e * k0 * j1;
  const double imZ = -2.0 * kPi * ez * j0;
  for (std::size_t n = 0; n < m_kn.size(); ++n) {
    const double kn = m_kn[n];
    if (kn * r > kSeriesReach)
      break;
    const double k0n = besselK0(kn * r), k1n = besselK1(kn * r);
    const double cz = std::cos(kn * (z + h)), sz = std::sin(kn * (z + h));
    const double cx = std::cos(kn * (zeta + h));
    re += 4.0 * m_cn[n] * cz * cx * k0n;
    reR -= 4.0 * m_cn[n] * cz * cx * kn * k1n;
    reZ -= 4.0 * m_cn[n] * kn * sz * cx * k0n;
  }
  PointGreen g;
  g.value = Complex(re, im);
  const Complex dR(reR, imR);
  g.gradient << dR * (dx / r), dR * (dy / r), Complex(reZ, imZ);
  return g;
}

PointGreen FiniteDepthGreen::remainder(const Vec3& x, const Vec3& xi) const {
  const double h = m_h, nu = m_nu;
  const Vec3 image(xi.x(), xi.y(), -xi.z());
  const Vec3 bottom(xi.x(), xi.y(), -2.0 * h - xi.z());
  const double dx = x.x() - xi.x(), dy = x.y() - xi.y();
  const double r = std::sqrt(dx * dx + dy * dy);
  if (r >= kSeriesR * h) {
    PointGreen g = series(x, xi);
    addRankine(x, xi, -1.0, g);
    addRankine(x, image, -1.0, g);
    addRankine(x, bottom, -1.0, g);
    return g;
  }
  const double z = std::clamp(x.z(), -h, 0.0), zeta = std::clamp(xi.z(), -h, 0.0);
  // The free-surface image term s = z + zeta (the deep-water wave term and dH) with the image
  // term -z - zeta - 4 h, from the sum table; the two of z - zeta from the difference table.
  const double sum = z + zeta;
  const WaveTerm t = waveTerm(nu * r, std::min(nu * sum, 0.0));
  const Correction a = sumTerms(r, sum);
  const Correction b = differenceTerms(r, std::abs(z - zeta));
  const double sign = z >= zeta ? 1.0 : -1.0;  // d|z - zeta|/dz
  const double value = nu * t.f.real() + a.value + b.value;
  const double dR = nu * nu * t.fx.real() + a.dr + b.dr;
  const double dZ = nu * nu * t.fy.real() + a.ds + sign * b.ds;
  // The imaginary part in closed form (the residue at k0): sum_m e^{k0 s_m} = A(z) A(zeta) and
  // its z derivative k0 B(z) A(zeta), A, B = e^{k0 z} +- e^{-k0 (z + 2 h)} (two exponentials
  // where e^{k0 h} is finite, else four).
  const double k0 = m_k0;
  double az, bz, azeta;
  if (k0 * h < 300.0) {
    const double ekz = std::exp(k0 * z), ekzeta = std::exp(k0 * zeta);
    const double e2h = m_e2k0h;
    az = ekz + e2h / ekz;
    bz = ekz - e2h / ekz;
    azeta = ekzeta + e2h / ekzeta;
  } else {
    const double ekz = std::exp(k0 * z), fz = std::exp(-k0 * (z + 2.0 * h));
    az = ekz + fz;
    bz = ekz - fz;
    azeta = std::exp(k0 * zeta) + std::exp(-k0 * (zeta + 2.0 * h));
  }
  const double e = 0.25 * m_a0 * az * azeta;
  const double ez = 0.25 * m_a0 * k0 * bz * azeta;
  const double j0 = besselJ0(k0 * r), j1 = besselJ1(k0 * r);
  PointGreen g;
  g.value = Complex(value, -2.0 * kPi * e * j0);
  const Complex dRc(dR, 2.0 * kPi * e * k0 * j1);
  const double cx = r > 0.0 ? dx / r : 0.0, cy = r > 0.0 ? dy / r : 0.0;
  g.gradient << dRc * cx, dRc * cy, Complex(dZ, -2.0 * kPi * ez * j0);
  return g;
}

PointGreen FiniteDepthGreen::full(const Vec3& x, const Vec3& xi) const {
  PointGreen g = remainder(x, xi);
  addRankine(x, xi, 1.0, g);
  addRankine(x, Vec3(xi.x(), xi.y(), -xi.z()), 1.0, g);
  addRankine(x, Vec3(xi.x(), xi.y(), -2.0 * m_h - xi.z()), 1.0, g);
  return g;
}

namespace {

// The finite-depth Green function's panel integrals for either kind of influence (Out is
// PanelInfluence or PanelLayers; the remainder's gradient is taken at the point that Out
// differentiates: by symmetry G(x, xi) = G(xi, x), the source point's is the first argument's
// of remainder(xi, x)).
template <class Out>
Out finiteDepthInfluence(const Vec3& x, const Panel& p, const FiniteDepthGreen& g, bool onPanel) {
  const double h = g.depth();
  Out out = detail::directPart<Out>(x, p, onPanel);
  detail::addRankineImage(Vec3(x.x(), x.y(), -x.z()), p, 1.0, true, out);
  detail::addRankineImage(Vec3(x.x(), x.y(), -x.z() - 2.0 * h), p, 1.0, true, out);
  if constexpr (std::is_same_v<Out, PanelLayers>) {
    detail::addSmoothPart(
        x, p, [&](const Vec3& xi) { return g.remainder(xi, x); }, out);
  } else {
    detail::addSmoothPart(
        x, p, [&](const Vec3& xi) { return g.remainder(x, xi); }, out);
  }
  return out;
}

template <class Out>
Out infiniteFrequencyInfluence(const Vec3& x, const Panel& p, double depth, bool onPanel) {
  constexpr int kImages = 24;
  const double h = depth;
  Out out = detail::directPart<Out>(x, p, onPanel);
  detail::addRankineImage(Vec3(x.x(), x.y(), -x.z()), p, -1.0, true, out);
  Out last;
  for (int n = 1; n <= kImages; ++n) {
    last = out;
    for (int sign : {1, -1}) {
      const double shift = 2.0 * n * h * sign;
      const double w = (n % 2 == 0) ? 1.0 : -1.0;
      detail::addRankineImage(Vec3(x.x(), x.y(), x.z() + shift), p, w, false, out);
      detail::addRankineImage(Vec3(x.x(), x.y(), -x.z() - shift), p, -w, true, out);
    }
  }
  if constexpr (std::is_same_v<Out, PanelLayers>) {
    out.single = 0.5 * (out.single + last.single);
    out.dipole = 0.5 * (out.dipole + last.dipole);
  } else {
    out.s = 0.5 * (out.s + last.s);
    out.gradRe = 0.5 * (out.gradRe + last.gradRe);
  }
  return out;
}

}  // namespace

PanelInfluence panelInfluenceFiniteDepth(const Vec3& x, const Panel& p, const FiniteDepthGreen& g,
                                         bool onPanel) {
  return finiteDepthInfluence<PanelInfluence>(x, p, g, onPanel);
}

PanelInfluence panelInfluenceInfiniteFrequency(const Vec3& x, const Panel& p, double depth,
                                               bool onPanel) {
  return infiniteFrequencyInfluence<PanelInfluence>(x, p, depth, onPanel);
}

PanelLayers panelLayersFiniteDepth(const Vec3& x, const Panel& p, const FiniteDepthGreen& g,
                                   bool onPanel) {
  return finiteDepthInfluence<PanelLayers>(x, p, g, onPanel);
}

PanelLayers panelLayersInfiniteFrequency(const Vec3& x, const Panel& p, double depth,
                                         bool onPanel) {
  return infiniteFrequencyInfluence<PanelLayers>(x, p, depth, onPanel);
}

}  // namespace seaway::hydro
