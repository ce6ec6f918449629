#pragma once
// Builds a Model from a Case: loads the hull, derives the mass properties, finds the
// equilibrium in calm water, linearises the restoring forces, and registers the force models
// of the chosen hydrodynamic level.

#include <memory>
#include <string>
#include <vector>

#include "seaway/case/case.h"
#include "seaway/dynamics/model.h"
#include "seaway/hydro/wamit.h"

namespace seaway::dynamics {

struct BuiltModel {
  std::unique_ptr<Model> model;
  Vec6 equilibrium = Vec6::Zero();  // calm-water pose (x y z phi theta psi) at rest
  Mat6 restoring = Mat6::Zero();    // linearised hydrostatic + gravity stiffness at equilibrium
  double displacedVolume = 0.0;     // m3 at equilibrium
  Vec3 centreOfBuoyancy = Vec3::Zero();
  double gmt = 0.0;            // C44 / (rho g V)
  double gml = 0.0;            // C55 / (rho g V)
  double rollDampingB1 = 0.0;  // resolved linear roll damping, N m s
  double rollDampingB2 = 0.0;
  double rollDampingB3 = 0.0;
  double ikedaB44 = 0.0;              // Ikeda's equivalent linear estimate, when asked for
  std::vector<std::string> warnings;  // e.g. an Ikeda estimate outside its validity range
  // Undamped natural periods of heave, roll and pitch from (M_RB + A, C) (generalized
  // eigenproblem of the heave-roll-pitch block), s; 0 when that mode has no stiffness.
  Vec3 naturalPeriods = Vec3::Zero();
  // Frequency-dependent radiation (hydrodynamics.radiation), when the case asks for it: the
  // coefficients about the body origin at equilibrium, where they came from, and the
  // truncation of the impulse responses.
  std::shared_ptr<const hydro::CoefficientDatabase> coefficients;
  std::string coefficientsSource;
  double bemSeconds = 0.0;  // panel-method wall time (0 when read from a cache or files)
  double memoryDuration = 0.0;
};

// Throws InputError for inconsistent input (a hull that cannot float at the given loading).
BuiltModel buildModel(const Case& c);

// Generalized forces of calm-water pressure and gravity on the hull at a pose (for
// equilibrium and linearisation).
Vec6 calmWaterForce(const geometry::Mesh& hull, double rho, double g, double mass, const Vec3& cog,
                    const Vec6& pose);

}  // namespace seaway::dynamics
