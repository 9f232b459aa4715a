// TileView's QPainter part, over the characters: overlays, frames, numbers, badges and captions.

#include "ui/render/tileview.h"

#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evo {

namespace {

const QColor kReplacedColour(90, 160, 255);
const QColor kBestEffortColour(235, 85, 70);
const QColor kLibraryColour(255, 205, 60);
const QColor kKeptColour(110, 200, 120);
const QColor kZmpColour(80, 220, 255);
const QColor kSupportColour(150, 230, 120);
const QColor kContactColour(255, 120, 200);

QPainterPath star(QPointF centre, double outer)
{
    QPainterPath path;
    for (int k = 0; k < 10; ++k) {
        const double r = k % 2 ? 0.45 * outer : outer;
        const double a = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const QPointF p(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a));
        if (k == 0)
            path.moveTo(p);
        else
            path.lineTo(p);
    }
    path.closeSubpath();
    return path;
}

// A round badge with a letter, or a star for the library.
void drawBadge(QPainter& painter, QPointF centre, double radius, QColor colour, const QString& text, bool isStar)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    if (isStar) {
        painter.setBrush(colour);
        painter.drawPath(star(centre, radius * 1.1));
        painter.restore();
        return;
    }
    painter.setBrush(colour);
    painter.drawEllipse(centre, radius, radius);
    painter.setPen(QColor(20, 20, 20));
    const QRectF box(centre.x() - radius, centre.y() - radius, 2 * radius, 2 * radius);
    painter.drawText(box, Qt::AlignCenter, text);
    painter.restore();
}

} // namespace

void TileView::drawOverlays(QPainter& painter)
{
    const bool overlays = !mShownRequest.empty() && !mSketchbook;
    if (!overlays)
        return;
    for (size_t slot = 0; slot < mShown.size(); ++slot) {
        const int i = mShown[slot];
        const Tile& t = mTiles[size_t(i)];
        const QRect cell = mGrid.cellRect(int(slot));

    if (overlays && t.poses && isDrawn(i)) { // over the characters, see-through
        painter.save();
        painter.setClipRect(cell);
            const FrameBlend blend = loopedFrame(t.poses->frameCount, mTime * t.speed);
            const size_t frame = size_t(blend.weight < 0.5 ? blend.first : blend.second);
            const TileOverlay& o = t.overlay;
            if (frame < o.support.size() && o.support[frame].size() >= 2) {
                QPolygonF poly;
                for (const Eigen::Vector3d& p : o.support[frame])
                    poly << project(i, p);
                painter.setPen(QPen(kSupportColour, 1.6));
                QColor fill = kSupportColour;
                fill.setAlpha(40);
                painter.setBrush(fill);
                painter.drawPolygon(poly);
            }
            QPainterPath trace;
            bool open = false;
            for (const auto& z : o.zmp) {
                if (!z) {
                    open = false;
                    continue;
                }
                const QPointF q = project(i, *z);
                if (open)
                    trace.lineTo(q);
                else
                    trace.moveTo(q);
                open = true;
            }
            QColor traceColour = kZmpColour;
            traceColour.setAlpha(200);
            painter.setPen(QPen(traceColour, 1.6));
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(trace);
            painter.setPen(Qt::NoPen);
            if (frame < o.contacts.size()) {
                painter.setBrush(kContactColour);
                for (const Eigen::Vector3d& p : o.contacts[frame])
                    painter.drawEllipse(project(i, p), 3.0, 3.0);
            }
            if (frame < o.zmp.size() && o.zmp[frame]) {
                painter.setBrush(kZmpColour);
                painter.setPen(QPen(QColor(10, 30, 40), 1.0));
                painter.drawEllipse(project(i, *o.zmp[frame]), 4.5, 4.5);
            }
            painter.restore();
        }
    }
}

