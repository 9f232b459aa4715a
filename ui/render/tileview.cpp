#include "ui/render/tileview.h"

#include <QCoreApplication>
#include <QCursor>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLPaintDevice>
#include <QOpenGLWindow>
#include <QVBoxLayout>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QPainter>
#include <QPainterPath>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace evo {

namespace {

constexpr double kClickSlop = 4.0;      // press to release within this (Manhattan, px): a click
constexpr double kJointPickPixels = 12.0;
constexpr double kOrbitDegreesPerPixel = 0.4;
constexpr int kGap = 4;                 // between cells, logical pixels
constexpr int kMargin = 4;              // around the grid
constexpr float kGhostFade = 0.7f;      // how far the ghost is washed out
constexpr int kShadowSegments = 20;     // a shadow disc's triangles
constexpr int kShadowVertices = kShadowSegments + 1;
constexpr int kShadowIndices = 3 * kShadowSegments;
constexpr double kShadowRadius = 0.3;   // body heights
constexpr double kGridPitch = 15.0;     // the pitch the grid's shape is chosen for (stays put while orbiting)

// Per-vertex lighting (cheap on llvmpipe, where fragments are the cost): colours are stored at
// half strength (CharacterMesh), shaded c * (1 + diffuse) with a headlight and a key light from
// the upper left whose weights sum to 1.
// A cell is small: a strobe of every 4th frame (up to 40 poses) piles into one blob. At most
// kTileSketchPoses of sketchFrames(), spread evenly from the first to the last.
constexpr int kTileSketchPoses = 9;
std::vector<double> tileSketchFrames(int frameCount)
{
    const std::vector<double> all = sketchFrames(frameCount);
    if (int(all.size()) <= kTileSketchPoses)
        return all;
    std::vector<double> out;
    for (int k = 0; k < kTileSketchPoses; ++k)
        out.push_back(all[size_t(std::lround(double(k) * double(all.size() - 1) / (kTileSketchPoses - 1)))]);
    return out;
}

const char* kVertexShader = R"(
ATTRIBUTE vec3 aPos;
ATTRIBUTE vec3 aNormal;
ATTRIBUTE vec3 aColour;
uniform mat4 uMvp;
uniform mat3 uView;
uniform vec3 uFadeTo;
uniform float uFade;
VARYING_OUT vec3 vColour;
void main() {
    // A zero normal marks a flat vertex (the ground shadow): its colour as it is, unlit.
    bool lit = dot(aNormal, aNormal) > 0.25;
    vec3 n = lit ? normalize(uView * aNormal) : vec3(0.0, 0.0, 1.0);
    vec3 key = normalize(vec3(-0.45, 0.75, 0.5));
    float diffuse = 0.45 * abs(n.z) + 0.55 * max(dot(n, key), 0.0);
    vColour = mix(lit ? aColour * (1.0 + diffuse) : aColour, uFadeTo, uFade);
    gl_Position = uMvp * vec4(aPos, 1.0);
}
)";
const char* kFragmentShader = R"(
VARYING_IN vec3 vColour;
FRAG_DECL
void main() { FRAG_COLOUR = vec4(vColour, 1.0); }
)";

QString shaderSource(const char* body, bool core, bool vertex)
{
    QString s = QString::fromLatin1(body);
    if (core) {
        s.replace(QLatin1String("ATTRIBUTE"), QLatin1String("in"));
        s.replace(QLatin1String("VARYING_OUT"), QLatin1String("out"));
        s.replace(QLatin1String("VARYING_IN"), QLatin1String("in"));
        s.replace(QLatin1String("FRAG_DECL"), QLatin1String("out vec4 fragColour;"));
        s.replace(QLatin1String("FRAG_COLOUR"), QLatin1String("fragColour"));
        return QLatin1String("#version 150 core\n") + s;
    }
    s.replace(QLatin1String("ATTRIBUTE"), QLatin1String("attribute"));
    s.replace(QLatin1String("VARYING_OUT"), QLatin1String("varying"));
    s.replace(QLatin1String("VARYING_IN"), QLatin1String("varying"));
    s.replace(QLatin1String("FRAG_DECL"), QString());
    s.replace(QLatin1String("FRAG_COLOUR"), QLatin1String("gl_FragColor"));
    (void)vertex;
    return QLatin1String("#version 120\n") + s;
}



} // namespace

QColor TileView::backgroundColour() { return QColor(38, 40, 44); }
QColor TileView::cellColour() { return QColor(50, 53, 58); }
QColor TileView::labelColour() { return QColor(240, 240, 240); }
QColor TileView::selectedColour() { return QColor(255, 196, 80); }

// One tile's drawing: its mesh and where its vertices sit in the shared arrays.
struct TileView::Item {
    bool valid = false;
    Skeleton skeleton;
    CharacterMesh mesh;
    CharacterMesh ghostMesh;
    std::shared_ptr<const Poses> sketchPoses;
    std::vector<double> sketchFrames;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero(); // scene box centre of what is drawn (y unused)
    int firstVertex = 0;
    int firstIndex = 0;
    int indexCount = 0;
    int ghostFirstVertex = 0;
    int ghostFirstIndex = 0;
    int ghostIndexCount = 0; // 0: no ghost
    int shadowFirstVertex = 0; // two discs on the ground, kShadowVertices each
    int shadowFirstIndex = 0;  // the outer disc's kShadowIndices, then the inner's
};

