// seaway render CASE.yaml through the real executable with no display: a picture of a
// simulated state on both off-screen backends, and a video with the expected frames.

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "render_test_support.h"
#include "seaway_test.h"

namespace seaway::test {
namespace {

namespace fs = std::filesystem;

const char* kCase = R"(name: render_case
ship:
  hull: {generate: "box:60,12,3,7", panels: 300}
  kg: 4 m
  gyradius: [4 m, 15 m, 15 m]
waves: {type: regular, height: 1.5 m, period: 6 s, heading: 120 deg}
hydrodynamics:
  added_mass: {diagonal: [1e5, 5e5, 1e6, 2e6, 2e8, 2e8]}
  damping: {diagonal: [0, 1e5, 5e5, 0, 1e8, 1e8]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 20 s, dt: 0.05 s, dofs: [heave, roll, pitch]}
)";

fs::path writeCase() {
  const fs::path dir =
      fs::temp_directory_path() / ("seaway_render_case_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "case.yaml") << kCase;
  return dir;
}

// ffprobe's "width,height,frames" of the first video stream, counted by decoding it.
RunResult probeVideo(const fs::path& mp4) {
  return runCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,width,height -of csv=p=0 " +
      mp4.string());
}

TEST(CliRenderCase, PictureOfASimulatedStateOnEachBackend) {
  const fs::path dir = writeCase();
  for (const char* backend : {"egl", "osmesa"}) {
    const fs::path png = dir / (std::string("t10_") + backend + ".png");
    fs::remove(png);
    const RunResult r = runCommand(std::string("env -u DISPLAY ") + SEAWAY_CLI + " render " +
                                   (dir / "case.yaml").string() + " --time 10 --width 320" +
                                   " --height 200 --backend " + backend + " --png " + png.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("at t = 10 s"), std::string::npos) << r.output;
    EXPECT_EQ(pngSize(png.string()), std::make_pair(320, 200)) << backend;
  }
  // A picture or a video over the case it renders: refused, the case untouched.
  for (const char* option : {" --png ", " --mp4 "}) {
    const std::string before = fileText((dir / "case.yaml").string());
    const RunResult over = runSeawayHeadless("render " + (dir / "case.yaml").string() +
                                             " --time 10" + option + (dir / "case.yaml").string());
    EXPECT_EQ(over.status, 2) << over.output;
    EXPECT_NE(over.output.find("refusing to write over it"), std::string::npos) << over.output;
    EXPECT_EQ(fileText((dir / "case.yaml").string()), before);
  }
  // A time outside the run is bad input.
  const RunResult bad = runSeaway("render " + (dir / "case.yaml").string() + " --time 99 --png " +
                                  (dir / "x.png").string());
  EXPECT_EQ(bad.status, 2) << bad.output;
}

TEST(CliRenderCase, VideoOfATimeWindowHasTheExpectedFrames) {
  const fs::path dir = writeCase();
  const fs::path mp4 = dir / "run.mp4";
  fs::remove(mp4);
  const RunResult r = runCommand(
      std::string("env -u DISPLAY ") + SEAWAY_CLI + " render " + (dir / "case.yaml").string() +
      " --from 5 --to 9 --fps 10 --width 320" + " --height 240 --mp4 " + mp4.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const RunResult probe = probeVideo(mp4);
  ASSERT_EQ(probe.status, 0) << probe.output;
  EXPECT_NE(probe.output.find("320,240,40"), std::string::npos) << probe.output;
}

// Water on deck is drawn: the trapped-water sample at its start, with and without its water,
// differs over the deck; and the head-sea sample's video of a shipping event.
TEST(CliRenderCase, GreenWaterOnDeckIsDrawn) {
  const fs::path dir = writeCase();
  const std::string c =
      std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/box_barge_trapped_water.yaml";
  const fs::path wet = dir / "gw_wet.png", dry = dir / "gw_dry.png";
  for (const auto& [png, depth] : {std::pair{wet, "0.08 m"}, std::pair{dry, "0 m"}}) {
    const RunResult r = runSeawayHeadless(
        "render " + c + " --time 0 --width 320 --height 200 " +
        "--backend osmesa --set 'green_water.initial_depth=" + depth + "' --png " + png.string());
    ASSERT_EQ(r.status, 0) << r.output;
  }
  const render::Image a = render::readPng(wet.string()), b = render::readPng(dry.string());
  ASSERT_EQ(a.width, b.width);
  int changed = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      changed += colourDistance(pixel(a, x, y), pixel(b, x, y)) > 30.0;
  std::printf("green water drawn over %d of %d pixels\n", changed, a.width * a.height);
  EXPECT_GT(changed, a.width * a.height / 50);
}

TEST(CliRenderCase, VideoOfTheGreenWaterSample) {
  const fs::path dir = writeCase();
  const fs::path mp4 = dir / "green_water.mp4";
  fs::remove(mp4);
  const RunResult r = runSeawayHeadless(
      "render " + std::string(SEAWAY_SOURCE_DIR) +
      "/resources/cases/s175_green_water_head_seas.yaml --from 30 --to 40 --fps 4 --width 320 "
      "--height 240 --mp4 " +
      mp4.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const RunResult probe = probeVideo(mp4);
  ASSERT_EQ(probe.status, 0) << probe.output;
  EXPECT_NE(probe.output.find("320,240,40"), std::string::npos) << probe.output;
}

}  // namespace
}  // namespace seaway::test
