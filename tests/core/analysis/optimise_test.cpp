// The optimisation driver (analysis/optimise) on functions whose minima are known in closed
// form, with NLopt's real algorithms: a bounded quadratic (BOBYQA), a constrained one whose
// optimum sits on the constraint (COBYLA: the nearest point of the half plane x + y >= 1 to the
// origin is (1/2, 1/2)), Rosenbrock's valley (Nelder-Mead); a history replayed without
// evaluating again and refused when it belongs to another optimisation; the history file read
// back bit for bit and refused when damaged; and the optimisation file's errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "seaway/analysis/crew_criteria.h"
#include "seaway/analysis/optimise.h"
#include "seaway/analysis/spectral_response.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

OptimiseSpec twoParameters(OptimiseAlgorithm a) {
  OptimiseSpec s;
  s.path = "synthetic.yaml";
  s.algorithm = a;
  s.parameters = {{"a.x", "", -5.0, 5.0, 4.0, 1.0}, {"a.y", "m", -5.0, 5.0, 4.0, 1.0}};
  s.objective = {{"f", 1.0}};
  s.maxEvaluations = 400;
  s.tolerance = 1e-6;
  return s;
}

TEST(Optimise, BobyqaFindsTheMinimumOfABoundedQuadratic) {
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kBobyqa);
  // The unconstrained minimum (3, -7) lies outside y >= -5: the answer is (3, -5).
  int calls = 0;
  const auto f = [&](const std::vector<double>& x) {
    ++calls;
    return std::vector<double>{std::pow(x[0] - 3.0, 2) + 2.0 * std::pow(x[1] + 7.0, 2) + 1.0};
  };
  const OptimiseResult r = optimise(s, f);
  const auto& b = r.history[r.best];
  EXPECT_NEAR(b.x[0], 3.0, 1e-5);
  EXPECT_NEAR(b.x[1], -5.0, 1e-9);
  EXPECT_NEAR(b.objective, 9.0, 1e-8);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_EQ(calls, static_cast<int>(r.history.size()));
  for (const auto& e : r.history) {
    EXPECT_GE(e.x[1], -5.0);  // never outside the bounds
    EXPECT_LE(e.x[0], 5.0);
  }
}

TEST(Optimise, CobylaFindsTheConstrainedOptimumOnTheConstraint) {
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kCobyla);
  s.objective = {{"r2", 1.0}};
  s.constraints = {{"sum", std::nullopt, 1.0}};  // x + y >= 1
  const auto f = [](const std::vector<double>& x) {
    return std::vector<double>{x[0] * x[0] + x[1] * x[1], x[0] + x[1]};
  };
  const OptimiseResult r = optimise(s, f);
  const auto& b = r.history[r.best];
  EXPECT_NEAR(b.x[0], 0.5, 1e-4);
  EXPECT_NEAR(b.x[1], 0.5, 1e-4);
  EXPECT_GE(b.metrics[1], 1.0);  // the best meets the constraint
  EXPECT_NEAR(b.objective, 0.5, 1e-4);
}

TEST(Optimise, NelderMeadFollowsRosenbrocksValley) {
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kNelderMead);
  s.parameters[0].start = -1.2;
  s.parameters[1].start = 1.0;
  s.maxEvaluations = 2000;
  const auto f = [](const std::vector<double>& x) {
    return std::vector<double>{100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2)};
  };
  const OptimiseResult r = optimise(s, f);
  const auto& b = r.history[r.best];
  EXPECT_NEAR(b.x[0], 1.0, 1e-3);
  EXPECT_NEAR(b.x[1], 1.0, 2e-3);
  EXPECT_LT(b.objective, 1e-6);
}

TEST(Optimise, AHistoryIsReplayedAndTheRunGoesOnAsIfNeverStopped) {
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kBobyqa);
  int calls = 0;
  const auto f = [&](const std::vector<double>& x) {
    ++calls;
    return std::vector<double>{std::pow(x[0] - 1.0, 2) + std::pow(x[1] - 2.0, 4) + x[0] * x[1]};
  };
  const OptimiseResult whole = optimise(s, f);
  ASSERT_GT(whole.history.size(), 8u);
  // Stopped after 6 evaluations (the state a kill leaves: the history saved after each).
  OptimiseSpec first = s;
  first.maxEvaluations = 6;
  const OptimiseResult part = optimise(first, f);
  ASSERT_EQ(part.history.size(), 6u);
  calls = 0;
  const OptimiseResult resumed = optimise(s, f, part.history);
  EXPECT_EQ(calls, static_cast<int>(whole.history.size()) - 6);  // the 6 not run again
  ASSERT_EQ(resumed.history.size(), whole.history.size());
  for (std::size_t k = 0; k < whole.history.size(); ++k) {
    EXPECT_EQ(
        std::memcmp(resumed.history[k].x.data(), whole.history[k].x.data(), 2 * sizeof(double)), 0)
        << "evaluation " << k + 1;
    EXPECT_EQ(resumed.history[k].objective, whole.history[k].objective);
    EXPECT_EQ(resumed.history[k].replayed, k < 6);
  }
  EXPECT_EQ(resumed.best, whole.best);

  // A history whose third candidate is not the one the algorithm asks for is another's.
  std::vector<OptimiseEvaluation> other = part.history;
  other[2].x[1] += 1e-12;
  EXPECT_THROW(optimise(s, f, other), InputError);
}

