#include "seaway/view/run_scene.h"

#include <algorithm>
#include <cmath>

#include "seaway/case/case.h"
#include "seaway/forces/lifting_surface_system.h"
#include "seaway/scene/scene.h"
#include "seaway/waves/wave_field.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// The scene of a run holds the hull with the total pressure (zero where dry, higher deeper
// down), the wave surface, the deflected appendages and the device markers.
TEST(RunScene, HullPressureAppendagesAndDevices) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"control.roll_stabiliser.mode=active_fins", "ship.hull.panels=400"});
  build::Run run(c);
  for (int i = 0; i < 40; ++i)
    ASSERT_TRUE(run.simulator().step(run.state(), 0.05).ok);
  const scene::Scene s = view::sceneOfRun(run);
  scene::validate(s);
  const scene::SceneMesh* hull = nullptr;
  const scene::SceneMesh* fins = nullptr;
  const scene::SceneMesh* rudders = nullptr;
  std::size_t appendageFaces = 0;
  for (const auto& m : s.meshes) {
    if (m.role == scene::MeshRole::kHull)
      hull = &m;
    if (m.role == scene::MeshRole::kAppendage) {
      appendageFaces += m.faces.size();
      if (m.name == "fins")
        fins = &m;
      if (m.name == "rudders")
        rudders = &m;
    }
  }
  ASSERT_NE(hull, nullptr);
  ASSERT_NE(fins, nullptr);
  ASSERT_NE(rudders, nullptr);
  // Rudders and fins in colours of their own.
  EXPECT_NE(fins->colour.r, rudders->colour.r);
  EXPECT_EQ(fins->colour.g, forces::appendageColour(SurfaceRole::kFin).g);
  // Pressure: zero at the highest vertex (deck), largest near the keel.
  std::size_t top = 0, bottom = 0;
  for (std::size_t i = 0; i < hull->vertices.size(); ++i) {
    if (hull->vertices[i].z() > hull->vertices[top].z())
      top = i;
    if (hull->vertices[i].z() < hull->vertices[bottom].z())
      bottom = i;
  }
  EXPECT_EQ(hull->scalar.values[top], 0.0);
  EXPECT_NEAR(hull->scalar.values[bottom],
              c.hydro.rho * c.hydro.g * -hull->vertices[bottom].z() / 1000.0,
              0.25 * c.hydro.rho * c.hydro.g * 4.0 / 1000.0);
  // One quad per surface side (the fins are mirrored).
  std::size_t sides = 0;
  for (const auto& a : c.appendages.surfaces)
    sides += a.mirrored ? 2 : 1;
  EXPECT_EQ(appendageFaces, sides);
}

// The annotations: an arrow upwave of the ship along the dominant wave component's direction
// of travel, labelled, and a scale bar of a round length along the starboard side; the
// devices in their own colours; a see-through hull when asked.
TEST(RunScene, WaveArrowScaleBarDevicesAndSeeThroughHull) {
  const Case c = loadCase(test::sourcePath("resources/cases/s175_beam_seas_tank_passive.yaml"),
                          {"ship.hull.panels=400"});
  build::Run run(c);
  view::RunSceneOptions options;
  options.hullOpacity = 0.35;
  const scene::Scene s = view::sceneOfRun(run, options);
  scene::validate(s);
  EXPECT_DOUBLE_EQ(s.meshes.front().opacity, 0.35);
  EXPECT_TRUE(s.compass);
  const scene::LineSet* arrow = nullptr;
  const scene::LineSet* bar = nullptr;
  for (const auto& l : s.lines) {
    if (l.name == "wave direction")
      arrow = &l;
    if (l.name == "scale bar")
      bar = &l;
  }
  ASSERT_NE(arrow, nullptr);
  ASSERT_NE(bar, nullptr);
  // Beam seas from starboard (heading 90 deg, the ship along x): the waves travel along +y or
  // -y; the arrow's shaft is the direction of the case's dominant component.
  const auto& comps = run.built().model->waves->components();
  ASSERT_FALSE(comps.empty());
  const Vec3 shaft = (arrow->polylines[0][1] - arrow->polylines[0][0]).normalized();
  EXPECT_NEAR(shaft.x(), std::cos(comps.front().direction), 1e-9);
  EXPECT_NEAR(shaft.y(), std::sin(comps.front().direction), 1e-9);
  // The arrow points at the ship: its head is nearer the hull's centre than its tail.
  const Vec3 c0 = scene::fitBounds(s).centre();
  const auto flat = [](Vec3 v) { return Eigen::Vector2d(v.x(), v.y()); };
  EXPECT_LT((flat(arrow->polylines[0][1]) - flat(c0)).norm(),
            (flat(arrow->polylines[0][0]) - flat(c0)).norm());
  // S175: 175 m long, so a 50 m bar, labelled.
  EXPECT_NEAR((bar->polylines[0][1] - bar->polylines[0][0]).norm(), 50.0, 1e-9);
  bool barLabel = false, waveLabel = false;
  for (const auto& l : s.labels) {
    barLabel = barLabel || l.text == "50 m";
    waveLabel = waveLabel || l.text == "waves";
  }
  EXPECT_TRUE(barLabel && waveLabel);
  // The tank is a marker of the tank colour.
  bool tank = false;
  for (const auto& m : s.markers)
    tank = tank || (m.name == "tanks" && m.colour.b == 0.95 && !m.points.empty());
  EXPECT_TRUE(tank);
}

