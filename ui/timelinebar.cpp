#include "ui/timelinebar.h"

#include <QHelpEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>

#include <algorithm>
#include <cmath>

namespace evo {

namespace {
constexpr int kSide = 10;          // pixels left and right of the track, so the ends can be hit
constexpr int kMinTickSpacing = 46; // pixels between numbered ticks, at least
} // namespace

TimelineBar::TimelineBar(QWidget* parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

QSize TimelineBar::sizeHint() const { return {400, 38}; }
QSize TimelineBar::minimumSizeHint() const { return {80, 34}; }

void TimelineBar::setRange(int frames)
{
    mFrames = std::max(1, frames);
    mFrame = std::clamp(mFrame, 0.0, double(mFrames - 1));
    update();
}

void TimelineBar::setFrame(double frame)
{
    if (!std::isfinite(frame))
        frame = 0.0;
    mFrame = std::clamp(frame, 0.0, double(mFrames - 1));
    update();
}

void TimelineBar::setMarks(std::vector<TimelineMark> marks)
{
    mMarks = std::move(marks);
    update();
}

QRectF TimelineBar::track() const
{
    return QRectF(kSide, 0, std::max(1, width() - 2 * kSide), height());
}

double TimelineBar::xOf(double frame) const
{
    const QRectF t = track();
    return mFrames <= 1 ? t.left() : t.left() + t.width() * frame / double(mFrames - 1);
}

double TimelineBar::frameAt(double x) const
{
    const QRectF t = track();
    if (mFrames <= 1)
        return 0.0;
    return std::clamp((x - t.left()) / t.width() * double(mFrames - 1), 0.0, double(mFrames - 1));
}

int TimelineBar::tickStep() const
{
    const double perFrame = track().width() / std::max(1, mFrames - 1);
    static const int steps[] = {1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000, 100000};
    for (int s : steps)
        if (s * perFrame >= kMinTickSpacing)
            return s;
    return 100000;
}

void TimelineBar::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF t = track();
    p.fillRect(rect(), QColor(38, 40, 44));
    const double barTop = 4;
    const double barHeight = height() * 0.42;
    const QRectF bar(t.left(), barTop, t.width(), barHeight);
    p.fillRect(bar, QColor(55, 58, 63));
    for (const TimelineMark& m : mMarks) {
        const int a = std::clamp(std::min(m.first, m.last), 0, mFrames - 1);
        const int b = std::clamp(std::max(m.first, m.last), 0, mFrames - 1);
        const double x0 = xOf(a) - 0.5 * t.width() / std::max(1, mFrames - 1);
        const double x1 = xOf(b) + 0.5 * t.width() / std::max(1, mFrames - 1);
        p.fillRect(QRectF(std::max(x0, t.left()), barTop, std::max(2.0, std::min(x1, t.right()) - std::max(x0, t.left())), barHeight),
                   m.colour);
    }
    // Ticks: numbered every `step`, small ones between when there is room.
    const int step = tickStep();
    QFont f = font();
    f.setPixelSize(std::clamp(height() / 3, 9, 12));
    p.setFont(f);
    const int minor = step >= 10 ? step / (step % 5 == 0 && (step / 5) * (t.width() / std::max(1, mFrames - 1)) >= 8 ? 5 : 2) : 0;
    if (minor > 0) {
        p.setPen(QColor(95, 98, 104));
        for (int fr = 0; fr < mFrames; fr += minor)
            p.drawLine(QPointF(xOf(fr), barTop + barHeight), QPointF(xOf(fr), barTop + barHeight + 3));
    }
    const double textTop = barTop + barHeight + 2;
    // The playhead's number, where tick numbers give way to it.
    const double x = xOf(mFrame);
    const QString n = QString::number(int(std::lround(mFrame)));
    QFont bold = f;
    bold.setBold(true);
    const QFontMetrics fm(bold);
    const double w = fm.horizontalAdvance(n) + 8;
    const double left = std::clamp(x - w / 2, 0.0, width() - w);
    const QRectF tag(left, textTop, w, fm.height() + 1);
    const QFontMetrics tickMetrics(f);
    for (int fr = 0; fr < mFrames; fr += step) {
        const double tx = xOf(fr);
        p.setPen(QColor(140, 144, 150));
        p.drawLine(QPointF(tx, barTop + barHeight), QPointF(tx, barTop + barHeight + 6));
        const QString label = QString::number(fr);
        const double half = 0.5 * tickMetrics.horizontalAdvance(label) + 2;
        if (tx + half > tag.left() && tx - half < tag.right())
            continue;
        p.setPen(QColor(175, 178, 184));
        p.drawText(QRectF(tx - 30, textTop, 60, height() - textTop), Qt::AlignHCenter | Qt::AlignTop, label);
    }
    const QColor head(255, 196, 80);
    p.setPen(QPen(head, 2));
    p.drawLine(QPointF(x, 0), QPointF(x, barTop + barHeight + 2));
    p.setFont(bold);
    p.setPen(Qt::NoPen);
    p.setBrush(head);
    p.drawRoundedRect(tag, 3, 3);
    p.setPen(QColor(30, 30, 30));
    p.drawText(tag, Qt::AlignCenter, n);
    if (hasFocus()) {
        p.setPen(QPen(QColor(120, 150, 200), 1, Qt::DotLine));
        p.setBrush(Qt::NoBrush);
        p.drawRect(QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5));
    }
}

void TimelineBar::scrubTo(double x)
{
    const double f = std::round(frameAt(x));
    mFrame = f;
    update();
    emit scrubbed(f);
}

void TimelineBar::mousePressEvent(QMouseEvent* event)
{
    if (event->button() == Qt::LeftButton)
        scrubTo(event->position().x());
}

void TimelineBar::mouseMoveEvent(QMouseEvent* event)
{
    if (event->buttons() & Qt::LeftButton)
        scrubTo(event->position().x());
}

void TimelineBar::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Left || event->key() == Qt::Key_Right) {
        const double step = event->key() == Qt::Key_Left ? -1.0 : 1.0;
        mFrame = std::clamp(std::round(mFrame) + step, 0.0, double(mFrames - 1));
        update();
        emit scrubbed(mFrame);
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

bool TimelineBar::event(QEvent* event)
{
    if (event->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(event);
        const int fr = int(std::lround(frameAt(help->pos().x())));
        QStringList labels;
        for (const TimelineMark& m : mMarks)
            if (fr >= std::min(m.first, m.last) && fr <= std::max(m.first, m.last) && !m.label.isEmpty())
                labels << m.label;
        if (labels.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), labels.join(QLatin1Char('\n')), this);
        return true;
    }
    return QWidget::event(event);
}

} // namespace evo
