#include "seaway/units.h"

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway_test.h"

namespace seaway {
namespace {

TEST(Units, ParsesValuesWithUnitsToSi) {
  EXPECT_DOUBLE_EQ(parseQuantity("10 kn", Quantity::kSpeed), 10 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(parseQuantity("5 deg", Quantity::kAngle), 5 * kPi / 180.0);
  EXPECT_DOUBLE_EQ(parseQuantity("0.71 %", Quantity::kDimensionless), 0.0071);
  EXPECT_DOUBLE_EQ(parseQuantity("2.5", Quantity::kLength), 2.5);
  EXPECT_DOUBLE_EQ(parseQuantity("  25 s ", Quantity::kTime), 25.0);
  EXPECT_DOUBLE_EQ(parseQuantity("1500mm", Quantity::kLength), 1.5);
  EXPECT_DOUBLE_EQ(parseQuantity("-3e2 kN", Quantity::kForce), -3e5);
  EXPECT_DOUBLE_EQ(parseQuantity("2 t", Quantity::kMass), 2000.0);
}

TEST(Units, RejectsWrongOrUnknownUnitsAndBadNumbers) {
  EXPECT_THROW(parseQuantity("10 kn", Quantity::kLength), InputError);
  EXPECT_THROW(parseQuantity("10 furlongs", Quantity::kLength), InputError);
  EXPECT_THROW(parseQuantity("ten m", Quantity::kLength), InputError);
  EXPECT_THROW(parseQuantity("", Quantity::kLength), InputError);
  EXPECT_THROW(parseQuantity("nan", Quantity::kLength), InputError);
}

// The quantity of the SI units the signal bus declares, none for one without a quantity or a
// unit that is not SI.
TEST(Units, QuantityOfTheBusUnits) {
  EXPECT_EQ(quantityOfSiUnit("rad"), Quantity::kAngle);
  EXPECT_EQ(quantityOfSiUnit("rad/s"), Quantity::kAngularRate);
  EXPECT_EQ(quantityOfSiUnit("m"), Quantity::kLength);
  EXPECT_EQ(quantityOfSiUnit("m/s"), Quantity::kSpeed);
  EXPECT_EQ(quantityOfSiUnit("s"), Quantity::kTime);
  EXPECT_EQ(quantityOfSiUnit("N"), Quantity::kForce);
  EXPECT_EQ(quantityOfSiUnit("N m"), Quantity::kMoment);
  EXPECT_EQ(quantityOfSiUnit("Pa"), std::nullopt);
  EXPECT_EQ(quantityOfSiUnit("deg"), std::nullopt);
  EXPECT_EQ(quantityOfSiUnit("%"), std::nullopt);
}

// The diagnosis in parts (for a front end's own language) says what parseQuantity says.
TEST(Units, DiagnosisNamesTheProblemInParts) {
  using Kind = QuantityProblem::Kind;
  double si = 0.0;
  EXPECT_EQ(diagnoseQuantity(" 12 kn ", Quantity::kSpeed, &si).kind, Kind::kNone);
  EXPECT_DOUBLE_EQ(si, 12 * 1852.0 / 3600.0);
  const QuantityProblem other = diagnoseQuantity("3 kn", Quantity::kLength);
  EXPECT_EQ(other.kind, Kind::kOtherQuantity);
  EXPECT_EQ(other.found, Quantity::kSpeed);
  EXPECT_EQ(other.unit, "kn");
  EXPECT_EQ(other.message(), "unit 'kn' is a speed, expected a length");
  EXPECT_EQ(diagnoseQuantity("", Quantity::kLength).kind, Kind::kEmpty);
  EXPECT_EQ(diagnoseQuantity("ten m", Quantity::kLength).kind, Kind::kNotANumber);
  EXPECT_EQ(diagnoseQuantity("inf m", Quantity::kLength).kind, Kind::kNotFinite);
  EXPECT_EQ(diagnoseQuantity("1e308 t", Quantity::kMass).kind, Kind::kOutOfRange);
  EXPECT_EQ(diagnoseQuantity("10 furlongs", Quantity::kLength).kind, Kind::kUnknownUnit);
  for (const char* text : {"3 kn", "", "ten m", "inf m", "10 furlongs"}) {
    try {
      parseQuantity(text, Quantity::kLength);
      ADD_FAILURE() << text;
    } catch (const QuantityError& e) {
      EXPECT_EQ(e.detail(), diagnoseQuantity(text, Quantity::kLength).message()) << text;
      EXPECT_EQ(e.problem().kind, diagnoseQuantity(text, Quantity::kLength).kind) << text;
    }
  }
}

TEST(InputErrorTest, NamesFileLineAndKey) {
  const InputError e("must be positive", "case.yaml", 12, "ship.draft");
  EXPECT_STREQ(e.what(), "case.yaml:12: 'ship.draft': must be positive");
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "ship.draft");
}

}  // namespace
}  // namespace seaway
