#pragma once
// Statistics of a recorded run over a window (from a start time, skipping the transient):
// what a stabiliser study compares between runs. Roll: largest |roll|, RMS about zero and the
// significant amplitude 2 sigma (sigma about the mean; for a narrow-band Gaussian response the
// mean of the highest third of the amplitudes, Longuet-Higgins 1952, as the significant wave
// height is 4 sigma of the elevation). Actuator use, where the run records it: the largest
// fin and rudder angle and rate (the rate by central differences of the recorded angle), the
// largest tank fluid angle, and the mean absolute power of a moving mass's actuator
// (|force x velocity|).

#include <optional>
#include <string>
#include <vector>

namespace seaway::analysis {

struct RunStatistics {
  double from = 0.0;                                           // s, start of the window
  long samples = 0;                                            // rows in the window
  double maxRoll = 0.0, rmsRoll = 0.0, significantRoll = 0.0;  // deg
  std::optional<double> maxFin, maxFinRate;                    // deg, deg/s
  std::optional<double> maxRudder, maxRudderRate;              // deg, deg/s
  std::optional<double> maxTankAngle;                          // deg
  std::optional<double> meanMassPower;                         // W
};

// Rows as the run records them (columns named by build::Run::columns(): time_s, roll_deg,
// fin_deg, rudder_deg, tank_tau_deg, mass_force_n, mass_velocity_m_s). Throws InputError when
// there is no time_s or roll_deg column, or `from` is not finite.
RunStatistics runStatistics(const std::vector<std::string>& columns,
                            const std::vector<std::vector<double>>& rows, double from);

// The reduction of a statistic against a baseline's, in percent: 100 (1 - value / baseline);
// empty when the baseline is not positive.
std::optional<double> reductionPercent(double value, double baseline);

}  // namespace seaway::analysis
