#include "ui/curveview.h"

#include "ui/document.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

const QColor kChannelColours[] = {QColor(0x2b, 0x6c, 0xb0), QColor(0xc0, 0x5a, 0x1c), QColor(0x2e, 0x8b, 0x57),
                                  QColor(0x8e, 0x44, 0xad), QColor(0xb0, 0x2b, 0x4a)};

// Attributes with the preview genome's values on the bound ones: what the curve shows.
std::vector<double> effectiveAttributes(const SearchSpace& space, int deformer, const Genome& preview)
{
    return space.effectiveAttributes(deformer, preview);
}

// The lattice channel (index into its channels) shown for the first selected channel, or -1.
int shownChannel(const LatticeDeformer& lattice, const Skeleton& skeleton, int frameChannel)
{
    for (size_t c = 0; c < lattice.channels.size(); ++c) {
        auto resolved = resolveChannel(skeleton, lattice.channels[c].ref);
        if (resolved && resolved.value() == frameChannel)
            return int(c);
    }
    return -1;
}

} // namespace

CurveView::CurveView(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 200);
    connect(document, &Document::previewChanged, this, qOverload<>(&QWidget::update));
    connect(document, &Document::spaceChanged, this, qOverload<>(&QWidget::update));
    connect(document, &Document::projectReset, this, [this] {
        mChannels.clear();
        mSelected.reset();
        frameAll();
    });
}

void CurveView::setChannels(const std::vector<int>& channels)
{
    mChannels = channels;
    mSelected.reset();
    frameAll();
}

void CurveView::setPlayhead(double frame)
{
    mPlayhead = frame;
    update();
}

void CurveView::frameAll()
{
    const Motion& m = mDocument->input().motion;
    double lo = INFINITY, hi = -INFINITY;
    for (int ch : mChannels) {
        for (int f = 0; f < m.frameCount(); ++f) {
            lo = std::min({lo, m.value(f, ch), mDocument->previewMotion().frameCount() == m.frameCount()
                                                   ? mDocument->previewMotion().value(f, ch) : lo});
            hi = std::max({hi, m.value(f, ch), mDocument->previewMotion().frameCount() == m.frameCount()
                                                   ? mDocument->previewMotion().value(f, ch) : hi});
        }
    }
    for (const ControlPoint& p : controlPoints()) {
        lo = std::min(lo, p.data.y());
        hi = std::max(hi, p.data.y());
    }
    if (!std::isfinite(lo)) {
        lo = -1;
        hi = 1;
    }
    const double margin = std::max(1e-6, (hi - lo) * 0.08);
    mView = QRectF(-0.5, lo - margin, std::max(1, m.frameCount() - 1) + 1.0, (hi - lo) + 2 * margin);
    update();
}

QRectF CurveView::plotArea() const
{
    return QRectF(56, 12, std::max(10, width() - 68), std::max(10, height() - 40));
}

QPointF CurveView::toScreen(QPointF d) const
{
    const QRectF a = plotArea();
    return {a.left() + (d.x() - mView.left()) / mView.width() * a.width(),
            a.bottom() - (d.y() - mView.top()) / mView.height() * a.height()};
}

QPointF CurveView::toData(QPointF s) const
{
    const QRectF a = plotArea();
    return {mView.left() + (s.x() - a.left()) / a.width() * mView.width(),
            mView.top() + (a.bottom() - s.y()) / a.height() * mView.height()};
}

std::vector<CurveView::ControlPoint> CurveView::controlPoints() const
{
    std::vector<ControlPoint> out;
    if (mChannels.empty())
        return out;
    const SearchSpace& space = mDocument->space();
    for (int d = 0; d < int(space.deformers.size()); ++d) {
        const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(d)]);
        if (!lattice)
            continue;
        const int c = shownChannel(*lattice, mDocument->input().skeleton, mChannels.front());
        if (c < 0)
            continue;
        const std::vector<double> attrs = effectiveAttributes(space, d, mDocument->previewGenome());
        const std::vector<double> times = lattice->columnTimes(attrs);
        const double lo = lattice->channels[size_t(c)].minValue, h = lattice->channels[size_t(c)].maxValue - lo;
        const double centre = lo + 0.5 * h;
        for (int i = 0; i < lattice->columns; ++i) {
            for (int j = 0; j < lattice->rows; ++j) {
                double box = double(j) / (lattice->rows - 1);
                if (i > 0 && i + 1 < lattice->columns)
                    box += attrs[size_t(lattice->pointIndex(i, j))];
                const double v = centre + attrs[LatticeDeformer::kScale] * (lo + box * h - centre)
                                 + attrs[LatticeDeformer::kOffset] * h;
                out.push_back({{d, i, j}, QPointF(times[size_t(i)], v)});
            }
        }
    }
    return out;
}

