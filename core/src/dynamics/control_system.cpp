#include "seaway/dynamics/control_system.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "seaway/error.h"
#include "seaway/system/model.h"
#include "seaway/system/ship_signals.h"

namespace seaway::dynamics {

using system::ChannelKind;
using system::SignalBus;

namespace {
// The ship's sensors: time, u v w, phi theta psi, p q r, z (the order of declareSignals).
const char* const kShipSignals[] = {"time",
                                    "surge_speed",
                                    "sway_speed",
                                    "heave_speed",
                                    system::kAttitudeSignals[0],
                                    system::kAttitudeSignals[1],
                                    system::kAttitudeSignals[2],
                                    system::kAngularRateSignals[0],
                                    system::kAngularRateSignals[1],
                                    system::kAngularRateSignals[2],
                                    "heave"};
using system::kAccelerationSignals;
}  // namespace

std::vector<std::string> shipSignals() {
  std::vector<std::string> names(std::begin(kShipSignals), std::end(kShipSignals));
  names.insert(names.end(), std::begin(kAccelerationSignals), std::end(kAccelerationSignals));
  return names;
}

bool accelerationsRead(const SignalBus& bus) {
  for (const char* name : kAccelerationSignals)
    if (bus.read(bus.find(name)))
      return true;
  return false;
}

namespace {

// Whether the integrator is stable for a law's own poles at the time step, with a margin: at
// every pole's z = lambda dt and z / 0.9 a step grows the solution by at most 1 + 1e-6
// (system/integrator.h amplification), so that a pole at 0, an integrator, passes; on the
// negative real axis |lambda| dt within 90 % of the reach, RK4 2.79, ABM4 1.28; both points, as
// the region's edge is not a circle: the PECE scheme's weaves along the imaginary axis. A pole
// in the right half-plane (a law unstable by design) may grow as its own e^z does.
bool stableFor(const std::vector<std::complex<double>>& poles, double dt, IntegratorKind kind) {
  for (const std::complex<double>& p : poles)
    for (double margin : {1.0, 1.0 / 0.9}) {
      const std::complex<double> z = p * dt * margin;
      const double allowed = std::max(1.0, std::exp(z.real())) * (1.0 + 1e-6);
      if (!(amplification(kind, z) <= allowed))
        return false;
    }
  return true;
}

}  // namespace

void ControlSystem::checkPoles(const std::vector<std::complex<double>>& poles, double dt,
                               IntegratorKind integrator, const ControllerSpec& s) const {
  if (stableFor(poles, dt, integrator))
    return;
  // The pole outside, and the longest step that takes every pole (bisection from below).
  std::complex<double> worst = poles.front();
  for (const std::complex<double>& p : poles)
    if (!stableFor({p}, dt, integrator))
      worst = p;
  double lo = 0.0, hi = dt;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stableFor(poles, mid, integrator) ? lo : hi) = mid;
  }
  std::ostringstream msg;
  msg << "controller '" << s.name << "': its pole " << worst.real()
      << (worst.imag() < 0.0 ? " - " : " + ") << std::abs(worst.imag())
      << "i 1/s is too fast for the time step " << dt
      << " s with this integrator (outside its stability region); a time step of at most " << lo
      << " s, or a slower pole";
  throw InputError(msg.str(), m_casePath, s.line, s.key);
}

ControlSystem::ControlSystem(const std::vector<ControllerSpec>& specs, const LawMaker& make,
                             double dt, IntegratorKind integrator, std::string casePath)
    : m_casePath(std::move(casePath)), m_dt(dt) {
  for (const ControllerSpec& s : specs) {
    Law law;
    law.spec = s;
    law.controller = make(s);
    checkPoles(law.controller->poles(), dt, integrator, s);
    law.period = law.controller->samplePeriod();
    if (law.period > 0.0) {
      const double ratio = law.period / dt;
      if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
        throw InputError(
            "controller '" + s.name + "': its step must be a multiple of the time step", m_casePath,
            s.line, s.key);
    }
    law.stateOffset = m_stateCount;
    m_stateCount += law.controller->stateCount();
    law.out.assign(static_cast<std::size_t>(law.controller->outputCount()), 0.0);
    m_laws.push_back(std::move(law));
  }
}

void ControlSystem::initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                                 Eigen::Ref<Eigen::VectorXd> z) const {
  xi.setZero();
  xiDot.setZero();
  for (const Law& l : m_laws)
    l.controller->initialState(z.segment(l.stateOffset, l.controller->stateCount()));
}

