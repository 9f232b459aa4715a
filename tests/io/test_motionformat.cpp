// The format registry (libevo/io/motionformat.h): which format claims each extension, the
// names and filters the file dialogs show, the writable formats' keys, and a round trip through
// every writable format over every shared clip.

#include "libevo/io/assimpformat.h"
#include "libevo/io/bvhformat.h"
#include "libevo/io/motionformat.h"
#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/reframe.h"
#include "libevo/motion/signedaxis.h"
#include "tests/support/testdata.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <tuple>

using namespace evo;

namespace {

// The claim order, row by row: the extension, the format that claims it (its name), what it
// does, and the line the Export dialog lists. A new format is a new row here.
struct Claim {
    const char* extension;
    const char* name;
    bool writes;
    const char* description;
};
const Claim kClaims[] = {
    {"bvh", "BVH", true, "BVH — same skeleton and channels as the input"},
    {"fbx", "FBX", true, "FBX 7.4 binary — Maya, MotionBuilder, Blender, Unreal, Unity"},
    {"glb", "glTF 2.0 binary", true, "glTF 2.0 binary (.glb) — game engines, the web"},
    {"gltf", "glTF 2.0", true, "glTF 2.0 (.gltf, one file)"},
    {"dae", "Collada", true, "Collada 1.4 (.dae) — Blender, older tools"},
};

} // namespace

TEST(MotionFormatRegistry, FormatsAreTheClaimTableInOrder)
{
    const auto& formats = motionFormats();
    ASSERT_EQ(formats.size(), std::size(kClaims));
    for (size_t i = 0; i < formats.size(); ++i) {
        const Claim& claim = kClaims[i];
        SCOPED_TRACE(claim.extension);
        EXPECT_EQ(formats[i]->key(), QString::fromLatin1(claim.extension));
        EXPECT_EQ(formats[i]->extensions(), QStringList{QString::fromLatin1(claim.extension)});
        EXPECT_EQ(formats[i]->name(), QString::fromUtf8(claim.name));
        EXPECT_TRUE(formats[i]->canRead());
        EXPECT_EQ(formats[i]->canWrite(), claim.writes);
        EXPECT_EQ(formats[i]->description(), QString::fromUtf8(claim.description));
    }
}

// Each extension a format lists is listed by no other, so the claim order never has to choose,
// and formatForPath() gives that format for the extension in any case.
TEST(MotionFormatRegistry, EveryExtensionBelongsToExactlyOneFormat)
{
    for (const MotionFormat* format : motionFormats()) {
        for (const QString& extension : format->extensions()) {
            SCOPED_TRACE(extension.toStdString());
            int listing = 0;
            for (const MotionFormat* other : motionFormats())
                listing += int(other->extensions().contains(extension));
            EXPECT_EQ(listing, 1);
            EXPECT_EQ(formatForPath(QStringLiteral("/clips/walk.") + extension), format);
            EXPECT_EQ(formatForPath(QStringLiteral("WALK.") + extension.toUpper()), format);
        }
    }
    EXPECT_EQ(
        readableExtensions(),
        (QStringList{QStringLiteral("bvh"), QStringLiteral("fbx"), QStringLiteral("glb"), QStringLiteral("gltf"), QStringLiteral("dae")}));
    for (const char* unknown : {"walk.obj", "walk", "walk.bvh.txt", "bvh", ".fbx.bak"})
        EXPECT_EQ(formatForPath(QString::fromLatin1(unknown)), nullptr) << unknown;
}

