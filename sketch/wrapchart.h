#pragma once

// The README's picture of a loop's wrap (`motionevo-cli loop --plot`): the frame-to-frame pose
// step of a cycle played twice, before and after closing it, against the clip's own
// 95th-percentile step. Qt Gui only; needs a QGuiApplication for the text, no display.

#include <QImage>
#include <QSize>
#include <QString>

#include <vector>

namespace evo {

struct WrapSeries {
    QString title;             // "Before: frames 100–232 as they are, played twice"
    std::vector<double> steps; // one cycle's steps, the wrap step last (fractions of body height)
};

// Each series drawn twice in a row (the wrap in the middle marked and labelled with its step),
// one panel per series, on a shared scale, with the dashed line of `typicalStep`.
QImage drawWrapChart(const std::vector<WrapSeries>& series, double typicalStep, QSize size = QSize(960, 420));

} // namespace evo