TEST(Optimise, AnEvaluationThatFailsStopsTheOptimisationWithItsMessage) {
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kBobyqa);
  int calls = 0;
  std::size_t saved = 0;
  const auto f = [&](const std::vector<double>& x) -> std::vector<double> {
    if (++calls == 4)
      throw Error("the candidate capsized");
    return {x[0] * x[0] + x[1] * x[1]};
  };
  try {
    optimise(s, f, {}, [&](const OptimiseResult& r) { saved = r.history.size(); });
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("capsized"), std::string::npos);
  }
  EXPECT_EQ(saved, 3u);  // the evaluations before it were handed on (saved)
}

TEST(Optimise, TheHistoryReadsBackBitForBitAndDamageIsRefused) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("seaway_optimise_history_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  OptimiseSpec s = twoParameters(OptimiseAlgorithm::kBobyqa);
  OptimiseResult r;
  r.history = {{{0.1, 1.0 / 3.0}, 2.0 / 7.0, {2.0 / 7.0}, false},
               {{-4.9999999999999991, 1e-300}, 5e-324, {5e-324}, false}};
  std::ostringstream o;
  writeOptimiseHistory(o, s, "00ff", r);
  const std::string good = o.str();
  test::writeText(dir / "h.csv", good);
  const auto back = readOptimiseHistory((dir / "h.csv").string(), s, "00ff");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(std::memcmp(back[k].x.data(), r.history[k].x.data(), 2 * sizeof(double)), 0);
    EXPECT_EQ(back[k].objective, r.history[k].objective);
    EXPECT_EQ(back[k].metrics, r.history[k].metrics);
  }
  auto refused = [&](const std::string& text, const std::string& fingerprint, int line,
                     const std::string& words) {
    test::writeText(dir / "bad.csv", text);
    try {
      readOptimiseHistory((dir / "bad.csv").string(), s, fingerprint);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.csv"), std::string::npos) << e.what();
    }
  };
  refused(good, "1234", 1, "fingerprint");
  refused("", "00ff", 1, "empty");
  refused("# seaway optimise cobyla 00ff\n", "00ff", 1, "algorithm");
  refused("# seaway optimise bobyqa 00ff\nevaluation,x,objective,f\n", "00ff", 2, "columns");
  const std::string garbage = good.substr(0, good.size() - 1) + "x\n";  // the last cell
  refused(garbage, "00ff", 4, "not a finite number");
  refused(good + "3,1,2\n", "00ff", 5, "fields");
  refused(good + "7,1,2,3,4\n", "00ff", 5, "out of order");
  refused(good + "3,1,2,inf,4\n", "00ff", 5, "finite");
  std::filesystem::remove_all(dir);
}

