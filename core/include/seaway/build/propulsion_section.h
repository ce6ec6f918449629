#pragma once
// The case's `propulsion` section (doc/case-file.md): the calm-water resistance (ITTC 1957 or a
// table) and the propeller's thrust (constant or open water), built into the resistance and
// thrust force model (forces/propulsion.h). Registered in core/src/build/sections.cpp
// (case/sections.h).

#include "seaway/build/section_builders.h"

namespace seaway::build {

const SectionBuilder& propulsionSection();

}  // namespace seaway::build
