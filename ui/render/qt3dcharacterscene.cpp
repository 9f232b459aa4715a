#include "ui/render/qt3dcharacterscene.h"

#include "sketch/charactermesh.h"

#include "libevo/motion/bodyparts.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QPerVertexColorMaterial>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DLogic/QFrameAction>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>

#include <QCursor>
#include <QImage>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

namespace evo {

namespace {

// The key light comes from above, front and left of a character facing +Z; a dim fill from the
// other side keeps the shadowed side readable. The intensities sum to 1: see CharacterMesh.
const QVector3D kKeyDirection = QVector3D(0.35f, -1.0f, -0.5f).normalized();
constexpr float kKeyIntensity = 0.7f;
const QVector3D kFillDirection = QVector3D(-0.6f, -0.4f, 0.7f).normalized();
constexpr float kFillIntensity = 0.3f;

// Picking: a ray hits a bone passing within its radius plus this much (body heights) plus
// kPickPixels on screen at the bone's distance.
constexpr double kPickSlack = 0.01;
constexpr double kPickPixels = 3.0;
// A press and release of one button closer than this (Manhattan, logical pixels) is a click.
constexpr double kClickSlop = 4.0;

Eigen::Matrix4d toEigen(const QMatrix4x4& m)
{
    Eigen::Matrix4d e;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            e(r, c) = m(r, c);
    return e;
}

// How Qt3D's per-vertex-colour shader lights a surface facing up: c * (1 + kUpDiffuse).
float upDiffuse()
{
    return kKeyIntensity * std::max(0.0f, -kKeyDirection.y()) + kFillIntensity * std::max(0.0f, -kFillDirection.y());
}

// The vertex colour (half strength, see CharacterMesh) for ground that should appear as `c`.
void groundColour(QColor c, float rgb[3])
{
    const float scale = 1.0f / (1.0f + upDiffuse());
    rgb[0] = float(c.redF()) * scale;
    rgb[1] = float(c.greenF()) * scale;
    rgb[2] = float(c.blueF()) * scale;
}

// Renderer choice: Qt3D's legacy OpenGL renderer plugin, not the RHI renderer that Qt 6 uses by
// default. Qt 6.4.2's RHI renderer can run out of resource update batches on long playback
// ("Resource update batch pool exhausted (max is 64)", fixed in 6.4.3), and Debian 12 ships
// exactly 6.4.2. With one dynamic buffer per character we could not make it fail here (2,500
// frames of 25 characters, 300 of 100, a hidden window, updateData() instead of setData(), 300
// replacements of all characters), and it was about 15 % faster with 25 characters at 1280 x 800 on
// llvmpipe; but its captures come back upside down on OpenGL, and the OpenGL renderer has no
// such pool at all, draws the same material and passes the same tests. Qt3D reads
// QT3D_RENDERER when the first render aspect is registered, so this runs before the first
// Qt3DWindow exists. A value the user set wins: QT3D_RENDERER=rhi works (captures are flipped
// back in requestCaptures()).
void chooseRenderer()
{
    if (qEnvironmentVariableIsEmpty("QT3D_RENDERER"))
        qputenv("QT3D_RENDERER", "opengl");
}

// A nice grid spacing: 1, 2 or 5 times a power of ten, at most `value`.
double niceStep(double value)
{
    const double p = std::pow(10.0, std::floor(std::log10(value)));
    for (double m : {5.0, 2.0, 1.0})
        if (m * p <= value)
            return m * p;
    return p;
}

struct MeshNodes {
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QBuffer* vertices = nullptr;
};

// An entity drawing `vertexCount` vertices (position + normal floats, colour floats), indexed
// when `indices` is not empty.
MeshNodes makeMesh(Qt3DCore::QNode* parent, Qt3DRender::QMaterial* material,
                   Qt3DRender::QGeometryRenderer::PrimitiveType type, int vertexCount,
                   const QByteArray& vertexBytes, const QByteArray& colourBytes,
                   const std::vector<std::uint32_t>& indices, bool dynamic)
{
    using Qt3DCore::QAttribute;
    MeshNodes nodes;
    nodes.entity = new Qt3DCore::QEntity(parent);
    auto* geometry = new Qt3DCore::QGeometry(nodes.entity);

    nodes.vertices = new Qt3DCore::QBuffer(geometry);
    nodes.vertices->setUsage(dynamic ? Qt3DCore::QBuffer::StreamDraw : Qt3DCore::QBuffer::StaticDraw);
    nodes.vertices->setData(vertexBytes);
    auto* colours = new Qt3DCore::QBuffer(geometry);
    colours->setData(colourBytes);

    auto addAttribute = [&](const QString& name, Qt3DCore::QBuffer* buffer, uint size, uint stride, uint offset) {
        auto* a = new QAttribute(geometry);
        a->setName(name);
        a->setAttributeType(QAttribute::VertexAttribute);
        a->setVertexBaseType(QAttribute::Float);
        a->setVertexSize(size);
        a->setBuffer(buffer);
        a->setByteStride(stride);
        a->setByteOffset(offset);
        a->setCount(uint(vertexCount));
        geometry->addAttribute(a);
        return a;
    };
    constexpr uint stride = CharacterMesh::kFloatsPerVertex * sizeof(float);
    QAttribute* position = addAttribute(QAttribute::defaultPositionAttributeName(), nodes.vertices, 3, stride, 0);
    addAttribute(QAttribute::defaultNormalAttributeName(), nodes.vertices, 3, stride, 3 * sizeof(float));
    addAttribute(QAttribute::defaultColorAttributeName(), colours, 3, CharacterMesh::kFloatsPerColour * sizeof(float), 0);
    geometry->setBoundingVolumePositionAttribute(position);

    auto* renderer = new Qt3DRender::QGeometryRenderer(nodes.entity);
    renderer->setPrimitiveType(type);
    renderer->setGeometry(geometry);
    if (!indices.empty()) {
        auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
        indexBuffer->setData(QByteArray(reinterpret_cast<const char*>(indices.data()),
                                        qsizetype(indices.size() * sizeof(std::uint32_t))));
        auto* a = new QAttribute(geometry);
        a->setAttributeType(QAttribute::IndexAttribute);
        a->setVertexBaseType(QAttribute::UnsignedInt);
        a->setVertexSize(1);
        a->setBuffer(indexBuffer);
        a->setCount(uint(indices.size()));
        geometry->addAttribute(a);
        renderer->setVertexCount(int(indices.size()));
    } else {
        renderer->setVertexCount(vertexCount);
    }
    nodes.entity->addComponent(renderer);
    nodes.entity->addComponent(material);
    return nodes;
}

void addLight(Qt3DCore::QNode* parent, const QVector3D& direction, float intensity)
{
    auto* entity = new Qt3DCore::QEntity(parent);
    auto* light = new Qt3DRender::QDirectionalLight(entity);
    light->setWorldDirection(direction);
    light->setIntensity(intensity);
    light->setColor(Qt::white);
    entity->addComponent(light);
}

} // namespace

struct Qt3DCharacterScene::Character {
    int index = -1; // in the vector given to setCharacters()
    Skeleton skeleton; // kept to rebuild the mesh when the sketchbook mode changes
    MeshStyle style;
    std::vector<double> sketchFrames;
    CharacterMesh mesh;
    std::shared_ptr<const Poses> poses;
    Eigen::Vector3d offset;
    int followJoint = 0;            // the pelvis, else the root
    Eigen::AlignedBox3d stillBounds; // bounds with the ground travel taken out (frame 0 where it is)
    double speed = 1.0; // frames of `poses` per frame of the scene's time
    Eigen::AlignedBox3d bounds;
    Qt3DCore::QEntity* entity = nullptr;
    Qt3DCore::QBuffer* vertices = nullptr;
    QByteArray vertexBytes; // reused each frame; detaches only while Qt3D still holds the last one
};

// Turns the render window's mouse events into SceneInteraction calls and camera moves (left or
// right drag orbits about the view centre, middle or Shift+left drag pans, the wheel zooms, F
// and Home frame the characters).
class Qt3DCharacterScene::MouseFilter final : public QObject {
public:
    MouseFilter(Qt3DCharacterScene& scene, QObject* parent)
        : QObject(parent)
        , mScene(scene)
    {
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void hover(QPointF pos, QPoint globalPos);

    Qt3DCharacterScene& mScene;
    Qt::MouseButton mPressed = Qt::NoButton; // the only button held, while it may still be a click
    QPointF mPressPos;
    bool mMoved = false;
    bool mDoubleClicked = false; // the current press is the second of a double click
    QPointF mHoverPos = QPointF(-1e9, -1e9);
    SceneHit mHover;
    QPointF mDragPos; // the last position of a camera drag
};

bool Qt3DCharacterScene::MouseFilter::eventFilter(QObject* watched, QEvent* event)
{
    const SceneInteraction& callbacks = mScene.mInteraction;
    switch (event->type()) {
    case QEvent::MouseButtonPress: {
        const auto* e = static_cast<QMouseEvent*>(event);
        const bool single = e->buttons() == e->button() && (e->button() == Qt::LeftButton || e->button() == Qt::RightButton);
        mPressed = single ? e->button() : Qt::NoButton; // two buttons held zoom: no click
        mPressPos = e->position();
        mDragPos = e->position();
        mMoved = false;
        mDoubleClicked = false;
        break;
    }
    case QEvent::MouseButtonDblClick: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton && mPressed == Qt::LeftButton) {
            mDoubleClicked = true;
            if (auto f = callbacks.doubleClicked)
                f(mScene.pick(e->position().toPoint()));
        }
        break;
    }
    case QEvent::MouseMove: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->buttons() == Qt::NoButton) {
            hover(e->position(), e->globalPosition().toPoint());
            break;
        }
        if ((e->position() - mPressPos).manhattanLength() > kClickSlop)
            mMoved = true;
        const QPointF delta = e->position() - mDragPos;
        mDragPos = e->position();
        const bool panning = (e->buttons() & Qt::MiddleButton)
                             || ((e->buttons() & Qt::LeftButton) && (e->modifiers() & Qt::ShiftModifier));
        if (panning)
            mScene.pan(delta);
        else if (e->buttons() & (Qt::LeftButton | Qt::RightButton))
            mScene.orbit(-0.4 * delta.x(), 0.4 * delta.y());
        break;
    }
    case QEvent::Wheel: {
        const auto* e = static_cast<QWheelEvent*>(event);
        const double steps = e->angleDelta().y() / 120.0; // one notch: 15 degrees of the wheel
        if (steps != 0.0)
            mScene.zoom(std::pow(0.85, steps));
        return true;
    }
    case QEvent::KeyPress: {
        const auto* e = static_cast<QKeyEvent*>(event);
        if ((e->key() == Qt::Key_F || e->key() == Qt::Key_Home) && !(e->modifiers() & (Qt::ControlModifier | Qt::ShiftModifier | Qt::AltModifier))) {
            mScene.frameAll();
            return true;
        }
        break;
    }
    case QEvent::MouseButtonRelease: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() != mPressed)
            break;
        mPressed = Qt::NoButton;
        if (mMoved || (e->position() - mPressPos).manhattanLength() > kClickSlop)
            break;
        if (e->button() == Qt::LeftButton && !mDoubleClicked) {
            if (auto f = callbacks.clicked)
                f(mScene.pick(e->position().toPoint()), e->modifiers());
        } else if (e->button() == Qt::RightButton) {
            if (auto f = callbacks.contextMenu)
                f(mScene.pick(e->position().toPoint()), e->globalPosition().toPoint());
        }
        break;
    }
    case QEvent::Leave:
        mHoverPos = QPointF(-1e9, -1e9);
        if (mHover != SceneHit{}) {
            mHover = {};
            if (auto f = callbacks.hovered)
                f(mHover, QCursor::pos());
        }
        break;
    default:
        break;
    }
    return QObject::eventFilter(watched, event);
}

