#pragma once
// A linear wave excitation held as its components at their encounter frequencies: the force
// is Re sum_c X_c e^{i omega_e,c t}. The linear Froude-Krylov and the linear scattering models
// both hold one.
#include <cmath>
#include <complex>
#include <vector>

#include "seaway/frames.h"

namespace seaway::hydro {

using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

struct HarmonicComponent {
  Vec6c x = Vec6c::Zero();  // complex force per unit of e^{i omega_e t} (N, N m)
  double omegaE = 0.0;      // encounter frequency (rad/s)
};

// Re sum_c X_c e^{i omega_e,c t}.
inline Vec6 harmonicSum(const std::vector<HarmonicComponent>& components, double t) {
  Vec6 f = Vec6::Zero();
  for (const HarmonicComponent& c : components) {
    const std::complex<double> e(std::cos(c.omegaE * t), std::sin(c.omegaE * t));
    f += (c.x * e).real();
  }
  return f;
}

}  // namespace seaway::hydro
