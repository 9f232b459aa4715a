#pragma once

#include "libevo/core/error.h"
#include "libevo/motion/signedaxis.h"
#include "libevo/motion/skeleton.h"

#include <QString>

#include <optional>

#include <span>
#include <utility>
#include <vector>

namespace evo {

// Sampled channel values: frameCount() rows of channelCount() values each, in the
// skeleton's channel order (positions in file units, rotations in degrees).
// `frameTime` is the time between frames in seconds (> 0).
class Motion {
public:
    Motion() = default;
    // frameCount frames of zeros.
    Motion(int channelCount, int frameCount, double frameTime);
    // Takes the values, frame-major; their count must be a multiple of channelCount (> 0).
    Motion(int channelCount, double frameTime, std::vector<double> values);

    int channelCount() const { return mChannelCount; }
    int frameCount() const { return mChannelCount == 0 ? mFrames : static_cast<int>(mValues.size()) / mChannelCount; }
    double frameTime() const { return mFrameTime; }
    void setFrameTime(double seconds) { mFrameTime = seconds; }
    double duration() const { return mFrameTime * std::max(0, frameCount() - 1); }

    double value(int frame, int channel) const { return mValues[index(frame, channel)]; }
    void setValue(int frame, int channel, double v) { mValues[index(frame, channel)] = v; }
    std::span<const double> frame(int f) const { return {mValues.data() + index(f, 0), size_t(mChannelCount)}; }
    std::span<double> frame(int f) { return {mValues.data() + index(f, 0), size_t(mChannelCount)}; }
    const std::vector<double>& values() const { return mValues; }
    std::vector<double>& values() { return mValues; }

    // Same layout, frame time and values (however each was constructed).
    bool operator==(const Motion& o) const
    {
        return mChannelCount == o.mChannelCount && frameCount() == o.frameCount() && mFrameTime == o.mFrameTime
               && mValues == o.mValues;
    }

private:
    size_t index(int frame, int channel) const { return size_t(frame) * size_t(mChannelCount) + size_t(channel); }

    int mChannelCount = 0;
    int mFrames = 0; // only meaningful when there are no channels
    double mFrameTime = 1.0 / 30.0;
    std::vector<double> mValues;
};

// A skeleton with its motion: what a motion file holds.
// One foot's ground contacts on a clip's own frames: whole-frame spans [first, last], 0-based,
// ascending and disjoint. `foot` names the foot by its body role ("leftFoot", "rightFoot",
// "leftHindFoot", …), never by a joint name.
struct FootContacts {
    QString foot;
    std::vector<std::pair<int, int>> spans;
    bool operator==(const FootContacts&) const = default;
};

struct Clip {
    QString name; // the take / animation name, or the file's base name
    Skeleton skeleton;
    Motion motion;
    // Metres per file unit when the file says (FBX unit scale, glTF's metres), else 0. Writers
    // declare it (FBX UnitScaleFactor; glTF is written in metres).
    double metresPerUnit = 0.0;
    // The axes the numbers are in when an export profile put them there; writers declare them
    // (FBX GlobalSettings; glTF turns them to its own +Y up, +Z front). Unset: as read, and
    // writers keep the numbers as they are.
    std::optional<ClipAxes> axes;
    // Where the feet are planted (FootLock's spans, on this clip's frames) when known; writers
    // that can carry them do (glTF: the animation's extras; FBX: a user property per foot on
    // the armature node), the others leave them out. Readers leave it empty.
    std::vector<FootContacts> contacts;

    // Skeleton::validate() plus: at least one channel, channel counts agree, at least one
    // frame, frame time > 0 and finite, every value finite.
    Status validate() const;

    bool operator==(const Clip&) const = default;
};

} // namespace evo
