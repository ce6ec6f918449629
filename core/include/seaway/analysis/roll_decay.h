#pragma once
// Free roll decay analysis: peaks, damped period, logarithmic decrements, the extinction
// (amplitude decrement) curve, and a least-squares fit of the whole record to the decay
// equation
//
//   phi'' + b1 phi' + b2 phi'|phi'| + b3 phi'^3 + w0^2 phi = 0            (1)
//
// (moments per unit roll inertia, rigid body plus added; phi in rad, b1 in 1/s, b2 in 1/rad,
// b3 in s/rad^2). Background: Himeno (1981), "Prediction of ship roll damping - state of the
// art", report 239, Univ. of Michigan, section 2 (extinction curve, equivalent linearisation);
// ITTC Recommended Procedure 7.5-02-07-04.5 (2011), section 3 (decay coefficients).
//
// Relations used:
//   log decrement between same-sign peaks  Lambda = ln(phi_n / phi_{n+2})
//                                                 = 2 pi zeta / sqrt(1 - zeta^2)     (2)
//   extinction per half cycle (Froude)     dphi = a phi_m + b phi_m^2,
//                                          a = (pi / 2) b1 / w0, b = (4 / 3) b2      (3)
//   equivalent linear damping at phi_a     B_eq = b1 + (8 / (3 pi)) w0 phi_a b2
//                                                 + (3 / 4) w0^2 phi_a^2 b3          (4)
// with zeta = b1 / (2 w0) and phi_m the mean of the two peak magnitudes of the half cycle.
// The record is assumed to oscillate about phi = 0 (no offset is fitted) and to start at or
// after the release.

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace seaway::analysis {

// A roll record: strictly increasing time (s) and roll angle (rad), uniform sampling or not.
struct RollRecord {
  std::vector<double> time;
  std::vector<double> roll;
  std::string source;  // file name used in messages (may be empty)
};

// Reads a record from CSV. Lines starting with '#' and blank lines are skipped. A header line
// (the first other line, when none of its fields is a number) may name the columns: time_s and
// roll_deg (or roll_rad) are used when present; otherwise the first two numeric columns are taken
// as time in s and roll in deg. Throws InputError naming the file and line for a malformed row (too
// few fields, a value that is not a finite number), time that does not increase, or fewer than
// kMinRollSamples samples.
RollRecord readRollRecord(const std::string& path);
// The same from a stream; source names it in messages.
RollRecord parseRollRecord(std::istream& in, const std::string& source);

// Fewest samples a record may have.
inline constexpr int kMinRollSamples = 16;

// One extremum of the record, refined by a least-squares parabola through the samples near it.
struct RollPeak {
  double time = 0.0;  // s
  double roll = 0.0;  // rad, signed
};

// One point of the extinction curve: a half cycle from one peak to the next.
struct ExtinctionPoint {
  double amplitude = 0.0;  // mean of the two peak magnitudes phi_m, rad
  double decrement = 0.0;  // |phi_n| - |phi_{n+1}|, rad
};

// Least-squares fit of the extinction curve to dphi = a phi_m + b phi_m^2, eq. (3).
struct ExtinctionFit {
  double a = 0.0;   // nondimensional
  double b = 0.0;   // 1/rad
  double b1 = 0.0;  // 2 w0 a / pi, 1/s (w0 from the log decrement)
  double b2 = 0.0;  // 3 b / 4, 1/rad
};

// What the peaks of a record say, before any model is fitted.
struct RollDecayAnalysis {
  std::vector<RollPeak> peaks;        // alternating signs, in time order
  double dampedPeriod = 0.0;          // s, twice the least-squares spacing of the peaks
  double omegaDamped = 0.0;           // 2 pi / dampedPeriod
  std::vector<double> logDecrements;  // ln(|phi_n| / |phi_{n+2}|), one per pair of peaks
  double meanLogDecrement = 0.0;
  double zeta = 0.0;    // from the mean log decrement, eq. (2)
  double omega0 = 0.0;  // omegaDamped / sqrt(1 - zeta^2)
  std::vector<ExtinctionPoint> extinction;
  ExtinctionFit extinctionFit;
  double noise = 0.0;  // estimated standard deviation of the measurement noise, rad
};

// Finds the peaks and derives period, decrements and the extinction curve. Peaks smaller than
// 1 % of the largest, or too close to the noise level, end the analysis. Throws InputError
// (naming record.source) for an invalid record or fewer than three peaks (no oscillation).
RollDecayAnalysis analyseRollDecay(const RollRecord& record);

// Which damping terms of eq. (1) are fitted.
enum class DampingModel { kLinear, kQuadratic, kCubic };

// "linear", "quadratic" or "cubic"; anything else throws InputError with key "--model".
DampingModel parseDampingModel(std::string_view name);
const char* dampingModelName(DampingModel model);

// Coefficients of eq. (1).
struct RollDecayParameters {
  double omega0 = 0.0;  // rad/s
  double b1 = 0.0;      // 1/s
  double b2 = 0.0;      // 1/rad
  double b3 = 0.0;      // s/rad^2
};

// Equivalent linear damping B_eq of eq. (4) at amplitude phi_a (rad), 1/s.
double equivalentLinearDamping(const RollDecayParameters& p, double amplitude);

// Integrates eq. (1) with RK4 from (roll0, rollRate0) at time.front() and returns the roll
// angle at every time (steps no longer than a 200th of the natural period, and landing on
// each sample time). Values past a divergence are NaN, and all of them (but the first) when
// that would take more than 200 steps per sample interval on the average (and 10^4 in all): a
// period shorter than the sampling interval, parameters the record cannot resolve.
std::vector<double> simulateRollDecay(const RollDecayParameters& p, double roll0, double rollRate0,
                                      const std::vector<double>& time);

struct RollDecayFitOptions {
  DampingModel model = DampingModel::kLinear;
  // Amplitude (rad) at which the equivalent linear damping ratio is reported; 0: the largest
  // peak of the record.
  double referenceAmplitude = 0.0;
  int maxIterations = 100;
};

// Result of the least-squares fit of eq. (1) to the whole record.
struct RollDecayFit {
  DampingModel model = DampingModel::kLinear;
  RollDecayParameters parameters;
  double zeta = 0.0;                // b1 / (2 w0)
  double roll0 = 0.0;               // fitted initial roll angle, rad
  double rollRate0 = 0.0;           // fitted initial roll rate, rad/s
  double rmsResidual = 0.0;         // rad, simulated minus recorded
  double referenceAmplitude = 0.0;  // rad
  double equivalentDamping = 0.0;   // B_eq at referenceAmplitude, 1/s
  double equivalentZeta = 0.0;      // B_eq / (2 w0)
  int iterations = 0;
  bool converged = false;
  RollDecayAnalysis analysis;  // the peak analysis that started the fit
};

// Fits eq. (1) by Levenberg-Marquardt (numerical Jacobian, the ODE integrated by RK4 for every
// evaluation), started from the log-decrement estimate (and, for the quadratic and cubic
// models, from the extinction fit). The unknowns are w0, the chosen damping terms and the
// initial condition (started from the record's first sample and slope). Throws InputError
// as analyseRollDecay does, and for a negative referenceAmplitude.
RollDecayFit fitRollDecay(const RollRecord& record, const RollDecayFitOptions& options = {});

}  // namespace seaway::analysis
