// The device registry (case/components.h): every registered type, whatever it is, parses the
// entry it places, builds a model that runs, publishes the signals and takes the commands it
// lists, draws itself where it sits, and is documented key by key; the parser's errors name
// the registered types and keys. A new type registered in core/src/devices/registry.cpp is
// checked here without a line of this file changing.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "boat45_case.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/case/components.h"
#include "seaway/error.h"
#include "seaway/scene/scene.h"
#include "seaway/system/force_model.h"
#include "seaway/view/run_scene.h"

namespace seaway {
namespace {

// A 45 ft Wigley hull, body-nonlinear Froude-Krylov, beam seas; the entry appended.
std::string boatWith(const std::string& entry) {
  return "name: registry\n" + test::kBoat45BeamSeas +
         "simulation: {duration: 2 s, dt: 0.02 s, dofs: [heave, roll, pitch], wave_ramp: 1 s}\n"
         R"(devices:
  - )" + entry +
         "\n";
}

TEST(DeviceRegistry, TypesAreUniqueAndDocumentedKeyByKey) {
  const auto& types = deviceTypes();
  ASSERT_GE(types.size(), 2u);
  const std::string docs = deviceDocs();
  std::set<std::string> names;
  for (const DeviceType* t : types) {
    SCOPED_TRACE(t->type);
    EXPECT_TRUE(names.insert(t->type).second) << "registered twice";
    EXPECT_EQ(findDeviceType(t->type), t);
    EXPECT_FALSE(t->menu.empty());
    EXPECT_NE(docs.find("`type: " + t->type + "`"), std::string::npos);
    ASSERT_TRUE(t->parse && t->place);
    std::set<std::string> keys;
    for (const ComponentKey& k : t->keys) {
      EXPECT_TRUE(keys.insert(k.name).second) << k.name << " declared twice";
      EXPECT_NE(docs.find("| `" + k.name + "` |"), std::string::npos) << k.name;
      EXPECT_FALSE(k.meaning.empty()) << k.name;
      EXPECT_FALSE(k.fallback.empty()) << k.name;
      EXPECT_EQ(deviceKeyQuantity(t->type, k.name), k.quantity) << k.name;
    }
    EXPECT_EQ(t->keyNames().size(), t->keys.size() + 1);  // and `type`
  }
  EXPECT_FALSE(findDeviceType("bilge-pump"));
  EXPECT_FALSE(deviceKeyQuantity("bilge-pump", "position"));
  EXPECT_EQ(deviceKeyQuantity("u-tube-tank", "centre_distance"), Quantity::kLength);
  EXPECT_EQ(deviceKeyQuantity("moving-mass", "servo_time"), Quantity::kTime);
  EXPECT_FALSE(deviceKeyQuantity("moving-mass", "mode"));
}

TEST(DeviceRegistry, EveryPlacedEntryParsesBuildsRunsAndIsDrawnWhereItSits) {
  for (const DeviceType* t : deviceTypes()) {
    SCOPED_TRACE(t->type);
    PlaceContext where;
    where.index = 4;
    where.picked = Vec3(-1.5, 1.0, 0.3);
    where.length = 13.716;
    where.beam = 4.2;
    where.draft = 1.1;
    where.keelZ = -1.1;
    const PlacedEntry placed = t->place(where);
    const Case c = parseCase(boatWith(placed.yaml), "registry.yaml");
    ASSERT_EQ(c.devices.entries.size(), 1u);
    const DeviceEntry& entry = *c.devices.entries[0];
    EXPECT_EQ(entry.key, "devices.0");
    EXPECT_EQ(entry.line, 13);
    EXPECT_NE(entry.name.find('4'), std::string::npos) << entry.name;  // numbered as placed
    // Its channels are on the built model's bus, of the kind it says.
    build::Run run(c);
    const system::SignalBus& bus = run.built().model->bus;
    for (const std::string& s : entry.sensors()) {
      ASSERT_GE(bus.find(s), 0) << s;
      EXPECT_EQ(bus.channel(bus.find(s)).kind, system::ChannelKind::kSensor) << s;
    }
    for (const std::string& s : entry.commands()) {
      ASSERT_GE(bus.find(s), 0) << s;
      EXPECT_EQ(bus.channel(bus.find(s)).kind, system::ChannelKind::kCommand) << s;
    }
    // The run completes and records the device's columns.
    build::MemoryRecorder recorder;
    const auto summary = run.execute(recorder);
    EXPECT_EQ(summary.reason, dynamics::StopReason::kCompleted) << summary.message;
    bool hasColumn = false;
    for (const std::string& col : run.columns())
      hasColumn = hasColumn || col.rfind(entry.name + "_", 0) == 0;
    EXPECT_TRUE(hasColumn);
    // Drawn by its force model's hook at the last recorded frame: markers placed in the body
    // frame (the hook at the identity pose, reading the frame's columns) carried by the ship's
    // pose into the run's scene.
    std::vector<double> row;
    run.currentRow(row);
    const std::vector<std::string> columns = run.columns();
    system::DrawContext body;
    const auto draw = [&](const system::DrawContext& ctx) {
      scene::Scene out;
      for (const system::ModelSlot& slot : run.built().model->forces)
        slot.model->draw(ctx, out);
      return out;
    };
    // Where it was placed: without recorded columns (a moving mass at its track origin).
    const scene::Scene atRest = draw(body);
    ASSERT_FALSE(atRest.markers.empty()) << entry.name;
    EXPECT_LT((atRest.markers[0].points.at(0) - placed.position).norm(), 1e-9) << entry.name;
    body.column = [&](const std::string& name) -> std::optional<double> {
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name)
          return row[i];
      return std::nullopt;
    };
    const scene::Scene own = draw(body);
    const scene::Scene s = view::sceneOfRun(run, view::RunSceneOptions{});
    const auto kin = run.simulator().kinematics(run.state().t, run.state().x);
    for (const scene::MarkerSet& set : own.markers) {
      const auto drawn =
          std::find_if(s.markers.begin(), s.markers.end(),
                       [&](const scene::MarkerSet& m) { return m.name == set.name; });
      ASSERT_NE(drawn, s.markers.end()) << set.name;
      ASSERT_EQ(drawn->points.size(), set.points.size()) << set.name;
      for (std::size_t i = 0; i < set.points.size(); ++i) {
        const Vec3 expected = kin.R_EB * set.points[i] + kin.eta.head<3>();
        EXPECT_LT((drawn->points[i] - expected).norm(), 1e-6) << set.name;
      }
    }
    // And none with the devices hidden.
    view::RunSceneOptions hidden;
    hidden.showDevices = false;
    EXPECT_TRUE(view::sceneOfRun(run, hidden).markers.empty()) << entry.name;
  }
}

TEST(DeviceRegistry, ErrorsNameTheRegisteredTypesAndKeys) {
  try {
    parseCase(boatWith("{type: bilge-pump}"), "registry.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("registry.yaml:13"), std::string::npos) << m;
    EXPECT_NE(m.find("devices.0.type"), std::string::npos) << m;
    for (const DeviceType* t : deviceTypes())
      EXPECT_NE(m.find(t->type), std::string::npos) << m;
  }
  for (const DeviceType* t : deviceTypes()) {
    PlacedEntry placed = t->place(PlaceContext{});
    placed.yaml.insert(placed.yaml.size() - 1, ", colour: red");
    try {
      parseCase(boatWith(placed.yaml), "registry.yaml");
      ADD_FAILURE() << t->type;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("devices.0.colour"), std::string::npos) << m;
      for (const ComponentKey& k : t->keys)
        EXPECT_NE(m.find(k.name), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace seaway
