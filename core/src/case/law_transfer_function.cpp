// The `transfer_function` law type: y = G(s) u (control/transfer_function_law.h).

#include "law_types.h"
#include "seaway/control/transfer_function_law.h"

namespace seaway::casefile {
namespace {

void parseTransferFunction(const YamlReader& r, const Case& /*c*/, ControllerSpec& s) {
  s.type = "transfer_function";
  auto t = std::make_shared<TransferFunctionSettings>();
  t->input = parseGains(r["input"]);
  const auto coefficients = [&](const char* key) {
    const YamlReader list = r[key];
    if (!list.isSequence() || list.size() < 1)
      throw list.error("expected a list of coefficients in descending powers of s");
    std::vector<double> v;
    for (std::size_t i = 0; i < list.size(); ++i)
      v.push_back(list.at(i).quantity(Quantity::kDimensionless));
    return v;
  };
  t->numerator = coefficients("numerator");
  t->denominator = coefficients("denominator");
  if (t->denominator[0] == 0.0)
    throw r["denominator"].at(0).error("the leading coefficient must not be zero");
  if (t->denominator.size() > 21)
    throw r["denominator"].error("an order of at most 20");
  if (t->numerator.size() > t->denominator.size())
    throw r["numerator"].error("its degree must not exceed the denominator's (a proper G(s))");
  s.settings = t;
}

}  // namespace

const ControllerType& transferFunctionType() {
  static const ControllerType t{
      "transfer_function",
      {{"input", std::nullopt, "{signal: gain, ...}: u, the sum it filters (SI)", "required"},
       {"numerator", std::nullopt, "[b_0, ..., b_m]: G's numerator, descending powers of s",
        "required"},
       {"denominator", std::nullopt,
        "[a_0, ..., a_n]: G's denominator, descending powers of s (m <= n, a_0 != 0)", "required"},
       outputsRequiredKey()},
      parseTransferFunction,
      [](const ControllerSpec& s, double, const std::string&) {
        return std::make_unique<control::TransferFunctionLaw>(
            s.name, s.settingsAs<TransferFunctionSettings>());
      },
      true,
      SEAWAY_TRANSLATABLE("Components", "Add &transfer function law"),
      [](int index, const std::string& command) {
        return "{type: transfer_function, name: tf" + std::to_string(index) +
               ", input: {roll_rate: -1 s}, numerator: [1], denominator: [0.1, 1], outputs: [" +
               command + "]}";
      }};
  return t;
}

}  // namespace seaway::casefile
