// Engine profiles read back by Blender (issue 15 item 3): a person written for Blender or for
// Unreal, as FBX or GLB, stands 1.4–2.1 m tall on its feet in Blender, both profiles within
// 1 % of each other, walking the way it faces; the Fox keeps an animal's size.

#include "libevo/io/exportprofile.h"
#include "libevo/motion/bodyroles.h"

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

using namespace evo;

namespace {

struct Case {
    const char* label;
    const char* path;
    const char* take;
    double lowest, highest; // metres Blender must see
};

const Case kCases[] = {
    {"cmu_02_01_walk", "cmu_02_01_walk.bvh", "", 1.4, 2.1},
    {"cmu_07_01_walk_blender", "cmu_07_01_walk_blender.fbx", "", 1.4, 2.1},
    {"khronos_fox_Walk", "khronos_fox.glb", "Walk", 0.3, 1.0},
};

void PrintTo(const Case& c, std::ostream* os)
{
    *os << c.label;
}

class ProfileInterop : public ::testing::TestWithParam<Case> {};

// What Blender shows, in the dump's Y-up coordinates (Blender's x, z, -y): the body's height
// (the largest extent along Y over the frames of the bones' heads, End Site bones included, so
// a little more than the standing height the profile sizes by) and the hips' path.
struct Seen {
    double height = 0.0;
    Eigen::Vector3d travel = Eigen::Vector3d::Zero(); // hips, first frame to last
    double feetBelowHead = 0.0;                       // head's Y minus the lower foot's Y, frame 0
};

// `addedRoot`: joint 0 is the profile's root bone, not part of the body, and not measured.
Result<Seen> seenByBlender(const QString& path, const Clip& clip, const BodyRoles& roles, bool addedRoot)
{
    auto scene = test::blenderRead(path, 1.0 / clip.motion.frameTime());
    if (!scene)
        return scene.error();
    if (scene->armatures.size() != 1)
        return Error{path, 0, QStringLiteral("%1 armatures").arg(scene->armatures.size())};
    const test::BlenderArmature& armature = scene->armatures[0];
    auto bones = test::matchBones(armature, clip.skeleton);
    if (!bones)
        return bones.error();
    auto boneOf = [&](int joint) {
        for (size_t b = 0; b < bones.value().size(); ++b) {
            if (bones.value()[b].joint == joint && !bones.value()[b].endSite)
                return int(b);
        }
        return -1;
    };
    Seen seen;
    for (const auto& frame : armature.positions) {
        double low = std::numeric_limits<double>::infinity(), high = -low;
        for (size_t b = 0; b < frame.size(); ++b) {
            if (addedRoot && bones.value()[b].joint == 0)
                continue;
            low = std::min(low, frame[b].y());
            high = std::max(high, frame[b].y());
        }
        seen.height = std::max(seen.height, high - low);
    }
    const int hips = boneOf(roles.pelvis >= 0 ? roles.pelvis : 0);
    if (hips >= 0)
        seen.travel = armature.positions.back()[size_t(hips)] - armature.positions.front()[size_t(hips)];
    const int head = boneOf(roles.head);
    const int foot0 = boneOf(roles.legs[0].foot), foot1 = boneOf(roles.legs[1].foot);
    if (head >= 0 && foot0 >= 0 && foot1 >= 0) {
        const auto& f = armature.positions.front();
        seen.feetBelowHead = f[size_t(head)].y() - std::min(f[size_t(foot0)].y(), f[size_t(foot1)].y());
    }
    return seen;
}

} // namespace

TEST_P(ProfileInterop, BlenderSeesTheCharacterAtItsSizeOnItsFeet)
{
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it)";
    const Case& c = GetParam();
    const Clip clip = test::loadInput({c.label, c.path, c.take});
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    double heights[2][2] = {};
    for (int format = 0; format < 2; ++format) {
        const char* suffix = format == 0 ? "fbx" : "glb";
        for (int which = 0; which < 2; ++which) {
            const char* name = which == 0 ? "blender" : "unreal";
            SCOPED_TRACE(std::string(name) + " " + suffix);
            const auto plan = planProfile(clip, findExportProfile(QString::fromLatin1(name)).value());
            ASSERT_TRUE(plan.ok()) << plan.error().toString().toStdString();
            const auto out = applyProfile(clip, plan.value());
            ASSERT_TRUE(out.ok()) << out.error().toString().toStdString();
            const QString path = dir.filePath(QStringLiteral("%1_%2.%3").arg(QLatin1String(c.label), QLatin1String(name), QLatin1String(suffix)));
            const Status written = writeMotionFile(path, out.value());
            ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();
            const BodyRoles roles = findBodyRoles(out.value());
            const bool addedRoot = out->skeleton.jointCount() > clip.skeleton.jointCount();
            const auto seen = seenByBlender(path, out.value(), roles, addedRoot);
            ASSERT_TRUE(seen.ok()) << seen.error().toString().toStdString();
            heights[format][which] = seen->height;
            std::printf("[ measured ] %s %s %s: Blender sees %.3f m (%s)\n", c.label, name, suffix, seen->height,
                        qUtf8Printable(plan->size.note.isEmpty() ? QStringLiteral("file units") : plan->size.note));
            EXPECT_GE(seen->height, c.lowest);
            EXPECT_LE(seen->height, c.highest);
            if (roles.isBiped()) {
                // Feet at the bottom: Blender's up is the body's up.
                EXPECT_GT(seen->feetBelowHead, 0.7 * seen->height);
                // Both importers turn the file's declared axes into Blender's own: the walk goes
                // the way the character faces, Blender's -Y (the dump's +Z), by more than a body
                // height, with little sideways.
                EXPECT_GT(seen->travel.z(), seen->height) << seen->travel.transpose();
                EXPECT_LT(std::abs(seen->travel.x()), 0.25 * seen->travel.z()) << seen->travel.transpose();
            }
        }
        EXPECT_NEAR(heights[format][1], heights[format][0], 0.01 * heights[format][0]);
    }
    EXPECT_NEAR(heights[1][0], heights[0][0], 0.01 * heights[0][0]);
}

INSTANTIATE_TEST_SUITE_P(SharedClips, ProfileInterop, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.label); });
