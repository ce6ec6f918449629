#pragma once
// The ship of the device energy tests: 24,000 t with G 1 m above the body origin, gyradii
// 8.33 / 42 / 42 m, body-linear restoring in heave (4,000 m2 waterplane), roll (GM 1 m) and
// pitch (GML 200 m); no damping, no waves.

#include <memory>

#include "seaway/hydro/pressure_forces.h"
#include "seaway/system/model.h"

namespace seaway::devices {

// Sets up m as that ship and returns its roll stiffness C44 (N m/rad).
inline double makeEnergyTestShip(system::Model& m) {
  m.body.mass = 2.4e7;
  m.body.cog = Vec3(0.0, 0.0, 1.0);
  m.body.inertiaCog = m.body.mass * Vec3(8.33 * 8.33, 42.0 * 42.0, 42.0 * 42.0).asDiagonal();
  Mat6 C = Mat6::Zero();
  C(kHeave, kHeave) = 1025.0 * 9.81 * 4000.0;
  const double c44 = 2.4e7 * 9.81 * 1.0;
  C(kRoll, kRoll) = c44;
  C(kPitch, kPitch) = 2.4e7 * 9.81 * 200.0;
  m.add(std::make_unique<hydro::LinearRestoringForce>(C, Vec6::Zero(), Vec6::Zero()));
  return c44;
}

}  // namespace seaway::devices
