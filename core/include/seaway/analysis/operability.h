#pragma once
// Operability in the frequency domain: for each speed and heading, the limiting significant
// wave height of each criterion at each zero-up-crossing period of a wave scatter diagram (the
// motions are linear in the wave height, so limit / RMS at Hs = 1 m), and the share of the
// diagram's probability in which the ship is operable by each criterion and by all together.
// The spectrum's shape (JONSWAP with its gamma, Bretschneider, Pierson-Moskowitz) is the case's;
// its peak period follows from each Tz through the shape's own moments. Screening for the
// conditions that matter; the time domain then for those (parametric roll, saturating fins).
// Exact where the motions are linear: a viscous roll damping that depends on the amplitude is
// linearised at the response in a 1 m sea, and the limiting heights scale that.

#include <functional>
#include <string>
#include <vector>

#include "seaway/analysis/response_statistics.h"

#include "seaway/analysis/spectral_response.h"
#include "seaway/case/case.h"

namespace seaway::analysis {

// A scatter diagram: probabilities (or counts) of Hs classes (rows) and Tz classes (columns),
// normalised to sum 1. CSV: '#' lines first (the source), a header "hs_m\tz_s,T1,T2,..." with
// the Tz class centres (s), then one row per Hs class centre (m): "H, p1, p2, ...".
struct ScatterDiagram {
  std::string path;
  std::vector<std::string> notes;  // the '#' lines before the header (its source), trimmed
  std::vector<double> hs, tz;
  std::vector<std::vector<double>> p;  // p[hs][tz]
  // The top of the highest Hs class (its centre and half the last class step; 1.25 times the
  // centre for one class): above it a ship is operable in every sea state of the diagram, the
  // colour scale's top of a limiting-Hs picture.
  double top() const {
    return hs.size() > 1 ? hs.back() + 0.5 * (hs.back() - hs[hs.size() - 2]) : 1.25 * hs.back();
  }
};
// Throws InputError naming the file and line: a header or row malformed, class centres not
// positive and increasing, a probability negative or not finite, all zero.
ScatterDiagram readScatterDiagram(const std::string& path);

// A limit on a response of spectralResponse. By the name it has in the assessment file:
// - a channel (roll_deg, pitch_deg, vertical_acceleration_m_s2, NAME_vertical_acceleration_m_s2,
//   NAME_lateral_acceleration_m_s2 of a point, ...): its RMS, in the channel's unit;
// - NAME_msi_pct (msi_pct at the reference point): the motion sickness incidence of
//   O'Hanlon and McCauley in two hours, percent, of the point's vertical acceleration;
// - NAME_msdv (msdv): ISO 2631-1's motion sickness dose value, m/s^1.5, over `hours`;
// - NAME_mii_per_min (mii_per_min): motion induced interruptions per minute, both sides, of the
//   point's lateral specific force, for the tipping coefficient `tipping` (l / h).
// (crew_criteria.h states each model and its source.)
enum class CriterionKind { kRms, kMsi, kMsdv, kMii };
struct Criterion {
  std::string name;     // the criterion's name in the file and in the outputs
  std::string channel;  // the spectral channel it reads
  CriterionKind kind = CriterionKind::kRms;
  double limit = 0.0;    // RMS in the channel's unit; percent; m/s^1.5; per minute
  double hours = 2.0;    // MSDV's exposure
  double tipping = 0.0;  // MII's tipping coefficient
};
// The criterion of a name and limit: the kind and channel from the name's suffix. Throws
// InputError for a limit out of range (an MSI is a percentage below 100).
Criterion makeCriterion(const std::string& name, double limit, double hours = 2.0,
                        double tipping = 0.0);

// The largest significant wave height (m) at which the criterion holds, from the channel's
// response in a sea of Hs = 1 m (the motions are linear in Hs): limit / RMS for an RMS; the
// mean absolute acceleration of the limiting incidence over sqrt(2 / pi) sigma for an MSI
// (its frequency is the acceleration's mean zero-up-crossing frequency, independent of Hs);
// limit / (sigma_w sqrt(hours)) for an MSDV; the Hs at which Rice's rate equals the limit for
// MII. Infinite where the criterion never limits.
double limitingHs(const Criterion& c, const SpectralChannel& unitSea);
// The criterion's value in a sea of height hs, from the same unit-sea response.
double criterionValue(const Criterion& c, const SpectralChannel& unitSea, double hs);

struct OperabilityCase {
  double speed = 0.0, heading = 0.0;            // m/s, rad (wave direction relative to the ship)
  std::vector<std::vector<double>> limitingHs;  // [tz][criterion], m (inf: never limiting)
  std::vector<double> operable;                 // per criterion, fraction of the probability
  double overall = 0.0;                         // all criteria together
};

// The peak period of the spectrum shape whose mean zero-up-crossing period is tz (s).
double peakPeriodForTz(waves::SpectrumType shape, double gamma, double tz);

// Throws InputError for a criterion naming a channel the response does not have, or a limit
// that is not positive.
std::vector<OperabilityCase> operability(const Case& base, const ScatterDiagram& scatter,
                                         const std::vector<double>& speeds,
                                         const std::vector<double>& headings,
                                         const std::vector<ShipPoint>& points,
                                         const std::vector<Criterion>& criteria,
                                         int frequencies = 1000);

// An assessment file (seaway assess):
//   case: s175.yaml                  # the ship (relative to this file); its spectrum shape
//   # or, to compare stabilisers, ship variants by name (each a case file):
//   # cases: {bare: s175.yaml, tank: s175_tank.yaml}
//   scatter: north_atlantic.csv      # the scatter diagram (relative to this file)
//   speeds: [0 kn, 10 kn]
//   headings: {from: 0 deg, to: 180 deg, count: 7}   # or a list; relative to the ship
//   points: {bridge: [-60 m, 0 m, 20 m]}             # optional
//   criteria:                        # RMS limits in the channel's own unit, or crew criteria
//     roll_deg: 4
//     bridge_vertical_acceleration_m_s2: 1.0
//     bridge_msi_pct: 10             # percent in two hours
//     bridge_msdv: {limit: 30, hours: 4}              # m/s^1.5 over the exposure (default 2 h)
//     bridge_mii_per_min: {limit: 1, tipping: 0.25}   # the tipping coefficient l / h
//   frequencies: 1000                                # optional
// A sea state the time domain checks (seaway assess --time).
struct Condition {
  double speed = 0.0, heading = 0.0;  // m/s, rad
  double hs = 0.0, tz = 0.0;          // m, s
};

struct Variant {
  std::string name;  // the key under cases:, or the case's name
  Case ship;
};
struct Assessment {
  std::string path;
  std::vector<Variant> variants;  // one with case:, in the file's order with cases:
  ScatterDiagram scatter;
  std::vector<double> speeds, headings;
  std::vector<ShipPoint> points;
  std::vector<Criterion> criteria;
  int frequencies = 1000;
  // The time domain (seaway assess --time), for the conditions that matter:
  //   conditions: [{speed: 10 kn, heading: 90 deg, hs: 4 m, tz: 9 s}, ...]
  //   seeds: 4            # realisations of each condition
  //   duration: 1800 s    # recorded per seed after the transient
  //   transient: 100 s    # run first and left out (the case's wave_ramp within it)
  std::vector<Condition> conditions;
  int seeds = 4;
  double duration = 1800.0, transient = 100.0;
};
// Throws InputError naming the file, line and key.
Assessment loadAssessment(const std::string& path);

// A criterion's value over records of its channel (the seeds of one condition, after the
// transient): the RMS about zero; O'Hanlon and McCauley's incidence from the mean absolute
// value about the mean and the mean zero-up-crossing frequency; the dose over `hours` at the
// records' rate (their dose scaled by sqrt(hours / duration)); the tips counted, per minute.
double criterionValueOfRecords(const Criterion& c, const std::vector<Record>& records);

struct ConditionResult {
  std::string variant;
  Condition condition;
  std::vector<double> timeDomain;       // per criterion, over the seeds pooled (NaN if stopped)
  std::vector<double> frequencyDomain;  // per criterion at the same sea state; NaN where the
                                        // frequency domain cannot take the variant (fins)
  std::string frequencyDomainWhy;       // why not, then
  bool operable = false;                // every run completed and every criterion within limit
  std::string stop = "completed";       // or the first run's reason for stopping early
  int runsDone = 0;                     // run in this call (the others read back)
};

// The assessment's conditions for each variant in the time domain: `seeds` runs of transient +
// duration each (waves.seed 1..seeds, the sea's Tp from Tz by the spectrum's moments, the
// assessment's points recorded every 0.1 s or the nearest multiple of dt), the criteria over the
// pooled records after the transient, beside the frequency domain's at the same sea state. Each
// run's records of the criteria's channels are kept in `folder` (runs/VARIANT_cK_sS.csv, written
// atomically with a fingerprint of the case file and the run's settings) and read back by a later
// call instead of running again: a killed assessment resumes. Runs go on `jobs` threads;
// progress(done, total, seconds) after each. Throws InputError for no conditions or a criterion
// on a channel the runs do not record (vertical_acceleration_m_s2 at the origin: name a point).
std::vector<ConditionResult> timeDomainConditions(
    const Assessment& a, const std::string& folder, int jobs,
    const std::function<void(int, int, double)>& progress = {});

}  // namespace seaway::analysis
