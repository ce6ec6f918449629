// Mutation fuzzing of the WAMIT readers (tests/support/text_fuzz.h): .1, .3 and .hst files
// written by the writers from a small database, then damaged, are either read or refused with
// an InputError naming the file; never another exception or a crash.

#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include "seaway/hydro/wamit.h"
#include "seaway_test.h"
#include "text_fuzz.h"

namespace seaway::hydro {
namespace {

CoefficientDatabase smallDatabase() {
  CoefficientDatabase db;
  db.rho = 1025.0;
  db.length = 10.0;
  db.omegas = {0.4, 0.8, 1.2, 1.6};
  db.headings = {0.0, kPi / 2.0, kPi};
  for (std::size_t i = 0; i < db.omegas.size(); ++i) {
    Mat6 a = Mat6::Identity() * (1e5 + 1e4 * double(i)), b = Mat6::Identity() * 3e4;
    a(2, 4) = a(4, 2) = -2e4;
    db.addedMass.push_back(a);
    db.damping.push_back(b);
    std::vector<Vec6c> row;
    for (std::size_t h = 0; h < db.headings.size(); ++h) {
      Vec6c x;
      for (int d = 0; d < 6; ++d)
        x[d] = {1e5 * (d + 1), -2e4 * double(h + 1)};
      row.push_back(x);
    }
    db.excitation.push_back(row);
  }
  db.addedMassInfinite = Mat6::Identity() * 9e4;
  db.restoring(2, 2) = 1e6;
  db.restoring(3, 3) = 2e7;
  db.restoring(4, 4) = 5e8;
  return db;
}

class WamitFuzz : public test::ScratchFolderTest {};

TEST_F(WamitFuzz, DamagedCoefficientFiles) {
  const CoefficientDatabase db = smallDatabase();
  writeWamit(path("ship"), db);
  std::mt19937 rng(17);
  for (const char* ext : {".1", ".3", ".hst"}) {
    const std::string damagedPath = path(std::string("damaged") + ext);
    const test::FuzzTally t = test::fuzzReader(test::fileText(path(std::string("ship") + ext)), 400,
                                               rng, damagedPath, [&](const std::string& text) {
                                                 test::writeText(damagedPath, text);
                                                 CoefficientDatabase read;
                                                 read.rho = db.rho;
                                                 read.length = db.length;
                                                 const std::string e = ext;
                                                 if (e == ".1")
                                                   readWamit1(damagedPath, read);
                                                 else if (e == ".3")
                                                   readWamit3(damagedPath, read);
                                                 else
                                                   readWamitHst(damagedPath, read);
                                               });
    std::printf("%s: %d read, %d refused\n", ext, t.accepted, t.refused);
    EXPECT_GT(t.accepted, 0);
    EXPECT_GT(t.refused, 0);
  }
}

// A .1 that is empty, binary or holds only the PER -1 / 0 limits, beside a valid .3: refused
// naming the .1 (a run crashed on the empty table before); a .1 without its .3 is refused too
// (the run went on without a diffraction force and said nothing).
TEST_F(WamitFuzz, FilesWithoutFrequenciesOrExcitationAreRefused) {
  const CoefficientDatabase db = smallDatabase();
  writeWamit(path("ship"), db);
  const std::string good1 = test::fileText(path("ship.1"));
  std::string limits;
  std::istringstream lines(good1);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    double period = 1.0;
    if (fields >> period && period <= 0.0)
      limits += line + "\n";
  }
  ASSERT_FALSE(limits.empty());
  std::string binary;
  for (int i = 0; i < 2000; ++i)
    binary += static_cast<char>((i * 131 + 7) % 256);
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"empty", ""}, {"binary", binary}, {"limits", limits}}) {
    test::writeText(path("ship.1"), text);
    try {
      readWamit(path("ship"), db.rho, db.g, db.length);
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ship.1"), std::string::npos) << e.what();
    }
  }
  test::writeText(path("ship.1"), good1);
  EXPECT_NO_THROW(readWamit(path("ship"), db.rho, db.g, db.length));
  std::filesystem::remove(path("ship.3"));
  try {
    readWamit(path("ship"), db.rho, db.g, db.length);
    ADD_FAILURE() << "read without the .3";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ship.3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace seaway::hydro