// Assimp can read BVH, but its importer turns the Euler channels into quaternions and loses the
// rotation order: a .bvh is ours, every other extension Assimp's.
TEST(MotionFormatRegistry, BvhIsReadByOurOwnReaderTheRestThroughAssimp)
{
    EXPECT_NE(dynamic_cast<const BvhFormat*>(formatForPath(QStringLiteral("walk.bvh"))), nullptr);
    EXPECT_EQ(dynamic_cast<const AssimpFormat*>(formatForPath(QStringLiteral("walk.bvh"))), nullptr);
    for (const char* path : {"walk.fbx", "walk.glb", "walk.gltf", "walk.dae"})
        EXPECT_NE(dynamic_cast<const AssimpFormat*>(formatForPath(QString::fromLatin1(path))), nullptr) << path;

    // Our reader keeps the file's channel order (CMU: Zrotation Yrotation Xrotation), which
    // Assimp's would have made Zrotation Xrotation Yrotation.
    const LoadedClip cmu = test::loadOrFail(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    ASSERT_GT(cmu.clip.skeleton.jointCount(), 1);
    EXPECT_EQ(cmu.clip.skeleton.joint(1).channels, (std::vector<Channel>{Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}));
    EXPECT_TRUE(cmu.warnings.isEmpty()) << cmu.warnings.join(QLatin1Char('\n')).toStdString();
}

// The exact strings the Open, Import and Export dialogs show (ui/filefilters.cpp builds them
// from these; tests/ui/test_filefilters.cpp checks that side).
TEST(MotionFormatRegistry, FiltersNameEveryReadableFormat)
{
    EXPECT_EQ(readablePatterns(), QStringLiteral("*.bvh *.fbx *.glb *.gltf *.dae"));
    EXPECT_EQ(readableFormatsFilter(), QStringLiteral("Motion files (*.bvh *.fbx *.glb *.gltf *.dae)"));
    EXPECT_EQ(readableFormatFilters(),
              (QStringList{QStringLiteral("Motion files (*.bvh *.fbx *.glb *.gltf *.dae)"), QStringLiteral("BVH (*.bvh)"),
                           QStringLiteral("FBX (*.fbx)"), QStringLiteral("glTF 2.0 binary (*.glb)"), QStringLiteral("glTF 2.0 (*.gltf)"),
                           QStringLiteral("Collada (*.dae)")}));
    EXPECT_EQ(formatForPath(QStringLiteral("a.glb"))->nameFilter(), QStringLiteral("glTF 2.0 binary (*.glb)"));
}

TEST(MotionFormatRegistry, WritableFormatsAreFoundByTheirKey)
{
    EXPECT_EQ(
        writableFormatKeys(),
        (QStringList{QStringLiteral("bvh"), QStringLiteral("fbx"), QStringLiteral("glb"), QStringLiteral("gltf"), QStringLiteral("dae")}));
    const auto writable = writableFormats();
    ASSERT_EQ(writable.size(), 5u);
    for (const MotionFormat* format : writable) {
        SCOPED_TRACE(format->key().toStdString());
        EXPECT_EQ(findWritableFormat(format->key()), format);
        EXPECT_EQ(findWritableFormat(format->key().toUpper()), format);
        // The key is the extension its files get, so writing "x.<key>" picks this format again.
        EXPECT_EQ(formatForPath(QStringLiteral("x.") + format->key()), format);
    }
    EXPECT_EQ(findWritableFormat(QStringLiteral("obj")), nullptr);
    EXPECT_EQ(findWritableFormat(QStringLiteral(".bvh")), nullptr);
    EXPECT_EQ(findWritableFormat(QString()), nullptr);
}

TEST(MotionFormatRegistry, ErrorsListTheRegistrysExtensions)
{
    QTemporaryDir dir;
    const QString obj = dir.filePath(QStringLiteral("walk.obj"));
    const Status written = writeMotionFile(obj, test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip);
    ASSERT_FALSE(written.ok());
    EXPECT_EQ(written.error().toString(), obj + QStringLiteral(": cannot write \"obj\" files; writable: bvh, fbx, glb, gltf, dae"));
    const auto read = readMotionFile(obj);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error().toString(),
              obj + QStringLiteral(": unknown motion file type \"obj\"; expected one of: bvh, fbx, glb, gltf, dae"));
}

