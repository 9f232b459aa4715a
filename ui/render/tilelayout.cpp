#include "ui/render/tilelayout.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace evo {

namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

// Half the extent's drawn height about its centre at this pitch, scene units.
double halfHeight(const TileExtent& e, double pitchDegrees)
{
    const double p = radians(pitchDegrees);
    return 0.5 * (e.top - e.bottom) * std::abs(std::cos(p)) + e.radius * std::abs(std::sin(p));
}

} // namespace

QRect TileGrid::cellRect(int k) const
{
    if (k < 0 || k >= count || columns <= 0)
        return {};
    const int c = k % columns;
    const int r = k / columns;
    return QRect(origin.x() + c * (cell.width() + gap), origin.y() + r * (cell.height() + gap), cell.width(),
                 cell.height());
}

int TileGrid::cellAt(QPoint p) const
{
    if (count <= 0 || cell.isEmpty())
        return -1;
    const int x = p.x() - origin.x();
    const int y = p.y() - origin.y();
    if (x < 0 || y < 0)
        return -1;
    const int c = x / (cell.width() + gap);
    const int r = y / (cell.height() + gap);
    if (c >= columns || r >= rows || x - c * (cell.width() + gap) >= cell.width()
        || y - r * (cell.height() + gap) >= cell.height())
        return -1;
    const int k = r * columns + c;
    return k < count ? k : -1;
}

TileGrid tileGrid(int n, const QRect& area, double contentAspect, int gap)
{
    TileGrid grid;
    if (n <= 0 || area.width() <= 0 || area.height() <= 0)
        return grid;
    if (!(contentAspect > 0) || !std::isfinite(contentAspect))
        contentAspect = 1.0;
    gap = std::max(0, gap);
    double best = -1.0;
    int bestColumns = 1;
    for (int columns = 1; columns <= n; ++columns) {
        const int rows = (n + columns - 1) / columns;
        const double w = double(area.width() - (columns - 1) * gap) / columns;
        const double h = double(area.height() - (rows - 1) * gap) / rows;
        if (w < 1 || h < 1)
            continue;
        const double size = std::min(w / contentAspect, h); // the content's height when fitted
        if (size > best * (1.0 + 1e-9)) {
            best = size;
            bestColumns = columns;
        }
    }
    grid.count = n;
    grid.columns = bestColumns;
    grid.rows = (n + bestColumns - 1) / bestColumns;
    grid.gap = gap;
    const int w = std::max(1, (area.width() - (grid.columns - 1) * gap) / grid.columns);
    const int h = std::max(1, (area.height() - (grid.rows - 1) * gap) / grid.rows);
    grid.cell = QSize(w, h);
    const int usedW = grid.columns * w + (grid.columns - 1) * gap;
    const int usedH = grid.rows * h + (grid.rows - 1) * gap;
    grid.origin = QPoint(area.x() + (area.width() - usedW) / 2, area.y() + (area.height() - usedH) / 2);
    return grid;
}

double extentAspect(const TileExtent& extent, double pitch)
{
    return 2.0 * extent.radius / std::max(1e-9, 2.0 * halfHeight(extent, pitch));
}

Eigen::Vector2d TileProjection::toCell(const Eigen::Vector3d& local) const
{
    const Eigen::Vector3d v = view * (local - pivot);
    return {centre.x() + scale * v.x(), centre.y() - scale * v.y()};
}

TileProjection tileProjection(const TileCamera& camera, const TileExtent& extent, QSize cell, int topBand,
                              int bottomBand, double frontYaw)
{
    TileProjection p;
    const double pitch = std::clamp(camera.pitch, -89.0, 89.0);
    const double yaw = radians(frontYaw + camera.yaw);
    // The camera sits at (sin yaw cos pitch, sin pitch, cos yaw cos pitch) from the pivot.
    p.view = (Eigen::AngleAxisd(radians(pitch), Eigen::Vector3d::UnitX())
              * Eigen::AngleAxisd(-yaw, Eigen::Vector3d::UnitY()))
                 .toRotationMatrix();
    p.pivot = Eigen::Vector3d(0, extent.centreHeight(), 0);
    const double areaW = std::max(1.0, double(cell.width()) * 0.94);
    const double areaH = std::max(1.0, double(cell.height() - topBand - bottomBand) * 0.96);
    const double fit = std::min(areaW / (2.0 * std::max(1e-9, extent.radius)),
                                areaH / (2.0 * std::max(1e-9, halfHeight(extent, pitch))));
    p.scale = fit * std::max(1e-6, camera.zoom);
    p.centre = Eigen::Vector2d(0.5 * cell.width() + camera.pan.x() * p.scale,
                               topBand + 0.5 * (cell.height() - topBand - bottomBand) - camera.pan.y() * p.scale);
    const double half = 0.5 * (extent.top - extent.bottom);
    p.depth = 1.5 * std::sqrt(extent.radius * extent.radius + half * half) + 1e-6;
    return p;
}

} // namespace evo
