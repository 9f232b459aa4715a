#pragma once

#include "libevo/deform/channelref.h"

#include <QString>
#include <QStringList>

#include <span>
#include <variant>
#include <vector>

namespace evo {

// Every deformer is a plain value with structural settings (which channels, which window)
// and a flat vector `attributes` of bindable numbers in a documented layout; attributeNames()
// gives their names in that order, and the values a new deformer starts with are the
// identity: applying it changes nothing.

// Seed 1: a 2D free-form deformation (Sederberg–Parry, Bernstein basis) of the channels'
// curves over a time window × value box, `columns` × `rows` control points (both ≥ 2;
// columns ≥ 3 for any point to move). Each channel is mapped into the box by its own value
// range [minValue, maxValue]. Time moves by whole columns, kept strictly increasing; the
// window's first and last columns never move in time and have no point offsets of their own,
// so the deformed part joins the frames outside it and a loop over the whole clip still loops.
// "scale" and "offset" act on the whole window alike (on a window shorter than the clip they
// step at its ends). Outside the window nothing changes.
//
// Attributes (units: frames for time, fractions of each channel's box height for values):
//   "scale"      value scale about the box centre (identity 1)
//   "offset"     value offset (identity 0)
//   "shift"      time shift of every inner column (identity 0)
//   "t<i>"       time offset of column i, 0 < i < columns − 1 (identity 0)
//   "p<i>_<j>"   value offset of the point in column i, row j, 0 < i < columns − 1 (identity 0)
struct LatticeChannel {
    ChannelRef ref;
    double minValue = 0.0;
    double maxValue = 1.0;
    bool operator==(const LatticeChannel&) const = default;
};

struct LatticeDeformer {
    QString name;
    std::vector<LatticeChannel> channels;
    double startFrame = 0.0;
    double endFrame = 1.0;
    int columns = 5;
    int rows = 3;
    std::vector<double> attributes;

    // A lattice over the window with identity attributes.
    static LatticeDeformer create(QString name, std::vector<LatticeChannel> channels, double startFrame,
                                  double endFrame, int columns = 5, int rows = 3);
    QStringList attributeNames() const;
    bool operator==(const LatticeDeformer&) const = default;

    // Layout helpers for `attributes`.
    static constexpr int kScale = 0, kOffset = 1, kShift = 2;
    int columnTimeIndex(int column) const { return 3 + (column - 1); }
    int pointIndex(int column, int row) const { return 3 + (columns - 2) + (column - 1) * rows + row; }
    int attributeCount() const { return 3 + (columns - 2) * (1 + rows); }

    // Column times in frames for these attribute values: nominal spacing plus offsets and
    // shift, clamped so that they stay at least a tenth of the nominal spacing apart
    // (a dragged column stops rather than folding time). First and last are the window ends.
    std::vector<double> columnTimes(std::span<const double> attributes) const;
};

// Seed 3: new = pivot + s · (reference − pivot) + o per channel (pivot 0 is the paper's
// s · reference + o; a new deformer pivots about each channel's mean so scaling keeps the
// pose centred). Attributes: "<channel label>.s" (identity 1) and "<channel label>.o"
// (identity 0), for each channel in order.
struct ScaleOffsetChannel {
    ChannelRef ref;
    double pivot = 0.0;
    bool operator==(const ScaleOffsetChannel&) const = default;
};

struct ScaleOffsetDeformer {
    QString name;
    std::vector<ScaleOffsetChannel> channels;
    std::vector<double> attributes;

    static ScaleOffsetDeformer create(QString name, std::vector<ScaleOffsetChannel> channels);
    QStringList attributeNames() const;
    int attributeCount() const { return 2 * int(channels.size()); }
    bool operator==(const ScaleOffsetDeformer&) const = default;
};

// Seed 2: adds to each channel a low-frequency displacement
//   d(t) = a0 + Σ_{k=1..H} a_k cos(2πk t / P) + b_k sin(2πk t / P),  t in frames,
// with P the clip's frame count (so a looping clip keeps looping), except on the joints in
// `maskedJoints`, which are untouched. Then every pin (a channel's value at a frame) is met
// exactly by motion warping: the remaining error at the pins is spread by a smooth
// (Catmull–Rom) curve through them, constant before the first and after the last.
// Attributes per channel, in order: "<label>.a0", "<label>.a1", "<label>.b1", … "<label>.bH"
// (identity 0; channel units).
struct Pin {
    ChannelRef ref;
    int frame = 0;
    double value = 0.0;
    bool operator==(const Pin&) const = default;
};

struct DisplacementDeformer {
    QString name;
    std::vector<ChannelRef> channels;
    int harmonics = 3;
    QStringList maskedJoints;
    std::vector<Pin> pins;
    std::vector<double> attributes;

    static DisplacementDeformer create(QString name, std::vector<ChannelRef> channels, int harmonics = 3);
    QStringList attributeNames() const;
    int coefficientsPerChannel() const { return 1 + 2 * harmonics; }
    int attributeCount() const { return int(channels.size()) * coefficientsPerChannel(); }
    bool operator==(const DisplacementDeformer&) const = default;
};

// The tempo of the whole clip: the phenotype plays its frames `tempo` times as fast, i.e. its
// frame time is the input's divided by "tempo" (identity 1; 1.25 = 125 %, frames 25 % shorter).
// Every frame keeps its pose, so the frame count stays and a looping clip keeps looping; it
// deforms no channel but moves every joint in time (a joint mask freezes it whenever any joint
// is frozen). Several tempo deformers multiply. Attributes: "tempo" (> 0).
struct TempoDeformer {
    QString name;
    std::vector<double> attributes{1.0};

    static TempoDeformer create(QString name);
    QStringList attributeNames() const { return {QStringLiteral("tempo")}; }
    int attributeCount() const { return 1; }
    bool operator==(const TempoDeformer&) const = default;
};

// Left and right swapped (libevo/motion/mirror.h): the whole motion mirrored across the body's
// up-forward plane, each joint taking its counterpart's motion, when "mirror" is at least 0.5
// (a boolean gene: 0 as it is, 1 mirrored). Applied after every other deformer, whatever its
// place in the list; several mirror deformers that are on cancel in pairs. It deforms no
// channel of its own but moves every joint (a joint mask freezes it whenever any joint is
// frozen). Needs a body with sides (a biped or a quadruped). Attributes: "mirror".
struct MirrorDeformer {
    QString name;
    std::vector<double> attributes{0.0};

    static MirrorDeformer create(QString name);
    QStringList attributeNames() const { return {QStringLiteral("mirror")}; }
    int attributeCount() const { return 1; }
    bool on(double value) const { return value >= 0.5; }
    bool operator==(const MirrorDeformer&) const = default;
};

using Deformer = std::variant<LatticeDeformer, ScaleOffsetDeformer, DisplacementDeformer, TempoDeformer, MirrorDeformer>;

QString deformerName(const Deformer& d);
QString deformerKind(const Deformer& d); // "lattice", "scaleOffset", "displacement", "tempo", "mirror"
QStringList attributeNames(const Deformer& d);
const std::vector<double>& attributeValues(const Deformer& d);
std::vector<double>& attributeValues(Deformer& d);
// Every channel the deformer reads and writes (none for a tempo deformer).
std::vector<ChannelRef> deformerChannels(const Deformer& d);

} // namespace evo
