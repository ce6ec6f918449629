// seaway hydrostatics, run as a program: JSON output for a box barge against closed forms
// (tests/data/reference/analytic_hydrostatics.csv, box_barge rows), and bad input.

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

// The number after "key": in a JSON text (NaN when the key is missing or null).
double jsonNumber(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const auto pos = json.find(tag);
  if (pos == std::string::npos) {
    ADD_FAILURE() << "no key " << key << " in\n" << json;
    return std::nan("");
  }
  const char* start = json.c_str() + pos + tag.size();
  char* end = nullptr;
  const double v = std::strtod(start, &end);
  return end == start ? std::nan("") : v;
}

// The [heel, gz] pairs of the "gz" list.
std::vector<std::pair<double, double>> jsonGz(const std::string& json) {
  std::vector<std::pair<double, double>> out;
  auto pos = json.find("\"gz\": [");
  if (pos == std::string::npos)
    return out;
  pos += 7;
  while (true) {
    pos = json.find_first_of("[]", pos);
    if (pos == std::string::npos || json[pos] == ']')
      break;
    char* end = nullptr;
    const double heel = std::strtod(json.c_str() + pos + 1, &end);
    const double gz = std::strtod(end + 1, &end);
    out.emplace_back(heel, gz);
    pos = json.find(']', pos) + 1;
  }
  return out;
}

const char* kBox = "--hull box:100,20,5,12";

TEST(CliHydrostatics, BoxJsonMatchesClosedForms) {
  const RunResult r = runSeaway(std::string("hydrostatics ") + kBox + " --kg 6 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string& j = r.output;
  EXPECT_REL_NEAR(jsonNumber(j, "volume_m3"), 10000.0, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "displacement_t"), 10250.0, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "draft_m"), 5.0, 1e-12);
  EXPECT_REL_NEAR(jsonNumber(j, "kb_m"), 2.5, 1e-9);
  EXPECT_NEAR(jsonNumber(j, "lcb_m"), 0.0, 1e-9);
  EXPECT_NEAR(jsonNumber(j, "tcb_m"), 0.0, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "awp_m2"), 2000.0, 1e-9);
  EXPECT_NEAR(jsonNumber(j, "lcf_m"), 0.0, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "it_m4"), 66666.66667, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "il_m4"), 1666666.667, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "bmt_m"), 6.666666667, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "bml_m"), 166.6666667, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "gmt_m"), 3.166666667, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "gml_m"), 163.1666667, 1e-9);
  for (const char* c : {"cb", "cm", "cw", "cp"})
    EXPECT_REL_NEAR(jsonNumber(j, c), 1.0, 1e-9);
  EXPECT_REL_NEAR(jsonNumber(j, "wetted_area_m2"), 100.0 * 20.0 + 2.0 * 120.0 * 5.0, 1e-9);
  EXPECT_NE(j.find("\"restoring_matrix\": ["), std::string::npos);
  EXPECT_EQ(j.find("\"gz\""), std::string::npos);
}

TEST(CliHydrostatics, BoxGzCurveIsWallSided) {
  const RunResult r = runSeaway(std::string("hydrostatics ") + kBox + " --kg 6 --gz 0:5:20 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto gz = jsonGz(r.output);
  ASSERT_EQ(gz.size(), 5u) << r.output;
  // GZ = sin(phi) (GM + BMt tan^2(phi) / 2) (wall-sided), GM = 3.1667 m, BMt = 6.6667 m.
  for (const auto& [deg, value] : gz) {
    const double phi = deg * 3.14159265358979323846 / 180.0;
    const double ref = std::sin(phi) * (19.0 / 6.0 + 20.0 / 6.0 * std::pow(std::tan(phi), 2));
    EXPECT_NEAR(value, ref, 1e-6) << deg;
  }
}

// --wave: a wave of no height is still water (the wall-sided formula above); a wave of the
// box's length changes GZ, the same on a crest as in a trough amidships (a prismatic hull over
// one whole wave length); nonsense waves are bad input naming --wave.
TEST(CliHydrostatics, GzOnAWave) {
  const std::string base = std::string("hydrostatics ") + kBox + " --kg 6 --gz 0:10:30 --json";
  const RunResult flat = runSeaway(base);
  const RunResult none = runSeaway(base + " --wave 100m,0m");
  ASSERT_EQ(none.status, 0) << none.output;
  const auto a = jsonGz(flat.output), b = jsonGz(none.output);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), 4u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i].second, b[i].second, 1e-6);
  const auto crest = jsonGz(runSeaway(base + " --wave 100m,5m").output);
  const auto trough = jsonGz(runSeaway(base + " --wave 100m,5m,50m").output);
  ASSERT_EQ(crest.size(), 4u);
  ASSERT_EQ(trough.size(), 4u);
  EXPECT_GT(std::abs(crest[1].second - a[1].second), 1e-3);
  EXPECT_NEAR(crest[1].second, trough[1].second, 1e-4);
  for (const char* bad : {" --wave 100m", " --wave 0m,1m", " --wave 100m,30m", " --wave 100m,2s",
                          " --wave 100,2,3,4"}) {
    const RunResult r = runSeaway(base + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.output.find("--wave"), std::string::npos) << bad << ": " << r.output;
  }
  EXPECT_EQ(runSeaway(std::string("hydrostatics ") + kBox + " --kg 6 --wave 100m,2m").status, 2);
}

TEST(CliHydrostatics, HeelTakesUnitsAndTableIsReadable) {
  const RunResult j = runSeaway(std::string("hydrostatics ") + kBox + " --heel '5 deg' --json");
  ASSERT_EQ(j.status, 0) << j.output;
  EXPECT_NEAR(jsonNumber(j.output, "heel_deg"), 5.0, 1e-9);
  // Heeled about the centreline, the wall-sided box keeps its volume.
  EXPECT_REL_NEAR(jsonNumber(j.output, "volume_m3"), 10000.0, 1e-9);
  EXPECT_TRUE(std::isnan(jsonNumber(j.output, "gmt_m")));  // no --kg: null
  const RunResult t = runSeaway(std::string("hydrostatics ") + kBox + " --draft 4m --kg 6");
  ASSERT_EQ(t.status, 0) << t.output;
  EXPECT_NE(t.output.find("GMt"), std::string::npos) << t.output;
  EXPECT_NE(t.output.find("8000"), std::string::npos) << t.output;  // volume at T = 4 m
}

TEST(CliHydrostatics, BadInputExitsWithStatus2) {
  struct Case {
    std::string args;
    std::string message;
  };
  const std::vector<Case> cases{
      {std::string(kBox) + " --draft -1", "--draft"},
      {std::string(kBox) + " --draft 40", "--draft"},
      {"--hull nonsense:1,2,3", "nonsense"},
      {"--hull /no/such/hull.stl", "hull.stl"},
      {std::string(kBox) + " --heel abc", "--heel"},
      {std::string(kBox) + " --heel '100 deg'", "--heel"},
      {std::string(kBox) + " --gz 0:5:60", "--kg"},
      {std::string(kBox) + " --kg 6 --gz 0:-5:60", "--gz"},
      {std::string(kBox) + " --frobnicate 1", "--frobnicate"},
      {"", "--hull"},
  };
  for (const Case& c : cases) {
    const RunResult r = runSeaway("hydrostatics " + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace seaway::test
