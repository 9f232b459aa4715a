#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"
#include "sketch/charactermesh.h"
#include "ui/render/tilelayout.h"

#include <Eigen/Core>
#include <QColor>
#include <QImage>
#include <QWidget>
#include <QString>

#include <memory>
#include <optional>
#include <vector>

class QPaintDevice;
class QWindow;

namespace evo {

// What a tile shows about its individual (flags, combined with |).
enum class TileMark : unsigned { None = 0, Selected = 1, Replaced = 2, BestEffort = 4, InLibrary = 8, Kept = 16, Current = 32 };
constexpr unsigned operator|(TileMark a, TileMark b) { return unsigned(a) | unsigned(b); }
constexpr unsigned operator|(unsigned a, TileMark b) { return a | unsigned(b); }
constexpr bool hasMark(unsigned marks, TileMark m) { return (marks & unsigned(m)) != 0; }

// Analysis drawn with a tile only when it is shown alone or in an A/B pair (TileView::setShown),
// and not in the sketchbook. The ghost is drawn first, pale, and the character over it wherever
// they cross; the ground marks are drawn over both, see-through.
// Per-frame vectors are indexed by the tile's own frame (the frame of `Tile::poses` shown at
// the current time); they may be shorter than the clip (missing frames draw nothing). Points are
// in scene units (file units after sceneAxes(), Y up), in the same place as the tile's poses
// (TileView moves them with the character onto its cell's centre).
struct TileOverlay {
    // Another motion of the same skeleton (e.g. the input clip), drawn in a washed-out colour in
    // the same place; null for none. Same joint count as the tile's skeleton, >= 1 frame.
    std::shared_ptr<const Poses> ghost;
    std::vector<std::optional<Eigen::Vector3d>> zmp;    // trace: a line on the ground, the current frame a dot
    std::vector<std::vector<Eigen::Vector3d>> support;  // support polygon (the current frame's outline)
    std::vector<std::vector<Eigen::Vector3d>> contacts; // feet touching the ground (small dots)
};

// One cell of a TileView.
struct Tile {
    const Skeleton* skeleton = nullptr;  // read in setTiles() only
    // World poses (computePoses(clip, true), file units), in place: the caller takes the root's
    // travel out so an animated character stays in its cell. >= 1 frame, the skeleton's joints.
    std::shared_ptr<const Poses> poses;
    // What the sketchbook strobes (the poses with their travel, so the path shows); null: `poses`.
    std::shared_ptr<const Poses> sketchPoses;
    QColor colour = QColor(224, 138, 60); // body colour (MeshStyle::colour)
    std::vector<QColor> jointColours;     // as MeshStyle::jointColours (e.g. frozen joints)
    double speed = 1.0;                   // frames of `poses` per frame of view time (tempo), > 0
    QString label;                        // e.g. "7": drawn in the tile's top left corner
    QString caption;                      // optional line at the bottom, e.g. "best effort"
    unsigned marks = 0;                   // TileMark flags: a badge each and the frame's colour
    TileOverlay overlay;
};

// A grid of equal cells, one animated character each, drawn with OpenGL (one vertex buffer for
// every character, rewritten once per drawn frame) and labelled with QPainter. Every cell has the
// same scale: the largest character over all its frames, turned to any yaw, fits its cell. The
// camera is orthographic and shared: a turntable about each character's own centre (left drag
// turns, right or middle drag or Shift + left drag pans, the wheel zooms; Home or F frames all).
// A whole cell is its click target. Times are in frames of the view's clock (not seconds).
//
// A QWidget hosting a QOpenGLWindow (QWidget::createWindowContainer), not a QOpenGLWidget: on
// llvmpipe a QOpenGLWidget's composition alone costs ~13 ms of CPU a frame at 1280 x 800 (36 fps
// drawing nothing, against 125 fps for the window). Mouse and key events reach the view whether
// they are sent to the widget or to the window.
class TileView : public QWidget {
    Q_OBJECT
public:
    // `samples`: multisampling of the window's framebuffer (0 = none, 4 = MSAA 4x); fixed for the
    // view's lifetime. The window takes QSurfaceFormat::defaultFormat() otherwise (swap interval).
    explicit TileView(QWidget* parent = nullptr, int samples = 0);
    ~TileView() override;

    // Replaces every tile. Invalid tiles (no skeleton or poses, joint count mismatch, no frames)
    // are kept as empty cells with a warning, so indices stay those of `tiles`. `body` is the
    // characters' body frame (bodyFrame() of the clip, measured once by the caller). Keeps the
    // camera (yaw, pitch, zoom and pan never jump) and the shown set when its indices still exist.
    void setTiles(std::vector<Tile> tiles, BodyFrame body);
    int tileCount() const { return int(mTiles.size()); }
    // Changes one tile's marks, body colour and caption without touching its geometry (its vertex
    // colours are re-uploaded). No effect for an index out of range.
    void updateMarks(int index, unsigned marks, QColor colour, QString caption);

    // Shows every tile at `frame` (view frames; each tile at frame * speed, looped as
    // loopedFrame()). Schedules a repaint.
    void setTime(double frame);
    double time() const { return mTime; }

    // Which tiles are drawn, in this order: empty = all of them in the grid; one index = that tile
    // alone filling the view ("enlarge"); two = side by side (A/B). Overlays are drawn only when
    // one or two are shown. Indices out of range are dropped.
    void setShown(std::vector<int> indices);
    const std::vector<int>& shown() const { return mShownRequest; }

