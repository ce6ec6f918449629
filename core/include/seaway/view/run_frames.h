#pragma once
// Frames of a run for pictures, videos and interactive playback: the scene of the run's
// current state framed the same way through the whole run. The camera box is the hull at
// rest grown by 15 % and follows the ship's horizontal motion (forward speed, drift); the
// pressure colour range is fixed from zero to the hydrostatic pressure at the keel (for the
// radiation and diffraction parts, which change sign, from -rho g a to +rho g a with a the
// waves' significant amplitude 2 sqrt(m0), at least 0.1 m); the case name heads the text
// overlay.

#include <Eigen/Dense>

#include "seaway/build/run.h"
#include "seaway/scene/scene.h"
#include "seaway/view/run_scene.h"

namespace seaway::view {

class RunFramer {
 public:
  // Takes the framing from the run's present state (its start, for a run not yet stepped).
  explicit RunFramer(build::Run& run,
                     scene::CameraPreset camera = scene::CameraPreset::kThreeQuarter,
                     const RunSceneOptions& options = {});
  // The framed scene of the run's present state (the run is not advanced).
  scene::Scene frame(build::Run& run) const;
  scene::CameraPreset camera() const { return m_camera; }

 private:
  scene::CameraPreset m_camera;
  RunSceneOptions m_options;
  geometry::BoundingBox m_box;
  scene::ScalarRange m_range;  // kPa
  Eigen::Vector2d m_start = Eigen::Vector2d::Zero();
};

}  // namespace seaway::view
