#pragma once
// The registry of the control law types a case's `control` list takes (`type:` of an entry):
// each declares its case keys with their quantities, defaults and meanings, and parses its
// entry into the law's ControllerSpec (seaway/control/control_spec.h). Each type is its own file
// in core/src/case/ (law_feedback.cpp, law_autopilot.cpp, law_learning.cpp, law_pid.cpp,
// law_transfer_function.cpp, law_external.cpp), and one explicit list in
// core/src/case/case_control.cpp registers the built-ins. The case parser (the types and keys
// an entry may have, and the messages that list them), the studio's unit hints of a law's keys
// and the check of doc/case-file.md's control tables read it, and the model builder builds
// each law by its type (makeLaw), handing them to the run's control system. A new law type is
// its law class (a control::Controller), its type's file (keys, parse, make, the studio's
// entry) and its line in the list.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/case/components.h"
#include "seaway/control/control_spec.h"
#include "seaway/control/controller.h"

namespace seaway {

struct ControllerType {
  std::string type;                // the value of `type:`
  std::vector<ComponentKey> keys;  // besides `type` and `name`
  // Reads the type's own keys of an entry into the spec, its settings included (name and key
  // already set; `outputs` for the types whose outputs are commands, not a map of variables,
  // read too).
  std::function<void(const casefile::YamlReader&, const Case&, ControllerSpec&)> parse;
  // Builds the law of a spec of this type (heading: the autopilot's default course, rad;
  // casePath names the case in messages). Throws InputError for a law that cannot be built
  // (an FMU or plug-in that does not load).
  std::function<std::unique_ptr<control::Controller>(const ControllerSpec&, double heading,
                                                     const std::string& casePath)>
      make;
  // Whether `outputs` is a command or a list of them (false: a map of the law's variables).
  bool commandOutputs = true;
  // The studio's Control menu text ("Add &feedback law") and the entry it adds (a YAML flow
  // map) as the law numbered `index`, driving `command` (the case's first fin or rudder angle,
  // or its first command; empty when it has none). Empty: the studio offers no entry (a law
  // users bring needs its file).
  std::string menu;
  std::function<std::string(int index, const std::string& command)> entry;
  // The key names an entry may carry: "type", "name" and every key of `keys`.
  std::vector<std::string> keyNames() const;
};

// The registered types, in the order of the explicit list.
const std::vector<const ControllerType*>& controllerTypes();
const ControllerType* findControllerType(const std::string& type);
// The quantity of a key of a law type (none for an unknown type or key, or one that is not a
// number: a map, a list, a signal's name).
std::optional<Quantity> controllerKeyQuantity(const std::string& type, const std::string& key);
// The keys of an entry of the case's `sensors` list (control/sensor.h), which the parser, the
// studio's unit hints and the docs check read (noise and bias have the measured signal's
// quantity, known when the model is built: none here), and the quantity of one.
const std::vector<ComponentKey>& sensorKeys();
std::optional<Quantity> sensorKeyQuantity(const std::string& key);

// The law of a spec, built by its type (InputError naming the spec's key for a type that is not
// registered, or from the type's make).
std::unique_ptr<control::Controller> makeLaw(const ControllerSpec& spec, double heading,
                                             const std::string& casePath = {});

}  // namespace seaway