// The wave patch goes on as calm sea to 25 times its size, one mesh sharing the patch's edge
// vertices (no seam, no overlap), its faces facing up.
TEST(RunScene, TheSeaReachesTheHorizon) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"ship.hull.panels=400"});
  build::Run run(c);
  view::RunSceneOptions options;
  const scene::Scene s = view::sceneOfRun(run, options);
  const scene::SceneMesh* sea = nullptr;
  for (const auto& m : s.meshes) {
    if (m.role == scene::MeshRole::kWaveSurface)
      sea = &m;
  }
  ASSERT_NE(sea, nullptr);
  const int n = options.waveGrid;
  EXPECT_EQ(sea->faces.size(),
            static_cast<std::size_t>(n * n + 8 * 4 * n));  // the patch and 8 rings of 4 n quads
  double patch = 0.0, reach = 0.0;
  for (std::size_t i = 0; i < sea->vertices.size(); ++i) {
    const double r = std::max(std::abs(sea->vertices[i].x()), std::abs(sea->vertices[i].y()));
    (i < static_cast<std::size_t>((n + 1) * (n + 1)) ? patch : reach) =
        std::max(i < static_cast<std::size_t>((n + 1) * (n + 1)) ? patch : reach, r);
  }
  EXPECT_GT(reach, 20.0 * patch);
  // Every face faces up (counter-clockwise seen from above).
  for (const auto& f : sea->faces) {
    const Vec3& a = sea->vertices[static_cast<std::size_t>(f.v[0])];
    const Vec3& b = sea->vertices[static_cast<std::size_t>(f.v[1])];
    const Vec3& d = sea->vertices[static_cast<std::size_t>(f.v[2])];
    EXPECT_GT((b - a).cross(d - a).z(), 0.0);
  }
  // The first ring's inner corners are the patch's own vertices (shared: no seam).
  const int patchVertices = (n + 1) * (n + 1);
  for (std::size_t k = static_cast<std::size_t>(n * n); k < static_cast<std::size_t>(n * n + 4 * n);
       ++k) {
    EXPECT_LT(sea->faces[k].v[0], patchVertices);
    EXPECT_LT(sea->faces[k].v[3], patchVertices);
    EXPECT_GE(sea->faces[k].v[1], patchVertices);
  }
}

TEST(RunScene, ScaleBarLengthsAreRound) {
  EXPECT_DOUBLE_EQ(view::scaleBarLength(175.0), 50.0);
  EXPECT_DOUBLE_EQ(view::scaleBarLength(100.0), 50.0);
  EXPECT_DOUBLE_EQ(view::scaleBarLength(99.0), 20.0);
  EXPECT_DOUBLE_EQ(view::scaleBarLength(6.0), 2.0);
  EXPECT_DOUBLE_EQ(view::scaleBarLength(2.0), 1.0);
  EXPECT_DOUBLE_EQ(view::scaleBarLength(0.3), 0.1);
}

