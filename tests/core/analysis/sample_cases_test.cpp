// Every sample case in resources/cases parses: plain cases with loadCase, sweep files with
// loadSweep and their base case with the sweep's fixed settings and first grid values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "seaway/analysis/sweep.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

bool isSweepFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("case:", 0) == 0)
      return true;
  return false;
}

TEST(SampleCases, AllLoad) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("resources/cases"))) {
    if (e.path().extension() != ".yaml")
      continue;
    ++count;
    SCOPED_TRACE(e.path().filename().string());
    try {
      if (isSweepFile(e.path())) {
        const analysis::SweepSpec s = analysis::loadSweep(e.path().string());
        std::vector<std::string> sets = s.fixed;
        for (const auto& [key, values] : s.grid) {
          ASSERT_FALSE(values.empty());
          sets.push_back(key + "=" + values.front());
        }
        const Case c = loadCase(s.casePath, sets);
        EXPECT_FALSE(c.name.empty());
      } else {
        const Case c = loadCase(e.path().string());
        EXPECT_FALSE(c.name.empty());
      }
    } catch (const InputError& err) {
      ADD_FAILURE() << err.what();
    }
  }
  EXPECT_GE(count, 15);
}

}  // namespace
}  // namespace seaway