struct TileView::Gl {
    QOpenGLShaderProgram program;
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer colours{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int vertexCapacity = 0; // floats the vertex buffer holds
    bool ok = false;
};

// The OpenGL surface: draws through its view, hands its input to it.
class TileWindow : public QOpenGLWindow {
public:
    explicit TileWindow(TileView* view) : mView(view) {}

protected:
    void initializeGL() override { mView->initializeGL(); }
    void paintGL() override
    {
        ++mView->mFramesDrawn;
        mView->render(*this, devicePixelRatio());
    }
    void mousePressEvent(QMouseEvent* e) override { mView->mousePressEvent(e); }
    void mouseMoveEvent(QMouseEvent* e) override { mView->mouseMoveEvent(e); }
    void mouseReleaseEvent(QMouseEvent* e) override { mView->mouseReleaseEvent(e); }
    void mouseDoubleClickEvent(QMouseEvent* e) override { mView->mouseDoubleClickEvent(e); }
    void wheelEvent(QWheelEvent* e) override { mView->wheelEvent(e); }
    void keyPressEvent(QKeyEvent* e) override
    {
        mView->keyPressEvent(e);
        if (!e->isAccepted()) // not ours: to the widgets around the view (shortcuts, the panel)
            QCoreApplication::sendEvent(mView->parentWidget() ? mView->parentWidget() : mView, e);
    }
    bool event(QEvent* e) override
    {
        if (e->type() == QEvent::Leave)
            mView->leaveEvent(e);
        return QOpenGLWindow::event(e);
    }

private:
    TileView* mView;
};

TileView::TileView(QWidget* parent, int samples)
    : QWidget(parent), mSamples(std::max(0, samples))
{
    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setSamples(mSamples);
    format.setDepthBufferSize(24);
    mWindow = new TileWindow(this);
    mWindow->setFormat(format);
    // The keyboard focus stays with this widget, never the OpenGL window inside: a focused inner
    // window leaves no focus widget, and then no widget shortcut of the window can fire.
    mWindow->setFlag(Qt::WindowDoesNotAcceptFocus);
    mContainer = QWidget::createWindowContainer(mWindow, this);
    mContainer->setFocusPolicy(Qt::NoFocus);
    mContainer->setMouseTracking(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mContainer);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(120, 90);
}

TileView::~TileView()
{
    if (mGl && mWindow->isValid()) {
        mWindow->makeCurrent();
        mGl.reset();
        mWindow->doneCurrent();
    }
}

QWindow* TileView::renderWindow() const
{
    return mWindow;
}

void TileView::scheduleFrame()
{
    mWindow->update();
}

QImage TileView::grabFramebuffer()
{
    if (!mWindow->isValid() || !mGl)
        return {};
    mWindow->makeCurrent();
    const double dpr = mWindow->devicePixelRatio();
    const QSize px(int(std::lround(width() * dpr)), int(std::lround(height() * dpr)));
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    format.setSamples(mSamples);
    QOpenGLFramebufferObject fbo(px, format);
    fbo.bind();
    {
        QOpenGLPaintDevice device(px);
        device.setDevicePixelRatio(dpr);
        render(device, dpr);
    }
    fbo.release();
    QImage image = fbo.toImage();
    image.setDevicePixelRatio(dpr);
    mWindow->doneCurrent();
    return image;
}

void TileView::setTiles(std::vector<Tile> tiles, BodyFrame body)
{
    mTiles = std::move(tiles);
    mBody = body;
    mItems.clear();
    for (size_t i = 0; i < mTiles.size(); ++i) {
        Tile& t = mTiles[i];
        auto item = std::make_unique<Item>();
        const bool valid = t.skeleton && t.poses && t.poses->frameCount >= 1 && t.skeleton->jointCount() > 0
            && t.poses->jointCount == t.skeleton->jointCount()
            && t.poses->positions.size() == size_t(t.poses->frameCount) * size_t(t.poses->jointCount);
        if (!valid) {
            qWarning("TileView: tile %zu has no skeleton or no poses that fit it; drawn empty", i);
        } else {
            item->valid = true;
            item->skeleton = *t.skeleton;
            item->sketchPoses = t.sketchPoses && t.sketchPoses->jointCount == t.poses->jointCount
                    && t.sketchPoses->frameCount >= 1 ? t.sketchPoses : t.poses;
            item->sketchFrames = tileSketchFrames(item->sketchPoses->frameCount);
            if (!(std::isfinite(t.speed) && t.speed > 0))
                t.speed = 1.0;
            if (t.overlay.ghost && (t.overlay.ghost->jointCount != t.poses->jointCount || t.overlay.ghost->frameCount < 1))
                t.overlay.ghost.reset();
        }
        t.skeleton = nullptr; // read here only
        mItems.push_back(std::move(item));
    }
    std::vector<int> keep;
    for (int i : mShownRequest)
        if (i >= 0 && i < int(mTiles.size()))
            keep.push_back(i);
    mShownRequest = keep;
    rebuild();
}

void TileView::rebuild()
{
    const Eigen::Matrix3d axes = sceneAxes(mBody.upAxis);
    (void)axes;
    int vertices = 0;
    int indices = 0;
    bool haveExtent = false;
    TileExtent extent;
    double radius = 0.0;
    double bottom = std::numeric_limits<double>::infinity();
    double top = -std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < mItems.size(); ++i) {
        Item& it = *mItems[i];
        if (!it.valid)
            continue;
        const Tile& t = mTiles[i];
        MeshStyle style;
        style.colour = t.colour;
        style.jointColours = t.jointColours;
        style.body = mBody;
        style.poseCount = mSketchbook ? int(it.sketchFrames.size()) : 1;
        it.mesh = CharacterMesh(it.skeleton, style);
        const Poses& drawn = mSketchbook ? *it.sketchPoses : *t.poses;
        const Eigen::AlignedBox3d box = it.mesh.bounds(drawn, Eigen::Vector3d::Zero());
        it.centre = box.center();
        radius = std::max(radius, it.mesh.horizontalRadius(drawn, it.centre));
        bottom = std::min(bottom, box.min().y());
        top = std::max(top, box.max().y());
        haveExtent = true;
        it.firstVertex = vertices;
        it.firstIndex = indices;
        it.indexCount = int(it.mesh.indices().size());
        vertices += it.mesh.vertexCount();
        indices += it.indexCount;
        it.shadowFirstVertex = vertices; // right after the mesh: written and uploaded with it
        it.shadowFirstIndex = indices;
        vertices += 2 * kShadowVertices;
        indices += 2 * kShadowIndices;
        it.ghostIndexCount = 0;
        if (t.overlay.ghost && !mSketchbook) {
            MeshStyle ghost;
            ghost.colour = t.colour;
            ghost.body = mBody;
            it.ghostMesh = CharacterMesh(it.skeleton, ghost);
            it.ghostFirstVertex = vertices;
            it.ghostFirstIndex = indices;
            it.ghostIndexCount = int(it.ghostMesh.indices().size());
            vertices += it.ghostMesh.vertexCount();
            indices += it.ghostIndexCount;
        }
        if (!mCameraSet) {
            const Eigen::Vector3d f = it.mesh.forward();
            mFrontYaw = std::atan2(f.x(), f.z()) * 180.0 / std::numbers::pi;
            mCameraSet = true;
        }
    }
    if (haveExtent) {
        extent.radius = std::max(radius, 1e-3 * mBody.height);
        extent.bottom = std::min(bottom, 0.0);
        extent.top = std::max(top, extent.bottom + 1e-3 * mBody.height);
    } else {
        extent.radius = 0.5 * mBody.height;
        extent.bottom = 0.0;
        extent.top = mBody.height;
    }
    mExtent = extent;
    mVertices.assign(size_t(vertices) * CharacterMesh::kFloatsPerVertex, 0.0f);
    mColours.assign(size_t(vertices) * CharacterMesh::kFloatsPerColour, 0.0f);
    mIndices.assign(size_t(indices), 0);
    for (const auto& p : mItems) {
        const Item& it = *p;
        if (!it.valid)
            continue;
        auto copy = [&](const CharacterMesh& mesh, int firstVertex, int firstIndex) {
            std::copy(mesh.colours().begin(), mesh.colours().end(),
                      mColours.begin() + std::ptrdiff_t(firstVertex) * CharacterMesh::kFloatsPerColour);
            for (size_t k = 0; k < mesh.indices().size(); ++k)
                mIndices[size_t(firstIndex) + k] = mesh.indices()[k] + std::uint32_t(firstVertex);
        };
        copy(it.mesh, it.firstVertex, it.firstIndex);
        // The shadow: two discs under the character's centre (tile-local for the animated
        // vertices, which are written moved; at the centre for the sketchbook's, which are not).
        const Eigen::Vector3d centre = mSketchbook ? Eigen::Vector3d(it.centre.x(), 0, it.centre.z()) : Eigen::Vector3d::Zero();
        // They lie just under the ground (the inner one above the outer) with zero normals: flat
        // colours, drawn in the character's own draw call, the feet above them by depth.
        for (int disc = 0; disc < 2; ++disc) {
            const double r = kShadowRadius * mBody.height * (disc == 0 ? 1.0 : 0.62);
            const double below = (disc == 0 ? 0.004 : 0.002) * mBody.height;
            const int first = it.shadowFirstVertex + disc * kShadowVertices;
            for (int k = 0; k < kShadowVertices; ++k) {
                float* v = mVertices.data() + std::ptrdiff_t(first + k) * CharacterMesh::kFloatsPerVertex;
                const double a = 2.0 * std::numbers::pi * (k - 1) / kShadowSegments;
                const Eigen::Vector3d p = k == 0 ? centre : Eigen::Vector3d(centre + r * Eigen::Vector3d(std::cos(a), 0, std::sin(a)));
                v[0] = float(p.x()); v[1] = float(p.y() - below); v[2] = float(p.z());
                v[3] = 0.0f; v[4] = 0.0f; v[5] = 0.0f;
            }
            for (int k = 0; k < kShadowSegments; ++k) {
                std::uint32_t* tri = mIndices.data() + it.shadowFirstIndex + disc * kShadowIndices + 3 * k;
                tri[0] = std::uint32_t(first);
                tri[1] = std::uint32_t(first + 1 + k);
                tri[2] = std::uint32_t(first + 1 + (k + 1) % kShadowSegments);
            }
        }
        writeShadowColours(int(&p - mItems.data()));
        if (it.ghostIndexCount > 0)
            copy(it.ghostMesh, it.ghostFirstVertex, it.ghostFirstIndex);
    }
    if (mSketchbook) {
        for (size_t i = 0; i < mItems.size(); ++i) {
            const Item& it = *mItems[i];
            if (it.valid)
                it.mesh.writePoses(*it.sketchPoses, it.sketchFrames, Eigen::Vector3d::Zero(),
                                   mVertices.data() + std::ptrdiff_t(it.firstVertex) * CharacterMesh::kFloatsPerVertex);
        }
    }
    mStaticDirty = mDecorDirty = true;
    mVerticesDirty = true;
    relayout();
}

