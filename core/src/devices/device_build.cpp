#include <cmath>
#include <memory>

#include "../dynamics/model_sections.h"
#include "seaway/devices/gyrostabiliser.h"
#include "seaway/devices/moving_mass.h"
#include "seaway/devices/utube_tank.h"
#include "seaway/error.h"

namespace seaway::dynamics {

void addDeviceModels(const Case& c, BuiltModel& built) {
  Model& m = *built.model;
  // The case's ship mass is the loaded ship with its devices at rest: the displacement that
  // mass fractions refer to.
  const double displacement = m.body.mass;
  for (const UTubeTankSpec& t : c.devices.tanks) {
    devices::UTubeGeometry g;
    g.position = t.position;
    g.centreDistance = t.centreDistance;
    g.reservoirWidth = t.reservoirWidth;
    g.fillHeight = t.fillHeight;
    g.ductHeight = t.ductHeight;
    g.tankLength = t.tankLength;
    g.density = t.density > 0.0 ? t.density : m.rho;
    if (t.massFraction) {
      // A zero fraction leaves the tank out (the "no tank" point of a sweep).
      if (*t.massFraction <= 0.0)
        continue;
      try {
        g = devices::sizeTank(g, *t.massFraction * displacement, *t.naturalPeriod, m.g);
      } catch (const InputError& e) {
        throw InputError(e.what(), c.path, t.line, t.key);
      }
    }
    if (g.fluidMass() >= displacement) {
      throw InputError("the tank fluid outweighs the ship", c.path, t.line, t.key);
    }
    devices::UTubeLosses losses;
    losses.dampingRatio = t.dampingRatio;
    losses.wallFriction = t.wallFriction;
    losses.viscosity = t.viscosity;
    losses.elbowLoss = t.elbowLoss;
    losses.valveLoss = t.valveLoss;
    devices::UTubePump pump;
    pump.active = t.active;
    pump.time = t.pumpTime;
    pump.maxPressure = t.maxPressure;
    m.add(std::make_unique<devices::UTubeTank>(t.name, g, losses, pump, m.g, t.initialAngle));
  }
  for (const MovingMassSpec& s : c.devices.movingMasses) {
    devices::MovingMassParams p;
    p.mass = s.mass ? *s.mass : *s.massFraction * displacement;
    if (p.mass >= displacement)
      throw InputError("the moving mass outweighs the ship", c.path, s.line, s.key);
    p.mode =
        s.mode == MovingMassSpec::Mode::kPassive
            ? devices::MovingMassParams::Mode::kPassive
            : (s.mode == MovingMassSpec::Mode::kActive ? devices::MovingMassParams::Mode::kActive
                                                       : devices::MovingMassParams::Mode::kLocked);
    p.origin = s.position;
    p.direction = s.direction;
    p.stroke = s.stroke;
    p.stopStiffness = s.stopStiffness;
    p.initialPosition = s.initialPosition;
    p.stiffness = s.stiffness;
    if (s.tuningPeriod) {
      const double w = 2.0 * kPi / *s.tuningPeriod;
      p.stiffness = p.mass * w * w;
    }
    p.damping = s.damping;
    if (s.dampingRatio)
      p.damping = 2.0 * *s.dampingRatio * std::sqrt(p.stiffness * p.mass);
    p.servoTime = s.servoTime;
    p.maxForce = s.maxForce;
    m.add(std::make_unique<devices::MovingMass>(s.name, p, m.g));
  }
  for (const GyrostabiliserSpec& s : c.devices.gyrostabilisers) {
    devices::GyrostabiliserParams p;
    p.angularMomentum = s.angularMomentum;
    p.gimbalInertia = s.gimbalInertia;
    p.damping = s.damping;
    p.stiffness = s.stiffness;
    p.maxPrecession = s.maxPrecession;
    p.maxPrecessionRate = s.maxPrecessionRate;
    p.commanded = s.commanded;
    p.maxTorque = s.maxTorque;
    p.initialPrecession = s.initialPrecession;
    try {
      m.add(std::make_unique<devices::Gyrostabiliser>(s.name, p));
    } catch (const InputError& e) {
      throw InputError(e.what(), c.path, s.line, s.key);
    }
  }
}

}  // namespace seaway::dynamics