namespace {

// How closely each writable format gives world positions back, relative to the body's height:
// BVH's text holds every double exactly; FBX, glTF and Collada store single-precision floats.
// `inMetres`: the writer turns a clip that knows its units or axes into metres, Y up, facing
// +Z (glTF's frame; gltfwriter.h); the others keep the numbers and axes and declare them.
// `folds`: the read-back loses the constant single-child joints above the first real joint,
// folded into the root by our importer (FBX has no skin anchor: the Fox's _rootJoint and
// b_Root_00, as FbxExport in test_fbxwriter.cpp says).
struct RoundTrip {
    const char* key;
    double tolerance;
    bool inMetres;
    bool folds;
};
void PrintTo(const RoundTrip& row, std::ostream* os)
{
    *os << row.key;
}
const RoundTrip kRoundTrips[] = {
    {"bvh", 1e-9, false, false}, {"fbx", 1e-3, false, true},  {"glb", 1e-3, true, false},
    {"gltf", 1e-3, true, false}, {"dae", 1e-3, false, false},
};

class FormatRoundTrip : public ::testing::TestWithParam<std::tuple<RoundTrip, test::ClipInput>> { };

std::string roundTripName(const ::testing::TestParamInfo<FormatRoundTrip::ParamType>& info)
{
    return std::get<0>(info.param).key + std::string("_") + std::get<1>(info.param).label;
}

// The clip in metres and the default axes (Y up, facing +Z) as its metresPerUnit and axes say
// (without them: as it is).
Clip inMetres(const Clip& clip)
{
    return reframeClip(clip, axesRotation(clip.axes.value_or(ClipAxes{}), ClipAxes{}), clip.metresPerUnit > 0.0 ? clip.metresPerUnit : 1.0);
}

// How many joints at the top of the skeleton are constant with one child (what an importer may fold).
int constantTopJoints(const Clip& clip)
{
    const Poses poses = computePoses(clip);
    int k = 0;
    for (; k < clip.skeleton.jointCount() && clip.skeleton.children(k).size() == 1; ++k) {
        for (int f = 1; f < poses.frameCount; ++f)
            if ((poses.position(f, k) - poses.position(0, k)).norm() + (poses.rotation(f, k) - poses.rotation(0, k)).norm() > 1e-9)
                return k;
    }
    return k;
}

} // namespace

TEST(MotionFormatRegistry, EveryWritableFormatHasARoundTripRow)
{
    QStringList keys;
    for (const RoundTrip& row : kRoundTrips)
        keys << QString::fromLatin1(row.key);
    EXPECT_EQ(keys, writableFormatKeys());
}

// Written through the registry (writeMotionFile on "<clip>.<key>") and read back: the same
// joints (but those folded), frames, frame time, and world positions (in metres where the
// format converts to them).
TEST_P(FormatRoundTrip, ReadsBackToTheSamePoses)
{
    const auto& [row, input] = GetParam();
    const Clip clip = test::loadInput(input);
    ASSERT_GT(clip.skeleton.jointCount(), 0);
    QTemporaryDir dir;
    const QString path = dir.filePath(QString::fromLatin1(input.label) + QLatin1Char('.') + QString::fromLatin1(row.key));
    const Status written = writeMotionFile(path, clip);
    ASSERT_TRUE(written.ok()) << written.error().toString().toStdString();
    const LoadedClip back = test::loadOrFail(path);

    const int folded = clip.skeleton.jointCount() - back.clip.skeleton.jointCount();
    EXPECT_EQ(folded, row.folds ? std::min(constantTopJoints(clip), clip.skeleton.jointCount() - 1) : 0);
    ASSERT_GE(folded, 0);
    for (int j = folded; j < clip.skeleton.jointCount(); ++j)
        EXPECT_EQ(back.clip.skeleton.joint(j - folded).name, clip.skeleton.joint(j).name);
    ASSERT_EQ(back.clip.motion.frameCount(), clip.motion.frameCount());
    EXPECT_NEAR(back.clip.motion.frameTime(), clip.motion.frameTime(), 1e-6);

    const Clip expected = row.inMetres ? inMetres(clip) : clip;
    const Poses a = computePoses(expected), b = computePoses(back.clip);
    double worst = 0.0;
    for (int f = 0; f < a.frameCount; ++f)
        for (int j = folded; j < a.jointCount; ++j)
            worst = std::max(worst, (a.position(f, j) - b.position(f, j - folded)).norm());
    EXPECT_LE(worst, row.tolerance * bodyHeight(expected.skeleton)) << "largest world joint position difference";
}

INSTANTIATE_TEST_SUITE_P(Shared, FormatRoundTrip,
                         ::testing::Combine(::testing::ValuesIn(kRoundTrips), ::testing::ValuesIn(test::sharedClipInputs())),
                         roundTripName);
