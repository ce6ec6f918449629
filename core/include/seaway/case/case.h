#pragma once
// The case: everything a run needs, parsed once from a YAML case file (see doc/case-file.md for
// every key). All values are SI and radians; the file takes values with units.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "seaway/case/devices_spec.h"
#include "seaway/case/sections.h"
#include "seaway/control/control_spec.h"
#include "seaway/forces/appendages_spec.h"
#include "seaway/frames.h"
#include "seaway/system/integrator.h"
#include "seaway/waves/wave_spec.h"

namespace seaway {

// Where the hull comes from: a mesh file or a generator, and how it maps to the body frame.
struct HullSpec {
  std::string file;      // mesh file (resolved against the case file's folder), or empty
  std::string generate;  // generator spec for loadHull ("s175", "box:100,20,5", ...), or empty
  double scale = 1.0;    // file units to metres
  std::string axes = "x,y,z";  // file axes as body axes (e.g. "-x,y,z")
  Vec3 origin = Vec3::Zero();  // point (in scaled file coordinates) that becomes the body origin
  int panels = 2000;           // approximate panels below the waterline for generated hulls
};

// Hydrodynamic level, named as in the paper (LAMP-1, LAMP-2).
enum class HydroLevel { kBodyLinear, kBodyNonlinearFk };

// Where frequency-dependent radiation comes from (Cummins' equation with impulse responses).
enum class RadiationSource { kNone, kBem, kWamit, kCapytaine, kBemio };

struct RadiationSpec {
  RadiationSource source = RadiationSource::kNone;
  // Panel method: frequencies (rad/s) given, or count from omegaMin to omegaMax (0: from the
  // panel size, shortest wave six panels long), headings every headingStep over the circle.
  std::vector<double> omegas;
  double omegaMin = 0.0, omegaMax = 0.0;
  int count = 40;
  double headingStep = deg2rad(15.0);
  bool lid = true;
  // WAMIT-format files PREFIX.1 / .3 (resolved against the case folder), their length scale.
  std::string wamitPrefix;
  double wamitLength = 1.0;
  // A Capytaine NetCDF dataset or a WEC-Sim BEMIO HDF5 file (resolved against the case folder;
  // hydro/interchange.h).
  std::string coefficientFile;
  // Truncation of the impulse responses (0: automatic).
  double memory = 0.0;
  // Linear scattering excitation alongside the Froude-Krylov force.
  bool diffraction = true;
};

struct HydroSpec {
  RadiationSpec radiation;
  HydroLevel level = HydroLevel::kBodyNonlinearFk;
  double rho = kRhoSeaWater;
  double g = kGravity;
  // Constant added mass and linear damping about the body origin (until a panel method
  // provides frequency-dependent coefficients). Damping acts on perturbation velocities.
  Mat6 addedMass = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
};

// The ship: hull, loading, speed and initial conditions.
struct ShipSpec {
  HullSpec hull;
  std::optional<double> draft;   // m at the body origin, from the baseline; default design
  std::optional<double> mass;    // kg; default: the displacement at the draft
  std::optional<double> kg;      // m above the baseline; required unless cog is given
  std::optional<Vec3> cog;       // m in the body frame (overrides kg)
  std::optional<double> lcg;     // m from the body origin; default the LCB (no trim)
  Vec3 gyradius = Vec3::Zero();  // m about the centre of gravity (kxx, kyy, kzz)
  double speed = 0.0;            // m/s along the course
  double heading = 0.0;          // rad, initial course in the earth frame
  // Initial perturbation: heave (m), roll, pitch (rad) and their rates.
  Vec6 initialOffset = Vec6::Zero();    // surge sway heave roll pitch yaw
  Vec6 initialVelocity = Vec6::Zero();  // u v w p q r perturbations
};

struct SimulationSpec {
  double duration = 100.0;  // s
  double dt = 0.05;         // s
  IntegratorKind integrator = IntegratorKind::kRk4;
  std::array<bool, 6> freeDofs{true, true, true, true, true, true};
  double divergenceAngle = deg2rad(170.0);  // |roll| or |pitch| beyond this ends the run
  double waveRamp = 0.0;  // s over which the incident waves grow from calm (0: none)
};

// A point of the ship whose motion the run records (a bridge, a crew space, a container
// stack): columns NAME_vertical_m, NAME_vertical_acceleration_m_s2 and
// NAME_lateral_acceleration_m_s2, as `seaway spectral --point` names them.
struct OutputPoint {
  std::string name;
  Vec3 position = Vec3::Zero();  // m in the body frame from the reference point
};

struct OutputSpec {
  double every = 0.1;  // s between recorded rows (a multiple of dt)
  std::vector<OutputPoint> points;
};

struct Case {
  std::string path;    // the case file
  std::string folder;  // its folder, for relative paths
  std::string name;
  ShipSpec ship;
  waves::WaveSpec waves;
  HydroSpec hydro;
  SimulationSpec simulation;
  OutputSpec output;
  AppendagesSpec appendages;  // appendages and propulsion
  DevicesSpec devices;        // internal devices (tanks, moving masses)
  ControlSpec control;        // the control laws on the appendages and devices
  // The force-model sections given (case/sections.h: propulsion, green_water, damping, loads),
  // in the registry's order.
  std::vector<std::shared_ptr<const SectionEntry>> sections;
};

// Parses a case file. `overrides` are "dotted.key=value" strings applied to the YAML tree
// first (the value is read as YAML, so "ship.speed=12 kn" works). Throws InputError naming
// the file, line and key for any malformed, unknown or nonsense entry.
Case loadCase(const std::string& path, const std::vector<std::string>& overrides = {});
// Same, from text (path used in messages and for relative paths).
Case parseCase(const std::string& yamlText, const std::string& path,
               const std::vector<std::string>& overrides = {});

}  // namespace seaway
