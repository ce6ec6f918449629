#pragma once
// Model-building steps that belong to the appendage and device models: each adds the force
// models of its case section to the built model (after the hull, waves and mass properties are
// known: built.model, built.equilibrium, built.restoring are filled in).

#include "seaway/case/case.h"
#include "seaway/dynamics/build.h"

namespace seaway::dynamics {

// Frequency-dependent radiation: the coefficient database (panel method with its cache, or
// WAMIT files) for the hull at equilibrium (core/src/hydro/radiation_build.cpp). Fills
// built.coefficients; call after the equilibrium is known.
void loadRadiationCoefficients(const Case& c, BuiltModel& built);
// The impulse-response memory and, with waves, the linear scattering force.
void addRadiationModels(const Case& c, BuiltModel& built);

// Appendages, propulsion and controllers (core/src/forces/appendage_build.cpp).
void addAppendageModels(const Case& c, BuiltModel& built);
// Water on deck (core/src/forces/green_water_build.cpp).
void addGreenWaterModel(const Case& c, BuiltModel& built);

}  // namespace seaway::dynamics
