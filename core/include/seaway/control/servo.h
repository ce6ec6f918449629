#pragma once
// Rudder and fin servo (PHYSICS.md section 6; the paper's "rudder dynamics" of sections 2.5
// and 3.4): delta_dot = clamp((delta_c - delta) / T, +-rate_max) with |delta| <= delta_max.

#include "seaway/forces/appendages_spec.h"

namespace seaway::control {

class Servo {
 public:
  // Throws InputError for a non-positive time constant, rate or angle limit.
  explicit Servo(const ServoSpec& spec);
  // The deflection the surface takes for a servo state (the state held within the limits).
  double angle(double state) const;
  // Rate of the servo state for a command: the command is clamped to the angle limit, the rate
  // to the rate limit, and a state at a limit does not move further out.
  double rate(double command, double state) const;
  const ServoSpec& spec() const { return m_spec; }

 private:
  ServoSpec m_spec;
};

}  // namespace seaway::control
