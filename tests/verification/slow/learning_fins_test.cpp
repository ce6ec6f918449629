// The paper's section 3.5 sample (resources/cases/boat45_beam_seas_fins.yaml): a 45 ft boat
// with two small fins at 5 kn in beam seas of sea state 3. The self-learning neural-network
// controller, trained in one run and carried on from its saved weights in a second run over
// the same sea, cuts the maximum roll by at least 30 % against no fins, beats the
// conventional fin law (delta = -K p, K = 3 s) on maximum roll, and keeps the fins within
// their servo limits.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway_test.h"

namespace seaway {
namespace {

struct Result {
  build::RunSummary summary;
  double maxFin = 0.0;
};

Result run(const std::vector<std::string>& sets) {
  const Case c = loadCase(test::sourcePath("resources/cases/boat45_beam_seas_fins.yaml"), sets);
  build::Run r(c);
  std::ostringstream sink;
  build::CsvRecorder rec(sink);
  Result out;
  out.summary = r.execute(rec);
  // Both fins follow one servo; no column without fins.
  if (const auto it = out.summary.stats.find("fin_deg"); it != out.summary.stats.end())
    out.maxFin = it->second.maxAbs;
  return out;
}

TEST(LearningFins, NeuralControllerAgainstNoFinsAndTheConventionalLaw) {
  const auto weights = std::filesystem::temp_directory_path() /
                       ("seaway_boat45_weights_" + std::to_string(::getpid()) + ".txt");
  const Result none = run({"control.roll_stabiliser.mode=no_fins"});
  const Result conventional = run({"control.roll_stabiliser.mode=active_fins"});
  const Result training = run({"control.roll_stabiliser.network.weights_out=" + weights.string()});
  ASSERT_TRUE(std::filesystem::exists(weights));
  const Result trained = run({"control.roll_stabiliser.network.weights_in=" + weights.string()});
  std::filesystem::remove(weights);
  const auto maxRoll = [](const Result& r) { return r.summary.stats.at("roll_deg").maxAbs; };
  const auto rmsRoll = [](const Result& r) { return r.summary.stats.at("roll_deg").rms(); };
  std::printf(
      "max roll: no fins %.2f deg, conventional %.2f, learning (first run) %.2f, "
      "learning (trained) %.2f\n"
      "rms roll: no fins %.2f deg, conventional %.2f, learning (first run) %.2f, "
      "learning (trained) %.2f\n",
      maxRoll(none), maxRoll(conventional), maxRoll(training), maxRoll(trained), rmsRoll(none),
      rmsRoll(conventional), rmsRoll(training), rmsRoll(trained));
  EXPECT_LE(maxRoll(trained), 0.7 * maxRoll(none));
  EXPECT_LT(maxRoll(trained), maxRoll(conventional));
  EXPECT_LE(trained.maxFin, 25.0 + 1e-9);
  EXPECT_LE(training.maxFin, 25.0 + 1e-9);
  EXPECT_GT(trained.maxFin, 5.0);  // the fins work
}

}  // namespace
}  // namespace seaway
