#pragma once
// The registered control law types (case/controller_types.h), each in its own file beside the
// others: law_feedback.cpp, law_autopilot.cpp, law_learning.cpp, law_pid.cpp,
// law_transfer_function.cpp, law_external.cpp (FMUs and plug-ins); the list that registers them
// and the parsing every type shares are in case_control.cpp. A new law type is its law class
// (control/), its file here with its keys, parser, builder and the studio's entry, and its line
// in the list.

#include <string>
#include <vector>

#include "case_sections.h"
#include "seaway/case/controller_types.h"
#include "seaway/control/autopilot.h"
#include "seaway/control/neural_controller.h"

namespace seaway::casefile {

// What the types share (case_control.cpp): a gain of a weighted sum (a bare SI number or
// seconds), {signal: gain, ...} in the order written, the command channels of every appendage of
// a role, a law's `outputs` (one command or a list), and the `outputs` key of the types that
// require it.
double gainValue(const YamlReader& r);
SignalGains parseGains(const YamlReader& r);
std::vector<std::string> roleCommands(const AppendagesSpec& a, SurfaceRole role);
std::vector<std::string> parseOutputs(const YamlReader& r);
const ComponentKey& outputsRequiredKey();

// The learner's `network` map and its keys (law_learning.cpp; the shorthand's roll_stabiliser
// takes it too), and the autopilot's gains (law_autopilot.cpp; its shorthand too).
const std::vector<ComponentKey>& networkKeys();
void parseNetwork(const YamlReader& r, const std::string& folder, NeuralControllerSpec& n);
void parseAutopilotKeys(const YamlReader& r, AutopilotSpec& s);

const ControllerType& feedbackType();
const ControllerType& autopilotType();
const ControllerType& learningType();
const ControllerType& pidType();
const ControllerType& transferFunctionType();
const ControllerType& fmuType();
const ControllerType& pluginType();

}  // namespace seaway::casefile
