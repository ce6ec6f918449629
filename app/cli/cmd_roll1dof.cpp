// seaway roll1dof: one-degree-of-freedom roll with a GM (or GZ curve) varying in time, the
// damped Mathieu equation's home outside the unit tests and the form of the parametric roll
// check of the second-generation intact stability criteria (analysis/roll1dof.h).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "command.h"
#include "seaway/analysis/roll1dof.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway roll1dof --period T0 --gm GM0 [--gm-amplitude GMA --gm-period TE]\n"
    "                       [--gm-phase ANGLE] [--damping ZETA] [--quadratic B2]\n"
    "                       [--restoring linear|sine | --gz-table FILE.csv] [--roll0 ANGLE]\n"
    "                       [--rate0 RATE] [--duration T] [--dt DT] [--out FILE.csv] [--json]\n"
    "\n"
    "One degree of freedom of roll with the restoring arm varying in time:\n"
    "  phi'' + 2 zeta w0 phi' + b2 phi' |phi'| + w0^2 (GM(t) / GM0) GZ0(phi) / GM0 = 0,\n"
    "  w0 = 2 pi / T0, GM(t) = GM0 + GMA cos(2 pi t / TE + eps).\n"
    "  --period T0        natural roll period at GM0 (s; it carries the inertia)\n"
    "  --gm GM0           still-water GM (m)\n"
    "  --gm-amplitude GMA amplitude of the GM variation (m; default 0) and --gm-period TE its\n"
    "                     period (s; TE = T0 / 2 is the principal parametric resonance)\n"
    "  --gm-phase ANGLE   eps (default 0)\n"
    "  --damping ZETA     linear damping, fraction of critical (default 0; '5 %' accepted)\n"
    "  --quadratic B2     quadratic damping coefficient (1/rad, default 0)\n"
    "  --restoring        linear (GZ0 = GM0 phi, the Mathieu equation; the default) or sine\n"
    "                     (GM0 sin phi); --gz-table FILE: a still-water GZ curve (heel_deg,gz_m\n"
    "                     rows, heel increasing from 0), scaled by GM(t) / GM0\n"
    "  --roll0, --rate0   initial roll (default 5 deg) and roll rate (default 0)\n"
    "  --duration T       default 200 T0; --dt DT default the smaller of T0 and TE over 100\n"
    "  --out FILE.csv     time_s,roll_deg,roll_rate_deg_s,gm_m\n"
    "Prints whether the roll grows, decays or holds steady (the envelope changes by less than\n"
    "1 %): the least-squares slope of ln|peak roll| over the second half of the run (1/s); a\n"
    "run stops at a capsize (90 deg, or the table's last heel).\n"
    "Exit status: 0 (either way: that is the result), 2 bad input.\n";

