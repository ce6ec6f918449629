#pragma once
// What the motions do to the people on board, at a point of the ship:
// - Motion sickness incidence (MSI), the percentage of unadapted people who vomit within two
//   hours of vertical motion, by O'Hanlon and McCauley's model (1974) in the form Lloyd gives
//   (Seakeeping: Ship Behaviour in Rough Weather, 1989): MSI = 100 Phi((log10(a / g) - mu) /
//   0.4), mu = -0.819 + 2.32 (log10 omega)^2, with a the mean absolute vertical acceleration
//   and omega (rad/s) its frequency; for a Gaussian response a = sqrt(2 / pi) sigma and omega
//   the mean zero-up-crossing frequency of the acceleration, sqrt(m2 / m0).
// - The motion sickness dose value of ISO 2631-1:1997 (section 9.2), MSDV = (integral of
//   a_w^2 dt)^(1/2) in m/s^1.5, a_w the vertical acceleration weighted by Wf; the standard's
//   Annex D estimates the percentage who vomit as Km MSDV with Km = 1/3 for a mixed
//   population. Wf is built from the filters and parameters the weighting is defined by
//   (band limits f1 0.08 Hz and f2 0.63 Hz, Butterworth Q 1/sqrt 2; the transition f4 0.25 Hz,
//   Q4 0.86; the upward step f5 0.0625 Hz, Q5 0.80, f6 0.10 Hz, Q6 0.80; gain 1: the ISO 8041
//   table as a vibration meter's manual reproduces it, Larson Davis HVM200 manual).
// - Motion induced interruptions (MII), Graham's tipping model (1990): a standing person tips
//   sideways when the lateral specific force at the deck exceeds the tipping coefficient
//   kappa = l / h (half stance over the height of the centre of gravity) times the vertical
//   one, g in linear motion. The rate, both sides together, from Rice's formula for a Gaussian
//   response: 2 nu0 exp(-(kappa g)^2 / (2 m0)), nu0 = sqrt(m2 / m0) / (2 pi). Graham's
//   estimator also has a term (h / 3) roll acceleration for the person's own rotation; it is
//   left out here (the lateral specific force alone, which the points' channels give).

#include <vector>

#include "seaway/analysis/response_statistics.h"

namespace seaway::analysis {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2

// |Wf| at a frequency (Hz): 1.006 at 0.16 Hz, 0.695 at 0.1 Hz, 0.116 at 0.63 Hz.
double motionSicknessWeighting(double frequencyHz);

// Wf as a digital filter of a sampled acceleration: the four second-order sections by the
// bilinear transform, each prewarped at its own frequency. Its gain is within 0.5 % of |Wf|
// over 0.05-0.4 Hz and 2.3 % at 0.63 Hz for a sampling interval of 0.1 s (0.1 % and 0.6 %
// for 0.05 s); the test MotionSicknessDose.* measures it.
class MotionSicknessFilter {
 public:
  // Throws InputError when dt is not positive or not below 0.5 s (the weighting's band must
  // lie well below the Nyquist frequency).
  explicit MotionSicknessFilter(double dt);
  double step(double acceleration);  // the weighted acceleration at this sample

 private:
  struct Section {
    double b0, b1, b2, a1, a2;  // normalised by a0
    double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
  };
  std::vector<Section> sections_;
};

// MSDV of a record of vertical acceleration (m/s^2) from its start: sqrt(sum a_w^2 dt),
// m/s^1.5. The records of several seeds add their doses (their integrals of a_w^2); the
// filter starts at rest in each.
double motionSicknessDoseValue(const std::vector<Record>& records);

// O'Hanlon-McCauley MSI (percent, two hours) from the mean absolute vertical acceleration
// (m/s^2) and its frequency (rad/s); and the mean absolute acceleration that gives `percent`.
double motionSicknessIncidence(double meanAbsAcceleration, double omega,
                               double g = kStandardGravity);
double accelerationForIncidence(double percent, double omega, double g = kStandardGravity);
// The same for a Gaussian acceleration of variance m0 and second moment m2 (rad^2/s^2): mean
// absolute value sqrt(2 m0 / pi), frequency sqrt(m2 / m0); 0 for no motion.
double gaussianIncidence(double m0, double m2, double g = kStandardGravity);

// MII per second, both sides, of a Gaussian lateral specific force with variance m0 and
// second moment m2 (rad^2/s^2) for a tipping coefficient kappa.
double tippingRate(double m0, double m2, double kappa, double g = kStandardGravity);

// The tips counted in records of the lateral specific force (m/s^2): up-crossings of
// +kappa g and down-crossings of -kappa g.
long countTips(const std::vector<Record>& records, double kappa, double g = kStandardGravity);

}  // namespace seaway::analysis
