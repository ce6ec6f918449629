// Green water through the command line: the sample cases under resources/cases, the volume
// balance in the time series at every recorded step, the freeing ports against a held list,
// and bad input in the `green_water` section.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "seaway_test.h"

namespace seaway::test {
namespace {

const std::string kCases = std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/";

class CliGreenWater : public ScratchFolderTest {};

// The water on deck equals what came in less what went out, at every row.
void expectBalance(const CsvTable& t, double initial) {
  double worst = 0.0, in = 0.0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const double v = t.number(r, "green_water_m3");
    in = std::max(in, t.number(r, "green_water_in_m3"));
    worst = std::max(worst, std::abs(v - (initial + t.number(r, "green_water_in_m3") -
                                          t.number(r, "green_water_out_m3"))));
  }
  EXPECT_LT(worst, 1e-6 * std::max(in + initial, 1.0)) << "in " << in;
}

TEST_F(CliGreenWater, HeadSeasShipWaterOverTheBowAndBalanceIt) {
  const RunResult r =
      runSeaway("run " + kCases + "s175_green_water_head_seas.yaml --quiet --out " + path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  const CsvTable t = readCsv(path("out/timeseries.csv"));
  ASSERT_GT(t.rows.size(), 400u);
  double most = 0.0, load = 0.0, breakwater = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    most = std::max(most, t.number(i, "green_water_m3"));
    load = std::max(load, t.number(i, "deck_load_kN"));
    breakwater = std::max(breakwater, std::abs(t.number(i, "breakwater_load_kN")));
  }
  std::printf(
      "S175 head seas: at most %.0f m3 on deck, deck load up to %.0f kN, breakwater "
      "%.0f kN; %.0f m3 in, %.0f m3 out in 120 s\n",
      most, load, breakwater, t.number(t.rows.size() - 1, "green_water_in_m3"),
      t.number(t.rows.size() - 1, "green_water_out_m3"));
  EXPECT_GT(most, 50.0);
  EXPECT_GT(load, 500.0);
  EXPECT_GT(breakwater, 10.0);
  expectBalance(t, 0.0);
  // No water before the waves have grown (the ramp of 20 s).
  EXPECT_EQ(t.number(20, "green_water_in_m3"), 0.0);
}

double meanRoll(const CsvTable& t, double from) {
  double s = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (t.number(i, "time_s") >= from) {
      s += t.number(i, "roll_deg");
      ++n;
    }
  return s / n;
}

TEST_F(CliGreenWater, TrappedWaterHoldsAListThatFreeingPortsTakeAway) {
  const std::string c = kCases + "box_barge_trapped_water.yaml";
  const RunResult with = runSeaway("run " + c + " --quiet --out " + path("ports"));
  ASSERT_EQ(with.status, 0) << with.output;
  const RunResult without = runSeaway("run " + c + " --quiet --out " + path("none") +
                                      " --set 'green_water.freeing_ports=[]'");
  ASSERT_EQ(without.status, 0) << without.output;
  const CsvTable a = readCsv(path("ports/timeseries.csv"));
  const CsvTable b = readCsv(path("none/timeseries.csv"));
  const double v0 = 60.0 * 12.0 * 0.08;
  EXPECT_NEAR(a.number(0, "green_water_m3"), v0, 1e-6);
  expectBalance(a, v0);
  expectBalance(b, v0);
  const double listWith = meanRoll(a, 100.0), listWithout = meanRoll(b, 100.0);
  std::printf(
      "trapped water: mean roll after 100 s %.2f deg with freeing ports, %.2f deg "
      "without; %.2f m3 left with them\n",
      listWith, listWithout, a.number(a.rows.size() - 1, "green_water_m3"));
  EXPECT_LT(std::abs(listWith), 0.5);
  EXPECT_GT(std::abs(listWithout), 3.0);
  EXPECT_LT(a.number(a.rows.size() - 1, "green_water_m3"), 1.0);
  EXPECT_NEAR(b.number(b.rows.size() - 1, "green_water_m3"), v0, 1e-6);
}

TEST_F(CliGreenWater, BadInputNamesTheKey) {
  const std::string base = std::string(kBeamSeasBox);
  struct Bad {
    const char* yaml;
    const char* says;
  };
  const Bad bad[] = {
      {"green_water: {grid: [1, 20]}\n", "green_water.grid"},
      {"green_water: {deck: {aft: 10 m, fore: 5 m}}\n", "green_water.deck.fore"},
      {"green_water: {breakwater: 500 m}\n", "breakwater lies off the deck"},
      {"green_water: {freeing_ports: [{x: [1000 m, 1001 m], area: 1 m2}]}\n", "spans no part"},
      {"green_water: {freeing_ports: [{x: [0 m, 1 m], area: -1 m2}]}\n",
       "green_water.freeing_ports.0.area"},
      {"green_water: {courant: 0.9}\n", "green_water.courant"},
      {"green_water: {bulwark: 1 m, spray: 2}\n", "spray"},
  };
  for (const Bad& b : bad) {
    const std::string file = write("bad.yaml", base + b.yaml);
    const RunResult r = runSeaway("run " + file + " --quiet --out " + path("o"));
    EXPECT_EQ(r.status, 2) << b.yaml << r.output;
    EXPECT_NE(r.output.find(b.says), std::string::npos) << b.yaml << r.output;
    EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace seaway::test
