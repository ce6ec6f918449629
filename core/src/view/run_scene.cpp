#include "seaway/view/run_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "seaway/build/hull_pressure.h"
#include "seaway/error.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/scene/builders.h"
#include "seaway/waves/wave_field.h"

namespace seaway::view {

using scene::Colour;
using scene::Label;
using scene::LineSet;
using scene::MeshRole;
using scene::Rect;
using scene::ScalarLocation;
using scene::Scene;
using scene::SceneMesh;
using scene::surroundingRect;
using scene::waveSurfacePatch;

const char* pressurePartName(PressurePart part) {
  switch (part) {
    case PressurePart::kHydrostatic:
      return "hydrostatic pressure";
    case PressurePart::kFroudeKrylov:
      return "Froude-Krylov pressure";
    case PressurePart::kRadiation:
      return "radiation pressure";
    case PressurePart::kDiffraction:
      return "diffraction pressure";
    case PressurePart::kTotal:
      break;
  }
  return "pressure";
}

double scaleBarLength(double shipLength) {
  const double most = 0.5 * shipLength;
  if (!(most > 0.0) || !std::isfinite(most))
    return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(most)));
  for (const double f : {5.0, 2.0, 1.0}) {
    if (f * decade <= most * (1.0 + 1e-12))
      return f * decade;
  }
  return decade;
}

