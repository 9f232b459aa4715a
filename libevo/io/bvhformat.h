#pragma once

#include "libevo/io/motionformat.h"

#include <QByteArray>

namespace evo {

// Biovision Hierarchy, our own reader and writer (Assimp's importer converts Euler channels
// to quaternions and loses the rotation order; Assimp cannot write BVH).
class BvhFormat final : public MotionFormat {
public:
    QString name() const override { return QStringLiteral("BVH"); }
    QString description() const override { return QStringLiteral("BVH — same skeleton and channels as the input"); }
    QStringList extensions() const override { return {QStringLiteral("bvh")}; }
    bool canWrite() const override { return true; }
    Result<LoadedClip> read(QIODevice& device, const ReadOptions& options) const override;
    Status write(QIODevice& device, const Clip& clip, const QString& fileName) const override;
};

// Parses BVH text. Tolerates CR, LF and CRLF line ends (mixed too), tabs, trailing spaces,
// a missing final newline, keyword case, any channel order and 0–6 channels on any joint,
// and extra motion rows (a warning; the Frames header wins). Errors name the line.
Result<LoadedClip> readBvh(const QByteArray& text, const QString& fileName);

// Whether a joint name reads back unchanged from BVH: one line, no braces, no blanks around.
bool isWritableBvhName(const QString& name);

// BVH text for a valid clip whose joint names are all writable: the skeleton's joint order, channel order and rotation
// orders, values in shortest round-trip form (a read-back is exact).
QByteArray writeBvh(const Clip& clip);

} // namespace evo
