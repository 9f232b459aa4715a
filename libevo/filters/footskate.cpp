#include "libevo/filters/footskate.h"

#include <algorithm>
#include <cmath>

namespace evo {

// Contact detection uses the balance defaults (the same body-height-relative thresholds). The
// tolerance, kSkateToleranceCm, is a speed: cm of sliding beyond the input's per second of clip
// (both feet together), so it means the same for any clip length and frame rate; the input
// itself scores 0.
FootSkateSettings defaultFootSkateSettings(const Skeleton& skeleton, double frameTime, int frameCount)
{
    const BalanceSettings balance = defaultBalanceSettings(skeleton, frameTime, frameCount);
    FootSkateSettings s;
    s.upAxis = balance.upAxis;
    s.contactHeight = balance.contactHeight;
    s.contactSpeed = balance.contactSpeed;
    s.maxSoleOffset = balance.maxSoleOffset;
    s.tolerance = kSkateToleranceCm;
    return s;
}

FootSkateResult evaluateFootSkate(const Skeleton& skeleton, const Motion& motion, const Poses& poses,
                                  const FootSkateSettings& settings, const std::vector<double>& reference)
{
    if (!settings.enabled)
        return {};
    return evaluateFootSkate(detectContacts(skeleton, poses, motion.frameTime(), settings.contactSettings()),
                             motion, poses, settings, FootSkateReference{reference, centimetresPerUnit(skeleton)});
}

FootSkateResult evaluateFootSkate(const GroundContacts& contacts, const Motion& motion, const Poses& poses,
                                  const FootSkateSettings& settings, const FootSkateReference& reference)
{
    FootSkateResult result;
    if (!settings.enabled)
        return result;
    const FootPoints& points = contacts.points;
    const int up = settings.upAxis;
    // Displacements over about 1/30 s (k frames) and divided by k: mocap jitter in a planted
    // foot would otherwise add up with the frame rate; a steady slide counts the same at any.
    const int k = std::max(1, int(std::lround((1.0 / 30.0) / motion.frameTime())));
    const int frames = poses.frameCount;
    result.slide.assign(size_t(frames) * kFeet, 0.0);
    // Planted points: the motion's own contacts, and where the input has a point planted, that
    // point whenever it is at most contactHeight above the ground, however fast it moves (a
    // foot sliding faster than contactSpeed where the input stands is skating all the more).
    // Flat, frame after frame (two allocations, not one per frame): frame f's points are
    // plantedPoints[plantedStart[f] .. plantedStart[f + 1]).
    std::vector<int> plantedPoints, plantedStart(size_t(frames) + 1, 0);
    plantedPoints.reserve(size_t(frames) * points.ids.size()); // at most every point in every frame
    const int plantedFrames = reference.planted ? int(reference.planted->size()) : 0;
    for (int f = 0; f < frames; ++f) {
        const std::vector<int>& own = contacts.frames[size_t(f)];
        plantedPoints.insert(plantedPoints.end(), own.begin(), own.end());
        if (plantedFrames > 0) {
            for (const int i : (*reference.planted)[size_t(referenceFrame(f, frames, plantedFrames))]) {
                if (size_t(i) < points.ids.size() && contacts.sole(f, size_t(i))[up] - contacts.groundLevel <= settings.contactHeight
                    && std::find(own.begin(), own.end(), i) == own.end())
                    plantedPoints.push_back(i);
            }
        }
        plantedStart[size_t(f) + 1] = int(plantedPoints.size());
    }
    auto planted = [&](int f) {
        return std::span<const int>(plantedPoints.data() + plantedStart[size_t(f)],
                                    size_t(plantedStart[size_t(f) + 1] - plantedStart[size_t(f)]));
    };
    for (int f = k; f < frames; ++f) {
        const std::span<const int> before = planted(f - k);
        const std::span<const int> now = planted(f);
        for (int foot = 0; foot < kFeet; ++foot) {
            const Side side = foot == 0 ? Side::Left : foot == 1 ? Side::Right : Side::None;
            double least = INFINITY;
            for (const int i : now) {
                if (points.sides[size_t(i)] != side || std::find(before.begin(), before.end(), i) == before.end())
                    continue;
                least = std::min(least, (groundPlane(contacts.sole(f, size_t(i)), up)
                                         - groundPlane(contacts.sole(f - k, size_t(i)), up)).norm());
            }
            if (std::isfinite(least)) {
                result.slide[size_t(f) * kFeet + size_t(foot)] = least / k;
                ++result.steps;
            }
        }
    }

    // Judged against the input: only the slide beyond the input's own counts.
    result.addedSlide.assign(size_t(frames), 0.0);
    const int inputFrames = int(reference.slide.size() / kFeet);
    double sum = 0.0;
    for (int f = 0; f < frames; ++f) {
        const int r = referenceFrame(f, frames, inputFrames);
        double added = 0.0;
        for (int foot = 0; foot < kFeet; ++foot) {
            const double own = r >= 0 ? reference.slide[size_t(r) * kFeet + size_t(foot)] : 0.0;
            added += std::max(0.0, result.slide[size_t(f) * kFeet + size_t(foot)] - own);
        }
        result.addedSlide[size_t(f)] = added * reference.cmPerUnit;
        sum += result.addedSlide[size_t(f)];
    }
    const double duration = frames * motion.frameTime();
    result.skate = duration > 0.0 ? sum / duration : 0.0;
    result.pass = result.skate <= settings.tolerance;
    return result;
}

} // namespace evo
