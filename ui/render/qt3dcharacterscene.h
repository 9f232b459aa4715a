#pragma once

#include "ui/render/characterscene.h"
#include "sketch/charactermesh.h"

#include <QByteArray>
#include <QPointF>
#include <QPointer>
#include <QWidget>

#include <functional>
#include <limits>
#include <optional>
#include <memory>
#include <vector>

namespace Qt3DCore {
class QBuffer;
class QEntity;
}
namespace Qt3DRender {
class QRenderCapture;
}
namespace Qt3DExtras {
class QPerVertexColorMaterial;
class Qt3DWindow;
}

class QWindow;

namespace evo {

// CharacterScene drawn with Qt3D: a Qt3DWindow embedded with QWidget::createWindowContainer.
// Every character is one entity whose single mesh (CharacterMesh) is rebuilt on the CPU on
// each setTime() and uploaded with one QBuffer::setData(); one entity per bone does not keep
// up (750 entities ran at ~6 fps on software OpenGL). In sketchbook mode the mesh holds every
// sketch pose and is written once, when built. Picking is done on the CPU against the same
// bones (Qt3D's object picker misses CPU-updated buffers); mouse events are read with an event
// filter on the Qt3D window. Qt3D needs a real window system (xcb); the offscreen platform
// renders nothing.
class Qt3DCharacterScene final : public CharacterScene {
public:
    explicit Qt3DCharacterScene(QWidget* parent = nullptr);
    ~Qt3DCharacterScene() override;

    void setCharacters(const std::vector<CharacterInstance>& characters) override;
    void setTime(double frame) override;
    double time() const override { return mTime; }
    QWidget* widget() override { return mContainer; }
    void frameAll() override;
    void captureImage(std::function<void(QImage)> done) override;
    SceneHit pick(QPoint widgetPos) const override;
    void setInteraction(SceneInteraction interaction) override { mInteraction = std::move(interaction); }
    void setSketchbook(bool on) override;
    bool sketchbook() const override { return mSketchbook; }
    void frameCharacter(int index) override;
    void setFollowRoot(bool on) override;
    bool followRoot() const override { return mFollowRoot; }

    // Camera moves, as the mouse makes them (left or right drag orbits, middle or Shift+left
    // drag pans, the wheel zooms; F and Home call frameAll()). orbit(): degrees about the
    // vertical through the view centre (positive: the camera goes right) and up over it
    // (positive: from higher; kept within 85° of the horizon). zoom(): the eye's distance to
    // the view centre times `factor` (> 0), kept between 0.05 and 40 body heights.
    void orbit(double yawDegrees, double pitchDegrees);
    void zoom(double factor);
    void pan(QPointF widgetDelta);
    // The point the camera looks at and orbits about, and the eye, in scene units.
    Eigen::Vector3d viewCentre() const;
    Eigen::Vector3d eye() const;

    // Where a joint of the character with this index is drawn now (scene units, at time()); NaN
    // for an index not shown or a joint out of range.
    Eigen::Vector3d jointPosition(int index, int joint) const;
    // The box frameAll() fits for this character: every frame's, or with followRoot() the
    // character as it stands now (its frames with the travel taken out, moved to where its
    // root is now). Empty for an index not shown.
    Eigen::AlignedBox3d frameBounds(int index) const;

    // The view ray through a widget point, and where a scene point appears in the widget (NaN
    // behind the camera), from the camera's current view and projection matrices.
    Ray viewRay(QPointF widgetPos) const;
    QPointF project(const Eigen::Vector3d& scenePoint) const;
    // The window Qt3D draws in and mouse events go to (inside widget()).
    QWindow* renderWindow() const;
    // Vertices in the mesh of the character with this index (0 when it is not shown).
    int meshVertexCount(int index) const;

    int characterCount() const { return int(mCharacters.size()); }
    // Qt3D frames since construction (a QFrameAction's ticks): about 60 a second while idle,
    // when nothing is drawn (on-demand rendering), and one per drawn frame while the poses
    // change every frame, which is when an fps readout means something.
    qint64 frameCount() const { return mFrames; }
    // The Qt3D renderer plugin in use: "opengl" or "rhi" (see chooseRenderer() in the .cpp).
    static QByteArray rendererName();
    // The colour the view is cleared to (where neither ground nor characters are).
    static QColor backgroundColour();

private:
    struct Character;
    class MouseFilter;
    void buildMesh(Character& c);
    void rebuildGround();
    void updateMeshes();
    void requestCaptures();
    void frameBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& facing);
    // The first character's followed joint now (scene units); NaN when none is shown.
    Eigen::Vector3d followedPoint() const;
    void follow();
    const Character* find(int index) const;

    // A new Qt3D window draws its first frames before its shaders and buffers are loaded: blank.
    // Captures asked for earlier wait until this many frames have run.
    static constexpr qint64 kWarmUpFrames = 8;

    QPointer<QWidget> mContainer;
    Qt3DExtras::Qt3DWindow* mWindow = nullptr; // owned by mContainer
    Qt3DCore::QEntity* mRoot = nullptr;
    Qt3DCore::QEntity* mGround = nullptr;
    Qt3DExtras::QPerVertexColorMaterial* mMaterial = nullptr;
    Qt3DRender::QRenderCapture* mCapture = nullptr;
    std::vector<std::unique_ptr<Character>> mCharacters;
    std::vector<std::function<void(QImage)>> mPendingCaptures;
    SceneInteraction mInteraction;
    MouseFilter* mMouseFilter = nullptr; // owned by mWindow
    double mTime = 0.0;
    qint64 mFrames = 0;
    bool mHaveDirection = false;
    bool mFollowRoot = false; // the editor's preview turns it on
    Eigen::Vector3d mFollowed = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    double mBodyHeight = 175.0; // of the tallest character, for zoom limits and pan speed
    std::optional<Skeleton> mShownSkeleton; // the first character's: another one is looked at afresh
    bool mSketchbook = false;
};

} // namespace evo
