#include "seaway/dynamics/control_system.h"

#include <algorithm>

#include "seaway/dynamics/model.h"
#include "seaway/error.h"

namespace seaway::dynamics {

using system::ChannelKind;
using system::SignalBus;

ControlSystem::ControlSystem(const std::vector<ControllerSpec>& specs, double heading,
                             std::string casePath)
    : m_casePath(std::move(casePath)) {
  for (const ControllerSpec& s : specs) {
    Law law;
    law.spec = s;
    law.controller = control::makeController(s, heading);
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
  m_time = bus.declare("time", "s", ChannelKind::kSensor);
  const char* speeds[3] = {"surge_speed", "sway_speed", "heave_speed"};
  const char* angles[3] = {"roll", "pitch", "yaw"};
  const char* rates[3] = {"roll_rate", "pitch_rate", "yaw_rate"};
  for (int i = 0; i < 3; ++i)
    m_speed[static_cast<std::size_t>(i)] = bus.declare(speeds[i], "m/s", ChannelKind::kSensor);
  for (int i = 0; i < 3; ++i)
    m_angle[static_cast<std::size_t>(i)] = bus.declare(angles[i], "rad", ChannelKind::kSensor);
  for (int i = 0; i < 3; ++i)
    m_rate[static_cast<std::size_t>(i)] = bus.declare(rates[i], "rad/s", ChannelKind::kSensor);
  m_heave = bus.declare("heave", "m", ChannelKind::kSensor);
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
      const int i = bus.find(name);
      if (i < 0 || bus.channel(i).kind != ChannelKind::kSensor)
        fail("no signal '" + name + "' (signals: " + channelList(bus, ChannelKind::kSensor) + ")");
      law.inputs.push_back(i);
      units.push_back(bus.channel(i).unit);
    }
    law.in.assign(law.inputs.size(), 0.0);
    law.controller->setInputUnits(units);
    law.routes.clear();
    double limit = 0.0;
    for (const std::string& name : s.outputs) {
      const int i = bus.find(name);
      if (i < 0 || bus.channel(i).kind != ChannelKind::kCommand) {
        if (s.shorthand)
          continue;
        fail("no actuator command '" + name +
             "' (commands: " + channelList(bus, ChannelKind::kCommand) + ")");
      }
      law.routes.emplace_back(0, i);
      const double l = bus.channel(i).limit;
      if (l > 0.0)
        limit = limit > 0.0 ? std::min(limit, l) : l;
    }
    if (law.routes.empty() && !s.shorthand)
      fail("it drives no actuator (give outputs)");
    try {
      law.controller->setOutputLimit(limit);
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
}

void ControlSystem::gather(Law& law, const SignalBus& bus) {
  for (std::size_t i = 0; i < law.inputs.size(); ++i)
    law.in[i] = bus.value(law.inputs[i]);
}

void ControlSystem::control(const StageContext& ctx) {
  SignalBus* bus = ctx.ship.bus;
  if (!bus)
    return;
  bus->clearCommands();
  for (Law& law : m_laws) {
    gather(law, *bus);
    const int ns = law.controller->stateCount();
    law.controller->compute(ctx.ship.t, law.in.data(), ctx.z.segment(law.stateOffset, ns),
                            law.out.data());
    for (const auto& [output, channel] : law.routes)
      bus->add(channel, law.out[static_cast<std::size_t>(output)]);
  }
}

void ControlSystem::evaluate(const StageContext& ctx, StageOutput& out) {
  const SignalBus* bus = ctx.ship.bus;
  if (!bus) {
    out.zDot.setZero();
    return;
  }
  for (Law& law : m_laws) {
    const int ns = law.controller->stateCount();
    if (ns == 0)
      continue;
    gather(law, *bus);
    law.controller->rates(ctx.ship.t, law.in.data(), ctx.z.segment(law.stateOffset, ns),
                          out.zDot.segment(law.stateOffset, ns));
  }
}

void ControlSystem::afterStep(const StageContext& ctx, double dt) {
  const SignalBus* bus = ctx.ship.bus;
  if (!bus)
    return;
  for (Law& law : m_laws) {
    gather(law, *bus);
    law.controller->sample(ctx.ship.t, law.in.data(), dt);
  }
  // The sampled laws' new outputs, for the actuators that advance after this model.
  control(ctx);
}

void ControlSystem::finish(const StageContext& /*ctx*/) {
  for (Law& law : m_laws)
    law.controller->finish();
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
  std::vector<double> in;
  for (const Law& law : m_laws) {
    in.assign(law.inputs.size(), 0.0);
    for (std::size_t i = 0; i < law.inputs.size(); ++i)
      in[i] = bus ? bus->value(law.inputs[i]) : 0.0;
    const int ns = law.controller->stateCount();
    law.controller->columns(ctx.ship.t, in.data(), ctx.z.segment(law.stateOffset, ns), values);
  }
}

void connectSignals(Model& m) {
  for (ModelSlot& slot : m.forces)
    slot.model->declareSignals(m.bus);
  for (ModelSlot& slot : m.forces)
    slot.model->bindSignals(m.bus);
}

}  // namespace seaway::dynamics
