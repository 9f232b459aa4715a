#include "ui/curveview.h"

#include "ui/channelcolours.h"
#include "ui/document.h"

#include "libevo/curves/channelcurve.h"

#include <QAction>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QToolButton>
#include <QToolTip>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <map>

namespace evo {

namespace {

constexpr double kRulerHeight = 22.0;
constexpr int kLegendRows = 8; // the legend's most rows (the last says how many more)
constexpr double kKeysFromPixelsPerFrame = 12.0;    // keys drawn when a frame is wider
constexpr double kHandlesFromPixelsPerFrame = 36.0; // and their tangent handles

// The lattice channel (index into its channels) for a frame channel, or -1.
int latticeChannelOf(const LatticeDeformer& lattice, const Skeleton& skeleton, int frameChannel)
{
    for (size_t c = 0; c < lattice.channels.size(); ++c) {
        auto resolved = resolveChannel(skeleton, lattice.channels[c].ref);
        if (resolved && resolved.value() == frameChannel)
            return int(c);
    }
    return -1;
}

// Round grid steps: about `count` steps over `span`.
double niceStep(double span, double count)
{
    const double raw = std::max(1e-12, span / count), magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (raw <= f * magnitude)
            return f * magnitude;
    return 10 * magnitude;
}

std::vector<double> channelValues(const Motion& m, int channel)
{
    std::vector<double> v(size_t(std::max(0, m.frameCount())));
    for (int f = 0; f < m.frameCount(); ++f)
        v[size_t(f)] = m.value(f, channel);
    return v;
}

} // namespace

CurveView::CurveView(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(false);
    setMinimumSize(320, 200);

    mFrameAll = new QAction(tr("Frame All"), this);
    mFrameAll->setShortcut(Qt::Key_Home);
    mFrameSelected = new QAction(tr("Frame Selected"), this);
    mFrameSelected->setShortcut(Qt::Key_F);
    mNormalize = new QAction(tr("Normalize"), this);
    mNormalize->setCheckable(true);
    mNormalize->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    mNormalize->setToolTip(tr("Normalize: each curve scaled to its own -1…1 (Ctrl+Shift+N)"));
    for (QAction* a : {mFrameAll, mFrameSelected, mNormalize}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    }
    connect(mFrameAll, &QAction::triggered, this, &CurveView::frameAll);
    connect(mFrameSelected, &QAction::triggered, this, &CurveView::frameSelected);
    connect(mNormalize, &QAction::toggled, this, &CurveView::setNormalized);
    mNormalizeButton = new QToolButton(this);
    mNormalizeButton->setDefaultAction(mNormalize);
    mNormalizeButton->setAutoRaise(true);
    mNormalizeButton->setFocusPolicy(Qt::NoFocus);

    connect(document, &Document::previewChanged, this, qOverload<>(&QWidget::update));
    connect(document, &Document::spaceChanged, this, qOverload<>(&QWidget::update));
    connect(document, &Document::projectReset, this, [this] {
        mChannels.clear();
        mSet.clear();
        mSelected.reset();
        mActive = -1;
        frameAll();
    });
}

void CurveView::setChannels(const std::vector<int>& channels)
{
    mSet = channels;
    applyChannelStates();
    mSelected.reset();
    mSelectedChannel = -1;
    if (std::find(mChannels.begin(), mChannels.end(), mActive) == mChannels.end())
        setActiveChannel(-1);
    frameAll();
}

void CurveView::setChannelStates(const std::vector<int>& hidden, const std::vector<int>& solo, const std::vector<int>& locked)
{
    mHidden = hidden;
    mSolo = solo;
    mLocked = locked;
    applyChannelStates();
    if (std::find(mChannels.begin(), mChannels.end(), mActive) == mChannels.end())
        setActiveChannel(-1);
    update();
}

void CurveView::applyChannelStates()
{
    auto in = [](const std::vector<int>& v, int ch) { return std::find(v.begin(), v.end(), ch) != v.end(); };
    const bool anySolo = std::any_of(mSet.begin(), mSet.end(), [&](int ch) { return in(mSolo, ch); });
    mChannels.clear();
    for (int ch : mSet)
        if (!in(mHidden, ch) && (!anySolo || in(mSolo, ch)))
            mChannels.push_back(ch);
}

void CurveView::setActiveChannel(int channel)
{
    if (channel >= 0 && std::find(mChannels.begin(), mChannels.end(), channel) == mChannels.end())
        channel = -1;
    if (channel == mActive)
        return;
    mActive = channel;
    emit activeChannelChanged(channel);
    update();
}

void CurveView::setNormalized(bool normalized)
{
    if (normalized == mNormalized)
        return;
    mNormalized = normalized;
    {
        const QSignalBlocker blocker(mNormalize);
        mNormalize->setChecked(normalized);
    }
    frameAll();
}

void CurveView::setPlayhead(double frame)
{
    mPlayhead = frame;
    update();
}

CurveView::Mapping CurveView::mapping(int channel) const
{
    Mapping m;
    if (!mNormalized)
        return m;
    const Motion& input = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    double lo = INFINITY, hi = -INFINITY;
    for (const Motion* motion : {&input, &deformed}) {
        if (motion->frameCount() != input.frameCount())
            continue;
        for (int f = 0; f < motion->frameCount(); ++f) {
            lo = std::min(lo, motion->value(f, channel));
            hi = std::max(hi, motion->value(f, channel));
        }
    }
    if (!std::isfinite(lo)) {
        lo = -1;
        hi = 1;
    }
    if (hi - lo < 1e-9) { // a flat curve sits on 0
        lo -= 1;
        hi += 1;
    }
    m.normalized = true;
    m.lo = lo;
    m.scale = 2.0 / (hi - lo);
    return m;
}

void CurveView::frameRange(double x0, double x1, double lo, double hi)
{
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = -1;
        hi = 1;
    }
    const double margin = std::max(1e-6, (hi - lo) * 0.06);
    mView = QRectF(x0, lo - margin, std::max(1.0, x1 - x0), (hi - lo) + 2 * margin);
    update();
}

