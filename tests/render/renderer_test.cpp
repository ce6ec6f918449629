// In-process rendering with the default backend (egl with no DISPLAY): pictures, pressure
// colours in the picture, backend errors, video files.

#include "seaway/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "render_test_support.h"
#include "seaway/render/video_writer.h"
#include "seaway_test.h"

namespace seaway::render {
namespace {

using test::boxScene;
using test::pixel;

// One renderer for the whole program: GL contexts are costly and backends cannot mix.
Renderer& sharedRenderer() {
  static Renderer renderer(RenderOptions{640, 360, Backend::kAuto, true});
  return renderer;
}

TEST(Renderer, DrawsTheHullOverTheBackground) {
  Renderer& r = sharedRenderer();
  EXPECT_EQ(r.backend(), Backend::kEgl);
  const Image image = r.render(boxScene(scene::CameraPreset::kThreeQuarter, true));
  ASSERT_EQ(image.width, 640);
  ASSERT_EQ(image.height, 360);
  ASSERT_EQ(image.rgb.size(), 640u * 360u * 3u);
  writePng(image, test::renderOutput("renderer_three_quarter.png"));
  // The corner is background; the centre of the picture shows the hull or the water.
  EXPECT_GT(test::colourDistance(pixel(image, 5, 180), pixel(image, 260, 180)), 30.0);
}

TEST(Renderer, ColoursBelowTheWaterlineByPressure) {
  // Beam view of a box centred on the waterline: the waterline is the middle row.
  Renderer& r = sharedRenderer();
  const Image image = r.render(boxScene(scene::CameraPreset::kBeam, false));
  writePng(image, test::renderOutput("renderer_beam_pressure.png"));
  const int x = 250;
  const auto above = pixel(image, x, 180 - 15);
  const auto justBelow = pixel(image, x, 180 + 15);
  const auto deep = pixel(image, x, 180 + 40);
  // Dry side at p = 0: the low end of viridis (dark purple).
  EXPECT_LT(test::colourDistance(above, {68, 1, 84}), 40.0) << above[0] << " " << above[1];
  // Below: the colour moves up the map (green rises monotonically along viridis).
  EXPECT_GT(justBelow[1], above[1] + 20);
  EXPECT_GT(deep[1], justBelow[1] + 20);
}

TEST(Renderer, SameSceneGivesTheSamePicture) {
  Renderer& r = sharedRenderer();
  const scene::Scene s = boxScene(scene::CameraPreset::kBow, true);
  const Image a = r.render(s);
  const Image b = r.render(s);
  EXPECT_EQ(rmsDifference(a, b), 0.0);
}

TEST(Renderer, OverlayTextIsDrawn) {
  Renderer& r = sharedRenderer();
  scene::Scene s = boxScene(scene::CameraPreset::kThreeQuarter, true);
  const Image plain = r.render(s);
  s.overlay = {"t = 12.5 s", "roll 3.2 deg"};
  const Image withText = r.render(s);
  writePng(withText, test::renderOutput("renderer_overlay.png"));
  // The top-left corner shows the text on its light box.
  int changed = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 120; ++x) {
      if (test::colourDistance(pixel(withText, x, y), pixel(plain, x, y)) > 60.0)
        ++changed;
    }
  }
  EXPECT_GT(changed, 200);
  EXPECT_GT(rmsDifference(plain, withText), 1.0);
}