void TileView::writeShadowColours(int index)
{
    const Item& it = *mItems[size_t(index)];
    if (!it.valid)
        return;
    const QColor cellBg = hasMark(mTiles[size_t(index)].marks, TileMark::Selected) ? cellColour().lighter(118) : cellColour();
    for (int disc = 0; disc < 2; ++disc) {
        const QColor shade = cellBg.darker(disc == 0 ? 112 : 130);
        const float rgb[3] = {float(shade.redF()), float(shade.greenF()), float(shade.blueF())};
        float* c = mColours.data() + std::ptrdiff_t(it.shadowFirstVertex + disc * kShadowVertices) * CharacterMesh::kFloatsPerColour;
        for (int k = 0; k < kShadowVertices; ++k)
            std::copy(rgb, rgb + 3, c + k * CharacterMesh::kFloatsPerColour);
    }
}

void TileView::updateMarks(int index, unsigned marks, QColor colour, QString caption)
{
    mDecorDirty = true;
    if (index < 0 || index >= int(mTiles.size()))
        return;
    Tile& t = mTiles[size_t(index)];
    const bool hadCaption = !t.caption.isEmpty();
    const bool wasSelected = hasMark(t.marks, TileMark::Selected);
    t.marks = marks;
    t.caption = std::move(caption);
    Item& it = *mItems[size_t(index)];
    if (it.valid && wasSelected != hasMark(marks, TileMark::Selected)) {
        writeShadowColours(index); // a picked cell is lighter, and so is its shadow
        mStaticDirty = true;
    }
    if (it.valid && colour != t.colour) {
        t.colour = colour;
        MeshStyle style;
        style.colour = colour;
        style.jointColours = t.jointColours;
        style.body = mBody;
        style.poseCount = it.mesh.poseCount();
        const CharacterMesh recoloured(it.skeleton, style); // same topology: only its colours are used
        std::copy(recoloured.colours().begin(), recoloured.colours().end(),
                  mColours.begin() + std::ptrdiff_t(it.firstVertex) * CharacterMesh::kFloatsPerColour);
        mStaticDirty = mDecorDirty = true;
    }
    if (hadCaption != !t.caption.isEmpty())
        relayout();
    scheduleFrame();
}