void CurveView::frameAll()
{
    const Motion& m = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    double lo = INFINITY, hi = -INFINITY;
    for (int ch : mChannels) {
        const Mapping map = mapping(ch);
        for (const Motion* motion : {&m, &deformed}) {
            if (motion->frameCount() != m.frameCount())
                continue;
            for (int f = 0; f < motion->frameCount(); ++f) {
                lo = std::min(lo, map.toView(motion->value(f, ch)));
                hi = std::max(hi, map.toView(motion->value(f, ch)));
            }
        }
    }
    // Normalized, the curves' -1…1 band is what matters; a lattice box may reach past it.
    for (const ControlPoint& p : mNormalized ? std::vector<ControlPoint>{} : controlPoints()) {
        lo = std::min(lo, p.data.y());
        hi = std::max(hi, p.data.y());
    }
    frameRange(-0.5, std::max(1, m.frameCount() - 1) + 0.5, lo, hi);
}

void CurveView::frameSelected()
{
    if (mSelected) {
        double lo = INFINITY, hi = -INFINITY, x0 = INFINITY, x1 = -INFINITY;
        for (const ControlPoint& p : controlPoints()) {
            if (p.handle.deformer != mSelected->deformer)
                continue;
            lo = std::min(lo, p.data.y());
            hi = std::max(hi, p.data.y());
            x0 = std::min(x0, p.data.x());
            x1 = std::max(x1, p.data.x());
        }
        if (std::isfinite(x0)) {
            const double pad = (x1 - x0) * 0.05;
            frameRange(x0 - pad, x1 + pad, lo, hi);
            return;
        }
    }
    if (mActive >= 0) {
        const Motion& m = mDocument->input().motion;
        const Motion& deformed = mDocument->previewMotion();
        const Mapping map = mapping(mActive);
        double lo = INFINITY, hi = -INFINITY;
        for (const Motion* motion : {&m, &deformed}) {
            if (motion->frameCount() != m.frameCount())
                continue;
            for (int f = 0; f < motion->frameCount(); ++f) {
                lo = std::min(lo, map.toView(motion->value(f, mActive)));
                hi = std::max(hi, map.toView(motion->value(f, mActive)));
            }
        }
        frameRange(-0.5, std::max(1, m.frameCount() - 1) + 0.5, lo, hi);
        return;
    }
    frameAll();
}

QRectF CurveView::plotArea() const
{
    return QRectF(66, 28, std::max(10, width() - 76), std::max(10.0, height() - 28 - kRulerHeight - 20));
}

QRectF CurveView::rulerArea() const
{
    const QRectF a = plotArea();
    return QRectF(a.left(), a.bottom(), a.width(), kRulerHeight);
}

