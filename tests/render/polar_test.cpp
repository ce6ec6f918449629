// Polar diagrams of limiting wave heights (render::plotPolar) drawn off-screen with no display:
// each sector takes its value's colour of the viridis scale (the lowest value the scale's
// first colour, the top and "never limiting" its last, the middle its middle), blank sectors
// stay the background, and malformed panels are refused. Through the command line:
// seaway plot --polar on a limiting_hs.csv with two variants, and seaway assess --polar.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "render_test_support.h"
#include "seaway/error.h"
#include "seaway/render/image.h"
#include "seaway/render/plot.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

// Pixels within a colour distance of c.
long countNear(const render::Image& image, const std::array<int, 3>& c, double tolerance) {
  long n = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (colourDistance(pixel(image, x, y), c) < tolerance)
        ++n;
    }
  }
  return n;
}

// The viridis map's ends and middle (vtk_scene's control points, 8-bit).
const std::array<int, 3> kLow{68, 1, 84}, kMiddle{33, 145, 140}, kHigh{253, 231, 37};

render::PolarPanel panel(double low, double middle, double high) {
  render::PolarPanel p;
  p.title = "test";
  p.speeds = {0.0, 10.0};
  p.headingsDeg = {0.0, 90.0, 180.0};
  p.values = {{low, middle, high}, {low, middle, high}};
  return p;
}

TEST(Polar, SectorsTakeTheirValuesColour) {
  render::PolarOptions o;
  o.width = 900;
  o.height = 600;
  o.max = 8.0;
  const double inf = std::numeric_limits<double>::infinity();
  // Following seas (0 deg) at 0 m, beam at 4 m, head seas never limiting.
  const render::Image image = render::plotPolar({panel(0.0, 4.0, inf)}, o);
  ASSERT_EQ(image.width, 900);
  const long low = countNear(image, kLow, 25.0), middle = countNear(image, kMiddle, 25.0),
             high = countNear(image, kHigh, 25.0);
  EXPECT_GT(low, 5000) << "the 0 m sectors";
  EXPECT_GT(middle, 5000) << "the 4 m sectors";
  EXPECT_GT(high, 5000) << "the never-limiting sectors";
  render::writePng(image, renderOutput("polar_three_values.png"));
  // The same with the beam sectors blank: their colour goes (but for the colour bar) and the
  // background comes.
  const render::Image blank =
      render::plotPolar({panel(0.0, std::numeric_limits<double>::quiet_NaN(), inf)}, o);
  EXPECT_LT(countNear(blank, kMiddle, 25.0), middle / 5);
  EXPECT_GT(countNear(blank, {255, 255, 255}, 3.0), countNear(image, {255, 255, 255}, 3.0) + 5000);
  // Two panels side by side, each with its sectors: the never-limiting colour as much in the
  // left half of the picture as in the right (the colour bar, right, is outside the panels).
  const render::Image two = render::plotPolar({panel(0.0, 4.0, inf), panel(0.0, 4.0, inf)}, o);
  long left = 0, right = 0;
  for (int y = 0; y < two.height; ++y) {
    for (int x = 0; x < static_cast<int>(0.8 * two.width); ++x) {
      if (colourDistance(pixel(two, x, y), kHigh) < 25.0)
        (x < 0.4 * two.width ? left : right)++;
    }
  }
  EXPECT_GT(left, 2000);
  EXPECT_NEAR(static_cast<double>(left), static_cast<double>(right), 0.1 * left);
}

TEST(Polar, MalformedPanelsAreRefused) {
  render::PolarPanel p = panel(1.0, 2.0, 3.0);
  p.headingsDeg = {0.0, 90.0, 90.0};
  EXPECT_THROW(render::plotPolar({p}), InputError);
  p = panel(1.0, 2.0, 3.0);
  p.values[1].pop_back();
  EXPECT_THROW(render::plotPolar({p}), InputError);
  p = panel(1.0, 2.0, 3.0);
  p.speeds.clear();
  p.values.clear();
  EXPECT_THROW(render::plotPolar({p}), InputError);
  EXPECT_THROW(render::plotPolar({}), InputError);
  render::PolarOptions o;
  o.width = 0;
  EXPECT_THROW(render::plotPolar({panel(1.0, 2.0, 3.0)}, o), InputError);
}

