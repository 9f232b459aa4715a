#pragma once

// The two versions a save alternates between in the atomic-save tests (test_atomicsave and
// its helper evo_savehelper build them the same way, so the test knows what a complete file
// holds): version 0 is the previous file, version 1 the new one.

#include "libevo/deform/starterspace.h"
#include "libevo/io/motionformat.h"
#include "libevo/io/projectfile.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace evo::test {

// A long clip (cmu_01_01_long.bvh, its frames played twice: 2 × 2,751 frames × 96 channels)
// so that one save takes long enough to be interrupted at many points.
inline Clip longClip(const QString& bvhPath)
{
    Result<LoadedClip> loaded = readMotionFile(bvhPath);
    if (!loaded)
        return {};
    Clip clip = loaded->clip;
    std::vector<double> values;
    const Motion& m = clip.motion;
    values.reserve(size_t(m.channelCount()) * size_t(m.frameCount()) * 2);
    for (int pass = 0; pass < 2; ++pass)
        for (int f = 0; f < m.frameCount(); ++f)
            for (int c = 0; c < m.channelCount(); ++c)
                values.push_back(m.value(f, c));
    clip.motion = Motion(m.channelCount(), m.frameTime(), std::move(values));
    return clip;
}

// Version 1 moves the root 1 unit along its first channel in every frame.
inline Clip clipVersion(const Clip& clip, int version)
{
    Clip c = clip;
    if (version == 1)
        for (int f = 0; f < c.motion.frameCount(); ++f)
            c.motion.setValue(f, 0, c.motion.value(f, 0) + 1.0);
    return c;
}

// A starter project of the clip; version 1 also differs in its clip and its settings.
inline Project projectVersion(const Clip& clip, int version)
{
    Project p;
    p.input = clipVersion(clip, version);
    p.space = starterSearchSpace(p.input).value();
    EvolutionState::Settings settings;
    settings.ga.populationSize = 10 + version;
    settings.filters = FilterSettings::defaults(p.input);
    p.evolution.settings = settings;
    return p;
}

} // namespace evo::test
