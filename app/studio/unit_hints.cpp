#include "unit_hints.h"

#include <QCoreApplication>
#include <exception>
#include <string>
#include <vector>

#include "seaway/case/appendage_types.h"
#include "seaway/case/case_keys.h"
#include "seaway/case/components.h"
#include "seaway/case/controller_types.h"

namespace seaway::studio {

namespace {

// Whether text carries a unit after its number ("10 kn", "5deg", "0.7 %").
bool hasUnit(const QString& text) {
  const QString t = text.trimmed();
  for (qsizetype i = 0; i < t.size(); ++i) {
    const QChar c = t[i];
    if (c.isLetter() && c != 'e' && c != 'E')
      return true;
    if (c == '%')
      return true;
  }
  return false;
}

std::optional<Quantity> unitQuantity(const QString& text) {
  if (hasUnit(text)) {
    for (Quantity q : {Quantity::kLength, Quantity::kSpeed, Quantity::kAngle, Quantity::kTime,
                       Quantity::kAngularRate, Quantity::kMass, Quantity::kForce, Quantity::kMoment,
                       Quantity::kDensity, Quantity::kArea, Quantity::kVolume,
                       Quantity::kAcceleration, Quantity::kDimensionless}) {
      if (checkQuantity(text, q).isEmpty())
        return q;
    }
  }
  return std::nullopt;
}

bool isIndex(const QString& part) {
  bool ok = false;
  part.toUInt(&ok);
  return ok;
}

}  // namespace

std::optional<Quantity> quantityAt(const QStringList& path, const QString& text,
                                   const QString& entryType) {
  if (const auto q = unitQuantity(text))
    return q;
  if (path.isEmpty())
    return std::nullopt;
  if (path.size() >= 3 && path[0] == QStringLiteral("devices") && isIndex(path[1]))
    return deviceKeyQuantity(entryType.toStdString(), path[2].toStdString());
  // A key of an appendage (its lift and servo maps' too), as the registry declares it.
  if (path.size() >= 3 && path[0] == QStringLiteral("appendages") && isIndex(path[1])) {
    std::vector<std::string> below;
    for (qsizetype i = 2; i < path.size(); ++i)
      below.push_back(path[i].toStdString());
    return appendageKeyQuantity(below);
  }
  // A key of a sensor (the elements of its point too), as the registry declares it.
  if ((path.size() == 3 || (path.size() == 4 && isIndex(path[3]))) &&
      path[0] == QStringLiteral("sensors") && isIndex(path[1]))
    return sensorKeyQuantity(path[2].toStdString());
  // A key of a law of the `control` list, as its type declares it (a map's keys inside it,
  // gains and setpoints, are signals' names and have none).
  if (path.size() == 3 && path[0] == QStringLiteral("control") && isIndex(path[1]))
    return controllerKeyQuantity(entryType.toStdString(), path[2].toStdString());
  // Elsewhere the key in its map of the case (case/case_keys.h): `damping.roll.ikeda.amplitude`
  // an angle, `waves.amplitude` a length, an element of a list by its list's key.
  std::vector<std::string> parts;
  for (const QString& part : path)
    parts.push_back(part.toStdString());
  return caseKeyQuantity(parts);
}

QString quantityLabel(Quantity q) {
  switch (q) {
    case Quantity::kLength:
      return QCoreApplication::translate("UnitHints", "length");
    case Quantity::kArea:
      return QCoreApplication::translate("UnitHints", "area");
    case Quantity::kVolume:
      return QCoreApplication::translate("UnitHints", "volume");
    case Quantity::kTime:
      return QCoreApplication::translate("UnitHints", "time");
    case Quantity::kSpeed:
      return QCoreApplication::translate("UnitHints", "speed");
    case Quantity::kAngle:
      return QCoreApplication::translate("UnitHints", "angle");
    case Quantity::kAngularRate:
      return QCoreApplication::translate("UnitHints", "angular rate");
    case Quantity::kMass:
      return QCoreApplication::translate("UnitHints", "mass");
    case Quantity::kDensity:
      return QCoreApplication::translate("UnitHints", "density");
    case Quantity::kForce:
      return QCoreApplication::translate("UnitHints", "force");
    case Quantity::kMoment:
      return QCoreApplication::translate("UnitHints", "moment");
    case Quantity::kAcceleration:
      return QCoreApplication::translate("UnitHints", "acceleration");
    case Quantity::kDimensionless:
    default:
      return QCoreApplication::translate("UnitHints", "number");
  }
}

QString unitHint(Quantity q) {
  switch (q) {
    case Quantity::kLength:
      return QCoreApplication::translate("UnitHints", "length: m, mm, cm, km, ft, in, nmi");
    case Quantity::kArea:
      return QCoreApplication::translate("UnitHints", "area: m2, mm2, cm2, ft2");
    case Quantity::kVolume:
      return QCoreApplication::translate("UnitHints", "volume: m3, l");
    case Quantity::kTime:
      return QCoreApplication::translate("UnitHints", "time: s, ms, min, h");
    case Quantity::kSpeed:
      return QCoreApplication::translate("UnitHints", "speed: m/s, kn, km/h, ft/s");
    case Quantity::kAngle:
      return QCoreApplication::translate("UnitHints", "angle: rad, deg");
    case Quantity::kAngularRate:
      return QCoreApplication::translate("UnitHints", "angular rate: rad/s, deg/s, rpm, Hz");
    case Quantity::kMass:
      return QCoreApplication::translate("UnitHints", "mass: kg, t");
    case Quantity::kDensity:
      return QCoreApplication::translate("UnitHints", "density: kg/m3, t/m3");
    case Quantity::kForce:
      return QCoreApplication::translate("UnitHints", "force: N, kN, MN");
    case Quantity::kMoment:
      return QCoreApplication::translate("UnitHints", "moment: N m, kN m, MN m");
    case Quantity::kAcceleration:
      return QCoreApplication::translate("UnitHints", "acceleration: m/s2");
    case Quantity::kDimensionless:
    default:
      return QCoreApplication::translate("UnitHints", "number or %");
  }
}

QString checkQuantity(const QString& text, Quantity q) {
  return problemText(diagnoseQuantity(text.trimmed().toStdString(), q));
}

QString problemText(const QuantityProblem& p) {
  const QString text = QString::fromStdString(p.text);
  const QString unit = QString::fromStdString(p.unit);
  const QString want = quantityLabel(p.expected);
  using Kind = QuantityProblem::Kind;
  switch (p.kind) {
    case Kind::kNone:
      return {};
    case Kind::kEmpty:
      return QCoreApplication::translate("UnitHints", "empty value, expected a %1").arg(want);
    case Kind::kNotANumber:
      return QCoreApplication::translate(
                 "UnitHints",
                 "'%1' is not a number with a unit (expected a %2, e.g. '10 kn', '5 deg', "
                 "'2.5 m')")
          .arg(text, want);
    case Kind::kNotFinite:
      return QCoreApplication::translate("UnitHints", "'%1' is not finite").arg(text);
    case Kind::kOtherQuantity:
      return QCoreApplication::translate("UnitHints", "unit '%1' is a %2, expected a %3")
          .arg(unit, quantityLabel(p.found), want);
    case Kind::kOutOfRange:
      return QCoreApplication::translate("UnitHints",
                                         "'%1' is beyond the range of numbers in SI units")
          .arg(text);
    case Kind::kUnknownUnit:
      return QCoreApplication::translate("UnitHints", "unknown unit '%1' (expected a %2)")
          .arg(unit, want);
  }
  return QString::fromStdString(p.message());
}

QString errorText(const std::exception& error) {
  const QString what = QString::fromStdString(error.what());
  const auto* q = dynamic_cast<const QuantityError*>(&error);
  if (!q)
    return what;
  // The location the core put before its words ("file:line: 'key': "), then ours.
  const QString detail = QString::fromStdString(q->detail());
  const QString where = what.endsWith(detail) ? what.left(what.size() - detail.size()) : QString();
  return where + problemText(q->problem());
}

}  // namespace seaway::studio
