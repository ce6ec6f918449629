// The `control` section (doc/case-file.md): a list of control laws, each with its inputs
// (signals) and outputs (actuator commands), or the shorthand map of the first versions
// (autopilot, roll_stabiliser: {mode, ...}) that writes the same laws. The shorthands of the
// devices section (a tank's pump gains, a moving mass's target and PID) are read with the
// devices (case_devices.cpp) and land in the same list.

#include <algorithm>
#include <string>

#include "case_sections.h"
#include "seaway/case/controller_types.h"
#include "seaway/control/external_law.h"
#include "seaway/control/transfer_function_law.h"
#include "seaway/error.h"
#include "seaway/system/ship_signals.h"

namespace seaway::casefile {
namespace {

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

// The learner's network keys (`network:` of a `learning` law and of the shorthand's
// roll_stabiliser).
const std::vector<ComponentKey>& networkKeys() {
  const std::optional<Quantity> none;
  const Quantity number = Quantity::kDimensionless;
  static const std::vector<ComponentKey> keys = {
      {"hidden", none, "tanh units per hidden layer, 1 to 4 layers", "[6]"},
      {"learning_rate", number, "per sample, on the normalised gradient", "0.05"},
      {"angle_weight", number, "of the roll angle against the rate in the cost", "0.2"},
      {"angle_scale", Quantity::kAngle, "normalisation of the roll angle", "5 deg"},
      {"rate_scale", Quantity::kAngularRate, "normalisation of the roll rate", "5 deg/s"},
      {"gradient_clip", number, "largest weight-step length per sample", "1"},
      {"initial_scale", number, "initial weights in +-scale / sqrt(fan-in)", "0.1"},
      {"seed", none, "of the initial weights", "1"},
      {"learn", none, "false: a trained network used as it is", "true"},
      {"weights_in", none, "a weights file to start from", "none"},
      {"weights_out", none, "where the weights are written at the end", "none"},
  };
  return keys;
}

// network: {hidden: [6], learning_rate, angle_weight, angle_scale, rate_scale, gradient_clip,
//           initial_scale, seed, learn, weights_in, weights_out}
void parseNetwork(const YamlReader& r, const std::string& folder, NeuralControllerSpec& n) {
  r.requireMap();
  r.allowKeys(keyNamesOf({}, networkKeys()));
  if (auto h = r.optional("hidden")) {
    if (!h->isSequence() || h->size() < 1 || h->size() > 4)
      throw h->error("expected a list of 1 to 4 layer sizes");
    n.hidden.clear();
    for (std::size_t i = 0; i < h->size(); ++i)
      n.hidden.push_back(h->at(i).integer(1, 256));
  }
  if (r.has("learning_rate"))
    n.learningRate = r["learning_rate"].nonNegative(Quantity::kDimensionless);
  if (r.has("angle_weight"))
    n.angleWeight = r["angle_weight"].nonNegative(Quantity::kDimensionless);
  if (r.has("angle_scale"))
    n.angleScale = r["angle_scale"].positive(Quantity::kAngle);
  if (r.has("rate_scale"))
    n.rateScale = r["rate_scale"].positive(Quantity::kAngularRate);
  if (r.has("gradient_clip"))
    n.gradientClip = r["gradient_clip"].positive(Quantity::kDimensionless);
  if (r.has("initial_scale"))
    n.initialScale = r["initial_scale"].nonNegative(Quantity::kDimensionless);
  if (r.has("seed"))
    n.seed = static_cast<std::uint32_t>(r["seed"].integer(0, 2147483647));
  if (r.has("learn"))
    n.learn = r["learn"].boolean();
  if (r.has("weights_in"))
    n.weightsIn = resolvePath(folder, r["weights_in"].text());
  if (r.has("weights_out"))
    n.weightsOut = resolvePath(folder, r["weights_out"].text());
}

void parseAutopilotKeys(const YamlReader& r, AutopilotSpec& s) {
  if (r.has("heading"))
    s.heading = r["heading"].quantity(Quantity::kAngle);
  if (r.has("kp"))
    s.kp = r["kp"].nonNegative(Quantity::kDimensionless);
  if (r.has("ki"))
    s.ki = r["ki"].nonNegative(Quantity::kDimensionless);
  if (r.has("kd"))
    s.kd = r["kd"].nonNegative(Quantity::kTime);
  if (r.has("integral_limit"))
    s.integralLimit = r["integral_limit"].nonNegative(Quantity::kAngle);
}

ControllerSpec entryAt(const YamlReader& r) {
  ControllerSpec s;
  s.key = r.path();
  s.line = r.line();
  return s;
}

// A law users bring: fmu {file, step, inputs, outputs, parameters, isolate} or plugin
// {library, ...}.
void parseExternal(const YamlReader& r, bool fmu, const Case& c, ControllerSpec& s) {
  s.type = fmu ? "fmu" : "plugin";
  auto x = std::make_shared<ExternalLawSettings>();
  x->file = resolvePath(c.folder, r[fmu ? "file" : "library"].text());
  s.samplePeriod = r["step"].positive(Quantity::kTime);
  if (r.has("isolate"))
    x->isolate = r["isolate"].boolean();
  if (auto in = r.optional("inputs")) {
    in->requireMap();
    for (const std::string& var : in->keys())
      x->inputMap.emplace_back(var, (*in)[var].text());
  }
  const YamlReader out = r["outputs"];
  out.requireMap();
  for (const std::string& var : out.keys())
    s.outputMap.emplace_back(var, parseOutputs(out[var]));
  if (s.outputMap.empty())
    throw out.error("map at least one output to a command ({variable: fin.angle})");
  if (auto p = r.optional("parameters")) {
    p->requireMap();
    for (const std::string& name : p->keys()) {
      const YamlReader v = (*p)[name];
      const std::string t = v.text();
      const double value = t == "true" ? 1.0 : (t == "false" ? 0.0 : gainValue(v));
      x->parameters.emplace_back(name, value);
    }
  }
  s.settings = x;
}

// ---- the registered law types ----

void parseFeedback(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "feedback";
  auto f = std::make_shared<FeedbackSettings>();
  f->gains = parseGains(r["gains"]);
  if (r.has("offset"))
    f->offset = gainValue(r["offset"]);
  s.settings = f;
  if (r.has("sample"))
    s.samplePeriod = r["sample"].positive(Quantity::kTime);
}

void parseAutopilot(const YamlReader& r, const Case& c, ControllerSpec& s) {
  s.type = "autopilot";
  auto a = std::make_shared<AutopilotSpec>();
  parseAutopilotKeys(r, *a);
  s.settings = a;
  if (s.outputs.empty())
    s.outputs = roleCommands(c.appendages, SurfaceRole::kRudder);
}

void parseLearning(const YamlReader& r, const Case& c, ControllerSpec& s) {
  s.type = "learning";
  auto n = std::make_shared<NeuralControllerSpec>();
  if (auto nw = r.optional("network"))
    parseNetwork(*nw, c.folder, *n);
  s.settings = n;
  if (s.outputs.empty())
    s.outputs = roleCommands(c.appendages, SurfaceRole::kFin);
}

void parsePid(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "pid";
  auto p = std::make_shared<PidSettings>();
  if (r.has("setpoint"))
    p->setpoint = parseGains(r["setpoint"]);
  p->setpointLimit = r.quantityOr("setpoint_limit", Quantity::kDimensionless, 0.0);
  if (p->setpointLimit < 0.0)
    throw r["setpoint_limit"].error("must not be negative");
  p->measured = r["measured"].text();
  if (r.has("measured_rate"))
    p->measuredRate = r["measured_rate"].text();
  p->kp = r.quantityOr("kp", Quantity::kDimensionless, 0.0);
  p->ki = r.quantityOr("ki", Quantity::kDimensionless, 0.0);
  p->kd = r.quantityOr("kd", Quantity::kDimensionless, 0.0);
  s.settings = p;
}

void parseTransferFunction(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "transfer_function";
  auto t = std::make_shared<TransferFunctionSettings>();
  t->input = parseGains(r["input"]);
  const auto coefficients = [&](const char* key) {
    const YamlReader list = r[key];
    if (!list.isSequence() || list.size() < 1)
      throw list.error("expected a list of coefficients in descending powers of s");
    std::vector<double> v;
    for (std::size_t i = 0; i < list.size(); ++i)
      v.push_back(list.at(i).quantity(Quantity::kDimensionless));
    return v;
  };
  t->numerator = coefficients("numerator");
  t->denominator = coefficients("denominator");
  if (t->denominator[0] == 0.0)
    throw r["denominator"].at(0).error("the leading coefficient must not be zero");
  if (t->denominator.size() > 21)
    throw r["denominator"].error("an order of at most 20");
  if (t->numerator.size() > t->denominator.size())
    throw r["numerator"].error("its degree must not exceed the denominator's (a proper G(s))");
  s.settings = t;
}

const ComponentKey kOutputsRequired{"outputs", std::nullopt,
                                    "the command or list of commands it writes", "required"};

// The keys of a law users bring (fmu: `file`, plugin: `library`).
std::vector<ComponentKey> externalKeys(const char* fileKey, const char* what) {
  return {{fileKey, std::nullopt, what, "required"},
          {"step", Quantity::kTime,
           "its communication step: evaluated at 0 and every step (a multiple of dt), held in "
           "between",
           "required"},
          {"inputs", std::nullopt, "map of its input variables to signals", "none"},
          {"outputs", std::nullopt, "map of its output variables to a command or a list of them",
           "required"},
          {"parameters", std::nullopt, "map of parameters set before initialisation (SI)", "none"},
          {"isolate", std::nullopt, "true: run it in a child process", "false"}};
}

const ControllerType& feedbackType() {
  static const ControllerType t{
      "feedback",
      {{"gains", std::nullopt,
        "{signal: gain, ...}: command unit per signal unit (seconds allowed on a rate)",
        "required"},
       {"offset", Quantity::kDimensionless, "added to the sum, in the command's unit", "0"},
       kOutputsRequired,
       {"sample", Quantity::kTime,
        "its communication step: evaluated at 0 and every sample (a multiple of dt), held in "
        "between",
        "0 (continuous)"}},
      parseFeedback,
      [](const ControllerSpec& s, double, const std::string&) {
        const FeedbackSettings& f = s.settingsAs<FeedbackSettings>();
        return std::make_unique<control::FeedbackLaw>(s.name, f.gains, f.offset, s.samplePeriod);
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &feedback law"),
      [](int index, const std::string& command) {
        return "{type: feedback, name: feedback" + std::to_string(index) +
               ", gains: {roll_rate: -1 s}, outputs: [" + command + "]}";
      }};
  return t;
}

const ControllerType& autopilotType() {
  static const ControllerType t{
      "autopilot",
      {{"heading", Quantity::kAngle, "the course to keep", "ship.heading"},
       {"kp", Quantity::kDimensionless, "rudder angle per heading error", "1"},
       {"ki", Quantity::kDimensionless, "of the error's integral (1/s)", "0"},
       {"kd", Quantity::kTime, "of the yaw rate", "10 s"},
       {"integral_limit", Quantity::kAngle, "bound of ki times the integral", "20 deg"},
       {"outputs", std::nullopt, "the commands it writes", "every rudder's .angle"}},
      parseAutopilot,
      [](const ControllerSpec& s, double heading, const std::string&) {
        return std::make_unique<control::AutopilotLaw>(s.name, s.settingsAs<AutopilotSpec>(),
                                                       heading);
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &autopilot"),
      [](int index, const std::string&) {
        return "{type: autopilot, name: autopilot" + std::to_string(index) + ", kp: 1, kd: 10 s}";
      }};
  return t;
}

const ControllerType& learningType() {
  static const ControllerType t{
      "learning",
      {{"network", std::nullopt, "the network and its learning (a map, doc/case-file.md)",
        "defaults"},
       {"outputs", std::nullopt, "the commands it writes", "every fin's .angle"}},
      parseLearning,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::LearningLaw>(s.name, s.settingsAs<NeuralControllerSpec>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &learning fin controller"),
      [](int index, const std::string&) {
        return "{type: learning, name: learning" + std::to_string(index) + "}";
      }};
  return t;
}

const ControllerType& pidType() {
  static const ControllerType t{
      "pid",
      {{"setpoint", std::nullopt, "{signal: gain, ...}: the set point as a sum of signals", "0"},
       {"setpoint_limit", Quantity::kDimensionless, "bound of the set point, its unit (0: none)",
        "0"},
       {"measured", std::nullopt, "the signal held at the set point", "required"},
       {"measured_rate", std::nullopt, "the signal of its rate, for the derivative term", "none"},
       {"kp", Quantity::kDimensionless, "of the error", "0"},
       {"ki", Quantity::kDimensionless, "of the error's integral", "0"},
       {"kd", Quantity::kDimensionless, "of the measured rate", "0"},
       kOutputsRequired},
      parsePid,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::PidLaw>(s.name, s.settingsAs<PidSettings>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &PID law"),
      [](int index, const std::string& command) {
        return "{type: pid, name: pid" + std::to_string(index) +
               ", setpoint: {roll: 0}, measured: roll, measured_rate: roll_rate, kp: 1, "
               "outputs: [" +
               command + "]}";
      }};
  return t;
}

const ControllerType& transferFunctionType() {
  static const ControllerType t{
      "transfer_function",
      {{"input", std::nullopt, "{signal: gain, ...}: u, the sum it filters (SI)", "required"},
       {"numerator", std::nullopt, "[b_0, ..., b_m]: G's numerator, descending powers of s",
        "required"},
       {"denominator", std::nullopt,
        "[a_0, ..., a_n]: G's denominator, descending powers of s (m <= n, a_0 != 0)", "required"},
       kOutputsRequired},
      parseTransferFunction,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::TransferFunctionLaw>(
            s.name, s.settingsAs<TransferFunctionSettings>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &transfer function law"),
      [](int index, const std::string& command) {
        return "{type: transfer_function, name: tf" + std::to_string(index) +
               ", input: {roll_rate: -1 s}, numerator: [1], denominator: [0.1, 1], outputs: [" +
               command + "]}";
      }};
  return t;
}

// A law users bring: an FMU (`file`) or a plug-in (`library`).
ControllerType externalType(bool fmu) {
  return {
      fmu ? "fmu" : "plugin",
      externalKeys(fmu ? "file" : "library",
                   fmu ? "the FMI 2.0 co-simulation FMU, against the case folder"
                       : "the shared library, against the case folder"),
      [fmu](const YamlReader& r, const Case& c, ControllerSpec& s) { parseExternal(r, fmu, c, s); },
      [fmu](const ControllerSpec& s, double, const std::string& casePath) {
        return control::makeExternalLaw(s, fmu, casePath);
      },
      false,
      {},  // no entry offered: it needs its file
      {}};
}

const ControllerType& fmuType() {
  static const ControllerType t = externalType(true);
  return t;
}

const ControllerType& pluginType() {
  static const ControllerType t = externalType(false);
  return t;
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