std::optional<QPointF> CurveView::handlePosition(const Handle& handle) const
{
    for (const ControlPoint& cp : controlPoints())
        if (cp.handle == handle)
            return toScreen(cp.data);
    return std::nullopt;
}

void CurveView::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    const QRectF area = plotArea();
    p.setPen(QPen(palette().mid().color(), 1));
    p.drawRect(area);
    p.setClipRect(area.adjusted(-1, -1, 1, 1));

    // Grid: about ten steps each way, at round numbers.
    auto step = [](double span) {
        const double raw = span / 10.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
        for (double f : {1.0, 2.0, 5.0, 10.0})
            if (raw <= f * magnitude)
                return f * magnitude;
        return 10 * magnitude;
    };
    const double sx = step(mView.width()), sy = step(mView.height());
    QPen gridPen(palette().midlight().color(), 1, Qt::DotLine);
    p.setPen(gridPen);
    for (double x = std::ceil(mView.left() / sx) * sx; x <= mView.right(); x += sx)
        p.drawLine(toScreen({x, mView.top()}), toScreen({x, mView.bottom()}));
    for (double y = std::ceil(mView.top() / sy) * sy; y <= mView.bottom(); y += sy)
        p.drawLine(toScreen({mView.left(), y}), toScreen({mView.right(), y}));

    const Motion& input = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    for (size_t k = 0; k < mChannels.size(); ++k) {
        const int ch = mChannels[k];
        const QColor colour = kChannelColours[k % std::size(kChannelColours)];
        auto curve = [&](const Motion& m) {
            QPainterPath path;
            for (int f = 0; f < m.frameCount(); ++f) {
                const QPointF s = toScreen({double(f), m.value(f, ch)});
                f == 0 ? path.moveTo(s) : path.lineTo(s);
            }
            return path;
        };
        QColor faint = colour;
        faint.setAlpha(90);
        p.setPen(QPen(faint, 1.5));
        p.drawPath(curve(input));
        if (deformed.frameCount() == input.frameCount()) {
            p.setPen(QPen(colour, 2.6));
            p.drawPath(curve(deformed));
        }
    }

    // Lattices on the first channel: grid lines, then points (small and grey where they cannot move).
    const std::vector<ControlPoint> points = controlPoints();
    p.setPen(QPen(QColor(120, 120, 120, 160), 1));
    for (const ControlPoint& a : points) {
        for (const ControlPoint& b : points) {
            if (a.handle.deformer != b.handle.deformer)
                continue;
            const bool right = b.handle.column == a.handle.column + 1 && b.handle.row == a.handle.row;
            const bool up = b.handle.row == a.handle.row + 1 && b.handle.column == a.handle.column;
            if (right || up)
                p.drawLine(toScreen(a.data), toScreen(b.data));
        }
    }
    for (const ControlPoint& cp : points) {
        const auto* lattice = std::get_if<LatticeDeformer>(&mDocument->space().deformers[size_t(cp.handle.deformer)]);
        const bool movable = cp.handle.column > 0 && cp.handle.column + 1 < lattice->columns;
        const bool selected = mSelected && *mSelected == cp.handle;
        p.setPen(QPen(selected ? QColor(230, 120, 0) : QColor(60, 60, 60), selected ? 2.5 : 1.2));
        p.setBrush(movable ? (selected ? QColor(255, 170, 60) : QColor(250, 250, 250)) : QColor(160, 160, 160));
        p.drawEllipse(toScreen(cp.data), movable ? 5 : 3.5, movable ? 5 : 3.5);
    }

    p.setPen(QPen(QColor(200, 40, 40), 1.5));
    p.drawLine(toScreen({mPlayhead, mView.top()}), toScreen({mPlayhead, mView.bottom()}));

    // Axis labels.
    p.setClipping(false);
    p.setPen(palette().text().color());
    for (double x = std::ceil(mView.left() / sx) * sx; x <= mView.right(); x += sx)
        p.drawText(QRectF(toScreen({x, mView.top()}).x() - 30, area.bottom() + 4, 60, 16), Qt::AlignCenter, QString::number(x));
    for (double y = std::ceil(mView.top() / sy) * sy; y <= mView.bottom(); y += sy)
        p.drawText(QRectF(0, toScreen({mView.left(), y}).y() - 8, 50, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(y));
    if (mChannels.empty())
        p.drawText(area, Qt::AlignCenter, tr("Select channels in the Channels panel to see their curves"));
}