void TileView::drawDecor(QPainter& painter)
{
    const int labelPx = std::clamp(int(mGrid.cell.height() * 0.1), 9, 18);
    for (size_t slot = 0; slot < mShown.size(); ++slot) {
        const int i = mShown[slot];
        const Tile& t = mTiles[size_t(i)];
        const QRect cell = mGrid.cellRect(int(slot));
        const bool selected = hasMark(t.marks, TileMark::Selected);

        // Frame: the mark's colour, bold for a selection.
        painter.setBrush(Qt::NoBrush);
        QColor frame = cellColour().lighter(135);
        double frameWidth = 1.0;
        if (hasMark(t.marks, TileMark::Replaced)) {
            frame = kReplacedColour;
            frameWidth = 1.5;
        }
        if (hasMark(t.marks, TileMark::BestEffort)) {
            frame = kBestEffortColour;
            frameWidth = 1.5;
        }
        if (selected) {
            frame = selectedColour();
            frameWidth = 3.0;
        }
        painter.setPen(QPen(frame, frameWidth, Qt::SolidLine, Qt::SquareCap, Qt::MiterJoin));
        const double inset = frameWidth / 2;
        painter.drawRect(QRectF(cell).adjusted(inset, inset, -inset, -inset));
        if (hasMark(t.marks, TileMark::Current)) {
            QPen dotted(QColor(235, 235, 235), 1.0, Qt::DotLine);
            painter.setPen(dotted);
            const double d = frameWidth + 2.5;
            painter.drawRect(QRectF(cell).adjusted(d, d, -d, -d));
        }

        // The number, top left.
        QFont font = painter.font();
        font.setPixelSize(labelPx);
        font.setBold(true);
        painter.setFont(font);
        const QRect labelBox(cell.x() + 6, cell.y() + 3, cell.width() / 2, labelPx + 3);
        if (selected) { // a tab in the accent colour so the selection reads from the number too
            const QFontMetrics fm(font);
            const QRect tab(cell.x() + 2, cell.y() + 2, fm.horizontalAdvance(t.label) + 10, labelPx + 5);
            painter.setPen(Qt::NoPen);
            painter.setBrush(selectedColour());
            painter.drawRect(tab);
        }
        painter.setPen(selected ? QColor(30, 30, 30) : labelColour());
        painter.drawText(labelBox, Qt::AlignLeft | Qt::AlignTop, t.label);

        // Badges, top right, from the right.
        QFont small = font;
        small.setPixelSize(std::max(8, labelPx - 3));
        painter.setFont(small);
        const double r = std::max(4.5, labelPx * 0.45);
        double x = cell.right() - 5 - r;
        const double y = cell.y() + 4 + r;
        auto badge = [&](TileMark m, QColor colour, const char* text, bool isStar) {
            if (!hasMark(t.marks, m))
                return;
            drawBadge(painter, QPointF(x, y), r, colour, QLatin1String(text), isStar);
            x -= 2 * r + 3;
        };
        badge(TileMark::BestEffort, kBestEffortColour, "!", false);
        badge(TileMark::Replaced, kReplacedColour, "R", false);
        badge(TileMark::InLibrary, kLibraryColour, "", true);
        badge(TileMark::Kept, kKeptColour, "K", false);

        if (!t.caption.isEmpty()) {
            QFont cf = font;
            cf.setBold(false);
            cf.setPixelSize(std::clamp(int(mGrid.cell.height() * 0.08), 8, 15));
            painter.setFont(cf);
            painter.setPen(hasMark(t.marks, TileMark::BestEffort) ? kBestEffortColour.lighter(120) : QColor(200, 200, 200));
            const QRect captionBox(cell.x() + 4, cell.bottom() - mBottomBand - 2, cell.width() - 8, mBottomBand + 1);
            painter.drawText(captionBox, Qt::AlignHCenter | Qt::AlignBottom,
                             QFontMetrics(cf).elidedText(t.caption, Qt::ElideRight, captionBox.width()));
        }
    }
}

} // namespace evo
