#pragma once

#include <QString>

namespace evo {

// A figure rounded for reading: three significant digits and no trailing zeros ("3", "0.25",
// "135", "1350"), in the user's locale's decimal point, no group separators, no exponents.
QString roundedFigure(double value);
// The same with its unit: "3 cm", "0.25 cm³"; a unit starting with "%" or "°" is not spaced.
QString figureWithUnit(double value, const QString& unit);

} // namespace evo
