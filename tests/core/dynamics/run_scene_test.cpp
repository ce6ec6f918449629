#include "seaway/scene/run_scene.h"

#include <algorithm>
#include <cmath>

#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// The scene of a run holds the hull with the total pressure (zero where dry, higher deeper
// down), the wave surface, the deflected appendages and the device markers.
TEST(RunScene, HullPressureAppendagesAndDevices) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"control.roll_stabiliser.mode=active_fins", "ship.hull.panels=400"});
  dynamics::Run run(c);
  for (int i = 0; i < 40; ++i)
    ASSERT_TRUE(run.simulator().step(run.state(), 0.05).ok);
  const scene::Scene s = scene::sceneOfRun(run);
  scene::validate(s);
  const scene::SceneMesh* hull = nullptr;
  const scene::SceneMesh* fins = nullptr;
  for (const auto& m : s.meshes) {
    if (m.role == scene::MeshRole::kHull)
      hull = &m;
    if (m.role == scene::MeshRole::kAppendage)
      fins = &m;
  }
  ASSERT_NE(hull, nullptr);
  ASSERT_NE(fins, nullptr);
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
  EXPECT_EQ(fins->faces.size(), sides);
}

// Fins with the vortex-lattice lift model show their shed wakes, with circulation, trailing
// aft of the fins.
TEST(RunScene, VortexLatticeFinWakes) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"control.roll_stabiliser.mode=active_fins", "ship.hull.panels=400",
                           "appendages.1.lift={model: vortex-lattice}"});
  dynamics::Run run(c);
  for (int i = 0; i < 40; ++i) {
    ASSERT_TRUE(run.simulator().step(run.state(), 0.05).ok);
  }
  const scene::Scene s = scene::sceneOfRun(run);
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
