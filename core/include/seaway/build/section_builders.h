#pragma once
// The builders of the case's force-model sections (case/sections.h), one per registered section
// type, in its file pair; the list in core/src/build/sections.cpp.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/case/sections.h"

namespace seaway::build {

struct SectionBuilder {
  const SectionType* type = nullptr;
  // Adds the models of a parsed entry of this type to the model being built: the hull, the
  // rigid body and the hydrodynamic, radiation, appendage and device models are in place, and
  // what the builder has found (the equilibrium, the restoring, the mass matrix with the added
  // mass, the natural periods, the radiation coefficients) is in `built`. Errors name the case's
  // file and the entry's line and key.
  std::function<void(const SectionEntry& entry, const Case& c, BuiltModel& built)> build;
};

// The case's entry of section type T (its SectionEntry subclass), or null.
template <class T>
const T* findSection(const Case& c) {
  for (const auto& entry : c.sections)
    if (const auto* s = dynamic_cast<const T*>(entry.get()))
      return s;
  return nullptr;
}

// Puts a section entry into the case: in place of the case's entry of the same key, else where
// the registry's order puts it (for a program that sets a section's settings itself).
void placeSection(Case& c, std::shared_ptr<const SectionEntry> entry);

// The registered section builders, in the order the model builder adds their models.
const std::vector<const SectionBuilder*>& sectionBuilders();
const SectionBuilder* findSectionBuilder(const std::string& key);

}  // namespace seaway::build
