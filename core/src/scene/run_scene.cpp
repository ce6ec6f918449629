#include "seaway/scene/run_scene.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "seaway/forces/lifting_surface.h"
#include "seaway/forces/lifting_surface_system.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/scene/builders.h"
#include "seaway/waves/wave_field.h"

namespace seaway::scene {

Scene sceneOfRun(dynamics::Run& run, const RunSceneOptions& options) {
  const dynamics::Model& m = run.simulator().model();
  const dynamics::State& s = run.state();
  const dynamics::ShipKinematics kin = run.simulator().kinematics(s.t, s.x);
  // Total pressure at the hull vertices for the current pose: the same integration the
  // body-nonlinear level uses (p = -rho g z + p_incident, zero where dry).
  hydro::NonlinearPressureForce pressure(m.hull, m.rho, m.g);
  pressure.force(s.t, kin.eta.head<3>(), kin.R_EB, m.waves.get(), m.rampFactor(s.t));
  Scene scene;
  SceneMesh hull;
  hull.name = "hull";
  hull.role = MeshRole::kHull;
  const Eigen::Matrix3Xd& vE = pressure.vertexPositions();
  hull.vertices.reserve(static_cast<std::size_t>(vE.cols()));
  for (Eigen::Index i = 0; i < vE.cols(); ++i)
    hull.vertices.push_back(vE.col(i));
  hull.faces = m.hull.faces();
  hull.scalar.name = "pressure";
  hull.scalar.unit = "kPa";
  hull.scalar.location = ScalarLocation::kVertex;
  const Eigen::VectorXd& p = pressure.vertexPressure();
  hull.scalar.values.assign(p.data(), p.data() + p.size());
  for (double& v : hull.scalar.values)
    v = std::max(v, 0.0) / 1000.0;
  const geometry::BoundingBox box = [&] {
    geometry::BoundingBox b;
    b.min = vE.rowwise().minCoeff();
    b.max = vE.rowwise().maxCoeff();
    return b;
  }();
  scene.fitBox = box;
  scene.meshes.push_back(std::move(hull));
  // The incident wave surface around the ship.
  if (options.showWaves) {
    const waves::WaveField* w = m.waves.get();
    const double ramp = m.rampFactor(s.t);
    const double t = s.t;
    scene.meshes.push_back(waveSurfacePatch(
        [&](double x, double y) { return w ? ramp * w->elevation(t, x, y) : 0.0; },
        surroundingRect(box, options.waveMargin), options.waveGrid, options.waveGrid));
    scene.meshes.back().scalar = {};
  }
  // Rudders and fins as planform quads at their current deflection (the recorded
  // <name>_deg column of the appendage model), in the earth frame.
  std::vector<double> row;
  const std::vector<std::string> columns = run.columns();
  if (options.showAppendages || options.showDevices)
    run.currentRow(row);
  auto column = [&](const std::string& name) -> std::optional<double> {
    for (std::size_t i = 0; i < columns.size() && i < row.size(); ++i) {
      if (columns[i] == name)
        return row[i];
    }
    return std::nullopt;
  };
  const Mat3& R = kin.R_EB;
  const Vec3 p0 = kin.eta.head<3>();
  if (options.showAppendages) {
    SceneMesh fins;
    fins.name = "appendages";
    fins.role = MeshRole::kAppendage;
    fins.colour = Colour{0.85, 0.35, 0.1};
    for (const LiftingSurfaceSpec& spec : run.spec().appendages.surfaces) {
      const double delta = deg2rad(column(spec.name + "_deg").value_or(0.0));
      for (int side : {1, -1}) {
        if (side < 0 && !spec.mirrored)
          continue;
        const forces::SurfaceGeometry g = forces::surfaceGeometry(spec, side);
        // The chord turned about -span by the deflection (as the lift model does).
        const Vec3 chord = Eigen::AngleAxisd(-delta, g.span) * g.chord;
        const Vec3 tip = g.root + spec.span * g.span;
        const Vec3 corners[4] = {
            g.root - 0.25 * spec.rootChord * chord, g.root + 0.75 * spec.rootChord * chord,
            tip + 0.75 * spec.tipChord * chord, tip - 0.25 * spec.tipChord * chord};
        const int base = static_cast<int>(fins.vertices.size());
        for (const Vec3& c : corners)
          fins.vertices.push_back(R * c + p0);
        fins.faces.push_back(geometry::Face{{base, base + 1, base + 2, base + 3}});
      }
    }
    if (!fins.faces.empty())
      scene.meshes.push_back(std::move(fins));
    // Shed wakes of the vortex-lattice fins and rudders, with their circulation.
    for (const dynamics::ModelSlot& slot : run.built().model->forces) {
      if (const auto* a = dynamic_cast<const forces::AppendageSystem*>(slot.model.get())) {
        for (SceneMesh& w : a->wakeMeshes(p0, R))
          scene.meshes.push_back(std::move(w));
      }
    }
  }
  // Devices: the moving masses at their track position, the tanks at their duct centre.
  if (options.showDevices) {
    MarkerSet devices;
    devices.name = "devices";
    devices.size = 10.0;
    const DevicesSpec& d = run.spec().devices;
    for (const auto& tank : d.tanks)
      devices.points.push_back(R * tank.position + p0);
    for (const auto& mass : d.movingMasses) {
      const double x = column(mass.name + "_position_m").value_or(0.0);
      devices.points.push_back(R * (mass.position + x * mass.direction.normalized()) + p0);
    }
    if (!devices.points.empty())
      scene.markers.push_back(std::move(devices));
  }
  // Time and motions.
  char line[160];
  std::snprintf(line, sizeof line, "t = %.1f s", s.t);
  scene.overlay.emplace_back(line);
  std::snprintf(line, sizeof line, "roll %.1f deg  pitch %.1f deg  heave %.2f m",
                rad2deg(kin.eta[kRoll]), rad2deg(kin.eta[kPitch]),
                kin.eta[kHeave] - run.built().equilibrium[kHeave]);
  scene.overlay.emplace_back(line);
  scene.state.valid = true;
  scene.state.time = s.t;
  scene.state.roll = kin.eta[kRoll];
  scene.state.pitch = kin.eta[kPitch];
  scene.state.heave = kin.eta[kHeave] - run.built().equilibrium[kHeave];
  scene.colourBy = "pressure";
  return scene;
}

}  // namespace seaway::scene