void Qt3DCharacterScene::MouseFilter::hover(QPointF pos, QPoint globalPos)
{
    if (!mScene.mInteraction.hovered)
        return;
    const SceneHit hit = mScene.pick(pos.toPoint());
    if (pos == mHoverPos && hit == mHover)
        return;
    mHoverPos = pos;
    mHover = hit;
    if (auto f = mScene.mInteraction.hovered)
        f(hit, globalPos);
}

QColor markColour(CharacterMark mark)
{
    switch (mark) {
    case CharacterMark::Replaced: return QColor(70, 140, 230);
    case CharacterMark::BestEffort: return QColor(220, 60, 60);
    case CharacterMark::None: break;
    }
    return {};
}

std::unique_ptr<CharacterScene> createCharacterScene(QWidget* parent)
{
    return std::make_unique<Qt3DCharacterScene>(parent);
}

QByteArray Qt3DCharacterScene::rendererName()
{
    chooseRenderer();
    const QByteArray name = qgetenv("QT3D_RENDERER");
    return name.isEmpty() ? QByteArray("rhi") : name;
}

QColor Qt3DCharacterScene::backgroundColour()
{
    return QColor(42, 46, 52);
}

Qt3DCharacterScene::Qt3DCharacterScene(QWidget* parent)
{
    chooseRenderer();
    mWindow = new Qt3DExtras::Qt3DWindow();
    mContainer = QWidget::createWindowContainer(mWindow, parent);
    mContainer->setMinimumSize(160, 120);
    mContainer->setFocusPolicy(Qt::ClickFocus);

    // Render only when something changed: an idle view costs nothing on software GL.
    mWindow->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);
    auto* forward = mWindow->defaultFrameGraph();
    forward->setClearColor(backgroundColour());
    forward->setFrustumCullingEnabled(false); // a few dozen entities, each its own moving box
    mCapture = new Qt3DRender::QRenderCapture();
    forward->setParent(mCapture);
    mWindow->setActiveFrameGraph(mCapture);

    mRoot = new Qt3DCore::QEntity();
    mMaterial = new Qt3DExtras::QPerVertexColorMaterial(mRoot);
    addLight(mRoot, kKeyDirection, kKeyIntensity);
    addLight(mRoot, kFillDirection, kFillIntensity);
    auto* frames = new Qt3DLogic::QFrameAction(mRoot);
    QObject::connect(frames, &Qt3DLogic::QFrameAction::triggered, frames, [this](float) {
        if (++mFrames == kWarmUpFrames && !mPendingCaptures.empty())
            requestCaptures();
    });
    mRoot->addComponent(frames);

    Qt3DRender::QCamera* camera = mWindow->camera();
    camera->setProjectionType(Qt3DRender::QCameraLens::PerspectiveProjection);
    camera->setFieldOfView(35.0f);
    camera->setNearPlane(1.0f);
    camera->setFarPlane(10000.0f);
    camera->setUpVector(QVector3D(0, 1, 0));
    camera->setPosition(QVector3D(300, 200, 500));
    camera->setViewCenter(QVector3D(0, 90, 0));

    rebuildGround();
    mWindow->setRootEntity(mRoot);

    mMouseFilter = new MouseFilter(*this, mWindow);
    mWindow->installEventFilter(mMouseFilter);
}

