// The `feedback` law type: offset + sum of gain x signal (control/controller.h FeedbackLaw).

#include "law_types.h"
#include "seaway/control/controller.h"

namespace seaway::casefile {
namespace {

void parseFeedback(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "feedback";
  auto f = std::make_shared<FeedbackSettings>();
  f->gains = parseGains(r["gains"]);
  if (r.has("offset"))
    f->offset = gainValue(r["offset"]);
  s.settings = f;
  if (r.has("sample"))
    s.samplePeriod = r["sample"].positive(Quantity::kTime);
}

}  // namespace

const ControllerType& feedbackType() {
  static const ControllerType t{
      "feedback",
      {{"gains", std::nullopt,
        "{signal: gain, ...}: command unit per signal unit (seconds allowed on a rate)",
        "required"},
       {"offset", Quantity::kDimensionless, "added to the sum, in the command's unit", "0"},
       outputsRequiredKey(),
       {"sample", Quantity::kTime,
        "its communication step: evaluated at 0 and every sample (a multiple of dt), held in "
        "between",
        "0 (continuous)"}},
      parseFeedback,
      [](const ControllerSpec& s, double, const std::string&) {
        const FeedbackSettings& f = s.settingsAs<FeedbackSettings>();
        return std::make_unique<control::FeedbackLaw>(s.name, f.gains, f.offset, s.samplePeriod);
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &feedback law"),
      [](int index, const std::string& command) {
        return "{type: feedback, name: feedback" + std::to_string(index) +
               ", gains: {roll_rate: -1 s}, outputs: [" + command + "]}";
      }};
  return t;
}

}  // namespace seaway::casefile
