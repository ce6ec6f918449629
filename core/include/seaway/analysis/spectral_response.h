#pragma once
// Frequency-domain statistics of a case's motions in its irregular sea: the motion RAOs (the
// case's coefficient database, interpolated to a fine frequency grid, solved as `seaway rao`
// solves them) times the wave spectrum give each response's spectrum; its moments give the
// RMS and the mean zero-up-crossing period, Tz = 2 pi sqrt(m0 / m2), m_n over the encounter
// frequency. Long-crested seas only (the case's spreading must be none). A viscous roll damping
// that depends on the amplitude is linearised at the amplitude of the sinusoid with the
// response's RMS (sqrt 2 sigma of roll), iterated to a fixed point; a linear one is exact. The
// passive devices' rate-dependent losses are linearised statistically (Gaussian) at their rates'
// standard deviations, iterated with it.
// Screening: seconds for what the time domain takes minutes over; the nonlinear effects
// (parametric roll, saturating fins, large-amplitude restoring) are not in it.

#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/frames.h"

namespace seaway::analysis {

// A point of the ship (bridge, crew space, helideck, a container stack), in the body frame
// (m from the reference point: x forward, y to port, z up).
struct ShipPoint {
  std::string name;
  Vec3 r = Vec3::Zero();
};

struct SpectralChannel {
  std::string name;   // surge_m, sway_m, heave_m, roll_deg, pitch_deg, yaw_deg,
                      // vertical_acceleration_m_s2 (at the origin: omega_e^2 heave), and per
                      // point NAME_vertical_m, NAME_vertical_acceleration_m_s2 and
                      // NAME_lateral_acceleration_m_s2 (along body y with gravity's component
                      // g phi: the force per unit mass a lashing or a standing person takes),
                      // then each passive device's coordinate under its time-series column
                      // name (tank_tau_deg: a tank's fluid angle)
  double m0 = 0.0;    // variance (unit^2)
  double m2 = 0.0;    // (unit rad/s)^2
  double rms = 0.0;   // sqrt m0 (the responses have zero mean)
  double tz = 0.0;    // s; 0 where the response is zero
  double m0Wf = 0.0;  // variance weighted by ISO 2631-1's Wf at the encounter frequency
                      // (meaningful for accelerations: the motion sickness dose's)
};

struct SpectralResponse {
  std::vector<SpectralChannel> channels;
  double waveM0 = 0.0;                     // m^2, the spectrum's variance over the band integrated
  double waveM0Total = 0.0;                // m^2, the whole spectrum's
  double omegaLow = 0.0, omegaHigh = 0.0;  // rad/s, the band integrated
  int frequencies = 0;
  double rollAmplitude = 0.0;  // rad, of the roll damping's linearisation
  int iterations = 0;
  std::string source;  // of the coefficients
};

// Throws InputError when the case has no irregular long-crested sea or no frequency-domain
// coefficients. `frequencies`: points of the trapezoidal grid over the spectrum's band (the
// range holding all but 1e-4 of the wave variance at each tail, clipped to the database's).
SpectralResponse spectralResponse(const Case& c, int frequencies = 4000,
                                  const std::vector<ShipPoint>& points = {});
// The same with the model already built (buildModel of a case that differs from c in the
// waves' height, period and heading at most: what an operability assessment varies), so that a
// run over many sea states builds it once.
SpectralResponse spectralResponse(const Case& c, const build::BuiltModel& built, int frequencies,
                                  const std::vector<ShipPoint>& points = {});

}  // namespace seaway::analysis