double CurveView::frameAt(double x) const
{
    return toData({x, 0}).x();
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

QPointF CurveView::curvePoint(int channel, int frame) const
{
    const Motion& input = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    const Motion& m = deformed.frameCount() == input.frameCount() ? deformed : input;
    return toScreen({double(frame), mapping(channel).toView(m.value(frame, channel))});
}

int CurveView::activeLattice() const
{
    if (mSelected)
        return mSelected->deformer;
    const int on = mActive >= 0 ? mActive : (mChannels.empty() ? -1 : mChannels.front());
    const SearchSpace& space = mDocument->space();
    for (int d = 0; d < int(space.deformers.size()); ++d)
        if (const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(d)]))
            if (latticeChannelOf(*lattice, mDocument->input().skeleton, on) >= 0)
                return d;
    return -1;
}

std::vector<CurveView::ControlPoint> CurveView::controlPoints() const
{
    std::vector<ControlPoint> out;
    if (mChannels.empty())
        return out;
    const SearchSpace& space = mDocument->space();
    const Skeleton& skeleton = mDocument->input().skeleton;
    const int active = activeLattice();
    const int onChannel = mSelected && mSelectedChannel >= 0 ? mSelectedChannel : mActive;
    // The active lattice first, and in each lattice the box on the active curve first: the
    // first match wins in handlePosition() and in picking.
    std::vector<int> order;
    if (active >= 0)
        order.push_back(active);
    for (int d = 0; d < int(space.deformers.size()); ++d)
        if (d != active)
            order.push_back(d);
    for (int d : order) {
        const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(d)]);
        if (!lattice)
            continue;
        std::vector<int> boxes;
        for (int ch : mChannels)
            if (latticeChannelOf(*lattice, skeleton, ch) >= 0)
                boxes.push_back(ch);
        std::stable_partition(boxes.begin(), boxes.end(), [&](int ch) { return ch == onChannel; });
        if (boxes.empty())
            continue;
        const std::vector<double> attrs = space.effectiveAttributes(d, mDocument->previewGenome());
        const std::vector<double> times = lattice->columnTimes(attrs);
        for (int ch : boxes) {
            const int c = latticeChannelOf(*lattice, skeleton, ch);
            const Mapping map = mapping(ch);
            const double lo = lattice->channels[size_t(c)].minValue, h = lattice->channels[size_t(c)].maxValue - lo;
            const double centre = lo + 0.5 * h;
            for (int i = 0; i < lattice->columns; ++i) {
                for (int j = 0; j < lattice->rows; ++j) {
                    double box = double(j) / (lattice->rows - 1);
                    if (i > 0 && i + 1 < lattice->columns)
                        box += attrs[size_t(lattice->pointIndex(i, j))];
                    const double v = centre + attrs[LatticeDeformer::kScale] * (lo + box * h - centre)
                                     + attrs[LatticeDeformer::kOffset] * h;
                    out.push_back({{d, i, j}, ch, c, QPointF(times[size_t(i)], map.toView(v))});
                }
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

std::vector<int> CurveView::drawnLattices() const
{
    std::vector<int> out;
    for (const ControlPoint& cp : controlPoints())
        out.push_back(cp.handle.deformer);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

int CurveView::curveAt(QPointF s, double tolerance) const
{
    const Motion& input = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    const Motion& m = deformed.frameCount() == input.frameCount() ? deformed : input;
    if (m.frameCount() == 0)
        return -1;
    const double t = frameAt(s.x());
    const int f0 = std::clamp(int(std::floor(t)) - 1, 0, m.frameCount() - 1);
    const int f1 = std::clamp(int(std::ceil(t)) + 1, 0, m.frameCount() - 1);
    int best = -1;
    double bestDistance = tolerance;
    for (int ch : mChannels) {
        const Mapping map = mapping(ch);
        for (int f = f0; f <= f1; ++f) {
            const QPointF a = toScreen({double(f), map.toView(m.value(f, ch))});
            const QPointF b = f < f1 ? toScreen({double(f + 1), map.toView(m.value(f + 1, ch))}) : a;
            // Distance from s to the segment a–b.
            const QPointF ab = b - a;
            const double len2 = QPointF::dotProduct(ab, ab);
            const double u = len2 > 0 ? std::clamp(QPointF::dotProduct(s - a, ab) / len2, 0.0, 1.0) : 0.0;
            const double d = QLineF(s, a + u * ab).length();
            if (d < bestDistance) {
                bestDistance = d;
                best = ch;
            }
        }
    }
    return best;
}

void CurveView::scrubTo(double x)
{
    const int last = std::max(0, mDocument->input().motion.frameCount() - 1);
    const double frame = std::clamp(std::round(frameAt(x)), 0.0, double(last));
    setPlayhead(frame);
    emit scrubbed(frame);
}

bool CurveView::event(QEvent* e)
{
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const Skeleton& skeleton = mDocument->input().skeleton;
        QString text;
        for (const ControlPoint& cp : controlPoints()) {
            if (QLineF(toScreen(cp.data), help->pos()).length() < 7) {
                text = tr("%1: column %2, row %3 (on %4)")
                           .arg(deformerName(mDocument->space().deformers[size_t(cp.handle.deformer)]))
                           .arg(cp.handle.column)
                           .arg(cp.handle.row)
                           .arg(channelLabel(skeleton, cp.channel));
                break;
            }
        }
        if (text.isEmpty()) {
            if (const int ch = curveAt(help->pos(), 6.0); ch >= 0)
                text = channelLabel(skeleton, ch);
        }
        if (text.isEmpty())
            QToolTip::hideText();
        else
            QToolTip::showText(help->globalPos(), text, this);
        return true;
    }
    return QWidget::event(e);
}

void CurveView::resizeEvent(QResizeEvent* e)
{
    const QSize s = mNormalizeButton->sizeHint();
    mNormalizeButton->setGeometry(width() - s.width() - 8, 2, s.width(), std::min(s.height(), 24));
    QWidget::resizeEvent(e);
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

    // Grid at round numbers: whole frames in time.
    const double sx = std::max(1.0, niceStep(mView.width(), std::max(2.0, area.width() / 70.0)));
    const double sy = niceStep(mView.height(), std::max(2.0, area.height() / 40.0));
    p.setPen(QPen(palette().midlight().color(), 1, Qt::DotLine));
    for (double x = std::ceil(mView.left() / sx) * sx; x <= mView.right(); x += sx)
        p.drawLine(toScreen({x, mView.top()}), toScreen({x, mView.bottom()}));
    for (double y = std::ceil(mView.top() / sy) * sy; y <= mView.bottom(); y += sy)
        p.drawLine(toScreen({mView.left(), y}), toScreen({mView.right(), y}));
    if (mNormalized) {
        p.setPen(QPen(palette().mid().color(), 1, Qt::DashLine));
        for (double y : {-1.0, 1.0})
            p.drawLine(toScreen({mView.left(), y}), toScreen({mView.right(), y}));
    }

    const Motion& input = mDocument->input().motion;
    const Motion& deformed = mDocument->previewMotion();
    const bool hasPreview = deformed.frameCount() == input.frameCount();
    const Skeleton& skeleton = mDocument->input().skeleton;
    const double pixelsPerFrame = area.width() / mView.width();
    // The active curve last, on top.
    std::vector<int> order = mChannels;
    std::stable_partition(order.begin(), order.end(), [&](int ch) { return ch != mActive; });
    for (int ch : order) {
        const Mapping map = mapping(ch);
        const bool dim = mActive >= 0 && ch != mActive;
        QColor colour = channelColour(skeleton, ch);
        // Each curve is the ChannelCurve through its frames (ChannelCurve::fromSamples, as the
        // deformers see it), drawn segment by segment.
        auto bezier = [&](const ChannelCurve& curve) {
            QPainterPath path;
            const auto& keys = curve.keys();
            for (size_t k = 0; k < keys.size(); ++k) {
                const QPointF pt = toScreen({keys[k].point.x(), map.toView(keys[k].point.y())});
                if (k == 0) {
                    path.moveTo(pt);
                    continue;
                }
                path.cubicTo(toScreen({keys[k - 1].right.x(), map.toView(keys[k - 1].right.y())}),
                             toScreen({keys[k].left.x(), map.toView(keys[k].left.y())}), pt);
            }
            return path;
        };
        const std::vector<double> in = channelValues(input, ch);
        const ChannelCurve inputCurve = ChannelCurve::fromSamples(in);
        QColor faint = colour;
        faint.setAlpha(dim ? 40 : 90);
        p.setPen(QPen(faint, 1.5));
        p.setBrush(Qt::NoBrush);
        p.drawPath(bezier(inputCurve));
        const ChannelCurve shown = hasPreview ? ChannelCurve::fromSamples(channelValues(deformed, ch)) : inputCurve;
        if (hasPreview) {
            QColor bold = colour;
            if (dim)
                bold.setAlpha(80);
            p.setPen(QPen(bold, ch == mActive ? 3.2 : (dim ? 1.6 : 2.4)));
            p.drawPath(bezier(shown));
        }
        // Keys on the active curve (on every curve when there are few and none is active);
        // tangent handles, a third of a segment long, only once they stand clear of the curve.
        const bool keys = ch == mActive || (mActive < 0 && mChannels.size() <= 3);
        if (keys && pixelsPerFrame > kKeysFromPixelsPerFrame) {
            const bool handles = pixelsPerFrame > kHandlesFromPixelsPerFrame;
            for (const BezierKey& key : shown.keys()) {
                const QPointF pt = toScreen({key.point.x(), map.toView(key.point.y())});
                if (handles) {
                    p.setPen(QPen(QColor(90, 90, 90, 200), 1));
                    const QPointF l = toScreen({key.left.x(), map.toView(key.left.y())});
                    const QPointF r = toScreen({key.right.x(), map.toView(key.right.y())});
                    p.drawLine(l, r);
                    p.setBrush(QColor(90, 90, 90));
                    p.drawEllipse(l, 2, 2);
                    p.drawEllipse(r, 2, 2);
                }
                p.setPen(QPen(colour.darker(dim ? 110 : 170), 1));
                p.setBrush(dim ? faint : colour);
                p.drawEllipse(pt, 3, 3);
            }
        }
    }

    paintLattices(p);
    paintDragHint(p);

    p.setPen(QPen(QColor(200, 40, 40), 1.5));
    p.drawLine(toScreen({mPlayhead, mView.top()}), toScreen({mPlayhead, mView.bottom()}));

    p.setClipping(false);
    paintAxes(p, sx, sy);
    paintLegend(p);
    if (mChannels.empty()) {
        p.setPen(palette().text().color());
        p.drawText(area, Qt::AlignCenter, tr("Select channels in the Channels panel to see their curves"));
    }
}

void CurveView::paintLattices(QPainter& p) const
{
    const SearchSpace& space = mDocument->space();
    const std::vector<ControlPoint> points = controlPoints();
    const int active = activeLattice();
    // Gene names by bound attribute.
    std::map<std::pair<int, int>, QStringList> bound;
    for (const Gene& gene : space.genes) {
        for (const GeneLink& link : gene.bindings()) {
            if (link.deformer < 0 || link.deformer >= int(space.deformers.size()))
                continue;
            const int a = attributeNames(space.deformers[size_t(link.deformer)]).indexOf(link.attribute);
            if (a >= 0)
                bound[{link.deformer, a}] << gene.name;
        }
    }
    // Grid lines per box.
    for (size_t a = 0; a < points.size(); ++a) {
        const ControlPoint& pa = points[a];
        p.setPen(pa.handle.deformer == active ? QPen(QColor(110, 110, 110, 190), 1)
                                              : QPen(QColor(140, 140, 140, 80), 1, Qt::DashLine));
        for (size_t b = a + 1; b < points.size() && points[b].channel == pa.channel
                               && points[b].handle.deformer == pa.handle.deformer; ++b) {
            const ControlPoint& pb = points[b];
            const bool right = pb.handle.column == pa.handle.column + 1 && pb.handle.row == pa.handle.row;
            const bool up = pb.handle.row == pa.handle.row + 1 && pb.handle.column == pa.handle.column;
            if (right || up)
                p.drawLine(toScreen(pa.data), toScreen(pb.data));
        }
    }
    int firstBox = -1;
    for (const ControlPoint& cp : points)
        if (cp.handle.deformer == active) {
            firstBox = cp.channel;
            break;
        }
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.85);
    p.setFont(small);
    for (const ControlPoint& cp : points) {
        const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(cp.handle.deformer)]);
        const bool isActive = cp.handle.deformer == active;
        const bool movable = cp.handle.column > 0 && cp.handle.column + 1 < lattice->columns;
        const bool selected = mSelected && *mSelected == cp.handle
                              && (mSelectedChannel < 0 || mSelectedChannel == cp.channel);
        const QPointF at = toScreen(cp.data);
        QColor edge = selected ? QColor(230, 120, 0) : QColor(60, 60, 60);
        QColor fill = movable ? (selected ? QColor(255, 170, 60) : QColor(250, 250, 250)) : QColor(160, 160, 160);
        if (!isActive) {
            edge.setAlpha(90);
            fill.setAlpha(90);
        }
        p.setPen(QPen(edge, selected ? 2.5 : 1.2));
        p.setBrush(fill);
        const double r = movable ? (isActive ? 5 : 3.5) : 3;
        p.drawEllipse(at, r, r);
        if (!movable)
            continue;
        // Gene names on the active lattice only (a body-wide lattice would repeat them on every
        // box); a column's time gene once, on the top of its first box.
        if (!isActive)
            continue;
        QStringList genes = bound[{cp.handle.deformer, lattice->pointIndex(cp.handle.column, cp.handle.row)}];
        if (cp.handle.row + 1 == lattice->rows && cp.channel == firstBox)
            for (const QString& g : bound[{cp.handle.deformer, lattice->columnTimeIndex(cp.handle.column)}])
                genes << QStringLiteral("↔ ") + g;
        if (genes.isEmpty())
            continue;
        p.setPen(QPen(QColor(120, 60, 170, isActive ? 255 : 110), 1.6));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(at, r + 3, r + 3);
        p.drawText(at + QPointF(r + 5, -r - 2), genes.join(QStringLiteral(", ")));
    }
    p.setFont(font());
}

