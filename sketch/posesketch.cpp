#include "sketch/posesketch.h"

#include "libevo/motion/bodyparts.h"
#include "sketch/charactermesh.h"

#include <Eigen/Eigenvalues>
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace evo {

namespace {

constexpr double kMargin = 0.05;        // of the rect's smaller side, each side
constexpr double kLineWidth = 0.016;    // of the drawn body height
constexpr double kFarSide = 0.45;       // how far far-side limbs are mixed towards the paper
constexpr double kOldest = 0.22;        // ink strength of the oldest pose of a faded sketch
constexpr double kInPlace = 0.5;        // travel below this many body heights: a walk in place
constexpr double kHand = 0.11;          // longest hand segment, in body heights (MASS has a 1.6 m End Site)

QColor mix(const QColor& a, const QColor& b, double t) // t = 0: a, t = 1: b
{
    auto m = [t](double x, double y) { return x + t * (y - x); };
    return QColor::fromRgbF(float(m(a.redF(), b.redF())), float(m(a.greenF(), b.greenF())),
                            float(m(a.blueF(), b.blueF())), float(m(a.alphaF(), b.alphaF())));
}

// A point of a pose: a joint, or a joint's End Site.
struct PointRef {
    int joint = -1;
    bool endSite = false;
};

// A drawn segment from `from` to the mean of `to` (one point, or a hand's fingers).
struct Bone {
    PointRef from;
    std::vector<PointRef> to;
    Side side = Side::None;
    double maxLength = 0.0; // file units; 0: as long as it is
};

// What to draw of one skeleton and how to view it, worked out once per drawing.
class Figure {
public:
    Figure(const Skeleton& skeleton, const Poses& poses);

    bool valid() const { return mValid; }
    int frameCount() const { return mPoses->frameCount; }
    double bodyHeight() const { return mBodyHeight; }

    // Projected (horizontal along the travel direction, up) coordinates in file units.
    Eigen::Vector2d project(const Eigen::Vector3d& scene) const { return {scene.dot(mRight), scene.y()}; }
    Eigen::Vector2d at(int frame, const PointRef& ref) const { return project(scene(frame, ref)); }
    double centreU(int frame) const { return at(frame, {mCentre, false}).x(); }

    // Calls fn(point) for every drawn point of the frame (the head as its circle's extremes).
    template<typename Fn>
    void forEachPoint(int frame, Fn fn, bool withHead = true) const;
    double lowest(int frame) const; // the lowest drawn point (head circle excluded)

    void draw(QPainter& p, int frame, const std::function<QPointF(Eigen::Vector2d)>& toImage, double scale,
              double lineWidth, const QColor& colour, const QColor& headColour, const QColor& paper) const;

private:
    Eigen::Vector3d scene(int frame, const PointRef& ref) const;
    Eigen::Vector2d boneEnd(int frame, const Bone& bone) const;
    bool leftIsNear(int frame) const;
    Eigen::Vector2d headCentre(int frame) const;

    bool mValid = false;
    const Poses* mPoses = nullptr;
    bool mHaveEndSites = false;
    Eigen::Matrix3d mAxes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d mRight = Eigen::Vector3d::UnitZ(); // scene, horizontal, unit
    Eigen::Vector3d mTowardViewer = -Eigen::Vector3d::UnitX();
    double mBodyHeight = 1.0;
    int mCentre = 0;
    int mSideLeft = -1, mSideRight = -1; // joints telling the body's left from its right
    std::vector<Bone> mBones;
    int mHeadJoint = -1;
    PointRef mHeadTop; // the head's bone runs from the head joint to here; joint -1: none
    double mHeadRadius = 0.0;
};

Figure::Figure(const Skeleton& skeleton, const Poses& poses)
    : mPoses(&poses)
{
    const int n = skeleton.jointCount();
    if (n == 0 || poses.jointCount != n || poses.frameCount < 1
        || poses.positions.size() != size_t(poses.frameCount) * size_t(n))
        return;
    mValid = true;
    mHaveEndSites = poses.endSites.size() == poses.positions.size();
    const BodyFrame body = bodyFrame(skeleton, poses); // as it stands in its frames
    mBodyHeight = body.height;
    mAxes = sceneAxes(body.upAxis);
    const std::vector<JointPart> parts = bodyParts(skeleton);
    const BodyLandmarks marks = bodyLandmarks(skeleton, parts);
    const RestPose rest = restPose(skeleton);
    const bool humanoid = marks.pelvis >= 0 && (marks.legs[0].upper >= 0 || marks.legs[1].upper >= 0);
    mCentre = marks.pelvis >= 0 ? marks.pelvis : 0;
    const double h = mBodyHeight;

    std::vector<bool> hasChildren(size_t(n), false);
    for (int j = 1; j < n; ++j)
        hasChildren[size_t(skeleton.joint(j).parent)] = true;
    auto restUp = [&](const PointRef& r) {
        const Eigen::Vector3d& p = r.endSite ? rest.endSites[size_t(r.joint)] : rest.joints[size_t(r.joint)];
        return (mAxes * p).y();
    };
    auto inSubtree = [&](int j, int root) { // strictly below `root`
        for (int a = skeleton.joint(j).parent; a >= 0; a = skeleton.joint(a).parent)
            if (a == root)
                return true;
        return false;
    };

    // The head: the head joint, or the highest leaf of the rest pose.
    mHeadJoint = marks.head;
    if (mHeadJoint < 0) {
        double best = -std::numeric_limits<double>::infinity();
        for (int j = 0; j < n; ++j) {
            if (hasChildren[size_t(j)] || (humanoid && parts[size_t(j)].part == BodyPart::Other))
                continue;
            const double up = restUp({j, bool(skeleton.joint(j).endSite)});
            if (up > best) {
                best = up;
                mHeadJoint = j;
            }
        }
    }
    if (mHeadJoint >= 0) {
        double length = 0.0;
        if (skeleton.joint(mHeadJoint).endSite) {
            mHeadTop = {mHeadJoint, true};
            length = skeleton.joint(mHeadJoint).endSite->norm();
        } else {
            // The highest point below the head joint (not the jaw, which comes first in MakeHuman).
            PointRef top;
            double best = -std::numeric_limits<double>::infinity();
            for (int j = mHeadJoint + 1; j < n && inSubtree(j, mHeadJoint); ++j)
                for (bool end : {false, true})
                    if ((!end || skeleton.joint(j).endSite) && restUp({j, end}) > best) {
                        best = restUp({j, end});
                        top = {j, end};
                    }
            if (top.joint >= 0) {
                mHeadTop = top;
                const auto& p = top.endSite ? rest.endSites[size_t(top.joint)] : rest.joints[size_t(top.joint)];
                length = (p - rest.joints[size_t(mHeadJoint)]).norm();
            }
        }
        mHeadRadius = mHeadTop.joint < 0 ? 0.06 * h : std::clamp(0.6 * length, 0.05 * h, 0.075 * h);
    }

    // Which joints are drawn: not below the head or a wrist, not a helper of a humanoid.
    std::vector<int> wrists;
    for (const auto& arm : marks.arms)
        if (arm.end >= 0)
            wrists.push_back(arm.end);
    std::vector<bool> drawn(size_t(n), true);
    for (int j = 1; j < n; ++j) {
        bool below = mHeadJoint >= 0 && inSubtree(j, mHeadJoint);
        for (int w : wrists)
            below = below || inSubtree(j, w);
        drawn[size_t(j)] = !below && !(humanoid && parts[size_t(j)].part == BodyPart::Other);
    }

    for (int j = 1; j < n; ++j) {
        if (!drawn[size_t(j)])
            continue;
        int a = skeleton.joint(j).parent;
        while (a > 0 && !drawn[size_t(a)])
            a = skeleton.joint(a).parent;
        mBones.push_back({{a, false}, {{j, false}}, parts[size_t(j)].side});
    }
    for (int j = 0; j < n; ++j) {
        if (!drawn[size_t(j)] || j == mHeadJoint)
            continue;
        const bool wrist = std::find(wrists.begin(), wrists.end(), j) != wrists.end();
        if (wrist) {
            Bone hand{{j, false}, {}, parts[size_t(j)].side, kHand * h};
            if (skeleton.joint(j).endSite && mHaveEndSites)
                hand.to.push_back({j, true});
            for (int k = j + 1; k < n && inSubtree(k, j); ++k) {
                if (humanoid && parts[size_t(k)].part == BodyPart::Other)
                    continue;
                hand.to.push_back({k, false});
                if (skeleton.joint(k).endSite && mHaveEndSites)
                    hand.to.push_back({k, true});
            }
            if (!hand.to.empty())
                mBones.push_back(std::move(hand));
        } else if (skeleton.joint(j).endSite && mHaveEndSites) {
            mBones.push_back({{j, false}, {{j, true}}, parts[size_t(j)].side});
        }
    }

    // Left and right: the hips, else the shoulders.
    for (const auto* pair : {&marks.legs, &marks.arms}) {
        if ((*pair)[0].upper >= 0 && (*pair)[1].upper >= 0) {
            mSideLeft = (*pair)[0].upper;
            mSideRight = (*pair)[1].upper;
            break;
        }
    }

    // The travel direction: the principal horizontal direction of the pelvis's path.
    const int frames = poses.frameCount;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    std::vector<Eigen::Vector2d> path(static_cast<size_t>(frames));
    for (int f = 0; f < frames; ++f) {
        const Eigen::Vector3d c = mAxes * poses.position(f, mCentre);
        path[size_t(f)] = {c.x(), c.z()};
        mean += path[size_t(f)];
    }
    mean /= frames;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& q : path)
        cov += (q - mean) * (q - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(cov);
    Eigen::Vector2d along = eigen.eigenvectors().col(1); // the larger eigenvalue's
    double lo = 0.0, hi = 0.0;
    for (const auto& q : path) {
        lo = std::min(lo, (q - mean).dot(along));
        hi = std::max(hi, (q - mean).dot(along));
    }
    // Facing: left minus right, crossed with up, averaged over the clip (the rest pose's when
    // the average is undecided); scene +Z without hips or shoulders.
    Eigen::Vector3d facing = Eigen::Vector3d::UnitZ();
    if (mSideLeft >= 0) {
        Eigen::Vector3d left = Eigen::Vector3d::Zero();
        for (int f = 0; f < frames; ++f) {
            const Eigen::Vector3d d = mAxes * (poses.position(f, mSideLeft) - poses.position(f, mSideRight));
            if (d.norm() > 1e-9 * h)
                left += d.normalized();
        }
        left.y() = 0;
        if (!(left.norm() >= 0.1 * frames)) {
            left = mAxes * (rest.joints[size_t(mSideLeft)] - rest.joints[size_t(mSideRight)]);
            left.y() = 0;
        }
        if (left.allFinite() && left.norm() > 1e-9 * h)
            facing = left.normalized().cross(Eigen::Vector3d::UnitY());
    }
    if (hi - lo >= kInPlace * h && along.allFinite()) {
        // From the first frame towards the last; the way it faces when the path comes back.
        const double net = (path.back() - path.front()).dot(along);
        const double sign = std::abs(net) >= 0.25 * h ? net : along.dot(Eigen::Vector2d(facing.x(), facing.z()));
        if (sign < 0)
            along = -along;
        mRight = Eigen::Vector3d(along.x(), 0.0, along.y()).normalized();
    } else {
        mRight = facing;
    }
    mTowardViewer = mRight.cross(Eigen::Vector3d::UnitY()); // right × up, as a camera's +z
}

Eigen::Vector3d Figure::scene(int frame, const PointRef& ref) const
{
    const size_t i = size_t(frame) * size_t(mPoses->jointCount) + size_t(ref.joint);
    if (ref.endSite && !mHaveEndSites)
        return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    return mAxes * (ref.endSite ? mPoses->endSites[i] : mPoses->positions[i]);
}

Eigen::Vector2d Figure::boneEnd(int frame, const Bone& bone) const
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (const PointRef& r : bone.to) {
        const Eigen::Vector3d q = scene(frame, r);
        if (q.allFinite()) {
            sum += q;
            ++count;
        }
    }
    if (count == 0)
        return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector3d end = sum / count;
    if (bone.maxLength > 0) {
        const Eigen::Vector3d start = scene(frame, bone.from);
        const double length = (end - start).norm();
        if (length > bone.maxLength)
            end = start + (end - start) * (bone.maxLength / length);
    }
    return project(end);
}

bool Figure::leftIsNear(int frame) const
{
    if (mSideLeft < 0)
        return true;
    return (scene(frame, {mSideLeft, false}) - scene(frame, {mSideRight, false})).dot(mTowardViewer) >= 0;
}

// Over the head's bone, resting on the head joint when the bone is longer than the circle
// (a cartoon head), so that the neck still reaches it.
Eigen::Vector2d Figure::headCentre(int frame) const
{
    const Eigen::Vector3d base = scene(frame, {mHeadJoint, false});
    if (mHeadTop.joint < 0)
        return project(base);
    const Eigen::Vector3d top = scene(frame, mHeadTop);
    const double length = (top - base).norm();
    if (!top.allFinite() || length < 1e-9)
        return project(base);
    return project(base + (top - base) * (std::min(0.5 * length, mHeadRadius) / length));
}

template<typename Fn>
void Figure::forEachPoint(int frame, Fn fn, bool withHead) const
{
    fn(at(frame, {mCentre, false}));
    for (const Bone& bone : mBones) {
        const Eigen::Vector2d a = at(frame, bone.from), b = boneEnd(frame, bone);
        if (a.allFinite())
            fn(a);
        if (b.allFinite())
            fn(b);
    }
    if (withHead && mHeadJoint >= 0) {
        const Eigen::Vector2d c = headCentre(frame);
        fn(c - Eigen::Vector2d::Constant(mHeadRadius));
        fn(c + Eigen::Vector2d::Constant(mHeadRadius));
    }
}

double Figure::lowest(int frame) const
{
    double low = std::numeric_limits<double>::infinity();
    forEachPoint(frame, [&](const Eigen::Vector2d& q) { low = std::min(low, q.y()); }, false);
    return low;
}

void Figure::draw(QPainter& p, int frame, const std::function<QPointF(Eigen::Vector2d)>& toImage, double scale,
                  double lineWidth, const QColor& colour, const QColor& headColour, const QColor& paper) const
{
    const bool leftNear = leftIsNear(frame);
    const QColor far = mix(colour, paper, kFarSide);
    auto isFar = [&](Side s) { return s != Side::None && ((s == Side::Left) != leftNear); };
    QPen pen(colour, lineWidth, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    // Far limbs first, then the trunk and the near limbs over them.
    for (bool farPass : {true, false}) {
        pen.setColor(farPass ? far : colour);
        p.setPen(pen);
        for (const Bone& bone : mBones) {
            if (isFar(bone.side) != farPass)
                continue;
            const Eigen::Vector2d a = at(frame, bone.from), b = boneEnd(frame, bone);
            if (!a.allFinite() || !b.allFinite() || (a - b).norm() < 1e-6 * mBodyHeight)
                continue;
            p.drawLine(toImage(a), toImage(b));
        }
    }
    if (mHeadJoint >= 0) {
        const Eigen::Vector2d c = headCentre(frame);
        p.setPen(Qt::NoPen);
        p.setBrush(headColour);
        const double r = mHeadRadius * scale;
        p.drawEllipse(toImage(c), r, r);
        p.setBrush(Qt::NoBrush);
    }
}

double lineWidthFor(const SketchStyle& style, double bodyPixels)
{
    return style.lineWidth > 0 ? style.lineWidth : std::max(1.0, kLineWidth * bodyPixels);
}

// Extents of projected points.
struct Extent {
    double uMin = std::numeric_limits<double>::infinity(), uMax = -std::numeric_limits<double>::infinity();
    double vMin = std::numeric_limits<double>::infinity(), vMax = -std::numeric_limits<double>::infinity();
    void add(double u, double v)
    {
        uMin = std::min(uMin, u);
        uMax = std::max(uMax, u);
        vMin = std::min(vMin, v);
        vMax = std::max(vMax, v);
    }
};

// The scale that fits `e` (grown to at least `minSize` file units each way) into `area`, less
// half a line each side. Returns the line width through `lineWidth`.
double fitScale(const Extent& e, const QRectF& area, double minSize, const SketchStyle& style, double bodyHeight,
                double& lineWidth)
{
    const double w = std::max(e.uMax - e.uMin, minSize), h = std::max(e.vMax - e.vMin, minSize);
    double s = std::min(area.width() / w, area.height() / h);
    lineWidth = lineWidthFor(style, s * bodyHeight);
    s = std::min((area.width() - lineWidth) / w, (area.height() - lineWidth) / h);
    return std::max(s, 0.0);
}

void drawGround(QPainter& p, double y, double left, double right, double lineWidth, const SketchStyle& style)
{
    if (!style.groundLine)
        return;
    p.setPen(QPen(mix(style.background, style.ink, 0.3), std::max(1.0, 0.6 * lineWidth), Qt::SolidLine, Qt::RoundCap));
    p.drawLine(QPointF(left, y), QPointF(right, y));
}

} // namespace

int sketchStep(double frameTime, int stepAt30fps)
{
    if (!(frameTime > 0) || !std::isfinite(frameTime))
        return std::max(stepAt30fps, 1);
    return std::max(1, int(std::lround(stepAt30fps / (30.0 * frameTime))));
}

std::vector<int> sketchFrames(int frameCount, int step)
{
    step = std::max(step, 1);
    std::vector<int> frames;
    for (int f = 0; f < frameCount; f += step)
        frames.push_back(f);
    return frames;
}

void drawPose(QPainter& p, const QRectF& rect, const Skeleton& skeleton, const Poses& poses, int frame,
              const SketchStyle& style)
{
    p.save();
    p.fillRect(rect, style.background);
    const Figure figure(skeleton, poses);
    if (!figure.valid()) {
        p.restore();
        return;
    }
    p.setRenderHint(QPainter::Antialiasing);
    frame = std::clamp(frame, 0, figure.frameCount() - 1);

    Extent e;
    double ground = std::numeric_limits<double>::infinity();
    for (int f = 0; f < figure.frameCount(); ++f) {
        const double cu = figure.centreU(f);
        figure.forEachPoint(f, [&](const Eigen::Vector2d& q) { e.add(q.x() - cu, q.y()); });
        ground = std::min(ground, figure.lowest(f));
    }
    const double margin = kMargin * std::min(rect.width(), rect.height());
    const QRectF area = rect.adjusted(margin, margin, -margin, -margin);
    double lineWidth = 1.0;
    const double s = fitScale(e, area, 0.05 * figure.bodyHeight(), style, figure.bodyHeight(), lineWidth);
    const double cu = figure.centreU(frame), midU = 0.5 * (e.uMin + e.uMax), midV = 0.5 * (e.vMin + e.vMax);
    const QPointF centre = area.center();
    auto toImage = [&](const Eigen::Vector2d& q) {
        return QPointF(centre.x() + s * (q.x() - cu - midU), centre.y() - s * (q.y() - midV));
    };
    drawGround(p, centre.y() - s * (ground - midV), area.left(), area.right(), lineWidth, style);
    figure.draw(p, frame, toImage, s, lineWidth, style.ink, style.accent, style.background);
    p.restore();
}

void drawSketch(QPainter& p, const QRectF& rect, const Skeleton& skeleton, const Poses& poses,
                const SketchStyle& style, const QString& label)
{
    p.save();
    p.fillRect(rect, style.background);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    QRectF figureRect = rect;
    if (!label.isEmpty()) {
        const double band = std::clamp(0.12 * rect.height(), 10.0, 28.0);
        figureRect.setBottom(rect.bottom() - band);
        QFont font = p.font();
        font.setPixelSize(std::max(7, int(std::lround(0.62 * band))));
        p.setFont(font);
        p.setPen(style.ink);
        const QRectF textRect(rect.left() + 4, figureRect.bottom(), rect.width() - 8, band);
        const QString text = QFontMetricsF(font).elidedText(label, Qt::ElideRight, textRect.width());
        p.drawText(textRect, Qt::AlignHCenter | Qt::AlignTop, text);
    }
    const Figure figure(skeleton, poses);
    if (!figure.valid()) {
        p.restore();
        return;
    }
    const std::vector<int> frames = sketchFrames(figure.frameCount(), style.frameStep);

    Extent e;
    for (int f : frames)
        figure.forEachPoint(f, [&](const Eigen::Vector2d& q) { e.add(q.x(), q.y()); });
    double ground = std::numeric_limits<double>::infinity();
    for (int f = 0; f < figure.frameCount(); ++f)
        ground = std::min(ground, figure.lowest(f));
    e.vMin = std::min(e.vMin, ground);
    const double margin = kMargin * std::min(figureRect.width(), figureRect.height());
    QRectF area = figureRect.adjusted(margin, margin, -margin, -margin);
    if (!label.isEmpty())
        area.setBottom(figureRect.bottom() - 0.15 * (rect.bottom() - figureRect.bottom())); // the band is most of the margin
    double lineWidth = 1.0;
    const double s = fitScale(e, area, 0.05 * figure.bodyHeight(), style, figure.bodyHeight(), lineWidth);
    const double midU = 0.5 * (e.uMin + e.uMax), midV = 0.5 * (e.vMin + e.vMax);
    const QPointF centre = area.center();
    auto toImage = [&](const Eigen::Vector2d& q) {
        return QPointF(centre.x() + s * (q.x() - midU), centre.y() - s * (q.y() - midV));
    };
    const double reach = 0.5 * s * (e.uMax - e.uMin) + 0.15 * s * figure.bodyHeight();
    drawGround(p, centre.y() - s * (ground - midV), std::max(area.left(), centre.x() - reach),
               std::min(area.right(), centre.x() + reach), lineWidth, style);
    const int count = int(frames.size());
    for (int i = 0; i < count; ++i) {
        const bool last = i == count - 1;
        const double t = count > 1 ? double(i) / (count - 1) : 1.0;
        const double strength = style.fadeOlder ? kOldest + (1.0 - kOldest) * t : 1.0;
        const QColor ink = last ? style.accent : mix(style.background, style.ink, strength);
        const QColor head = last ? style.accent : mix(style.background, style.accent, strength);
        figure.draw(p, frames[size_t(i)], toImage, s, lineWidth, ink, head, style.background);
    }
    p.restore();
}

QImage sketchImage(const Skeleton& skeleton, const Poses& poses, QSize size, const SketchStyle& style,
                   const QString& label)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return image;
    image.fill(style.background); // a translucent background must not leave the memory showing
    QPainter p(&image);
    drawSketch(p, QRectF(QPointF(0, 0), QSizeF(size)), skeleton, poses, style, label);
    return image;
}

