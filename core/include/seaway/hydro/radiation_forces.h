#pragma once
// Frequency-dependent radiation and linear diffraction in the time domain.
//
// RadiationMemoryForce: Cummins' equation. A_inf joins the augmented mass matrix at every
// stage and the memory force -int_0^Tc K(tau) nu(t - tau) dtau acts on the perturbation
// velocities (about the body origin, in B). The velocity history is kept at the accepted
// steps (afterStep) in a ring buffer and the integral is the trapezoidal rule on the step
// grid, with the stretch from the last accepted step to the stage time as its first piece; the
// body is at rest before t = 0.
//
// At forward speed U the perturbation velocities carry the attitude (nu = d(eta)/dt + U E eta,
// E as in rao.h: w = dz/dt + U theta, v = dy/dt - U psi), which gives the Salvesen-Tuck-
// Faltinsen speed terms that couple heave into pitch and sway into yaw through the
// velocities; the rest of them is the force U E^T [A_inf nu + int_0^Tc L(tau) nu(t - tau)
// dtau] with L(tau) = -int_tau^Tc K: in the frequency domain U E^T Z(omega) nu / (i omega),
// Z = i omega A + B. With it the time domain reproduces the RAOs of applySpeedCorrections
// (tests/verification/slow/radiation_rao_test.cpp).
//
// LinearScatteringForce: the scattering (diffraction) part of the first-order excitation,
// X_S(omega, beta) a e^{i eps} per wave component at its encounter frequency, alongside the
// Froude-Krylov force of the chosen level (body-linear or body-nonlinear); at forward speed
// with its forward-speed pressure and speed term (hydro::scatteringAtSpeed), as the RAOs.

#include <complex>
#include <memory>
#include <vector>

#include "seaway/hydro/irf.h"
#include "seaway/hydro/wamit.h"
#include "seaway/system/force_model.h"

namespace seaway::waves {
class WaveField;
}

namespace seaway::hydro {

class RadiationMemoryForce : public system::ForceModel {
 public:
  // Its run state: the perturbation velocities in the radiation frame at the accepted steps, in
  // a ring buffer (the newest at head), how many are stored and the newest one's time.
  struct History : system::ModelDataOf<History> {
    std::vector<Vec6> ring;
    std::size_t head = 0;
    std::size_t count = 0;
    double tLast = 0.0;
    // The velocity j steps before the newest (zero before the run began).
    Vec6 at(std::size_t j) const;
    void save(std::vector<double>& out) const override;
    void load(system::RunStateReader& in) override;
  };

  // dt: the simulation's fixed step (the history is kept on it); speed: the steady forward
  // speed U of the reference frame (m/s).
  RadiationMemoryForce(const ImpulseResponse& irf, double dt, double speed = 0.0);
  std::string name() const override { return "radiation (impulse response memory)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  std::unique_ptr<system::ModelData> makeData() const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  void afterStep(const system::StageContext& ctx, double dt) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;

  // The memory force at time t for the current velocity nu (perturbation), from a history.
  Vec6 memoryForce(const History& h, double t, const Vec6& nu) const;
  const Mat6& addedMassInfinite() const { return m_Ainf; }
  // For the pressure per panel (hydro/panel_pressure.h): the step and the history steps N
  // inside the truncation (the history itself is the run's: History::at, tLast).
  double step() const { return m_dt; }
  std::size_t historySteps() const { return m_steps; }
  double speed() const { return m_speed; }

 private:
  Mat6 m_Ainf;
  double m_dt;
  double m_speed;
  std::vector<Mat6> m_kHalf;                         // K(j dt / 2), j = 0..2N+1
  std::vector<Eigen::Matrix<double, 2, 6>> m_lHalf;  // heave and sway rows of L(j dt / 2)
  std::size_t m_ringSize = 0;                        // samples the history keeps
  std::size_t m_steps = 0;                           // N: history steps inside the truncation
};

// A piece of the hull's scattering (a slab between stations): its coefficients and the x
// about which the incident wave's phase is taken out of them for the interpolation between the
// solved frequencies and headings: X e^{+i k x cos beta} is interpolated, then turned back with
// the wave's own k. A short piece's scattering then varies slowly with omega and beta; the
// phase of a wave over a long hull turns between two frequencies of a coarse grid (at 0.3
// rad/s, 2.9 rad over a 60 m barge for 25 m waves), which linear interpolation of X itself
// shrinks and shifts.
struct ScatteringPiece {
  const CoefficientDatabase* db = nullptr;
  double x = 0.0;  // m, in the panel method's axes
};

class LinearScatteringForce : public system::ForceModel {
 public:
  // Scattering per unit wave amplitude from the database's `scattering` table (for WAMIT
  // files, which hold totals, the model builder fills it as X - X_FK of the case's mesh).
  // Throws InputError when the table is missing.
  LinearScatteringForce(const CoefficientDatabase& db, const waves::WaveField& waves, double speed,
                        double course);
  // The sum of pieces, each interpolated about its own x; at zero speed (the time-domain
  // loads', build/hull_girder_loads.h).
  LinearScatteringForce(const std::vector<ScatteringPiece>& pieces, const waves::WaveField& waves,
                        double course);
  std::string name() const override { return "diffraction (linear scattering)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  Vec6 force(double t) const;

 private:
  std::vector<HarmonicComponent> m_components;
};

}  // namespace seaway::hydro