QString CurveView::dragHint() const
{
    if (!mDragging)
        return QString();
    const SearchSpace& space = mDocument->space();
    const Handle h = *mDragging;
    const auto* lattice = std::get_if<LatticeDeformer>(&space.deformers[size_t(h.deformer)]);
    if (!lattice)
        return QString();
    QStringList genes;
    for (const QString& attribute : {QStringLiteral("p%1_%2").arg(h.column).arg(h.row), QStringLiteral("t%1").arg(h.column)}) {
        const int g = space.findGene(h.deformer, attribute);
        if (g < 0)
            continue;
        const Gene& gene = space.genes[size_t(g)];
        const QString unit = gene.unit.isEmpty() || gene.unit == QStringLiteral("°") || gene.unit == QStringLiteral("%") ? gene.unit
                                                                                                                     : QLatin1Char(' ') + gene.unit;
        genes << tr("%1 default %2%3").arg(gene.name, QString::number(gene.defaultValue, 'f', 2), unit);
    }
    if (genes.isEmpty())
        return tr("Moves point %1, %2 of %3 (no gene bound)").arg(h.column).arg(h.row).arg(lattice->name);
    return tr("Sets %1 (bound: the designer's children start there)").arg(genes.join(QStringLiteral(", ")));
}

void CurveView::paintDragHint(QPainter& p) const
{
    const QString hint = dragHint();
    if (hint.isEmpty())
        return;
    const std::optional<QPointF> at = handlePosition(*mDragging);
    if (!at)
        return;
    const QRectF area = plotArea();
    const QFontMetricsF metrics(font());
    QRectF box(0, 0, metrics.horizontalAdvance(hint) + 14, metrics.height() + 8);
    box.moveTopLeft(*at + QPointF(14, 14));
    // Inside the plot: flip to the other side of the point when it would run off.
    if (box.right() > area.right())
        box.moveRight(at->x() - 14);
    if (box.bottom() > area.bottom())
        box.moveBottom(at->y() - 14);
    p.setPen(QPen(QColor(120, 60, 170), 1));
    p.setBrush(QColor(255, 255, 240, 235));
    p.drawRoundedRect(box, 4, 4);
    p.setPen(QColor(40, 20, 60));
    p.drawText(box, Qt::AlignCenter, hint);
}

