#pragma once
// The case's `damping` section (doc/case-file.md): the viscous roll damping
// K = -(B1 p + B2 p|p| + B3 p^3) (PHYSICS.md section 5), its linear term in N m s or as a fraction
// of critical, plus Ikeda's estimate from the hull's form and bilge keels split into B1 and B2,
// built into the roll damping force model. Its keys, parser and builder are in
// core/src/build/roll_damping_section.cpp, registered in core/src/build/sections.cpp
// (case/sections.h). The frequency domain and `seaway ikeda` read the damping a model was built
// with through the functions below, from the model, not from the case.

#include <optional>

#include "seaway/build/build.h"
#include "seaway/build/section_builders.h"
#include "seaway/forces/ikeda.h"
#include "seaway/forces/roll_damping.h"
#include "seaway/units.h"

namespace seaway::build {

// The section's settings: B1 may come as a fraction of critical.
struct RollDampingSpec {
  std::optional<double> linearCriticalFraction;  // zeta of (I44 + A44, C44)
  double linear = 0.0;                           // B1, N m s
  double quadratic = 0.0;                        // B2, N m s2
  double cubic = 0.0;                            // B3, N m s3
  // Ikeda estimate from hull form and bilge keels (added to the terms above).
  bool ikeda = false;
  double ikedaRollAmplitude = deg2rad(10.0);  // amplitude for the equivalent linearisation
  double ikedaFrequency = 0.0;                // rad/s; 0: the natural roll frequency
  double bilgeKeelLength = 0.0;               // m (0: none)
  double bilgeKeelBreadth = 0.0;              // m
  bool ikedaOriginal = false;                 // Ikeda's original method, else the simplified
  double bilgeRadius = 0.0;                   // m, for the original method (0: estimated)
};

// What an Ikeda roll-damping estimate of the case needs at any amplitude and frequency: the
// particulars and sections of the hull at its equilibrium, the method, and whether the wave
// component comes from the radiation model instead (then it is not added again).
struct IkedaSetup {
  forces::IkedaOriginalInput input;  // input.ship's amplitude and frequency: the case's
  bool original = false;             // Ikeda's original method, else the simplified formula
  bool waveFromRadiation = false;    // a panel method (or WAMIT files) gives the wave damping
};

// The roll damping force model the section builds, with where its terms came from.
class CaseRollDamping : public forces::RollDampingForce {
 public:
  using forces::RollDampingForce::RollDampingForce;
  // The case's own linear and quadratic terms, without Ikeda's estimate (N m s, N m s2).
  double caseB1 = 0.0;
  double caseB2 = 0.0;
  std::optional<IkedaSetup> ikeda;    // when the case asks for Ikeda's estimate
  double ikedaB44 = 0.0;              // Ikeda's estimate as counted, at the case's point
  forces::IkedaResult ikedaEstimate;  // at the case's amplitude and frequency
};

const SectionBuilder& rollDampingSection();

// The case's roll damping settings (the defaults when it has no `damping` section), and the
// case with them set (its section replaced, or added).
RollDampingSpec rollDampingSpec(const Case& c);
void setRollDampingSpec(Case& c, const RollDampingSpec& spec);

// The roll damping model a model was built with; null when it has none (no damping given).
const CaseRollDamping* rollDamping(const system::Model& m);

// The case's Ikeda estimate at roll amplitude phi_a (rad) and frequency omega (rad/s), by its
// method; the wave component is the radiation model's B44(omega) when it has one (reported,
// not counted again: see IkedaSetup). Throws InputError when the case has no Ikeda estimate.
forces::IkedaResult ikedaEstimate(const BuiltModel& built, double amplitude, double omega);

// The viscous roll damping of the model linearised at roll amplitude phi_a and frequency
// omega (energy equivalence, PHYSICS.md section 5): B1 + (8 / 3 pi) omega phi_a B2 +
// (3 / 4) omega^2 phi_a^2 B3 of the case's own terms, plus Ikeda's estimate at (phi_a, omega)
// where the case asks for it (its total, less the wave component where the radiation model
// gives it). N m s / rad; 0 without roll damping.
double equivalentRollDamping(const BuiltModel& built, double omega, double amplitude);

}  // namespace seaway::build
