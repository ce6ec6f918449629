// seaway run: a time-domain simulation of a case.

#include <filesystem>
#include <fstream>
#include <iostream>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/parallel.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway run CASE.yaml [--out DIR] [--set key=value ...] [--stats-from T]\n"
    "                  [--threads N] [--quiet] [--checkpoint-every T] [--resume FILE]\n"
    "\n"
    "Runs the time-domain simulation of a case and writes\n"
    "  DIR/timeseries.csv  one row per output interval (time_s, surge_m, sway_m, heave_m,\n"
    "                      roll_deg, pitch_deg, yaw_deg, wave_elevation_m, velocities,\n"
    "                      then the outputs of appendages, devices and controllers)\n"
    "  DIR/summary.json    statistics (max_abs_roll_deg, rms_roll_deg, ...), wall time,\n"
    "                      realtime_factor and the stop reason\n"
    "--stats-from T: the statistics (summary.json, the line printed) leave out the rows before\n"
    "T (a start-up transient, an initial heel); significant_roll_deg is 2 sigma of roll.\n"
    "--threads N: threads of the body-nonlinear pressure integration and the wave kernel\n"
    "(default 1; worth it for a body-nonlinear run on a machine with idle cores, see\n"
    "engine_bench in the README); the results do not depend on N.\n"
    "DIR defaults to out/<case name>. --set overrides a case key (dotted path, the value\n"
    "is read as YAML, e.g. --set 'ship.speed=12 kn' --set waves.seed=7).\n"
    "Files are written under temporary names and renamed when complete, so a failed run\n"
    "never overwrites earlier results; summary.json comes last and names the size and\n"
    "FNV-1a hash of timeseries.csv (a pair cut apart by a kill between the renames does not\n"
    "match). Progress goes to stderr.\n"
    "--checkpoint-every T: every T simulated seconds the whole run state goes to\n"
    "DIR/checkpoint.bin (written atomically); --resume FILE continues from one with the same\n"
    "case and --set values, and writes the same timeseries.csv as an uninterrupted run, bit\n"
    "for bit (a case with an FMU or a plug-in cannot be checkpointed: their state is inside\n"
    "their binary; an error says so).\n"
    "Exit status: 0 completed (also when the ship capsizes: that is a result), 1 the run\n"
    "diverged (the record up to then is kept), 2 bad input.\n";

int runCase(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  const auto outOpt = args.value("out");
  const bool quiet = args.flag("quiet");
  const int threads = args.integer("threads", 1, 1, 256);
  const double statsFrom =
      args.number("stats-from", static_cast<int>(Quantity::kTime)).value_or(0.0);
  const auto checkpointEvery = args.number("checkpoint-every", static_cast<int>(Quantity::kTime));
  const auto resume = args.value("resume");
  args.finish();
  const Case c = loadCase(path, sets);
  if (!(statsFrom >= 0.0) || statsFrom >= c.simulation.duration)
    throw InputError("the statistics must start within the run (0 <= T < duration " +
                         std::to_string(c.simulation.duration) + " s)",
                     "", 0, "--stats-from");
  setStageThreads(threads);
  build::Run run(c);
  for (const std::string& w : run.built().warnings)
    std::cerr << "seaway run: warning: " << w << "\n";
  const std::filesystem::path dir =
      outOpt ? std::filesystem::path(*outOpt) : std::filesystem::path("out") / c.name;
  std::error_code dirError;
  std::filesystem::create_directories(dir, dirError);
  if (dirError)
    throw InputError("cannot make the output folder: " + dirError.message(), dir.string(), 0,
                     "--out");
  for (const char* name : {"timeseries.csv", "summary.json"})
    refuseOverwritingInput(dir / name, {path}, "--out");
  AtomicFile csv(dir / "timeseries.csv");
  build::CsvRecorder recorder(csv.stream());
  build::RunOptions opt;
  opt.statsFrom = statsFrom;
  // The case as run: its bytes and the overrides (a resume checks that they are the same).
  opt.fingerprint = build::fileHash(path);
  for (const std::string& s : sets)
    opt.fingerprint += "\n" + s;
  if (checkpointEvery) {
    if (!(*checkpointEvery >= c.simulation.dt) || *checkpointEvery > c.simulation.duration)
      throw InputError("the checkpoint interval must be between the time step and the duration", "",
                       0, "--checkpoint-every");
    opt.checkpointEvery = *checkpointEvery;
    opt.checkpointPath = (dir / "checkpoint.bin").string();
    refuseOverwritingInput(opt.checkpointPath, {path}, "--out");
  }
  if (resume)
    opt.resumeFrom = *resume;
  if (!quiet) {
    opt.progress = [](double t, double duration) {
      std::cerr << "seaway run: t = " << static_cast<int>(t) << " / " << duration << " s\r"
                << std::flush;
    };
  }
  const build::RunSummary s = run.execute(recorder, opt);
  if (!quiet)
    std::cerr << "\n";
  csv.commit();
  AtomicFile json(dir / "summary.json");
  // Written after the CSV, naming its hash: a summary and a CSV of two runs do not pass as
  // one set.
  build::writeSummaryJson(json.stream(), c, run.built(), s, (dir / "timeseries.csv").string());
  json.commit();
  std::cout << "seaway run: " << c.name << ": " << s.message << ", " << s.simulatedTime
            << " s simulated in " << s.wallTime << " s (" << s.realtimeFactor
            << "x real time); max |roll| " << s.stats.at("roll_deg").maxAbs << " deg\n"
            << "  " << (dir / "timeseries.csv").string() << "\n  "
            << (dir / "summary.json").string() << "\n";
  return s.reason == dynamics::StopReason::kDiverged || s.reason == dynamics::StopReason::kFailed
             ? 1
             : 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"run", "time-domain simulation of a case", kHelp, runCase});

}  // namespace seaway::cli