void CurveView::paintAxes(QPainter& p, double sx, double sy) const
{
    const QRectF area = plotArea(), ruler = rulerArea();
    // Time ruler: frame numbers on ticks, the playhead's frame in a tag.
    p.fillRect(ruler, palette().window());
    p.setPen(QPen(palette().mid().color(), 1));
    p.drawRect(ruler);
    p.setPen(palette().text().color());
    for (double x = std::ceil(mView.left() / sx) * sx; x <= mView.right(); x += sx) {
        const double at = toScreen({x, 0}).x();
        p.drawLine(QPointF(at, ruler.top()), QPointF(at, ruler.top() + 5));
        p.drawText(QRectF(at - 30, ruler.top() + 4, 60, ruler.height() - 4), Qt::AlignCenter, QString::number(x));
    }
    const double head = toScreen({mPlayhead, 0}).x();
    if (head >= area.left() - 1 && head <= area.right() + 1) {
        const QString label = QString::number(mPlayhead, 'f', std::abs(mPlayhead - std::round(mPlayhead)) < 1e-6 ? 0 : 1);
        const double w = p.fontMetrics().horizontalAdvance(label) + 10;
        const QRectF tag(head - w / 2, ruler.top() + 2, w, ruler.height() - 4);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(200, 40, 40));
        p.drawRoundedRect(tag, 3, 3);
        p.setPen(Qt::white);
        p.drawText(tag, Qt::AlignCenter, label);
    }
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(QRectF(area.left(), ruler.bottom(), area.width(), 18), Qt::AlignRight | Qt::AlignVCenter,
               tr("time (frames)"));

    // Value axis: numbers, and the unit in the title.
    const Skeleton& skeleton = mDocument->input().skeleton;
    bool rotations = false, positions = false;
    for (int ch : mChannels)
        (isRotation(channelRefAt(skeleton, ch).channel) ? rotations : positions) = true;
    const QString degree = QStringLiteral("°");
    const QString suffix = !mNormalized && rotations && !positions ? degree : QString();
    p.setPen(palette().text().color());
    for (double y = std::ceil(mView.top() / sy) * sy; y <= mView.bottom(); y += sy) {
        const double v = std::abs(y) < sy * 1e-6 ? 0.0 : y;
        p.drawText(QRectF(14, toScreen({0, y}).y() - 8, area.left() - 18, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v, 'g', 5) + suffix);
    }
    QString title = mNormalized             ? tr("normalized (each curve's min…max → -1…1)")
                    : rotations && positions ? tr("value (° rotation, file units position)")
                    : positions              ? tr("position (file units)")
                                             : tr("rotation (degrees)");
    p.save();
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.translate(2, area.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-area.height() / 2, 0, area.height(), 14), Qt::AlignCenter, title);
    p.restore();
}

