// The integrators' amplification of the test equation (system/integrator.h).

#include "seaway/system/integrator.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace seaway {

double amplification(IntegratorKind kind, std::complex<double> z) {
  if (kind == IntegratorKind::kRk4)
    return std::abs(1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))));
  // The PECE step as the simulator writes it: AB4 predicts p = y0 + a (55 f0 - 59 f1 + 37 f2 -
  // 9 f3), the 3-step Adams-Moulton corrects y = y0 + a (9 f(p) + 19 f0 - 5 f1 + f2), f = z y /
  // dt, a = z / 24: a linear recurrence in y0..y3, its roots the companion matrix's eigenvalues.
  const std::complex<double> a = z / 24.0;
  const std::complex<double> c[4] = {1.0 + 28.0 * a + 495.0 * a * a, -5.0 * a - 531.0 * a * a,
                                     a + 333.0 * a * a, -81.0 * a * a};
  Eigen::Matrix4cd companion = Eigen::Matrix4cd::Zero();
  for (int j = 0; j < 4; ++j)
    companion(0, j) = c[j];
  for (int i = 1; i < 4; ++i)
    companion(i, i - 1) = 1.0;
  const Eigen::Vector4cd roots =
      Eigen::ComplexEigenSolver<Eigen::Matrix4cd>(companion, false).eigenvalues();
  return roots.cwiseAbs().maxCoeff();
}

}  // namespace seaway
