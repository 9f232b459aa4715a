#pragma once

#include "libevo/deform/deformers.h"

#include <QPointF>
#include <QRectF>
#include <QWidget>

#include <optional>
#include <vector>

class QAction;
class QToolButton;

namespace evo {

class Document;

// The meta-designer's graph editor: the selected channels over time (frames on x, value on y in
// degrees or the file's units), each in its fixed colour (channelColour(): by joint and axis,
// never by its place in the selection), the input faint and the deformed curve bold, drawn as
// their Bézier segments; the active curve's keys once a frame is wider than 12 px, and their
// tangent handles from 36 px. The curves are the ChannelCurve through each frame's value
// (ChannelCurve::fromSamples, what the deformers read), so between frames they show that
// curve's shape. A legend names the curves; hovering one names it in a tooltip; clicking one
// makes it the active curve (highlighted, the others dimmed). Below the plot a time ruler in
// frames shows the playhead's frame; clicking or dragging on it scrubs.
//
// Every lattice that deforms a selected channel is drawn, one box per selected channel it
// covers: the active one's (the lattice of the selected control point, else the first one on the
// active curve) solid and editable, the others faint (clicking one of their points makes it
// active). Points bound to genes carry the gene's name. Drag a control point to move it in time
// (its column) and value; the lattice keeps time monotonic. A drag is one undo step.
//
// Wheel zooms (Ctrl: values only), middle or right drag pans. Actions (shortcuts while the view
// or a child has focus): Frame All (Home), Frame Selected (F), Normalize (Ctrl+Shift+N: each
// curve scaled to its own -1…1 so small channels read beside large ones).
class CurveView : public QWidget {
    Q_OBJECT
public:
    explicit CurveView(Document* document, QWidget* parent = nullptr);

    void setChannels(const std::vector<int>& channels); // frame channel indices
    // The channels drawn: those set, less the hidden ones, and only the solo ones when any is.
    const std::vector<int>& channels() const { return mChannels; }
    // The channel list's switches (ChannelTree): hidden channels are not drawn, solo ones are
    // drawn alone, locked ones are drawn but their lattice points cannot be dragged (a press on
    // one says so through editRefused).
    void setChannelStates(const std::vector<int>& hidden, const std::vector<int>& solo, const std::vector<int>& locked);
    void setPlayhead(double frame); // in frames
    double playhead() const { return mPlayhead; }
    void frameAll();
    // Frames the selected control point's lattice, else the active curve, else everything.
    void frameSelected();

    // The highlighted curve (a frame channel index among channels()), or -1 for none.
    int activeChannel() const { return mActive; }
    void setActiveChannel(int channel);

    // Each curve scaled to its own range (input and deformed together) mapped onto -1…1.
    bool isNormalized() const { return mNormalized; }
    void setNormalized(bool normalized);

    QAction* frameAllAction() const { return mFrameAll; }
    QAction* frameSelectedAction() const { return mFrameSelected; }
    QAction* normalizeAction() const { return mNormalize; }

    // The control point last clicked: its lattice and attribute (value offset, or the column's
    // time offset when `time`), for binding it to a gene.
    struct Handle {
        int deformer = -1;
        int column = 0, row = 0;
        bool operator==(const Handle&) const = default;
    };
    std::optional<Handle> selectedHandle() const { return mSelected; }
    // While a control point is dragged: what the drag changes, shown beside the point — the
    // defaults of the genes bound to it, with their values in their units ("leftThigh.bend
    // default 3.5°"), or that it moves the lattice itself when no gene is bound. Empty when no
    // drag is under way.
    QString dragHint() const;
    // Where a control point is drawn, in widget pixels (nullopt when it is not shown); for a
    // lattice over several selected channels, its box on the active curve (else the first).
    std::optional<QPointF> handlePosition(const Handle& handle) const;
    // The lattices drawn (deformer indices, ascending).
    std::vector<int> drawnLattices() const;

    // Where the deformed curve of `channel` (one of channels()) is drawn at a whole frame, in
    // widget pixels; the input's when there is no preview.
    QPointF curvePoint(int channel, int frame) const;
    // The plot (curves and lattices) and the time ruler under it, in widget pixels.
    QRectF plotArea() const;
    QRectF rulerArea() const;
    // The frame under widget x (not rounded).
    double frameAt(double x) const;

    QSize sizeHint() const override { return {900, 500}; }

signals:
    void handleSelected();
    // The user clicked or dragged on the time ruler: the whole frame under the mouse, within
    // the clip. The view moves its own playhead; the window should move the clip's.
    void scrubbed(double frame);
    void activeChannelChanged(int channel);
    void editRefused(const QString& why);

protected:
    bool event(QEvent*) override;
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseReleaseEvent(QMouseEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void resizeEvent(QResizeEvent*) override;

private:
    struct ControlPoint {
        Handle handle;
        int channel = -1;        // frame channel of the box
        int latticeChannel = -1; // index into the lattice's channels
        QPointF data;            // (frame, value as drawn)
    };
    // Value → drawn y (identity unless normalized).
    struct Mapping {
        double lo = 0.0, scale = 1.0; // drawn = (v - lo) * scale - (normalized ? 1 : 0)
        bool normalized = false;
        double toView(double v) const { return normalized ? (v - lo) * scale - 1.0 : v; }
        double toValue(double y) const { return normalized ? (y + 1.0) / scale + lo : y; }
    };
    Mapping mapping(int channel) const;
    std::vector<ControlPoint> controlPoints() const;
    int activeLattice() const;
    int curveAt(QPointF screen, double tolerance) const;
    void scrubTo(double x);
    QPointF toScreen(QPointF data) const;
    QPointF toData(QPointF screen) const;
    void frameRange(double x0, double x1, double lo, double hi);
    void paintLattices(class QPainter& p) const;
    void paintDragHint(class QPainter& p) const;
    void paintAxes(class QPainter& p, double stepX, double stepY) const;
    void paintLegend(class QPainter& p) const;

    Document* mDocument;
    std::vector<int> mChannels;
    int mActive = -1;
    bool mNormalized = false;
    double mPlayhead = 0.0;
    QRectF mView{0, -1, 1, 2}; // visible data: x = frames, y = values (y up)
    std::optional<Handle> mSelected;
    int mSelectedChannel = -1; // the box the selected point was picked on
    std::optional<Handle> mDragging;
    std::vector<int> mSet;                    // the channels asked for (setChannels)
    std::vector<int> mHidden, mSolo, mLocked; // the channel list's switches
    void applyChannelStates();
    std::optional<QPoint> mPanFrom;
    bool mScrubbing = false;
    int mDragId = 0;
    bool mDragMovedTime = false; // this drag has moved its column's time
    QAction* mFrameAll = nullptr;
    QAction* mFrameSelected = nullptr;
    QAction* mNormalize = nullptr;
    QToolButton* mNormalizeButton = nullptr;
};

} // namespace evo
