// seaway render: pictures and videos of a hull coloured with hydrostatic pressure in a flat
// sea, drawn off-screen (egl, osmesa or glx).

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/build/hull_pressure.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/render/renderer.h"
#include "seaway/render/video_writer.h"
#include "seaway/scene/builders.h"
#include "seaway/units.h"
#include "seaway/view/paraview.h"
#include "seaway/view/run_frames.h"
#include "seaway/view/run_scene.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway render CASE.yaml --png FILE [--time T] [--set key=value ...] [options]\n"
    "       seaway render CASE.yaml --mp4 FILE [--from T0] [--to T1] [--fps F]\n"
    "       seaway render CASE.yaml --pvd DIR [--from T0] [--to T1] [--every T]\n"
    "                                [--speedup K] [options]\n"
    "       seaway render --hull SPEC --png FILE [options]\n"
    "       seaway render --hull SPEC --mp4 FILE [--frames N] [--fps F] [options]\n"
    "\n"
    "With a case: simulates it and draws the ship at time T (default: the end of the run)\n"
    "with the hull coloured by the total pressure of the case's level (hydrostatic +\n"
    "Froude-Krylov on the instantaneous wetted surface, kPa) and the incident wave surface;\n"
    "a video shows the run from T0 to T1 (default the whole run) at F frames per second,\n"
    "K simulated seconds per second of video (default 1). Progress (simulated time, frames)\n"
    "goes to stderr; --quiet keeps it quiet.\n"
    "With --hull: the hull coloured with the hydrostatic pressure -rho g z (kPa) in a flat\n"
    "sea; a video (.mp4, or .ogv) is a heel sweep between -A and +A.\n"
    "\n"
    "options:\n"
    "  --hull SPEC     a mesh file (STL, OBJ, PLY, ...) or a generator: s175, box:L,B,T[,D],\n"
    "                  wigley:L,B,T, ... with an optional @panels (as seaway hydrostatics)\n"
    "  --scale S       scale factor applied to the mesh (default 1)\n"
    "  --draft T       draft from the lowest point of the hull (default: the mesh's z = 0\n"
    "                  is the waterline)\n"
    "  --heel A        heel, positive starboard down ('10 deg'; bare numbers are radians);\n"
    "                  for a video, the sweep amplitude (default 15 deg)\n"
    "  --view V        three-quarter (default), beam, bow, underwater\n"
    "  --see-through   (with a case) a translucent hull: tanks and masses inside show\n"
    "  --pressure P    (with a case) the hull coloured with the total pressure (default),\n"
    "                  its hydrostatic part -rho g z, its Froude-Krylov part (the incident\n"
    "                  wave's), or the panels' radiation or diffraction pressure (linear, on\n"
    "                  the mean wetted hull; needs hydrodynamics.radiation: bem and zero\n"
    "                  speed): total, hydrostatic, fk, radiation, diffraction; the total\n"
    "                  has the radiation and diffraction where the case has them\n"
    "  --no-annotations (with a case) no wave arrow and scale bar\n"
    "  --png FILE      write a picture\n"
    "  --mp4 FILE      write a video (H.264 through ffmpeg; a .ogv name gives Theora)\n"
    "  --pvd DIR       write the run from T0 to T1 every T (default output.every) as a\n"
    "                  ParaView series: DIR/NAME.pvd and per frame a .vtu per mesh, in the\n"
    "                  earth frame: the hull with its pressure (kPa at the vertices), the\n"
    "                  wave surface with its elevation (m), appendages, wakes, water on deck\n"
    "                  (core/include/seaway/view/paraview.h); no display or GPU needed\n"
    "  --frames N      frames of the video (default 60)\n"
    "  --fps F         frames per second of the video (default 30)\n"
    "  --width W       picture width in pixels (default 1280)\n"
    "  --height H      picture height in pixels (default 720)\n"
    "  --backend B     auto (default: glx with a DISPLAY, else egl, else osmesa), egl,\n"
    "                  osmesa, glx\n"
    "  --rho RHO       water density (default 1025 kg/m3)\n";

// What the pictures show, fixed for a run.
struct View {
  geometry::Mesh hull;
  std::string name;
  scene::CameraPreset camera = scene::CameraPreset::kThreeQuarter;
  double rho = kRhoSeaWater;
  scene::Rect sea;
};

