// The registry of the case's force-model sections (case/sections.h): one explicit list of the
// built-ins.

#include "seaway/case/sections.h"

#include "seaway/build/green_water_section.h"
#include "seaway/build/propulsion_section.h"
#include "seaway/build/roll_damping_section.h"

namespace seaway {

const std::vector<const SectionType*>& sectionTypes() {
  static const std::vector<const SectionType*> types = {
      &build::propulsionSection(),
      &build::greenWaterSection(),
      &build::rollDampingSection(),
  };
  return types;
}

const SectionType* findSectionType(const std::string& key) {
  for (const SectionType* t : sectionTypes())
    if (t->key == key)
      return t;
  return nullptr;
}

}  // namespace seaway