void TileView::setTime(double frame)
{
    if (!std::isfinite(frame))
        frame = 0.0;
    mTime = frame;
    if (!mSketchbook)
        mVerticesDirty = true;
    scheduleFrame();
}

void TileView::setShown(std::vector<int> indices)
{
    std::vector<int> keep;
    for (int i : indices)
        if (i >= 0 && i < int(mTiles.size()) && std::find(keep.begin(), keep.end(), i) == keep.end())
            keep.push_back(i);
    mShownRequest = keep;
    mVerticesDirty = true;
    relayout();
}

void TileView::setSketchbook(bool on)
{
    if (on == mSketchbook)
        return;
    mSketchbook = on;
    rebuild();
}

void TileView::setViewPreset(ViewPreset preset)
{
    TileCamera c;
    switch (preset) {
    case ViewPreset::Front: c.yaw = 0; c.pitch = 0; break;
    case ViewPreset::Side: c.yaw = 90; c.pitch = 0; break;
    case ViewPreset::Top: c.yaw = 0; c.pitch = 89; break;
    case ViewPreset::ThreeQuarter: c.yaw = 35; c.pitch = 15; break;
    }
    setCamera(c);
}

void TileView::frameAll()
{
    TileCamera c = mCamera;
    c.zoom = 1.0;
    c.pan = Eigen::Vector2d::Zero();
    setCamera(c);
}

