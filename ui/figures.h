#pragma once

#include <QString>

namespace evo {

inline const QString kSwitchUnit = QStringLiteral("on/off"); // libevo's unit of a boolean gene

// A figure rounded for reading: three significant digits and no trailing zeros ("3", "0.25",
// "135", "1350"), in the user's locale's decimal point, no group separators, no exponents.
QString roundedFigure(double value);
// The same with its unit: "3 cm", "0.25 cm³"; a unit starting with "%" or "°" is not spaced;
// a switch gene's value (unit "on/off") is "on" from 0.5, else "off".
QString figureWithUnit(double value, const QString& unit);

} // namespace evo
