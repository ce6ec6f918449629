#pragma once
// The signal bus of a run: every measured quantity a controller may read (the ship's motions,
// the devices' coordinates) and every command an actuator takes (a fin or rudder angle, a tank
// pump's pressure, a moving mass's drive force), each a named channel holding one double.
//
// Channels are declared once when the model is built: sensors by the model that measures them,
// commands by the actuator that obeys them. During a run the simulator fills the sensors at each
// integrator stage, then the controllers write the commands (the sum of every controller that
// writes a channel: several laws may act on one actuator, e.g. the autopilot and rudder roll
// stabilisation on a rudder), then the actuators read them. Nothing allocates after the build.

#include <string>
#include <utility>
#include <vector>

namespace seaway::system {

enum class ChannelKind { kSensor, kCommand };

struct Channel {
  std::string name;  // "roll_rate", "fin.angle", "tank.pressure" (dotted: component.quantity)
  std::string unit;  // SI unit of the value, for messages and the studio ("rad/s", "Pa")
  ChannelKind kind = ChannelKind::kSensor;
  // Largest magnitude the actuator can follow (a servo's angle limit, a pump's pressure limit);
  // 0: none. Controllers with anti-windup saturate at it.
  double limit = 0.0;
};

class SignalBus {
 public:
  // Declares a channel and returns its index; a second declaration of a name returns the
  // first's index when kind and unit agree (two rudders of one name cannot exist), else -1.
  int declare(const std::string& name, const std::string& unit, ChannelKind kind,
              double limit = 0.0) {
    const int found = find(name);
    if (found >= 0) {
      const Channel& c = m_channels[static_cast<std::size_t>(found)];
      return c.kind == kind && c.unit == unit ? found : -1;
    }
    m_channels.push_back({name, unit, kind, limit});
    m_values.push_back(0.0);
    m_read.push_back(0);
    return static_cast<int>(m_channels.size()) - 1;
  }
  // find(), noting that a model reads the channel (when it binds its inputs): the simulator
  // computes a channel that costs work, the ship's accelerations, only where it is read.
  int subscribe(const std::string& name) const {
    const int i = find(name);
    if (i >= 0)
      m_read[static_cast<std::size_t>(i)] = 1;
    return i;
  }
  bool read(int i) const { return i >= 0 && m_read[static_cast<std::size_t>(i)] != 0; }
  // Index of a channel, -1 when there is none of that name.
  int find(const std::string& name) const {
    for (std::size_t i = 0; i < m_channels.size(); ++i)
      if (m_channels[i].name == name)
        return static_cast<int>(i);
    return -1;
  }
  int size() const { return static_cast<int>(m_channels.size()); }
  const Channel& channel(int i) const { return m_channels[static_cast<std::size_t>(i)]; }
  const std::vector<Channel>& channels() const { return m_channels; }

  double value(int i) const { return i >= 0 ? m_values[static_cast<std::size_t>(i)] : 0.0; }
  void set(int i, double v) { m_values[static_cast<std::size_t>(i)] = v; }
  void add(int i, double v) { m_values[static_cast<std::size_t>(i)] += v; }
  // Zeroes every command channel (the start of a control pass).
  void clearCommands() {
    for (std::size_t i = 0; i < m_channels.size(); ++i)
      if (m_channels[i].kind == ChannelKind::kCommand)
        m_values[i] = 0.0;
  }

 private:
  std::vector<Channel> m_channels;
  std::vector<double> m_values;
  mutable std::vector<char> m_read;  // subscribed by a reader
};

// The names of the channels of one kind, for messages ("known: roll, roll_rate, ...").
inline std::string channelList(const SignalBus& bus, ChannelKind kind) {
  std::string s;
  for (const Channel& c : bus.channels()) {
    if (c.kind != kind)
      continue;
    if (!s.empty())
      s += ", ";
    s += c.name;
  }
  return s.empty() ? "none" : s;
}

}  // namespace seaway::system