// The compass (the earth axes in the lower-left corner) and a label at a point of the scene.
TEST(Renderer, CompassAndLabelsAreDrawn) {
  Renderer& r = sharedRenderer();
  scene::Scene s = boxScene(scene::CameraPreset::kThreeQuarter, true);
  const Image plain = r.render(s);
  s.compass = true;
  const Image withCompass = r.render(s);
  writePng(withCompass, test::renderOutput("renderer_compass.png"));
  auto changedIn = [&](const Image& a, int x0, int x1, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        if (test::colourDistance(pixel(a, x, y), pixel(plain, x, y)) > 60.0)
          ++n;
      }
    }
    return n;
  };
  const int h = plain.height;
  EXPECT_GT(changedIn(withCompass, 0, 120, h - 120, h), 40);
  // Nothing else moves.
  EXPECT_EQ(changedIn(withCompass, 200, plain.width, 0, h - 130), 0);
  s.compass = false;
  // Above the box (a label inside the hull is hidden by it: labels are depth-tested).
  const geometry::BoundingBox box = scene::fitBounds(s);
  const Vec3 above(box.centre().x(), box.centre().y(), box.max.z() + 0.3 * box.extent().z());
  s.labels.push_back(scene::Label{"50 m", above, {0.0, 0.0, 0.0}});
  const Image withLabel = r.render(s);
  EXPECT_GT(changedIn(withLabel, 0, plain.width, 0, h), 30);
  EXPECT_EQ(changedIn(withLabel, 0, 120, h - 120, h), 0);
}

TEST(Renderer, DrawsLinesAndMarkers) {
  // Beam view of the box (60 x 20 x 16 m): a green line and red markers in front of its side.
  scene::Scene s = boxScene(scene::CameraPreset::kBeam, false);
  scene::LineSet line;
  line.polylines = {{Vec3(-40.0, -11.0, 4.0), Vec3(40.0, -11.0, 4.0)}};
  line.colour = {0.0, 1.0, 0.0};
  line.width = 3.0;
  s.lines.push_back(line);
  scene::MarkerSet markers;
  markers.points = {Vec3(-20.0, -12.0, -4.0), Vec3(0.0, -12.0, -4.0), Vec3(20.0, -12.0, -4.0)};
  markers.colour = {1.0, 0.0, 0.0};
  markers.size = 14.0;
  s.markers.push_back(markers);
  const Image image = sharedRenderer().render(s);
  writePng(image, test::renderOutput("renderer_lines_markers.png"));
  int green = 0;
  int red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = pixel(image, x, y);
      if (p[1] > 200 && p[0] < 80 && p[2] < 80)
        ++green;
      if (p[0] > 180 && p[1] < 90 && p[2] < 90)
        ++red;
    }
  }
  // The line: about 400 px long, 3 px wide; the markers: three discs of 14 px.
  EXPECT_GT(green, 600);
  EXPECT_GT(red, 3 * 60);
}

TEST(Renderer, RejectsAnInvalidScene) {
  scene::Scene s;
  scene::SceneMesh m;
  m.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  geometry::Face f;
  f.v = {0, 1, 5, -1};
  m.faces.push_back(f);
  s.meshes.push_back(m);
  EXPECT_THROW(sharedRenderer().render(s), InputError);
}

TEST(Renderer, RejectsABadSize) {
  EXPECT_THROW(Renderer(RenderOptions{0, 100, Backend::kAuto, true}), InputError);
}

TEST(Backends, ParseNamesAndRejectOthers) {
  EXPECT_EQ(parseBackend("egl"), Backend::kEgl);
  EXPECT_EQ(parseBackend("osmesa"), Backend::kOsmesa);
  EXPECT_EQ(parseBackend("glx"), Backend::kGlx);
  EXPECT_EQ(parseBackend("auto"), Backend::kAuto);
  try {
    parseBackend("vulkan");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("egl, osmesa, glx"), std::string::npos) << e.what();
  }
}

TEST(Backends, GlxWithoutDisplayIsAClearError) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr) << "the render tests run with DISPLAY unset";
  try {
    Renderer r(RenderOptions{64, 64, Backend::kGlx, true});
    FAIL() << "no exception";
  } catch (const BackendError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("DISPLAY is not set"), std::string::npos) << what;
    EXPECT_NE(what.find("backends in this build: egl, osmesa, glx"), std::string::npos) << what;
  }
}

TEST(Backends, OsmesaCannotFollowEglInOneProcess) {
  sharedRenderer();
  EXPECT_THROW(Renderer(RenderOptions{64, 64, Backend::kOsmesa, true}), BackendError);
}