void ControlSystem::declareSignals(SignalBus& bus) {
  const auto sensor = [&](int i, const char* unit) {
    return bus.declare(kShipSignals[i], unit, ChannelKind::kSensor);
  };
  m_time = sensor(0, "s");
  for (int i = 0; i < 3; ++i)
    m_speed[static_cast<std::size_t>(i)] = sensor(1 + i, "m/s");
  for (int i = 0; i < 3; ++i)
    m_angle[static_cast<std::size_t>(i)] = sensor(4 + i, "rad");
  for (int i = 0; i < 3; ++i)
    m_rate[static_cast<std::size_t>(i)] = sensor(7 + i, "rad/s");
  m_heave = sensor(10, "m");
  for (std::size_t i = 0; i < 6; ++i)
    m_acceleration[i] =
        bus.declare(kAccelerationSignals[i], i < 3 ? "m/s2" : "rad/s2", ChannelKind::kSensor);
}

void ControlSystem::bindSignals(const SignalBus& bus) {
  for (Law& law : m_laws) {
    const ControllerSpec& s = law.spec;
    const auto fail = [&](const std::string& what) {
      throw InputError("controller '" + s.name + "': " + what, m_casePath, s.line, s.key);
    };
    law.inputs.clear();
    std::vector<std::string> units;
    for (const std::string& name : law.controller->inputNames()) {
      const int i = bus.subscribe(name);
      if (i < 0 || bus.channel(i).kind != ChannelKind::kSensor)
        fail("no signal '" + name + "' (signals: " + channelList(bus, ChannelKind::kSensor) + ")");
      law.inputs.push_back(i);
      units.push_back(bus.channel(i).unit);
    }
    law.in.assign(law.inputs.size(), 0.0);
    try {
      law.controller->setInputUnits(units);
    } catch (const InputError& e) {
      throw InputError(e.what(), m_casePath, s.line, s.key);
    }
    law.routes.clear();
    double limit = 0.0;
    // A law of one output sends it to every command of `outputs`; a law of several (an FMU)
    // each of its variables to the commands the case maps it to.
    std::vector<std::pair<int, std::string>> wanted;
    if (law.controller->outputVariables().empty()) {
      for (const std::string& name : s.outputs)
        wanted.emplace_back(0, name);
    } else {
      for (std::size_t k = 0; k < s.outputMap.size(); ++k)
        for (const std::string& name : s.outputMap[k].second)
          wanted.emplace_back(static_cast<int>(k), name);
    }
    std::vector<std::string> outputUnits(static_cast<std::size_t>(law.controller->outputCount()));
    for (const auto& [output, name] : wanted) {
      const int i = bus.find(name);
      if (i < 0 || bus.channel(i).kind != ChannelKind::kCommand) {
        if (s.shorthand)
          continue;
        fail("no actuator command '" + name +
             "' (commands: " + channelList(bus, ChannelKind::kCommand) + ")");
      }
      law.routes.emplace_back(output, i);
      std::string& unit = outputUnits[static_cast<std::size_t>(output)];
      if (unit.empty())
        unit = bus.channel(i).unit;
      else if (unit != bus.channel(i).unit)
        fail("one output drives commands of different units (" + unit + ", " + bus.channel(i).unit +
             ")");
      const double l = bus.channel(i).limit;
      if (output == 0 && l > 0.0)
        limit = limit > 0.0 ? std::min(limit, l) : l;
    }
    if (law.routes.empty() && !s.shorthand)
      fail("it drives no actuator (give outputs)");
    try {
      law.controller->setOutputLimit(limit);
      law.controller->setOutputUnits(outputUnits);
    } catch (const InputError& e) {
      throw InputError(e.what(), m_casePath, s.line, s.key);
    }
  }
}

void ControlSystem::publish(const StageContext& ctx) const {
  SignalBus* bus = ctx.ship.bus;
  if (!bus || m_time < 0)
    return;
  const ShipKinematics& k = ctx.ship;
  bus->set(m_time, k.t);
  for (int i = 0; i < 3; ++i) {
    bus->set(m_speed[static_cast<std::size_t>(i)], k.nu[i]);
    bus->set(m_angle[static_cast<std::size_t>(i)], k.eta[3 + i]);
    bus->set(m_rate[static_cast<std::size_t>(i)], k.nu[3 + i]);
  }
  bus->set(m_heave, k.eta[kHeave]);
  for (std::size_t i = 0; i < 6; ++i)
    bus->set(m_acceleration[i], k.acceleration[static_cast<int>(i)]);
}

std::unique_ptr<system::ModelData> ControlSystem::makeData() const {
  auto r = std::make_unique<RunState>();
  r->clocks.assign(m_laws.size(), Clock{});
  for (const Law& law : m_laws)
    r->laws.add(law.controller->makeData());
  return r;
}

void ControlSystem::RunState::save(std::vector<double>& out) const {
  for (std::size_t i = 0; i < clocks.size(); ++i) {
    out.push_back(clocks[i].started ? 1.0 : 0.0);
    out.push_back(static_cast<double>(clocks[i].samples));
    out.push_back(clocks[i].t0);
    laws.save(i, out);
  }
}

