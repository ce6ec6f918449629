// seaway roll-decay: simulate a free roll decay of a case, or fit damping to a record.

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "command.h"
#include "roll_decay_fit.h"
#include "seaway/atomic_file.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const std::string kHelp =
    std::string(
        "usage: seaway roll-decay simulate CASE.yaml [--roll ANGLE] [--duration T] [--set k=v "
        "...]\n"
        "                                  [--out RECORD.csv]\n"
        "       seaway roll-decay fit RECORD.csv [--model linear|quadratic|cubic] [--json]\n"
        "\n"
        "simulate: the case's ship released from a heel (default 10 deg) in calm water, with the\n"
        "  case's damping, added mass and degrees of freedom; writes the time series (time_s,\n"
        "  roll_deg, ...) to RECORD.csv (default out/<case>/roll_decay.csv).\n"
        "fit: ") +
    kRollDecayFitUsage;

int simulate(Args& args) {
  const std::string path = args.positional(1, "case file");
  const double roll = args.number("roll", static_cast<int>(Quantity::kAngle)).value_or(deg2rad(10));
  const auto duration = args.value("duration");
  std::vector<std::string> sets = args.values("set");
  const auto outOpt = args.value("out");
  args.finish();
  sets.push_back("waves=calm");
  sets.push_back("ship.initial.roll=" + std::to_string(roll));
  if (duration)
    sets.push_back("simulation.duration=" + *duration);
  const Case c = loadCase(path, sets);
  build::Run run(c);
  const std::filesystem::path file = outOpt
                                         ? std::filesystem::path(*outOpt)
                                         : std::filesystem::path("out") / c.name / "roll_decay.csv";
  if (file.has_parent_path())
    std::filesystem::create_directories(file.parent_path());
  refuseOverwritingInput(file, {path}, "--out");
  AtomicFile out(file);
  build::CsvRecorder rec(out.stream());
  const build::RunSummary s = run.execute(rec);
  out.commit();
  std::cout << "seaway roll-decay: " << c.name << ": released from " << rad2deg(roll) << " deg, "
            << s.simulatedTime << " s simulated (" << s.message << "); natural roll "
            << "period " << run.built().naturalPeriods[1] << " s; record: " << file.string()
            << "\n";
  return s.reason == dynamics::StopReason::kDiverged || s.reason == dynamics::StopReason::kFailed
             ? 1
             : 0;
}

int rollDecay(Args& args) {
  const std::string verb = args.positional(0, "verb (simulate or fit)");
  if (verb == "simulate")
    return simulate(args);
  if (verb == "fit")
    return rollDecayFit(args);
  throw InputError("unknown verb '" + verb + "' (expected simulate or fit)", "", 0, "roll-decay");
}

}  // namespace

SEAWAY_COMMAND(Command{"roll-decay", "simulate a roll decay or fit damping to a record", kHelp,
                       rollDecay});

}  // namespace seaway::cli