// The scene of the hull heeled by heel (rad).
scene::Scene sceneAt(const View& view, double heel) {
  geometry::Mesh hull = view.hull;
  hull.transform(rotationEB(heel, 0.0, 0.0), Vec3::Zero());
  scene::Scene s;
  s.meshes.push_back(scene::hullWithHydrostaticPressure(hull, view.rho, kGravity));
  s.lines.push_back(scene::waterline(s.meshes.front()));
  s.meshes.push_back(scene::waveSurfacePatch([](double, double) { return 0.0; }, view.sea, 8, 8));
  s.camera = view.camera;
  std::array<char, 64> heelText{};
  std::snprintf(heelText.data(), heelText.size(), "heel %.1f deg", rad2deg(heel));
  s.overlay = {view.name, heelText.data()};
  return s;
}

// Renders a simulation of a case: a picture at one time or a video of a time window.
int renderCase(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  const auto timeOpt = args.number("time", static_cast<int>(Quantity::kTime));
  const auto fromOpt = args.number("from", static_cast<int>(Quantity::kTime));
  const auto toOpt = args.number("to", static_cast<int>(Quantity::kTime));
  const double speedup =
      args.number("speedup", static_cast<int>(Quantity::kDimensionless)).value_or(1.0);
  const scene::CameraPreset camera =
      scene::parseCameraPreset(args.valueOr("view", "three-quarter"));
  const std::optional<std::string> png = args.value("png");
  const std::optional<std::string> video = args.value("mp4");
  const std::optional<std::string> pvd = args.value("pvd");
  const std::optional<double> every = args.number("every", static_cast<int>(Quantity::kTime));
  const double fps = args.number("fps", static_cast<int>(Quantity::kDimensionless)).value_or(30.0);
  const int width = args.integer("width", 1280, 16, 16384);
  const int height = args.integer("height", 720, 16, 16384);
  const render::Backend backend = render::parseBackend(args.valueOr("backend", "auto"));
  const bool quiet = args.flag("quiet");
  view::RunSceneOptions sceneOptions;
  const std::string part = args.valueOr("pressure", "total");
  if (part == "hydrostatic")
    sceneOptions.pressure = view::PressurePart::kHydrostatic;
  else if (part == "fk")
    sceneOptions.pressure = view::PressurePart::kFroudeKrylov;
  else if (part == "radiation")
    sceneOptions.pressure = view::PressurePart::kRadiation;
  else if (part == "diffraction")
    sceneOptions.pressure = view::PressurePart::kDiffraction;
  else if (part != "total")
    throw InputError(
        "--pressure takes total, hydrostatic, fk, radiation or diffraction, not '" + part + "'", "",
        0, "--pressure");
  if (args.flag("see-through"))
    sceneOptions.hullOpacity = 0.35;
  if (args.flag("no-annotations"))
    sceneOptions.showAnnotations = false;
  args.finish();
  if (!png && !video && !pvd)
    throw InputError("nothing to write: give --png FILE, --mp4 FILE or --pvd DIR");
  if (png)
    refuseOverwritingInput(*png, {path}, "--png");
  if (video)
    refuseOverwritingInput(*video, {path}, "--mp4");
  if (pvd)
    refuseOverwritingInput(*pvd, {path}, "--pvd");
  if (every && !(*every > 0.0))
    throw InputError("must be positive", "", 0, "--every");
  if (!(fps > 0.0 && fps <= 240.0))
    throw InputError("must be in (0, 240]", "", 0, "--fps");
  if (!(speedup > 0.0))
    throw InputError("must be positive", "", 0, "--speedup");
  const Case c = loadCase(path, sets);
  const double duration = c.simulation.duration;
  const double t0 = fromOpt.value_or(0.0);
  const double t1 = toOpt.value_or(duration);
  const double tPicture = timeOpt.value_or(duration);
  for (const auto& [value, key] : {std::pair{t0, "--from"}, {t1, "--to"}, {tPicture, "--time"}}) {
    if (value < 0.0 || value > duration + 1e-9) {
      throw InputError("must lie within the run (0 to " + std::to_string(duration) + " s)", "", 0,
                       key);
    }
  }
  if ((video || pvd) && !(t1 > t0))
    throw InputError("must be after --from", "", 0, "--to");
  auto runPtr = std::make_unique<build::Run>(c);
  // The panels' radiation and diffraction pressure: for those parts, and in the total where the
  // case has them (the panel method's radiation at zero speed).
  std::unique_ptr<build::HullPressureParts> parts;
  const bool linearPart = sceneOptions.pressure == view::PressurePart::kRadiation ||
                          sceneOptions.pressure == view::PressurePart::kDiffraction;
  if (linearPart || (sceneOptions.pressure == view::PressurePart::kTotal &&
                     c.hydro.radiation.source == RadiationSource::kBem && c.ship.speed == 0.0)) {
    try {
      parts = std::make_unique<build::HullPressureParts>(*runPtr);
    } catch (const InputError& e) {
      if (linearPart)
        throw;
      if (!quiet)
        std::cerr << "seaway render: the total pressure without radiation and diffraction: "
                  << e.what() << "\n";
    }
  }
  auto newRun = [&]() {
    runPtr = std::make_unique<build::Run>(c);
    if (parts)
      parts = std::make_unique<build::HullPressureParts>(*runPtr, parts->table());
    sceneOptions.parts = parts.get();
  };
  if (parts && sceneOptions.pressure == view::PressurePart::kDiffraction &&
      !parts->hasDiffraction())
    throw InputError(
        "the case has no scattering to draw (calm water, or hydrodynamics.diffraction: false)",
        c.path, 0, c.waves.type == waves::WaveType::kCalm ? "waves" : "hydrodynamics.diffraction");
  sceneOptions.parts = parts.get();
  const double dt = c.simulation.dt;
  // Steps the run to time t (whole steps); false when the run stopped early. Progress goes to
  // stderr twice a second (simulated time, and frames when writing a video).
  auto lastReport = std::chrono::steady_clock::now();
  long framesDone = -1, framesTotal = 0;
  auto report = [&](bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!quiet && (force || now - lastReport > std::chrono::milliseconds(500))) {
      lastReport = now;
      std::cerr << "seaway render: t = " << static_cast<long>(runPtr->state().t) << " / "
                << duration << " s";
      if (framesDone >= 0)
        std::cerr << ", frame " << framesDone << " / " << framesTotal;
      std::cerr << "\r" << std::flush;
    }
  };
  auto advanceTo = [&](double t) {
    while (runPtr->state().t < t - 0.5 * dt) {
      if (!runPtr->simulator().step(runPtr->state(), dt).ok)
        return false;
      report(false);
    }
    return true;
  };
  // The framing (camera box, colour range) stays fixed through a video.
  std::unique_ptr<view::RunFramer> framer =
      std::make_unique<view::RunFramer>(*runPtr, camera, sceneOptions);
  auto frame = [&]() { return framer->frame(*runPtr); };
  if (png) {
    const bool ok = advanceTo(tPicture);
    if (!quiet && tPicture > 0.0) {
      report(true);
      std::cerr << "\n";
    }
    render::Renderer renderer(render::RenderOptions{width, height, backend, true});
    renderer.renderToPng(frame(), *png);
    std::cout << "wrote " << *png << " at t = " << runPtr->state().t << " s"
              << (ok ? "" : " (the run stopped early)") << " (" << width << "x" << height << ", "
              << render::backendName(renderer.backend()) << ")\n";
  }
  if (video) {
    if (runPtr->state().t > t0 + 1e-9) {
      newRun();
      framer = std::make_unique<view::RunFramer>(*runPtr, camera, sceneOptions);
    }
    render::VideoWriter writer;
    writer.open(*video, width, height, fps, backend);
    const long frames = std::max(1L, std::lround((t1 - t0) * fps / speedup));
    long written = 0;
    framesTotal = frames;
    for (long i = 0; i < frames; ++i) {
      framesDone = i;
      if (!advanceTo(t0 + static_cast<double>(i) * speedup / fps))
        break;
      writer.addFrame(frame());
      ++written;
      report(false);
    }
    framesDone = written;
    report(true);
    if (!quiet)
      std::cerr << "\n";
    const std::string used = render::backendName(writer.renderer().backend());
    writer.close();
    std::cout << "wrote " << *video << " (" << written << " frames, t = " << t0 << " to "
              << runPtr->state().t << " s, " << width << "x" << height << " at " << fps << " fps, "
              << used << ")\n";
  }
  if (pvd) {
    // The run's scenes as a ParaView series, unframed (no annotations: they are the picture's).
    if (runPtr->state().t > t0 + 1e-9)
      newRun();
    view::ParaviewSeries series(*pvd, c.name);
    view::RunSceneOptions options = sceneOptions;
    options.showAnnotations = false;
    options.horizon = 0.0;
    const double step = every.value_or(c.output.every);
    const long frames = std::lround(std::floor((t1 - t0) / step + 1e-9)) + 1;
    framesTotal = frames;
    bool stopped = false;
    for (long i = 0; i < frames; ++i) {
      framesDone = i;
      if (!advanceTo(t0 + static_cast<double>(i) * step)) {
        stopped = true;
        break;
      }
      series.add(runPtr->state().t, view::sceneOfRun(*runPtr, options));
      report(false);
    }
    framesDone = series.frames();
    report(true);
    if (!quiet)
      std::cerr << "\n";
    std::cout << "wrote " << series.collection() << " (" << series.frames() << " frames, t = " << t0
              << " to " << runPtr->state().t << " s" << (stopped ? ", the run stopped early" : "")
              << ")\n";
  }
  return 0;
}

