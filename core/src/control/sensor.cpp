#include "seaway/control/sensor.h"

#include <cmath>

#include "../common/text_fields.h"
#include "seaway/error.h"
#include "seaway/system/ship_signals.h"
#include "seaway/units.h"

namespace seaway::control {
namespace {

// A period as a whole number (>= 1) of steps of dt, or 0 where it is none.
long long stepsOf(double period, double dt) {
  const double ratio = period / dt;
  const double whole = std::round(ratio);
  // At most 1e12 steps (a longer period never samples in a run, and would not fit the count).
  if (!(whole >= 1.0 && whole <= 1e12) || std::abs(ratio - whole) > 1e-9 * whole)
    return 0;
  return static_cast<long long>(whole);
}

}  // namespace

Sensor::Sensor(const SensorSpec& spec, double dt, double g, const std::string& casePath)
    : m_spec(spec), m_casePath(casePath), m_dt(dt), m_g(g) {
  const auto fail = [&](const std::string& what) {
    throw InputError("sensor '" + m_spec.name + "': " + what, m_casePath, m_spec.line, m_spec.key);
  };
  const double sample = m_spec.period > 0.0 ? m_spec.period : dt;
  m_sampleSteps = stepsOf(sample, dt);
  if (m_sampleSteps == 0)
    fail("its period must be a whole multiple of the time step " + std::to_string(dt) +
         " s (at most 1e12 of them)");
  const double noise = m_spec.noisePeriod > 0.0 ? m_spec.noisePeriod : sample;
  m_noiseSteps = stepsOf(noise, dt);
  if (m_noiseSteps == 0 || m_noiseSteps % m_sampleSteps != 0)
    fail("its noise period must be a whole multiple of its sample period");
}

double Sensor::readValue(const std::string& text, int line, const char* key,
                         bool nonNegative) const {
  if (text.empty())
    return 0.0;
  const std::string where = m_spec.key + "." + key;
  double v = 0.0;
  if (const std::optional<Quantity> q = quantityOfSiUnit(m_unit)) {
    const QuantityProblem problem = diagnoseQuantity(text, *q, &v);
    if (problem.kind != QuantityProblem::Kind::kNone)
      throw QuantityError(problem, m_casePath, line, where);
  } else {
    // A unit with no quantity of its own (Pa): the number, bare or with that unit.
    const auto number = leadingNumber(text);
    if (!number || !std::isfinite(number->first) ||
        !(text::trimView(number->second).empty() || text::trimView(number->second) == m_unit))
      throw InputError("expected a number in " + m_unit + ", the unit of '" + m_spec.signal + "'",
                       m_casePath, line, where);
    v = number->first;
  }
  if (nonNegative && v < 0.0)
    throw InputError("must not be negative", m_casePath, line, where);
  return v;
}

double Sensor::uniform01(Reading& r) {
  ++r.drawn;
  return static_cast<double>(r.rng() >> 11) * 0x1.0p-53;
}

double Sensor::drawNoise(Reading& r) const {
  if (!(m_deviation > 0.0))
    return 0.0;
  // Box-Muller: u1 in (0, 1], u2 in [0, 1).
  const double u1 = 1.0 - uniform01(r);
  const double u2 = uniform01(r);
  return m_deviation * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

void Sensor::declareSignals(system::SignalBus& bus) {
  const int source = bus.find(m_spec.signal);
  if (source < 0) {
    throw InputError("sensor '" + m_spec.name + "': no signal '" + m_spec.signal + "' (known: " +
                         system::channelList(bus, system::ChannelKind::kSensor) + ")",
                     m_casePath, m_spec.line, m_spec.key + ".signal");
  }
  m_unit = bus.channel(source).unit;
  // The noise and the bias in the quantity of the signal's unit.
  m_deviation = readValue(m_spec.noise, m_spec.noiseLine, "noise", true);
  m_bias = readValue(m_spec.bias, m_spec.biasLine, "bias", false);
  m_reading = bus.declare(m_spec.name, m_unit, system::ChannelKind::kSensor);
  if (m_reading < 0 || m_reading == source)
    throw InputError("sensor '" + m_spec.name + "': its name is taken by another channel",
                     m_casePath, m_spec.line, m_spec.key + ".name");
}

void Sensor::bindSignals(const system::SignalBus& bus) {
  m_source = bus.subscribe(m_spec.signal);
  m_axis = system::linearAccelerationAxis(m_spec.signal);
  if (m_axis < 0 || !(m_spec.at || m_spec.earthAxes || m_spec.specificForce))
    return;
  for (std::size_t i = 0; i < 6; ++i)
    m_accelerations[i] = bus.subscribe(system::kAccelerationSignals[i]);
  for (std::size_t i = 0; i < 3; ++i)
    m_rates[i] = bus.subscribe(system::kAngularRateSignals[i]);
  if (m_spec.earthAxes || m_spec.specificForce)
    for (std::size_t i = 0; i < 3; ++i)
      m_attitude[i] = bus.subscribe(system::kAttitudeSignals[i]);
}

double Sensor::measured(const system::SignalBus& bus) const {
  if (m_accelerations[0] < 0)
    return bus.value(m_source);
  // The rigid body's acceleration at the point r (the origin without one):
  // a_O + omega_dot x r + omega x (omega x r), in B.
  Vec3 a, alpha, omega;
  for (int i = 0; i < 3; ++i) {
    a[i] = bus.value(m_accelerations[static_cast<std::size_t>(i)]);
    alpha[i] = bus.value(m_accelerations[static_cast<std::size_t>(i) + 3]);
    omega[i] = bus.value(m_rates[static_cast<std::size_t>(i)]);
  }
  Vec3 point = a;
  if (m_spec.at) {
    const Vec3& r = *m_spec.at;
    point += alpha.cross(r) + omega.cross(omega.cross(r));
  }
  if (!m_spec.earthAxes && !m_spec.specificForce)
    return point[m_axis];
  const Mat3 R_EB =
      rotationEB(bus.value(m_attitude[0]), bus.value(m_attitude[1]), bus.value(m_attitude[2]));
  // The specific force a - g, with g = (0, 0, -g) in E (z up).
  Vec3 inEarth = R_EB * point;
  if (m_spec.specificForce)
    inEarth.z() += m_g;
  return m_spec.earthAxes ? inEarth[m_axis] : (R_EB.transpose() * inEarth)[m_axis];
}

std::unique_ptr<system::ModelData> Sensor::makeData() const {
  // The generator from its seed and the first noise value.
  auto r = std::make_unique<Reading>();
  r->seed = m_spec.seed;
  r->rng.seed(m_spec.seed);
  r->noise = drawNoise(*r);
  return r;
}

void Sensor::publish(const system::StageContext& ctx) const {
  system::SignalBus* bus = ctx.ship.bus;
  if (!bus || m_reading < 0)
    return;
  Reading& r = ctx.dataAs<Reading>();
  if (!r.started) {
    // The first sample, at the start: settled on the signal.
    r.lagged = measured(*bus);
    r.held = r.lagged + m_bias + r.noise;
    r.started = true;
  }
  bus->set(m_reading, r.held);
}

void Sensor::afterStep(const system::StageContext& ctx, double /*dt*/) const {
  system::SignalBus* bus = ctx.ship.bus;
  if (!bus || m_source < 0)
    return;
  Reading& r = ctx.dataAs<Reading>();
  ++r.steps;
  if (r.steps % m_sampleSteps != 0)
    return;
  if (r.steps % m_noiseSteps == 0)
    r.noise = drawNoise(r);
  const double u = measured(*bus);
  if (m_spec.lag > 0.0) {
    const double h = static_cast<double>(m_sampleSteps) * m_dt;
    r.lagged += -std::expm1(-h / m_spec.lag) * (u - r.lagged);
  } else {
    r.lagged = u;
  }
  r.held = r.lagged + m_bias + r.noise;
}

std::vector<std::string> Sensor::outputNames() const {
  if (m_unit == "rad")
    return {m_spec.name + "_deg"};
  if (m_unit == "rad/s")
    return {m_spec.name + "_deg_s"};
  std::string unit = m_unit;
  for (char& c : unit)
    if (c == '/' || c == ' ')
      c = '_';
  return {m_spec.name + (unit.empty() ? std::string() : "_" + unit)};
}

void Sensor::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  double y = 0.0;
  if (ctx.ship.bus && m_reading >= 0)
    y = ctx.ship.bus->value(m_reading);
  else if (ctx.data)
    y = ctx.dataAs<Reading>().held;
  values.push_back(m_unit == "rad" || m_unit == "rad/s" ? rad2deg(y) : y);
}

void Sensor::Reading::save(std::vector<double>& out) const {
  out.push_back(started ? 1.0 : 0.0);
  out.push_back(lagged);
  out.push_back(held);
  out.push_back(noise);
  out.push_back(static_cast<double>(steps));
  out.push_back(static_cast<double>(drawn));
}

void Sensor::Reading::load(system::RunStateReader& in) {
  started = in.next() != 0.0;
  lagged = in.next();
  held = in.next();
  noise = in.next();
  steps = static_cast<long long>(in.next());
  drawn = static_cast<std::uint64_t>(in.next());
  rng.seed(seed);
  rng.discard(drawn);
}

}  // namespace seaway::control