int runRoll1Dof(Args& args) {
  analysis::Roll1DofSpec s;
  const auto need = [&](const char* key, Quantity q) {
    const auto v = args.number(key, static_cast<int>(q));
    if (!v)
      throw InputError("is required", "", 0, std::string("--") + key);
    return *v;
  };
  s.naturalPeriod = need("period", Quantity::kTime);
  s.gm0 = need("gm", Quantity::kLength);
  s.gmAmplitude = args.number("gm-amplitude", static_cast<int>(Quantity::kLength)).value_or(0.0);
  const auto te = args.number("gm-period", static_cast<int>(Quantity::kTime));
  s.modulationPhase = args.number("gm-phase", static_cast<int>(Quantity::kAngle)).value_or(0.0);
  s.zeta = args.number("damping", static_cast<int>(Quantity::kDimensionless)).value_or(0.0);
  s.quadratic = args.number("quadratic", static_cast<int>(Quantity::kDimensionless)).value_or(0.0);
  const auto restoring = args.value("restoring");
  const auto table = args.value("gz-table");
  s.roll0 = args.number("roll0", static_cast<int>(Quantity::kAngle)).value_or(deg2rad(5.0));
  s.rollRate0 = args.number("rate0", static_cast<int>(Quantity::kAngularRate)).value_or(0.0);
  const auto duration = args.number("duration", static_cast<int>(Quantity::kTime));
  const auto dt = args.number("dt", static_cast<int>(Quantity::kTime));
  const auto out = args.value("out");
  const bool json = args.flag("json");
  args.finish();

  if (s.gmAmplitude > 0.0 && !te)
    throw InputError("a GM amplitude needs its period", "", 0, "--gm-period");
  s.modulationPeriod = te.value_or(0.0);
  if (table && restoring)
    throw InputError("give --restoring or --gz-table, not both", "", 0, "--gz-table");
  if (restoring) {
    if (*restoring == "linear")
      s.restoring = analysis::Roll1DofRestoring::kLinear;
    else if (*restoring == "sine")
      s.restoring = analysis::Roll1DofRestoring::kSine;
    else
      throw InputError("'" + *restoring + "' is not linear or sine", "", 0, "--restoring");
  }
  if (table) {
    s.restoring = analysis::Roll1DofRestoring::kTable;
    s.gzTable = analysis::readGzTable(*table);
  }
  if (!(s.naturalPeriod > 0.0) || !std::isfinite(s.naturalPeriod))
    throw InputError("the natural roll period must be positive", "", 0, "--period");
  s.duration = duration.value_or(200.0 * s.naturalPeriod);
  double finest = s.naturalPeriod;
  if (s.gmAmplitude > 0.0 && s.modulationPeriod > 0.0)
    finest = std::min(finest, s.modulationPeriod);
  s.dt = dt.value_or(finest / 100.0);
  if (out && table)
    refuseOverwritingInput(*out, {*table}, "--out");
  analysis::Roll1DofResult r;
  try {
    r = analysis::simulateRoll1Dof(s);
  } catch (const InputError& e) {
    // The core names its keys without the dashes.
    throw InputError(e.detail(), e.file(), e.line(), e.key().empty() ? "" : "--" + e.key());
  }
  if (out) {
    AtomicFile f(*out);
    f.stream() << "time_s,roll_deg,roll_rate_deg_s,gm_m\n";
    char row[128];
    for (std::size_t i = 0; i < r.time.size(); ++i) {
      std::snprintf(row, sizeof row, "%.6f,%.9g,%.9g,%.9g\n", r.time[i], rad2deg(r.roll[i]),
                    rad2deg(r.rollRate[i]), r.gm[i]);
      f.stream() << row;
    }
    f.commit();
  }
  // Steady: the fitted envelope changes by less than 1 % over the fitted peaks (a nonlinear
  // restoring arm that limits a parametric roll).
  const char* verdict = r.capsized                                  ? "capsizes"
                        : !std::isfinite(r.growthRate)              ? "undetermined (too few peaks)"
                        : std::abs(r.growthRate) * r.fitSpan < 0.01 ? "steady"
                        : r.growthRate > 0.0                        ? "grows"
                                                                    : "decays";
  if (json) {
    std::cout << "{\"verdict\": " << jsonString(verdict)
              << ", \"growth_rate_per_s\": " << jsonNumber(r.growthRate)
              << ", \"peaks_fitted\": " << r.peaksFitted
              << ", \"fit_span_s\": " << jsonNumber(r.fitSpan)
              << ", \"max_abs_roll_deg\": " << jsonNumber(rad2deg(r.maxAbsRoll))
              << ", \"capsized\": " << (r.capsized ? "true" : "false")
              << ", \"capsize_time_s\": " << jsonNumber(r.capsized ? r.capsizeTime : std::nan(""))
              << ", \"duration_s\": " << jsonNumber(r.time.back()) << "}\n";
  } else {
    std::printf("roll %s: growth rate %.6g 1/s over %d peaks, max roll %.3f deg", verdict,
                r.growthRate, r.peaksFitted, rad2deg(r.maxAbsRoll));
    if (r.capsized)
      std::printf(", capsize at t = %.2f s", r.capsizeTime);
    std::printf("\n");
  }
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"roll1dof",
                       "one-DOF roll with GM or GZ varying in time (Mathieu, parametric roll)",
                       kHelp, runRoll1Dof});

}  // namespace seaway::cli
