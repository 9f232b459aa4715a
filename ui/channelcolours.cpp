#include "ui/channelcolours.h"

#include "libevo/deform/channelref.h"

#include <QPainter>
#include <QPixmap>

namespace evo {

namespace {

// FNV-1a over the name's UTF-16 units: unlike qHash it is not seeded per process.
quint32 stableHash(const QString& s)
{
    quint32 h = 2166136261u;
    for (QChar c : s) {
        h ^= c.unicode();
        h *= 16777619u;
    }
    return h;
}

} // namespace

QColor channelColour(const Skeleton& skeleton, int channel)
{
    if (channel < 0 || channel >= skeleton.channelCount())
        return QColor(128, 128, 128);
    const ChannelRef ref = channelRefAt(skeleton, channel);
    const int axis = int(ref.channel) % 3; // Xposition.. then Xrotation..
    const bool rotation = isRotation(ref.channel);
    static constexpr double kHue[3] = {0.0, 120.0, 220.0}; // red, green, blue
    const quint32 h = stableHash(ref.joint);
    // Hue within ±18°, saturation ±0.12, value ±0.14: neighbours on a limb stay apart, the axis
    // stays obvious.
    const double hueShift = double(h % 37) - 18.0;
    const double saturationShift = (double((h / 37) % 13) - 6.0) / 50.0;
    const double valueShift = (double((h / 481) % 15) - 7.0) / 50.0;
    double hue = kHue[axis] + hueShift;
    if (hue < 0)
        hue += 360.0;
    const double saturation = std::clamp((rotation ? 0.78 : 0.42) + saturationShift, 0.0, 1.0);
    const double value = std::clamp((rotation ? 0.80 : 0.94) + valueShift, 0.0, 1.0);
    return QColor::fromHsvF(float(hue / 360.0), float(saturation), float(value)).toRgb();
}

QString channelLabel(const Skeleton& skeleton, int channel)
{
    if (channel < 0 || channel >= skeleton.channelCount())
        return {};
    const ChannelRef ref = channelRefAt(skeleton, channel);
    return ref.joint + QLatin1Char('.') + channelName(ref.channel);
}

QIcon channelSwatch(const QColor& colour, int size)
{
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setPen(colour.darker(160));
    p.setBrush(colour);
    p.drawRect(1, 1, size - 3, size - 3);
    return QIcon(pixmap);
}

} // namespace evo
