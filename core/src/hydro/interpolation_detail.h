#pragma once
// Small numerical pieces shared by the Green function sources (private to core/src/hydro).
#include <array>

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

}  // namespace seaway::hydro::detail
