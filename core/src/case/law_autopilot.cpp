// The `autopilot` law type: the PID course autopilot on the rudders (control/autopilot.h).

#include "law_types.h"
#include "seaway/control/autopilot.h"

namespace seaway::casefile {
namespace {

void parseAutopilot(const YamlReader& r, const Case& c, ControllerSpec& s) {
  s.type = "autopilot";
  auto a = std::make_shared<AutopilotSpec>();
  parseAutopilotKeys(r, *a);
  s.settings = a;
  if (s.outputs.empty())
    s.outputs = roleCommands(c.appendages, SurfaceRole::kRudder);
}

}  // namespace

void parseAutopilotKeys(const YamlReader& r, AutopilotSpec& s) {
  if (r.has("heading"))
    s.heading = r["heading"].quantity(Quantity::kAngle);
  if (r.has("kp"))
    s.kp = r["kp"].nonNegative(Quantity::kDimensionless);
  if (r.has("ki"))
    s.ki = r["ki"].nonNegative(Quantity::kDimensionless);
  if (r.has("kd"))
    s.kd = r["kd"].nonNegative(Quantity::kTime);
  if (r.has("integral_limit"))
    s.integralLimit = r["integral_limit"].nonNegative(Quantity::kAngle);
}

const ControllerType& autopilotType() {
  static const ControllerType t{
      "autopilot",
      {{"heading", Quantity::kAngle, "the course to keep", "ship.heading"},
       {"kp", Quantity::kDimensionless, "rudder angle per heading error", "1"},
       {"ki", Quantity::kDimensionless, "of the error's integral (1/s)", "0"},
       {"kd", Quantity::kTime, "of the yaw rate", "10 s"},
       {"integral_limit", Quantity::kAngle, "bound of ki times the integral", "20 deg"},
       {"outputs", std::nullopt, "the commands it writes", "every rudder's .angle"}},
      parseAutopilot,
      [](const ControllerSpec& s, double heading, const std::string&) {
        return std::make_unique<control::AutopilotLaw>(s.name, s.settingsAs<AutopilotSpec>(),
                                                       heading);
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &autopilot"),
      [](int index, const std::string&) {
        return "{type: autopilot, name: autopilot" + std::to_string(index) + ", kp: 1, kd: 10 s}";
      }};
  return t;
}

}  // namespace seaway::casefile
