// The `control` section (doc/case-file.md): a list of control laws, each with its inputs
// (signals) and outputs (actuator commands), or the shorthand map of the first versions
// (autopilot, roll_stabiliser: {mode, ...}) that writes the same laws; the registry of the law
// types (each type in its own file, law_*.cpp, declared in law_types.h) and the sensors. The
// shorthands of the devices section (a tank's pump gains, a moving mass's target and PID) are read
// with the devices (case_devices.cpp) and land in the same list.

#include <algorithm>
#include <string>

#include "law_types.h"
#include "seaway/case/controller_types.h"
#include "seaway/error.h"
#include "seaway/system/ship_signals.h"

namespace seaway::casefile {

// A gain of a weighted sum: a bare SI number, or seconds (a gain on a rate: "4 s").
double gainValue(const YamlReader& r) {
  try {
    return r.quantity(Quantity::kDimensionless);
  } catch (const InputError&) {
    return r.quantity(Quantity::kTime);
  }
}

// {signal: gain, ...} in the order written.
SignalGains parseGains(const YamlReader& r) {
  r.requireMap();
  SignalGains g;
  for (const std::string& k : r.keys())
    g.emplace_back(k, gainValue(r[k]));
  return g;
}

// The command channels of every appendage of a role (fins: the ones with a servo).
std::vector<std::string> roleCommands(const AppendagesSpec& a, SurfaceRole role) {
  std::vector<std::string> out;
  for (const LiftingSurfaceSpec& s : a.surfaces) {
    if (s.role == role)
      out.push_back(surfaceCommand(s));
  }
  return out;
}

std::vector<std::string> parseOutputs(const YamlReader& r) {
  if (r.isScalar())
    return {r.text()};
  if (!r.isSequence() || r.size() < 1)
    throw r.error("expected a command channel or a list of them (e.g. [fin.angle])");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < r.size(); ++i)
    out.push_back(r.at(i).text());
  return out;
}

const ComponentKey& outputsRequiredKey() {
  static const ComponentKey key{"outputs", std::nullopt,
                                "the command or list of commands it writes", "required"};
  return key;
}

namespace {

ControllerSpec entryAt(const YamlReader& r) {
  ControllerSpec s;
  s.key = r.path();
  s.line = r.line();
  return s;
}

// One entry of the list form.
ControllerSpec parseLaw(const YamlReader& r, std::size_t index, const Case& c,
                        const std::vector<ControllerSpec>& before) {
  r.requireMap();
  ControllerSpec s = entryAt(r);
  std::vector<std::string> names;
  for (const ControllerType* t : controllerTypes())
    names.push_back(t->type);
  const ControllerType& type = *controllerTypes()[std::size_t(r["type"].choice(names))];
  r.allowKeys(type.keyNames());
  // Default name: the type (the first law of a type keeps the columns it always had, e.g.
  // heading_error_deg), then the type and the index.
  s.name = r.textOr("name", type.type);
  bool taken = false;
  for (const ControllerSpec& other : before)
    taken = taken || other.name == s.name;
  if (taken && !r.has("name"))
    s.name += std::to_string(index);
  if (!type.commandOutputs) {
    type.parse(r, c, s);
    return s;
  }
  if (r.has("outputs"))
    s.outputs = parseOutputs(r["outputs"]);
  type.parse(r, c, s);
  if (s.outputs.empty())
    throw r.error("controller '" + s.name + "' needs outputs (the commands it writes)");
  return s;
}

// The shorthand map: autopilot: {...}, roll_stabiliser: {mode, fin_gain, force_gain,
// rudder_gain, network}.
void parseShorthand(const YamlReader& r, Case& c) {
  r.allowKeys(caseMapKeyNames("control"));
  AppendagesSpec& a = c.appendages;
  bool needsRudder = false;
  if (auto ap = r.optional("autopilot")) {
    ap->allowKeys(caseMapKeyNames("control.autopilot"));
    ControllerSpec s = entryAt(*ap);
    s.type = "autopilot";
    s.name = "autopilot";
    auto autopilot = std::make_shared<AutopilotSpec>();
    parseAutopilotKeys(*ap, *autopilot);
    s.settings = autopilot;
    if (!ap->has("enabled") || (*ap)["enabled"].boolean()) {
      s.outputs = roleCommands(a, SurfaceRole::kRudder);
      c.control.controllers.push_back(s);
      needsRudder = true;
    }
  }
  if (auto st = r.optional("roll_stabiliser")) {
    st->allowKeys(caseMapKeyNames("control.roll_stabiliser"));
    enum Mode { kNoFins, kFixedFins, kActiveFins, kForceFins, kRudder, kLearning };
    int mode = kFixedFins;
    if (st->has("mode"))
      mode = (*st)["mode"].choice(
          {"no_fins", "fixed_fins", "active_fins", "force_fins", "rudder", "learning"});
    // Every key is read in any mode, so one case can switch modes with --set.
    NeuralControllerSpec neural;
    if (auto nw = st->optional("network"))
      parseNetwork(*nw, c.folder, neural);
    const double finGain =
        st->has("fin_gain") ? (*st)["fin_gain"].nonNegative(Quantity::kTime) : 0.0;
    const double forceGain =
        st->has("force_gain") ? (*st)["force_gain"].nonNegative(Quantity::kDimensionless) : 0.0;
    const double rudderGain =
        st->has("rudder_gain") ? (*st)["rudder_gain"].nonNegative(Quantity::kTime) : 0.0;
    ControllerSpec s = entryAt(*st);
    s.shorthand = true;
    s.name = "roll_stabiliser";
    if (mode == kNoFins || mode == kRudder) {
      // The fins are taken off the ship.
      a.surfaces.erase(
          std::remove_if(a.surfaces.begin(), a.surfaces.end(),
                         [](const LiftingSurfaceSpec& f) { return f.role == SurfaceRole::kFin; }),
          a.surfaces.end());
    }
    if (mode == kForceFins) {
      for (LiftingSurfaceSpec& f : a.surfaces)
        if (f.role == SurfaceRole::kFin)
          f.model = LiftModelKind::kIdealForce;
    }
    // The laws of the paper's sections 3.3 to 3.5: delta_c = -K p on the fins, F = -K p per
    // force-specified fin, delta_c += -K p on the rudder, the learner on the fins.
    if (mode == kActiveFins || mode == kForceFins || mode == kRudder) {
      const double gain =
          mode == kActiveFins ? finGain : (mode == kForceFins ? forceGain : rudderGain);
      s.type = "feedback";
      auto f = std::make_shared<FeedbackSettings>();
      f->gains = {{"roll_rate", -gain}};
      s.settings = f;
      s.outputs = roleCommands(a, mode == kRudder ? SurfaceRole::kRudder : SurfaceRole::kFin);
      needsRudder = needsRudder || mode == kRudder;
      c.control.controllers.push_back(s);
    } else if (mode == kLearning) {
      s.type = "learning";
      s.name = "learning";
      s.shorthand = false;
      s.settings = std::make_shared<NeuralControllerSpec>(neural);
      s.outputs = roleCommands(a, SurfaceRole::kFin);
      if (s.outputs.empty())
        throw st->error("the learning fin controller needs at least one fin (role: fin)");
      c.control.controllers.push_back(s);
    }
  }
  if (needsRudder && roleCommands(a, SurfaceRole::kRudder).empty())
    throw r.error("the autopilot and rudder roll stabilisation need a rudder");
}

}  // namespace

