// Mutation fuzzing of the analysis readers (tests/support/text_fuzz.h): roll-decay records and
// the sample sweep files, damaged, are either read or refused with an InputError naming the
// file; never another exception or a crash. It found a range end that is not a number
// ({from: true rad/s}) escaping as std::invalid_argument.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "seaway/analysis/operability.h"
#include "seaway/analysis/optimise.h"
#include "seaway/analysis/roll1dof.h"
#include "seaway/analysis/roll_decay.h"
#include "seaway/analysis/sweep.h"
#include "seaway/error.h"
#include "seaway_test.h"
#include "text_fuzz.h"

namespace seaway::analysis {
namespace {

TEST(ReaderFuzz, DamagedRollRecords) {
  std::ostringstream csv;
  csv << "# free decay\ntime_s,roll_deg\n";
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    csv << t << "," << 8.0 * std::exp(-0.03 * t) * std::cos(0.7 * t) << "\n";
  }
  std::mt19937 rng(19);
  const test::FuzzTally t =
      test::fuzzReader(csv.str(), 600, rng, "decay.csv", [&](const std::string& text) {
        std::istringstream in(text);
        const RollRecord r = parseRollRecord(in, "decay.csv");
        analyseRollDecay(r);  // what a record is read for
      });
  std::printf("roll records: %d read, %d refused\n", t.accepted, t.refused);
  EXPECT_GT(t.accepted, 0);
  EXPECT_GT(t.refused, 0);
}

class GzTableFuzz : public test::ScratchFolderTest {};

// GZ curves for seaway roll1dof, damaged, then used for a short run on them.
TEST_F(GzTableFuzz, DamagedGzTables) {
  const std::string good =
      "# GZ, GM 1 m\nheel_deg,gz_m\n0,0\n10,0.17\n20,0.33\n30,0.45\n40,0.5\n50,0.45\n60,0.3\n"
      "70,0.05\n";
  std::mt19937 rng(29);
  const std::string damaged = path("gz.csv");
  const test::FuzzTally t = test::fuzzReader(good, 400, rng, damaged, [&](const std::string& text) {
    test::writeText(damaged, text);
    // A free decay from 20 deg on the table (roll1dof_test.cpp runs it parametrically).
    Roll1DofSpec s;
    s.naturalPeriod = 8.0;
    s.gm0 = 1.0;
    s.roll0 = 0.35;
    s.duration = 40.0;
    s.dt = 0.04;
    s.restoring = Roll1DofRestoring::kTable;
    s.gzTable = readGzTable(damaged);
    const Roll1DofResult r = simulateRoll1Dof(s);
    EXPECT_TRUE(std::isfinite(r.maxAbsRoll));
  });
  std::printf("GZ tables: %d read, %d refused\n", t.accepted, t.refused);
  EXPECT_GT(t.accepted, 0);
  EXPECT_GT(t.refused, 0);
}

class SweepFuzz : public test::ScratchFolderTest {};

TEST_F(SweepFuzz, DamagedSampleSweeps) {
  // The sweeps name their base case by a relative path: the cases go beside the damaged copy.
  const std::filesystem::path cases = test::sourcePath("resources/cases");
  for (const auto& e : std::filesystem::directory_iterator(cases))
    std::filesystem::copy_file(e.path(), m_dir / e.path().filename());
  std::mt19937 rng(23);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(cases)) {
    if (e.path().filename().string().find("sweep") == std::string::npos)
      continue;
    ++files;
    const std::string damagedPath = path("damaged_sweep.yaml");
    const test::FuzzTally t = test::fuzzReader(test::fileText(e.path().string()), 200, rng,
                                               damagedPath, [&](const std::string& text) {
                                                 test::writeText(damagedPath, text);
                                                 loadSweep(damagedPath);
                                               });
    std::printf("%s: %d read, %d refused\n", e.path().filename().c_str(), t.accepted, t.refused);
    EXPECT_GT(t.refused, 0);
  }
  EXPECT_GE(files, 2);
}

TEST_F(SweepFuzz, DamagedSampleOptimisations) {
  // As the sweeps: the base case beside the damaged copy; every damaged text is read or
  // refused with an InputError (fuzzReader fails on anything else).
  const std::filesystem::path cases = test::sourcePath("resources/cases");
  for (const auto& e : std::filesystem::directory_iterator(cases))
    std::filesystem::copy_file(e.path(), m_dir / e.path().filename());
  std::mt19937 rng(29);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(cases)) {
    if (e.path().filename().string().find("optimise") == std::string::npos)
      continue;
    ++files;
    const std::string damagedPath = path("damaged_optimise.yaml");
    const test::FuzzTally t = test::fuzzReader(test::fileText(e.path().string()), 300, rng,
                                               damagedPath, [&](const std::string& text) {
                                                 test::writeText(damagedPath, text);
                                                 analysis::loadOptimise(damagedPath);
                                               });
    std::printf("%s: %d read, %d refused\n", e.path().filename().c_str(), t.accepted, t.refused);
    EXPECT_GT(t.refused, 0);
    EXPECT_GT(t.accepted, 0);
  }
  EXPECT_GE(files, 1);
}

