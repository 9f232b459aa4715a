#include "tests/ui/render/scenetest.h"

#include "libevo/motion/bodyparts.h"
#include "tests/support/testdata.h"

#include <QApplication>
#include <QDir>
#include <QEventLoop>
#include <QTest>
#include <QTimer>

#include <cmath>

namespace evo::test {

namespace {

// Warnings Qt prints while a test runs (the RHI pool failure is a qWarning).
QStringList gMessages;
QtMessageHandler gPreviousHandler = nullptr;
void recordMessage(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
    gMessages << message;
    if (gPreviousHandler)
        gPreviousHandler(type, context, message);
}

} // namespace

const Sample& sample()
{
    static const Sample s = [] {
        Sample r;
        r.clip = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
        r.poses = std::make_shared<const Poses>(computePoses(r.clip, true));
        r.height = bodyHeight(r.clip.skeleton);
        return r;
    }();
    return s;
}

CharacterInstance walker(const Eigen::Vector3d& offset, QColor colour)
{
    const Sample& s = sample();
    CharacterInstance c;
    c.skeleton = &s.clip.skeleton;
    c.poses = s.poses;
    c.colour = colour;
    c.offset = offset;
    return c;
}

Eigen::Vector3d jointAt(const CharacterInstance& c, int frame, int joint)
{
    return sceneAxes(upAxis(*c.skeleton)) * c.poses->position(frame, joint) + c.offset;
}

QImage capture(CharacterScene& scene, int timeoutMs)
{
    QImage result;
    bool done = false;
    QEventLoop loop;
    scene.captureImage([&](QImage image) {
        result = std::move(image);
        done = true;
        loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    if (!done)
        loop.exec();
    return result;
}

void saveSnapshot(const QImage& image, const QString& name)
{
    const QString dir = qEnvironmentVariable("EVO_RENDER_SNAPSHOT_DIR");
    if (!dir.isEmpty() && !image.isNull())
        image.save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

bool isCharacterPixel(QColor c, double hue, double tolerance)
{
    float h, s, v;
    c.getHsvF(&h, &s, &v);
    if (h < 0 || s < 0.4f || v < 0.15f)
        return false;
    const double d = std::abs(std::remainder(h * 360.0 - hue, 360.0));
    return d <= tolerance;
}

HuePixels huePixels(const QImage& image, double hue, double tolerance)
{
    HuePixels r;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            if (isCharacterPixel(image.pixelColor(x, y), hue, tolerance)) {
                ++r.count;
                r.meanX += x;
                r.meanY += y;
            }
    if (r.count > 0) {
        r.meanX /= double(r.count) * image.width();
        r.meanY /= double(r.count) * image.height();
    }
    return r;
}

qint64 countHue(const QImage& image, double hue, double tolerance, float saturation, QRect* box)
{
    qint64 n = 0;
    QRect r;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            float h, s, v;
            image.pixelColor(x, y).getHsvF(&h, &s, &v);
            if (h < 0 || s < saturation || v < 0.15f || std::abs(std::remainder(h * 360.0 - hue, 360.0)) > tolerance)
                continue;
            ++n;
            r |= QRect(x, y, 1, 1);
        }
    if (box)
        *box = r;
    return n;
}

QPointF hueCentroid(const QImage& image, double hue, double tolerance)
{
    const HuePixels p = huePixels(image, hue, tolerance);
    return {p.meanX * image.width(), p.meanY * image.height()};
}

void RenderTest::SetUp()
{
    if (!haveDisplay())
        GTEST_SKIP() << "Qt3D needs an X server: run under xvfb-run with QT_QPA_PLATFORM=xcb";
    ASSERT_FALSE(sample().clip.skeleton.joints().empty());
    gMessages.clear();
    gPreviousHandler = qInstallMessageHandler(recordMessage);
}

void RenderTest::TearDown()
{
    if (haveDisplay())
        qInstallMessageHandler(gPreviousHandler);
}

std::unique_ptr<Qt3DCharacterScene> RenderTest::makeScene(const std::vector<CharacterInstance>& characters, QSize size)
{
    auto scene = std::make_unique<Qt3DCharacterScene>();
    scene->widget()->resize(size);
    scene->widget()->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(scene->widget()));
    scene->setCharacters(characters);
    scene->frameAll();
    return scene;
}

bool RenderTest::poolExhausted()
{
    for (const QString& m : gMessages)
        if (m.contains(QStringLiteral("max is 64")) || m.contains(QStringLiteral("exhausted")))
            return true;
    return false;
}

const QStringList& RenderTest::messages()
{
    return gMessages;
}

} // namespace evo::test
