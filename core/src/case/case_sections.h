#pragma once
// Parsers of the case sections that belong to the appendage and device models. Each reads its
// own top-level keys of the case (absent keys leave the defaults).

#include <algorithm>
#include <string>
#include <vector>

#include "seaway/case/case.h"
#include "seaway/case/case_keys.h"
#include "yaml_reader.h"

namespace seaway::casefile {

// Whether a part of a case path is an index into a list ("2" of "loads.mass_items.2.x").
inline bool isListIndex(const std::string& part) {
  return !part.empty() &&
         std::all_of(part.begin(), part.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

// `appendages` (core/src/case/case_appendages.cpp).
void parseAppendages(const YamlReader& root, Case& c);
// `sensors` (core/src/case/case_control.cpp).
void parseSensors(const YamlReader& root, Case& c);
// `devices` (core/src/case/case_devices.cpp): each entry parsed by its registered type.
void parseDevices(const YamlReader& root, Case& c);
// For the devices' parsers: the gains {angle_gain, rate_gain} of a roll feedback (bare SI
// numbers, the weights of roll and roll_rate), and a law written by a device's shorthand (a
// tank's pump gains, a moving mass's PID; type: the name of a registered law type).
SignalGains rollFeedback(const YamlReader& r);
ControllerSpec shorthandLaw(const YamlReader& r, const std::string& name, const char* type);
// After the appendages (the default outputs of a law are the rudders or the fins).
void parseControl(const YamlReader& root, Case& c);

// The tables of the case's maps (case/case_keys.h), each beside the parser that reads its keys:
// the top level, ship, hydrodynamics, simulation and output (case.cpp), waves
// (case_waves.cpp), the control shorthand and the learner's network (case_control.cpp,
// law_learning.cpp); the force-model sections' tables (propulsion, green_water, damping, loads)
// are their types' (case/sections.h).
const std::vector<CaseMap>& mainCaseMaps();
const std::vector<CaseMap>& waveCaseMaps();
const std::vector<CaseMap>& controlCaseMaps();

}  // namespace seaway::casefile