Qt3DCharacterScene::~Qt3DCharacterScene()
{
    // The container owns the window, which owns any pending capture replies. Qt3DWindow gives
    // its internal root (holding our scene) to its aspect engine, which deletes it, only once the
    // window has been shown: a scene that was never shown would leak everything we built, so our
    // part is taken back and deleted here, which is as right for a shown window.
    if (mContainer) {
        mWindow->setRootEntity(nullptr);
        delete mRoot;
    }
    delete mContainer.data();
}

void Qt3DCharacterScene::setCharacters(const std::vector<CharacterInstance>& characters)
{
    if (!mContainer)
        return;
    for (auto& c : mCharacters)
        delete c->entity;
    mCharacters.clear();
    for (size_t i = 0; i < characters.size(); ++i) {
        const CharacterInstance& in = characters[i];
        if (!in.skeleton || !in.poses || in.poses->frameCount < 1 || in.skeleton->jointCount() == 0
            || in.poses->jointCount != in.skeleton->jointCount()
            || in.poses->positions.size() != size_t(in.poses->frameCount) * size_t(in.poses->jointCount)
            || in.poses->rotations.size() != in.poses->positions.size()) {
            qWarning("CharacterScene: character %zu has no skeleton or no poses that fit it; skipped", i);
            continue;
        }
        auto c = std::make_unique<Character>();
        c->index = int(i);
        c->skeleton = *in.skeleton;
        c->style.colour = in.colour;
        c->style.jointColours = in.jointColours;
        c->style.highlighted = in.highlighted;
        c->style.body = in.body;
        c->style.markColour = markColour(in.mark);
        c->sketchFrames = sketchFrames(in.poses->frameCount);
        c->poses = in.poses;
        c->offset = in.offset;
        c->speed = std::isfinite(in.speed) && in.speed > 0 ? in.speed : 1.0;
        const BodyLandmarks marks = bodyLandmarks(c->skeleton, bodyParts(c->skeleton));
        c->followJoint = marks.pelvis >= 0 ? marks.pelvis : 0;
        buildMesh(*c);
        mCharacters.push_back(std::move(c));
    }
    // Another clip (not the same one with other genes) is looked at afresh, from its front.
    if (!mCharacters.empty()) {
        if (mShownSkeleton && !(*mShownSkeleton == mCharacters.front()->skeleton))
            mHaveDirection = false;
        mShownSkeleton = mCharacters.front()->skeleton;
    }
    mBodyHeight = 0.0;
    for (const auto& c : mCharacters)
        mBodyHeight = std::max(mBodyHeight, c->mesh.bodyHeight());
    if (!(mBodyHeight > 0.0))
        mBodyHeight = 175.0;
    mFollowed = followedPoint();
    rebuildGround();
}

