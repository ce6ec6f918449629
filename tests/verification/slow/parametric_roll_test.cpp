// Parametric roll of the S175 in regular head seas: large roll when the encounter frequency is
// near twice the natural roll frequency, decay away from it (PHYSICS.md section 3; the shape of
// the paper's Figure 3 "no tank" curve). Case: resources/cases/s175_parametric_roll.yaml.

#include <cmath>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

struct Result {
  double maxRoll;
  double lateRoll;  // max |roll| over the last 100 s
  double rollPeriod;
};

Result runAt(const std::string& frequency) {
  const Case c = loadCase(test::sourcePath("resources/cases/s175_parametric_roll.yaml"),
                          {"waves.frequency=" + frequency, "simulation.duration=700 s"});
  build::Run run(c);
  build::MemoryRecorder rec;
  const auto s = run.execute(rec);
  EXPECT_NE(s.reason, dynamics::StopReason::kDiverged) << s.message;
  const auto t = rec.series("time_s");
  const auto roll = rec.series("roll_deg");
  Result r{0.0, 0.0, run.built().naturalPeriods[1]};
  for (std::size_t i = 0; i < t.size(); ++i) {
    r.maxRoll = std::max(r.maxRoll, std::abs(roll[i]));
    if (t[i] > t.back() - 100.0)
      r.lateRoll = std::max(r.lateRoll, std::abs(roll[i]));
  }
  return r;
}

TEST(ParametricRoll, S175GrowsNearTwiceTheRollFrequencyAndDecaysAway) {
  // The band of large roll lies at encounter frequencies 0.58-0.66 rad/s: above twice the
  // calm-water roll frequency (0.50 rad/s), because the hull's mean GM in waves of about its own
  // length is larger than in calm water and the restoring hardens with heel.
  const Result in = runAt("0.62 rad/s");
  EXPECT_NEAR(in.rollPeriod, 25.0, 0.25);
  EXPECT_GT(in.maxRoll, 20.0);
  const Result low = runAt("0.36 rad/s");
  const Result high = runAt("0.78 rad/s");
  EXPECT_LT(low.lateRoll, 5.0);
  EXPECT_LT(high.lateRoll, 5.0);
}

}  // namespace
}  // namespace seaway
