#pragma once
// The keys of the case file's maps outside its typed lists (the entries of `devices`,
// `appendages`, `sensors` and the `control` list have their types' registries): the top level,
// `ship`, `waves`, `hydrodynamics`, `simulation`, `output`, the `control` shorthand and the
// force-model sections (`propulsion`, `green_water`, `damping`, `loads`: case/sections.h),
// each map with its keys' quantities, meanings and defaults. A map is named by its dotted path,
// an entry of a list by N ("loads.mass_items.N"); the top level is "". Each section's tables
// sit beside its parser (in core/src/case/, or in its section type's file pair), which takes
// the key names it allows from them; one explicit list in core/src/case/case_keys.cpp gathers
// them with the section types'. The studio's unit hints read them, and a test checks
// that doc/case-file.md documents every key in its section.

#include <optional>
#include <string>
#include <vector>

#include "seaway/case/components.h"

namespace seaway {

struct CaseMap {
  std::string path;  // "ship.hull", "green_water.freeing_ports.N"; "" the top level
  std::vector<ComponentKey> keys;
};

// Every registered map, in the order of the explicit list.
const std::vector<const CaseMap*>& caseMaps();
// The map at a path (list indices written N), or null.
const CaseMap* findCaseMap(const std::string& path);
// The key names of the map at path, for the parser's check of unknown keys; std::logic_error
// for a path that is not registered (a parser asking for a table that does not exist).
std::vector<std::string> caseMapKeyNames(const std::string& path);
// The quantity of the value at a case path ({"ship", "draft"}, {"loads", "mass_items", "2",
// "x", "1"}): the key's in its map, list indices read as N; an element of a list of numbers
// takes its list's key ({"ship", "gyradius", "1"}). None for a key that is not registered or
// not a number.
std::optional<Quantity> caseKeyQuantity(const std::vector<std::string>& path);

}  // namespace seaway