int runRender(Args& args) {
  if (!args.positionals().empty())
    return renderCase(args);
  const std::string spec = args.required("hull");
  const double scale =
      args.number("scale", static_cast<int>(Quantity::kDimensionless)).value_or(1.0);
  const std::optional<double> draft = args.number("draft", static_cast<int>(Quantity::kLength));
  const std::optional<double> heelOpt = args.number("heel", static_cast<int>(Quantity::kAngle));
  const scene::CameraPreset camera =
      scene::parseCameraPreset(args.valueOr("view", "three-quarter"));
  const std::optional<std::string> png = args.value("png");
  const std::optional<std::string> video = args.value("mp4");
  const int frames = args.integer("frames", 60, 1, 100000);
  const double fps = args.number("fps", static_cast<int>(Quantity::kDimensionless)).value_or(30.0);
  const int width = args.integer("width", 1280, 16, 16384);
  const int height = args.integer("height", 720, 16, 16384);
  const render::Backend backend = render::parseBackend(args.valueOr("backend", "auto"));
  const double rho =
      args.number("rho", static_cast<int>(Quantity::kDensity)).value_or(kRhoSeaWater);
  args.finish();

  // Check the numbers before loading the hull.
  if (!png && !video)
    throw InputError("nothing to write: give --png FILE or --mp4 FILE");
  if (png)
    refuseOverwritingInput(*png, {spec}, "--png");
  if (video)
    refuseOverwritingInput(*video, {spec}, "--mp4");
  if (!(scale > 0.0))
    throw InputError("the scale must be positive", "", 0, "--scale");
  if (!(rho > 0.0))
    throw InputError("the density must be positive", "", 0, "--rho");
  if (!(fps > 0.0 && fps <= 240.0))
    throw InputError("must be in (0, 240]", "", 0, "--fps");
  if (heelOpt && !(std::abs(*heelOpt) < 0.5 * kPi)) {
    throw InputError("heel must lie strictly between -90 and 90 deg", "", 0, "--heel");
  }
  if (draft && !(*draft > 0.0)) {
    throw InputError("the draft must be positive (from the lowest point of the hull)", "", 0,
                     "--draft");
  }

  // The hull, with its waterline at z = 0.
  View view;
  view.hull = geometry::loadHull(spec, scale);
  if (view.hull.empty())
    throw InputError("the hull has no faces", spec);
  if (draft)
    view.hull.translate(Vec3(0.0, 0.0, -(geometry::baselineZ(view.hull) + *draft)));
  view.name = spec + " (" + std::to_string(view.hull.faceCount()) + " panels)";
  view.camera = camera;
  view.rho = rho;
  view.sea = scene::surroundingRect(view.hull.bounds());

  if (png) {
    const double heel = heelOpt.value_or(0.0);
    render::Renderer renderer(render::RenderOptions{width, height, backend, true});
    renderer.renderToPng(sceneAt(view, heel), *png);
    std::cout << "wrote " << *png << " (" << width << "x" << height << ", "
              << render::backendName(renderer.backend()) << ": " << renderer.glRenderer() << ")\n";
  }
  if (video) {
    // A sine sweep of heel; camera and colour range fixed to the extremes so frames agree.
    const double amplitude = heelOpt ? std::abs(*heelOpt) : deg2rad(15.0);
    scene::Scene extreme = sceneAt(view, amplitude);
    geometry::BoundingBox box = scene::fitBounds(extreme);
    const geometry::BoundingBox other = scene::fitBounds(sceneAt(view, -amplitude));
    box.min = box.min.cwiseMin(other.min);
    box.max = box.max.cwiseMax(other.max);
    const auto range = scene::effectiveScalarRange(extreme);
    render::VideoWriter writer;
    writer.open(*video, width, height, fps, backend);
    for (int i = 0; i < frames; ++i) {
      scene::Scene s = sceneAt(view, amplitude * std::sin(2.0 * kPi * i / frames));
      s.fitBox = box;
      s.scalarRange = range;
      writer.addFrame(s);
    }
    const std::string used = render::backendName(writer.renderer().backend());
    writer.close();
    std::cout << "wrote " << *video << " (" << frames << " frames, " << width << "x" << height
              << " at " << fps << " fps, " << used << ")\n";
  }
  return 0;
}

SEAWAY_COMMAND(Command{"render", "pictures and videos of a run or a hull, coloured with pressure",
                       kHelp, runRender});

}  // namespace
}  // namespace seaway::cli
