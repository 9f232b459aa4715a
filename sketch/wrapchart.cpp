#include "sketch/wrapchart.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>

namespace evo {

QImage drawWrapChart(const std::vector<WrapSeries>& series, double typicalStep, QSize size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(QColor(250, 250, 247));
    if (series.empty())
        return image;
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    double top = typicalStep;
    for (const WrapSeries& s : series)
        for (double v : s.steps)
            top = std::max(top, v);
    top *= 1.25;
    const int panels = int(series.size());
    const double panelHeight = double(size.height()) / panels;
    const QColor ink(60, 60, 64), accent(222, 132, 48), grid(200, 200, 196);
    QFont font = p.font();
    font.setPixelSize(14);
    p.setFont(font);
    for (int k = 0; k < panels; ++k) {
        const WrapSeries& s = series[size_t(k)];
        const QRectF area(56, k * panelHeight + 30, size.width() - 76, panelHeight - 56);
        p.setPen(ink);
        p.drawText(QPointF(area.left(), area.top() - 10), s.title);
        const int n = int(s.steps.size());
        if (n == 0)
            continue;
        auto at = [&](int i, double v) {
            return QPointF(area.left() + area.width() * (i + 0.5) / (2.0 * n), area.bottom() - area.height() * v / top);
        };
        // The clip's own 95th-percentile step, dashed.
        p.setPen(QPen(grid, 1.5, Qt::DashLine));
        p.drawLine(at(0, typicalStep).x() - 6, at(0, typicalStep).y(), area.right(), at(0, typicalStep).y());
        p.setPen(ink);
        p.drawText(QPointF(area.right() - 250, at(0, typicalStep).y() - 6), QStringLiteral("95th-percentile step of the clip"));
        p.setPen(QPen(grid, 1.0));
        p.drawLine(area.bottomLeft(), area.bottomRight());
        // Two cycles; the wrap (the last step of the first) marked.
        QPainterPath path;
        for (int i = 0; i < 2 * n; ++i) {
            const QPointF q = at(i, s.steps[size_t(i % n)]);
            i == 0 ? path.moveTo(q) : path.lineTo(q);
        }
        p.setPen(QPen(ink, 2.0));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        const QPointF wrap = at(n - 1, s.steps.back());
        p.setPen(Qt::NoPen);
        p.setBrush(accent);
        p.drawEllipse(wrap, 6, 6);
        p.setPen(QPen(accent, 1.0, Qt::DotLine));
        p.drawLine(QPointF(wrap.x(), area.top()), wrap);
        p.setPen(accent);
        p.drawText(QPointF(wrap.x() + 8, area.top() + 4), QStringLiteral("wrap: %1 of body height").arg(s.steps.back(), 0, 'f', 4));
        p.setPen(ink);
        p.drawText(QPointF(8, area.top() + 12), QString::number(top, 'f', 3));
        p.drawText(QPointF(8, area.bottom()), QStringLiteral("0"));
    }
    return image;
}

} // namespace evo