void TileView::setCamera(const TileCamera& camera)
{
    mCamera = camera;
    mCamera.pitch = std::clamp(std::isfinite(camera.pitch) ? camera.pitch : 0.0, -89.0, 89.0);
    mCamera.yaw = std::isfinite(camera.yaw) ? std::remainder(camera.yaw, 360.0) : 0.0;
    mCamera.zoom = std::isfinite(camera.zoom) && camera.zoom > 0 ? std::clamp(camera.zoom, 0.05, 50.0) : 1.0;
    if (!mCamera.pan.allFinite())
        mCamera.pan.setZero();
    relayout();
}

void TileView::relayout()
{
    mDecorDirty = true;
    mShown.clear();
    if (mShownRequest.empty())
        for (int i = 0; i < int(mTiles.size()); ++i)
            mShown.push_back(i);
    else
        mShown = mShownRequest;
    const int n = int(mShown.size());
    const QRect area = rect().adjusted(kMargin, kMargin, -kMargin, -kMargin);
    mGrid = tileGrid(n, area, extentAspect(mExtent, kGridPitch), kGap);
    const int cellH = mGrid.cell.height();
    const int labelPx = std::clamp(int(cellH * 0.1), 9, 18);
    mTopBand = std::min(cellH / 8, labelPx / 2 + 2); // the number sits in the corner, beside the head
    const bool captions = std::any_of(mShown.begin(), mShown.end(), [&](int i) { return !mTiles[size_t(i)].caption.isEmpty(); });
    mBottomBand = captions ? std::min(cellH / 6, std::clamp(int(cellH * 0.08), 8, 15) + 3) : 2;
    mProjection = tileProjection(mCamera, mExtent, mGrid.cell, mTopBand, mBottomBand, mFrontYaw);
    mLayoutSize = size();
    scheduleFrame();
}

void TileView::ensureLayout() const
{
    if (size() != mLayoutSize)
        const_cast<TileView*>(this)->relayout(); // the object itself is not const: only a cache is refreshed
}

int TileView::shownSlot(int tile) const
{
    const auto it = std::find(mShown.begin(), mShown.end(), tile);
    return it == mShown.end() ? -1 : int(it - mShown.begin());
}

bool TileView::isDrawn(int tile) const
{
    return tile >= 0 && tile < int(mItems.size()) && mItems[size_t(tile)]->valid;
}

Eigen::Vector3d TileView::localOffset(int tile) const
{
    const Item& it = *mItems[size_t(tile)];
    return Eigen::Vector3d(-it.centre.x(), 0.0, -it.centre.z());
}

int TileView::tileAt(QPoint widgetPos) const
{
    ensureLayout();
    const int slot = mGrid.cellAt(widgetPos);
    return slot >= 0 && slot < int(mShown.size()) ? mShown[size_t(slot)] : -1;
}

QRect TileView::tileRect(int index) const
{
    ensureLayout();
    const int slot = shownSlot(index);
    return slot < 0 ? QRect() : mGrid.cellRect(slot);
}

QPointF TileView::project(int tile, const Eigen::Vector3d& scenePoint) const
{
    ensureLayout();
    const QRect cell = tileRect(tile);
    if (cell.isEmpty() || !mItems[size_t(tile)]->valid)
        return QPointF(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
    const Eigen::Vector2d p = mProjection.toCell(scenePoint + localOffset(tile));
    return QPointF(cell.x() + p.x(), cell.y() + p.y());
}

int TileView::jointAt(int tile, QPoint widgetPos) const
{
    if (tile < 0 || tile >= int(mTiles.size()) || shownSlot(tile) < 0 || !mItems[size_t(tile)]->valid)
        return -1;
    const Item& it = *mItems[size_t(tile)];
    const Tile& t = mTiles[size_t(tile)];
    std::vector<std::pair<const Poses*, FrameBlend>> drawn;
    if (mSketchbook)
        for (double f : it.sketchFrames)
            drawn.push_back({it.sketchPoses.get(), FrameBlend{int(f), int(f), 0.0}});
    else
        drawn.push_back({t.poses.get(), loopedFrame(t.poses->frameCount, mTime * t.speed)});
    const std::vector<bool> helper = rigHelperJoints(it.skeleton);
    const Eigen::Matrix3d axes = it.mesh.axes();
    double best = kJointPickPixels;
    int joint = -1;
    for (const auto& [poses, blend] : drawn) {
        for (int j = 0; j < poses->jointCount; ++j) {
            if (size_t(j) < helper.size() && helper[size_t(j)])
                continue;
            const Eigen::Vector3d p = (1.0 - blend.weight) * poses->position(blend.first, j)
                + blend.weight * poses->position(blend.second, j);
            const QPointF q = project(tile, axes * p);
            const double d = std::hypot(q.x() - widgetPos.x(), q.y() - widgetPos.y());
            if (d < best) {
                best = d;
                joint = j;
            }
        }
    }
    return joint;
}

// ---- OpenGL ----------------------------------------------------------------------------------

void TileView::initializeGL()
{
    mGl = std::make_unique<Gl>();
    QOpenGLContext* ctx = QOpenGLContext::currentContext();
    const bool core = ctx->format().profile() == QSurfaceFormat::CoreProfile;
    Gl& g = *mGl;
    g.ok = g.program.addShaderFromSourceCode(QOpenGLShader::Vertex, shaderSource(kVertexShader, core, true))
        && g.program.addShaderFromSourceCode(QOpenGLShader::Fragment, shaderSource(kFragmentShader, core, false));
    g.program.bindAttributeLocation("aPos", 0);
    g.program.bindAttributeLocation("aNormal", 1);
    g.program.bindAttributeLocation("aColour", 2);
    g.ok = g.ok && g.program.link();
    if (!g.ok)
        qWarning("TileView: the shader does not build: %s", qPrintable(g.program.log()));
    g.vao.create();
    g.vertices.create();
    g.vertices.setUsagePattern(QOpenGLBuffer::StreamDraw);
    g.colours.create();
    g.indices.create();
    mStaticDirty = mDecorDirty = true;
    mVerticesDirty = true;
}

void TileView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    relayout(); // also while hidden, so that tileRect() follows resize()
}