TEST(Optimise, FrequencyDomainMetricsAreSpectralChannels) {
  SpectralResponse r;
  r.channels = {{"roll_deg", 4.0, 1.0, 2.0, 12.0}, {"tank_tau_deg", 9.0, 4.0, 3.0, 9.4}};
  EXPECT_EQ(spectralMetric(r, "rms_roll_deg"), 2.0);
  EXPECT_EQ(spectralMetric(r, "roll_deg.std"), 2.0);
  EXPECT_EQ(spectralMetric(r, "tank_tau_deg.rms"), 3.0);
  EXPECT_EQ(spectralMetric(r, "tank_tau_deg.tz"), 9.4);
  // The crew criteria of an acceleration: Wf RMS, two hours' dose, O'Hanlon-McCauley.
  SpectralChannel acc{"bridge_vertical_acceleration_m_s2", 0.25, 0.25 * 0.64, 0.5, 7.85, 0.16};
  r.channels.push_back(acc);
  EXPECT_DOUBLE_EQ(spectralMetric(r, "bridge_vertical_acceleration_m_s2.wf_rms"), 0.4);
  EXPECT_DOUBLE_EQ(spectralMetric(r, "bridge_vertical_acceleration_m_s2.msdv_2h"),
                   0.4 * std::sqrt(7200.0));
  EXPECT_DOUBLE_EQ(spectralMetric(r, "bridge_vertical_acceleration_m_s2.msi_pct"),
                   motionSicknessIncidence(std::sqrt(2.0 / std::acos(-1.0)) * 0.5, 0.8));
  for (const char* bad : {"max_abs_roll_deg", "roll_deg.max_abs", "heave_m.rms", "roll"}) {
    try {
      spectralMetric(r, bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

class OptimiseFile : public test::ScratchFolderTest {};

TEST_F(OptimiseFile, ErrorsNameTheFileTheLineAndTheKey) {
  write("case.yaml", "name: c\n");
  auto refused = [&](const std::string& text, int line, const std::string& key,
                     const std::string& words) {
    const std::string p = write("opt.yaml", text);
    try {
      loadOptimise(p);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p);
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  const std::string head = "case: case.yaml\nobjective: rms_roll_deg\n";
  refused(head + "parameters:\n  a.b: {min: 15 s, max: 40 deg, start: 20 s}\n", 4, "max",
          "unit of min");
  refused(head + "parameters:\n  a.b: {min: 15 s, max: 40 s, start: 41 s}\n", 4, "start", "within");
  refused(head + "parameters:\n  a.b: {min: 15 s, max: 10 s, start: 12 s}\n", 4, "max", "above");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1.5, step: 0}\n", 4, "step",
          "positive");
  refused(head + "parameters:\n  a.b: {min: x, max: 2, start: 1}\n", 4, "min", "finite");
  refused(head + "parameters: {}\n", 3, "parameters", "at least one");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nconstraints:\n  m: {max: 1}\n", 6,
          "constraints", "cobyla");
  refused(head +
              "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nalgorithm: cobyla\n"
              "constraints:\n  m: {}\n",
          7, "constraints", "max, min");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nalgorithm: simplex\n", 5,
          "algorithm", "");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nmax_evaluations: 0\n", 5,
          "max_evaluations", "");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\ntolerance: 2\n", 5, "tolerance",
          "below 1");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nseeds: [1, 1]\n", 5, "seeds",
          "twice");
  refused(head + "parameters:\n  waves.seed: {min: 1, max: 2, start: 1}\n", 4, "waves.seed",
          "seeds");
  refused(
      "case: case.yaml\nobjective: {rms_roll_deg: 0}\nparameters:\n  a: {min: 1, max: 2, "
      "start: 1}\n",
      2, "objective", "weight");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nspeed: 3\n", 5, "speed", "");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nmethod: frequency\nseeds: 3\n", 6,
          "seeds", "no seeds");
  refused(head +
              "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nmethod: frequency\n"
              "stats_from: 10 s\n",
          6, "stats_from", "transient");
  refused(head + "parameters:\n  a.b: {min: 1, max: 2, start: 1}\nmethod: spectral\n", 5, "method",
          "");
}

TEST_F(OptimiseFile, ReadsParametersUnitsObjectiveAndSeeds) {
  write("case.yaml", "name: c\n");
  const std::string p = write("opt.yaml",
                              "case: case.yaml\n"
                              "set: {simulation.duration: 60 s}\n"
                              "parameters:\n"
                              "  devices.0.natural_period: {min: 15 s, max: 40 s, start: 38 s}\n"
                              "  devices.0.damping_ratio: {min: 0.05, max: 0.4, start: 0.1, "
                              "step: 0.05}\n"
                              "objective: {rms_roll_deg: 1, tank_tau_deg.rms: -0.5}\n"
                              "seeds: 3\nstats_from: 2 min\nmax_evaluations: 12\n");
  const OptimiseSpec s = loadOptimise(p);
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].unit, "s");
  EXPECT_DOUBLE_EQ(s.parameters[0].step, 2.5);  // a tenth of the range
  EXPECT_EQ(s.parameters[1].unit, "");
  EXPECT_DOUBLE_EQ(s.parameters[1].step, 0.05);
  EXPECT_EQ(s.seeds, (std::vector<long>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(s.statsFrom, 120.0);
  EXPECT_EQ(s.objective[1].weight, -0.5);
  const auto sets = s.sets({24.25, 0.125}, 2);
  EXPECT_EQ(sets, (std::vector<std::string>{"simulation.duration=60 s",
                                            "devices.0.natural_period=24.25 s",
                                            "devices.0.damping_ratio=0.125", "waves.seed=2"}));
}

}  // namespace
}  // namespace seaway::analysis