void Qt3DCharacterScene::setFollowRoot(bool on)
{
    mFollowRoot = on;
    mFollowed = followedPoint();
}

Eigen::Vector3d Qt3DCharacterScene::jointPosition(int index, int joint) const
{
    const Character* c = find(index);
    if (!c || joint < 0 || joint >= c->poses->jointCount)
        return Eigen::Vector3d::Constant(qQNaN());
    const FrameBlend b = loopedFrame(c->poses->frameCount, mTime * c->speed);
    const Eigen::Vector3d p = (1.0 - b.weight) * c->poses->position(b.first, joint) + b.weight * c->poses->position(b.second, joint);
    return c->mesh.axes() * p + c->offset;
}

Eigen::Vector3d Qt3DCharacterScene::followedPoint() const
{
    if (mCharacters.empty())
        return Eigen::Vector3d::Constant(qQNaN());
    return jointPosition(mCharacters.front()->index, mCharacters.front()->followJoint);
}

Eigen::AlignedBox3d Qt3DCharacterScene::frameBounds(int index) const
{
    const Character* c = find(index);
    if (!c)
        return {};
    if (!mFollowRoot || mSketchbook)
        return c->bounds;
    // Where the followed joint is now, less where it is in the travel-free poses (frame 0's
    // place, its height as it is now): horizontal only.
    Eigen::Vector3d now = jointPosition(index, c->followJoint);
    const Eigen::Vector3d start = c->mesh.axes() * c->poses->position(0, c->followJoint) + c->offset;
    Eigen::Vector3d shift = now - start;
    shift.y() = 0.0;
    Eigen::AlignedBox3d box = c->stillBounds;
    box.translate(shift);
    return box;
}