void TileView::uploadStatic()
{
    Gl& g = *mGl;
    QOpenGLFunctions* f = QOpenGLContext::currentContext()->functions();
    QOpenGLVertexArrayObject::Binder vao(&g.vao);
    g.colours.bind();
    g.colours.allocate(mColours.data(), int(mColours.size() * sizeof(float)));
    f->glEnableVertexAttribArray(2);
    f->glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    g.vertices.bind();
    g.vertices.allocate(nullptr, int(std::max<size_t>(1, mVertices.size()) * sizeof(float)));
    g.vertexCapacity = int(mVertices.size());
    f->glEnableVertexAttribArray(0);
    f->glEnableVertexAttribArray(1);
    const int stride = CharacterMesh::kFloatsPerVertex * int(sizeof(float));
    f->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    f->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
    g.indices.bind(); // recorded in the vertex array object
    g.indices.allocate(mIndices.data(), int(mIndices.size() * sizeof(std::uint32_t)));
    mStaticDirty = false;
    mVerticesDirty = true;
}

void TileView::writeVertices()
{
    const bool overlays = !mShownRequest.empty();
    for (int i : mShown) {
        const Item& it = *mItems[size_t(i)];
        if (!it.valid)
            continue;
        const Tile& t = mTiles[size_t(i)];
        const double frame = mTime * t.speed;
        if (!mSketchbook)
            it.mesh.writeVertices(*t.poses, frame, localOffset(i),
                                  mVertices.data() + std::ptrdiff_t(it.firstVertex) * CharacterMesh::kFloatsPerVertex);
        if (overlays && it.ghostIndexCount > 0)
            it.ghostMesh.writeVertices(*t.overlay.ghost, frame, localOffset(i),
                                       mVertices.data() + std::ptrdiff_t(it.ghostFirstVertex) * CharacterMesh::kFloatsPerVertex);
    }
}

