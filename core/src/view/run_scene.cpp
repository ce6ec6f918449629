#include "seaway/view/run_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "seaway/build/hull_pressure.h"
#include "seaway/error.h"
#include "seaway/forces/lifting_surface.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/scene/builders.h"
#include "seaway/waves/wave_field.h"

namespace seaway::view {

using scene::Colour;
using scene::Label;
using scene::LineSet;
using scene::MarkerSet;
using scene::MeshRole;
using scene::Rect;
using scene::ScalarLocation;
using scene::Scene;
using scene::SceneMesh;
using scene::surroundingRect;
using scene::waveSurfacePatch;

Colour rudderColour() {
  return {0.78, 0.12, 0.12};
}
Colour finColour() {
  return {0.92, 0.45, 0.05};
}
Colour keelColour() {
  return {0.85, 0.75, 0.15};
}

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
    // One mesh per kind, each in its own colour.
    SceneMesh parts[3];
    const char* names[3] = {"rudders", "fins", "keels"};
    const Colour colours[3] = {rudderColour(), finColour(), keelColour()};
    for (int k = 0; k < 3; ++k) {
      parts[k].name = names[k];
      parts[k].role = MeshRole::kAppendage;
      parts[k].colour = colours[k];
    }
    for (const LiftingSurfaceSpec& spec : run.spec().appendages.surfaces) {
      SceneMesh& fins = parts[spec.role == SurfaceRole::kRudder ? 0
                              : spec.role == SurfaceRole::kFin  ? 1
                                                                : 2];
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
    for (SceneMesh& part : parts) {
      if (!part.faces.empty())
        scene.meshes.push_back(std::move(part));
    }
  }
  // What the models draw of themselves (their drawing hook: the shed wakes of vortex-lattice
  // fins and rudders with their circulation, the water on deck coloured by its depth with its
  // pressure on the deck); their overlay lines come after the time and motions.
  system::DrawContext draw;
  draw.p_EB = p0;
  draw.R_EB = R;
  draw.rho = m.rho;
  draw.appendages = options.showAppendages;
  draw.greenWater = options.showGreenWater;
  for (const system::ModelSlot& slot : run.built().model->forces)
    slot.model->draw(draw, scene);
  std::vector<std::string> modelLines = std::move(scene.overlay);
  scene.overlay.clear();
  // Devices: each entry's markers (its drawing hook, case/components.h) at the frame shown,
  // one marker set per name.
  if (options.showDevices) {
    std::vector<DeviceMarker> marks;
    for (const auto& device : run.spec().devices.entries)
      device->draw(column, marks);
    for (const DeviceMarker& mark : marks) {
      auto set = std::find_if(scene.markers.begin(), scene.markers.end(),
                              [&](const MarkerSet& existing) { return existing.name == mark.set; });
      if (set == scene.markers.end()) {
        MarkerSet fresh;
        fresh.name = mark.set;
        fresh.size = mark.size;
        fresh.colour = {mark.colour[0], mark.colour[1], mark.colour[2]};
        scene.markers.push_back(std::move(fresh));
        set = scene.markers.end() - 1;
      }
      set->points.push_back(R * mark.position + p0);
    }
  }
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
