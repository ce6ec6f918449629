// seaway sweep: parameter sweeps over case keys.

#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "command.h"
#include "seaway/analysis/sweep.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway sweep SWEEP.yaml [--out DIR] [--jobs N]\n"
    "\n"
    "Runs a base case over a grid of case keys and writes DIR/sweep.csv: one row per point\n"
    "with the swept values, the wave and encounter frequency of the dominant component, the\n"
    "metrics (default max_abs_roll_deg, rms_roll_deg, max_abs_pitch_deg) and the stop reason.\n"
    "A sweep file:\n"
    "  case: parametric_roll.yaml        # relative to the sweep file\n"
    "  set: {simulation.duration: 600 s} # overrides for every point\n"
    "  grid:                             # Cartesian product, last key fastest\n"
    "    waves.frequency: {from: 0.40 rad/s, to: 0.62 rad/s, count: 12}\n"
    "    ship.speed: [0 kn, 5 kn]\n"
    "  stats_from: 100 s                 # skip the start-up transient\n"
    "  metrics: [max_abs_roll_deg, roll_deg.rms]\n"
    "  baseline: {ship.speed: 0 kn}      # optional: a point to compare with; each metric\n"
    "                                    # gets <metric>_reduction_pct, 100 (1 - m / m_base)\n"
    "                                    # against the point with the same other values\n"
    "Points run in parallel on N threads (default: the number of cores).\n";

int runSweepCommand(Args& args) {
  const std::string path = args.positional(0, "sweep file");
  const auto outOpt = args.value("out");
  const auto jobsOpt = args.value("jobs");
  args.finish();
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (jobsOpt) {
    const auto [end, ec] =
        std::from_chars(jobsOpt->data(), jobsOpt->data() + jobsOpt->size(), jobs);
    if (ec != std::errc() || end != jobsOpt->data() + jobsOpt->size())
      throw InputError("'" + *jobsOpt + "' is not a whole number", "", 0, "--jobs");
    if (jobs < 1 || jobs > 256)
      throw InputError("must be between 1 and 256", "", 0, "--jobs");
  }
  const analysis::SweepSpec spec = analysis::loadSweep(path);
  const std::filesystem::path dir =
      outOpt ? std::filesystem::path(*outOpt)
             : std::filesystem::path("out") / std::filesystem::path(path).stem();
  std::filesystem::create_directories(dir);
  const auto points = analysis::runSweep(spec, jobs, [](int done, int total) {
    std::cerr << "seaway sweep: " << done << " / " << total << " points\r" << std::flush;
  });
  std::cerr << "\n";
  const auto file = dir / "sweep.csv";
  refuseOverwritingInput(file, {path}, "--out");
  AtomicFile out(file);
  analysis::writeSweepCsv(out.stream(), spec, points);
  out.commit();
  int bad = 0;
  for (const auto& p : points) {
    if (!p.error.empty()) {
      std::cerr << "seaway sweep: point failed: " << p.error << "\n";
      ++bad;
    }
  }
  std::cout << "seaway sweep: " << points.size() << " points -> " << file.string() << "\n";
  return bad ? 2 : 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"sweep", "parameter sweeps over case keys", kHelp, runSweepCommand});

}  // namespace seaway::cli
