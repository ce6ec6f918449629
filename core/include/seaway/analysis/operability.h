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

#include <string>
#include <vector>

#include "seaway/analysis/spectral_response.h"
#include "seaway/case/case.h"

namespace seaway::analysis {

// A scatter diagram: probabilities (or counts) of Hs classes (rows) and Tz classes (columns),
// normalised to sum 1. CSV: '#' lines first (the source), a header "hs_m\tz_s,T1,T2,..." with
// the Tz class centres (s), then one row per Hs class centre (m): "H, p1, p2, ...".
struct ScatterDiagram {
  std::string path;
  std::vector<double> hs, tz;
  std::vector<std::vector<double>> p;  // p[hs][tz]
};
// Throws InputError naming the file and line: a header or row malformed, class centres not
// positive and increasing, a probability negative or not finite, all zero.
ScatterDiagram readScatterDiagram(const std::string& path);

// An RMS limit on a channel of spectralResponse (roll_deg, pitch_deg,
// vertical_acceleration_m_s2, NAME_vertical_acceleration_m_s2, NAME_lateral_acceleration_m_s2
// of a point, ...).
struct Criterion {
  std::string channel;
  double rmsLimit = 0.0;
};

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
//   scatter: north_atlantic.csv      # the scatter diagram (relative to this file)
//   speeds: [0 kn, 10 kn]
//   headings: {from: 0 deg, to: 180 deg, count: 7}   # or a list; relative to the ship
//   points: {bridge: [-60 m, 0 m, 20 m]}             # optional
//   criteria: {roll_deg: 4, bridge_vertical_acceleration_m_s2: 1.0}  # RMS limits, in the
//                                                     # channel's own unit
//   frequencies: 1000                                # optional
struct Assessment {
  std::string path;
  Case ship;
  ScatterDiagram scatter;
  std::vector<double> speeds, headings;
  std::vector<ShipPoint> points;
  std::vector<Criterion> criteria;
  int frequencies = 1000;
};
// Throws InputError naming the file, line and key.
Assessment loadAssessment(const std::string& path);

}  // namespace seaway::analysis