void CurveView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
        mPanFrom = e->position().toPoint();
        return;
    }
    double best = 9.0;
    mDragging.reset();
    for (const ControlPoint& cp : controlPoints()) {
        const double d = QLineF(toScreen(cp.data), e->position()).length();
        if (d < best) {
            best = d;
            mDragging = cp.handle;
        }
    }
    mSelected = mDragging;
    ++mDragId; // a new drag: a new undo step
    emit handleSelected();
    update();
}

void CurveView::mouseMoveEvent(QMouseEvent* e)
{
    if (mPanFrom) {
        const QPointF a = toData(*mPanFrom), b = toData(e->position());
        mView.translate(a - b);
        mPanFrom = e->position().toPoint();
        update();
        return;
    }
    if (!mDragging)
        return;
    const Handle h = *mDragging;
    const auto* lattice = std::get_if<LatticeDeformer>(&mDocument->space().deformers[size_t(h.deformer)]);
    if (!lattice || h.column == 0 || h.column + 1 == lattice->columns)
        return; // the window's ends stay put
    const int c = shownChannel(*lattice, mDocument->input().skeleton, mChannels.front());
    if (c < 0)
        return;
    const QPointF target = toData(e->position());
    const std::vector<double> attrs = effectiveAttributes(mDocument->space(), h.deformer, mDocument->previewGenome());
    const double nominal = lattice->startFrame + (lattice->endFrame - lattice->startFrame) / (lattice->columns - 1) * h.column;
    const double lo = lattice->channels[size_t(c)].minValue, height = lattice->channels[size_t(c)].maxValue - lo;
    const double centre = lo + 0.5 * height, scale = attrs[LatticeDeformer::kScale];
    const double base = std::abs(scale) > 1e-9 ? centre + (target.y() - centre - attrs[LatticeDeformer::kOffset] * height) / scale
                                               : lo + height * double(h.row) / (lattice->rows - 1);
    const int mergeId = mDragId;
    mDocument->setAttribute(h.deformer, lattice->columnTimeIndex(h.column), target.x() - nominal - attrs[LatticeDeformer::kShift],
                            mergeId);
    mDocument->setAttribute(h.deformer, lattice->pointIndex(h.column, h.row),
                            (base - lo) / height - double(h.row) / (lattice->rows - 1), mergeId);
}

void CurveView::mouseReleaseEvent(QMouseEvent*)
{
    mDragging.reset();
    mPanFrom.reset();
}

void CurveView::wheelEvent(QWheelEvent* e)
{
    const double factor = std::pow(0.85, e->angleDelta().y() / 120.0);
    const QPointF at = toData(e->position());
    const bool valuesOnly = e->modifiers() & Qt::ControlModifier;
    const double fx = valuesOnly ? 1.0 : factor;
    mView = QRectF(at.x() - (at.x() - mView.left()) * fx, at.y() - (at.y() - mView.top()) * factor, mView.width() * fx,
                   mView.height() * factor);
    update();
}

void CurveView::keyPressEvent(QKeyEvent* e)
{
    if (e->key() == Qt::Key_Home)
        frameAll();
    else
        QWidget::keyPressEvent(e);
}

} // namespace evo
