#include "libevo/motion/bodyparts.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace evo {

QString bodyPartName(BodyPart part)
{
    switch (part) {
    case BodyPart::Head: return QStringLiteral("Head");
    case BodyPart::Neck: return QStringLiteral("Neck");
    case BodyPart::UpperTrunk: return QStringLiteral("UpperTrunk");
    case BodyPart::MiddleTrunk: return QStringLiteral("MiddleTrunk");
    case BodyPart::LowerTrunk: return QStringLiteral("LowerTrunk");
    case BodyPart::UpperArm: return QStringLiteral("UpperArm");
    case BodyPart::ForeArm: return QStringLiteral("ForeArm");
    case BodyPart::Hand: return QStringLiteral("Hand");
    case BodyPart::Thigh: return QStringLiteral("Thigh");
    case BodyPart::Shank: return QStringLiteral("Shank");
    case BodyPart::Foot: return QStringLiteral("Foot");
    case BodyPart::Toe: return QStringLiteral("Toe");
    case BodyPart::Other: break;
    }
    return QStringLiteral("Other");
}

QString sideName(Side side)
{
    switch (side) {
    case Side::Left: return QStringLiteral("Left");
    case Side::Right: return QStringLiteral("Right");
    case Side::None: break;
    }
    return QStringLiteral("None");
}

