#pragma once

#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace evo {

// A span of frames the timeline colours, e.g. where the shown individual fails a filter:
// frames first ... last inclusive (clamped to the range), `label` its tooltip.
struct TimelineMark {
    int first = 0;
    int last = 0;
    QColor colour;
    QString label;
};

// A scrubber: frame ticks numbered at a spacing that suits the width (1, 2, 5, 10, 20, 50, 100,
// ... frames), coloured mark spans, and a playhead with the current frame's number. Clicking or
// dragging anywhere on the bar emits scrubbed(); Left / Right step one frame when focused. Frames
// are clip frames (not seconds), 0 ... range - 1.
class TimelineBar : public QWidget {
    Q_OBJECT
public:
    explicit TimelineBar(QWidget* parent = nullptr);

    // `frames` >= 1 (smaller values count as 1); keeps the frame, clamped into the range.
    void setRange(int frames);
    int range() const { return mFrames; }
    // Moves the playhead (fractional frames allowed; clamped to [0, range - 1]); no signal.
    void setFrame(double frame);
    double frame() const { return mFrame; }
    void setMarks(std::vector<TimelineMark> marks);
    const std::vector<TimelineMark>& marks() const { return mMarks; }

    // The frame under a widget x coordinate (clamped, fractional) and the x of a frame.
    double frameAt(double x) const;
    double xOf(double frame) const;
    // The tick spacing (frames) the bar draws numbers at for its current width.
    int tickStep() const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    // The user clicked or dragged to this frame (rounded to a whole frame), or stepped with a key.
    void scrubbed(double frame);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;

private:
    void scrubTo(double x);
    QRectF track() const;

    int mFrames = 1;
    double mFrame = 0.0;
    std::vector<TimelineMark> mMarks;
};

} // namespace evo
