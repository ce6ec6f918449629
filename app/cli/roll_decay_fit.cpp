#include "roll_decay_fit.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "seaway/analysis/roll_decay.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {

const char* const kRollDecayFitUsage =
    "usage: seaway roll-decay fit RECORD.csv [--model linear|quadratic|cubic]\n"
    "                             [--amplitude ANGLE] [--json]\n\n"
    "Fits phi'' + b1 phi' + b2 phi'|phi'| + b3 phi'^3 + w0^2 phi = 0 to a free roll decay\n"
    "record by least squares on the whole record (RK4 simulation, Levenberg-Marquardt),\n"
    "started from the logarithmic decrement of the peaks.\n\n"
    "  RECORD.csv        columns time_s and roll_deg (or roll_rad), or the first two numeric\n"
    "                    columns as time in s and roll in deg; '#' lines are comments\n"
    "  --model M         damping terms fitted: linear (b1), quadratic (b1, b2) or cubic\n"
    "                    (b1, b2, b3); default linear\n"
    "  --amplitude ANGLE amplitude of the reported equivalent linear damping ratio\n"
    "                    ('10 deg'; a bare number is in rad); default the largest peak\n"
    "  --json            machine-readable output: w0_rad_s, period_s, zeta, b1_per_s, b2\n"
    "                    (1/rad), b3 (s/rad^2), rms_residual_deg, peaks, log_decrement ...\n\n"
    "Exit status: 0 success, 1 the fit failed, 2 bad input.\n";

namespace {

// The fit as one JSON object.
void printJson(std::ostream& out, const std::string& path, const analysis::RollDecayFit& f,
               std::size_t samples) {
  const analysis::RollDecayAnalysis& a = f.analysis;
  const analysis::RollDecayParameters& p = f.parameters;
  out << "{\n";
  out << "  \"record\": " << jsonString(path) << ",\n";
  out << "  \"model\": " << jsonString(analysis::dampingModelName(f.model)) << ",\n";
  out << "  \"samples\": " << samples << ",\n";
  out << "  \"w0_rad_s\": " << jsonNumber(p.omega0) << ",\n";
  out << "  \"natural_period_s\": " << jsonNumber(2.0 * kPi / p.omega0) << ",\n";
  out << "  \"period_s\": " << jsonNumber(a.dampedPeriod) << ",\n";
  out << "  \"zeta\": " << jsonNumber(f.zeta) << ",\n";
  out << "  \"b1_per_s\": " << jsonNumber(p.b1) << ",\n";
  out << "  \"b2\": " << jsonNumber(p.b2) << ",\n";
  out << "  \"b3\": " << jsonNumber(p.b3) << ",\n";
  out << "  \"amplitude_deg\": " << jsonNumber(rad2deg(f.referenceAmplitude)) << ",\n";
  out << "  \"zeta_eq\": " << jsonNumber(f.equivalentZeta) << ",\n";
  out << "  \"rms_residual_deg\": " << jsonNumber(rad2deg(f.rmsResidual)) << ",\n";
  out << "  \"roll0_deg\": " << jsonNumber(rad2deg(f.roll0)) << ",\n";
  out << "  \"roll_rate0_deg_s\": " << jsonNumber(rad2deg(f.rollRate0)) << ",\n";
  out << "  \"iterations\": " << f.iterations << ",\n";
  out << "  \"converged\": " << (f.converged ? "true" : "false") << ",\n";
  out << "  \"log_decrement\": " << jsonNumber(a.meanLogDecrement) << ",\n";
  out << "  \"zeta_log_decrement\": " << jsonNumber(a.zeta) << ",\n";
  out << "  \"log_decrements\": [";
  for (std::size_t i = 0; i < a.logDecrements.size(); ++i) {
    out << (i ? ", " : "") << jsonNumber(a.logDecrements[i]);
  }
  out << "],\n";
  out << "  \"extinction\": {\"a\": " << jsonNumber(a.extinctionFit.a)
      << ", \"b_per_rad\": " << jsonNumber(a.extinctionFit.b)
      << ", \"b1_per_s\": " << jsonNumber(a.extinctionFit.b1)
      << ", \"b2\": " << jsonNumber(a.extinctionFit.b2) << "},\n";
  out << "  \"peaks\": [";
  for (std::size_t i = 0; i < a.peaks.size(); ++i) {
    out << (i ? ",\n    " : "\n    ") << "{\"t_s\": " << jsonNumber(a.peaks[i].time)
        << ", \"roll_deg\": " << jsonNumber(rad2deg(a.peaks[i].roll)) << "}";
  }
  out << "\n  ]\n}\n";
}

// The fit as readable text.
void printText(std::ostream& out, const std::string& path, const analysis::RollDecayFit& f,
               std::size_t samples) {
  const analysis::RollDecayAnalysis& a = f.analysis;
  const analysis::RollDecayParameters& p = f.parameters;
  char buf[160];
  out << "roll decay fit of " << path << " (" << analysis::dampingModelName(f.model) << " damping, "
      << samples << " samples, " << a.peaks.size() << " peaks)\n";
  std::snprintf(buf, sizeof buf, "  w0                 %.6f rad/s (natural period %.4f s)\n",
                p.omega0, 2.0 * kPi / p.omega0);
  out << buf;
  std::snprintf(buf, sizeof buf, "  damped period      %.4f s\n", a.dampedPeriod);
  out << buf;
  std::snprintf(buf, sizeof buf, "  zeta               %.6f (b1 = %.6g 1/s)\n", f.zeta, p.b1);
  out << buf;
  std::snprintf(buf, sizeof buf, "  b2                 %.6g 1/rad\n", p.b2);
  out << buf;
  std::snprintf(buf, sizeof buf, "  b3                 %.6g s/rad^2\n", p.b3);
  out << buf;
  std::snprintf(buf, sizeof buf, "  zeta equivalent    %.6f at %.3f deg\n", f.equivalentZeta,
                rad2deg(f.referenceAmplitude));
  out << buf;
  std::snprintf(buf, sizeof buf, "  log decrement      %.6f mean (zeta %.6f)\n", a.meanLogDecrement,
                a.zeta);
  out << buf;
  std::snprintf(buf, sizeof buf,
                "  extinction         dphi = %.6g phi + %.6g phi^2 per half cycle (rad)\n",
                a.extinctionFit.a, a.extinctionFit.b);
  out << buf;
  std::snprintf(buf, sizeof buf, "  rms residual       %.6g deg\n", rad2deg(f.rmsResidual));
  out << buf;
  out << "  iterations         " << f.iterations << (f.converged ? " (converged)" : " (stopped)")
      << "\n";
}

}  // namespace

