// The registry of the case's force-model sections (case/sections.h, build/section_builders.h):
// one explicit list of the built-ins.

#include "seaway/case/sections.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "seaway/build/green_water_section.h"
#include "seaway/build/loads_section.h"
#include "seaway/build/propulsion_section.h"
#include "seaway/build/roll_damping_section.h"
#include "seaway/build/section_builders.h"
#include "seaway/case/case.h"

namespace seaway {

namespace build {

const std::vector<const SectionBuilder*>& sectionBuilders() {
  static const std::vector<const SectionBuilder*> builders = {
      &propulsionSection(),
      &greenWaterSection(),
      &rollDampingSection(),
      &loadsSection(),
  };
  return builders;
}

const SectionBuilder* findSectionBuilder(const std::string& key) {
  for (const SectionBuilder* b : sectionBuilders())
    if (b->type->key == key)
      return b;
  return nullptr;
}

void placeSection(Case& c, std::shared_ptr<const SectionEntry> entry) {
  for (auto& e : c.sections) {
    if (e->key == entry->key) {
      e = std::move(entry);
      return;
    }
  }
  const std::vector<const SectionType*>& types = sectionTypes();
  auto rank = [&](const std::string& key) {
    return std::find_if(types.begin(), types.end(),
                        [&](const SectionType* t) { return t->key == key; }) -
           types.begin();
  };
  const auto mine = rank(entry->key);
  auto at = std::find_if(c.sections.begin(), c.sections.end(),
                         [&](const auto& e) { return rank(e->key) > mine; });
  c.sections.insert(at, std::move(entry));
}

}  // namespace build

const std::vector<const SectionType*>& sectionTypes() {
  static const std::vector<const SectionType*> types = [] {
    std::vector<const SectionType*> out;
    for (const build::SectionBuilder* b : build::sectionBuilders())
      out.push_back(b->type);
    return out;
  }();
  return types;
}

const SectionType* findSectionType(const std::string& key) {
  for (const SectionType* t : sectionTypes())
    if (t->key == key)
      return t;
  return nullptr;
}

}  // namespace seaway
