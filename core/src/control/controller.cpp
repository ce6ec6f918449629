#include "seaway/control/controller.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "seaway/control/external_law.h"
#include "seaway/error.h"

namespace seaway::control {
namespace {

std::vector<std::string> gainSignals(const SignalGains& g) {
  std::vector<std::string> names;
  names.reserve(g.size());
  for (const auto& [signal, gain] : g)
    names.push_back(signal);
  return names;
}

// sum gain_i in[i], from `start`, in the order written.
double weightedSum(const SignalGains& g, const double* in, double start) {
  double s = start;
  for (std::size_t i = 0; i < g.size(); ++i)
    s += g[i].second * in[i];
  return s;
}

}  // namespace

// ---- feedback ----

FeedbackLaw::FeedbackLaw(std::string name, SignalGains gains, double offset, double samplePeriod)
    : Controller(std::move(name)),
      m_gains(std::move(gains)),
      m_offset(offset),
      m_period(samplePeriod) {}

std::vector<std::string> FeedbackLaw::inputNames() const {
  return gainSignals(m_gains);
}

namespace {
// A sampled feedback law's output, held between communication points.
struct HeldOutput : system::ModelDataOf<HeldOutput> {
  double held = 0.0;
  void save(std::vector<double>& out) const override { out.push_back(held); }
  void load(system::RunStateReader& in) override { held = in.next(); }
};

// The learner's network as this run has trained it and the command it holds.
struct Learner : system::ModelDataOf<Learner> {
  explicit Learner(const NeuralController& start) : net(start) {}
  NeuralController net;
  double command = 0.0;
  void save(std::vector<double>& out) const override {
    out.push_back(command);
    net.saveRunState(out);
  }
  void load(system::RunStateReader& in) override {
    command = in.next();
    net.loadRunState(in);
  }
};
}  // namespace

std::unique_ptr<system::ModelData> FeedbackLaw::makeData() const {
  return m_period > 0.0 ? std::make_unique<HeldOutput>() : nullptr;
}

void FeedbackLaw::compute(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> /*z*/,
                          const system::ModelData* data, double* out) const {
  out[0] = m_period > 0.0 ? static_cast<const HeldOutput*>(data)->held
                          : weightedSum(m_gains, in, m_offset);
}

void FeedbackLaw::sample(double /*t*/, const double* in, double /*dt*/,
                         system::ModelData* data) const {
  if (m_period > 0.0)
    static_cast<HeldOutput*>(data)->held = weightedSum(m_gains, in, m_offset);
}

// ---- autopilot ----

AutopilotLaw::AutopilotLaw(std::string name, const AutopilotSpec& spec, double heading)
    : Controller(std::move(name)), m_spec(spec), m_heading(spec.heading.value_or(heading)) {}

void AutopilotLaw::setOutputLimit(double limit) {
  if (!(limit > 0.0))
    throw InputError("the autopilot '" + name() + "' needs a rudder with an angle limit");
  m_pid.emplace(m_spec, m_heading, limit);
}

void AutopilotLaw::compute(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                           const system::ModelData* /*data*/, double* out) const {
  out[0] = m_pid->command(in[0], in[1], z[0]);
}

void AutopilotLaw::rates(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                         Eigen::Ref<Eigen::VectorXd> zDot) const {
  zDot[0] = m_pid->integralRate(in[0], in[1], z[0]);
}

std::vector<std::string> AutopilotLaw::columnNames() const {
  // The one autopilot of a case keeps the column name it always had.
  return {name() == "autopilot" ? std::string("heading_error_deg") : name() + "_heading_error_deg"};
}

void AutopilotLaw::columns(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> /*z*/,
                           const system::ModelData* /*data*/, std::vector<double>& values) const {
  values.push_back(rad2deg(m_pid->headingError(in[0])));
}

// ---- learning ----

LearningLaw::LearningLaw(std::string name, const NeuralControllerSpec& spec)
    : Controller(std::move(name)), m_spec(spec) {}

void LearningLaw::setOutputLimit(double limit) {
  if (!(limit > 0.0))
    throw InputError("the learning fin controller needs at least one fin (role: fin)");
  m_net.emplace(m_spec, limit);
}

std::unique_ptr<system::ModelData> LearningLaw::makeData() const {
  if (!m_net)
    throw std::logic_error("the learning law's outputs are not bound");
  return std::make_unique<Learner>(*m_net);
}

void LearningLaw::compute(double /*t*/, const double* /*in*/,
                          Eigen::Ref<const Eigen::VectorXd> /*z*/, const system::ModelData* data,
                          double* out) const {
  out[0] = static_cast<const Learner*>(data)->command;
}

void LearningLaw::sample(double /*t*/, const double* in, double dt, system::ModelData* data) const {
  Learner& l = *static_cast<Learner*>(data);
  l.net.learn(in[0], in[1], dt);
  l.command = l.net.command(in[0], in[1]);
}

void LearningLaw::finish(const system::ModelData* data) const {
  if (data && !m_spec.weightsOut.empty())
    static_cast<const Learner*>(data)->net.save(m_spec.weightsOut);
}

std::vector<std::string> LearningLaw::columnNames() const {
  const std::string prefix = name() == "learning" ? std::string("learning") : name();
  return {prefix + "_command_deg", prefix + "_cost"};
}

void LearningLaw::columns(double /*t*/, const double* /*in*/,
                          Eigen::Ref<const Eigen::VectorXd> /*z*/, const system::ModelData* data,
                          std::vector<double>& values) const {
  const auto* l = static_cast<const Learner*>(data);
  values.push_back(l ? rad2deg(l->command) : 0.0);
  values.push_back(l ? l->net.lastCost() : 0.0);
}

// ---- PID ----

PidLaw::PidLaw(std::string name, const PidSettings& settings)
    : Controller(std::move(name)),
      m_setpoint(settings.setpoint),
      m_setpointLimit(settings.setpointLimit),
      m_measured(settings.measured),
      m_rate(settings.measuredRate),
      m_kp(settings.kp),
      m_ki(settings.ki),
      m_kd(settings.kd) {}

std::vector<std::string> PidLaw::inputNames() const {
  std::vector<std::string> names = gainSignals(m_setpoint);
  names.push_back(m_measured);
  if (!m_rate.empty())
    names.push_back(m_rate);
  return names;
}

void PidLaw::setInputUnits(const std::vector<std::string>& units) {
  m_unit = units[m_setpoint.size()];
}

double PidLaw::target(const double* in) const {
  const double x = weightedSum(m_setpoint, in, 0.0);
  return m_setpointLimit > 0.0 ? std::clamp(x, -m_setpointLimit, m_setpointLimit) : x;
}

double PidLaw::raw(const double* in, double integral) const {
  const std::size_t n = m_setpoint.size();
  const double e = target(in) - in[n];
  const double rate = m_rate.empty() ? 0.0 : in[n + 1];
  return m_kp * e + m_ki * integral - m_kd * rate;
}

void PidLaw::compute(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                     const system::ModelData* /*data*/, double* out) const {
  const double f = raw(in, z[0]);
  out[0] = m_limit > 0.0 ? std::clamp(f, -m_limit, m_limit) : f;
}

void PidLaw::rates(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                   Eigen::Ref<Eigen::VectorXd> zDot) const {
  const double e = target(in) - in[m_setpoint.size()];
  const double f = raw(in, z[0]);
  // Anti-windup: no integration while the command saturates in the error's direction.
  const bool saturated = m_limit > 0.0 && std::abs(f) > m_limit && f * e > 0.0;
  zDot[0] = saturated ? 0.0 : e;
}

std::vector<std::string> PidLaw::columnNames() const {
  std::string unit = m_unit;
  std::replace(unit.begin(), unit.end(), '/', '_');
  return {name() + "_target" + (unit.empty() ? std::string() : "_" + unit)};
}

void PidLaw::columns(double /*t*/, const double* in, Eigen::Ref<const Eigen::VectorXd> /*z*/,
                     const system::ModelData* /*data*/, std::vector<double>& values) const {
  values.push_back(target(in));
}

}  // namespace seaway::control
