#pragma once
// Values with units, as the case file and the command line take them ("10 kn", "5 deg",
// "0.71 %"). Everything inside Seaway is SI and radians; a bare number is SI.

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "seaway/error.h"

namespace seaway {

enum class Quantity {
  kDimensionless,  // bare number, or a percentage ("0.71 %" -> 0.0071)
  kLength,         // m, mm, cm, km, ft, in, nmi
  kArea,           // m2, mm2, cm2, ft2
  kVolume,         // m3, l
  kTime,           // s, ms, min, h
  kSpeed,          // m/s, kn, km/h, ft/s
  kAngle,          // rad, deg
  kAngularRate,    // rad/s, deg/s, rpm, Hz (cycles per second, times 2 pi)
  kMass,           // kg, t
  kDensity,        // kg/m3, t/m3
  kForce,          // N, kN, MN
  kMoment,         // N m (Nm), kN m (kNm), MN m (MNm)
  kAcceleration,   // m/s2
};

// Name of a quantity for messages ("length", "speed" ...).
const char* quantityName(Quantity q);

// The number at the start of `text`: an optional '+', then std::from_chars' general format,
// so the point is the decimal separator whatever the C locale (the studio runs under the
// user's). Its value and the rest of the text, or nullopt when the text does not start with a
// number (or the number overflows). The value may be infinite or NaN ("inf", "nan").
std::optional<std::pair<double, std::string_view>> leadingNumber(std::string_view text);

// What is wrong with a value given for a quantity, in parts a front end can put into its own
// language (the studio's German); message() is the core's English.
struct QuantityProblem {
  enum class Kind {
    kNone,           // a good value
    kEmpty,          // no text
    kNotANumber,     // does not start with a number
    kNotFinite,      // inf or nan
    kOtherQuantity,  // a known unit of another quantity (found)
    kOutOfRange,     // finite as written, not in SI units (1e308 t)
    kUnknownUnit,    // a unit nobody knows
  };
  Kind kind = Kind::kNone;
  Quantity expected = Quantity::kDimensionless;
  Quantity found = Quantity::kDimensionless;  // kOtherQuantity: the unit's quantity
  std::string text;                           // the value as written (trimmed)
  std::string unit;                           // the unit as written
  std::string message() const;
};

// Checks "number [unit]" for quantity q; on success kind is kNone and *si (when given) is the
// value in SI units.
QuantityProblem diagnoseQuantity(std::string_view text, Quantity q, double* si = nullptr);

// A value that is not a quantity of the kind expected; carries the problem in parts.
class QuantityError : public InputError {
 public:
  explicit QuantityError(QuantityProblem problem, std::string file = {}, int line = 0,
                         std::string key = {})
      : InputError(problem.message(), std::move(file), line, std::move(key)),
        m_problem(std::move(problem)) {}
  const QuantityProblem& problem() const { return m_problem; }

 private:
  QuantityProblem m_problem;
};

// The quantity whose SI unit is `unit` as the signal bus writes it ("rad", "rad/s", "m/s",
// "N m"), or nullopt for a unit that is none of theirs ("Pa", "N/m").
std::optional<Quantity> quantityOfSiUnit(std::string_view unit);

// Parses "number [unit]" into SI. Throws QuantityError (an InputError without file or line;
// the caller adds them) for a malformed number, an unknown unit, or a unit of another
// quantity.
double parseQuantity(std::string_view text, Quantity q);

}  // namespace seaway
