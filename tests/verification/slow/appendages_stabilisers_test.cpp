// The roll stabilisers of the paper's sections 3.3 and 3.4 on the S175 at Fr = 0.2 in
// bow-oblique regular waves near roll resonance (resources/cases/stabilisers_s175_fins.yaml):
// course keeping, roll reduction of each stabiliser against the no-fin run, servo limits, and
// a summary table (appendages_roll_reduction.csv and .json in the build folder).

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

struct ModeResult {
  double maxRoll = 0.0;     // deg, after the transient
  double headingMax = 0.0;  // deg
  double headingRms = 0.0;  // deg
  double rudderMax = 0.0;   // deg
  double finMax = 0.0;      // deg
  double rudderRate = 0.0;  // deg/s, largest between recorded rows
  double finRate = 0.0;     // deg/s
};

// Statistics after this time (waves ramped over 60 s, roll built up by then).
constexpr double kStatsFrom = 300.0;

ModeResult runMode(const std::string& mode) {
  const Case c = loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
                          {"control.roll_stabiliser.mode=" + mode});
  build::Run run(c);
  build::MemoryRecorder rec;
  const build::RunSummary s = run.execute(rec);
  EXPECT_EQ(s.reason, dynamics::StopReason::kCompleted) << mode << ": " << s.message;
  const auto t = rec.series("time_s");
  const auto roll = rec.series("roll_deg");
  const auto he = rec.series("heading_error_deg");
  const auto rudder = rec.series("rudder_deg");
  const bool fins = rec.column("fin_deg") >= 0;
  const auto fin = fins ? rec.series("fin_deg") : std::vector<double>(t.size(), 0.0);
  ModeResult r;
  double sumSq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    // Servo limits hold over the whole run.
    r.rudderMax = std::max(r.rudderMax, std::abs(rudder[i]));
    r.finMax = std::max(r.finMax, std::abs(fin[i]));
    if (i > 0) {
      const double dt = t[i] - t[i - 1];
      r.rudderRate = std::max(r.rudderRate, std::abs(rudder[i] - rudder[i - 1]) / dt);
      r.finRate = std::max(r.finRate, std::abs(fin[i] - fin[i - 1]) / dt);
    }
    if (t[i] < kStatsFrom)
      continue;
    r.maxRoll = std::max(r.maxRoll, std::abs(roll[i]));
    r.headingMax = std::max(r.headingMax, std::abs(he[i]));
    sumSq += he[i] * he[i];
    ++n;
  }
  r.headingRms = std::sqrt(sumSq / std::max(n, 1));
  return r;
}

TEST(AppendagesStabilisers, RollReductionCourseKeepingAndServoLimits) {
  const std::vector<std::string> modes{"no_fins", "fixed_fins", "active_fins", "force_fins",
                                       "rudder"};
  std::map<std::string, ModeResult> res;
  for (const std::string& m : modes)
    res[m] = runMode(m);
  const double base = res["no_fins"].maxRoll;
  ASSERT_GT(base, 2.0) << "the no-fin run should roll markedly near resonance";
  auto reduction = [&](const std::string& m) { return 1.0 - res[m].maxRoll / base; };
  for (const std::string& m : modes) {
    // The autopilot holds the course within 1 deg; servo limits (case: rudder 30 deg at
    // 6 deg/s, fins 25 deg at 15 deg/s) hold.
    EXPECT_LT(res[m].headingMax, 1.0) << m;
    EXPECT_LE(res[m].rudderMax, 30.0 + 1e-9) << m;
    EXPECT_LE(res[m].finMax, 25.0 + 1e-9) << m;
    EXPECT_LE(res[m].rudderRate, 6.0 * 1.001) << m;
    EXPECT_LE(res[m].finRate, 15.0 * 1.001) << m;
  }
  EXPECT_GT(reduction("fixed_fins"), 0.05);
  EXPECT_GE(reduction("active_fins"), 0.5);
  EXPECT_GE(reduction("force_fins"), 0.5);
  EXPECT_GE(reduction("rudder"), 0.2);
  EXPECT_LT(res["rudder"].headingRms, 2.0);
  EXPECT_GT(res["rudder"].rudderMax, 2.0) << "rudder roll stabilisation should move the rudder";
  // Summary table.
  std::ofstream csv(test::binaryPath("appendages_roll_reduction.csv"));
  std::ofstream json(test::binaryPath("appendages_roll_reduction.json"));
  csv << "mode,max_abs_roll_deg,roll_reduction,max_abs_heading_error_deg,"
         "rms_heading_error_deg,max_abs_rudder_deg,max_abs_fin_deg\n";
  json << "{\n  \"case\": \"stabilisers_s175_fins\",\n  \"stats_from_s\": " << kStatsFrom
       << ",\n  \"modes\": [\n";
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const ModeResult& r = res[modes[i]];
    csv << modes[i] << "," << r.maxRoll << "," << reduction(modes[i]) << "," << r.headingMax << ","
        << r.headingRms << "," << r.rudderMax << "," << r.finMax << "\n";
    json << "    {\"mode\": \"" << modes[i] << "\", \"max_abs_roll_deg\": " << r.maxRoll
         << ", \"roll_reduction\": " << reduction(modes[i])
         << ", \"max_abs_heading_error_deg\": " << r.headingMax
         << ", \"rms_heading_error_deg\": " << r.headingRms
         << ", \"max_abs_rudder_deg\": " << r.rudderMax << ", \"max_abs_fin_deg\": " << r.finMax
         << "}" << (i + 1 < modes.size() ? "," : "") << "\n";
  }
  json << "  ]\n}\n";
}

}  // namespace
}  // namespace seaway