TEST_F(SweepFuzz, DamagedSampleAssessments) {
  // The ship variants and the scatter diagram beside the damaged copy, as in the repository.
  const std::filesystem::path root = test::sourcePath("resources");
  std::filesystem::create_directories(m_dir / "cases");
  std::filesystem::create_directories(m_dir / "assessments");
  for (const char* folder : {"cases", "assessments"}) {
    for (const auto& e : std::filesystem::directory_iterator(root / folder))
      std::filesystem::copy_file(e.path(), m_dir / folder / e.path().filename(),
                                 std::filesystem::copy_options::overwrite_existing);
  }
  std::mt19937 rng(31);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(root / "assessments")) {
    if (e.path().extension() != ".yaml")
      continue;
    ++files;
    // A sample reads as it is.
    EXPECT_NO_THROW(analysis::loadAssessment(e.path().string())) << e.path();
    const std::string damagedPath = (m_dir / "assessments" / "damaged.yaml").string();
    const test::FuzzTally t = test::fuzzReader(test::fileText(e.path().string()), 300, rng,
                                               damagedPath, [&](const std::string& text) {
                                                 test::writeText(damagedPath, text);
                                                 analysis::loadAssessment(damagedPath);
                                               });
    std::printf("%s: %d read, %d refused\n", e.path().filename().c_str(), t.accepted, t.refused);
    EXPECT_GT(t.refused, 0);
    EXPECT_GT(t.accepted, 0);
  }
  EXPECT_GE(files, 1);
}

// The complex-key finding of fuzz_case (see CaseFuzz.AKeyThatIsAListIsAnInputErrorNamingItsLine)
// in a sweep file's grid and set blocks.
TEST_F(SweepFuzz, AKeyThatIsAListIsAnInputError) {
  const std::string file = path("complex_sweep.yaml");
  for (const char* text : {"case: c.yaml\ngrid:\n  ? [ship.kg]\n  : [1, 2]\n",
                           "case: c.yaml\nset:\n  ? {a: 1}\n  : 2\ngrid: {ship.kg: [1]}\n"}) {
    test::writeText(file, text);
    try {
      (void)loadSweep(file);
      FAIL() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 3) << text;
      EXPECT_NE(std::string(e.what()).find("plain name"), std::string::npos) << e.what();
    }
  }
}

// Found by fuzz_roll_record (packaging/fuzz.sh; tests/data/README.md): a record whose estimate
// from its peaks diverges threw a plain Error from the fit (exit 1, as if a run had failed);
// it is a record this model cannot fit, an InputError naming the file.
TEST(ReaderFuzz, ARecordTheFitCannotStartFromIsAnInputError) {
  const std::string path = test::dataPath("fuzz/roll_record_diverging_estimate.csv");
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  try {
    const RollRecord r = parseRollRecord(in, path);
    (void)fitRollDecay(r);
    SUCCEED() << "fitted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path) << e.what();
  }
}

// Found by fuzz_roll_record (tests/data/README.md): a damaged record drove the fit to a natural
// frequency far beyond its sampling, where each simulation took billions of RK4 steps (25 s and
// more per evaluation). Such parameters are not simulated (NaN: a failed step for the fit).
TEST(ReaderFuzz, ParametersTheSamplingCannotResolveAreNotSimulated) {
  RollDecayParameters p;
  p.omega0 = 1e7;  // rad/s: a period of 0.6 microseconds against samples 0.1 s apart
  std::vector<double> time;
  for (int i = 0; i <= 93; ++i)
    time.push_back(0.1 * i);
  const std::vector<double> roll = simulateRollDecay(p, 0.1, 0.0, time);
  ASSERT_EQ(roll.size(), time.size());
  EXPECT_EQ(roll[0], 0.1);
  for (std::size_t i = 1; i < roll.size(); ++i)
    EXPECT_TRUE(std::isnan(roll[i])) << i;
  // A resolvable one is simulated as before.
  p.omega0 = 0.5;
  EXPECT_TRUE(std::isfinite(simulateRollDecay(p, 0.1, 0.0, time).back()));
  // And the records themselves end, fitted or refused as bad input.
  for (const char* name :
       {"fuzz/roll_record_unresolvable_fit_timeout.csv", "fuzz/roll_record_slow_fit_timeout.csv"}) {
    const std::string path = test::dataPath(name);
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in) << path;
    try {
      const RollRecord r = parseRollRecord(in, path);
      (void)fitRollDecay(r);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << e.what();
    }
  }
}

}  // namespace
}  // namespace seaway::analysis