    // Sketchbook: each character drawn at once at every sketchFrames() pose of its sketchPoses
    // (older ones washed out), static; the cells fit the whole path. Off: animated in place.
    void setSketchbook(bool on);
    bool sketchbook() const { return mSketchbook; }

    enum class ViewPreset { Front, Side, Top, ThreeQuarter };
    // Front: facing the characters; Side: a quarter turn round from the front; Top: from above (pitch 89);
    // ThreeQuarter: 35 degrees round, 15 from above. Resets zoom and pan.
    void setViewPreset(ViewPreset preset);
    // Resets pan and zoom so every shown tile fits its cell; keeps yaw and pitch.
    void frameAll();
    const TileCamera& camera() const { return mCamera; }
    // Sets yaw and pitch (degrees; pitch clamped to [-89, 89]), zoom (> 0) and pan as given.
    void setCamera(const TileCamera& camera);

    // The shown tile whose cell holds the point (widget coordinates), -1 for none.
    int tileAt(QPoint widgetPos) const;
    // The joint of `tile` drawn nearest the point at the current time (every strobed pose in the
    // sketchbook) within 12 logical pixels, -1 for none or a tile that is not shown.
    int jointAt(int tile, QPoint widgetPos) const;
    // A shown tile's cell in widget coordinates; empty when it is not shown.
    QRect tileRect(int index) const;
    // Where a point of the tile's scene (as its poses and overlay have it, scene units) is drawn,
    // widget coordinates; NaN when the tile is not shown.
    QPointF project(int tile, const Eigen::Vector3d& scenePoint) const;

    qint64 framesDrawn() const { return mFramesDrawn; } // frames drawn on screen so far (not grabs)
    // The view as it draws now (widget size, device pixels), rendered offscreen; null before the
    // window has been shown once (no OpenGL context yet).
    QImage grabFramebuffer();
    // The OpenGL window inside (e.g. to wait for it to be exposed).
    QWindow* renderWindow() const;

    // The colours the view paints with (for tests and for matching widgets around it).
    static QColor backgroundColour(); // between and around the cells
    static QColor cellColour();       // a cell's background
    static QColor labelColour();      // the number in a cell's top left corner
    static QColor selectedColour();   // the frame of a TileMark::Selected cell

signals:
    void clicked(int tile, Qt::KeyboardModifiers modifiers); // left press and release within 4 px; -1: empty space
    void doubleClicked(int tile);                            // its press is not also a click
    void contextMenuRequested(int tile, QPoint globalPos);   // right press and release within 4 px
    void hovered(int tile, QPoint globalPos);                // the tile under the mouse changed; -1 on leaving

protected:
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;

private:
    struct Item;
    struct Gl;
    friend class TileWindow;

    void initializeGL();
    // Draws every shown cell into the bound framebuffer (`device` is its QPainter target).
    void render(QPaintDevice& device, double dpr);
    void scheduleFrame();

    void rebuild();            // meshes, buffers' layout, extent (after setTiles / setSketchbook)
    void relayout();           // the grid and projection (after resize, shown, camera)
    void ensureLayout() const; // relayout() when the size changed unseen (a hidden widget's resize)
    void uploadStatic();       // colours and indices
    void writeShadowColours(int index); // the shadow discs' flat colours, from the cell's (selected or not)
    void writeVertices();      // the animated vertices at mTime into mVertices
    // Over the characters: the overlays (per frame), then frames, numbers, badges and captions,
    // which change only with the tiles, their marks or the layout: drawn once into mDecor and
    // painted as one image (the OpenGL paint engine keeps its texture while it is unchanged;
    // drawing them every frame cost llvmpipe a buffer allocation per rectangle).
    void drawOverlays(class QPainter& painter);
    void drawDecor(class QPainter& painter);
    Eigen::Vector3d localOffset(int tile) const; // scene offset that puts the tile's centre at x = z = 0
    int shownSlot(int tile) const;               // position in mShown, -1 none
    bool isDrawn(int tile) const;                // a valid tile (not an empty cell)

    std::vector<std::unique_ptr<Item>> mItems;
    std::vector<Tile> mTiles;
    BodyFrame mBody;
    std::vector<int> mShownRequest;
    std::vector<int> mShown; // the tiles drawn (every one when mShownRequest is empty)
    bool mSketchbook = false;
    double mTime = 0.0;
    TileCamera mCamera;
    bool mCameraSet = false; // the first tiles pick the default view
    double mFrontYaw = 0.0;  // the yaw that faces the characters (degrees)
    TileExtent mExtent;
    TileGrid mGrid;
    QSize mLayoutSize; // the size mGrid was laid out for
    TileProjection mProjection;
    int mTopBand = 0;
    int mBottomBand = 0;
    std::vector<float> mVertices;   // every item's vertices, kFloatsPerVertex each
    std::vector<float> mColours;    // kFloatsPerColour each
    std::vector<std::uint32_t> mIndices;
    bool mStaticDirty = true;
    QImage mDecor;            // drawDecor() at the layout's size, device pixels
    bool mDecorDirty = true;
    bool mVerticesDirty = true;
    std::unique_ptr<Gl> mGl;
    qint64 mFramesDrawn = 0;
    int mSamples = 0;
    class TileWindow* mWindow = nullptr; // owned by mContainer
    QWidget* mContainer = nullptr;

    // mouse
    QPoint mPressPos;
    QPoint mLastPos;
    Qt::MouseButton mPressButton = Qt::NoButton;
    bool mDragging = false;
    bool mDoubleClickPress = false;
    int mHovered = -1;
};

} // namespace evo
