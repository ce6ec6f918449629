// Hull-girder loads in the time domain (build/hull_girder_loads.h): the closure past the bow
// at every recorded step of an irregular-sea run at the body-nonlinear level. Past the bow the
// loads are the residual of the ship's equation of motion through them: the inertia of the
// mass distribution (the rigid-body equations written again, about the cut), its weight, the
// pressure on the instantaneous wetted hull summed over slabs of the hull cut at the stations,
// the radiation and scattering of the pressure on the wetted panels aft of each cut with the
// parts' impulse responses, and the roll damping, against the simulator's own assembly of the
// ship's forces and its state derivative.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "barge60_case.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

// The barge of tests/support/barge60_case.h with the loads' mass item (its roll radius the
// ship's kxx).
const std::string kBarge = "name: barge_loads_td\n" + test::kBarge60IrregularSea + R"(
simulation: {duration: 120 s, dt: 0.05 s, integrator: rk4, wave_ramp: 20 s}
output: {every: 0.1 s}
)" + test::kBarge60Loads;

const char* const kParts[6] = {"N_kN", "Qy_kN", "Qz_kN", "T_kNm", "My_kNm", "Mz_kNm"};

// Per load component of a run's record: its largest value over the barge's stations and the
// run, and the worst load past the bow against it (at least a thousandth of the largest of its
// kind, force or moment).
struct Closure {
  Vec6 largest = Vec6::Zero();
  Vec6 worst = Vec6::Zero();
};
Closure closureOf(const build::MemoryRecorder& rec) {
  Closure out;
  for (int d = 0; d < 6; ++d) {
    for (double x : {-20.0, -10.0, 0.0, 10.0, 20.0}) {
      char name[64];
      std::snprintf(name, sizeof name, "load_%gm_%s", x, kParts[d]);
      for (double v : rec.series(name))
        out.largest[d] = std::max(out.largest[d], std::abs(v));
    }
  }
  const double forces = out.largest.head<3>().maxCoeff();
  const double moments = out.largest.tail<3>().maxCoeff();
  for (int d = 0; d < 6; ++d) {
    const double scale = std::max(out.largest[d], 1e-3 * (d < 3 ? forces : moments));
    for (double v : rec.series(std::string("load_bow_") + kParts[d]))
      out.worst[d] = std::max(out.worst[d], std::abs(v) / scale);
  }
  return out;
}

class HullGirderLoadsRun : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    setenv("SEAWAY_CACHE_DIR", path("cache").c_str(), 1);
  }
};

TEST_F(HullGirderLoadsRun, ClosesAtEveryStepOfAnIrregularSea) {
  const Case c = loadCase(write("barge.yaml", kBarge));
  build::Run run(c);
  EXPECT_TRUE(run.built().warnings.empty());
  build::MemoryRecorder rec;
  const build::RunSummary s = run.execute(rec);
  ASSERT_EQ(s.reason, build::StopReason::kCompleted) << s.message;
  const Closure closure = closureOf(rec);
  for (int d = 0; d < 6; ++d) {
    EXPECT_GT(closure.largest[d], 1.0) << kParts[d];  // every component carries load in bow seas
    std::printf("%s: largest %.6g, worst closure %.3g of it\n", kParts[d], closure.largest[d],
                closure.worst[d]);
    EXPECT_LT(closure.worst[d], 1e-3) << kParts[d];  // the issue asks 0.5 %
  }
  // The statistics of the summary carry the loads.
  EXPECT_GT(s.stats.at("load_0m_My_kNm").maxAbs, 0.0);
}