// Keeps the followed joint where it was on screen: the eye and the view centre move with it
// over the ground.
void Qt3DCharacterScene::follow()
{
    const Eigen::Vector3d now = followedPoint();
    if (mFollowRoot && !mSketchbook && now.allFinite() && mFollowed.allFinite()) {
        Eigen::Vector3d d = now - mFollowed;
        d.y() = 0.0;
        if (d.squaredNorm() > 0.0) {
            Qt3DRender::QCamera* camera = mWindow->camera();
            const QVector3D q(float(d.x()), float(d.y()), float(d.z()));
            camera->setPosition(camera->position() + q);
            camera->setViewCenter(camera->viewCenter() + q);
        }
    }
    mFollowed = now;
}

void Qt3DCharacterScene::orbit(double yawDegrees, double pitchDegrees)
{
    if (!mContainer)
        return;
    Qt3DRender::QCamera* camera = mWindow->camera();
    const Eigen::Vector3d centre = viewCentre();
    Eigen::Vector3d toEye = eye() - centre;
    const double distance = toEye.norm();
    if (!(distance > 0.0))
        return;
    constexpr double deg = std::numbers::pi / 180.0;
    double yaw = std::atan2(toEye.x(), toEye.z()) + yawDegrees * deg;
    double pitch = std::asin(std::clamp(toEye.y() / distance, -1.0, 1.0)) + pitchDegrees * deg;
    pitch = std::clamp(pitch, -85.0 * deg, 85.0 * deg);
    toEye = distance * Eigen::Vector3d(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    const Eigen::Vector3d e = centre + toEye;
    camera->setUpVector(QVector3D(0, 1, 0));
    camera->setPosition(QVector3D(float(e.x()), float(e.y()), float(e.z())));
    camera->setViewCenter(QVector3D(float(centre.x()), float(centre.y()), float(centre.z())));
    mHaveDirection = true;
}

void Qt3DCharacterScene::zoom(double factor)
{
    if (!mContainer || !(factor > 0.0) || !std::isfinite(factor))
        return;
    Qt3DRender::QCamera* camera = mWindow->camera();
    const Eigen::Vector3d centre = viewCentre();
    const Eigen::Vector3d toEye = eye() - centre;
    const double distance = toEye.norm();
    if (!(distance > 0.0))
        return;
    const double wanted = std::clamp(distance * factor, 0.05 * mBodyHeight, 40.0 * mBodyHeight);
    const Eigen::Vector3d e = centre + toEye * (wanted / distance);
    camera->setPosition(QVector3D(float(e.x()), float(e.y()), float(e.z())));
    camera->setNearPlane(float(std::max(0.01 * mBodyHeight, 1e-3 * wanted)));
    camera->setFarPlane(float(wanted + 60.0 * mBodyHeight));
}

void Qt3DCharacterScene::pan(QPointF widgetDelta)
{
    if (!mContainer || mWindow->height() <= 0)
        return;
    Qt3DRender::QCamera* camera = mWindow->camera();
    const Eigen::Vector3d centre = viewCentre();
    const Eigen::Vector3d toEye = eye() - centre;
    const double distance = toEye.norm();
    const Eigen::Vector3d forward = -toEye.normalized();
    Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitY());
    if (right.norm() < 1e-6)
        return;
    right.normalize();
    const Eigen::Vector3d up = right.cross(forward);
    // A scene point at the view centre stays under the mouse.
    const double perPixel = 2.0 * distance * std::tan(0.5 * camera->fieldOfView() * std::numbers::pi / 180.0) / mWindow->height();
    const Eigen::Vector3d d = (-widgetDelta.x() * right + widgetDelta.y() * up) * perPixel;
    const QVector3D q(float(d.x()), float(d.y()), float(d.z()));
    camera->setPosition(camera->position() + q);
    camera->setViewCenter(camera->viewCenter() + q);
}

