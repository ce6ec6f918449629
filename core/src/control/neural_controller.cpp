#include "seaway/control/neural_controller.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "seaway/atomic_file.h"
#include "seaway/error.h"

namespace seaway::control {

NeuralController::NeuralController(const NeuralControllerSpec& spec, double maxAngle)
    : m_spec(spec), m_maxAngle(maxAngle) {
  if (!(maxAngle > 0.0))
    throw InputError("the learning controller needs fins with a positive maximum angle");
  if (!(spec.angleScale > 0.0) || !(spec.rateScale > 0.0))
    throw InputError("the learning controller's input scales must be positive");
  if (!(spec.learningRate >= 0.0) || !(spec.gradientClip > 0.0))
    throw InputError("the learning rate must not be negative and the clip must be positive");
  m_sizes.push_back(2);
  for (int h : spec.hidden) {
    if (h < 1 || h > 256)
      throw InputError("hidden layers take 1 to 256 units");
    m_sizes.push_back(h);
  }
  m_sizes.push_back(1);
  std::mt19937 rng(spec.seed);
  for (std::size_t l = 0; l + 1 < m_sizes.size(); ++l) {
    const int in = m_sizes[l], out = m_sizes[l + 1];
    const double a = spec.initialScale / std::sqrt(double(in));
    std::uniform_real_distribution<double> u(-a, a);
    std::vector<double> w(static_cast<std::size_t>(out * (in + 1)));
    for (double& x : w)
      x = u(rng);
    m_w.push_back(std::move(w));
  }
  for (int n : m_sizes) {
    m_act.emplace_back(static_cast<std::size_t>(n), 0.0);
    m_delta.emplace_back(static_cast<std::size_t>(n), 0.0);
  }
  if (!spec.weightsIn.empty())
    load(spec.weightsIn);
}

int NeuralController::parameterCount() const {
  std::size_t n = 0;
  for (const auto& w : m_w)
    n += w.size();
  return static_cast<int>(n);
}

void NeuralController::forward(double roll, double rollRate) {
  m_act[0][0] = roll / m_spec.angleScale;
  m_act[0][1] = rollRate / m_spec.rateScale;
  for (std::size_t l = 0; l + 1 < m_sizes.size(); ++l) {
    const int in = m_sizes[l], out = m_sizes[l + 1];
    const std::vector<double>& w = m_w[l];
    for (int o = 0; o < out; ++o) {
      const double* row = &w[static_cast<std::size_t>(o * (in + 1))];
      double z = row[in];  // bias
      for (int i = 0; i < in; ++i)
        z += row[i] * m_act[l][static_cast<std::size_t>(i)];
      m_act[l + 1][static_cast<std::size_t>(o)] = std::tanh(z);
    }
  }
  m_haveForward = true;
}

double NeuralController::command(double roll, double rollRate) {
  forward(roll, rollRate);
  m_lastCommand = m_maxAngle * m_act.back()[0];
  return m_lastCommand;
}

double NeuralController::learn(double roll, double rollRate, double dt) {
  const double p = rollRate / m_spec.rateScale;
  const double phi = roll / m_spec.angleScale;
  m_lastCost = 0.5 * (p * p + m_spec.angleWeight * phi * phi);
  if (!m_haveForward || !m_spec.learn || m_spec.learningRate == 0.0)
    return m_lastCost;
  // dJ/du through the one-step sensitivity in normalised units: dp_n/du taken as 1 (its size
  // b maxAngle dt / rateScale folded into the learning rate), dphi_n/du = (dt / 2) rateScale /
  // angleScale of it.
  const double dJdu =
      p + m_spec.angleWeight * phi * (0.5 * dt) * m_spec.rateScale / m_spec.angleScale;
  // Back-propagate through the tanh output and hidden layers (activations of the last
  // forward pass, i.e. of the command that led here).
  const std::size_t L = m_sizes.size() - 1;
  m_delta[L][0] = dJdu * (1.0 - m_act[L][0] * m_act[L][0]);
  for (std::size_t l = L; l-- > 1;) {
    const int in = m_sizes[l], out = m_sizes[l + 1];
    for (int i = 0; i < in; ++i) {
      double s = 0.0;
      for (int o = 0; o < out; ++o)
        s += m_w[l][static_cast<std::size_t>(o * (in + 1) + i)] *
             m_delta[l + 1][static_cast<std::size_t>(o)];
      const double a = m_act[l][static_cast<std::size_t>(i)];
      m_delta[l][static_cast<std::size_t>(i)] = s * (1.0 - a * a);
    }
  }
  // Gradient norm for the clip.
  double norm2 = 0.0;
  for (std::size_t l = 0; l < L; ++l) {
    const int in = m_sizes[l], out = m_sizes[l + 1];
    for (int o = 0; o < out; ++o) {
      const double d = m_delta[l + 1][static_cast<std::size_t>(o)];
      double rowNorm = 1.0;  // bias input
      for (int i = 0; i < in; ++i)
        rowNorm += m_act[l][static_cast<std::size_t>(i)] * m_act[l][static_cast<std::size_t>(i)];
      norm2 += d * d * rowNorm;
    }
  }
  double scale = m_spec.learningRate;
  const double stepLength = scale * std::sqrt(norm2);
  if (stepLength > m_spec.gradientClip)
    scale *= m_spec.gradientClip / stepLength;
  for (std::size_t l = 0; l < L; ++l) {
    const int in = m_sizes[l], out = m_sizes[l + 1];
    for (int o = 0; o < out; ++o) {
      const double d = scale * m_delta[l + 1][static_cast<std::size_t>(o)];
      double* row = &m_w[l][static_cast<std::size_t>(o * (in + 1))];
      for (int i = 0; i < in; ++i)
        row[i] -= d * m_act[l][static_cast<std::size_t>(i)];
      row[in] -= d;
    }
  }
  ++m_updates;
  return m_lastCost;
}

void NeuralController::save(const std::string& path) const {
  std::ostringstream o;
  o.precision(17);
  o << "seaway-mlp 1\n" << m_sizes.size();
  for (int n : m_sizes)
    o << ' ' << n;
  o << '\n';
  for (const auto& w : m_w) {
    for (std::size_t i = 0; i < w.size(); ++i)
      o << (i ? " " : "") << w[i];
    o << '\n';
  }
  AtomicFile f(path);
  f.stream() << o.str();
  f.commit();
}

void NeuralController::load(const std::string& path) {
  std::ifstream f(path);
  if (!f)
    throw InputError("cannot open the network weights", path);
  std::string magic;
  std::getline(f, magic);
  if (magic != "seaway-mlp 1")
    throw InputError("not a Seaway network file (expected 'seaway-mlp 1')", path, 1);
  std::size_t n = 0;
  f >> n;
  std::vector<int> sizes(n);
  for (int& s : sizes)
    f >> s;
  if (!f || sizes != m_sizes)
    throw InputError("the network's layer sizes differ from the case's", path, 2);
  for (std::size_t l = 0; l < m_w.size(); ++l) {
    for (double& w : m_w[l]) {
      if (!(f >> w) || !std::isfinite(w))
        throw InputError("missing or bad weight in layer " + std::to_string(l + 1), path,
                         static_cast<int>(l + 3));
    }
  }
}

void NeuralController::saveRunState(std::vector<double>& out) const {
  for (const auto& layer : m_w)
    out.insert(out.end(), layer.begin(), layer.end());
  for (const auto& layer : m_act)
    out.insert(out.end(), layer.begin(), layer.end());
  out.push_back(m_haveForward ? 1.0 : 0.0);
  out.push_back(m_lastCommand);
  out.push_back(m_lastCost);
  out.push_back(static_cast<double>(m_updates));
}

void NeuralController::loadRunState(system::RunStateReader& in) {
  for (auto& layer : m_w)
    in.next(layer.data(), layer.size());
  for (auto& layer : m_act)
    in.next(layer.data(), layer.size());
  m_haveForward = in.next() != 0.0;
  m_lastCommand = in.next();
  m_lastCost = in.next();
  m_updates = static_cast<long>(in.next());
}

}  // namespace seaway::control