void ControlSystem::RunState::load(RunStateReader& in) {
  for (std::size_t i = 0; i < clocks.size(); ++i) {
    clocks[i].started = in.next() != 0.0;
    clocks[i].samples = static_cast<long>(in.next());
    clocks[i].t0 = in.next();
    laws.load(i, in);
  }
}

void ControlSystem::gather(const Law& law, const SignalBus& bus) {
  for (std::size_t i = 0; i < law.inputs.size(); ++i)
    law.in[i] = bus.value(law.inputs[i]);
}

void ControlSystem::sampleAt(const Law& law, Clock& clock, system::ModelData* data,
                             const SignalBus& bus, double t) {
  gather(law, bus);
  law.controller->sample(t, law.in.data(), law.period, data);
  ++clock.samples;
}

void ControlSystem::control(const StageContext& ctx) const {
  SignalBus* bus = ctx.ship.bus;
  if (!bus)
    return;
  RunState& run = ctx.dataAs<RunState>();
  bus->clearCommands();
  for (std::size_t i = 0; i < m_laws.size(); ++i) {
    const Law& law = m_laws[i];
    Clock& clock = run.clocks[i];
    // A sampled law's first communication point: the start of the run.
    if (law.period > 0.0 && !clock.started) {
      clock.started = true;
      clock.t0 = ctx.ship.t;
      sampleAt(law, clock, run.laws[i], *bus, ctx.ship.t);
    }
    gather(law, *bus);
    const int ns = law.controller->stateCount();
    law.controller->compute(ctx.ship.t, law.in.data(), ctx.z.segment(law.stateOffset, ns),
                            run.laws[i], law.out.data());
    for (const auto& [output, channel] : law.routes)
      bus->add(channel, law.out[static_cast<std::size_t>(output)]);
  }
}

void ControlSystem::evaluate(const StageContext& ctx, StageOutput& out) const {
  const SignalBus* bus = ctx.ship.bus;
  if (!bus) {
    out.zDot.setZero();
    return;
  }
  for (const Law& law : m_laws) {
    const int ns = law.controller->stateCount();
    if (ns == 0)
      continue;
    gather(law, *bus);
    law.controller->rates(ctx.ship.t, law.in.data(), ctx.z.segment(law.stateOffset, ns),
                          out.zDot.segment(law.stateOffset, ns));
  }
}

void ControlSystem::afterStep(const StageContext& ctx, double dt) const {
  const SignalBus* bus = ctx.ship.bus;
  if (!bus)
    return;
  RunState& run = ctx.dataAs<RunState>();
  for (std::size_t i = 0; i < m_laws.size(); ++i) {
    const Law& law = m_laws[i];
    Clock& clock = run.clocks[i];
    if (law.period <= 0.0) {
      gather(law, *bus);
      law.controller->sample(ctx.ship.t, law.in.data(), dt, run.laws[i]);
    } else if (clock.started) {
      // On the law's grid t0 + k period (counted, not summed, so no drift).
      const double next = clock.t0 + static_cast<double>(clock.samples) * law.period;
      if (ctx.ship.t >= next - 1e-9 * law.period)
        sampleAt(law, clock, run.laws[i], *bus, ctx.ship.t);
    }
  }
  // The sampled laws' new outputs, for the actuators that advance after this model.
  control(ctx);
}

void ControlSystem::finish(const StageContext& ctx) const {
  const RunState& run = ctx.dataAs<RunState>();
  for (std::size_t i = 0; i < m_laws.size(); ++i)
    m_laws[i].controller->finish(run.laws[i]);
}

std::string ControlSystem::checkpointObstacle() const {
  for (const Law& law : m_laws) {
    const std::string why = law.controller->checkpointObstacle();
    if (!why.empty())
      return why;
  }
  return {};
}

std::vector<std::string> ControlSystem::outputNames() const {
  std::vector<std::string> names;
  for (const Law& law : m_laws)
    for (const std::string& n : law.controller->columnNames())
      names.push_back(n);
  return names;
}

void ControlSystem::outputs(const StageContext& ctx, std::vector<double>& values) const {
  const SignalBus* bus = ctx.ship.bus;
  const auto* run = static_cast<const RunState*>(ctx.data);
  std::vector<double> in;
  for (std::size_t k = 0; k < m_laws.size(); ++k) {
    const Law& law = m_laws[k];
    in.assign(law.inputs.size(), 0.0);
    for (std::size_t i = 0; i < law.inputs.size(); ++i)
      in[i] = bus ? bus->value(law.inputs[i]) : 0.0;
    const int ns = law.controller->stateCount();
    law.controller->columns(ctx.ship.t, in.data(), ctx.z.segment(law.stateOffset, ns),
                            run ? run->laws[k] : nullptr, values);
  }
}

void connectSignals(Model& m) {
  for (ModelSlot& slot : m.forces)
    slot.model->declareSignals(m.bus);
  for (ModelSlot& slot : m.forces)
    slot.model->bindSignals(m.bus);
}

}  // namespace seaway::dynamics