void TileView::render(QPaintDevice& device, double dpr)
{
    ensureLayout();
    QOpenGLFunctions* f = QOpenGLContext::currentContext()->functions();
    const QColor bg = backgroundColour();
    f->glClearColor(bg.redF(), bg.greenF(), bg.blueF(), 1.0f);
    f->glDisable(GL_SCISSOR_TEST);
    f->glClear(GL_COLOR_BUFFER_BIT); // depth: cleared before the characters, after the painter's first pass
    // Cell backgrounds as scissored clears: llvmpipe clears whole tiles without shading them, where
    // a painted rectangle costs a shaded fragment per pixel.
    const int fbHeight = int(std::lround(height() * dpr));
    f->glEnable(GL_SCISSOR_TEST);
    for (size_t slot = 0; slot < mShown.size(); ++slot) {
        const QRect r = mGrid.cellRect(int(slot));
        const QColor c = hasMark(mTiles[size_t(mShown[slot])].marks, TileMark::Selected) ? cellColour().lighter(118) : cellColour();
        f->glScissor(int(std::lround(r.x() * dpr)), fbHeight - int(std::lround((r.y() + r.height()) * dpr)),
                     int(std::lround(r.width() * dpr)), int(std::lround(r.height() * dpr)));
        f->glClearColor(c.redF(), c.greenF(), c.blueF(), 1.0f);
        f->glClear(GL_COLOR_BUFFER_BIT);
    }
    f->glDisable(GL_SCISSOR_TEST);

    QPainter painter(&device);
    // No antialiasing for the shapes of every cell (rectangles, soft shadows): without
    // multisampling the OpenGL paint engine's antialiased fills cost a quarter of a frame on
    // llvmpipe. Text stays antialiased; badges and overlays turn it on for themselves.
    painter.setRenderHint(QPainter::Antialiasing, false);
    painter.beginNativePainting();
    if (mGl && mGl->ok && !mIndices.empty()) {
        Gl& g = *mGl;
        if (mStaticDirty)
            uploadStatic();
        const bool overlays = !mShownRequest.empty();
        if (mVerticesDirty) {
            if (mSketchbook) { // static: every pose written once by rebuild()
                g.vertices.bind();
                g.vertices.write(0, mVertices.data(), int(mVertices.size() * sizeof(float)));
            } else {
                writeVertices();
                g.vertices.bind();
                // Orphan the buffer so the driver need not wait for the last frame's draws.
                g.vertices.allocate(nullptr, int(mVertices.size() * sizeof(float)));
                for (int i : mShown) {
                    const Item& it = *mItems[size_t(i)];
                    if (!it.valid)
                        continue;
                    const int first = it.firstVertex * CharacterMesh::kFloatsPerVertex;
                    const int count = (it.mesh.vertexCount() + 2 * kShadowVertices) * CharacterMesh::kFloatsPerVertex;
                    g.vertices.write(first * int(sizeof(float)), mVertices.data() + first, count * int(sizeof(float)));
                    if (overlays && it.ghostIndexCount > 0) {
                        const int gf = it.ghostFirstVertex * CharacterMesh::kFloatsPerVertex;
                        const int gc = it.ghostMesh.vertexCount() * CharacterMesh::kFloatsPerVertex;
                        g.vertices.write(gf * int(sizeof(float)), mVertices.data() + gf, gc * int(sizeof(float)));
                    }
                }
            }
            mVerticesDirty = false;
        }
        f->glEnable(GL_DEPTH_TEST);
        f->glDepthFunc(GL_LESS);
        f->glDepthMask(GL_TRUE);
        f->glDisable(GL_BLEND);
        f->glDisable(GL_STENCIL_TEST);
        f->glDisable(GL_SCISSOR_TEST);
        f->glDisable(GL_CULL_FACE);
        f->glClear(GL_DEPTH_BUFFER_BIT);
        g.program.bind();
        QOpenGLVertexArrayObject::Binder vao(&g.vao);
        const TileProjection& p = mProjection;
        const double w = mGrid.cell.width();
        const double h = mGrid.cell.height();
        QMatrix3x3 view;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                view(r, c) = float(p.view(r, c));
        g.program.setUniformValue("uView", view);
        const QColor cell = cellColour();
        // Washed towards a pale blue grey, lighter than the cells, so the ghost reads as a ghost.
        const QColor ghost = cell.lighter(260);
        g.program.setUniformValue("uFadeTo", QVector3D(ghost.redF(), ghost.greenF(), ghost.blueF()));
        // Cell pixels from tile-local scene coordinates: x = cx + s v.x, y = cy - s v.y, with
        // v = view (local - pivot); then to the cell's normalised device coordinates.
        Eigen::Matrix4d mvp = Eigen::Matrix4d::Zero();
        const Eigen::Vector3d a(2.0 * p.scale / w, 2.0 * p.scale / h, -1.0 / p.depth);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                mvp(r, c) = a[r] * p.view(r, c);
        const Eigen::Vector3d b(2.0 * p.centre.x() / w - 1.0, 1.0 - 2.0 * p.centre.y() / h, 0.0);
        mvp(3, 3) = 1.0;
        // Each cell's viewport and transform (tile-local scene to its normalised device coordinates).
        auto placeCell = [&](size_t slot, int i) {
            const QRect r = mGrid.cellRect(int(slot));
            f->glViewport(int(std::lround(r.x() * dpr)), fbHeight - int(std::lround((r.y() + r.height()) * dpr)),
                          int(std::lround(r.width() * dpr)), int(std::lround(r.height() * dpr)));
            // Animated vertices are written moved by localOffset(); the sketchbook's at no offset.
            const Eigen::Vector3d offset = mSketchbook ? localOffset(i) : Eigen::Vector3d::Zero();
            Eigen::Matrix4d m = mvp;
            m.topRightCorner<3, 1>() = mvp.topLeftCorner<3, 3>() * (offset - p.pivot) + b;
            QMatrix4x4 qm;
            for (int rr = 0; rr < 4; ++rr)
                for (int c = 0; c < 4; ++c)
                    qm(rr, c) = float(m(rr, c));
            g.program.setUniformValue("uMvp", qm);
            return r;
        };
        // One draw call a cell: on llvmpipe each draw with a state change between costs more than
        // its pixels (separate shadow draws took 62 -> 49 fps on 25 CMU walkers).
        g.program.setUniformValue("uFadeTo", QVector3D(ghost.redF(), ghost.greenF(), ghost.blueF()));
        g.program.setUniformValue("uFade", 0.0f);
        for (size_t slot = 0; slot < mShown.size(); ++slot) {
            const int i = mShown[slot];
            const Item& it = *mItems[size_t(i)];
            if (!it.valid)
                continue;
            const QRect r = placeCell(slot, i);
            if (overlays && it.ghostIndexCount > 0) {
                // The ghost first, then the character over it wherever they cross (its depth is
                // cleared in the cell): the ghost reads as behind, see-through.
                g.program.setUniformValue("uFade", kGhostFade);
                f->glDrawElements(GL_TRIANGLES, it.ghostIndexCount, GL_UNSIGNED_INT,
                                  reinterpret_cast<void*>(std::uintptr_t(it.ghostFirstIndex) * sizeof(std::uint32_t)));
                f->glEnable(GL_SCISSOR_TEST);
                f->glScissor(int(std::lround(r.x() * dpr)), fbHeight - int(std::lround((r.y() + r.height()) * dpr)),
                             int(std::lround(r.width() * dpr)), int(std::lround(r.height() * dpr)));
                f->glClear(GL_DEPTH_BUFFER_BIT);
                f->glDisable(GL_SCISSOR_TEST);
                g.program.setUniformValue("uFade", 0.0f);
            }
            // The character and, right after its indices, its two shadow discs.
            f->glDrawElements(GL_TRIANGLES, it.indexCount + 2 * kShadowIndices, GL_UNSIGNED_INT,
                              reinterpret_cast<void*>(std::uintptr_t(it.firstIndex) * sizeof(std::uint32_t)));
        }
        g.program.release();
        f->glViewport(0, 0, int(std::lround(width() * dpr)), fbHeight);
        f->glDisable(GL_DEPTH_TEST);
    }
    painter.endNativePainting();
    drawOverlays(painter);
    const QSize px(int(std::lround(width() * dpr)), int(std::lround(height() * dpr)));
    if (mDecorDirty || mDecor.size() != px) {
        mDecor = QImage(px, QImage::Format_ARGB32_Premultiplied);
        mDecor.setDevicePixelRatio(dpr);
        mDecor.fill(Qt::transparent);
        QPainter decor(&mDecor);
        decor.setRenderHint(QPainter::Antialiasing);
        decor.setFont(painter.font());
        drawDecor(decor);
        mDecorDirty = false;
    }
    painter.drawImage(QPointF(0, 0), mDecor);
}

} // namespace evo

