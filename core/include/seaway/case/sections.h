#pragma once
// The registry of the case's force-model sections: a top-level map of the case that adds force
// models to the ship (`propulsion`: resistance and thrust; `green_water`: the water on deck). Each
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
namespace casefile {
class YamlReader;
}

// One parsed section of the case.
class SectionEntry {
 public:
  virtual ~SectionEntry() = default;
  std::string key;  // the section's key ("green_water"), for messages
  int line = 0;
  // Adds its force models to the model being built (the hull, the ship's mass, the water and
  // gravity are set), the ship floating at `equilibrium` (the calm-water pose, x y z phi theta
  // psi); errors name the case's file, this section's line and key.
  virtual void build(const Case& c, const Vec6& equilibrium, system::Model& m) const = 0;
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
