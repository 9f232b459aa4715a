#pragma once

#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QSize>
#include <QString>

#include <memory>
#include <vector>

class QPainter;

namespace evo {

// Display-free 2D drawings of skeleton poses (QPainter, QtGui only): a stick figure of one
// frame, the "animation sketchbook" of the paper's figure 4 (every 4th frame overlaid along the
// path) and a labelled grid of sketches. Works on a QImage with QT_QPA_PLATFORM=offscreen and
// in a command-line tool that has a QGuiApplication (text needs one; figures do not).
//
// The view is a side view: an orthographic projection onto the plane spanned by the scene up
// axis (+Y after sceneAxes(upAxis(skeleton)), so Z-up files stand upright) and the character's
// main travel direction: the principal horizontal direction of the pelvis's path (the root's
// when there is no pelvis), pointing from the first frame towards the last (the way the
// character faces when the path comes back to within a quarter body height). When the pelvis
// travels less than half the body height along it (a walk in place), the direction the
// character faces is used instead: averaged over the clip from its posed hips (else
// shoulders), the rest pose's when that average is undecided, scene +Z without either. So the
// character walks, or faces, to the right.
//
// Bones run joint to child joint and joint to End Site (pass Poses with End Sites, e.g.
// computePoses(clip, true); without them End Site bones are left out). On a humanoid
// (bodyLandmarks() finds a pelvis and a hip) joints of BodyPart::Other (rig helpers such as
// MakeHuman "__" and MASS "*_RIGMESH" joints, but also tails) are skipped and their children
// joined to the nearest drawn ancestor; each hand is one segment from the wrist towards the
// mean of its fingers, at most 0.11 body heights long. The head is a filled circle on the head
// joint's bone (jaw, eyes and tongue are not drawn); without a head joint the highest leaf of
// the rest pose is the head. Limbs on the far side of the body are drawn lighter and beneath.
//
// When `poses` does not fit `skeleton` (jointCount differs or there are no frames) only the
// background (and a sketch's label) is drawn.
struct SketchStyle {
    QColor background = QColor(250, 250, 247); // paper
    QColor ink = QColor(40, 40, 48);
    QColor accent = QColor(224, 138, 60);      // the last pose of a sketch, and every head
    int frameStep = 4;                         // a sketch draws every frameStep-th frame (< 1: 1);
                                               // in the clip's frames, see sketchStep()
    double lineWidth = 0;                      // pixels; 0 = 1.6% of the drawn body height, at least 1
    bool fadeOlder = true;                     // earlier poses of a sketch lighter
    bool groundLine = true;                    // a line at the lowest drawn point of the clip
};

// The frames a sketch draws: 0, step, 2·step, ... below frameCount, so ceil(frameCount / step)
// of them, evenly spaced in time. The last frame is not added when it is off the step: the
// sketch shows timing by spacing, and an extra pose would break it. step < 1 is treated as
// 1; frameCount <= 0 gives none.
std::vector<int> sketchFrames(int frameCount, int step);

// The frameStep that spaces poses in time as every `stepAt30fps`-th frame of a 30 fps clip
// does (the paper's figure 4 is every 4th): round(stepAt30fps / (30 · frameTime)), at least 1.
// `frameTime` is the clip's, in seconds (Motion::frameTime()); 120 fps gives 16, 24 fps 3.
// A non-positive or non-finite frameTime gives stepAt30fps.
int sketchStep(double frameTime, int stepAt30fps = 4);

// Fills `rect` with the background and draws frame `frame` (clamped into the clip) as a stick
// figure filling `rect` less a 5% margin. The scale and the ground line are the same for every
// frame of the clip: the fit is to all frames' extents, horizontally relative to the pelvis
// (so the figure stays centred as it walks) and vertically absolute (so a jump leaves the
// ground line). The ground is the lowest drawn point over the whole clip.
void drawPose(QPainter& p, const QRectF& rect, const Skeleton& skeleton, const Poses& poses, int frame,
              const SketchStyle& style = {});

// Fills `rect` with the background and draws sketchFrames(poses.frameCount, style.frameStep)
// overlaid where they are along the path, oldest first (faded when style.fadeOlder, the last
// one in the accent), at one scale fitted to all of them with the aspect ratio kept, centred
// in `rect` less a 5% margin; the ground line is the clip's lowest drawn point. A non-empty
// `label` is written in ink, elided to fit, in a band at the bottom of `rect` (12% of its
// height, 10 to 28 px) that the drawing keeps clear of.
void drawSketch(QPainter& p, const QRectF& rect, const Skeleton& skeleton, const Poses& poses,
                const SketchStyle& style = {}, const QString& label = {});

// A `size` image (ARGB32 premultiplied) holding drawSketch() / drawPose() of the whole image.
QImage sketchImage(const Skeleton& skeleton, const Poses& poses, QSize size, const SketchStyle& style = {},
                   const QString& label = {});
QImage poseImage(const Skeleton& skeleton, const Poses& poses, int frame, QSize size, const SketchStyle& style = {});

// One cell of a contact sheet. A null skeleton or poses leaves the cell blank but labelled.
struct SketchEntry {
    const Skeleton* skeleton = nullptr;
    std::shared_ptr<const Poses> poses;
    QString label;
    int frameStep = 0; // > 0: this entry's SketchStyle::frameStep (clips of other frame rates)
};

// A grid of drawSketch() cells of `cell` size, `columns` wide (< 1: 1), filled row by row:
// exactly columns·cell.width() by ceil(entries / columns)·cell.height() pixels, with a faint
// rule between cells. A null image when there are no entries or the cell is empty.
QImage contactSheet(const std::vector<SketchEntry>& entries, QSize cell, int columns, const SketchStyle& style = {});

} // namespace evo