int rollDecayFit(Args& args) {
  // Options first: a flag hands back a positional it swallowed ("--json RECORD.csv").
  const bool json = args.flag("json");
  const analysis::DampingModel model = analysis::parseDampingModel(args.valueOr("model", "linear"));
  const std::optional<double> amplitude =
      args.number("amplitude", static_cast<int>(Quantity::kAngle));
  if (amplitude && !(*amplitude > 0.0)) {
    throw InputError("must be positive", "", 0, "--amplitude");
  }

  // The record: the first positional after the verb.
  const std::vector<std::string>& pos = args.positionals();
  const std::size_t first = !pos.empty() && pos.front() == "fit" ? 1 : 0;
  const std::string path = args.positional(first, "roll record (RECORD.csv)");
  if (pos.size() > first + 1) {
    throw InputError("unexpected argument '" + pos[first + 1] + "'", "", 0, args.command());
  }
  args.finish();
  const analysis::RollRecord record = analysis::readRollRecord(path);

  // Fit and report.
  analysis::RollDecayFitOptions options;
  options.model = model;
  options.referenceAmplitude = amplitude.value_or(0.0);
  const analysis::RollDecayFit fit = analysis::fitRollDecay(record, options);
  if (!fit.converged) {
    std::cerr << "seaway roll-decay fit: warning: the fit stopped after " << fit.iterations
              << " iterations without converging\n";
  }
  if (json) {
    printJson(std::cout, path, fit, record.time.size());
  } else {
    printText(std::cout, path, fit, record.time.size());
  }
  return 0;
}

}  // namespace seaway::cli
