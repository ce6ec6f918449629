#include "seaway/view/run_frames.h"

#include <algorithm>
#include <cmath>

#include "seaway/waves/wave_field.h"

namespace seaway::view {

using scene::CameraPreset;
using scene::ScalarRange;
using scene::Scene;

RunFramer::RunFramer(build::Run& run, CameraPreset camera, const RunSceneOptions& options)
    : m_camera(camera), m_options(options) {
  // The camera box and colour range stay fixed through the run: the hull at rest, grown.
  const Scene first = sceneOfRun(run, m_options);
  m_box = first.fitBox.value_or(fitBounds(first));
  const Vec3 grow = 0.15 * m_box.extent();
  m_box.min -= grow;
  m_box.max += grow;
  const Case& c = run.spec();
  m_range = ScalarRange{0.0, c.hydro.rho * c.hydro.g * std::max(1.0, -m_box.min.z()) / 1000.0};
  if (options.pressure == PressurePart::kRadiation ||
      options.pressure == PressurePart::kDiffraction) {
    double m0 = 0.0;
    const system::Model& m = run.simulator().model();
    if (m.waves)
      for (const waves::WaveComponent& wc : m.waves->components())
        m0 += 0.5 * wc.amplitude * wc.amplitude;
    const double r = c.hydro.rho * c.hydro.g * std::max(2.0 * std::sqrt(m0), 0.1) / 1000.0;
    m_range = ScalarRange{-r, r};
  }
  m_start = run.state().x.head<2>();
}

Scene RunFramer::frame(build::Run& run) const {
  Scene s = sceneOfRun(run, m_options);
  s.camera = m_camera;
  // The camera follows the ship's horizontal motion (forward speed, drift).
  geometry::BoundingBox moved = m_box;
  const Eigen::Vector2d shift = run.state().x.head<2>() - m_start;
  moved.min.head<2>() += shift;
  moved.max.head<2>() += shift;
  s.fitBox = moved;
  s.scalarRange = m_range;
  s.overlay.insert(s.overlay.begin(), run.spec().name);
  return s;
}

}  // namespace seaway::view
