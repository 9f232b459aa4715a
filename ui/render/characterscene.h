#pragma once

#include "libevo/motion/bodyparts.h"
#include "libevo/motion/forwardkinematics.h"
#include "libevo/motion/skeleton.h"

#include <Eigen/Core>
#include <QColor>
#include <QPoint>
#include <Qt>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QImage;
class QWidget;

namespace evo {

// A sign floating above a character's head (a small diamond in markColour()).
enum class CharacterMark { None, Replaced, BestEffort };

// The colour a mark is drawn in (blue for Replaced, red for BestEffort); invalid for None.
QColor markColour(CharacterMark mark);

// One animated character in a CharacterScene.
struct CharacterInstance {
    // Read during setCharacters() only (the scene keeps what it needs), so it may go away after.
    const Skeleton* skeleton = nullptr;
    // World poses of every frame (computePoses(clip, true)): jointCount must match the skeleton
    // and frameCount be >= 1. End Sites are drawn when present. Shared, because the scene reads
    // them on every setTime().
    std::shared_ptr<const Poses> poses;
    QColor colour = QColor(224, 138, 60);
    // The body's up axis and height (bodyFrame()), when the caller measured it once for many
    // characters of one clip; empty: measured from `poses`.
    std::optional<BodyFrame> body;
    // Where the character is placed, in scene units: the file units, after the turn that puts
    // the body's up axis on the scene's +Y. The ground is the plane y = 0.
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    bool highlighted = false; // a ring on the ground under the character
    // Optional: when the size is the skeleton's joint count, a valid entry overrides the colour
    // of the bones starting at that joint (and of the head sphere for the head joint), drawn as
    // is rather than shaded by body side, so that a joint mask can be shown. Empty: `colour`.
    std::vector<QColor> jointColours;
    CharacterMark mark = CharacterMark::None;
    // Frames of `poses` per frame of the scene's time: a character whose motion has a shorter
    // frame time (a faster tempo) than the clock's plays faster. Shown at time × speed, looped.
    double speed = 1.0;
};

// What is under a point of the view: `character` is the index into the vector given to
// setCharacters() (skipped entries keep their index), `joint` a joint of its skeleton; -1 for none.
struct SceneHit {
    int character = -1;
    int joint = -1;
    bool operator==(const SceneHit&) const = default;
};

// Mouse callbacks of a CharacterScene; each may be empty. Positions are in the widget's
// coordinates; globalPos in screen coordinates (for a context menu).
struct SceneInteraction {
    // Left button pressed and released within a few pixels (a longer drag moves the camera).
    std::function<void(SceneHit, Qt::KeyboardModifiers)> clicked;
    // Left double click. The press that makes it a double click is not also a click.
    std::function<void(SceneHit)> doubleClicked;
    // Right button pressed and released within a few pixels (a right drag turns the camera).
    std::function<void(SceneHit, QPoint globalPos)> contextMenu;
    // The mouse moved with no button held, or left the view (then with an empty hit).
    std::function<void(SceneHit, QPoint globalPos)> hovered;
};

// A 3D view of animated characters on a ground grid, with a camera the user can orbit. Kept
// small so the renderer behind it (Qt3D today) can be replaced.
class CharacterScene {
public:
    virtual ~CharacterScene() = default;

    // Replaces every character. Invalid entries (no skeleton or poses, joint count mismatch,
    // no frames) are skipped with a warning. Does not move the camera (see frameAll()).
    virtual void setCharacters(const std::vector<CharacterInstance>& characters) = 0;

    // Shows every character at `frame` (in frames, not seconds; fractional frames blend the
    // two nearest). Each character loops over its own frame count (see loopedFrame()).
    virtual void setTime(double frame) = 0;
    virtual double time() const = 0;

    // The widget to put in a layout; owned by the scene.
    virtual QWidget* widget() = 0;

    // Moves the camera, keeping its viewing direction, so every character over all its frames
    // fits in the view. The first call that finds characters looks from a three-quarter front
    // view of the first one, slightly from above; later calls keep where the user has turned.
    virtual void frameAll() = 0;

    // Calls `done` with the next rendered frame (widget-sized, device pixels). Only called while
    // the widget is shown; never after the scene is destroyed. QWidget::grab() cannot see a
    // Qt3D window, so this is the way to take a picture of the view.
    virtual void captureImage(std::function<void(QImage)> done) = 0;

    // The character and joint drawn at `widgetPos` (widget coordinates, logical pixels): the
    // character whose bones, as drawn now (every pose in sketchbook mode), the view ray passes
    // closest to the camera within the bone radius plus a few pixels; its joint nearest the ray
    // (within 0.08 body heights, else the one the hit bone starts at). {-1, -1} for empty space.
    virtual SceneHit pick(QPoint widgetPos) const = 0;

    // Replaces the mouse callbacks. Camera drags keep working; callbacks run on the GUI thread
    // from the view's event handling and may change the scene, but must not destroy it.
    virtual void setInteraction(SceneInteraction interaction) = 0;

    // Sketchbook mode: each character drawn at once in every pose of sketchFrames() (frames 0, 4,
    // 8, ...; see charactermesh.h), older poses washed out, the last in full colour; ring and mark
    // at the last pose. The drawing is static: setTime() only records the time. Off: animated.
    virtual void setSketchbook(bool on) = 0;
    virtual bool sketchbook() const = 0;

    // As frameAll() for the character with this index (as SceneHit::character) alone, over all
    // its frames. No effect for an index that is not shown.
    virtual void frameCharacter(int index) = 0;

    // Follow the root: while on (off in a new scene; the editor's preview turns it on), the camera keeps the first character's hips (its
    // pelvis, else its root joint) where they are on screen as setTime() moves them over the
    // ground (the height is not followed), so a walking clip stays in view; frameAll() then
    // frames the character where it is now rather than its whole path.
    virtual void setFollowRoot(bool on) { (void)on; }
    virtual bool followRoot() const { return false; }
};

// The Qt3D implementation (Qt3DCharacterScene). `parent` becomes the widget's parent.
std::unique_ptr<CharacterScene> createCharacterScene(QWidget* parent = nullptr);

} // namespace evo
