#pragma once
// Free-surface Green function in water of finite depth h, time dependence e^{+i omega t}, with
// its gradient with respect to the field point.
//
// Field point x and source xi in -h <= z <= 0, nu = omega^2/g, R the horizontal distance,
// r = |x - xi|, r1 the distance to the source's image in z = 0 and r2 to its image in the bottom
// z = -h. The integral form (Wehausen & Laitone 1960, eq. 13.19; Newman 1985, "Algorithms for
// the free-surface Green function", J. Eng. Math. 19, eq. 3) is
//
//   G = 1/r + 1/r2 + PV int_0^inf 2 (k + nu) e^{-kh} cosh k(z+h) cosh k(zeta+h)
//                                / (k sinh kh - nu cosh kh) J0(kR) dk  + i Im G,
//
// and John's eigenfunction series (John 1950; Newman 1985, eq. 5), for R > 0,
//
//   G = -2 pi C0 cosh k0(z+h) cosh k0(zeta+h) [Y0(k0 R) + i J0(k0 R)]
//       + 4 sum_n Cn cos kn(z+h) cos kn(zeta+h) K0(kn R),
//
// with k0 tanh k0h = nu, kn tan kn h = -nu, C0 = (k0^2 - nu^2) / (h (k0^2 - nu^2) + nu),
// Cn = (kn^2 + nu^2) / (h (kn^2 + nu^2) - nu). The sign of Im G (outgoing waves for e^{+i omega t})
// and the normalisation match the infinite-depth function of green.h, which this tends to.
//
// Near field (R < 1.5 h): expanding the integrand in exponentials, the integral is
// sum_m H(R, s_m) over s = z+zeta, z-zeta-2h, zeta-z-2h, -z-zeta-4h, with
//   H(R, s) = PV int (k + nu) e^{ks} J0(kR) / Dn(k) dk,  Dn = (k - nu) - (k + nu) e^{-2kh},
// and H = 1/rho + nu Re F(nu R, nu s) + dH(R, s), rho = sqrt(R^2 + s^2), F the infinite-depth
// wave term (green.h). The bottom correction
//   dH(R, s) = PV int (k + nu)^2 e^{k(s-2h)} J0(kR) / ((k - nu) Dn(k)) dk
// is smooth (its integrand decays like e^{-2kh}); it is integrated once per frequency with its
// two simple poles (nu and k0) subtracted on symmetric windows, or, when k0 h > 10 and they
// coincide to 1e-8, as one double pole (Hadamard finite part), and tabulated on a grid in
// (R, s) with bicubic interpolation. The image terms below the free-surface one (s <= -h)
// are smooth as a whole: their H itself, the Rankine, wave and bottom parts together, is
// tabulated; with dH of the free-surface term and the image term in -z - zeta - 4 h as one
// function of z + zeta, and the two images in z - zeta as one function of |z - zeta|, a point
// costs one deep-water wave term and two table look-ups. The tables' quadrature is
// summed by columns in s with e^{k ds} recurrences. The far field (R >= 1.5 h) uses the series.
#include <array>
#include <vector>

#include "seaway/hydro/green.h"

namespace seaway::hydro {

class FiniteDepthGreen {
 public:
  // nu = omega^2 / g > 0 (1/m) and depth h > 0 (m); throws InputError otherwise.
  FiniteDepthGreen(double nu, double depth);

  double nu() const { return m_nu; }
  double depth() const { return m_h; }
  // The propagating wave number k0 (k0 tanh k0 h = nu).
  double k0() const { return m_k0; }

  // G - 1/r - 1/r1 - 1/r2: finite wherever the points are apart from each other and from the
  // free surface together (where the wave part has the logarithm of the deep-water function).
  PointGreen remainder(const Vec3& x, const Vec3& xi) const;
  // The whole G, near field from the integral form, far field from the series.
  PointGreen full(const Vec3& x, const Vec3& xi) const;
  // John's series alone (R > 0; slow to converge for R << h).
  PointGreen series(const Vec3& x, const Vec3& xi) const;

