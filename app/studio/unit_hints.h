#pragma once
// Units of case-file values for the property editor: which quantity a value is (from the unit
// it is written with, else from its key as core's registries declare it), and whether a typed
// text is a value of it.

#include <QString>
#include <QStringList>
#include <optional>

#include "seaway/units.h"

namespace seaway::studio {

// The quantity of the value at a path of the case (its parts: keys and list indices) holding
// text: its unit's quantity when it has one ("10 kn" a speed); for a key of a `devices` or
// `control` entry (entryType that entry's type) the quantity its registered type declares
// (case/components.h, case/controller_types.h), of an appendage or a sensor their registries'
// (case/appendage_types.h); elsewhere the key's in its map of the case (case/case_keys.h:
// `damping.roll.ikeda.amplitude` an angle, `waves.amplitude` a length; an element of a list of
// numbers by its list's key). None where the key is not a number or not known.
std::optional<Quantity> quantityAt(const QStringList& path, const QString& text,
                                   const QString& entryType = QString());

// The quantity's name in the interface language ("length").
QString quantityLabel(Quantity q);

// The units to show next to a value of that quantity ("m, mm, ft ...").
QString unitHint(Quantity q);

// Checks text as a value of quantity q: empty when it is, else the reason in the interface
// language (the core's unit parser's diagnosis, worded here). A bare number is SI.
QString checkQuantity(const QString& text, Quantity q);

// The core's diagnosis of a value in the interface language (in English the core's own words).
QString problemText(const QuantityProblem& problem);

// An error's message in the interface language where its parts are known (a unit error of the
// case parser, with its file, line and key), else the core's message as it is.
QString errorText(const std::exception& error);

}  // namespace seaway::studio
