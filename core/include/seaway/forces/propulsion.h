#pragma once
// Calm-water resistance and propeller thrust in surge (PHYSICS.md section 5; the paper's
// section 2.5 "propeller thrust"), so that a ship with surge free holds its speed:
//   X = (1 - t) T - R(u).
// Resistance: the ITTC-57 friction line with a form factor,
//   R = 1/2 rho S u^2 ((1 + k) C_F + C_R),  C_F = 0.075 / (log10(Re) - 2)^2,  Re = u L / nu,
// or a table R(u). Thrust: constant, or an open-water propeller
//   T = rho n^2 D^4 K_T(J),  J = u (1 - w) / (n D),  K_T = k0 + k1 J + k2 J^2,
// with n (rev/s) set so that (1 - t) T balances R at the case speed unless given.

#include <string>
#include <vector>

#include "seaway/forces/appendages_spec.h"
#include "seaway/system/force_model.h"

namespace seaway::forces {

// ITTC-57 model-ship correlation line C_F(Re).
double ittc57Friction(double reynolds);

class Resistance {
 public:
  // wettedArea and length (m2, m) are used when the spec leaves them out. Throws InputError
  // for a bad table or non-positive area or length.
  Resistance(const ResistanceSpec& spec, double rho, double wettedArea, double length);
  // Resistance (N, positive against forward motion) at surge speed u; odd in u.
  double at(double u) const;

 private:
  ResistanceSpec m_spec;
  double m_rho, m_area, m_length;
};

class PropulsionForce : public system::ForceModel {
 public:
  // speed: the case speed (m/s) at which a default thrust balances the resistance.
  PropulsionForce(const ResistanceSpec& resistance, const ThrustSpec& thrust, double rho,
                  double wettedArea, double length, double speed);
  std::string name() const override { return "resistance and thrust"; }
  // The frequency domain takes the speed as steady (the thrust balancing the resistance); the
  // resistance's change with the surge velocity is left out of its RAOs.
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;
  // Propeller thrust (N) at surge speed u.
  double thrust(double u) const;
  double resistance(double u) const { return m_resistance.at(u); }
  double propellerRate() const { return m_n; }  // rev/s (open water)

 private:
  double openWater(double u, double n) const;
  Resistance m_resistance;
  ThrustSpec m_thrust;
  double m_rho;
  double m_constant = 0.0;  // N
  double m_n = 0.0;         // rev/s
};

}  // namespace seaway::forces