QImage poseImage(const Skeleton& skeleton, const Poses& poses, int frame, QSize size, const SketchStyle& style)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return image;
    image.fill(style.background); // a translucent background must not leave the memory showing
    QPainter p(&image);
    drawPose(p, QRectF(QPointF(0, 0), QSizeF(size)), skeleton, poses, frame, style);
    return image;
}

QImage contactSheet(const std::vector<SketchEntry>& entries, QSize cell, int columns, const SketchStyle& style)
{
    columns = std::max(columns, 1);
    if (entries.empty() || cell.isEmpty())
        return {};
    const int rows = (int(entries.size()) + columns - 1) / columns;
    QImage image(columns * cell.width(), rows * cell.height(), QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return image;
    image.fill(style.background);
    QPainter p(&image);
    static const Poses kNoPoses;
    static const Skeleton kNoSkeleton;
    for (size_t i = 0; i < entries.size(); ++i) {
        const SketchEntry& entry = entries[i];
        const QRectF r(QPointF(double(int(i) % columns * cell.width()), double(int(i) / columns * cell.height())),
                       QSizeF(cell));
        const bool have = entry.skeleton && entry.poses;
        SketchStyle cellStyle = style;
        if (entry.frameStep > 0)
            cellStyle.frameStep = entry.frameStep;
        drawSketch(p, r, have ? *entry.skeleton : kNoSkeleton, have ? *entry.poses : kNoPoses, cellStyle, entry.label);
    }
    // Faint rules between the cells.
    p.setPen(QPen(mix(style.background, style.ink, 0.12), 1.0));
    for (int c = 1; c < columns; ++c)
        p.drawLine(QPointF(c * cell.width() - 0.5, 0), QPointF(c * cell.width() - 0.5, image.height()));
    for (int r = 1; r < rows; ++r)
        p.drawLine(QPointF(0, r * cell.height() - 0.5), QPointF(image.width(), r * cell.height() - 0.5));
    return image;
}

} // namespace evo
