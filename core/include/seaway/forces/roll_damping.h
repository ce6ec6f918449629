#pragma once
// Viscous roll damping K = -(B1 p + B2 p|p| + B3 p^3) on the roll rate (PHYSICS.md section 5;
// the polynomial form tuned to decay tests, as LAMP's adjustable roll damping).

#include <cmath>

#include "seaway/system/force_model.h"

namespace seaway::forces {

// Equivalent linear damping of K = -(B1 p + B2 p|p| + B3 p^3) at roll amplitude phiA and
// frequency omega (energy equivalence: B_eq = B1 + (8/3pi) omega phiA B2 +
// (3/4) omega^2 phiA^2 B3).
inline double equivalentLinearRollDamping(double b1, double b2, double b3, double phiA,
                                          double omega) {
  return b1 + 8.0 / (3.0 * kPi) * omega * phiA * b2 + 0.75 * omega * omega * phiA * phiA * b3;
}

class RollDampingForce : public system::ForceModel {
 public:
  RollDampingForce(double b1, double b2, double b3) : m_b1(b1), m_b2(b2), m_b3(b3) {}
  std::string name() const override { return "viscous roll damping"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override {
    const double p = ctx.ship.nu[kRoll];
    out.f[kRoll] -= m_b1 * p + m_b2 * p * std::abs(p) + m_b3 * p * p * p;
  }
  // Equivalent linear damping at amplitude phiA and frequency omega.
  double equivalentLinear(double phiA, double omega) const {
    return equivalentLinearRollDamping(m_b1, m_b2, m_b3, phiA, omega);
  }
  double b1() const { return m_b1; }  // N m s
  double b2() const { return m_b2; }  // N m s2
  double b3() const { return m_b3; }  // N m s3

 private:
  double m_b1, m_b2, m_b3;
};

}  // namespace seaway::forces