namespace {

bool isDigits(const QString& s)
{
    return !s.isEmpty() && std::all_of(s.begin(), s.end(), [](QChar c) { return c.isDigit(); });
}

// Rig-only joints: controls, IK targets, roll pivots, twist bones, mesh helpers, end markers.
bool isHelperToken(const QString& t)
{
    static const char* const words[] = {"rigmesh", "ctrl", "control", "helper", "target", "pole",
                                        "nub", "dummy", "twist", "roll", "tail", "armature"};
    for (const char* w : words) {
        if (t.contains(QLatin1String(w)))
            return true;
    }
    static const char* const exact[] = {"end", "ik", "fk", "mch", "org", "ctl", "site"};
    for (const char* w : exact) {
        if (t == QLatin1String(w))
            return true;
    }
    return false;
}

// Name prefixes that carry no anatomy: HumanIK "Character1", 3ds Max "Bip01", Mixamo without
// its colon, Rigify "DEF", the Fox's "b".
bool isNoiseToken(const QString& t)
{
    static const char* const words[] = {"character", "bip", "mixamorig", "def", "b", "bone", "jnt", "joint"};
    QString stem = t;
    while (!stem.isEmpty() && stem.back().isDigit())
        stem.chop(1);
    for (const char* w : words) {
        if (stem == QLatin1String(w))
            return true;
    }
    return false;
}

struct ParsedName {
    QString stem;   // lower case, sides and noise removed, no trailing digits
    int index = -1; // trailing number ("Spine2" -> 2, "spine_01" -> 1), -1 when none
    Side side = Side::None;
    bool helper = false;
};

ParsedName parseName(QStringView full)
{
    ParsedName out;
    if (full.startsWith(u"__")) { // MakeHuman helper joints
        out.helper = true;
        return out;
    }
    QStringView name = full;
    const qsizetype cut = std::max(name.lastIndexOf(u':'), name.lastIndexOf(u'|'));
    if (cut >= 0)
        name = name.mid(cut + 1);
    if (name.contains(u"IK")) // "LeftFootIK", "IK_Hand"
        out.helper = true;

    QStringList tokens;
    QString current;
    for (QChar c : name) {
        if (c == u'_' || c == u'.' || c == u'-' || c == u' ') {
            if (!current.isEmpty())
                tokens << current;
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.isEmpty())
        tokens << current;

    QString base;
    for (QString t : tokens) {
        const QString lower = t.toLower();
        if (lower == u"l" || lower == u"left") {
            out.side = Side::Left;
            continue;
        }
        if (lower == u"r" || lower == u"right") {
            out.side = Side::Right;
            continue;
        }
        if (isDigits(t)) { // "spine_01", "b_Head_05", "Bone.001": a number for what came before
            if (out.index < 0 && !base.isEmpty() && !base.back().isDigit())
                out.index = t.toInt();
            continue;
        }
        if (isNoiseToken(lower))
            continue;
        if (lower.startsWith(u"left")) {
            out.side = Side::Left;
            t = t.mid(4);
        } else if (lower.startsWith(u"right")) {
            out.side = Side::Right;
            t = t.mid(5);
        } else if (t.size() >= 3 && (t[0] == u'L' || t[0] == u'R') && t[1].isUpper() && t[2].isLower()) {
            out.side = t[0] == u'L' ? Side::Left : Side::Right; // CMU "LHipJoint", "RThumb"
            t = t.mid(1);
        }
        const QString rest = t.toLower();
        if (isHelperToken(rest))
            out.helper = true;
        if (!base.isEmpty() && !rest.isEmpty() && out.index >= 0)
            out.index = -1; // a number in the middle names nothing we use
        base += rest;
    }
    qsizetype digits = 0;
    while (digits < base.size() && base[base.size() - 1 - digits].isDigit())
        ++digits;
    if (digits > 0) {
        out.index = base.right(digits).toInt();
        base.chop(digits);
    }
    out.stem = base;
    return out;
}

bool has(const QString& s, const char* word) { return s.contains(QLatin1String(word)); }
bool starts(const QString& s, const char* word) { return s.startsWith(QLatin1String(word)); }

BodyPart partOfStem(const QString& s, int index, Side side)
{
    if (s.isEmpty())
        return BodyPart::Other;
    // Order matters: "forearm" before "arm" (and before "ear"), "toe" before "foot",
    // "upleg" before "leg", "hipjoint" before the sided "hip".
    if (has(s, "hipjoint"))
        return BodyPart::LowerTrunk; // CMU: the bone from the pelvis centre to the hip joint
    if (has(s, "forearm") || has(s, "loarm") || has(s, "lowerarm") || has(s, "elbow")
        || has(s, "radius") || has(s, "ulna"))
        return BodyPart::ForeArm;
    if (has(s, "upperarm") || has(s, "uparm") || has(s, "humerus"))
        return BodyPart::UpperArm;
    if (has(s, "clavicle") || has(s, "collar") || has(s, "shoulder") || has(s, "scapula"))
        return BodyPart::UpperTrunk;
    if (has(s, "hand") || has(s, "wrist") || has(s, "palm") || has(s, "finger")
        || has(s, "thumb") || has(s, "index") || has(s, "middle") || has(s, "ring")
        || has(s, "pinky") || has(s, "little") || has(s, "carpal") || has(s, "knuckle"))
        return BodyPart::Hand;
    if (has(s, "arm"))
        return BodyPart::UpperArm; // CMU / Mixamo / HumanIK "LeftArm"
    if (has(s, "toe") || s == u"ball")
        return BodyPart::Toe;
    if (has(s, "foot") || has(s, "ankle"))
        return index >= 2 ? BodyPart::Toe : BodyPart::Foot; // Fox: Foot01 = foot, Foot02 = paw
    if (has(s, "upleg") || has(s, "upperleg") || has(s, "thigh") || has(s, "femur"))
        return BodyPart::Thigh;
    if (has(s, "loleg") || has(s, "lowerleg") || has(s, "shin") || has(s, "calf")
        || has(s, "knee") || has(s, "tibia") || has(s, "crus"))
        return BodyPart::Shank;
    if (has(s, "leg"))
        return index == 1 ? BodyPart::Thigh : BodyPart::Shank; // Fox: Leg01, Leg02; CMU: LeftLeg
    if (has(s, "hip") || has(s, "pelvis") || has(s, "lowerback"))
        return side == Side::None ? BodyPart::LowerTrunk : BodyPart::Thigh;
    if (has(s, "neck"))
        return BodyPart::Neck;
    if (has(s, "head") || has(s, "skull") || has(s, "jaw") || has(s, "tongue") || has(s, "teeth")
        || starts(s, "eye") || starts(s, "ear") || starts(s, "lip") || starts(s, "nose")
        || starts(s, "brow") || starts(s, "chin") || starts(s, "face"))
        return BodyPart::Head;
    if (has(s, "chest") || has(s, "thorax") || has(s, "upperback"))
        return BodyPart::UpperTrunk;
    if (has(s, "spine"))
        return index >= 2 ? BodyPart::UpperTrunk : BodyPart::MiddleTrunk;
    if (has(s, "abdomen") || has(s, "waist") || has(s, "lumbar") || has(s, "torso")
        || has(s, "back") || has(s, "belly"))
        return BodyPart::MiddleTrunk;
    return BodyPart::Other;
}

bool isAncestor(const Skeleton& s, int ancestor, int joint)
{
    for (int j = joint; j >= 0; j = s.joint(j).parent) {
        if (j == ancestor)
            return true;
    }
    return false;
}

int commonAncestor(const Skeleton& s, int a, int b)
{
    for (int j = a; j >= 0; j = s.joint(j).parent) {
        if (isAncestor(s, j, b))
            return j;
    }
    return -1;
}

int firstWith(const std::vector<JointPart>& parts, BodyPart part, Side side)
{
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].part == part && (side == Side::None || parts[i].side == side))
            return int(i);
    }
    return -1;
}

