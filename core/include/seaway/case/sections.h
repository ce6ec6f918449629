#pragma once
// The registry of the case's force-model sections: a top-level map of the case that adds force
// models to the ship (`propulsion`: resistance and thrust; `green_water`: the water on deck;
// `damping`: the viscous roll damping; `loads`: the hull-girder loads at stations). Each section
// type is one file pair (core/include/seaway/build/, core/src/build/) holding its case keys with
// their quantities, meanings and defaults, its parser and its builder (build/section_builders.h:
// the builder belongs to the build layer, the parsed entry to the case); the force models it
// builds draw themselves into the scene (system/force_model.h, ForceModel::draw). One explicit
// list in core/src/build/sections.cpp registers the built-ins. The case parser, the model
// builder and the case's key tables (case/case_keys.h: the parser's check of unknown keys, the
// studio's unit hints, the test that doc/case-file.md documents every key) read it, so adding a
// section edits no other file.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seaway/case/case_keys.h"

namespace seaway {

namespace casefile {
class YamlReader;
}

// One parsed section of the case: its type's settings (a subclass in the type's file pair).
class SectionEntry {
 public:
  virtual ~SectionEntry() = default;
  std::string key;  // the section's key ("green_water"), for messages
  int line = 0;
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