Scene sceneOfRun(build::Run& run, const RunSceneOptions& options) {
  const system::Model& m = run.simulator().model();
  const system::State& s = run.state();
  const system::ShipKinematics kin = run.simulator().kinematics(s.t, s.x);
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
  const bool linearPart = options.pressure == PressurePart::kRadiation ||
                          options.pressure == PressurePart::kDiffraction;
  if (linearPart && !options.parts)
    throw Error("sceneOfRun: the radiation and diffraction parts need the panels' pressure");
  std::vector<double> radiation, diffraction;
  if (options.parts && (linearPart || options.pressure == PressurePart::kTotal)) {
    const build::HullPressureParts::Instant now = options.parts->at(run);
    radiation = options.parts->atHullVertices(now.radiation);
    diffraction = options.parts->atHullVertices(now.diffraction);
  }
  for (std::size_t i = 0; i < hull.scalar.values.size(); ++i) {
    double& v = hull.scalar.values[i];
    // Wet where the pressure was taken (dry vertices hold zero).
    const double total = std::max(v, 0.0);
    const double hydrostatic = total > 0.0 ? -m.rho * m.g * vE(2, Eigen::Index(i)) : 0.0;
    const double rad = radiation.empty() ? 0.0 : radiation[i];
    const double dif = diffraction.empty() ? 0.0 : diffraction[i];
    switch (options.pressure) {
      case PressurePart::kHydrostatic:
        v = hydrostatic;
        break;
      case PressurePart::kFroudeKrylov:
        v = total - hydrostatic;
        break;
      case PressurePart::kRadiation:
        v = rad;
        break;
      case PressurePart::kDiffraction:
        v = dif;
        break;
      case PressurePart::kTotal:
        v = total + rad + dif;
        break;
    }
    v /= 1000.0;
  }
  hull.scalar.name = pressurePartName(options.pressure);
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
    const Rect rect = surroundingRect(box, options.waveMargin);
    scene.meshes.push_back(
        waveSurfacePatch([&](double x, double y) { return w ? ramp * w->elevation(t, x, y) : 0.0; },
                         rect, options.waveGrid, options.waveGrid));
    scene.meshes.back().scalar = {};
    // Calm sea beyond the patch, out to the horizon.
    if (options.horizon > 1.0)
      extendToHorizon(scene.meshes.back(), options.waveGrid, options.waveGrid, options.horizon);
  }
  // What the models draw of themselves (their drawing hook): the rudders, fins and keels at
  // their recorded deflection with the shed wakes of vortex-lattice surfaces and their
  // circulation, the water on deck coloured by its depth with its pressure on the deck, the
  // devices' markers; their overlay lines come after the time and motions.
  std::vector<double> row;
  const std::vector<std::string> columns = run.columns();
  if (options.showAppendages || options.showDevices)
    run.currentRow(row);
  system::DrawContext draw;
  draw.p_EB = kin.eta.head<3>();
  draw.R_EB = kin.R_EB;
  draw.rho = m.rho;
  draw.column = [&](const std::string& name) -> std::optional<double> {
    for (std::size_t i = 0; i < columns.size() && i < row.size(); ++i) {
      if (columns[i] == name)
        return row[i];
    }
    return std::nullopt;
  };
  draw.appendages = options.showAppendages;
  draw.greenWater = options.showGreenWater;
  draw.devices = options.showDevices;
  // Each model with its run state at this instant (the wakes and the water of this frame).
  const auto& forces = run.built().model->forces;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    draw.data = s.data[i];
    forces[i].model->draw(draw, scene);
  }
  std::vector<std::string> modelLines = std::move(scene.overlay);
  scene.overlay.clear();
  if (options.hullOpacity < 1.0)
    scene.meshes.front().opacity = std::clamp(options.hullOpacity, 0.05, 1.0);
  if (options.showAnnotations) {
    scene.compass = true;
    const Vec3 c = box.centre();
    const double length = box.max.x() - box.min.x();
    const double half = 0.5 * std::max(length, box.max.y() - box.min.y());
    // Above the largest crest, so that the water does not hide them.
    double crest = 0.0;
    if (const waves::WaveField* w = m.waves.get()) {
      for (const auto& comp : w->components())
        crest += comp.amplitude;
    }
    const double z = std::min(crest, 0.1 * half) + 0.02 * half;
    // The dominant wave component's direction of travel, upwave of the ship.
    if (const waves::WaveField* w = m.waves.get(); w && !w->components().empty()) {
      const auto& comps = w->components();
      std::size_t best = 0;
      for (std::size_t k = 1; k < comps.size(); ++k) {
        if (comps[k].amplitude > comps[best].amplitude)
          best = k;
      }
      const Vec3 dir(std::cos(comps[best].direction), std::sin(comps[best].direction), 0.0);
      const Vec3 side(-dir.y(), dir.x(), 0.0);
      const Vec3 tail = Vec3(c.x(), c.y(), z) - 1.45 * half * dir;
      const Vec3 head = tail + 0.5 * half * dir;
      LineSet arrow;
      arrow.name = "wave direction";
      arrow.colour = Colour{0.95, 0.95, 1.0};
      arrow.width = 3.0;
      const double barb = 0.08 * half;
      arrow.polylines = {
          {tail, head},
          {head - barb * dir + 0.6 * barb * side, head, head - barb * dir - 0.6 * barb * side}};
      scene.lines.push_back(std::move(arrow));
      scene.labels.push_back(Label{"waves", tail - 0.06 * half * dir, Colour{0.95, 0.95, 1.0}});
    }
    // A scale bar of a round length along the earth x on the starboard side, from abreast of
    // the stern, just above the calm water (a ruler at the waterline in the beam view).
    if (length > 0.0) {
      const double bar = scaleBarLength(length);
      const double y = box.min.y() - 0.25 * (box.max.y() - box.min.y());
      const Vec3 a(box.min.x(), y, 0.01 * half), b = a + Vec3(bar, 0.0, 0.0);
      const Vec3 tick(0.0, 0.0, 0.04 * half);
      LineSet scaleBar;
      scaleBar.name = "scale bar";
      scaleBar.colour = Colour{0.05, 0.05, 0.05};
      scaleBar.width = 3.0;
      scaleBar.polylines = {{a, b}, {a - tick, a + tick}, {b - tick, b + tick}};
      scene.lines.push_back(std::move(scaleBar));
      char text[32];
      std::snprintf(text, sizeof text, "%g m", bar);
      scene.labels.push_back(Label{text, 0.5 * (a + b) + 2.0 * tick, Colour{0.05, 0.05, 0.05}});
    }
  }
  // Time and motions.
  char line[160];
  std::snprintf(line, sizeof line, "t = %.1f s", s.t);
  scene.overlay.emplace_back(line);
  std::snprintf(line, sizeof line, "roll %.1f deg  pitch %.1f deg  heave %.2f m",
                rad2deg(kin.eta[kRoll]), rad2deg(kin.eta[kPitch]),
                kin.eta[kHeave] - run.built().equilibrium[kHeave]);
  scene.overlay.emplace_back(line);
  for (std::string& l : modelLines)
    scene.overlay.push_back(std::move(l));
  scene.state.valid = true;
  scene.state.time = s.t;
  scene.state.roll = kin.eta[kRoll];
  scene.state.pitch = kin.eta[kPitch];
  scene.state.heave = kin.eta[kHeave] - run.built().equilibrium[kHeave];
  // The hull's part of the pressure (the water on deck, its own pressure, is coloured with the
  // total only).
  scene.colourBy = pressurePartName(options.pressure);
  return scene;
}

}  // namespace seaway::view