void CurveView::paintLegend(QPainter& p) const
{
    if (mChannels.empty())
        return;
    const Skeleton& skeleton = mDocument->input().skeleton;
    const QRectF area = plotArea();
    const QFontMetrics fm = p.fontMetrics();
    const int lineHeight = fm.height() + 1;
    // At most kLegendRows rows, so many curves are not hidden under their names; the active
    // curve's name is always among them (hovering names the others).
    const int fits = std::max(1, std::min(kLegendRows, int((area.height() - 12) / lineHeight)));
    const int shown = int(mChannels.size()) <= fits ? int(mChannels.size()) : fits - 1;
    std::vector<int> listed(mChannels.begin(), mChannels.begin() + shown);
    if (shown > 0 && mActive >= 0 && std::find(listed.begin(), listed.end(), mActive) == listed.end()
        && std::find(mChannels.begin(), mChannels.end(), mActive) != mChannels.end())
        listed.back() = mActive;
    QFont bold = font();
    bold.setBold(true);
    const QFontMetrics boldMetrics(bold);
    int widest = 0;
    for (int ch : listed) // bold: the active curve's name
        widest = std::max(widest, boldMetrics.horizontalAdvance(channelLabel(skeleton, ch)));
    const int rows = shown + (shown < int(mChannels.size()) ? 1 : 0);
    const QRectF box(area.left() + 6, area.top() + 6, widest + 30, rows * lineHeight + 6);
    QColor background = palette().base().color();
    background.setAlpha(215);
    p.setPen(QPen(palette().mid().color(), 1));
    p.setBrush(background);
    p.drawRect(box);
    for (int k = 0; k < shown; ++k) {
        const int ch = listed[size_t(k)];
        const double y = box.top() + 3 + k * lineHeight;
        const QColor c = channelColour(skeleton, ch);
        const bool dim = mActive >= 0 && ch != mActive;
        p.setPen(QPen(c, 3));
        p.drawLine(QPointF(box.left() + 5, y + lineHeight / 2.0), QPointF(box.left() + 19, y + lineHeight / 2.0));
        QFont f = font();
        f.setBold(ch == mActive);
        p.setFont(f);
        p.setPen(dim ? palette().color(QPalette::PlaceholderText) : palette().text().color());
        p.drawText(QRectF(box.left() + 24, y, widest + 6, lineHeight), Qt::AlignLeft | Qt::AlignVCenter,
                   channelLabel(skeleton, ch));
    }
    p.setFont(font());
    if (shown < int(mChannels.size())) {
        p.setPen(palette().color(QPalette::PlaceholderText));
        p.drawText(QRectF(box.left() + 24, box.top() + 3 + shown * lineHeight, widest + 6, lineHeight),
                   Qt::AlignLeft | Qt::AlignVCenter, tr("+ %1 more").arg(int(mChannels.size()) - shown));
    }
}

