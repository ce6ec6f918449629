#pragma once
// The case's `green_water` section (doc/case-file.md, doc/green-water.md): the deck (its plane,
// extent and camber, from the hull unless given), its grid, the bulwark, a breakwater, the
// freeing ports and the weir coefficients, built into the green-water force model
// (forces/green_water.h), which draws the water on deck. Absent: no water on deck is modelled.
// Registered in core/src/build/sections.cpp (case/sections.h).

#include "seaway/build/section_builders.h"

namespace seaway::build {

const SectionBuilder& greenWaterSection();

}  // namespace seaway::build
