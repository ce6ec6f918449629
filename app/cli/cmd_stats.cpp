// seaway stats: short-term statistics of a response over one or several runs (the seeds of
// one condition): moments, zero-up-crossing period, peaks, significant amplitudes, exceedance
// with confidence intervals, and extreme values (Weibull and Gumbel fits, most probable
// maximum in a duration).

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "seaway/analysis/crew_criteria.h"
#include "seaway/analysis/response_statistics.h"
#include "seaway/analysis/time_series_csv.h"
#include "seaway/error.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway stats RUN.csv [RUN2.csv ...] --column NAME [--from T] [--threshold A,B,...]\n"
    "                    [--confidence C] [--hours H] [--block S] [--sickness]\n"
    "                    [--exposure H] [--tipping K] [--json]\n"
    "\n"
    "Statistics of one column of runs' timeseries.csv (seaway run), the runs being records of\n"
    "the same condition (other seeds) pooled: after --from (default 0 s, the transient skipped),\n"
    "the mean, RMS, standard deviation, extremes, the mean zero-up-crossing period Tz, the peaks\n"
    "(the largest value above the mean between two up-crossings, one a cycle), the significant\n"
    "(mean of the highest third) and 1/10 amplitudes; for each --threshold (in the column's\n"
    "unit, above the mean) the fraction of peaks above it with its Wilson interval at\n"
    "--confidence (default 0.95) and the Rayleigh value exp(-a^2 / (2 sigma^2)) beside it; a\n"
    "Weibull fit of the peaks and a Gumbel fit of the maxima of blocks of --block seconds\n"
    "(default 20 Tz), each with the most probable maximum in --hours (default 3) and its\n"
    "standard error. --json writes one JSON object instead of the table.\n"
    "Crew criteria (crew_criteria.h gives the models and their sources): --sickness, for a\n"
    "vertical acceleration (m/s2, a point's NAME_vertical_acceleration_m_s2), gives the motion\n"
    "sickness dose value of ISO 2631-1 (the column weighted by Wf, from --from on) over the\n"
    "records and over --exposure hours (default 2) at the same rate, the standard's estimate\n"
    "of the percentage who vomit (MSDV / 3) and O'Hanlon and McCauley's incidence in two hours\n"
    "from the mean absolute acceleration and its frequency 2 pi / Tz. --tipping K, for a\n"
    "lateral specific force (a point's NAME_lateral_acceleration_m_s2), counts Graham's\n"
    "tipping interruptions (the force beyond K g either way, K = l / h) per minute, beside\n"
    "Rice's rate for a Gaussian response of the records' sigma and Tz.\n";