TEST(CliPlot, PolarDiagramsOfAnAssessmentsVariants) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_polar_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A limiting_hs.csv as seaway assess writes it with two variants.
  std::string csv = "variant,speed_kn,heading_deg,tz_s,roll_deg_hs_m,overall_hs_m\n";
  for (const char* v : {"bare", "tank"}) {
    for (const int speed : {0, 10}) {
      for (const int heading : {0, 90, 180}) {
        for (const int tz : {6, 8}) {
          csv += std::string(v) + "," + std::to_string(speed) + "," + std::to_string(heading) +
                 "," + std::to_string(tz) + "," + (heading == 90 ? "2.5" : "inf") + ",2\n";
        }
      }
    }
  }
  writeText(dir / "limiting_hs.csv", csv);
  const std::string base = std::string("env -u DISPLAY ") + SEAWAY_CLI + " plot " +
                           (dir / "limiting_hs.csv").string() + " --backend osmesa";
  const RunResult r = runCommand(base +
                                 " --polar roll_deg_hs_m,overall_hs_m --tz 8 --width 1200 "
                                 "--height 600 --png " +
                                 (dir / "polar.png").string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 polar diagrams"), std::string::npos) << r.output;
  EXPECT_EQ(pngSize((dir / "polar.png").string()), std::make_pair(1200, 600));
  // Several periods and none chosen; a period it does not have; a column it does not have.
  for (const auto& [args, named] :
       {std::pair<std::string, std::string>{" --polar overall_hs_m", "--tz"},
        {" --polar overall_hs_m --tz 7", "--tz"},
        {" --polar pitch_deg_hs_m --tz 8", "pitch_deg_hs_m"}}) {
    const RunResult bad = runCommand(base + args + " --png " + (dir / "bad.png").string());
    EXPECT_EQ(bad.status, 2) << args << "\n" << bad.output;
    EXPECT_NE(bad.output.find(named), std::string::npos) << args << "\n" << bad.output;
  }
}

// seaway assess --polar: one picture per zero-crossing period of the diagram, the variants side
// by side (the S175 with panel-method radiation, coarse, and the same with more roll damping).
TEST(CliAssess, PolarPicturesOfTheVariants) {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_cli_assess_polar_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string ship = R"(name: s175_polar
ship:
  hull: {generate: "s175:15.4", panels: 400}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
waves: {type: irregular, spectrum: jonswap, hs: 2 m, tp: 11 s, heading: 150 deg}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 20}}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 100 s, dt: 0.05 s, dofs: [sway, heave, roll, pitch]}
)";
  writeText(dir / "a.yaml", ship);
  std::string damped = ship;
  damped.replace(damped.find("linear: 0.05 critical"), 21, "linear: 0.15 critical");
  writeText(dir / "b.yaml", damped);
  writeText(dir / "scatter.csv", "hs_m\\tz_s,6,8\n1,1,1\n3,1,1\n");
  writeText(dir / "assess.yaml", R"(cases: {bare: a.yaml, damped: b.yaml}
scatter: scatter.csv
speeds: [0 kn, 10 kn]
headings: {from: 0 deg, to: 180 deg, count: 4}
criteria: {roll_deg: 1.0, pitch_deg: 1.0}
)");
  const RunResult r =
      runCommand("SEAWAY_CACHE_DIR=" + (dir / "cache").string() + " env -u DISPLAY " + SEAWAY_CLI +
                 " assess " + (dir / "assess.yaml").string() + " --out " + (dir / "out").string() +
                 " --polar --backend osmesa");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"polar_tz6s.png", "polar_tz8s.png"})
    EXPECT_EQ(pngSize((dir / "out" / name).string()), std::make_pair(1800, 800)) << name;
}

}  // namespace
}  // namespace seaway::test
