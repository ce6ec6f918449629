#pragma once
// Pieces shared by the Green function sources (private to core/src/hydro): quadrature and
// interpolation weights, and the two ways a panel's influence is summed.
#include <array>

#include "seaway/hydro/green.h"

namespace seaway::hydro::detail {

// Gauss-Legendre nodes and weights on [-1, 1], 8 points.
inline constexpr std::array<double, 8> kGaussX = {
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
inline constexpr std::array<double, 8> kGaussW = {
    0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
    0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

// Cubic Lagrange weights at u for the nodes 0, 1, 2, 3.
inline std::array<double, 4> cubicWeights(double u) {
  const double a = u, b = u - 1.0, c = u - 2.0, d = u - 3.0;
  return {-b * c * d / 6.0, a * c * d / 2.0, -a * b * d / 2.0, a * b * c / 6.0};
}

// Adds sign * int 1/|xr - xi| dS over the panel, for a field point xr shifted or reflected in z
// from the true one; a reflection flips the gradient's z component back.
inline void addRankineImage(const Vec3& xr, const Panel& p, double sign, bool reflected,
                            PanelInfluence& out) {
  const RankineIntegral r = rankinePanel(xr, p, false);
  out.s += sign * r.value;
  out.gradRe +=
      sign * (reflected ? Vec3(r.gradient.x(), r.gradient.y(), -r.gradient.z()) : r.gradient);
}

// Adds the integral of a point function f(xi) -> PointGreen (a smooth part of G) over the
// panel: its Gauss points near the free-surface image of x, where the wave part has its
// logarithm, else its centroid.
template <class F>
void addSmoothPart(const Vec3& x, const Panel& p, F&& f, PanelInfluence& out) {
  const Vec3 xImage(x.x(), x.y(), -x.z());
  const bool near = (xImage - p.centroid).norm() < 4.0 * p.diameter;
  const int nq = near ? p.nq : 1;
  for (int q = 0; q < nq; ++q) {
    const Vec3& xi = near ? p.qp[q] : p.centroid;
    const double w = near ? p.qw[q] : p.area;
    const PointGreen g = f(xi);
    out.s += w * g.value;
    for (int c = 0; c < 3; ++c) {
      out.gradRe[c] += w * g.gradient[c].real();
      out.gradIm[c] += w * g.gradient[c].imag();
    }
  }
}

}  // namespace seaway::hydro::detail
