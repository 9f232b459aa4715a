#pragma once

// The geometry behind TileView, kept apart from OpenGL so that it can be tested and reused: how
// n equal cells are laid out in a widget, and the orthographic turntable camera every cell shares.

#include <Eigen/Core>
#include <QPoint>
#include <QRect>
#include <QRectF>
#include <QSize>

namespace evo {

// n equal cells in `columns` x `rows`, row by row from the top left. Rects are in the widget's
// logical pixels; cells are `gap` pixels apart and never overlap.
struct TileGrid {
    int count = 0;
    int columns = 0;
    int rows = 0;
    QSize cell;     // every cell's size
    QPoint origin;  // the top left corner of cell 0
    int gap = 0;
    QRect cellRect(int k) const; // empty for k outside [0, count)
    int cellAt(QPoint p) const;  // the cell holding p, -1 none (gaps and the letterbox are none)
};

// The grid of `n` cells (>= 0) inside `area` that makes the content largest: content of aspect
// `contentAspect` (width / height, > 0) is scaled to fit one cell, and the column count (1 ... n)
// is the one whose cells let it be drawn biggest (ties: fewer columns). The cells then share the
// whole area (minus the gaps) equally; the grid is centred in `area`. An empty area or n = 0
// gives an empty grid.
TileGrid tileGrid(int n, const QRect& area, double contentAspect, int gap);

// The extent every cell must show, in scene units (Y up, ground at y = 0), about each
// character's own centre: over all characters, `radius` is the largest horizontal distance of
// any drawn point from its character's vertical centre line (so turning about it never leaves the
// cell), and [bottom, top] the heights drawn.
struct TileExtent {
    double radius = 0.5;
    double bottom = 0.0;
    double top = 1.0;
    double centreHeight() const { return 0.5 * (bottom + top); }
};

// The shared orthographic turntable camera. `yaw` (degrees, about scene +Y) is added to the
// characters' front direction (0 looks at their faces); `pitch` (degrees, > 0 from above) is
// kept within [-89, 89]. `zoom` multiplies the scale that fits the extent in a cell (1 = fit,
// > 0); `pan` moves the picture in the view plane (scene units, x right, y up).
struct TileCamera {
    double yaw = 35.0;
    double pitch = 15.0;
    double zoom = 1.0;
    Eigen::Vector2d pan = Eigen::Vector2d::Zero();
};

// How a cell shows its character: `view` turns tile-local scene coordinates (the character's
// box centre moved to x = z = 0, the ground kept at y = 0) minus the pivot (0, centre height, 0)
// into view axes (x right, y up, z towards the camera); `scale` is logical pixels per scene unit;
// the pivot appears at `centre` (logical pixels, relative to the cell's top left).
struct TileProjection {
    Eigen::Matrix3d view = Eigen::Matrix3d::Identity();
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    double scale = 1.0;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double depth = 1.0; // |view z| of any drawn point stays below this (for the depth range)
    // Where a tile-local scene point is drawn, relative to the cell's top left (y down).
    Eigen::Vector2d toCell(const Eigen::Vector3d& local) const;
};

// The projection for a cell of `cell` size whose drawing area leaves `topBand` and `bottomBand`
// pixels free (label, caption), for characters facing `frontYaw` (degrees about +Y, the yaw that
// looks at their faces). At zoom 1 the extent fits the area at any yaw; the fit depends on the
// pitch (from above, the figure is as tall as its radius is wide), never on the yaw.
TileProjection tileProjection(const TileCamera& camera, const TileExtent& extent, QSize cell, int topBand,
                              int bottomBand, double frontYaw);

// The width / height the extent needs on screen at this pitch (degrees): 2 radius wide, and
// (top - bottom) cos(pitch) + 2 radius |sin(pitch)| high.
double extentAspect(const TileExtent& extent, double pitch);

} // namespace evo