Eigen::Vector3d Qt3DCharacterScene::viewCentre() const
{
    if (!mContainer)
        return Eigen::Vector3d::Zero();
    const QVector3D v = mWindow->camera()->viewCenter();
    return {v.x(), v.y(), v.z()};
}

Eigen::Vector3d Qt3DCharacterScene::eye() const
{
    if (!mContainer)
        return Eigen::Vector3d::Zero();
    const QVector3D v = mWindow->camera()->position();
    return {v.x(), v.y(), v.z()};
}

// (Re)creates the character's mesh and entity for the current mode: animated (a stream buffer
// rewritten by setTime()) or sketchbook (every sketch pose, written once).
void Qt3DCharacterScene::buildMesh(Character& c)
{
    delete c.entity;
    c.style.poseCount = mSketchbook ? int(c.sketchFrames.size()) : 1;
    if (!c.style.body && c.poses)
        c.style.body = bodyFrame(c.skeleton, *c.poses); // the way it stands in its frames
    c.mesh = CharacterMesh(c.skeleton, c.style);
    c.bounds = c.mesh.bounds(*c.poses, c.offset);
    c.stillBounds = c.mesh.bounds(*inPlace(c.poses, c.style.body->upAxis, c.mesh.bodyHeight()), c.offset);
    c.vertexBytes = QByteArray(qsizetype(c.mesh.vertexCount()) * CharacterMesh::kFloatsPerVertex * qsizetype(sizeof(float)), Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(c.vertexBytes.data());
    if (mSketchbook)
        c.mesh.writePoses(*c.poses, c.sketchFrames, c.offset, out);
    else
        c.mesh.writeVertices(*c.poses, mTime, c.offset, out);
    const std::vector<float>& colours = c.mesh.colours();
    const QByteArray colourBytes(reinterpret_cast<const char*>(colours.data()), qsizetype(colours.size() * sizeof(float)));
    const MeshNodes nodes = makeMesh(mRoot, mMaterial, Qt3DRender::QGeometryRenderer::Triangles, c.mesh.vertexCount(),
                                     c.vertexBytes, colourBytes, c.mesh.indices(), !mSketchbook);
    c.entity = nodes.entity;
    c.vertices = nodes.vertices;
}

void Qt3DCharacterScene::setSketchbook(bool on)
{
    if (on == mSketchbook)
        return;
    mSketchbook = on;
    if (!mContainer)
        return;
    for (auto& c : mCharacters)
        buildMesh(*c);
}

const Qt3DCharacterScene::Character* Qt3DCharacterScene::find(int index) const
{
    for (const auto& c : mCharacters)
        if (c->index == index)
            return c.get();
    return nullptr;
}

int Qt3DCharacterScene::meshVertexCount(int index) const
{
    const Character* c = find(index);
    return c ? c->mesh.vertexCount() : 0;
}

QWindow* Qt3DCharacterScene::renderWindow() const
{
    return mContainer ? mWindow : nullptr;
}

Ray Qt3DCharacterScene::viewRay(QPointF widgetPos) const
{
    if (!mContainer)
        return {};
    const Qt3DRender::QCamera* camera = mWindow->camera();
    return viewportRay(toEigen(camera->viewMatrix()), toEigen(camera->projectionMatrix()),
                       Eigen::Vector2d(mWindow->width(), mWindow->height()), Eigen::Vector2d(widgetPos.x(), widgetPos.y()));
}

QPointF Qt3DCharacterScene::project(const Eigen::Vector3d& scenePoint) const
{
    if (!mContainer)
        return {qQNaN(), qQNaN()};
    const Qt3DRender::QCamera* camera = mWindow->camera();
    const Eigen::Vector2d p = projectToViewport(toEigen(camera->viewMatrix()), toEigen(camera->projectionMatrix()),
                                                Eigen::Vector2d(mWindow->width(), mWindow->height()), scenePoint);
    return {p.x(), p.y()};
}

SceneHit Qt3DCharacterScene::pick(QPoint widgetPos) const
{
    if (!mContainer || mCharacters.empty() || mWindow->width() <= 0 || mWindow->height() <= 0)
        return {};
    const Ray ray = viewRay(QPointF(widgetPos) + QPointF(0.5, 0.5)); // the pixel's centre
    const double fov = mWindow->camera()->fieldOfView() * std::numbers::pi / 180.0;
    const double perDistance = kPickPixels * 2.0 * std::tan(0.5 * fov) / mWindow->height();
    SceneHit best;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& c : mCharacters) {
        const PickTolerance tolerance{kPickSlack * c->mesh.bodyHeight(), perDistance};
        Eigen::AlignedBox3d box = c->bounds;
        const double grow = tolerance.at((box.center() - ray.origin).norm() + box.diagonal().norm());
        box.min().array() -= grow;
        box.max().array() += grow;
        if (!rayHitsBox(ray, box))
            continue;
        const double time = mTime * c->speed;
        const std::span<const double> frames = mSketchbook ? std::span<const double>(c->sketchFrames)
                                                           : std::span<const double>(&time, 1);
        const MeshHit hit = c->mesh.hit(*c->poses, frames, c->offset, ray, tolerance);
        if (hit.hit() && hit.along < nearest) {
            nearest = hit.along;
            best = {c->index, hit.joint};
        }
    }
    return best;
}

