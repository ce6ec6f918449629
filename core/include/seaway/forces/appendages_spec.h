#pragma once
// The `appendages` section of a case (see doc/case-file.md), parsed by
// core/src/case/case_appendages.cpp and turned into force models by the model builder
// (core/src/build/appendage_build.cpp); their control laws are in case/control_spec.h. The
// `propulsion` section's resistance and thrust (ResistanceSpec, ThrustSpec below) are parsed
// and built by its section type (build/propulsion_section.h).
// Values are SI and radians.

#include <optional>
#include <string>
#include <vector>

#include "seaway/frames.h"

namespace seaway {

// What an appendage is for: rudders take the autopilot and rudder-roll-stabilisation
// commands, fins the fin roll-stabilisation law, keels (bilge keels, skegs) stay fixed.
enum class SurfaceRole { kRudder, kFin, kKeel };

// Where the lift and drag come from: a quasi-steady lift curve (low-aspect-ratio formula or a
// user table), the unsteady frozen-wake vortex lattice (forces/fin_lattice.h), or none: an
// ideal fin that delivers the force it is commanded (the paper's force-specified fin, section
// 3.3; a roll moment only, no servo).
enum class LiftModelKind { kLowAspectRatio, kTable, kVortexLattice, kIdealForce };

// A user lift curve: C_L and C_D against the effective angle (rad, ascending). A table that
// starts at 0 is mirrored to negative angles (C_L odd, C_D even).
struct LiftTable {
  std::vector<double> alpha;
  std::vector<double> cl;
  std::vector<double> cd;
};

// First-order servo with rate and angle limits (PHYSICS.md section 6):
// delta_dot = clamp((delta_c - delta) / T, +-rateMax), |delta| <= maxAngle.
struct ServoSpec {
  double timeConstant = 0.5;        // s
  double rateMax = deg2rad(5.0);    // rad/s
  double maxAngle = deg2rad(35.0);  // rad
};

struct LiftingSurfaceSpec {
  std::string name;
  SurfaceRole role = SurfaceRole::kFin;
  // Quarter-chord point of the root chord in B (m).
  Vec3 position = Vec3::Zero();
  // Angle of the span direction below the outboard horizontal (0: span horizontal, pointing
  // away from the centreplane; 90 deg: span pointing down, as a rudder).
  double dihedral = 0.0;
  double span = 0.0;       // m
  double rootChord = 0.0;  // m
  double tipChord = 0.0;   // m
  double sweep = 0.0;      // rad, of the quarter-chord line
  bool mirrored = false;   // a second surface at -y with the mirrored span direction
  // Effective aspect ratio for the lift curve; default the geometric span^2 / area (a surface
  // whose root closes on the hull acts about twice as long: give 2 span^2 / area).
  std::optional<double> aspectRatio;
  LiftModelKind model = LiftModelKind::kLowAspectRatio;
  double stallAngle = deg2rad(25.0);  // rad, end of the attached-flow lift curve
  double crossFlowDrag = 0.9;         // Hoerner's cross-flow drag coefficient C_Dc
  double zeroLiftDrag = 0.01;         // C_D0 (section friction and form drag)
  double sectionEfficiency = 0.95;    // section lift slope / 2 pi (model scale: 0.9)
  LiftTable table;
  // Lift model vortex-lattice: panels along the span and the chord, short wake rows, and the
  // speed that spaces the frozen wake (U_ref dt per row; default: the case speed).
  int latticeSpanwise = 8;
  int latticeChordwise = 4;
  int latticeWakeRows = 40;
  std::optional<double> latticeReferenceSpeed;
  // The root against the hull: a reflection plane through the root (the lattice and its
  // wake mirrored, as a wing of twice the span), or a free edge.
  bool latticeRootWall = true;
  double fixedAngle = 0.0;  // rad, deflection set when no law commands the surface
  ServoSpec servo;
};

// The command channel of a rudder or fin on the signal bus (forces/lifting_surface_system.h
// declares it): <name>.angle, or <name>.force for an ideal-force fin.
inline std::string surfaceCommand(const LiftingSurfaceSpec& s) {
  return s.name + (s.model == LiftModelKind::kIdealForce ? ".force" : ".angle");
}

// Calm-water resistance R(u).
enum class ResistanceKind { kNone, kIttc57, kTable };

struct ResistanceSpec {
  ResistanceKind kind = ResistanceKind::kNone;
  double formFactor = 0.0;           // k in R = 1/2 rho S u^2 ((1 + k) C_F + C_R)
  double residualCoefficient = 0.0;  // C_R (wave-making), constant
  std::optional<double> wettedArea;  // m2; default the hull's wetted area at equilibrium
  std::optional<double> length;      // m; default the wetted length
  double viscosity = 1.188e-6;       // m2/s, kinematic, sea water at 15 C
  std::vector<double> speeds;        // table: m/s, ascending
  std::vector<double> forces;        // table: N
};

// Propeller thrust.
enum class ThrustKind { kNone, kConstant, kOpenWater };

struct ThrustSpec {
  ThrustKind kind = ThrustKind::kNone;
  // Constant thrust (N); default: the thrust that balances the resistance at the case speed.
  std::optional<double> thrust;
  double thrustDeduction = 0.0;  // t: the hull sees (1 - t) T
  double wake = 0.0;             // w: the propeller sees u (1 - w)
  double diameter = 0.0;         // m (open water)
  // K_T(J) = k0 + k1 J + k2 J^2 (open water).
  std::vector<double> ktCoefficients{0.45, -0.35, -0.1};
  // Revolutions (rad/s); default: those that hold the case speed.
  std::optional<double> rate;
};

struct AppendagesSpec {
  std::vector<LiftingSurfaceSpec> surfaces;
};

}  // namespace seaway