// First joint of `part` on `side` within the subtree of `root` (the whole skeleton when -1).
int firstInSubtree(const Skeleton& s, const std::vector<JointPart>& parts, int root, BodyPart part, Side side)
{
    for (int i = std::max(root, 0); i < s.jointCount(); ++i) {
        if (root >= 0 && i != root && !isAncestor(s, root, i))
            break; // pre-order: the subtree is the run of joints right after its root
        if (parts[size_t(i)].part == part && parts[size_t(i)].side == side)
            return i;
    }
    return -1;
}

BodyLandmarks::Limb findLimb(const Skeleton& s, const std::vector<JointPart>& parts, Side side,
                             BodyPart upper, BodyPart lower, BodyPart end, BodyPart tip)
{
    BodyLandmarks::Limb limb;
    limb.upper = firstInSubtree(s, parts, -1, upper, side);
    limb.lower = firstInSubtree(s, parts, limb.upper, lower, side);
    limb.end = firstInSubtree(s, parts, limb.lower >= 0 ? limb.lower : limb.upper, end, side);
    if (tip != BodyPart::Other && limb.end >= 0)
        limb.tip = firstInSubtree(s, parts, limb.end, tip, side);
    // "LeftShoulder - LeftElbow" style: no joint named for the upper segment, so the elbow's
    // parent on the same side stands for it.
    if (limb.upper < 0 && limb.lower >= 0) {
        const int parent = s.joint(limb.lower).parent;
        if (parent >= 0 && parts[size_t(parent)].side == side)
            limb.upper = parent;
    }
    return limb;
}

} // namespace

BodyLandmarks bodyLandmarks(const Skeleton& skeleton, const std::vector<JointPart>& parts)
{
    BodyLandmarks m;
    const Side sides[2] = {Side::Left, Side::Right};
    for (int k = 0; k < 2; ++k) {
        m.legs[k] = findLimb(skeleton, parts, sides[k], BodyPart::Thigh, BodyPart::Shank,
                             BodyPart::Foot, BodyPart::Toe);
        m.arms[k] = findLimb(skeleton, parts, sides[k], BodyPart::UpperArm, BodyPart::ForeArm,
                             BodyPart::Hand, BodyPart::Other);
    }
    for (int i = 0; i < skeleton.jointCount(); ++i) {
        const int parent = skeleton.joint(i).parent;
        if (parts[size_t(i)].part == BodyPart::Head
            && (parent < 0 || parts[size_t(parent)].part != BodyPart::Head)) {
            m.head = i;
            break;
        }
    }
    if (m.head >= 0) {
        for (int j = skeleton.joint(m.head).parent; j >= 0; j = skeleton.joint(j).parent) {
            if (parts[size_t(j)].part == BodyPart::Neck)
                m.neckBase = j; // keeps the lowest of a Neck, Neck1 chain
        }
    } else {
        m.neckBase = firstWith(parts, BodyPart::Neck, Side::None);
    }
    const int top = m.neckBase >= 0 ? m.neckBase : m.head;
    const int left = m.legs[0].upper, right = m.legs[1].upper;
    if (left >= 0 && right >= 0) {
        m.pelvis = commonAncestor(skeleton, left, right);
        if (top >= 0 && m.pelvis >= 0)
            m.pelvis = commonAncestor(skeleton, m.pelvis, top);
    }
    return m;
}

JointPart classifyJointName(QStringView name)
{
    const ParsedName p = parseName(name);
    if (p.helper)
        return {BodyPart::Other, p.side};
    const BodyPart part = partOfStem(p.stem, p.index, p.side);
    if (part == BodyPart::Other)
        return {BodyPart::Other, p.side};
    return {part, p.side};
}

