// Render benchmarks (Google Benchmark): frames per second of a 20,000-triangle hull at
// 1280x720 on the chosen backend (software GL here), and the time to export video at 30 fps.
//
//   render_bench [--backend=egl|osmesa|glx] [--full-video] [benchmark flags]
//
// BM_VideoExport runs 150 frames (5 s of video) and reports the time a 60 s video (1800
// frames) would take at that rate; --full-video adds a run of the whole 1800 frames
// (doc/rendering.md has the figures: 51.9 s for the minute with the writer's own thread).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "seaway/geometry/generators.h"
#include "seaway/render/renderer.h"
#include "seaway/render/video_writer.h"
#include "seaway/scene/builders.h"

namespace {

using namespace seaway;

render::Backend g_backend = render::Backend::kAuto;
constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr double kFps = 30.0;

// The S175 hull with about 20,000 triangles after splitting at the waterline.
const geometry::Mesh& hull20k() {
  static const geometry::Mesh hull = [] {
    int panels = 4000;
    geometry::Mesh best;
    for (int tries = 0; tries < 12; ++tries) {
      best = geometry::makeS175(panels);
      const double n =
          static_cast<double>(scene::hullWithHydrostaticPressure(best).triangleCount());
      if (std::abs(n - 20000.0) < 400.0)
        break;
      panels = static_cast<int>(panels * 20000.0 / n);
    }
    return best;
  }();
  return hull;
}

// The hull heeled by heel (rad) in its sea, with an overlay: one animation frame.
scene::Scene frame(double heel, bool overlay) {
  geometry::Mesh hull = hull20k();
  hull.transform(rotationEB(heel, 0.0, 0.0), Vec3::Zero());
  scene::Scene s;
  s.meshes.push_back(scene::hullWithHydrostaticPressure(hull));
  s.meshes.push_back(scene::waveSurfacePatch([](double, double) { return 0.0; },
                                             scene::surroundingRect(hull20k().bounds()), 8, 8));
  s.scalarRange = scene::ScalarRange{0.0, 150.0};
  if (overlay) {
    std::array<char, 64> text{};
    std::snprintf(text.data(), text.size(), "heel %.2f deg", rad2deg(heel));
    s.overlay = {"S175", text.data()};
  }
  return s;
}

// One renderer with anti-aliasing and one without, for the program: GL contexts are costly.
render::Renderer& renderer(bool antiAliasing = true) {
  static render::Renderer smooth(render::RenderOptions{kWidth, kHeight, g_backend, true});
  static render::Renderer plain(render::RenderOptions{kWidth, kHeight, smooth.backend(), false});
  return antiAliasing ? smooth : plain;
}

// Frames with the scenes built beforehand: drawing plus reading the pixels back, with
// anti-aliasing (range 1) or without (0).
void BM_RenderFrame(benchmark::State& state) {
  render::Renderer& r = renderer(state.range(0) != 0);
  std::vector<scene::Scene> scenes;
  for (int i = 0; i < 16; ++i)
    scenes.push_back(frame(deg2rad(10.0 * std::sin(i * 0.4)), true));
  r.render(scenes[0]);
  std::size_t i = 0;
  render::Image image;
  for (auto _ : state) {
    r.render(scenes[i++ % scenes.size()], image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(scenes[0].meshes[0].triangleCount());
  state.SetLabel(std::string(render::backendName(r.backend())) + ": " + r.glRenderer());
}

// Frames built from the core's mesh each time (heel, pressure split, patch), then drawn.
void BM_SceneAndFrame(benchmark::State& state) {
  render::Renderer& r = renderer();
  int i = 0;
  render::Image image;
  for (auto _ : state) {
    r.render(frame(deg2rad(10.0 * std::sin(0.2 * i++)), true), image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// An mp4 of state.range(0) frames of a heel sweep; reports the time 60 s of video would take.
void BM_VideoExport(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const std::string path =
      (std::filesystem::temp_directory_path() / "seaway_render_bench.mp4").string();
  for (auto _ : state) {
    render::VideoWriter video;
    video.open(path, kWidth, kHeight, kFps, renderer().backend());
    for (int i = 0; i < frames; ++i) {
      video.addFrame(frame(deg2rad(10.0 * std::sin(2.0 * seaway::kPi * i / 90.0)), true));
    }
    video.close();
  }
  std::filesystem::remove(path);
  state.counters["frames"] = frames;
  state.counters["encode_fps"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * frames, benchmark::Counter::kIsRate);
  state.counters["s_per_60s_video"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * frames / (60.0 * kFps),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

// Wall-clock time per frame (what fps is computed from) and CPU time of all threads (llvmpipe
// draws on several), which depends less on other load on the machine.
BENCHMARK(BM_RenderFrame)
    ->ArgName("aa")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_SceneAndFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_VideoExport)
    ->Arg(150)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

int main(int argc, char** argv) {
  // Own flags first; the rest go to Google Benchmark.
  std::vector<char*> rest{argv[0]};
  bool fullVideo = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--backend=", 10) == 0) {
      g_backend = render::parseBackend(argv[i] + 10);
    } else if (std::strcmp(argv[i], "--full-video") == 0) {
      fullVideo = true;
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (fullVideo) {
    benchmark::RegisterBenchmark("BM_VideoExport", BM_VideoExport)
        ->Arg(1800)
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
