#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/control/controller.h"
#include "seaway/dynamics/control_system.h"

namespace seaway::build {

std::vector<std::string> caseSignals(const Case& c) {
  std::vector<std::string> s = dynamics::shipSignals();
  for (const auto& device : c.devices.entries)
    for (std::string& n : device->sensors())
      s.push_back(std::move(n));
  for (const SensorSpec& sensor : c.control.sensors)
    s.push_back(sensor.name);
  return s;
}

std::vector<std::string> caseCommands(const Case& c) {
  std::vector<std::string> s;
  for (const LiftingSurfaceSpec& a : c.appendages.surfaces) {
    if (a.role != SurfaceRole::kKeel)
      s.push_back(surfaceCommand(a));
  }
  for (const auto& device : c.devices.entries)
    for (std::string& n : device->commands())
      s.push_back(std::move(n));
  return s;
}

}  // namespace seaway::build
