#include "ui/figures.h"

#include <QLocale>

#include <algorithm>
#include <cmath>

namespace evo {

QString roundedFigure(double value)
{
    if (!std::isfinite(value))
        return QString::number(value);
    if (value == 0.0)
        return QStringLiteral("0");
    const double magnitude = std::floor(std::log10(std::abs(value)));
    const int decimals = std::clamp(2 - int(magnitude), 0, 6);
    // Whole digits past the third are rounded too: 123,456 → 123,000.
    const double step = magnitude > 2 ? std::pow(10.0, magnitude - 2) : 1.0;
    const double rounded = magnitude > 2 ? std::round(value / step) * step : value;
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator); // what a spin box reads back
    QString text = locale.toString(rounded, 'f', decimals);
    if (decimals > 0) {
        while (text.endsWith(QLatin1Char('0')))
            text.chop(1);
        if (text.endsWith(locale.decimalPoint()))
            text.chop(locale.decimalPoint().size());
    }
    if (text == QLatin1String("-0"))
        text = QStringLiteral("0");
    return text;
}

QString figureWithUnit(double value, const QString& unit)
{
    if (unit == kSwitchUnit)
        return value >= 0.5 ? QStringLiteral("on") : QStringLiteral("off");
    if (unit.isEmpty())
        return roundedFigure(value);
    const bool tight = unit.startsWith(QLatin1Char('%')) || unit.startsWith(QChar(0x00B0));
    return roundedFigure(value) + (tight ? QString() : QStringLiteral(" ")) + unit;
}

} // namespace evo