void parseControl(const YamlReader& root, Case& c) {
  if (!root.has("control"))
    return;
  const YamlReader r = root["control"];
  if (r.isMap()) {
    parseShorthand(r, c);
    return;
  }
  if (!r.isSequence())
    throw r.error("expected a list of controllers (or the map of autopilot and roll_stabiliser)");
  std::vector<ControllerSpec> laws;
  for (std::size_t i = 0; i < r.size(); ++i) {
    laws.push_back(parseLaw(r.at(i), i, c, laws));
    for (std::size_t j = 0; j + 1 < laws.size(); ++j)
      if (laws[j].name == laws.back().name)
        throw r.at(i).error("controller names must be unique ('" + laws[j].name + "' twice)");
  }
  c.control.controllers.insert(c.control.controllers.begin(), laws.begin(), laws.end());
}

void parseSensors(const YamlReader& root, Case& c) {
  if (!root.has("sensors"))
    return;
  const YamlReader list = root["sensors"];
  if (!list.isSequence())
    throw list.error("expected a list of sensors");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlReader r = list.at(i);
    r.requireMap();
    r.allowKeys(keyNamesOf({}, sensorKeys()));
    SensorSpec s;
    s.name = r["name"].text();
    if (s.name.empty())
      throw r["name"].error("a sensor needs a name (the channel its reading is published as)");
    s.key = r.path();
    s.line = r.line();
    s.signal = r["signal"].text();
    if (r.has("lag"))
      s.lag = r["lag"].nonNegative(Quantity::kTime);
    // Noise and bias are in the signal's quantity, which its model declares with its unit on
    // the bus: they are read when the sensor is built.
    if (r.has("noise")) {
      s.noise = r["noise"].text();
      s.noiseLine = r["noise"].line();
    }
    if (r.has("noise_period"))
      s.noisePeriod = r["noise_period"].positive(Quantity::kTime);
    if (r.has("bias")) {
      s.bias = r["bias"].text();
      s.biasLine = r["bias"].line();
    }
    if (r.has("period"))
      s.period = r["period"].positive(Quantity::kTime);
    if (r.has("seed"))
      s.seed = static_cast<std::uint64_t>(r["seed"].integer(0, 2147483647));
    if (r.has("at")) {
      if (system::linearAccelerationAxis(s.signal) < 0)
        throw r["at"].error(
            "a point is for surge_, sway_ or heave_acceleration (an accelerometer "
            "on the hull), not for '" +
            s.signal + "'");
      s.at = r["at"].vec3(Quantity::kLength);
    }
    for (const char* key : {"axes", "specific_force"})
      if (r.has(key) && system::linearAccelerationAxis(s.signal) < 0)
        throw r[key].error(std::string(key) +
                           " is for surge_, sway_ or heave_acceleration (an accelerometer), not "
                           "for '" +
                           s.signal + "'");
    if (r.has("axes"))
      s.earthAxes = r["axes"].choice({"body", "earth"}) == 1;
    if (r.has("specific_force"))
      s.specificForce = r["specific_force"].boolean();
    for (const SensorSpec& other : c.control.sensors)
      if (other.name == s.name)
        throw r["name"].error("sensor names must be unique ('" + s.name + "' twice)");
    c.control.sensors.push_back(s);
  }
}

