// The `pid` law type: a PID toward a set point of weighted signals (control/controller.h PidLaw).

#include "law_types.h"
#include "seaway/control/controller.h"

namespace seaway::casefile {
namespace {

void parsePid(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "pid";
  auto p = std::make_shared<PidSettings>();
  if (r.has("setpoint"))
    p->setpoint = parseGains(r["setpoint"]);
  p->setpointLimit = r.quantityOr("setpoint_limit", Quantity::kDimensionless, 0.0);
  if (p->setpointLimit < 0.0)
    throw r["setpoint_limit"].error("must not be negative");
  p->measured = r["measured"].text();
  if (r.has("measured_rate"))
    p->measuredRate = r["measured_rate"].text();
  p->kp = r.quantityOr("kp", Quantity::kDimensionless, 0.0);
  p->ki = r.quantityOr("ki", Quantity::kDimensionless, 0.0);
  p->kd = r.quantityOr("kd", Quantity::kDimensionless, 0.0);
  s.settings = p;
}

}  // namespace

const ControllerType& pidType() {
  static const ControllerType t{
      "pid",
      {{"setpoint", std::nullopt, "{signal: gain, ...}: the set point as a sum of signals", "0"},
       {"setpoint_limit", Quantity::kDimensionless, "bound of the set point, its unit (0: none)",
        "0"},
       {"measured", std::nullopt, "the signal held at the set point", "required"},
       {"measured_rate", std::nullopt, "the signal of its rate, for the derivative term", "none"},
       {"kp", Quantity::kDimensionless, "of the error", "0"},
       {"ki", Quantity::kDimensionless, "of the error's integral", "0"},
       {"kd", Quantity::kDimensionless, "of the measured rate", "0"},
       outputsRequiredKey()},
      parsePid,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::PidLaw>(s.name, s.settingsAs<PidSettings>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &PID law"),
      [](int index, const std::string& command) {
        return "{type: pid, name: pid" + std::to_string(index) +
               ", setpoint: {roll: 0}, measured: roll, measured_rate: roll_rate, kp: 1, "
               "outputs: [" +
               command + "]}";
      }};
  return t;
}

}  // namespace seaway::casefile
