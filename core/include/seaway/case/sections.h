#pragma once
// The registry of the case's force-model sections: a top-level map of the case that adds force
// models to the ship (`propulsion`: resistance and thrust; `green_water`: the water on deck;
// `damping`: the viscous roll damping). Each
// section type is one file pair (core/include/seaway/build/, core/src/build/) holding its case keys
// with their quantities, meanings and defaults, its parser and its builder; the force models it
// builds draw themselves into the scene (system/force_model.h, ForceModel::draw). One explicit list
// in core/src/build/sections.cpp registers the built-ins. The case parser, the model builder and
// the case's key tables (case/case_keys.h: the parser's check of unknown keys, the studio's unit
// hints, the test that doc/case-file.md documents every key) read it, so adding a section edits
// no other file.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seaway/case/case_keys.h"
#include "seaway/frames.h"

namespace seaway {

struct Case;
namespace system {
struct Model;
}
namespace hydro {
struct CoefficientDatabase;
}
namespace casefile {
class YamlReader;
}

// What the model builder has found when it builds the sections' force models.
struct SectionBuild {
  Vec6 equilibrium = Vec6::Zero();  // the calm-water pose at rest (x y z phi theta psi)
  Mat6 restoring = Mat6::Zero();    // the linearised hydrostatic and gravity stiffness there
  // M_RB plus the added mass about the body origin (A_inf off the diagonal, A_ii at each mode's
  // natural frequency, with frequency-dependent coefficients).
  Mat6 massMatrix = Mat6::Zero();
  Vec3 naturalPeriods = Vec3::Zero();  // heave, roll, pitch (s; 0 without stiffness)
  // The frequency-dependent coefficients of hydrodynamics.radiation; null without them.
  std::shared_ptr<const hydro::CoefficientDatabase> coefficients;
  std::vector<std::string>* warnings = nullptr;  // the build's warnings, to add to
};

// One parsed section of the case.
class SectionEntry {
 public:
  virtual ~SectionEntry() = default;
  std::string key;  // the section's key ("green_water"), for messages
  int line = 0;
  // Adds its force models to the model being built (the hull, the ship's mass, the water and
  // gravity are set, and the hydrodynamic, radiation, appendage and device models added), with
  // what the builder has found (`at`: the equilibrium, the restoring, the mass matrix); errors
  // name the case's file, this section's line and key.
  virtual void build(const Case& c, const SectionBuild& at, system::Model& m) const = 0;
};

struct SectionType {
  std::string key;      // its top-level key in the case
  std::string meaning;  // one line for the top level's table ("water on deck (a map)")
  // Its maps: the section itself (path `key`), then the maps inside it ("green_water.deck").
  std::vector<CaseMap> maps;
  // Parses the section (the map at `key`). Throws InputError naming the file, line and key.
  std::function<std::shared_ptr<const SectionEntry>(const casefile::YamlReader&)> parse;
};

// The registered section types, in the order the model builder adds their models.
const std::vector<const SectionType*>& sectionTypes();
const SectionType* findSectionType(const std::string& key);

}  // namespace seaway