// With the stabilisers' forces where they act: a passive U-tube tank aft, a passive moving
// mass forward and a pair of bilge keels as lifting surfaces, in beam seas: the loads still
// close at every step (the devices' forces on the hull with their inertia, the keels' lift
// and drag at their centres), and the tank's and the mass's stations show in the shear.
TEST_F(HullGirderLoadsRun, ClosesWithTheStabilisersForcesWhereTheyAct) {
  const std::string devices = R"(
devices:
  - {type: u-tube-tank, name: tank, position: [-15 m, 0 m, 1 m], centre_distance: 9 m,
     reservoir_width: 1.5 m, fill_height: 1 m, mass_fraction: 1 %, natural_period: 7 s,
     damping_ratio: 0.2}
  - {type: moving-mass, name: mass, mode: passive, mass_fraction: 0.5 %, position: [12 m, 0 m, 3 m],
     direction: [0, 1, 0], stroke: 4 m, tuning_period: 7 s, damping_ratio: 0.5}
appendages:
  - {name: keel, role: keel, position: [5 m, -5.9 m, -3.6 m], dihedral: 45 deg, span: 0.6 m,
     root_chord: 8 m, aspect_ratio: 0.2, mirrored: true}
)";
  const Case c = loadCase(write("barge.yaml", std::string(kBarge) + devices),
                          {"waves.heading=100 deg", "simulation.duration=80 s"});
  build::Run run(c);
  build::MemoryRecorder rec;
  const build::RunSummary s = run.execute(rec);
  ASSERT_EQ(s.reason, build::StopReason::kCompleted) << s.message;
  const Closure closure = closureOf(rec);
  for (int d = 0; d < 6; ++d) {
    std::printf("with the stabilisers, %s: largest %.6g, worst closure %.3g of it\n", kParts[d],
                closure.largest[d], closure.worst[d]);
    EXPECT_LT(closure.worst[d], 1e-3) << kParts[d];
  }
}

// A run resumed from a checkpoint records the loads of the uninterrupted run bit for bit (the
// parts' radiation histories are in the checkpoint).
TEST_F(HullGirderLoadsRun, AResumedRunRecordsTheSameLoads) {
  const Case c = loadCase(write("barge.yaml", kBarge), {"simulation.duration=40 s"});
  build::RunOptions first;
  first.checkpointEvery = 25.0;
  first.checkpointPath = path("checkpoint.bin");
  build::MemoryRecorder whole;
  build::Run(c).execute(whole, first);
  ASSERT_TRUE(std::filesystem::exists(path("checkpoint.bin")));
  build::RunOptions again;
  again.resumeFrom = path("checkpoint.bin");
  build::MemoryRecorder resumed;
  build::Run(c).execute(resumed, again);
  ASSERT_EQ(resumed.rows().size(), whole.rows().size());
  // The second run read the parts' coefficients from the cache the first one wrote.
  {
    build::Run third(c);
    const build::HullGirderLoads* loads = nullptr;
    for (const system::ModelSlot& slot : third.built().model->forces)
      if (auto* l = dynamic_cast<const build::HullGirderLoads*>(slot.model.get()))
        loads = l;
    ASSERT_NE(loads, nullptr);
    EXPECT_TRUE(loads->partsFromCache());
  }
  EXPECT_EQ(resumed.series("load_0m_My_kNm"), whole.series("load_0m_My_kNm"));
  EXPECT_EQ(resumed.series("load_bow_Qy_kN"), whole.series("load_bow_Qy_kN"));
}

// What the loads cannot place along the ship is refused, naming the key.
TEST_F(HullGirderLoadsRun, WhatTheLoadsCannotPlaceIsRefused) {
  const std::string file = write("barge.yaml", kBarge);
  struct Refusal {
    std::vector<std::string> sets;
    std::string says;
  };
  const Refusal refusals[] = {
      {{"hydrodynamics.level=body-linear"}, "body-nonlinear-fk"},
      {{"ship.speed=4 kn"}, "zero speed"},
      {{"hydrodynamics.added_mass={diagonal: [1e5, 1e5, 1e5, 0, 0, 0]}"},
       "radiation (constant coefficients)"},
  };
  for (const Refusal& r : refusals) {
    try {
      build::buildModel(loadCase(file, r.sets));
      ADD_FAILURE() << r.sets[0] << " was taken";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "loads.time_series") << e.what();
      EXPECT_NE(std::string(e.what()).find(r.says), std::string::npos) << e.what();
    }
  }
  // Without the time series the same cases build.
  EXPECT_NO_THROW(build::buildModel(
      loadCase(file, {"loads.time_series=false", "hydrodynamics.level=body-linear"})));
}

}  // namespace
}  // namespace seaway
