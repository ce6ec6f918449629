#pragma once
// Builds a Model from a Case: loads the hull, derives the mass properties, finds the
// equilibrium in calm water, linearises the restoring forces, and registers the force models
// of the chosen hydrodynamic level.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/case/case.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/wamit.h"
#include "seaway/system/model.h"

namespace seaway::build {

using system::Model;

struct BuiltModel {
  std::unique_ptr<Model> model;
  Vec6 equilibrium = Vec6::Zero();  // calm-water pose (x y z phi theta psi) at rest
  Mat6 restoring = Mat6::Zero();    // linearised hydrostatic + gravity stiffness at equilibrium
  // M_RB plus the added mass about the body origin: the case's constant, and with
  // frequency-dependent coefficients A_inf off the diagonal and A_ii at each mode's natural
  // frequency (the mass matrix of the natural periods and of a fraction of critical damping).
  Mat6 massMatrix = Mat6::Zero();
  double displacedVolume = 0.0;  // m3 at equilibrium
  Vec3 centreOfBuoyancy = Vec3::Zero();
  double gmt = 0.0;  // C44 / (rho g V)
  double gml = 0.0;  // C55 / (rho g V)
  // The viscous roll damping the model was built with, its terms and Ikeda's estimate: the
  // `damping` section's (build/roll_damping_section.h: rollDamping, equivalentRollDamping).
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

// The panel-method problem of a case with hydrodynamics.radiation: bem, as the model builder
// solves it: the hull at its calm-water equilibrium cut at z = 0 (the panel method's axes:
// earth-aligned, z = 0 the free surface, the body origin at the reference point), the
// frequencies and headings of hydrodynamics.radiation, and the options.
struct CaseBemProblem {
  geometry::Mesh wetted;
  std::vector<double> omegas;    // rad/s
  std::vector<double> headings;  // rad
  hydro::BemOptions options;
  Mat3 bodyAxes = Mat3::Identity();  // body axes into the panel method's (equilibrium heel, trim)
};
CaseBemProblem caseBemProblem(const Case& c, const BuiltModel& built);

// The signals and the commands a case's laws may name, from the case alone (no model built:
// for the studio's choices): the ship's sensors, each device's, each actuator's command
// (core/src/build/case_signals.cpp).
std::vector<std::string> caseSignals(const Case& c);
std::vector<std::string> caseCommands(const Case& c);

// The case's hull in the body frame (a mesh file with its mapping, or a generator with the
// case's panel count); InputError naming the case file and the hull's key.
geometry::Mesh caseHull(const Case& c);

// The case's ship mass and centre of gravity as the model is built with them: the hull upright
// at the case's draft (the design draft by default) gives the displaced volume and the centre
// of buoyancy; the mass defaults to the displacement, the LCG to the LCB (no trim). InputError
// (ship.draft) for a draft that immerses nothing or all of the hull.
struct CaseMass {
  double mass = 0.0;  // kg
  Vec3 cog = Vec3::Zero();
  double draft = 0.0;   // m from the baseline
  double volume = 0.0;  // m3 at that draft, upright
  Vec3 centreOfBuoyancy = Vec3::Zero();
};
CaseMass caseMass(const Case& c, const geometry::Mesh& hull);

// Generalized forces of calm-water pressure and gravity on the hull at a pose (for
// equilibrium and linearisation).
Vec6 calmWaterForce(const geometry::Mesh& hull, double rho, double g, double mass, const Vec3& cog,
                    const Vec6& pose);

}  // namespace seaway::build
