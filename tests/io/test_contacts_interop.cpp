// Foot contacts go out with the motion (issue 15 item 2), on every shared clip the lock applies
// to: amplify's manifest gives each variant the spans FootLock held (the input's foot contacts,
// found here independently, on the variant's own timed frames); the GLB carries the same as its
// animation's extras; our FBX reader folds the armature node that carries them away; and
// Blender reads the FBX's user properties as the armature's custom properties, "contacts_<foot>",
// with the same spans.

#include "libevo/evolve/amplify.h"
#include "libevo/evolve/footlock.h"
#include "libevo/deform/starterspace.h"
#include "libevo/io/amplifyfolder.h"
#include "libevo/io/contactsjson.h"

#include "tests/support/blender.h"
#include "tests/support/testdata.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>
#include <algorithm>
#include <cstring>

using namespace evo;

namespace {

// The input's contacts as measured 2026-12-18 (FootLock::prepare): how many feet it locks, and
// for one foot its span count and first span. The Fox's left feet are never found on the
// ground (they stand 8 units above its right ones in the file), so they have no spans.
struct ContactRow {
    const char* label;
    int feet;
    const char* foot;
    int spans;
    int first, last;
};
const ContactRow kRows[] = {
    {"cmu_02_01_walk", 2, "leftFoot", 3, 0, 95},
    {"cmu_01_01_long", 2, "leftFoot", 14, 0, 229},
    {"mass_walk", 2, "rightFoot", 1, 35, 131},
    {"mass_run", 2, "rightFoot", 1, 29, 50},
    {"makehuman_walk1", 2, "leftFoot", 1, 6, 10},
    {"makehuman_zombieWalk1", 2, "leftFoot", 2, 0, 23},
    {"cmu_07_01_walk_blender", 2, "rightFoot", 6, 0, 78},
    {"kenney_character", 2, "rightFoot", 2, 0, 0},
    {"assimp_skeleton", 0, "", 0, 0, 0},
    {"fox_survey", 4, "rightHindFoot", 1, 0, 82},
    {"fox_walk", 4, "rightForeFoot", 1, 0, 17},
    {"fox_run", 4, "rightForeFoot", 1, 16, 19},
};

const ContactRow* rowFor(const char* label)
{
    for (const ContactRow& r : kRows)
        if (std::strcmp(r.label, label) == 0)
            return &r;
    return nullptr;
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject jsonObject(const QByteArray& bytes)
{
    return QJsonDocument::fromJson(bytes).object();
}

class ContactsInterop : public ::testing::TestWithParam<test::ClipInput> {};

} // namespace

TEST_P(ContactsInterop, ManifestGltfAndFbxCarryTheLockedSpans)
{
    const Clip clip = test::loadInput(GetParam());
    const FootLock lock = FootLock::prepare(clip);
    const std::vector<FootContacts> input = lock.contacts();
    const ContactRow* row = rowFor(GetParam().label);
    ASSERT_NE(row, nullptr) << "add the clip to kRows";
    std::printf("[ measured ] %s: %zu feet", GetParam().label, input.size());
    for (const FootContacts& f : input)
        std::printf(", %s %zu spans from [%d, %d]", qPrintable(f.foot), f.spans.size(), f.spans.empty() ? -1 : f.spans[0].first,
                    f.spans.empty() ? -1 : f.spans[0].second);
    std::printf("\n");
    EXPECT_EQ(int(input.size()), row->feet);
    if (input.empty())
        GTEST_SKIP() << qPrintable(lock.note());
    const auto foot = std::find_if(input.begin(), input.end(), [&](const FootContacts& f) { return f.foot == QLatin1String(row->foot); });
    ASSERT_NE(foot, input.end()) << row->foot;
    ASSERT_EQ(int(foot->spans.size()), row->spans);
    EXPECT_EQ(foot->spans[0], std::make_pair(row->first, row->last));

    auto space = starterSearchSpace(clip);
    ASSERT_TRUE(space.ok()) << qPrintable(space.error().toString());
    auto session = EvolutionSession::create(space.value(), clip, 5);
    ASSERT_TRUE(session.ok()) << qPrintable(session.error().toString());
    ASSERT_TRUE(session->filters.footLock); // on by default
    QTemporaryDir dir;
    ASSERT_TRUE(writeMotionFile(dir.filePath(QStringLiteral("plain.fbx")), clip).ok());
    const Clip plain = test::loadOrFail(dir.filePath(QStringLiteral("plain.fbx"))).clip;
    AmplifyOptions options;
    options.count = 3;
    options.seed = 4;
    options.enabledFilters = QStringList{};
    options.timing = {0.0, 0.8, 1.25}; // speed only: these clips do not loop
    for (const char* format : {"glb", "fbx"}) {
        AmplifyOutput output;
        output.outDir = dir.filePath(QLatin1String(format));
        output.format = QLatin1String(format);
        output.projectName = QStringLiteral("clip.motionevo");
        output.keepVariants = true;
        auto report = amplifyToFolder(session.value(), options, output);
        ASSERT_TRUE(report.ok()) << qPrintable(report.error().toString());
        const QJsonArray variants = jsonObject(fileBytes(output.outDir + QStringLiteral("/manifest.json")))[QStringLiteral("variants")].toArray();
        ASSERT_EQ(variants.size(), 3);
        for (int k = 0; k < 3; ++k) {
            const AmplifiedVariant& v = report->variants[size_t(k)];
            // The manifest: the input's spans carried to the variant's timed frames.
            const QJsonObject expected = contactsJson(retimedContacts(input, clip.motion.frameCount(), v.frames, v.offset));
            const QJsonObject manifest = variants[k].toObject()[QStringLiteral("contacts")].toObject();
            EXPECT_EQ(manifest, expected) << format << " variant " << k;
            EXPECT_EQ(manifest.size(), qsizetype(input.size()));
            const QString path = output.outDir + QLatin1Char('/') + variantFileName(k, 3, QLatin1String(format));
            if (std::strcmp(format, "glb") == 0) {
                const QJsonObject animation = test::glbJson(fileBytes(path))[QStringLiteral("animations")][0].toObject();
                EXPECT_EQ(animation[QStringLiteral("extras")][QStringLiteral("contacts")].toObject(), manifest) << k;
                // Frame k is the file's key k: as many keys as frames, the last at
                // (frames − 1) × frameTime (the variant's own frame time, its tempo; float keys).
                const QJsonObject json = test::glbJson(fileBytes(path));
                const int times = animation[QStringLiteral("samplers")][0][QStringLiteral("input")].toInt();
                const QJsonObject keys = json[QStringLiteral("accessors")][times].toObject();
                EXPECT_EQ(keys[QStringLiteral("count")].toInt(), v.frames);
                const double frameTime = animation[QStringLiteral("extras")][QStringLiteral("frameTime")].toDouble();
                EXPECT_NEAR(keys[QStringLiteral("max")][0].toDouble(), (v.frames - 1) * frameTime, 1e-6 * v.frames * frameTime);
                continue;
            }
            // Our own reader sees the skeleton it sees without contacts: the armature node is
            // folded away (as are constant top joints such as the Fox's, with or without it).
            const Clip back = test::loadOrFail(path).clip;
            ASSERT_EQ(back.skeleton.jointCount(), plain.skeleton.jointCount()) << k;
            for (int j = 0; j < back.skeleton.jointCount(); ++j) {
                EXPECT_EQ(back.skeleton.joint(j).name, plain.skeleton.joint(j).name) << j;
                EXPECT_EQ(back.skeleton.joint(j).parent, plain.skeleton.joint(j).parent) << j;
            }
            EXPECT_EQ(back.motion.frameCount(), v.frames);
            if (k > 0 || !test::haveBlender())
                continue; // one Blender import per clip
            auto seen = test::blenderProperties(path);
            ASSERT_TRUE(seen.ok()) << qPrintable(seen.error().toString());
            ASSERT_EQ(seen->objects.count(QStringLiteral("Armature")), 1u);
            const QJsonObject props = seen->objects.at(QStringLiteral("Armature"));
            for (const QString& foot : manifest.keys()) {
                const QString text = props[QStringLiteral("contacts_") + foot].toString();
                EXPECT_EQ(QJsonDocument::fromJson(text.toUtf8()).array(), manifest[foot].toArray()) << qPrintable(foot) << ": " << qPrintable(text);
            }
        }
    }
    if (!test::haveBlender())
        GTEST_SKIP() << "Blender is not installed (tests/run installs it): manifest and glTF checked, Blender read-back not";
}

INSTANTIATE_TEST_SUITE_P(SharedClips, ContactsInterop, ::testing::ValuesIn(test::sharedClipInputs()), test::labelName<test::ClipInput>);
