#pragma once

// What the Qt3D scene's tests share (test_render, test_previewcamera): the sample walk, image
// capture and colour counting, and the RenderTest fixture that skips without an X server (the
// shared main, tests/support/guimain.cpp: Qt3D needs X, xcb; without $DISPLAY they skip).
//
// EVO_RENDER_SNAPSHOT_DIR=<dir> saves the captured images there as PNG for a look.

#include "libevo/motion/forwardkinematics.h"
#include "tests/support/guimain.h"
#include "ui/render/characterscene.h"
#include "ui/render/qt3dcharacterscene.h"

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QRect>
#include <QSize>
#include <QStringList>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace evo::test {

// The bundled sample walk, its poses and body height, read once.
struct Sample {
    Clip clip;
    std::shared_ptr<const Poses> poses;
    double height = 0.0;
};
const Sample& sample();

// The sample walking in `colour`, moved by `offset`.
CharacterInstance walker(const Eigen::Vector3d& offset, QColor colour);
// A joint's scene position at a whole frame.
Eigen::Vector3d jointAt(const CharacterInstance& c, int frame, int joint);

// The scene's next picture (null when none came within `timeoutMs`).
QImage capture(CharacterScene& scene, int timeoutMs = 30000);
void saveSnapshot(const QImage& image, const QString& name);

// Pixels of a character coloured with hue `hue` (degrees): the ground, grid and background are
// grey-blue (saturation below 0.2), shading keeps the hue.
bool isCharacterPixel(QColor c, double hue, double tolerance);
struct HuePixels {
    qint64 count = 0;
    double meanX = 0, meanY = 0; // in [0, 1] of the image
};
HuePixels huePixels(const QImage& image, double hue, double tolerance);
// Pixels of hue `hue` (degrees, within `tolerance`) and at least `saturation`; their bounding box.
qint64 countHue(const QImage& image, double hue, double tolerance, float saturation, QRect* box = nullptr);
QPointF hueCentroid(const QImage& image, double hue, double tolerance);

// A test of the rendered scene: skipped without an X server; records Qt's warnings meanwhile.
class RenderTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    // A shown scene of `size`, exposed and framed.
    std::unique_ptr<Qt3DCharacterScene> makeScene(const std::vector<CharacterInstance>& characters, QSize size);
    // Whether Qt warned that the RHI's descriptor pool ran out during the test.
    static bool poolExhausted();
    // The warnings Qt printed during the test.
    static const QStringList& messages();
};

} // namespace evo::test
