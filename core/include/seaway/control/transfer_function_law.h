#pragma once
// A linear time-invariant law given by its transfer function (case type transfer_function):
// the command is y = G(s) u of a weighted sum of signals u = sum gain_i signal_i, with
//   G(s) = (b_0 s^m + ... + b_m) / (a_0 s^n + ... + a_n),   m <= n, a_0 != 0,
// a lead-lag fin compensator, a roll-rate filter, a notch, a band-pass. Realised in the
// controllable canonical form (the coefficients divided by a_0):
//   x_1' = x_2, ..., x_(n-1)' = x_n,  x_n' = u - a_n x_1 - ... - a_1 x_n,
//   y = d u + sum_k (b_k - a_k d) x_(n+1-k),  d = b_0 when m = n, else 0,
// from rest (x = 0); its n states are integrated with the ship's (a pole faster than the time
// step allows is refused when the run is built: dynamics/control_system.h).

#include <string>
#include <vector>

#include "seaway/control/controller.h"

namespace seaway {

struct TransferFunctionSettings : LawSettings {
  SignalGains input;                // u = sum gain_i signal_i (SI)
  std::vector<double> numerator;    // b_0 ... b_m, descending powers of s (SI: s^k)
  std::vector<double> denominator;  // a_0 ... a_n, descending powers of s, a_0 != 0
};

}  // namespace seaway

namespace seaway::control {

class TransferFunctionLaw : public Controller {
 public:
  // Throws std::invalid_argument for an empty or improper G (m > n), a zero a_0, a
  // coefficient that is not finite, or an order above 20 (the case parser says which key).
  TransferFunctionLaw(std::string name, const TransferFunctionSettings& settings);
  std::vector<std::string> inputNames() const override;
  int stateCount() const override { return static_cast<int>(m_a.size()); }
  std::vector<std::complex<double>> poles() const override { return m_poles; }
  void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, double* out) const override;
  void rates(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
             Eigen::Ref<Eigen::VectorXd> zDot) const override;

 private:
  double input(const double* in) const;
  SignalGains m_input;
  std::vector<double> m_a;  // a_1 ... a_n over a_0
  std::vector<double> m_c;  // (b_k - a_k d) over a_0, k = 1 ... n
  double m_d = 0.0;
  std::vector<std::complex<double>> m_poles;  // of x' = A x
};

}  // namespace seaway::control