// Fins with the vortex-lattice lift model show their shed wakes, with circulation, trailing
// aft of the fins.
TEST(RunScene, VortexLatticeFinWakes) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"control.roll_stabiliser.mode=active_fins", "ship.hull.panels=400",
                           "appendages.1.lift={model: vortex-lattice}"});
  build::Run run(c);
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(run.simulator().step(run.state(), 0.05).ok);
  }
  const scene::Scene s = view::sceneOfRun(run);
  scene::validate(s);
  int wakes = 0;
  for (const auto& m : s.meshes) {
    if (m.role != scene::MeshRole::kWake)
      continue;
    ++wakes;
    ASSERT_FALSE(m.faces.empty());
    ASSERT_EQ(m.scalar.values.size(), m.faces.size());
    double largest = 0.0;
    for (double g : m.scalar.values)
      largest = std::max(largest, std::abs(g));
    EXPECT_GT(largest, 0.0) << m.name;
    // The wake lies aft of the fins (x of the fins 5 m, ship at the origin heading along x).
    double xMean = 0.0;
    for (const Vec3& v : m.vertices)
      xMean += v.x();
    xMean /= double(m.vertices.size());
    EXPECT_LT(xMean - run.state().x[0], 5.0) << m.name;
  }
  EXPECT_EQ(wakes, 2);  // both mirrored fins
}

}  // namespace
}  // namespace seaway

namespace seaway {
namespace {

// Water on deck in the scene: one quad per wet cell at the water's surface, with its pressure
// on the deck rho g h, and gone when the option is off.
TEST(RunScene, GreenWaterOnDeckWithItsPressure) {
  const Case c = loadCase(test::sourcePath("resources/cases/box_barge_trapped_water.yaml"),
                          {"ship.initial.roll=0 deg", "waves.height=0.01 m"});
  build::Run run(c);
  const scene::Scene s = view::sceneOfRun(run);
  scene::validate(s);
  const scene::SceneMesh* water = nullptr;
  int bands = 0;
  for (const auto& m : s.meshes)
    if (m.name.rfind("green water", 0) == 0) {
      water = &m;
      ++bands;
    }
  ASSERT_NE(water, nullptr);
  EXPECT_EQ(bands, 1);  // 0.08 m everywhere
  EXPECT_EQ(water->name, "green water < 0.25 m");
  EXPECT_EQ(water->faces.size(), 720u);  // the 60 x 12 deck, all wet at 0.08 m
  EXPECT_EQ(water->scalar.name, "deck pressure");
  ASSERT_EQ(water->scalar.values.size(), 720u);
  EXPECT_NEAR(water->scalar.values[0], 1025.0 * 9.81 * 0.08 / 1000.0, 1e-9);
  // The surface 0.08 m above the deck (the hull's top, 1 m above the waterline), the barge
  // at rest in its equilibrium.
  const double z = water->vertices[0].z() - run.state().eta()[kHeave];
  EXPECT_NEAR(z, 1.08, 1e-9);
  EXPECT_NE(s.overlay.back().find("water on deck 57.6 m3"), std::string::npos) << s.overlay.back();
  view::RunSceneOptions o;
  o.showGreenWater = false;
  for (const auto& m : view::sceneOfRun(run, o).meshes)
    EXPECT_NE(m.name.rfind("green water", 0), 0u);
}

// Playback (Run::drawnState, restoreDrawnState): the water on deck drawn at a frame is that
// frame's, from the run's State, not the water at the end of the run: the trapped water of the
// heeled barge sloshes, two frames show different depths, and a frame restored shows its own
// again.
TEST(RunScene, EachFrameShowsItsOwnWaterOnDeck) {
  const Case c = loadCase(test::sourcePath("resources/cases/box_barge_trapped_water.yaml"));
  build::Run run(c);
  const auto depths = [&] {
    double digest = 0.0, k = 1.0;
    for (const auto& m : view::sceneOfRun(run).meshes)
      if (m.name.rfind("green water", 0) == 0)
        for (const double v : m.scalar.values)
          digest += (k += 1.0) * v;
    return digest;
  };
  const auto stepTo = [&](double t) {
    while (run.state().t < t - 1e-9)
      ASSERT_TRUE(run.simulator().step(run.state(), c.simulation.dt).ok);
  };
  stepTo(3.0);
  const double tA = run.state().t;
  const Eigen::VectorXd xA = run.state().x;
  const std::vector<double> drawnA = run.drawnState();
  ASSERT_FALSE(drawnA.empty());
  const double waterA = depths();
  stepTo(6.0);
  const double waterB = depths();
  EXPECT_NE(waterA, waterB);
  run.state().t = tA;
  run.state().x = xA;
  run.restoreDrawnState(drawnA);
  EXPECT_EQ(depths(), waterA);
}

}  // namespace
}  // namespace seaway