int runStats(Args& args) {
  const std::vector<std::string> paths = args.positionals();
  const std::string column = args.required("column");
  const double from = args.number("from", static_cast<int>(Quantity::kTime)).value_or(0.0);
  const auto thresholdText = args.value("threshold");
  const double confidence = args.number("confidence").value_or(0.95);
  const double hours = args.number("hours").value_or(3.0);
  const auto blockOpt = args.number("block", static_cast<int>(Quantity::kTime));
  const bool sickness = args.flag("sickness");
  const double exposure = args.number("exposure").value_or(2.0);
  const auto tipping = args.number("tipping");
  const bool json = args.flag("json");
  args.finish();
  if (!(exposure > 0.0 && exposure <= 1e6))
    throw InputError("must be a positive number of hours", "", 0, "--exposure");
  if (tipping && !(*tipping > 0.0 && *tipping < 10.0))
    throw InputError("must be a positive tipping coefficient l / h", "", 0, "--tipping");
  if (paths.empty())
    throw InputError("no time series given (RUN.csv ...)", "", 0, "stats");
  if (!std::isfinite(from))
    throw InputError("must be a finite time", "", 0, "--from");
  if (!(confidence > 0.0 && confidence < 1.0))
    throw InputError("must be between 0 and 1 (0.95 for 95 %)", "", 0, "--confidence");
  if (!(hours > 0.0 && hours <= 1e6))
    throw InputError("must be a positive number of hours", "", 0, "--hours");
  if (blockOpt && !(*blockOpt > 0.0 && std::isfinite(*blockOpt)))
    throw InputError("must be a positive time", "", 0, "--block");
  const std::vector<double> thresholds =
      thresholdText ? parseNumberList(*thresholdText, "--threshold") : std::vector<double>{};

  std::vector<analysis::Record> records;
  for (const std::string& path : paths) {
    const analysis::TimeSeriesTable t = analysis::readTimeSeriesCsv(path);
    const std::vector<double>& time = t.columns.front();
    const std::vector<double>& values = t.column(column, path);
    analysis::Record r;
    double first = 0.0, last = 0.0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] + 1e-9 < from)
        continue;
      if (r.values.empty())
        first = time[i];
      last = time[i];
      r.values.push_back(values[i]);
    }
    if (r.values.size() < 3)
      throw InputError("fewer than 3 rows after --from", path, 0, "--from");
    r.dt = (last - first) / static_cast<double>(r.values.size() - 1);
    // Uniform sampling (what seaway run records): every interval the same within 1e-6 of it.
    double previous = first;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] + 1e-9 < from || time[i] == first)
        continue;
      if (!(std::abs(time[i] - previous - r.dt) <= 1e-6 * r.dt + 1e-9))
        throw InputError(
            "the rows are not evenly spaced in time (at t = " + std::to_string(time[i]) + " s)",
            path);
      previous = time[i];
    }
    records.push_back(std::move(r));
  }
  const analysis::ResponseStatistics s = analysis::responseStatistics(records);
  const auto ex = analysis::exceedances(s, thresholds, confidence);
  const double seconds = 3600.0 * hours;
  std::optional<analysis::WeibullFit> weibull;
  std::optional<analysis::Estimate> weibullMax;
  std::string weibullWhy, gumbelWhy;
  try {
    weibull = analysis::fitWeibull(s.peaks);
    weibullMax = analysis::mostProbableMaximum(*weibull, s.tz, seconds);
  } catch (const InputError& e) {
    weibullWhy = e.detail();
  }
  std::optional<analysis::GumbelFit> gumbel;
  std::optional<analysis::Estimate> gumbelMax;
  try {
    const double block = blockOpt ? *blockOpt : 20.0 * s.tz;
    gumbel = analysis::fitGumbel(records, s.mean, block);
    gumbelMax = analysis::mostProbableMaximum(*gumbel, seconds);
  } catch (const InputError& e) {
    gumbelWhy = e.detail();
  }
  // Crew criteria.
  double msdv = 0.0, msdvExposure = 0.0, meanAbs = 0.0, msiOm = 0.0;
  if (sickness) {
    msdv = analysis::motionSicknessDoseValue(records);
    msdvExposure = msdv * std::sqrt(3600.0 * exposure / s.duration);
    long n = 0;
    for (const auto& r : records) {
      for (const double v : r.values) {
        meanAbs += std::abs(v - s.mean);
        ++n;
      }
    }
    meanAbs /= static_cast<double>(n);
    msiOm =
        s.tz > 0.0 ? analysis::motionSicknessIncidence(meanAbs, 2.0 * std::acos(-1.0) / s.tz) : 0.0;
  }
  long tips = 0;
  double tipsPerMinute = 0.0, riceTipsPerMinute = 0.0;
  if (tipping) {
    tips = analysis::countTips(records, *tipping);
    tipsPerMinute = 60.0 * static_cast<double>(tips) / s.duration;
    if (s.tz > 0.0) {
      const double w = 2.0 * std::acos(-1.0) / s.tz;
      riceTipsPerMinute =
          60.0 * analysis::tippingRate(s.std * s.std, w * w * s.std * s.std, *tipping);
    }
  }
  auto rayleigh = [&](double a) {
    return s.std > 0.0 ? std::exp(-a * a / (2.0 * s.std * s.std)) : 0.0;
  };

  if (json) {
    std::ostringstream o;
    o << "{\"column\": " << jsonString(column) << ", \"records\": " << s.records
      << ", \"samples\": " << s.samples << ", \"duration_s\": " << jsonNumber(s.duration)
      << ", \"mean\": " << jsonNumber(s.mean) << ", \"rms\": " << jsonNumber(s.rms)
      << ", \"std\": " << jsonNumber(s.std) << ", \"min\": " << jsonNumber(s.min)
      << ", \"max\": " << jsonNumber(s.max) << ", \"max_abs\": " << jsonNumber(s.maxAbs)
      << ", \"up_crossings\": " << s.upCrossings << ", \"tz_s\": " << jsonNumber(s.tz)
      << ", \"peaks\": " << s.peaks.size() << ", \"significant\": " << jsonNumber(s.significant)
      << ", \"one_tenth\": " << jsonNumber(s.oneTenth)
      << ", \"max_peak\": " << jsonNumber(s.maxPeak) << ", \"exceedance\": [";
    for (std::size_t i = 0; i < ex.size(); ++i) {
      o << (i ? ", " : "") << "{\"threshold\": " << jsonNumber(ex[i].threshold)
        << ", \"above\": " << ex[i].above << ", \"probability\": " << jsonNumber(ex[i].probability)
        << ", \"low\": " << jsonNumber(ex[i].interval.low)
        << ", \"high\": " << jsonNumber(ex[i].interval.high)
        << ", \"rayleigh\": " << jsonNumber(rayleigh(ex[i].threshold)) << "}";
    }
    o << "], \"confidence\": " << jsonNumber(confidence) << ", \"hours\": " << jsonNumber(hours);
    if (weibull) {
      o << ", \"weibull\": {\"shape\": " << jsonNumber(weibull->shape)
        << ", \"shape_std\": " << jsonNumber(weibull->shapeStd)
        << ", \"scale\": " << jsonNumber(weibull->scale)
        << ", \"scale_std\": " << jsonNumber(weibull->scaleStd)
        << ", \"most_probable_max\": " << jsonNumber(weibullMax->value)
        << ", \"most_probable_max_std\": " << jsonNumber(weibullMax->std) << "}";
    }
    if (gumbel) {
      o << ", \"gumbel\": {\"block_s\": " << jsonNumber(gumbel->block)
        << ", \"blocks\": " << gumbel->n << ", \"location\": " << jsonNumber(gumbel->location)
        << ", \"location_std\": " << jsonNumber(gumbel->locationStd)
        << ", \"scale\": " << jsonNumber(gumbel->scale)
        << ", \"scale_std\": " << jsonNumber(gumbel->scaleStd)
        << ", \"most_probable_max\": " << jsonNumber(gumbelMax->value)
        << ", \"most_probable_max_std\": " << jsonNumber(gumbelMax->std) << "}";
    }
    if (sickness) {
      o << ", \"sickness\": {\"msdv\": " << jsonNumber(msdv)
        << ", \"exposure_h\": " << jsonNumber(exposure)
        << ", \"msdv_exposure\": " << jsonNumber(msdvExposure)
        << ", \"iso_vomiting_pct\": " << jsonNumber(msdvExposure / 3.0)
        << ", \"mean_abs\": " << jsonNumber(meanAbs) << ", \"msi_2h_pct\": " << jsonNumber(msiOm)
        << "}";
    }
    if (tipping) {
      o << ", \"tipping\": {\"coefficient\": " << jsonNumber(*tipping) << ", \"tips\": " << tips
        << ", \"per_minute\": " << jsonNumber(tipsPerMinute)
        << ", \"rice_per_minute\": " << jsonNumber(riceTipsPerMinute) << "}";
    }
    o << "}\n";
    std::cout << o.str();
    return 0;
  }
  std::cout << std::setprecision(5);
  std::cout << column << ": " << s.records << " record(s), " << s.samples << " samples, "
            << s.duration << " s\n"
            << "  mean " << s.mean << ", rms " << s.rms << ", std " << s.std << ", min " << s.min
            << ", max " << s.max << "\n"
            << "  Tz " << s.tz << " s (" << s.upCrossings << " up-crossings), " << s.peaks.size()
            << " peaks: significant " << s.significant << ", 1/10 " << s.oneTenth << ", largest "
            << s.maxPeak << " (above the mean)\n";
  for (const auto& e : ex) {
    std::cout << "  P(peak > " << e.threshold << ") = " << e.probability << " (" << e.above
              << " of " << e.peaks << "; " << confidence * 100.0 << " %: " << e.interval.low
              << " .. " << e.interval.high << "), Rayleigh " << rayleigh(e.threshold) << "\n";
  }
  if (weibull) {
    std::cout << "  Weibull peaks: shape " << weibull->shape << " +- " << weibull->shapeStd
              << ", scale " << weibull->scale << " +- " << weibull->scaleStd
              << "; most probable max in " << hours << " h: " << weibullMax->value << " +- "
              << weibullMax->std << "\n";
  } else {
    std::cout << "  Weibull peaks: " << weibullWhy << "\n";
  }
  if (gumbel) {
    std::cout << "  Gumbel maxima of " << gumbel->n << " blocks of " << gumbel->block
              << " s: location " << gumbel->location << " +- " << gumbel->locationStd << ", scale "
              << gumbel->scale << " +- " << gumbel->scaleStd << "; most probable max in " << hours
              << " h: " << gumbelMax->value << " +- " << gumbelMax->std << "\n";
  } else {
    std::cout << "  Gumbel maxima: " << gumbelWhy << "\n";
  }
  if (sickness) {
    std::cout << "  motion sickness dose (ISO 2631-1, Wf): " << msdv << " m/s^1.5 over "
              << s.duration << " s, " << msdvExposure << " over " << exposure << " h: vomiting "
              << msdvExposure / 3.0 << " % (Annex D); O'Hanlon-McCauley MSI in 2 h " << msiOm
              << " % (mean |a| " << meanAbs << ")\n";
  }
  if (tipping) {
    std::cout << "  tipping interruptions (l/h " << *tipping << "): " << tips << ", "
              << tipsPerMinute << " a minute; Rice " << riceTipsPerMinute << " a minute\n";
  }
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"stats", "short-term statistics and extremes of runs' time series", kHelp,
                       runStats});

}  // namespace seaway::cli
