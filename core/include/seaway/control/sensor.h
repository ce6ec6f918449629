#pragma once
// A sensor between the ship and its controllers: it samples a published signal u (a motion, a
// device's coordinate) at t0 + k h and publishes its reading y = x + b + n as a new channel,
// held until the next sample, where
//   x_k = x_{k-1} + (1 - exp(-h / T)) (u_k - x_{k-1})
// is the first-order lag of time constant T discretised exactly for an input held over the
// sample (x = u with T = 0; x_0 = u_0, a sensor settled at the start), b a bias and n zero-mean
// Gaussian white noise of standard deviation sigma, drawn afresh every noise period (a
// multiple of h) from its own seeded generator (mt19937_64 and the Box-Muller transform, the
// same numbers on every platform). The reading changes at samples only, so a law that reads it
// sees a sampled, delayed, noisy measurement, as from a real gyro or inclinometer.

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "seaway/control/control_spec.h"
#include "seaway/system/force_model.h"

namespace seaway::control {

class Sensor : public system::ForceModel {
 public:
  // dt: the run's time step (the sample and noise periods are whole multiples of it); g: the
  // gravity of the run (for a specific force). Throws InputError (casePath, the entry's line
  // and key) for periods that are not.
  Sensor(const SensorSpec& spec, double dt, double g, const std::string& casePath);
  std::string name() const override { return "sensor " + m_spec.name; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext&, system::StageOutput&) const override {}
  // Declares the reading with the unit of the signal it measures (which must be declared
  // before, by a model built earlier), and reads the noise and the bias in that unit's
  // quantity (InputError naming the key and line otherwise).
  void declareSignals(system::SignalBus& bus) override;
  void bindSignals(const system::SignalBus& bus) override;
  std::unique_ptr<system::ModelData> makeData() const override;
  void publish(const system::StageContext& ctx) const override;
  void afterStep(const system::StageContext& ctx, double dt) const override;
  // The reading in degrees for an angle or a rate of one, else in its SI unit.
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;

 private:
  // The run state: the lag's state, the held noise and reading, the steps taken, whether the
  // first sample was taken, the generator and how many uniform numbers it has given (a
  // checkpoint keeps the count and seeds the generator again).
  struct Reading : system::ModelDataOf<Reading> {
    std::uint64_t seed = 0;
    bool started = false;
    double lagged = 0.0, held = 0.0, noise = 0.0;
    long long steps = 0;
    std::uint64_t drawn = 0;
    std::mt19937_64 rng;
    void save(std::vector<double>& out) const override;
    void load(system::RunStateReader& in) override;
  };
  double drawNoise(Reading& r) const;
  static double uniform01(Reading& r);
  // What it measures now: the signal, or the acceleration at its point.
  double measured(const system::SignalBus& bus) const;
  // A value of the case in the quantity of m_unit (0 when not written).
  double readValue(const std::string& text, int line, const char* key, bool nonNegative) const;
  SensorSpec m_spec;
  std::string m_casePath;
  double m_dt = 0.0;
  long long m_sampleSteps = 1, m_noiseSteps = 1;  // periods in time steps
  int m_source = -1, m_reading = -1;
  // An accelerometer (a point, earth axes or the specific force): the body origin's
  // accelerations (linear and angular), the angular rates, the attitude, the axis measured.
  std::array<int, 6> m_accelerations{-1, -1, -1, -1, -1, -1};
  std::array<int, 3> m_rates{-1, -1, -1}, m_attitude{-1, -1, -1};
  int m_axis = -1;
  double m_g = 0.0;
  std::string m_unit;
  double m_deviation = 0.0, m_bias = 0.0;  // of the noise, and the bias (SI)
};

}  // namespace seaway::control