void Qt3DCharacterScene::setTime(double frame)
{
    mTime = std::isfinite(frame) ? frame : 0.0;
    updateMeshes();
    if (mContainer)
        follow();
}

void Qt3DCharacterScene::updateMeshes()
{
    if (!mContainer)
        return;
    if (mSketchbook)
        return; // drawn once, in buildMesh()
    for (auto& c : mCharacters) {
        // data() detaches if Qt3D still shares the previous frame's array; otherwise it is reused.
        c->mesh.writeVertices(*c->poses, mTime * c->speed, c->offset, reinterpret_cast<float*>(c->vertexBytes.data()));
        c->vertices->setData(c->vertexBytes);
    }
}

void Qt3DCharacterScene::rebuildGround()
{
    delete mGround;
    mGround = new Qt3DCore::QEntity(mRoot);

    double height = 0.0;
    Eigen::AlignedBox3d box;
    for (const auto& c : mCharacters) {
        height = std::max(height, c->mesh.bodyHeight());
        box.extend(c->bounds);
    }
    if (box.isEmpty()) { // an empty scene: a floor for a 175 cm figure at the origin
        height = 175.0;
        box.extend(Eigen::Vector3d(-50, 0, -50));
        box.extend(Eigen::Vector3d(50, 175, 50));
    }
    const double step = niceStep(0.5 * height);
    const double margin = std::max(height, 0.15 * std::max(box.sizes().x(), box.sizes().z()));
    const double x0 = std::floor((box.min().x() - margin) / step) * step;
    const double x1 = std::ceil((box.max().x() + margin) / step) * step;
    const double z0 = std::floor((box.min().z() - margin) / step) * step;
    const double z1 = std::ceil((box.max().z() + margin) / step) * step;

    std::vector<float> lines, lineColours;
    float minor[3], major[3];
    groundColour(QColor(84, 91, 101), minor);
    groundColour(QColor(112, 120, 132), major);
    auto vertex = [&](double x, double z, const float* rgb) {
        lines.insert(lines.end(), {float(x), 0.0f, float(z), 0.0f, 1.0f, 0.0f});
        lineColours.insert(lineColours.end(), rgb, rgb + 3);
    };
    auto line = [&](double ax, double az, double bx, double bz, bool isMajor) {
        vertex(ax, az, isMajor ? major : minor);
        vertex(bx, bz, isMajor ? major : minor);
    };
    auto isMajor = [&](double v) { return std::abs(std::remainder(v, 5.0 * step)) < 0.25 * step; };
    for (double x = x0; x <= x1 + 0.5 * step; x += step)
        line(x, z0, x, z1, isMajor(x));
    for (double z = z0; z <= z1 + 0.5 * step; z += step)
        line(x0, z, x1, z, isMajor(z));
    const int lineVertices = int(lineColours.size() / 3);
    makeMesh(mGround, mMaterial, Qt3DRender::QGeometryRenderer::Lines, lineVertices,
             QByteArray(reinterpret_cast<const char*>(lines.data()), qsizetype(lines.size() * sizeof(float))),
             QByteArray(reinterpret_cast<const char*>(lineColours.data()), qsizetype(lineColours.size() * sizeof(float))),
             {}, false);

    // The floor under the lines, a little lower so the lines win the depth test.
    const float y = float(-0.004 * height), e = float(step);
    const float fx0 = float(x0) - e, fx1 = float(x1) + e, fz0 = float(z0) - e, fz1 = float(z1) + e;
    const std::vector<float> floor = {fx0, y, fz0, 0, 1, 0, fx0, y, fz1, 0, 1, 0,
                                      fx1, y, fz1, 0, 1, 0, fx1, y, fz0, 0, 1, 0};
    float rgb[3];
    groundColour(QColor(62, 67, 75), rgb);
    std::vector<float> floorColours;
    for (int i = 0; i < 4; ++i)
        floorColours.insert(floorColours.end(), rgb, rgb + 3);
    makeMesh(mGround, mMaterial, Qt3DRender::QGeometryRenderer::Triangles, 4,
             QByteArray(reinterpret_cast<const char*>(floor.data()), qsizetype(floor.size() * sizeof(float))),
             QByteArray(reinterpret_cast<const char*>(floorColours.data()), qsizetype(floorColours.size() * sizeof(float))),
             {0, 1, 2, 0, 2, 3}, false);
}