// The shorthand map's tables and the learner's network (case/case_keys.h).
const std::vector<CaseMap>& controlCaseMaps() {
  static const std::vector<CaseMap> maps = [] {
    const std::optional<Quantity> none;
    // The shorthand autopilot takes the autopilot law's keys but its outputs (every rudder).
    std::vector<ComponentKey> autopilot = {
        {"enabled", none, "false: the autopilot is off", "true"}};
    for (const ComponentKey& k : autopilotType().keys)
      if (k.name != "outputs")
        autopilot.push_back(k);
    return std::vector<CaseMap>{
        {"control",
         {{"autopilot", none, "the course autopilot on every rudder (a map)", "none"},
          {"roll_stabiliser", none, "the paper's roll stabilisers (a map)", "none"}}},
        {"control.autopilot", autopilot},
        {"control.roll_stabiliser",
         {{"mode", none, "no_fins, fixed_fins, active_fins, force_fins, rudder or learning",
           "fixed_fins"},
          {"fin_gain", Quantity::kTime, "K of the fins' -K p (active_fins)", "0"},
          {"force_gain", none, "K of each fin's force -K p, N s (force_fins)", "0"},
          {"rudder_gain", Quantity::kTime, "K of the rudder's -K p (rudder)", "0"},
          {"network", none, "the learner (learning; a map)", "defaults"}}},
        {"control.roll_stabiliser.network", networkKeys()},
        {"control.N.network", networkKeys()},
    };
  }();
  return maps;
}

}  // namespace seaway::casefile

namespace seaway {

const std::vector<const ControllerType*>& controllerTypes() {
  static const std::vector<const ControllerType*> types = {
      &casefile::feedbackType(), &casefile::autopilotType(),        &casefile::learningType(),
      &casefile::pidType(),      &casefile::transferFunctionType(), &casefile::fmuType(),
      &casefile::pluginType(),
  };
  return types;
}

std::vector<std::string> ControllerType::keyNames() const {
  return keyNamesOf({"type", "name"}, keys);
}

const ControllerType* findControllerType(const std::string& type) {
  return findType(controllerTypes(), type);
}

std::optional<Quantity> controllerKeyQuantity(const std::string& type, const std::string& key) {
  if (const ControllerType* t = findControllerType(type))
    return keyQuantity(t->keys, key);
  return std::nullopt;
}

const std::vector<ComponentKey>& sensorKeys() {
  static const std::vector<ComponentKey> keys = {
      {"name", std::nullopt, "the channel its reading is published as", "required"},
      {"signal", std::nullopt, "what it measures", "required"},
      {"lag", Quantity::kTime, "the first-order lag's time constant", "0 (none)"},
      {"noise", std::nullopt, "standard deviation, in the signal's quantity", "0"},
      {"noise_period", Quantity::kTime, "each noise value held this long", "period"},
      {"bias", std::nullopt, "a constant offset, in the signal's quantity", "0"},
      {"period", Quantity::kTime, "its sampling period", "the time step"},
      {"seed", std::nullopt, "of its noise generator", "1"},
      {"at", Quantity::kLength, "the point of the hull an accelerometer reads", "the body origin"},
      {"axes", std::nullopt, "body or earth: the axes of an accelerometer's components", "body"},
      {"specific_force", std::nullopt, "true: an accelerometer reads a - g", "false"},
  };
  return keys;
}

std::optional<Quantity> sensorKeyQuantity(const std::string& key) {
  return keyQuantity(sensorKeys(), key);
}

std::unique_ptr<control::Controller> makeLaw(const ControllerSpec& spec, double heading,
                                             const std::string& casePath) {
  const ControllerType* t = findControllerType(spec.type);
  if (!t || !t->make)
    throw InputError("controller '" + spec.name + "': no law type '" + spec.type + "'", casePath,
                     spec.line, spec.key);
  return t->make(spec, heading, casePath);
}

}  // namespace seaway
