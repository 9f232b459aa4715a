#pragma once

#include "libevo/io/motionformat.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <gtest/gtest.h>

#include <ostream>
#include <string>

// GoogleTest prints QStrings as text, not bytes (found by argument-dependent lookup).
inline void PrintTo(const QString& s, std::ostream* os)
{
    *os << '"' << s.toStdString() << '"';
}

#include <vector>

namespace evo::test {

// Path of a file in ../shared/motions.
QString sharedMotion(const QString& name);
// `path` itself when it is absolute, else the shared motion of that name.
QString motionPath(const QString& path);
// Every shared file with one of these extensions (e.g. {"bvh"}), sorted by name.
QStringList sharedMotions(const QStringList& extensions);

// The bytes of a file; empty when it cannot be read.
QByteArray fileContents(const QString& path);

// The JSON chunk of a GLB file's bytes (its 12-byte header, the chunk's length and type, then
// the text); empty when there is none.
QJsonObject glbJson(const QByteArray& glb);

// Reads a motion file and fails the current test (returning an empty clip) when it cannot.
LoadedClip loadOrFail(const QString& path, const QString& take = {});

// One clip a parameterised test runs on: `path` is a shared motion's name or an absolute
// path, `take` empty for the first animation; `label` names the test case.
struct ClipInput {
    const char* label;
    const char* path;
    const char* take;
};
// GoogleTest prints the label, not the struct's bytes.
inline void PrintTo(const ClipInput& input, std::ostream* os) { *os << input.label; }
// Every clip in ../shared/motions, each take of a file with several (the Fox's three), for the
// table-driven tests that run an engine feature over all real clips.
const std::vector<ClipInput>& sharedClipInputs();
// loadOrFail() of the input's clip.
Clip loadInput(const ClipInput& input);
// Test case names from the parameter's label.
template <typename Param>
std::string labelName(const ::testing::TestParamInfo<Param>& info)
{
    return info.param.label;
}

// Largest distance between corresponding world joint positions of two clips with the same
// joint count and frame count (infinity when they differ in shape).
double maxPositionDifference(const Clip& a, const Clip& b);

} // namespace evo::test