void CurveView::mousePressEvent(QMouseEvent* e)
{
    if (e->button() == Qt::MiddleButton || e->button() == Qt::RightButton) {
        mPanFrom = e->position().toPoint();
        return;
    }
    if (e->button() != Qt::LeftButton)
        return;
    const QRectF ruler = rulerArea();
    if (e->position().y() >= ruler.top() && e->position().y() <= ruler.bottom() + 1) {
        mScrubbing = true;
        scrubTo(e->position().x());
        return;
    }
    double best = 9.0;
    mDragging.reset();
    int channel = -1;
    for (const ControlPoint& cp : controlPoints()) {
        const double d = QLineF(toScreen(cp.data), e->position()).length();
        if (d < best) {
            best = d;
            mDragging = cp.handle;
            channel = cp.channel;
        }
    }
    mSelected = mDragging;
    mSelectedChannel = channel;
    ++mDragId; // a new drag: a new undo step
    mDragMovedTime = false;
    const bool locked = mDragging && std::find(mLocked.begin(), mLocked.end(), channel) != mLocked.end();
    if (locked)
        mDragging.reset(); // selected (it can still be bound to a gene), not dragged
    if (mSelected)
        setActiveChannel(channel);
    else
        setActiveChannel(curveAt(e->position(), 6.0));
    emit handleSelected();
    if (locked) // after the selection's own status: the newest text shows
        emit editRefused(tr("%1 is locked: unlock it in the Channels list to move its lattice points")
                             .arg(channelLabel(mDocument->input().skeleton, channel)));
    update();
}