void Qt3DCharacterScene::frameAll()
{
    if (!mContainer || mCharacters.empty())
        return;
    Eigen::AlignedBox3d box;
    for (const auto& c : mCharacters)
        box.extend(frameBounds(c->index));
    frameBox(box, mCharacters.front()->mesh.forward());
}

void Qt3DCharacterScene::frameCharacter(int index)
{
    if (!mContainer)
        return;
    if (const Character* c = find(index))
        frameBox(frameBounds(index), c->mesh.forward());
}

// Moves the camera to fit `box`; the first time from a three-quarter view of `facing`.
void Qt3DCharacterScene::frameBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& facing)
{
    if (box.isEmpty())
        return;
    Qt3DRender::QCamera* camera = mWindow->camera();

    // `toCamera` points from the view centre to the eye.
    Eigen::Vector3d toCamera;
    if (!mHaveDirection) {
        const Eigen::Vector3d f = facing;
        const Eigen::Vector3d side = f.cross(Eigen::Vector3d::UnitY());
        toCamera = f + 0.75 * side + 0.45 * Eigen::Vector3d::UnitY();
        mHaveDirection = true;
    } else {
        const QVector3D d = camera->position() - camera->viewCenter();
        toCamera = Eigen::Vector3d(d.x(), d.y(), d.z());
    }
    if (toCamera.norm() < 1e-12)
        toCamera = Eigen::Vector3d(0, 0.3, 1);
    const Eigen::Vector3d forward = -toCamera.normalized();
    Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitY());
    if (right.norm() < 1e-6)
        right = Eigen::Vector3d::UnitX();
    right.normalize();
    const Eigen::Vector3d up = right.cross(forward);

    // The nearest eye distance along `forward` that keeps every corner of the box inside the
    // frustum, with a margin.
    const double aspect = mWindow->height() > 0 ? double(mWindow->width()) / mWindow->height() : 1.0;
    const double tanV = std::tan(0.5 * camera->fieldOfView() * std::numbers::pi / 180.0) / 1.08;
    const double tanH = tanV * aspect;
    const Eigen::Vector3d centre = box.center();
    double distance = 0.0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d q = box.corner(Eigen::AlignedBox3d::CornerType(i)) - centre;
        const double z = q.dot(forward);
        distance = std::max({distance, std::abs(q.dot(right)) / tanH - z, std::abs(q.dot(up)) / tanV - z});
    }
    const double radius = 0.5 * box.diagonal().norm();
    distance = std::max(distance, 0.1 * radius);
    const Eigen::Vector3d eye = centre - distance * forward;

    camera->setUpVector(QVector3D(0, 1, 0));
    camera->setPosition(QVector3D(float(eye.x()), float(eye.y()), float(eye.z())));
    camera->setViewCenter(QVector3D(float(centre.x()), float(centre.y()), float(centre.z())));
    camera->setNearPlane(float(std::max(0.02 * radius, 1e-4 * distance)));
    camera->setFarPlane(float(distance + 12.0 * radius));
    mFollowed = followedPoint();
}

void Qt3DCharacterScene::captureImage(std::function<void(QImage)> done)
{
    if (!mContainer || !done)
        return;
    mPendingCaptures.push_back(std::move(done));
    if (mFrames >= kWarmUpFrames)
        requestCaptures();
    // OnDemand rendering: make sure a frame is drawn even when nothing else changed.
    mWindow->requestUpdate();
}

void Qt3DCharacterScene::requestCaptures()
{
    // Qt3D's RHI renderer on OpenGL reads the frame back bottom row first.
    const bool flip = rendererName() == "rhi" && mWindow->surfaceType() == QSurface::OpenGLSurface;
    for (auto& done : mPendingCaptures) {
        Qt3DRender::QRenderCaptureReply* reply = mCapture->requestCapture();
        QObject::connect(reply, &Qt3DRender::QRenderCaptureReply::completed, reply,
                         [reply, flip, done = std::move(done)] {
                             const QImage image = flip ? reply->image().mirrored() : reply->image();
                             reply->deleteLater();
                             done(image);
                         });
    }
    mPendingCaptures.clear();
}

} // namespace evo
