#pragma once
// One-degree-of-freedom roll with a restoring arm that varies in time: the equation of the
// IMO second-generation intact stability criteria's level 2 parametric roll check (MSC.1/
// Circ.1627, 2.3.3.2) in its prescribed form, and the damped Mathieu equation as a special case.
//
//   phi'' + 2 zeta w0 phi' + b2 phi' |phi'| + w0^2 GZ(phi, t) / GM0 = 0,   w0 = 2 pi / T0,
//   GZ(phi, t) = (GM(t) / GM0) GZ0(phi),   GM(t) = GM0 + GMa cos(we t + eps),
//
// with GZ0 = GM0 phi (linear: the Mathieu equation), GM0 sin phi, or a tabulated GZ curve of the
// ship in still water. T0 is the natural roll period at GM0 (it carries the roll inertia with
// added inertia, and the displacement). Integrated by RK4.

#include <string>
#include <utility>
#include <vector>

namespace seaway::analysis {

enum class Roll1DofRestoring { kLinear, kSine, kTable };

struct Roll1DofSpec {
  double naturalPeriod = 0.0;     // T0 (s), > 0
  double gm0 = 0.0;               // GM in still water (m), > 0
  double gmAmplitude = 0.0;       // GMa (m), >= 0
  double modulationPeriod = 0.0;  // 2 pi / we (s); 0 with GMa = 0: no modulation
  double modulationPhase = 0.0;   // eps (rad)
  double zeta = 0.0;              // linear damping, fraction of critical at w0, >= 0
  double quadratic = 0.0;         // b2 (1/rad), >= 0
  Roll1DofRestoring restoring = Roll1DofRestoring::kLinear;
  // kTable: (heel rad, GZ m) at increasing heel >= 0, extended as an odd function; the roll
  // stops (capsize) beyond its last heel.
  std::vector<std::pair<double, double>> gzTable;
  double roll0 = 0.0;      // initial roll (rad)
  double rollRate0 = 0.0;  // initial roll rate (rad/s)
  double duration = 0.0;   // s, > 0
  double dt = 0.0;         // s, > 0; at most T0 / 20 and the modulation period / 20
  double capsizeAngle = 1.5707963267948966;  // stop when |roll| exceeds it (rad)
};

struct Roll1DofResult {
  std::vector<double> time, roll, rollRate, gm;
  double maxAbsRoll = 0.0;
  bool capsized = false;
  double capsizeTime = 0.0;
  // Least-squares slope of ln |peak roll| against time over the second half of the record
  // (1/s): > 0 the roll grows, < 0 it decays. NaN with fewer than three peaks there.
  double growthRate = 0.0;
  int peaksFitted = 0;
  double fitSpan = 0.0;  // time from the first to the last fitted peak (s)
};

// Throws InputError (key named) for a value out of range.
Roll1DofResult simulateRoll1Dof(const Roll1DofSpec& spec);

// A GZ curve from a CSV file: two columns, heel in degrees and GZ in metres (a header line and
// '#' comments allowed), heel increasing from 0. Throws InputError naming file and line.
std::vector<std::pair<double, double>> readGzTable(const std::string& path);

}  // namespace seaway::analysis