void CurveView::mouseMoveEvent(QMouseEvent* e)
{
    if (mScrubbing) {
        scrubTo(e->position().x());
        return;
    }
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
    const int c = latticeChannelOf(*lattice, mDocument->input().skeleton, mSelectedChannel);
    if (c < 0)
        return;
    const QPointF drawn = toData(e->position());
    const QPointF target(drawn.x(), mapping(mSelectedChannel).toValue(drawn.y()));
    const std::vector<double> attrs = mDocument->space().effectiveAttributes(h.deformer, mDocument->previewGenome());
    const double nominal = lattice->startFrame + (lattice->endFrame - lattice->startFrame) / (lattice->columns - 1) * h.column;
    const double lo = lattice->channels[size_t(c)].minValue, height = lattice->channels[size_t(c)].maxValue - lo;
    const double centre = lo + 0.5 * height, scale = attrs[LatticeDeformer::kScale];
    const double base = std::abs(scale) > 1e-9 ? centre + (target.y() - centre - attrs[LatticeDeformer::kOffset] * height) / scale
                                               : lo + height * double(h.row) / (lattice->rows - 1);
    const int mergeId = mDragId;
    // The undo step says what the drag moved: the point's value, its column's time or both, and
    // which genes' defaults follow (a bound attribute's gene default moves with it).
    const SearchSpace& space = mDocument->space();
    const QString timeName = QStringLiteral("t%1").arg(h.column), pointName = QStringLiteral("p%1_%2").arg(h.column).arg(h.row);
    const std::vector<double>& current = lattice->attributes;
    const double time = target.x() - nominal - attrs[LatticeDeformer::kShift];
    const double value = (base - lo) / height - double(h.row) / (lattice->rows - 1);
    const bool movesTime = std::abs(time - current[size_t(lattice->columnTimeIndex(h.column))]) > 1e-9 || mDragMovedTime;
    mDragMovedTime = movesTime;
    QStringList genes;
    for (const QString& attribute : {timeName, pointName})
        if (const int g = space.findGene(h.deformer, attribute); g >= 0 && (attribute == pointName || movesTime))
            genes << space.genes[size_t(g)].name;
    QString text = movesTime ? tr("Move point %1, %2 of %3 in time and value").arg(h.column).arg(h.row).arg(lattice->name)
                             : tr("Move point %1, %2 of %3 in value").arg(h.column).arg(h.row).arg(lattice->name);
    if (!genes.isEmpty())
        text += tr(" (the default of gene %1)").arg(genes.join(QStringLiteral(", ")));
    mDocument->setAttribute(h.deformer, lattice->columnTimeIndex(h.column), time, mergeId, text);
    mDocument->setAttribute(h.deformer, lattice->pointIndex(h.column, h.row), value, mergeId, text);
}

void CurveView::mouseReleaseEvent(QMouseEvent*)
{
    mDragging.reset();
    mPanFrom.reset();
    mScrubbing = false;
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

} // namespace evo
