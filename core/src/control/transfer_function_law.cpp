#include "seaway/control/transfer_function_law.h"

#include <cmath>
#include <stdexcept>

namespace seaway::control {

TransferFunctionLaw::TransferFunctionLaw(std::string name, const TransferFunctionSettings& settings)
    : Controller(std::move(name)), m_input(settings.input) {
  const std::vector<double>& a = settings.denominator;
  const std::vector<double>& b = settings.numerator;
  if (a.empty() || b.empty())
    throw std::invalid_argument("the numerator and the denominator need a coefficient each");
  for (const std::vector<double>* p : {&a, &b})
    for (double v : *p)
      if (!std::isfinite(v))
        throw std::invalid_argument("a coefficient is not a finite number");
  if (a[0] == 0.0)
    throw std::invalid_argument("the denominator's leading coefficient must not be zero");
  const std::size_t n = a.size() - 1;
  if (b.size() > a.size())
    throw std::invalid_argument("the numerator's degree must not exceed the denominator's (" +
                                std::to_string(b.size() - 1) + " > " + std::to_string(n) + ")");
  if (n > 20)
    throw std::invalid_argument("an order above 20");
  // The numerator padded to degree n, both over a_0.
  std::vector<double> bn(n + 1, 0.0);
  for (std::size_t k = 0; k < b.size(); ++k)
    bn[n + 1 - b.size() + k] = b[k] / a[0];
  m_d = bn[0];
  m_a.resize(n);
  m_c.resize(n);
  for (std::size_t k = 1; k <= n; ++k) {
    m_a[k - 1] = a[k] / a[0];
    m_c[k - 1] = bn[k] - m_a[k - 1] * m_d;
  }
  // The poles: the eigenvalues of the companion matrix of x' = A x.
  if (n > 0) {
    Eigen::MatrixXd A =
        Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i + 1 < A.rows(); ++i)
      A(i, i + 1) = 1.0;
    for (std::size_t k = 1; k <= n; ++k)
      A(static_cast<Eigen::Index>(n - 1), static_cast<Eigen::Index>(n - k)) = -m_a[k - 1];
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    m_poles.assign(poles.data(), poles.data() + poles.size());
  }
}

std::vector<std::string> TransferFunctionLaw::inputNames() const {
  std::vector<std::string> names;
  for (const auto& [signal, gain] : m_input)
    names.push_back(signal);
  return names;
}

double TransferFunctionLaw::input(const double* in) const {
  double u = 0.0;
  for (std::size_t i = 0; i < m_input.size(); ++i)
    u += m_input[i].second * in[i];
  return u;
}

void TransferFunctionLaw::compute(double /*t*/, const double* in,
                                  Eigen::Ref<const Eigen::VectorXd> z,
                                  const system::ModelData* /*data*/, double* out) const {
  // y = d u + sum_k c_k x_(n+1-k), x_j = z[j - 1].
  const std::size_t n = m_a.size();
  double y = m_d * input(in);
  for (std::size_t k = 1; k <= n; ++k)
    y += m_c[k - 1] * z[static_cast<Eigen::Index>(n - k)];
  out[0] = y;
}

void TransferFunctionLaw::rates(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                                Eigen::Ref<Eigen::VectorXd> zDot) const {
  const std::size_t n = m_a.size();
  if (n == 0)
    return;
  const auto last = static_cast<Eigen::Index>(n - 1);
  for (Eigen::Index j = 0; j < last; ++j)
    zDot[j] = z[j + 1];
  double top = input(in);
  for (std::size_t k = 1; k <= n; ++k)
    top -= m_a[k - 1] * z[static_cast<Eigen::Index>(n - k)];
  zDot[last] = top;
}

}  // namespace seaway::control
