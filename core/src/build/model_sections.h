#pragma once
// Model-building steps that belong to the appendage and device models: each adds the force
// models of its case section to the built model (after the hull, waves and mass properties are
// known: built.model, built.equilibrium, built.restoring are filled in).

#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/dynamics/control_system.h"

namespace seaway::build {

using dynamics::connectSignals;
using dynamics::ControlSystem;
using system::RigidBody;

// Frequency-dependent radiation: the coefficient database (panel method with its cache, or
// WAMIT files) for the hull at equilibrium (core/src/build/radiation_build.cpp). Fills
// built.coefficients; call after the equilibrium is known.
void loadRadiationCoefficients(const Case& c, BuiltModel& built);
// The impulse-response memory and, with waves, the linear scattering force.
void addRadiationModels(const Case& c, BuiltModel& built);

// Appendages and controllers (core/src/build/appendage_build.cpp).
void addAppendageModels(const Case& c, BuiltModel& built);

}  // namespace seaway::build
