// motionevo-cli's contract: JSON on stdout, errors on stderr, exit code ≠ 0 on error.

#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"
#include "libevo/motion/bodyroles.h"
#include "libevo/motion/forwardkinematics.h"
#include "tests/support/testdata.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace evo;

namespace {

struct CliRun {
    int exitCode = -1;
    QByteArray out, err;
};

CliRun cli(const QStringList& args)
{
    QProcess p;
    p.start(QStringLiteral(EVO_CLI_PATH), args);
    if (!p.waitForFinished(120000)) {
        ADD_FAILURE() << "motionevo-cli did not finish";
        p.kill();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

// A usage error's stderr: the message, then the command's usage (its usage line first).
::testing::AssertionResult usageError(const CliRun& run, const QByteArray& message, const QByteArray& command)
{
    const QByteArray expected = "motionevo-cli: " + message + "\nUsage: motionevo-cli " + command + ' ';
    if (run.exitCode == 2 && run.err.startsWith(expected))
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "exit " << run.exitCode << ", stderr:\n" << run.err.constData() << "\nexpected to start with:\n"
                                         << expected.constData();
}

QJsonObject json(const QByteArray& bytes)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << qPrintable(error.errorString());
    return doc.object();
}

} // namespace

TEST(Cli, InfoPrintsTheClipFacts)
{
    const CliRun r = cli({QStringLiteral("info"), test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o[QStringLiteral("joint_count")].toInt(), 31);
    EXPECT_EQ(o[QStringLiteral("joints")].toArray().size(), 31);
    EXPECT_EQ(o[QStringLiteral("joints")].toArray().first().toString(), QStringLiteral("Hips"));
    EXPECT_EQ(o[QStringLiteral("frames")].toInt(), 344);
    EXPECT_DOUBLE_EQ(o[QStringLiteral("frame_time")].toDouble(), 0.0083333);
    EXPECT_EQ(o[QStringLiteral("channels")].toInt(), 96);
    EXPECT_EQ(o[QStringLiteral("end_sites")].toInt(), 7);
    EXPECT_TRUE(r.err.isEmpty());
}

TEST(Cli, InfoReadsEveryAssimpFormatAndTakes)
{
    const CliRun r = cli({QStringLiteral("info"), QStringLiteral("--take"), QStringLiteral("Walk"),
                       test::sharedMotion(QStringLiteral("khronos_fox.glb"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o[QStringLiteral("joint_count")].toInt(), 24);
    EXPECT_EQ(o[QStringLiteral("frames")].toInt(), 18);
    EXPECT_NEAR(o[QStringLiteral("frame_time")].toDouble(), 1.0 / 24.0, 1e-12);
}

TEST(Cli, BodyNamesTheRolesFoundByShape)
{
    const CliRun r = cli({QStringLiteral("body"), test::sharedMotion(QStringLiteral("mass_walk.bvh")), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o[QStringLiteral("kind")].toString(), QStringLiteral("biped"));
    EXPECT_EQ(o[QStringLiteral("up")].toString(), QStringLiteral("+Y"));
    EXPECT_EQ(o[QStringLiteral("forward")].toString(), QStringLiteral("+Z"));
    // Head joint (161.6 in the rest pose, no End Site) over the toes (about 4 above the floor).
    EXPECT_NEAR(o[QStringLiteral("height")].toDouble(), 156.5, 0.1 * 156.5);
    const QJsonObject roles = o[QStringLiteral("roles")].toObject();
    EXPECT_EQ(roles[QStringLiteral("leftThigh")].toString(), QStringLiteral("Character1_LeftUpLeg"));
    EXPECT_EQ(roles[QStringLiteral("rightHand")].toString(), QStringLiteral("Character1_RightHand")); // not a *_RIGMESH
    EXPECT_EQ(roles[QStringLiteral("leftClavicle")].toString(), QStringLiteral("Character1_LeftShoulder"));
    EXPECT_EQ(roles[QStringLiteral("spine")].toArray().size(), 2);
    EXPECT_EQ(roles.size(), 3 + 2 * 8 + 1); // pelvis, neck, head, 8 per side, spine

    const CliRun fox = cli({QStringLiteral("body"), test::sharedMotion(QStringLiteral("khronos_fox.glb")), QStringLiteral("--json"),
                            QStringLiteral("--take"), QStringLiteral("Walk")});
    ASSERT_EQ(fox.exitCode, 0) << fox.err.constData();
    const QJsonObject f = json(fox.out);
    EXPECT_EQ(f[QStringLiteral("kind")].toString(), QStringLiteral("quadruped"));
    EXPECT_EQ(f[QStringLiteral("roles")].toObject()[QStringLiteral("leftForeFoot")].toString(), QStringLiteral("b_LeftHand_011"));
    EXPECT_TRUE(f[QStringLiteral("roles")].toObject()[QStringLiteral("leftForeToe")].isNull());

    const CliRun chains = cli({QStringLiteral("body"), test::sharedMotion(QStringLiteral("assimp_animation_with_skeleton.fbx")),
                               QStringLiteral("--json")});
    ASSERT_EQ(chains.exitCode, 0) << chains.err.constData();
    const QJsonObject c = json(chains.out);
    EXPECT_EQ(c[QStringLiteral("kind")].toString(), QStringLiteral("other"));
    EXPECT_FALSE(c.contains(QStringLiteral("roles")));
    EXPECT_EQ(c[QStringLiteral("chains")].toArray().size(), 2);
    EXPECT_FALSE(c[QStringLiteral("note")].toString().isEmpty());
}

TEST(Cli, PositionsAreTheWorldPositionsOfEveryFrame)
{
    const QString file = test::sharedMotion(QStringLiteral("mass_run.bvh"));
    const CliRun r = cli({QStringLiteral("positions"), file});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    const QJsonArray frames = o[QStringLiteral("positions")].toArray();
    ASSERT_EQ(frames.size(), 66);
    ASSERT_EQ(o[QStringLiteral("joints")].toArray().size(), 37);
    const Clip clip = test::loadOrFail(file).clip;
    const Poses poses = computePoses(clip);
    for (int f : {0, 33, 65}) {
        const QJsonArray joints = frames[f].toArray();
        ASSERT_EQ(joints.size(), 37);
        for (int j = 0; j < 37; ++j) {
            const QJsonArray p = joints[j].toArray();
            for (int a = 0; a < 3; ++a)
                EXPECT_DOUBLE_EQ(p[a].toDouble(), poses.position(f, j)[a]); // shortest round-trip text
        }
    }
}

TEST(Cli, ConvertWritesBvhAndColladaThatReadBackToTheSamePositions)
{
    QTemporaryDir dir;
    const QString in = test::sharedMotion(QStringLiteral("cmu_07_01_walk_blender.fbx"));
    const QString out = dir.filePath(QStringLiteral("walk.bvh"));
    const CliRun r = cli({QStringLiteral("convert"), in, out});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const Clip original = test::loadOrFail(in).clip;
    const Clip converted = test::loadOrFail(out).clip;
    EXPECT_EQ(converted.skeleton.jointCount(), 31);
    EXPECT_EQ(converted.motion.frameCount(), 317);
    EXPECT_LE(test::maxPositionDifference(original, converted), 1e-6 * original.skeleton.restSize());

    // Collada (through Assimp's exporter): single-precision values, the same joints and frames.
    const QString dae = dir.filePath(QStringLiteral("walk.dae"));
    ASSERT_EQ(cli({QStringLiteral("convert"), in, dae}).exitCode, 0);
    const Clip fromDae = test::loadOrFail(dae).clip;
    EXPECT_EQ(fromDae.skeleton.jointCount(), 31);
    EXPECT_EQ(fromDae.motion.frameCount(), 317);
    EXPECT_LE(test::maxPositionDifference(original, fromDae), 1e-5 * original.skeleton.restSize());
}

TEST(Cli, AFileThatCrashesAssimpIsAnErrorNotACrash)
{
    // In the same process, Assimp's null dereference on this GLB ended motionevo-cli with a
    // segmentation fault (exit 139); the import helper takes the crash.
    const QString glb = QStringLiteral(EVO_FUZZ_DIR "/regressions-assimp/gltf-null-dereference-in-assimp.glb");
    const CliRun r = cli({QStringLiteral("info"), glb});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_EQ(r.err, "motionevo-cli: " + glb.toUtf8() + ": cannot import: the importer (Assimp) crashed on this file "
                     "(Segmentation fault); the file is damaged or uses something Assimp cannot read. MotionEvo "
                     "itself was not affected.\n");
}

TEST(Cli, ErrorsGoToStderrWithANonZeroExitCode)
{
    QTemporaryDir dir;
    const QString bad = dir.filePath(QStringLiteral("bad.bvh"));
    QFile file(bad);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0\n0\n");
    file.close();
    const CliRun r = cli({QStringLiteral("info"), bad});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_EQ(r.err, "motionevo-cli: " + bad.toUtf8() + ":9: expected a positive frame time in seconds, found \"0\"\n");

    const CliRun unknown = cli({QStringLiteral("frobnicate")});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.err.startsWith("motionevo-cli: unknown command \"frobnicate\"\nUsage: motionevo-cli COMMAND")) << unknown.err.constData();

    // An extension no format writes.
    const CliRun convertBad = cli({QStringLiteral("convert"), test::sharedMotion(QStringLiteral("mass_run.bvh")),
                                dir.filePath(QStringLiteral("out.obj"))});
    EXPECT_EQ(convertBad.exitCode, 1);
    EXPECT_TRUE(convertBad.err.contains("cannot write \"obj\" files; writable: bvh, fbx, glb, gltf, dae")) << convertBad.err.constData();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("out.obj"))));
}

TEST(Cli, InitGenesPhenotypeAndConvertAProject)
{
    QTemporaryDir dir;
    const QString clip = QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh");
    const QString project = dir.filePath(QStringLiteral("walk.motionevo"));
    const CliRun init = cli({QStringLiteral("init"), clip, QStringLiteral("--out"), project});
    ASSERT_EQ(init.exitCode, 0) << init.err.constData();

    const CliRun genes = cli({QStringLiteral("genes"), project});
    ASSERT_EQ(genes.exitCode, 0) << genes.err.constData();
    const QJsonArray list = QJsonDocument::fromJson(genes.out).array();
    ASSERT_EQ(list.size(), 57); // the starter space on the sample walk (tests/deform/test_starterspace.cpp)
    auto indexOf = [&](const char* name) {
        for (qsizetype i = 0; i < list.size(); ++i)
            if (list[i].toObject()[QStringLiteral("name")].toString() == QLatin1String(name))
                return int(i);
        ADD_FAILURE() << "no gene " << name;
        return 0;
    };
    const int swing = indexOf("leftUpperArm.swing"), pitch = indexOf("rightUpperArm.pitch");
    EXPECT_EQ(list[swing].toObject(),
              (QJsonObject{{QStringLiteral("name"), QStringLiteral("leftUpperArm.swing")},
                           {QStringLiteral("target"), QStringLiteral("leftUpperArm.scale")},
                           {QStringLiteral("min"), 40},
                           {QStringLiteral("max"), 220},
                           {QStringLiteral("default"), 100},
                           {QStringLiteral("unit"), QStringLiteral("%")}}));
    EXPECT_EQ(list[pitch].toObject()[QStringLiteral("unit")].toString(), QStringLiteral("°"));
    const QJsonObject bend = list[indexOf("leftThigh.bend")].toObject();
    EXPECT_EQ(bend[QStringLiteral("target")].toString(), QStringLiteral("leftThigh.p2_0"));
    EXPECT_EQ(bend[QStringLiteral("also")].toArray(), (QJsonArray{QStringLiteral("leftThigh.p2_1")}));
    EXPECT_EQ(list[indexOf("tempo")].toObject()[QStringLiteral("unit")].toString(), QStringLiteral("%"));
    EXPECT_EQ(list[indexOf("timing.t2")].toObject()[QStringLiteral("unit")].toString(), QStringLiteral("frames"));

    // All defaults: the input itself, value for value.
    const QString same = dir.filePath(QStringLiteral("same.bvh"));
    ASSERT_EQ(cli({QStringLiteral("phenotype"), project, QStringLiteral("--out"), same}).exitCode, 0);
    const Clip input = test::loadOrFail(clip).clip;
    EXPECT_EQ(test::loadOrFail(same).clip.motion.values(), input.motion.values());

    // A genome: the left arm swings wider, so its channels differ and the legs' do not.
    QStringList values;
    for (const QJsonValue& g : list)
        values << QString::number(g.toObject()[QStringLiteral("default")].toDouble());
    values[swing] = QStringLiteral("150");
    const QString varied = dir.filePath(QStringLiteral("varied.bvh"));
    const CliRun run = cli({QStringLiteral("phenotype"), project, QStringLiteral("--genome"), values.join(QLatin1Char(',')),
                            QStringLiteral("--out"), varied});
    ASSERT_EQ(run.exitCode, 0) << run.err.constData();
    const Clip out = test::loadOrFail(varied).clip;
    EXPECT_NE(out.motion.values(), input.motion.values());
    EXPECT_LE(test::maxPositionDifference(input, out), input.skeleton.restSize()); // varied, not exploded

    const CliRun shortGenome = cli({QStringLiteral("phenotype"), project, QStringLiteral("--genome"), QStringLiteral("1,0,0"),
                                    QStringLiteral("--out"), varied});
    EXPECT_EQ(shortGenome.exitCode, 1);
    EXPECT_EQ(shortGenome.err, "motionevo-cli: " + project.toUtf8() + ": the genome has 3 values but the search space 57 genes\n");
    values[pitch] = QStringLiteral("90");
    const CliRun outOfRange = cli({QStringLiteral("phenotype"), project, QStringLiteral("--genome"), values.join(QLatin1Char(',')),
                                   QStringLiteral("--out"), varied});
    EXPECT_EQ(outOfRange.exitCode, 1);
    EXPECT_TRUE(outOfRange.err.contains(QStringLiteral("gene %1 (\"rightUpperArm.pitch\"): 90 is outside its range -30 to 30").arg(pitch).toUtf8()))
        << outOfRange.err.constData();
    const CliRun notNumber = cli({QStringLiteral("phenotype"), project, QStringLiteral("--genome"), QStringLiteral("1,x"),
                                  QStringLiteral("--out"), varied});
    EXPECT_TRUE(usageError(notNumber, "--genome: value 2 (\"x\") is not a number", "phenotype"));

    // A project as IN converts its embedded clip.
    const QString back = dir.filePath(QStringLiteral("back.bvh"));
    ASSERT_EQ(cli({QStringLiteral("convert"), project, back}).exitCode, 0);
    const Clip clipBack = test::loadOrFail(back).clip;
    EXPECT_EQ(clipBack.skeleton, input.skeleton);
    EXPECT_EQ(clipBack.motion.values(), input.motion.values());
}

TEST(Cli, TheBundledSampleProjectIsWhatInitMakesOfTheSampleClip)
{
    // resources/samples/walk.motionevo is generated by `motionevo-cli init walk.bvh`; if the
    // starter space changes, regenerate it (see resources/samples/README.md).
    QTemporaryDir dir;
    const QString fresh = dir.filePath(QStringLiteral("fresh.motionevo"));
    ASSERT_EQ(cli({QStringLiteral("init"), QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"), QStringLiteral("--out"), fresh}).exitCode, 0);
    const auto bundled = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    const auto made = loadProject(fresh);
    ASSERT_TRUE(bundled.ok()) << qPrintable(bundled.error().toString());
    ASSERT_TRUE(made.ok());
    EXPECT_EQ(bundled->space, made->space);
    EXPECT_EQ(bundled->input.motion, made->input.motion);
}

TEST(Cli, FiltersReportsBalanceCollisionAndSkatePerFrame)
{
    const CliRun r = cli({QStringLiteral("filters"), QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o[QStringLiteral("frames")].toInt(), 32);
    // Without --reference the figures are absolute: the keyframed walk's ZMP is 11.2 cm out of
    // its support in the worst tenth of its frames (more than a variant may add, 3 cm).
    EXPECT_EQ(o[QStringLiteral("judged")].toString(), QStringLiteral("absolute"));
    EXPECT_NEAR(o[QStringLiteral("balance_error")].toDouble(), 11.23, 0.05);
    EXPECT_FALSE(o[QStringLiteral("balance_pass")].toBool());
    EXPECT_TRUE(o[QStringLiteral("collision_pass")].toBool());
    EXPECT_EQ(o[QStringLiteral("collision_volume")].toDouble(), 0.0);
    EXPECT_EQ(o[QStringLiteral("units")].toObject(),
              (QJsonObject{{QStringLiteral("balance"), QStringLiteral("cm")},
                           {QStringLiteral("collision"), QStringLiteral("cm3")},
                           {QStringLiteral("skate"), QStringLiteral("cm/s")}}));
    EXPECT_EQ(o[QStringLiteral("applicable")].toObject(),
              (QJsonObject{{QStringLiteral("balance"), true}, {QStringLiteral("collision"), true}, {QStringLiteral("skate"), true}}));
    EXPECT_TRUE(o[QStringLiteral("notes")].toObject().isEmpty());
    EXPECT_EQ(o[QStringLiteral("tolerances")].toObject()[QStringLiteral("balance")].toDouble(), 3.0);
    const QJsonArray worst = o[QStringLiteral("worst_frames")].toObject()[QStringLiteral("balance")].toArray();
    ASSERT_EQ(worst.size(), 5);
    EXPECT_GE(worst[0].toObject()[QStringLiteral("value")].toDouble(), worst[4].toObject()[QStringLiteral("value")].toDouble());
    EXPECT_GT(worst[4].toObject()[QStringLiteral("value")].toDouble(), 0.0);
    EXPECT_EQ(o[QStringLiteral("added")].toObject()[QStringLiteral("balance")].toArray().size(), 32);
    const QJsonArray zmp = o[QStringLiteral("zmp")].toArray();
    const QJsonArray support = o[QStringLiteral("support")].toArray();
    ASSERT_EQ(zmp.size(), 32);
    ASSERT_EQ(support.size(), 32);
    // The walk advances along +z at 130 cm/s from z = 0: the ZMP follows within a stride.
    const QJsonArray last = zmp[31].toArray();
    ASSERT_EQ(last.size(), 2);
    EXPECT_NEAR(last[1].toDouble(), 31 * 130.0 / 30.0, 70.0);
    EXPECT_GE(support[0].toArray().size(), 2);

    // A threshold below the clip's own error fails it, and says so.
    const double error = o[QStringLiteral("balance_error")].toDouble();
    const CliRun strict = cli({QStringLiteral("filters"), QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"), QStringLiteral("--json"),
                               QStringLiteral("--balance-tolerance"), QString::number(error / 2)});
    EXPECT_FALSE(json(strict.out)[QStringLiteral("balance_pass")].toBool());
    const CliRun bad = cli({QStringLiteral("filters"), QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"),
                            QStringLiteral("--balance-tolerance"), QStringLiteral("lots")});
    EXPECT_TRUE(usageError(bad, "--balance-tolerance: \"lots\" is not a number", "filters"));
}

// Issue 12: judged against the input, a clip adds nothing over itself; another skeleton or
// another frame count is refused with a message that says why.
TEST(Cli, FiltersAgainstAReference)
{
    const QString walk = QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh");
    const CliRun self = cli({QStringLiteral("filters"), walk, QStringLiteral("--reference"), walk, QStringLiteral("--json")});
    ASSERT_EQ(self.exitCode, 0) << self.err.constData();
    const QJsonObject o = json(self.out);
    EXPECT_EQ(o[QStringLiteral("judged")].toString(), QStringLiteral("reference"));
    for (const char* key : {"balance_error", "collision_volume", "foot_skate"})
        EXPECT_EQ(o[QLatin1String(key)].toDouble(), 0.0) << key;
    for (const char* key : {"balance_pass", "collision_pass", "skate_pass"})
        EXPECT_TRUE(o[QLatin1String(key)].toBool()) << key;
    EXPECT_TRUE(o[QStringLiteral("worst_frames")].toObject()[QStringLiteral("balance")].toArray().isEmpty());
    EXPECT_TRUE(o[QStringLiteral("worst_pairs")].toArray().isEmpty());

    const CliRun other = cli({QStringLiteral("filters"), walk, QStringLiteral("--reference"),
                              QStringLiteral(EVO_SHARED_MOTIONS "/cmu_02_01_walk.bvh")});
    EXPECT_EQ(other.exitCode, 1);
    EXPECT_TRUE(other.err.contains("the clip has 21 joints and the reference 31: the same skeleton layout is required"))
        << other.err.constData();

    QTemporaryDir dir;
    QByteArray text = test::fileContents(walk);
    text.replace("Frames: 32", "Frames: 20"); // the reader keeps the first 20 rows
    const QString shorter = dir.filePath(QStringLiteral("short.bvh"));
    QFile file(shorter);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(text);
    file.close();
    const CliRun frames = cli({QStringLiteral("filters"), shorter, QStringLiteral("--reference"), walk});
    EXPECT_EQ(frames.exitCode, 1);
    EXPECT_TRUE(frames.err.contains("the clip has 20 frames and the reference 32: frames are compared by index"))
        << frames.err.constData();
}

TEST(Cli, EvolveWritesEveryGenerationAndTheProjectWithItsHistory)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("run"));
    auto evolve = [&](const QString& target) {
        return cli({QStringLiteral("evolve"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--generations"),
                    QStringLiteral("3"), QStringLiteral("--population"), QStringLiteral("6"), QStringLiteral("--select"),
                    QStringLiteral("2"), QStringLiteral("--filters"), QStringLiteral("balance,collision"), QStringLiteral("--seed"),
                    QStringLiteral("11"), QStringLiteral("--out"), target});
    };
    const CliRun r = evolve(out);
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QList<QByteArray> lines = r.out.trimmed().split('\n');
    ASSERT_EQ(lines.size(), 3);
    EXPECT_EQ(json(lines[0])[QStringLiteral("generation")].toInt(), 0);
    EXPECT_EQ(json(lines[2])[QStringLiteral("parents")].toArray().size(), 2);
    for (int g = 0; g < 3; ++g)
        for (int i = 0; i < 6; ++i)
            EXPECT_TRUE(QFile::exists(QStringLiteral("%1/gen_%2/ind_%3.bvh").arg(out).arg(g, 2, 10, QLatin1Char('0')).arg(i, 2, 10, QLatin1Char('0'))));
    const auto project = loadProject(out + QStringLiteral("/walk.motionevo"));
    ASSERT_TRUE(project.ok()) << qPrintable(project.error().toString());
    EXPECT_EQ(project->evolution.generations.size(), 3u);
    EXPECT_EQ(project->evolution.current, 2);
    // The same seed writes the same motions.
    const QString again = dir.filePath(QStringLiteral("again"));
    ASSERT_EQ(evolve(again).exitCode, 0);
    QFile a(out + QStringLiteral("/gen_02/ind_05.bvh")), b(again + QStringLiteral("/gen_02/ind_05.bvh"));
    ASSERT_TRUE(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
    EXPECT_EQ(a.readAll(), b.readAll());
    // An evolved project evolves afresh from its seed: a new run, not a continuation.
    const QString rerun = dir.filePath(QStringLiteral("rerun"));
    const CliRun fresh = cli({QStringLiteral("evolve"), out + QStringLiteral("/walk.motionevo"), QStringLiteral("--generations"),
                              QStringLiteral("1"), QStringLiteral("--population"), QStringLiteral("6"), QStringLiteral("--seed"),
                              QStringLiteral("11"), QStringLiteral("--out"), rerun});
    ASSERT_EQ(fresh.exitCode, 0) << fresh.err.constData();
    QFile first(out + QStringLiteral("/gen_00/ind_03.bvh")), again0(rerun + QStringLiteral("/gen_00/ind_03.bvh"));
    ASSERT_TRUE(first.open(QIODevice::ReadOnly) && again0.open(QIODevice::ReadOnly));
    EXPECT_EQ(first.readAll(), again0.readAll());
    const CliRun badSeed = cli({QStringLiteral("evolve"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--seed"),
                                QStringLiteral("-1"), QStringLiteral("--out"), dir.filePath(QStringLiteral("y"))});
    EXPECT_TRUE(usageError(badSeed, "--seed: \"-1\" is not a whole number from 0 to 18446744073709551615", "evolve"));
    const CliRun unknown = cli({QStringLiteral("evolve"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--filters"),
                                QStringLiteral("beauty"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x"))});
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_TRUE(unknown.err.contains("unknown filter \"beauty\"")) << unknown.err.constData();
}

TEST(Cli, BenchTimesEveryFilterOnTheSample)
{
    const CliRun r = cli({QStringLiteral("bench"), QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o[QStringLiteral("population")].toInt(), 25);
    EXPECT_EQ(o[QStringLiteral("genes")].toInt(), 57); // the bundled sample's starter space
    for (const char* key : {"phenotype_ms", "none_ms", "balance_ms", "collision_ms", "skate_ms", "dispersion_ms", "all_ms"})
        EXPECT_GT(o[QLatin1String(key)].toDouble(), 0.0) << key; // figures, not limits: they go in the README
}

namespace {

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << qPrintable(path);
    return f.readAll();
}

CliRun amplify(const QStringList& extra)
{
    return cli(QStringList{QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo")} + extra);
}

} // namespace

TEST(Cli, AmplifyWritesVariantsAManifestAndAProgressSummary)
{
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("whole")), shard = dir.filePath(QStringLiteral("shard"));
    const QStringList common{QStringLiteral("--count"), QStringLiteral("30"), QStringLiteral("--filters"),
                             QStringLiteral("balance,collision"), QStringLiteral("--seed"), QStringLiteral("5")};
    const CliRun r = amplify(common + QStringList{QStringLiteral("--out"), whole});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject summary = json(r.out);
    EXPECT_EQ(summary[QStringLiteral("variants")].toInt(), 30);
    EXPECT_EQ(summary[QStringLiteral("first")].toInt(), 1);
    EXPECT_EQ(summary[QStringLiteral("last")].toInt(), 30);
    EXPECT_EQ(summary[QStringLiteral("manifest")].toString(), whole + QStringLiteral("/manifest.json"));
    const QList<QByteArray> lines = r.err.trimmed().split('\n');
    EXPECT_TRUE(lines.last().startsWith("amplify: 30 variants (")) << r.err.constData();
    EXPECT_TRUE(lines.last().contains("shard 1/1")) << r.err.constData();
    const QStringList files = QDir(whole).entryList({QStringLiteral("variant_*.bvh")}, QDir::Files, QDir::Name);
    ASSERT_EQ(files.size(), 30);
    EXPECT_EQ(files.first(), QStringLiteral("variant_01.bvh"));
    const QJsonObject manifest = json(fileBytes(whole + QStringLiteral("/manifest.json")));
    EXPECT_EQ(manifest[QStringLiteral("count")].toInt(), 30);
    EXPECT_EQ(manifest[QStringLiteral("seed")].toString(), QStringLiteral("5"));
    EXPECT_EQ(manifest[QStringLiteral("project")].toString(), QStringLiteral("walk.motionevo"));
    EXPECT_EQ(manifest[QStringLiteral("variants")].toArray().size(), 30);
    EXPECT_EQ(test::loadOrFail(whole + QStringLiteral("/variant_17.bvh")).clip.motion.frameCount(), 32);

    // Shard 2 of 2 is the second block: variants 26 … 30, the same bytes.
    const CliRun second = amplify(common + QStringList{QStringLiteral("--shard"), QStringLiteral("2/2"), QStringLiteral("--out"), shard});
    ASSERT_EQ(second.exitCode, 0) << second.err.constData();
    const QStringList shardFiles = QDir(shard).entryList({QStringLiteral("variant_*.bvh")}, QDir::Files, QDir::Name);
    EXPECT_EQ(shardFiles, files.mid(25));
    for (const QString& f : shardFiles)
        EXPECT_EQ(fileBytes(shard + QLatin1Char('/') + f), fileBytes(whole + QLatin1Char('/') + f)) << qPrintable(f);
    const QJsonObject part = json(fileBytes(shard + QStringLiteral("/manifest.shard-2-of-2.json")));
    EXPECT_EQ(part[QStringLiteral("shard")].toString(), QStringLiteral("2/2"));
    QJsonArray tail;
    const QJsonArray all = manifest[QStringLiteral("variants")].toArray();
    for (qsizetype k = 25; k < all.size(); ++k)
        tail.append(all[k]);
    EXPECT_EQ(part[QStringLiteral("variants")].toArray(), tail);
}

TEST(Cli, AmplifyBreedsFromTheLibraryWithTimingVariety)
{
    QTemporaryDir dir;
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok());
    auto session = openSession(project.value());
    ASSERT_TRUE(session.ok());
    ASSERT_TRUE(session->breed({}).ok());
    ASSERT_TRUE(session->addToLibrary(1, QStringLiteral("lope")).ok());
    ASSERT_TRUE(session->addToLibrary(9, QStringLiteral("strut")).ok());
    storeSession(session.value(), project.value());
    const QString path = dir.filePath(QStringLiteral("crowd.motionevo"));
    ASSERT_TRUE(saveProject(path, project.value()).ok());

    const QString out = dir.filePath(QStringLiteral("out"));
    const CliRun r = cli({QStringLiteral("amplify"), path, QStringLiteral("--from-library"), QStringLiteral("--count"),
                          QStringLiteral("12"), QStringLiteral("--timing"), QStringLiteral("offset=0.5,speed=0.8:1.25"),
                          QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject manifest = json(fileBytes(out + QStringLiteral("/manifest.json")));
    EXPECT_EQ(manifest[QStringLiteral("parents")].toArray(),
              (QJsonArray{QStringLiteral("library:lope"), QStringLiteral("library:strut")}));
    const QJsonArray variants = manifest[QStringLiteral("variants")].toArray();
    ASSERT_EQ(variants.size(), 12);
    for (const QJsonValue value : variants) {
        const QJsonObject v = value.toObject();
        for (const QJsonValue p : v[QStringLiteral("parents")].toArray())
            EXPECT_TRUE(p.toString() == QStringLiteral("library:lope") || p.toString() == QStringLiteral("library:strut"));
        const QJsonObject t = v[QStringLiteral("timing")].toObject();
        const double speed = t[QStringLiteral("speed")].toDouble();
        EXPECT_GE(speed, 0.8);
        EXPECT_LE(speed, 1.25);
        EXPECT_GE(t[QStringLiteral("offset")].toInt(), 0);
        EXPECT_LT(t[QStringLiteral("offset")].toInt(), 0.5 * t[QStringLiteral("frames")].toInt());
        const Clip clip = test::loadOrFail(out + QLatin1Char('/') + v[QStringLiteral("file")].toString()).clip;
        EXPECT_EQ(clip.motion.frameCount(), std::lround(32 / speed));
        EXPECT_EQ(t[QStringLiteral("frames")].toInt(), clip.motion.frameCount());
    }
}

TEST(Cli, AmplifyRefusesBadArgumentsWithClearMessages)
{
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("x"));
    const QStringList base{QStringLiteral("--count"), QStringLiteral("10"), QStringLiteral("--out"), out};
    const CliRun library = amplify(base + QStringList{QStringLiteral("--from-library")});
    EXPECT_EQ(library.exitCode, 1);
    EXPECT_EQ(library.err, "motionevo-cli: the library is empty: there are no library motions to breed from\n");
    const CliRun shard = amplify(base + QStringList{QStringLiteral("--shard"), QStringLiteral("3/2")});
    EXPECT_TRUE(usageError(shard, "--shard: \"3/2\" is not i/n with 1 ≤ i ≤ n (shard i of n, e.g. 2/4)", "amplify"));
    const CliRun garbled = amplify(base + QStringList{QStringLiteral("--shard"), QStringLiteral("two")});
    EXPECT_EQ(garbled.exitCode, 2);
    EXPECT_TRUE(garbled.err.startsWith("motionevo-cli: --shard: \"two\" is not i/n")) << garbled.err.constData();
    const CliRun filter = amplify(base + QStringList{QStringLiteral("--filters"), QStringLiteral("balance,beauty")});
    EXPECT_EQ(filter.exitCode, 1);
    EXPECT_EQ(filter.err, "motionevo-cli: unknown filter \"beauty\"; expected balance, collision, skate or dispersion\n");
    const CliRun format = amplify(base + QStringList{QStringLiteral("--format"), QStringLiteral("obj")});
    EXPECT_EQ(format.exitCode, 1);
    EXPECT_EQ(format.err, "motionevo-cli: unknown format \"obj\"; expected one of: bvh, fbx, glb, gltf, dae\n");
    const CliRun timing = amplify(base + QStringList{QStringLiteral("--timing"), QStringLiteral("offset=lots")});
    EXPECT_TRUE(usageError(timing, "--timing: \"offset=lots\" is not offset=F,speed=A:B (F a fraction of the clip, A:B speed ratios)",
                           "amplify"));
    const CliRun speed = amplify(base + QStringList{QStringLiteral("--timing"), QStringLiteral("speed=3:2")});
    EXPECT_EQ(speed.exitCode, 1);
    EXPECT_EQ(speed.err, "motionevo-cli: the speed range must be A:B with 0.1 ≤ A ≤ B ≤ 10, not 3:2\n");
    const CliRun noCount = amplify({QStringLiteral("--out"), out});
    EXPECT_TRUE(usageError(noCount, "expected P.motionevo, --count N and --out DIR", "amplify"));
    EXPECT_FALSE(QDir(out).exists() && !QDir(out).isEmpty()); // nothing written by any of them
}

TEST(Cli, SheetDrawsAFolderOfVariantsWithoutADisplay)
{
    QTemporaryDir dir;
    const QString variants = dir.filePath(QStringLiteral("variants"));
    const CliRun amplify = cli({QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--count"),
                                QStringLiteral("5"), QStringLiteral("--out"), variants});
    ASSERT_EQ(amplify.exitCode, 0) << amplify.err.constData();

    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY")); // no display: the sheet is drawn offscreen
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    const QString png = dir.filePath(QStringLiteral("sheet.png"));
    p.start(QStringLiteral(EVO_CLI_PATH), {QStringLiteral("sheet"), variants, QStringLiteral("--out"), png, QStringLiteral("--columns"),
                                           QStringLiteral("2"), QStringLiteral("--cell"), QStringLiteral("200x150")});
    ASSERT_TRUE(p.waitForFinished(60000));
    ASSERT_EQ(p.exitCode(), 0) << p.readAllStandardError().constData();
    const QJsonObject o = json(p.readAllStandardOutput());
    EXPECT_EQ(o.value(QStringLiteral("motions")).toInt(), 5); // manifest.json is not a motion
    EXPECT_EQ(o.value(QStringLiteral("width")).toInt(), 400);
    EXPECT_EQ(o.value(QStringLiteral("height")).toInt(), 450);
    EXPECT_EQ(QImage(png).size(), QSize(400, 450));

    const CliRun badCell = cli({QStringLiteral("sheet"), variants, QStringLiteral("--out"), png, QStringLiteral("--cell"), QStringLiteral("9x9")});
    EXPECT_EQ(badCell.exitCode, 2);
    EXPECT_TRUE(badCell.err.startsWith("motionevo-cli: --cell: expected WIDTHxHEIGHT in pixels")) << badCell.err.constData();
    const CliRun nothing = cli({QStringLiteral("sheet"), dir.filePath(QStringLiteral("none")), QStringLiteral("--out"), png});
    EXPECT_EQ(nothing.exitCode, 1);
    EXPECT_TRUE(nothing.err.contains("none: no such file or folder")) << nothing.err.constData();
}

TEST(Cli, MirrorSwapsTheSidesAndTwiceGivesTheInput)
{
    QTemporaryDir dir;
    const QString in = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    const QString once = dir.filePath(QStringLiteral("mirrored.bvh")), twice = dir.filePath(QStringLiteral("back.bvh"));
    const CliRun r = cli({QStringLiteral("mirror"), in, QStringLiteral("--out"), once});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject map = json(r.out);
    EXPECT_TRUE(map[QStringLiteral("pairs")].toArray().contains(QJsonArray{QStringLiteral("LeftUpLeg"), QStringLiteral("RightUpLeg")}));
    EXPECT_TRUE(map[QStringLiteral("midline")].toArray().contains(QStringLiteral("Head")));
    ASSERT_EQ(cli({QStringLiteral("mirror"), once, QStringLiteral("--out"), twice}).exitCode, 0);
    const Clip input = test::loadOrFail(in).clip, mirrored = test::loadOrFail(once).clip, back = test::loadOrFail(twice).clip;
    const double height = findBodyRoles(input).height;
    // BVH text keeps 6 decimals: twice is the input to that.
    EXPECT_LE(test::maxPositionDifference(input, back), 1e-5 * height);
    // Once: the left foot walks where the right foot's mirror image walked (the CMU rig's sides
    // differ by under 1 % of body height), and the hips' path is reflected across x = 0 (the
    // clip's left axis is X).
    const Poses a = computePoses(input), b = computePoses(mirrored);
    const int left = input.skeleton.findJoint(QStringLiteral("LeftFoot")), right = input.skeleton.findJoint(QStringLiteral("RightFoot"));
    double foot = 0.0, hips = 0.0;
    for (int f = 0; f < a.frameCount; ++f) {
        Eigen::Vector3d reflected = a.position(f, right);
        reflected.x() = -reflected.x();
        foot = std::max(foot, (b.position(f, left) - reflected).norm());
        Eigen::Vector3d root = a.position(f, 0);
        root.x() = -root.x();
        hips = std::max(hips, (b.position(f, 0) - root).norm());
    }
    EXPECT_LT(foot, 0.02 * height);
    EXPECT_LT(hips, 1e-5 * height);

    const CliRun refused = cli({QStringLiteral("mirror"), test::sharedMotion(QStringLiteral("assimp_animation_with_skeleton.fbx")),
                                QStringLiteral("--out"), dir.filePath(QStringLiteral("x.bvh"))});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.err.contains("no left and right side found")) << refused.err.constData();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("x.bvh"))));
    EXPECT_EQ(cli({QStringLiteral("mirror"), in}).exitCode, 2); // no --out: usage
}

// retarget: the CMU walk onto MakeHuman's rig, each limb pointing as the walk's (the legs within
// a degree: bent to hold the feet at the walk's contacts), the map saved
// as JSON; an edited map (the left thigh unmatched) is followed; a biped onto the Fox is refused
// with the reason; amplify --target writes every variant on the target's skeleton.
TEST(Cli, RetargetWritesTheMotionOnTheTargetSkeletonAndFollowsAnEditedMap)
{
    QTemporaryDir dir;
    const QString in = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    const QString to = test::sharedMotion(QStringLiteral("makehuman_walk1.bvh"));
    const QString out = dir.filePath(QStringLiteral("on_makehuman.bvh")), mapFile = dir.filePath(QStringLiteral("map.json"));
    const CliRun r = cli({QStringLiteral("retarget"), in, QStringLiteral("--to"), to, QStringLiteral("--out"), out,
                          QStringLiteral("--save-map"), mapFile, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject report = json(r.out);
    EXPECT_NEAR(report[QStringLiteral("leg_ratio")].toDouble(), 0.5515, 0.001);
    const QJsonArray limbs = report[QStringLiteral("limbs")].toArray();
    EXPECT_EQ(limbs.size(), 8);
    // Arms exactly as the walk's; the legs bent a little by the feet held at its contacts.
    for (const QJsonValue& limb : limbs) {
        const QString name = limb[QStringLiteral("limb")].toString();
        EXPECT_LT(limb[QStringLiteral("mean_degrees")].toDouble(), name.contains(QStringLiteral("arm")) ? 1e-6 : 1.0) << qPrintable(name);
    }
    const Clip written = test::loadOrFail(out).clip, target = test::loadOrFail(to).clip;
    EXPECT_EQ(written.skeleton.jointCount(), target.skeleton.jointCount());
    EXPECT_EQ(written.motion.frameCount(), 344);
    // The saved map, edited: the left thigh keeps its reference pose.
    QFile file(mapFile);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    QJsonObject map = QJsonDocument::fromJson(file.readAll()).object();
    file.close();
    QJsonArray joints = map[QStringLiteral("joints")].toArray();
    bool found = false;
    for (qsizetype i = 0; i < joints.size(); ++i) {
        QJsonObject entry = joints[i].toObject();
        if (entry[QStringLiteral("target")].toString() == QLatin1String("UpLeg_L")) {
            EXPECT_EQ(entry[QStringLiteral("source")].toString(), QStringLiteral("LeftUpLeg"));
            EXPECT_EQ(entry[QStringLiteral("role")].toString(), QStringLiteral("left thigh"));
            entry[QStringLiteral("source")] = QJsonValue::Null;
            joints[i] = entry;
            found = true;
        }
    }
    ASSERT_TRUE(found);
    map[QStringLiteral("joints")] = joints;
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(QJsonDocument(map).toJson());
    file.close();
    const CliRun edited = cli({QStringLiteral("retarget"), in, QStringLiteral("--to"), to, QStringLiteral("--out"), out,
                               QStringLiteral("--map"), mapFile, QStringLiteral("--json")});
    ASSERT_EQ(edited.exitCode, 0) << edited.err.constData();
    EXPECT_EQ(json(edited.out)[QStringLiteral("limbs")].toArray().size(), 7); // the left thigh is not driven
    // A map naming a joint the target lacks is refused with its name.
    ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(R"({"version": 1, "joints": [{"target": "Tail", "source": "Hips"}]})");
    file.close();
    const CliRun bad = cli({QStringLiteral("retarget"), in, QStringLiteral("--to"), to, QStringLiteral("--out"), out,
                            QStringLiteral("--map"), mapFile});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains("no joint \"Tail\"")) << bad.err.constData();

    const CliRun fox = cli({QStringLiteral("retarget"), in, QStringLiteral("--to"), test::sharedMotion(QStringLiteral("khronos_fox.glb")),
                            QStringLiteral("--out"), dir.filePath(QStringLiteral("fox.bvh"))});
    EXPECT_EQ(fox.exitCode, 1);
    EXPECT_TRUE(fox.err.contains("the source is a biped and the target a quadruped")) << fox.err.constData();
    EXPECT_EQ(cli({QStringLiteral("retarget"), in, QStringLiteral("--out"), out}).exitCode, 2); // no --to: usage

    const QString crowd = dir.filePath(QStringLiteral("crowd"));
    const CliRun amplified = cli({QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--count"),
                                  QStringLiteral("4"), QStringLiteral("--target"), to, QStringLiteral("--out"), crowd});
    ASSERT_EQ(amplified.exitCode, 0) << amplified.err.constData();
    QFile manifestFile(QDir(crowd).filePath(QStringLiteral("manifest.json")));
    ASSERT_TRUE(manifestFile.open(QIODevice::ReadOnly));
    const QJsonObject manifest = QJsonDocument::fromJson(manifestFile.readAll()).object();
    EXPECT_EQ(manifest[QStringLiteral("target")][QStringLiteral("skeleton")].toString(), QStringLiteral("makehuman_walk1.bvh"));
    EXPECT_EQ(manifest[QStringLiteral("target")][QStringLiteral("joints")].toInt(), 75);
    const Clip variant = test::loadOrFail(QDir(crowd).filePath(QStringLiteral("variant_1.bvh"))).clip;
    EXPECT_EQ(variant.skeleton.jointCount(), 75);
}

// init --mirror-gene: the starter space ends with the boolean gene "mirror"; a phenotype with it
// on is the clip mirrored.
TEST(Cli, InitWithAMirrorGene)
{
    QTemporaryDir dir;
    const QString in = test::sharedMotion(QStringLiteral("mass_walk.bvh"));
    const QString project = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_EQ(cli({QStringLiteral("init"), in, QStringLiteral("--out"), project, QStringLiteral("--mirror-gene")}).exitCode, 0);
    const CliRun genes = cli({QStringLiteral("genes"), project});
    ASSERT_EQ(genes.exitCode, 0) << genes.err.constData();
    const QJsonArray list = QJsonDocument::fromJson(genes.out).array();
    ASSERT_FALSE(list.isEmpty()) << genes.out.constData();
    const QJsonObject last = list.last().toObject();
    EXPECT_EQ(last[QStringLiteral("name")].toString(), QStringLiteral("mirror"));
    EXPECT_EQ(last[QStringLiteral("unit")].toString(), QStringLiteral("on/off"));
    QStringList genome;
    for (const QJsonValue& g : list)
        genome << QString::number(g[QStringLiteral("default")].toDouble());
    genome.last() = QStringLiteral("1");
    const QString out = dir.filePath(QStringLiteral("mirrored.bvh")), reference = dir.filePath(QStringLiteral("reference.bvh"));
    ASSERT_EQ(cli({QStringLiteral("phenotype"), project, QStringLiteral("--genome"), genome.join(QLatin1Char(',')), QStringLiteral("--out"), out})
                  .exitCode,
              0);
    ASSERT_EQ(cli({QStringLiteral("mirror"), in, QStringLiteral("--out"), reference}).exitCode, 0);
    const Clip a = test::loadOrFail(out).clip, b = test::loadOrFail(reference).clip;
    EXPECT_LE(test::maxPositionDifference(a, b), 1e-4 * findBodyRoles(b).height); // both through 6-decimal BVH text
}

// Engine profiles on the command line: the CMU walk (no units) as Unity glTF is a person 1.75 m
// tall, Y up (with the note saying the size was assumed); --height sets it; Unreal FBX adds a
// ground-level root bone carrying the travel; in-place takes the hips' travel off; amplify
// --profile writes every variant so and records the plan in the manifest; bad values are usage
// errors.
TEST(Cli, EngineProfilesSizeAndOrientTheCharacter)
{
    QTemporaryDir dir;
    const QString walk = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    const QString unity = dir.filePath(QStringLiteral("unity.glb"));
    const CliRun u = cli({QStringLiteral("convert"), walk, unity, QStringLiteral("--profile"), QStringLiteral("unity")});
    ASSERT_EQ(u.exitCode, 0) << u.err.constData();
    EXPECT_TRUE(u.err.contains("a person is taken to be 1.75 m tall")) << u.err.constData();
    const Clip onUnity = test::loadOrFail(unity).clip;
    BodyRoles roles = findBodyRoles(onUnity);
    EXPECT_EQ(roles.up.name(), QStringLiteral("+Y"));
    EXPECT_NEAR(roles.height, 1.75, 0.02);
    const QString tall = dir.filePath(QStringLiteral("tall.glb"));
    ASSERT_EQ(cli({QStringLiteral("convert"), walk, tall, QStringLiteral("--profile"), QStringLiteral("unity"), QStringLiteral("--height"),
                   QStringLiteral("1.9")})
                  .exitCode,
              0);
    EXPECT_NEAR(findBodyRoles(test::loadOrFail(tall).clip).height, 1.9, 0.02);

    const QString unreal = dir.filePath(QStringLiteral("unreal.fbx"));
    ASSERT_EQ(cli({QStringLiteral("convert"), walk, unreal, QStringLiteral("--profile"), QStringLiteral("unreal")}).exitCode, 0);
    const Clip onUnreal = test::loadOrFail(unreal).clip;
    const Clip input = test::loadOrFail(walk).clip;
    EXPECT_EQ(onUnreal.skeleton.jointCount(), input.skeleton.jointCount() + 1); // the root bone
    EXPECT_EQ(onUnreal.skeleton.joint(0).name, QStringLiteral("root"));
    roles = findBodyRoles(onUnreal);
    EXPECT_EQ(roles.up.name(), QStringLiteral("+Z"));
    const Poses a = computePoses(onUnreal);
    const int last = a.frameCount - 1;
    const Eigen::Vector3d travel = a.position(last, 0) - a.position(0, 0);
    EXPECT_GT(std::hypot(travel.x(), travel.y()), 0.3 * roles.height); // the root bone walks
    double lowest = INFINITY, highest = -INFINITY; // the root bone keeps to the ground's level
    for (int f = 0; f < a.frameCount; ++f) {
        lowest = std::min(lowest, a.position(f, 0).z());
        highest = std::max(highest, a.position(f, 0).z());
    }
    EXPECT_LT(highest - lowest, 1e-6);
    EXPECT_LT(std::abs(highest), 0.05 * roles.height); // near z = 0, where the file's floor is

    const QString inPlace = dir.filePath(QStringLiteral("in-place.bvh"));
    ASSERT_EQ(cli({QStringLiteral("convert"), walk, inPlace, QStringLiteral("--profile"), QStringLiteral("maya"), QStringLiteral("--root-motion"),
                   QStringLiteral("in-place")})
                  .exitCode,
              0);
    const Poses b = computePoses(test::loadOrFail(inPlace).clip);
    const Eigen::Vector3d stay = b.position(b.frameCount - 1, 0) - b.position(0, 0);
    EXPECT_LT(std::hypot(stay.x(), stay.z()), 0.05 * 175.0); // centimetres, Y up: the hips stay put

    const QString crowd = dir.filePath(QStringLiteral("crowd"));
    const CliRun amplified = cli({QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--count"),
                                  QStringLiteral("3"), QStringLiteral("--profile"), QStringLiteral("blender"), QStringLiteral("--format"),
                                  QStringLiteral("fbx"), QStringLiteral("--out"), crowd});
    ASSERT_EQ(amplified.exitCode, 0) << amplified.err.constData();
    QFile manifestFile(QDir(crowd).filePath(QStringLiteral("manifest.json")));
    ASSERT_TRUE(manifestFile.open(QIODevice::ReadOnly));
    const QJsonObject plan = QJsonDocument::fromJson(manifestFile.readAll()).object()[QStringLiteral("profile")].toObject();
    EXPECT_EQ(plan[QStringLiteral("name")].toString(), QStringLiteral("blender"));
    EXPECT_EQ(plan[QStringLiteral("units")].toString(), QStringLiteral("m"));
    EXPECT_EQ(plan[QStringLiteral("up")].toString(), QStringLiteral("+Z"));
    const Clip variant = test::loadOrFail(QDir(crowd).filePath(QStringLiteral("variant_1.fbx"))).clip;
    EXPECT_NEAR(findBodyRoles(variant).height, plan[QStringLiteral("heightMetres")].toDouble(), 0.03);

    EXPECT_EQ(cli({QStringLiteral("convert"), walk, unity, QStringLiteral("--profile"), QStringLiteral("godot")}).exitCode, 2);
    EXPECT_EQ(cli({QStringLiteral("convert"), walk, unity, QStringLiteral("--height"), QStringLiteral("1.8")}).exitCode, 2); // without --profile
    EXPECT_EQ(cli({QStringLiteral("convert"), walk, unity, QStringLiteral("--profile"), QStringLiteral("unity"), QStringLiteral("--root-motion"),
                   QStringLiteral("float")})
                  .exitCode,
              2);
}

// merge: three shards merge into the single run's manifest (exit 0); a deleted file is named
// with its shard and array task, exit 1, JSON with --json; a folder without shards is an error.
TEST(Cli, MergeChecksTheShardsAndNamesWhatToRerun)
{
    QTemporaryDir dir;
    const QString project = QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo");
    const QString single = dir.filePath(QStringLiteral("single")), farm = dir.filePath(QStringLiteral("farm"));
    const QStringList run{QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("60"), QStringLiteral("--seed"),
                          QStringLiteral("4")};
    ASSERT_EQ(cli(run + QStringList{QStringLiteral("--out"), single}).exitCode, 0);
    for (int i = 1; i <= 3; ++i)
        ASSERT_EQ(cli(run + QStringList{QStringLiteral("--shard"), QStringLiteral("%1/3").arg(i), QStringLiteral("--out"), farm}).exitCode, 0);
    const CliRun merged = cli({QStringLiteral("merge"), farm});
    ASSERT_EQ(merged.exitCode, 0) << merged.err.constData();
    EXPECT_TRUE(merged.out.startsWith("merged 3 shards, 60 variants")) << merged.out.constData();
    EXPECT_EQ(test::fileContents(QDir(farm).filePath(QStringLiteral("manifest.json"))),
              test::fileContents(QDir(single).filePath(QStringLiteral("manifest.json"))));

    ASSERT_TRUE(QFile::remove(QDir(farm).filePath(QStringLiteral("variant_30.bvh"))));
    const CliRun refused = cli({QStringLiteral("merge"), farm});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.out.contains("shard 2/3 (array task 2): variant_30.bvh: missing")) << refused.out.constData();
    const CliRun asJson = cli({QStringLiteral("merge"), farm, QStringLiteral("--json")});
    EXPECT_EQ(asJson.exitCode, 1);
    const QJsonObject report = json(asJson.out);
    EXPECT_FALSE(report[QStringLiteral("ok")].toBool());
    EXPECT_EQ(report[QStringLiteral("rerun")].toArray(), QJsonArray{2});
    EXPECT_EQ(cli({QStringLiteral("merge"), dir.filePath(QStringLiteral("nowhere"))}).exitCode, 1);
    EXPECT_EQ(cli({QStringLiteral("merge")}).exitCode, 2);
}

// The CLI for pipelines: --progress json gives one JSON line per block on stderr (done rising
// to the total); exit codes are 0 done, 1 an input error, 2 a usage error, an unknown option too.
TEST(Cli, ProgressAsJsonAndExitCodes)
{
    QTemporaryDir dir;
    const CliRun run = cli({QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--count"),
                            QStringLiteral("100"), QStringLiteral("--progress"), QStringLiteral("json"), QStringLiteral("--out"),
                            dir.filePath(QStringLiteral("crowd"))});
    ASSERT_EQ(run.exitCode, 0) << run.err.constData();
    int lines = 0, last = 0;
    for (const QByteArray& line : run.err.split('\n')) {
        if (!line.startsWith('{'))
            continue;
        const QJsonObject o = json(line);
        EXPECT_EQ(o[QStringLiteral("command")].toString(), QStringLiteral("amplify"));
        EXPECT_EQ(o[QStringLiteral("total")].toInt(), 100);
        EXPECT_EQ(o[QStringLiteral("shard")].toString(), QStringLiteral("1/1"));
        EXPECT_GT(o[QStringLiteral("done")].toInt(), last);
        last = o[QStringLiteral("done")].toInt();
        ++lines;
    }
    EXPECT_EQ(lines, 4); // four blocks of 25
    EXPECT_EQ(last, 100);
    const QString walk = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    EXPECT_EQ(cli({QStringLiteral("info"), walk}).exitCode, 0);
    EXPECT_EQ(cli({QStringLiteral("info"), dir.filePath(QStringLiteral("missing.bvh"))}).exitCode, 1);
    const CliRun unknown = cli({QStringLiteral("info"), walk, QStringLiteral("--frobnicate")});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_TRUE(unknown.err.contains("frobnicate")) << unknown.err.constData();
    EXPECT_EQ(cli({QStringLiteral("amplify"), QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"), QStringLiteral("--count"), QStringLiteral("5"),
                   QStringLiteral("--progress"), QStringLiteral("xml"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x"))})
                  .exitCode,
              2);
    EXPECT_EQ(cli({QStringLiteral("transmogrify")}).exitCode, 2);
    EXPECT_EQ(cli({QStringLiteral("--version")}).exitCode, 0);
}

// Each command takes its own options and refuses the others' with its usage (exit 2); its
// --help (and `help COMMAND`) prints that usage on stdout; the overview lists every command.
TEST(Cli, EachCommandTakesOnlyItsOwnOptions)
{
    QTemporaryDir dir;
    const QString walk = QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh"), project = QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo");
    const CliRun count = cli({QStringLiteral("info"), walk, QStringLiteral("--count"), QStringLiteral("3")});
    EXPECT_TRUE(usageError(count, "Unknown option 'count'.", "info"));
    EXPECT_TRUE(count.err.contains("\n  -t, --take <take>")) << count.err.constData(); // info's own option is listed
    EXPECT_FALSE(count.err.contains("--count")) << count.err.constData();
    EXPECT_TRUE(count.out.isEmpty());
    // Another command's option, each way round; nothing is written.
    const QString out = dir.filePath(QStringLiteral("x.bvh"));
    EXPECT_TRUE(usageError(cli({QStringLiteral("convert"), walk, out, QStringLiteral("--seed"), QStringLiteral("2")}),
                           "Unknown option 'seed'.", "convert"));
    EXPECT_TRUE(usageError(cli({QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("3"), QStringLiteral("--take"),
                                QStringLiteral("0"), QStringLiteral("--out"), dir.filePath(QStringLiteral("crowd"))}),
                           "Unknown option 'take'.", "amplify"));
    EXPECT_TRUE(usageError(cli({QStringLiteral("genes"), project, QStringLiteral("--json")}), "Unknown option 'json'.", "genes"));
    EXPECT_TRUE(usageError(cli({QStringLiteral("merge"), dir.path(), QStringLiteral("--format"), QStringLiteral("fbx")}),
                           "Unknown option 'format'.", "merge"));
    EXPECT_FALSE(QFile::exists(out));
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("crowd"))));
    // A value for an option that takes none, and a missing value.
    EXPECT_TRUE(usageError(cli({QStringLiteral("info"), walk, QStringLiteral("--take")}), "Missing value after '--take'.", "info"));

    // --help and `help COMMAND`: the same usage, on stdout, exit 0.
    const CliRun help = cli({QStringLiteral("amplify"), QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.startsWith("Usage: motionevo-cli amplify P.motionevo --count N --out DIR")) << help.out.constData();
    for (const char* option : {"--count <N>", "--shard <i/n>", "--progress <text|json>", "--profile <engine>", "--foot-lock <on|off>"})
        EXPECT_TRUE(help.out.contains(option)) << option;
    EXPECT_FALSE(help.out.contains("--take")) << help.out.constData();
    EXPECT_EQ(cli({QStringLiteral("help"), QStringLiteral("amplify")}).out, help.out);
    EXPECT_EQ(cli({QStringLiteral("help"), QStringLiteral("nothing")}).exitCode, 2);

    // The overview names every command once, in the table's order, and the exit codes.
    const CliRun overview = cli({QStringLiteral("--help")});
    EXPECT_EQ(overview.exitCode, 0);
    qsizetype at = 0;
    for (const char* command : {"info", "positions", "body", "convert", "loop", "mirror", "retarget", "init", "genes", "phenotype",
                                "filters", "evolve", "amplify", "merge", "bench", "sheet"}) {
        const qsizetype next = overview.out.indexOf("\n  " + QByteArray(command) + ' ', at);
        EXPECT_GT(next, at - 1) << command << " missing or out of order";
        at = std::max(at, next);
    }
    EXPECT_TRUE(overview.out.contains("Exit codes: 0 done, 1 an input or run error (the message says which), 2 a usage error."));
    const CliRun none = cli({});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_TRUE(none.err.startsWith("motionevo-cli: no command given\nUsage: motionevo-cli COMMAND")) << none.err.constData();
}

TEST(Cli, LoopClosesAMocapWalkAndAmplifyOffsetsOnlyLoops)
{
    QTemporaryDir dir;
    const QString walk = test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh"));
    const QString loop = dir.filePath(QStringLiteral("loop.bvh"));
    const CliRun r = cli({QStringLiteral("loop"), walk, QStringLiteral("--out"), loop, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.constData();
    const QJsonObject report = json(r.out);
    const int start = report[QStringLiteral("start")].toInt(), end = report[QStringLiteral("end")].toInt();
    EXPECT_EQ(report[QStringLiteral("frames")].toInt(), end - start);
    EXPECT_GE((end - start) * test::loadOrFail(walk).clip.motion.frameTime(), 0.8);
    EXPECT_LE(report[QStringLiteral("wrap_after")].toDouble(), report[QStringLiteral("typical_step")].toDouble());
    EXPECT_GT(report[QStringLiteral("wrap_before")].toDouble(), report[QStringLiteral("wrap_after")].toDouble());
    EXPECT_EQ(test::loadOrFail(loop).clip.motion.frameCount(), end - start);
    // --plot: the two panels, each with its wrap marked in the accent colour at the middle.
    const QString plot = dir.filePath(QStringLiteral("wrap.png"));
    ASSERT_EQ(cli({QStringLiteral("loop"), walk, QStringLiteral("--out"), loop, QStringLiteral("--plot"), plot}).exitCode, 0);
    const QImage chart(plot);
    ASSERT_EQ(chart.size(), QSize(960, 420));
    for (int panel = 0; panel < 2; ++panel) {
        int accent = 0;
        for (int y = panel * 210; y < (panel + 1) * 210; ++y)
            for (int x = 470; x < 520; ++x) {
                const QColor c = chart.pixelColor(x, y);
                accent += c.red() > 200 && c.green() > 110 && c.green() < 150 && c.blue() < 80;
            }
        EXPECT_GT(accent, 40) << "panel " << panel;
    }

    // A timing offset on the raw walk is refused and names `loop`; on the loop it runs.
    const QString raw = dir.filePath(QStringLiteral("raw.motionevo")), looped = dir.filePath(QStringLiteral("looped.motionevo"));
    ASSERT_EQ(cli({QStringLiteral("init"), walk, QStringLiteral("--out"), raw}).exitCode, 0);
    ASSERT_EQ(cli({QStringLiteral("init"), loop, QStringLiteral("--out"), looped}).exitCode, 0);
    const QStringList offset{QStringLiteral("--count"), QStringLiteral("3"), QStringLiteral("--timing"), QStringLiteral("offset=0.5")};
    const CliRun refused = cli(QStringList{QStringLiteral("amplify"), raw} + offset + QStringList{QStringLiteral("--out"), dir.filePath(QStringLiteral("a"))});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.err.contains("motionevo-cli loop")) << refused.err.constData();
    const CliRun ran = cli(QStringList{QStringLiteral("amplify"), looped} + offset + QStringList{QStringLiteral("--out"), dir.filePath(QStringLiteral("b"))});
    EXPECT_EQ(ran.exitCode, 0) << ran.err.constData();
    EXPECT_EQ(json(ran.out)[QStringLiteral("variants")].toInt(), 3);

    // A clip without a cycle: exit 1 with the reason.
    const CliRun standing = cli({QStringLiteral("loop"), test::sharedMotion(QStringLiteral("khronos_fox.glb")), QStringLiteral("--out"),
                                 dir.filePath(QStringLiteral("fox.glb"))});
    EXPECT_EQ(standing.exitCode, 1);
    EXPECT_TRUE(standing.err.contains("no cycle found")) << standing.err.constData();
}

TEST(Cli, FootLockIsAnAmplifyOptionRecordedInTheManifest)
{
    QTemporaryDir dir;
    const QString project = dir.filePath(QStringLiteral("walk.motionevo"));
    ASSERT_EQ(cli({QStringLiteral("init"), test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), QStringLiteral("--out"), project}).exitCode, 0);
    const QString on = dir.filePath(QStringLiteral("on")), off = dir.filePath(QStringLiteral("off"));
    ASSERT_EQ(cli({QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("4"), QStringLiteral("--foot-lock"),
                   QStringLiteral("on"), QStringLiteral("--out"), on})
                  .exitCode,
              0);
    ASSERT_EQ(cli({QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("4"), QStringLiteral("--foot-lock"),
                   QStringLiteral("off"), QStringLiteral("--out"), off})
                  .exitCode,
              0);
    // A new project plants the feet unless told not to.
    const QString plain = dir.filePath(QStringLiteral("plain"));
    ASSERT_EQ(cli({QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("4"), QStringLiteral("--out"), plain}).exitCode, 0);
    EXPECT_TRUE(json(fileBytes(on + QStringLiteral("/manifest.json")))[QStringLiteral("footLock")].toBool());
    EXPECT_FALSE(json(fileBytes(off + QStringLiteral("/manifest.json")))[QStringLiteral("footLock")].toBool());
    EXPECT_TRUE(json(fileBytes(plain + QStringLiteral("/manifest.json")))[QStringLiteral("footLock")].toBool());
    EXPECT_EQ(fileBytes(on + QStringLiteral("/variant_1.bvh")), fileBytes(plain + QStringLiteral("/variant_1.bvh")));
    // The same genomes (the lock changes no draw), the legs held: the files differ.
    EXPECT_NE(fileBytes(on + QStringLiteral("/variant_1.bvh")), fileBytes(off + QStringLiteral("/variant_1.bvh")));
    const CliRun bad = cli({QStringLiteral("amplify"), project, QStringLiteral("--count"), QStringLiteral("4"), QStringLiteral("--foot-lock"),
                            QStringLiteral("maybe"), QStringLiteral("--out"), dir.filePath(QStringLiteral("x"))});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.startsWith("motionevo-cli: --foot-lock: expected on or off")) << bad.err.constData();
}
