// seaway stats through the real executable. A body-linear ship in a long-crested Gaussian sea
// responds linearly, so its roll is a Gaussian process and, lightly damped, a narrow-band one:
// its peaks follow Rayleigh, P(peak > a) = exp(-a^2 / (2 m0)) (Longuet-Higgins 1952), which
// shares nothing with the simulation. Checked over 12 seeds (independent realisations): the
// mean over the seeds of the fraction of peaks above a is Rayleigh's within 3 standard errors.

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

double field(const std::string& json, const std::string& key, std::size_t from = 0) {
  const std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  std::smatch m;
  const std::string rest = json.substr(from);
  if (!std::regex_search(rest, m, re))
    return std::nan("");
  return std::stod(m[1]);
}

std::vector<double> probabilities(const std::string& json) {
  std::vector<double> out;
  const std::regex re("\"probability\": ([-+0-9.eE]+)");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back(std::stod((*it)[1]));
  return out;
}

TEST(CliStats, RollPeaksOfABodyLinearShipInAGaussianSeaAreRayleigh) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_stats_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string irregular = kBeamSeasBox;
  const std::string regular = "{type: regular, height: 2 m, period: 9 s, heading: 90 deg}";
  irregular.replace(irregular.find(regular), regular.size(),
                    "{type: irregular, spectrum: jonswap, hs: 3 m, tp: 9 s, components: 120, "
                    "heading: 90 deg}");
  writeText(dir / "box.yaml", irregular);
  const int seeds = 12;
  std::vector<std::string> runs;
  std::string all;
  for (int s = 1; s <= seeds; ++s) {
    const fs::path out = dir / ("seed" + std::to_string(s));
    const RunResult r =
        runSeaway("run " + (dir / "box.yaml").string() + " --quiet --out " + out.string() +
                  " --set waves.seed=" + std::to_string(s) + " --set simulation.duration=1300s");
    ASSERT_EQ(r.status, 0) << r.output;
    runs.push_back((out / "timeseries.csv").string());
    all += " " + runs.back();
  }
  const RunResult pooled = runSeaway("stats" + all + " --column roll_deg --from 100 --json");
  ASSERT_EQ(pooled.status, 0) << pooled.output;
  const double sigma = field(pooled.output, "std");
  ASSERT_GT(sigma, 0.5) << pooled.output;
  EXPECT_EQ(field(pooled.output, "records"), seeds);
  const std::vector<double> levels{1.0, 1.5, 2.0};
  std::string thresholds;
  for (const double l : levels)
    thresholds += (thresholds.empty() ? "" : ",") + std::to_string(l * sigma);
  std::vector<std::vector<double>> fractions(levels.size());
  for (const std::string& run : runs) {
    const RunResult one = runSeaway("stats " + run + " --column roll_deg --from 100 --threshold " +
                                    thresholds + " --json");
    ASSERT_EQ(one.status, 0) << one.output;
    const std::vector<double> p = probabilities(one.output);
    ASSERT_EQ(p.size(), levels.size()) << one.output;
    for (std::size_t k = 0; k < p.size(); ++k)
      fractions[k].push_back(p[k]);
  }
  for (std::size_t k = 0; k < levels.size(); ++k) {
    double mean = 0.0, var = 0.0;
    for (const double f : fractions[k])
      mean += f / seeds;
    for (const double f : fractions[k])
      var += (f - mean) * (f - mean) / (seeds - 1);
    const double rayleigh = std::exp(-0.5 * levels[k] * levels[k]);
    EXPECT_NEAR(mean, rayleigh, 3.0 * std::sqrt(var / seeds)) << levels[k] << " sigma";
  }
  // The pooled Weibull fit of the peaks is near Rayleigh's shape 2; the table form runs too.
  EXPECT_NEAR(field(pooled.output, "shape", pooled.output.find("\"weibull\"")), 2.0, 0.25)
      << pooled.output;
  const RunResult table = runSeaway("stats" + all + " --column roll_deg --from 100 --threshold " +
                                    thresholds + " --hours 3");
  ASSERT_EQ(table.status, 0) << table.output;
  EXPECT_NE(table.output.find("most probable max in 3 h"), std::string::npos) << table.output;
  // Bad input: a column the run does not have, no file, a confidence out of range.
  const RunResult column = runSeaway("stats " + runs.front() + " --column rol_deg");
  EXPECT_EQ(column.status, 2) << column.output;
  EXPECT_NE(column.output.find("no column 'rol_deg'"), std::string::npos) << column.output;
  EXPECT_EQ(runSeaway("stats --column roll_deg").status, 2);
  EXPECT_EQ(runSeaway("stats " + runs.front() + " --column roll_deg --confidence 2").status, 2);
  writeText(dir / "bad.csv", "time_s,roll_deg\n0,1\n0.1,2x\n");
  const RunResult bad = runSeaway("stats " + (dir / "bad.csv").string() + " --column roll_deg");
  EXPECT_EQ(bad.status, 2) << bad.output;
  EXPECT_NE(bad.output.find("bad.csv:3"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace seaway::test