bool isRigHelperName(QStringView name)
{
    return parseName(name).helper;
}

std::vector<JointPart> bodyParts(const Skeleton& skeleton)
{
    std::vector<JointPart> parts;
    parts.reserve(size_t(skeleton.jointCount()));
    for (const Joint& j : skeleton.joints())
        parts.push_back(classifyJointName(j.name));
    // The pelvis: where both legs and the spine meet.
    const int pelvis = bodyLandmarks(skeleton, parts).pelvis;
    if (pelvis >= 0 && parts[size_t(pelvis)].part == BodyPart::Other)
        parts[size_t(pelvis)] = {BodyPart::LowerTrunk, Side::None};
    return parts;
}

std::vector<JointPart> bodyParts(const Skeleton& skeleton, const BodyRoles& roles)
{
    std::vector<JointPart> parts(size_t(skeleton.jointCount()));
    auto set = [&](int j, BodyPart part, Side side) {
        if (j >= 0)
            parts[size_t(j)] = {part, side};
    };
    // `part` on `to` and on every joint above it up to, but not including, `from`.
    auto run = [&](int from, int to, BodyPart part, Side side) {
        for (int j = to; j >= 0 && j != from; j = skeleton.joint(j).parent)
            set(j, part, side);
    };
    // `part` on `root` and everything below it.
    auto below = [&](int root, BodyPart part, Side side) {
        if (root < 0)
            return;
        set(root, part, side);
        for (int j = root + 1; j < skeleton.jointCount() && isAncestor(skeleton, root, j); ++j)
            set(j, part, side);
    };
    if (roles.kind == BodyKind::Other)
        return parts;
    const int chest = roles.spine.empty() ? roles.pelvis : roles.spine.back();
    set(roles.pelvis, BodyPart::LowerTrunk, Side::None);
    for (const int j : roles.spine)
        set(j, j == chest ? BodyPart::UpperTrunk : BodyPart::MiddleTrunk, Side::None);
    below(roles.head, BodyPart::Head, Side::None);
    if (roles.head >= 0 && roles.neck >= 0)
        run(chest, skeleton.joint(roles.head).parent, BodyPart::Neck, Side::None);
    const Side sides[2] = {Side::Left, Side::Right};
    auto leg = [&](const BodyRoles::Leg& l, Side side) {
        if (l.thigh < 0)
            return;
        run(roles.pelvis, skeleton.joint(l.thigh).parent, BodyPart::LowerTrunk, Side::None);
        run(l.thigh, skeleton.joint(l.shin).parent, BodyPart::Thigh, side);
        set(l.thigh, BodyPart::Thigh, side);
        run(l.shin, skeleton.joint(l.foot).parent, BodyPart::Shank, side);
        set(l.shin, BodyPart::Shank, side);
        set(l.foot, BodyPart::Foot, side);
        if (l.toe >= 0) {
            run(l.foot, skeleton.joint(l.toe).parent, BodyPart::Foot, side);
            below(l.toe, BodyPart::Toe, side);
        }
    };
    for (int k = 0; k < 2; ++k) {
        leg(roles.legs[k], sides[k]);
        if (roles.kind == BodyKind::Quadruped) {
            const int top = roles.foreLegs[k].thigh;
            if (top >= 0)
                run(chest, skeleton.joint(top).parent, BodyPart::UpperTrunk, Side::None);
            leg(roles.foreLegs[k], sides[k]);
            continue;
        }
        const BodyRoles::Arm& a = roles.arms[k];
        if (a.upperArm < 0)
            continue;
        run(chest, skeleton.joint(a.upperArm).parent, BodyPart::UpperTrunk, Side::None);
        run(a.upperArm, skeleton.joint(a.forearm).parent, BodyPart::UpperArm, sides[k]);
        set(a.upperArm, BodyPart::UpperArm, sides[k]);
        if (a.hand >= 0)
            run(a.forearm, skeleton.joint(a.hand).parent, BodyPart::ForeArm, sides[k]);
        set(a.forearm, BodyPart::ForeArm, sides[k]);
        below(a.hand, BodyPart::Hand, sides[k]);
    }
    return parts;
}

