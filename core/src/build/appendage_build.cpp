#include "model_sections.h"

#include <memory>

#include "seaway/case/controller_types.h"
#include "seaway/dynamics/control_system.h"
#include "seaway/forces/lifting_surface_system.h"

namespace seaway::build {

void addAppendageModels(const Case& c, BuiltModel& built) {
  const AppendagesSpec& a = c.appendages;
  Model& m = *built.model;
  // The control laws (before the actuators they command: a sampled law's new command is on
  // the bus when the vortex-lattice fins advance after a step), then the lifting surfaces and
  // their servos.
  // (With sensors but no law, the control system still publishes the ship's signals.) Each law
  // is built by its type in the registry; the autopilots keep the course by default.
  if (!c.control.controllers.empty() || !c.control.sensors.empty()) {
    const double course = m.course;
    const ControlSystem::LawMaker make = [&c, course](const ControllerSpec& spec) {
      return makeLaw(spec, course, c.path);
    };
    m.add(std::make_unique<ControlSystem>(c.control.controllers, make, c.simulation.dt,
                                          c.simulation.integrator, c.path));
  }
  if (!a.surfaces.empty())
    m.add(std::make_unique<forces::AppendageSystem>(a, m.rho));
}

}  // namespace seaway::build