// ---- input -----------------------------------------------------------------------------------

namespace evo {

void TileView::mousePressEvent(QMouseEvent* event)
{
    setFocus(Qt::MouseFocusReason); // the inner window takes no focus (see the constructor)
    mPressPos = mLastPos = event->position().toPoint();
    mPressButton = event->button();
    mDragging = false;
    mDoubleClickPress = false;
    event->accept();
}

void TileView::mouseDoubleClickEvent(QMouseEvent* event)
{
    mousePressEvent(event);
    if (event->button() == Qt::LeftButton) {
        mDoubleClickPress = true; // its release is not a click
        emit doubleClicked(tileAt(event->position().toPoint()));
    }
}

void TileView::mouseMoveEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    if (event->buttons() == Qt::NoButton) {
        const int tile = tileAt(pos);
        if (tile != mHovered) {
            mHovered = tile;
            emit hovered(tile, event->globalPosition().toPoint());
        }
        return;
    }
    if (!mDragging && (pos - mPressPos).manhattanLength() > kClickSlop)
        mDragging = true;
    if (!mDragging)
        return;
    const QPoint d = pos - mLastPos;
    mLastPos = pos;
    TileCamera c = mCamera;
    const bool pan = (event->buttons() & (Qt::RightButton | Qt::MiddleButton))
        || (event->modifiers() & Qt::ShiftModifier);
    if (pan) {
        c.pan += Eigen::Vector2d(d.x(), -d.y()) / std::max(1e-9, mProjection.scale);
    } else {
        c.yaw -= d.x() * kOrbitDegreesPerPixel;
        c.pitch += d.y() * kOrbitDegreesPerPixel;
    }
    setCamera(c);
}

void TileView::mouseReleaseEvent(QMouseEvent* event)
{
    const QPoint pos = event->position().toPoint();
    const bool click = !mDragging && event->button() == mPressButton
        && (pos - mPressPos).manhattanLength() <= kClickSlop;
    const bool wasDouble = mDoubleClickPress;
    mDragging = false;
    mDoubleClickPress = false;
    mPressButton = Qt::NoButton;
    if (!click)
        return;
    if (event->button() == Qt::LeftButton && !wasDouble)
        emit clicked(tileAt(pos), event->modifiers());
    else if (event->button() == Qt::RightButton)
        emit contextMenuRequested(tileAt(pos), event->globalPosition().toPoint());
}

void TileView::wheelEvent(QWheelEvent* event)
{
    TileCamera c = mCamera;
    c.zoom *= std::pow(1.0015, event->angleDelta().y());
    setCamera(c);
    event->accept();
}

void TileView::leaveEvent(QEvent* event)
{
    if (mHovered != -1) {
        mHovered = -1;
        emit hovered(-1, QCursor::pos());
    }
    QWidget::leaveEvent(event);
}

void TileView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Home || event->key() == Qt::Key_F) {
        frameAll();
        event->accept();
        return;
    }
    event->ignore();
}

} // namespace evo