BodyLandmarks bodyLandmarks(const BodyRoles& roles)
{
    BodyLandmarks m;
    if (roles.kind == BodyKind::Other)
        return m;
    m.pelvis = roles.pelvis;
    m.neckBase = roles.neck;
    m.head = roles.head;
    for (int k = 0; k < 2; ++k) {
        const BodyRoles::Leg& l = roles.legs[k];
        m.legs[k] = {l.thigh, l.shin, l.foot, l.toe};
        if (roles.kind == BodyKind::Quadruped) {
            const BodyRoles::Leg& f = roles.foreLegs[k];
            m.arms[k] = {f.thigh, f.shin, f.foot, -1};
        } else {
            const BodyRoles::Arm& a = roles.arms[k];
            m.arms[k] = {a.upperArm, a.forearm, a.hand, -1};
        }
    }
    return m;
}

RestPose restPose(const Skeleton& skeleton)
{
    RestPose rest;
    const auto n = size_t(skeleton.jointCount());
    rest.joints.resize(n);
    rest.endSites.assign(n, Eigen::Vector3d::Constant(NAN));
    for (size_t i = 0; i < n; ++i) {
        const Joint& j = skeleton.joint(int(i));
        rest.joints[i] = (j.parent < 0 ? Eigen::Vector3d::Zero() : rest.joints[size_t(j.parent)]) + j.offset;
        if (j.endSite)
            rest.endSites[i] = rest.joints[i] + *j.endSite;
    }
    return rest;
}

int upAxis(const Skeleton& skeleton)
{
    // From the feet up the legs to the hip joints: straight up in a standing rest pose, for
    // bipeds and for quadrupeds' hind legs alike. Without legs, from the feet to the head.
    const std::vector<JointPart> parts = bodyParts(skeleton);
    const BodyLandmarks marks = bodyLandmarks(skeleton, parts);
    const RestPose rest = restPose(skeleton);
    Eigen::Vector3d feet = Eigen::Vector3d::Zero(), top = Eigen::Vector3d::Zero();
    int nFeet = 0, nTop = 0;
    for (const BodyLandmarks::Limb& leg : marks.legs) {
        if (leg.upper >= 0) {
            top += rest.joints[size_t(leg.upper)];
            ++nTop;
        }
    }
    const bool legs = nTop > 0;
    for (size_t i = 0; i < parts.size(); ++i) {
        const BodyPart p = parts[i].part;
        if (p == BodyPart::Foot || p == BodyPart::Toe) {
            feet += rest.joints[i];
            ++nFeet;
        } else if (!legs && (p == BodyPart::Head || p == BodyPart::Neck)) {
            top += rest.joints[i];
            ++nTop;
        }
    }
    if (nFeet == 0 || nTop == 0)
        return 1;
    const Eigen::Vector3d up = top / nTop - feet / nFeet;
    if (!up.allFinite() || up.norm() < 1e-12)
        return 1;
    int axis = 1;
    up.cwiseAbs().maxCoeff(&axis);
    return axis;
}

BodyFrame bodyFrame(const BodyRoles& roles, const Skeleton& skeleton)
{
    return {roles.kind == BodyKind::Other ? upAxis(skeleton) : roles.up.axis, std::max(roles.height, 1e-9)};
}

BodyFrame bodyFrame(const Clip& clip)
{
    return bodyFrame(findBodyRoles(clip), clip.skeleton);
}

BodyFrame bodyFrame(const Skeleton& skeleton, const Poses& poses)
{
    return bodyFrame(findBodyRoles(skeleton, poses), skeleton);
}

BodyFrame bodyFrame(const Skeleton& skeleton)
{
    return {upAxis(skeleton), bodyHeight(skeleton)};
}

double bodyHeight(const Skeleton& skeleton)
{
    if (skeleton.jointCount() == 0)
        return 1e-9;
    const int axis = upAxis(skeleton);
    const RestPose rest = restPose(skeleton);
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < rest.joints.size(); ++i) {
        lo = std::min(lo, rest.joints[i][axis]);
        hi = std::max(hi, rest.joints[i][axis]);
        if (std::isfinite(rest.endSites[i][axis])) {
            lo = std::min(lo, rest.endSites[i][axis]);
            hi = std::max(hi, rest.endSites[i][axis]);
        }
    }
    return std::max(hi - lo, 1e-9);
}

} // namespace evo
