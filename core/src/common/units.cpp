#include "seaway/units.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "text_fields.h"

namespace seaway {
namespace {

struct UnitDef {
  std::string_view name;
  Quantity quantity;
  double factor;  // SI value of one unit
};

constexpr double kFoot = 0.3048;
constexpr double kKnot = 1852.0 / 3600.0;

constexpr std::array kUnits{
    UnitDef{"%", Quantity::kDimensionless, 0.01},
    UnitDef{"m", Quantity::kLength, 1.0},
    UnitDef{"mm", Quantity::kLength, 1e-3},
    UnitDef{"cm", Quantity::kLength, 1e-2},
    UnitDef{"km", Quantity::kLength, 1e3},
    UnitDef{"ft", Quantity::kLength, kFoot},
    UnitDef{"in", Quantity::kLength, 0.0254},
    UnitDef{"nmi", Quantity::kLength, 1852.0},
    UnitDef{"m2", Quantity::kArea, 1.0},
    UnitDef{"cm2", Quantity::kArea, 1e-4},
    UnitDef{"mm2", Quantity::kArea, 1e-6},
    UnitDef{"ft2", Quantity::kArea, kFoot* kFoot},
    UnitDef{"m3", Quantity::kVolume, 1.0},
    UnitDef{"l", Quantity::kVolume, 1e-3},
    UnitDef{"s", Quantity::kTime, 1.0},
    UnitDef{"ms", Quantity::kTime, 1e-3},
    UnitDef{"min", Quantity::kTime, 60.0},
    UnitDef{"h", Quantity::kTime, 3600.0},
    UnitDef{"m/s", Quantity::kSpeed, 1.0},
    UnitDef{"kn", Quantity::kSpeed, kKnot},
    UnitDef{"kt", Quantity::kSpeed, kKnot},
    UnitDef{"knot", Quantity::kSpeed, kKnot},
    UnitDef{"knots", Quantity::kSpeed, kKnot},
    UnitDef{"km/h", Quantity::kSpeed, 1000.0 / 3600.0},
    UnitDef{"ft/s", Quantity::kSpeed, kFoot},
    UnitDef{"rad", Quantity::kAngle, 1.0},
    UnitDef{"deg", Quantity::kAngle, kPi / 180.0},
    UnitDef{"rad/s", Quantity::kAngularRate, 1.0},
    UnitDef{"deg/s", Quantity::kAngularRate, kPi / 180.0},
    UnitDef{"rpm", Quantity::kAngularRate, 2.0 * kPi / 60.0},
    UnitDef{"Hz", Quantity::kAngularRate, 2.0 * kPi},
    UnitDef{"kg", Quantity::kMass, 1.0},
    UnitDef{"t", Quantity::kMass, 1000.0},
    UnitDef{"kg/m3", Quantity::kDensity, 1.0},
    UnitDef{"t/m3", Quantity::kDensity, 1000.0},
    UnitDef{"N", Quantity::kForce, 1.0},
    UnitDef{"kN", Quantity::kForce, 1e3},
    UnitDef{"MN", Quantity::kForce, 1e6},
    UnitDef{"Nm", Quantity::kMoment, 1.0},
    UnitDef{"N m", Quantity::kMoment, 1.0},
    UnitDef{"kNm", Quantity::kMoment, 1e3},
    UnitDef{"kN m", Quantity::kMoment, 1e3},
    UnitDef{"MNm", Quantity::kMoment, 1e6},
    UnitDef{"MN m", Quantity::kMoment, 1e6},
    UnitDef{"m/s2", Quantity::kAcceleration, 1.0},
};

}  // namespace

std::optional<Quantity> quantityOfSiUnit(std::string_view unit) {
  for (const UnitDef& u : kUnits) {
    if (u.name == unit && u.factor == 1.0)
      return u.quantity;
  }
  return std::nullopt;
}

const char* quantityName(Quantity q) {
  switch (q) {
    case Quantity::kDimensionless:
      return "dimensionless";
    case Quantity::kLength:
      return "length";
    case Quantity::kArea:
      return "area";
    case Quantity::kVolume:
      return "volume";
    case Quantity::kTime:
      return "time";
    case Quantity::kSpeed:
      return "speed";
    case Quantity::kAngle:
      return "angle";
    case Quantity::kAngularRate:
      return "angular rate";
    case Quantity::kMass:
      return "mass";
    case Quantity::kDensity:
      return "density";
    case Quantity::kForce:
      return "force";
    case Quantity::kMoment:
      return "moment";
    case Quantity::kAcceleration:
      return "acceleration";
  }
  return "?";
}

std::optional<std::pair<double, std::string_view>> leadingNumber(std::string_view text) {
  // std::from_chars accepts no leading '+', so skip one.
  const char* begin = text.data() + (!text.empty() && text.front() == '+' ? 1 : 0);
  const char* end = text.data() + text.size();
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin)
    return std::nullopt;
  return std::pair<double, std::string_view>(value, std::string_view(ptr, end - ptr));
}

std::string QuantityProblem::message() const {
  const std::string want = quantityName(expected);
  switch (kind) {
    case Kind::kNone:
      return {};
    case Kind::kEmpty:
      return "empty value, expected a " + want;
    case Kind::kNotANumber:
      return "'" + text + "' is not a number with a unit (expected a " + want +
             ", e.g. '10 kn', '5 deg', '2.5 m')";
    case Kind::kNotFinite:
      return "'" + text + "' is not finite";
    case Kind::kOtherQuantity:
      return "unit '" + unit + "' is a " + quantityName(found) + ", expected a " + want;
    case Kind::kOutOfRange:
      return "'" + text + "' is beyond the range of numbers in SI units";
    case Kind::kUnknownUnit:
      return "unknown unit '" + unit + "' (expected a " + want + ")";
  }
  return {};
}

QuantityProblem diagnoseQuantity(std::string_view text, Quantity q, double* si) {
  QuantityProblem p;
  p.expected = q;
  const std::string_view s = text::trimView(text);
  p.text = std::string(s);
  using Kind = QuantityProblem::Kind;
  if (s.empty()) {
    p.kind = Kind::kEmpty;
    return p;
  }
  const auto number = leadingNumber(s);
  if (!number) {
    p.kind = Kind::kNotANumber;
    return p;
  }
  const double value = number->first;
  if (!std::isfinite(value)) {
    p.kind = Kind::kNotFinite;
    return p;
  }
  const std::string_view unit = text::trimView(number->second);
  p.unit = std::string(unit);
  if (unit.empty()) {
    if (si)
      *si = value;
    return p;
  }
  for (const UnitDef& u : kUnits) {
    if (u.name != unit)
      continue;
    if (u.quantity != q) {
      p.kind = Kind::kOtherQuantity;
      p.found = u.quantity;
      return p;
    }
    const double v = value * u.factor;
    // 1e308 t is finite as written and infinite in kilograms.
    if (!std::isfinite(v)) {
      p.kind = Kind::kOutOfRange;
      return p;
    }
    if (si)
      *si = v;
    return p;
  }
  p.kind = Kind::kUnknownUnit;
  return p;
}

double parseQuantity(std::string_view text, Quantity q) {
  double si = 0.0;
  QuantityProblem p = diagnoseQuantity(text, q, &si);
  if (p.kind != QuantityProblem::Kind::kNone)
    throw QuantityError(std::move(p));
  return si;
}

}  // namespace seaway