TEST(Backends, ProgramsWithoutTheInterposerAreToldSo) {
  const test::RunResult r =
      test::runCommand(std::string("env -u DISPLAY ") + SEAWAY_NO_INTERPOSER_PROBE);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("seaway_enable_render"), std::string::npos) << r.output;
}

TEST(Renderer, AntiAliasingSmoothsEdgesOnly) {
  Renderer plain(RenderOptions{640, 360, Backend::kEgl, false});
  const scene::Scene s = boxScene(scene::CameraPreset::kThreeQuarter, true);
  const Image smooth = sharedRenderer().render(s);
  const Image rough = plain.render(s);
  // Few pixels change (the edges), and those that do take in-between values.
  std::size_t changed = 0;
  std::size_t between = 0;
  for (int y = 1; y + 1 < 360; ++y) {
    for (int x = 1; x + 1 < 640; ++x) {
      const auto a = pixel(smooth, x, y);
      const auto b = pixel(rough, x, y);
      if (a == b)
        continue;
      ++changed;
      // In-between: inside the range of the unsmoothed 3x3 neighbourhood.
      bool inside = true;
      for (std::size_t c = 0; c < 3; ++c) {
        int lo = 255;
        int hi = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            lo = std::min(lo, pixel(rough, x + dx, y + dy)[c]);
            hi = std::max(hi, pixel(rough, x + dx, y + dy)[c]);
          }
        }
        inside = inside && a[c] >= lo - 1 && a[c] <= hi + 1;
      }
      if (inside)
        ++between;
    }
  }
  EXPECT_GT(changed, 300u);
  EXPECT_LT(changed, 640u * 360u / 10u);
  EXPECT_GT(static_cast<double>(between), 0.99 * static_cast<double>(changed));
}

// A video writer takes software GL's anti-aliasing pass on its own thread: the picture drawn
// without it and smoothed after is the finished one, bit for bit.
TEST(Renderer, TheDeferredAntiAliasingPassIsTheSame) {
  Renderer r(RenderOptions{320, 180, Backend::kAuto, true});
  const scene::Scene s = boxScene(scene::CameraPreset::kThreeQuarter, true);
  const Image finished = r.render(s);
  Image later;
  r.renderUnfinished(s, later);
  if (r.cpuAntiAliasing()) {
    EXPECT_NE(later.rgb, finished.rgb);  // the pass changes the edges
    smoothEdges(later);
  }
  EXPECT_EQ(later.rgb, finished.rgb);
}

TEST(VideoWriter, WritesOggTheora) {
  const std::string path = test::renderOutput("video_test.ogv");
  std::filesystem::remove(path);
  VideoWriter video;
  video.open(path, 320, 180, 10.0);
  for (int i = 0; i < 6; ++i) {
    scene::Scene s = boxScene(scene::CameraPreset::kThreeQuarter, true);
    s.overlay = {"frame " + std::to_string(i)};
    video.addFrame(s);
  }
  EXPECT_EQ(video.frameCount(), 6);
  video.close();
  EXPECT_FALSE(video.isOpen());
  ASSERT_TRUE(std::filesystem::exists(path));
  const std::string probe = test::runCommand(
                                "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                                "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
                                path + "'")
                                .output;
  EXPECT_EQ(probe, "theora,320,180,6\n");
}

TEST(VideoWriter, RejectsAnUnknownFormatAndAWrongFrameSize) {
  VideoWriter video;
  EXPECT_THROW(video.open(test::renderOutput("x.avi"), 64, 64, 30.0), InputError);
  video.open(test::renderOutput("size_test.mp4"), 64, 64, 30.0);
  Image wrong;
  wrong.width = 32;
  wrong.height = 32;
  wrong.rgb.assign(32 * 32 * 3, 0);
  EXPECT_THROW(video.addFrame(wrong), InputError);
  video.close();
}

}  // namespace
}  // namespace seaway::render
