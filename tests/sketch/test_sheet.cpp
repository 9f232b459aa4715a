// Contact sheets from files, folders and projects (offscreen: no display needed).

#include "sketch/sheet.h"
#include "tests/support/testdata.h"

#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"

#include <QFile>
#include <QGuiApplication>
#include <QTemporaryDir>
#include <gtest/gtest.h>

using namespace evo;

namespace {

// How many pixels of a cell differ from the paper colour of its top-left corner.
int inkIn(const QImage& sheet, const QRect& cell)
{
    const QRgb paper = sheet.pixel(cell.topLeft() + QPoint(3, 3));
    int ink = 0;
    for (int y = cell.top() + 2; y < cell.bottom() - 1; ++y)
        for (int x = cell.left() + 2; x < cell.right() - 1; ++x)
            ink += sheet.pixel(x, y) != paper;
    return ink;
}

} // namespace

TEST(Sheet, AFolderIsDrawnInNameOrderAndBadFilesAreSkipped)
{
    QTemporaryDir dir;
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    for (const char* name : {"variant_10.bvh", "variant_2.bvh", "variant_1.bvh"})
        ASSERT_TRUE(writeMotionFile(dir.filePath(QString::fromLatin1(name)), walk).ok());
    QFile broken(dir.filePath(QStringLiteral("variant_3.bvh")));
    ASSERT_TRUE(broken.open(QIODevice::WriteOnly));
    broken.write("HIERARCHY\nROOT Hips\n{\n");
    broken.close();
    QFile notes(dir.filePath(QStringLiteral("notes.txt")));
    ASSERT_TRUE(notes.open(QIODevice::WriteOnly));
    notes.write("not a motion");
    notes.close();

    QStringList warnings;
    auto motions = gatherSheetMotions(dir.path(), 100, &warnings);
    ASSERT_TRUE(motions.ok()) << motions.error().message.toStdString();
    ASSERT_EQ(motions.value().size(), 3u);
    EXPECT_EQ(motions.value()[0].label, QStringLiteral("variant_1.bvh"));
    EXPECT_EQ(motions.value()[1].label, QStringLiteral("variant_2.bvh"));
    EXPECT_EQ(motions.value()[2].label, QStringLiteral("variant_10.bvh"));
    ASSERT_EQ(warnings.size(), 1);
    EXPECT_TRUE(warnings[0].startsWith(QStringLiteral("variant_3.bvh: skipped: "))) << warnings[0].toStdString();

    // Limited to two: the third is left out with a warning.
    warnings.clear();
    auto two = gatherSheetMotions(dir.path(), 2, &warnings);
    ASSERT_TRUE(two.ok());
    EXPECT_EQ(two.value().size(), 2u);
    EXPECT_EQ(warnings.size(), 1);

    // Three motions: 2 columns (as square as 3 allows), 2 rows.
    const QImage sheet = drawSheet(motions.value(), QSize(200, 150));
    ASSERT_EQ(sheet.size(), QSize(400, 300));
    EXPECT_GT(inkIn(sheet, QRect(0, 0, 200, 150)), 500);
    EXPECT_GT(inkIn(sheet, QRect(0, 150, 200, 150)), 500);
    EXPECT_EQ(inkIn(sheet, QRect(200, 150, 200, 150)), 0); // the fourth cell is empty paper
}

TEST(Sheet, AProjectShowsItsLibrary)
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    ASSERT_TRUE(project.ok());
    QTemporaryDir dir;
    const QString plain = dir.filePath(QStringLiteral("plain.motionevo"));
    ASSERT_TRUE(saveProject(plain, project.value()).ok());
    auto one = gatherSheetMotions(plain);
    ASSERT_TRUE(one.ok());
    ASSERT_EQ(one.value().size(), 1u); // no library: the input
    EXPECT_EQ(one.value()[0].label, QStringLiteral("plain"));
    EXPECT_EQ(one.value()[0].clip, project.value().input);

    auto session = openSession(project.value());
    ASSERT_TRUE(session.ok());
    ASSERT_TRUE(session.value().breed({}).ok());
    ASSERT_TRUE(session.value().addToLibrary(3, QStringLiteral("Strut")).ok());
    ASSERT_TRUE(session.value().addToLibrary(8, QStringLiteral("Sway")).ok());
    Project evolved = project.value();
    storeSession(session.value(), evolved);
    const QString path = dir.filePath(QStringLiteral("evolved.motionevo"));
    ASSERT_TRUE(saveProject(path, evolved).ok());
    auto motions = gatherSheetMotions(path);
    ASSERT_TRUE(motions.ok());
    ASSERT_EQ(motions.value().size(), 2u);
    EXPECT_EQ(motions.value()[0].label, QStringLiteral("Strut"));
    EXPECT_EQ(motions.value()[1].label, QStringLiteral("Sway"));
    EXPECT_EQ(motions.value()[1].clip.motion, session.value().motionOf(8));
}

TEST(Sheet, NothingToDrawIsAnError)
{
    QTemporaryDir dir;
    auto none = gatherSheetMotions(dir.path());
    ASSERT_FALSE(none.ok());
    EXPECT_EQ(none.error().message, QStringLiteral("no motion file in this folder could be read"));
    auto missing = gatherSheetMotions(dir.filePath(QStringLiteral("nope.bvh")));
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().message, QStringLiteral("no such file or folder"));
    EXPECT_TRUE(drawSheet({}).isNull());
}
