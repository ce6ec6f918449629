#pragma once
// The scene of a simulation at its current state: the hull in the earth frame coloured with
// its pressure (hydrostatic + Froude-Krylov on the instantaneous wetted surface, dry panels at
// zero, and with the panels' radiation and diffraction pressure where given), the incident
// wave surface around the ship, and an overlay with time and motions.

#include "seaway/build/run.h"
#include "seaway/scene/scene.h"

namespace seaway::build {
class HullPressureParts;
}

namespace seaway::view {

// Which part of the hull pressure the hull is coloured with: the total, its hydrostatic part
// -rho g z (z in the earth frame, negative in the crests above the mean level), its
// Froude-Krylov part (the incident wave's dynamic pressure), both on the instantaneous wetted
// surface and zero where the hull is dry, or the panels' radiation or diffraction pressure
// (build/hull_pressure.h: the linear ones on the mean wetted hull, zero above the mean
// waterline). The total is the hydrostatic and Froude-Krylov pressure, plus the radiation and
// diffraction where RunSceneOptions::parts is given.
enum class PressurePart { kTotal, kHydrostatic, kFroudeKrylov, kRadiation, kDiffraction };

// The scalar's name for a part ("pressure", "hydrostatic pressure", ...).
const char* pressurePartName(PressurePart part);

struct RunSceneOptions {
  PressurePart pressure = PressurePart::kTotal;
  // The panels' radiation and diffraction pressure of the run (needed for those parts; with the
  // total, added to it). Not owned; the run must be at an accepted step.
  const build::HullPressureParts* parts = nullptr;
  int waveGrid = 80;        // quads along each side of the wave patch
  double waveMargin = 0.6;  // patch size around the hull, times its larger side
  bool showWaves = true;
  // The calm sea around the wave patch out to this many times its size (0: the patch alone).
  double horizon = 25.0;
  bool showAppendages = true;  // rudders and fins, deflected, in the earth frame
  bool showDevices = true;     // tank and moving-mass markers
  bool showGreenWater = true;  // water on deck (its surface, with its pressure on the deck)
  // The hull's opacity: below 1 the tanks and masses inside show through.
  double hullOpacity = 1.0;
  // The waves' direction (an arrow upwave of the ship, pointing where they run) and a scale
  // bar of a round length along the starboard side at the waterline, each with its label.
  bool showAnnotations = true;
};

// The round length of a scale bar for a ship this long: 1, 2 or 5 times a power of ten, at
// most half of it.
double scaleBarLength(double shipLength);

// Builds the scene of the run's current state (the run is not advanced).
scene::Scene sceneOfRun(build::Run& run, const RunSceneOptions& options = {});

}  // namespace seaway::view