  // A function of (R, s) with its R and s derivatives.
  struct Correction {
    double value = 0.0;
    double dr = 0.0;
    double ds = 0.0;
  };
  // The bottom correction dH(R, s) (0 <= R <= 1.6 h, -4 h <= s <= 0) by quadrature.
  Correction correctionDirect(double r, double s) const;
  // The near field's tables (0 <= R <= 1.6 h), with H(R, s) = 1/rho + nu Re F(nu R, nu s) +
  // dH(R, s) the whole term of an image below the free-surface one: the terms of s = z + zeta,
  // dH(R, s) + H(R, -s - 4 h) (-2 h <= s <= 0; d/ds of the whole), and those of d = z - zeta,
  // H(R, d - 2 h) + H(R, -d - 2 h) (0 <= d <= h; d/dd). From the tables, and from their parts
  // (correctionDirect and the deep-water wave term).
  Correction sumTerms(double r, double s) const;
  Correction differenceTerms(double r, double d) const;
  Correction sumTermsDirect(double r, double s) const;
  Correction differenceTermsDirect(double r, double d) const;

 private:
  // A grid of (value, d/dR, d/ds) on [r0, r0 + (nr - 1) dr] x [s0, s0 + (ns - 1) ds].
  struct Table {
    double r0 = 0.0, dr = 0.0, s0 = 0.0, ds = 0.0;
    int nr = 0, ns = 0;
    std::vector<std::array<double, 3>> node;  // index ir * ns + is
  };
  // sum over the k nodes for one R (J0, J1 at the nodes precomputed) and one s.
  Correction integrate(double r, double s, const std::vector<double>& j0,
                       const std::vector<double>& j1) const;
  // Fills the sum and difference tables: dH by columns in s with e^{k ds} recurrences.
  void fillTables();
  // The poles' coefficients at (R, s) for the three numerators: two simple poles, first at nu
  // and second at k0; one double pole at nu, second of 1/(k - nu)^2 and first of 1/(k - nu).
  struct Residues {
    std::array<double, 3> first{}, second{};
  };
  Residues residues(double r, double s) const;
  // An image term's parts other than dH: 1/rho + nu Re F(nu R, nu s).
  Correction imageParts(double r, double s) const;
  // Bicubic interpolation.
  static Correction lookup(const Table& t, double r, double s);
  double m_nu = 0.0;
  double m_h = 0.0;
  double m_k0 = 0.0;
  double m_k0MinusNu = 0.0;  // k0 - nu, computed without cancellation
  double m_e2k0h = 0.0;      // e^{-2 k0 h}
  double m_a0 = 0.0;         // C0 e^{2 k0 h} (so that C0 cosh cosh stays finite)
  std::vector<double> m_kn;  // evanescent roots k_n, n = 1, 2, ...
  std::vector<double> m_cn;  // their C_n
  int m_poles = 0;           // 2: two simple poles, 1: one double pole, 0: none inside
  std::vector<double> m_k;   // quadrature nodes in k
  std::vector<double> m_w;   // and weights
  // sums over the nodes inside the poles' windows: of w / (k - nu), w / (k - k0) (two simple
  // poles) or w / (k - nu), w / (k - nu)^2 (one double pole)
  double m_poleSum1 = 0.0, m_poleSum2 = 0.0;
  Table m_sum;         // the terms of z + zeta
  Table m_difference;  // the terms of z - zeta
};

// Integral of G and of grad_x G over a source panel in depth h: 1/r and the images 1/r1,
// 1/r2 exactly (rankinePanel), the remainder by the panel's Gauss points near the free-surface
// image of x, else at its centroid.
PanelInfluence panelInfluenceFiniteDepth(const Vec3& x, const Panel& p, const FiniteDepthGreen& g,
                                         bool onPanel);

// The omega -> infinity limit in depth h: phi = 0 on z = 0 and no flux through z = -h, by the
// images of the source in both planes, sum over n of (-1)^n [1/|x_n - xi| - 1/|x'_n - xi|],
// x_n = (x, y, z + 2nh), x'_n = (x, y, -z - 2nh) (each pair a dipole at distance ~2|n|h, so
// the alternating sum converges; the mean of two successive partial sums is taken).
PanelInfluence panelInfluenceInfiniteFrequency(const Vec3& x, const Panel& p, double depth,
                                               bool onPanel);

// The single and double layers (green.h, panelLayers) of the same two Green functions.
PanelLayers panelLayersFiniteDepth(const Vec3& x, const Panel& p, const FiniteDepthGreen& g,
                                   bool onPanel);
PanelLayers panelLayersInfiniteFrequency(const Vec3& x, const Panel& p, double depth, bool onPanel);

}  // namespace seaway::hydro
