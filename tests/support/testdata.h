#pragma once

#include "libevo/io/motionformat.h"

#include <QString>
#include <QStringList>

#include <ostream>

// GoogleTest prints QStrings as text, not bytes (found by argument-dependent lookup).
inline void PrintTo(const QString& s, std::ostream* os)
{
    *os << '"' << s.toStdString() << '"';
}

namespace evo::test {

// Path of a file in ../shared/motions.
QString sharedMotion(const QString& name);
// `path` itself when it is absolute, else the shared motion of that name.
QString motionPath(const QString& path);
// Every shared file with one of these extensions (e.g. {"bvh"}), sorted by name.
QStringList sharedMotions(const QStringList& extensions);

// Reads a motion file and fails the current test (returning an empty clip) when it cannot.
LoadedClip loadOrFail(const QString& path, const QString& take = {});

// Largest distance between corresponding world joint positions of two clips with the same
// joint count and frame count (infinity when they differ in shape).
double maxPositionDifference(const Clip& a, const Clip& b);

} // namespace evo::test
