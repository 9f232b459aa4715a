#include "libevo/motion/massmodel.h"

#include <algorithm>
#include <cmath>

namespace evo {

namespace {

// de Leva's trunk sub-segment lengths (male, mm): suprasternale-xiphoid, xiphoid-omphalion,
// omphalion-mid-hip; and each centre's distance from its own proximal (upper) end.
constexpr double kUpperTrunkLength = 170.7, kMiddleTrunkLength = 215.5, kLowerTrunkLength = 145.7;
constexpr double kUpperTrunkCom = 0.2999, kMiddleTrunkCom = 0.4502, kLowerTrunkCom = 0.6115;
// Wrist-to-3rd-metacarpal over elbow-to-wrist (de Leva's male lengths 86.2 and 268.9 mm): the
// hand's extent when the skeleton has no finger joints to end it.
constexpr double kHandOverForeArm = 86.2 / 268.9;
// An End Site past the wrist with no finger joints is taken as the finger tips; the 3rd
// metacarpal head lies at about 45 % of the way (86 of a ~190 mm hand).
constexpr double kMet3OfHandLength = 0.45;
// Without a head-top End Site, the head joint is taken to sit at 40 % of the way from the neck
// base (C7) to the top of the head (typical skull base height over the C7-vertex length).
constexpr double kHeadJointOfHeadNeck = 0.40;

// A point of a joint chain: a joint, or that joint's End Site.
struct ChainPoint {
    int joint = -1;
    bool endSite = false;
};

struct Builder {
    const Skeleton& skeleton;
    RestPose rest;
    double eps;

    Eigen::Vector3d pos(const ChainPoint& p) const
    {
        return p.endSite ? rest.endSites[size_t(p.joint)] : rest.joints[size_t(p.joint)];
    }

    // Joints from `ancestor` down to `joint`, both included; empty if not an ancestor.
    std::vector<ChainPoint> path(int ancestor, int joint) const
    {
        std::vector<ChainPoint> out;
        for (int j = joint; j >= 0; j = skeleton.joint(j).parent) {
            out.push_back({j, false});
            if (j == ancestor) {
                std::reverse(out.begin(), out.end());
                return out;
            }
        }
        return {};
    }

    // An End Site long enough to end a segment: a hundredth of the skeleton's size, not the
    // stubs some exporters write (MASS's head has one 0.0015 long).
    bool hasEndSite(int joint) const
    {
        const auto& e = skeleton.joint(joint).endSite;
        return e && e->norm() > 1e4 * eps;
    }

    double chainLength(const std::vector<ChainPoint>& chain) const
    {
        double length = 0.0;
        for (size_t k = 1; k < chain.size(); ++k)
            length += (pos(chain[k]) - pos(chain[k - 1])).norm();
        return length;
    }

    // A point mass at arc length `s` along the chain; past its end it continues along the last
    // bone that has a length. mass 0 when the chain has no length.
    Segment place(const std::vector<ChainPoint>& chain, double s, double mass, BodyPart part, Side side) const
    {
        Segment seg;
        seg.part = part;
        seg.side = side;
        double start = 0.0;
        for (size_t k = 1; k < chain.size(); ++k) {
            const double length = (pos(chain[k]) - pos(chain[k - 1])).norm();
            if (length <= eps)
                continue;
            seg.joint = chain[k - 1].joint;
            seg.child = chain[k].endSite ? -1 : chain[k].joint;
            seg.comFraction = (s - start) / length;
            seg.mass = mass;
            if (s <= start + length)
                break;
            start += length;
        }
        return seg;
    }
};

Eigen::Vector3d endOf(const Segment& s, const Poses& poses, int frame)
{
    if (s.child >= 0)
        return poses.position(frame, s.child);
    if (poses.endSites.empty())
        return poses.position(frame, s.joint);
    const Eigen::Vector3d& end = poses.endSites[size_t(frame) * size_t(poses.jointCount) + size_t(s.joint)];
    return end.allFinite() ? end : poses.position(frame, s.joint);
}

MassModel byBoneLength(const Skeleton& skeleton, const RestPose& rest, double eps)
{
    MassModel model;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        for (const int c : skeleton.children(j)) {
            const double length = (rest.joints[size_t(c)] - rest.joints[size_t(j)]).norm();
            if (length > eps)
                model.segments.push_back({j, c, length, 0.5, BodyPart::Other, Side::None});
        }
        const auto& e = skeleton.joint(j).endSite;
        if (e && e->norm() > eps)
            model.segments.push_back({j, -1, e->norm(), 0.5, BodyPart::Other, Side::None});
    }
    double total = 0.0;
    for (const Segment& s : model.segments)
        total += s.mass;
    for (Segment& s : model.segments)
        s.mass /= total;
    model.totalMass = model.segments.empty() ? 0.0 : 1.0;
    return model;
}

MassModel massModelOf(const Skeleton& skeleton, const std::vector<JointPart>& parts, const BodyLandmarks& m);

} // namespace

MassModel massModel(const Skeleton& skeleton)
{
    const std::vector<JointPart> parts = bodyParts(skeleton);
    return massModelOf(skeleton, parts, bodyLandmarks(skeleton, parts));
}

MassModel massModel(const Skeleton& skeleton, const BodyRoles& roles)
{
    return massModelOf(skeleton, bodyParts(skeleton, roles), bodyLandmarks(roles));
}

namespace {

MassModel massModelOf(const Skeleton& skeleton, const std::vector<JointPart>& parts, const BodyLandmarks& m)
{
    Builder b{skeleton, restPose(skeleton), 1e-6 * skeleton.restSize()};

    const int top = m.neckBase >= 0 ? m.neckBase : m.head;
    const bool humanoid = m.pelvis >= 0 && top >= 0 && m.legs[0].upper >= 0 && m.legs[1].upper >= 0
                          && m.legs[0].lower >= 0 && m.legs[1].lower >= 0;
    if (!humanoid)
        return byBoneLength(skeleton, b.rest, b.eps);

    std::vector<Segment> out;
    auto add = [&](const Segment& s) {
        if (s.mass > 0.0)
            out.push_back(s);
    };

    // Head and neck: neck base -> head joint -> top of the head.
    if (m.head >= 0) {
        std::vector<ChainPoint> chain = m.neckBase >= 0 ? b.path(m.neckBase, m.head)
                                                        : std::vector<ChainPoint>{{m.head, false}};
        double length = b.chainLength(chain);
        const Eigen::Vector3d neck = b.rest.joints[size_t(m.head)] - b.rest.joints[size_t(chain.front().joint)];
        if (b.hasEndSite(m.head) && skeleton.joint(m.head).endSite->dot(neck) >= 0.0) {
            chain.push_back({m.head, true});
            length = b.chainLength(chain);
        } else {
            length /= kHeadJointOfHeadNeck;
        }
        add(b.place(chain, deleva::headNeckCom * length, deleva::headNeckMass, BodyPart::Head, Side::None));
    }

    // Trunk: three masses up the spine, pelvis to neck base, at de Leva's centre heights.
    {
        const std::vector<ChainPoint> chain = b.path(m.pelvis, top);
        const double length = b.chainLength(chain);
        const double total = kUpperTrunkLength + kMiddleTrunkLength + kLowerTrunkLength;
        const double upper = (total - kUpperTrunkCom * kUpperTrunkLength) / total;
        const double middle = (kLowerTrunkLength + kMiddleTrunkLength * (1.0 - kMiddleTrunkCom)) / total;
        const double lower = kLowerTrunkLength * (1.0 - kLowerTrunkCom) / total;
        add(b.place(chain, upper * length, deleva::upperTrunkMass, BodyPart::UpperTrunk, Side::None));
        add(b.place(chain, middle * length, deleva::middleTrunkMass, BodyPart::MiddleTrunk, Side::None));
        add(b.place(chain, lower * length, deleva::lowerTrunkMass, BodyPart::LowerTrunk, Side::None));
    }

    const Side sides[2] = {Side::Left, Side::Right};
    auto limbSegment = [&](int from, int to, double com, double mass, BodyPart part, Side side) {
        if (from < 0 || to < 0)
            return;
        const std::vector<ChainPoint> chain = b.path(from, to);
        add(b.place(chain, com * b.chainLength(chain), mass, part, side));
    };
    for (int k = 0; k < 2; ++k) {
        const BodyLandmarks::Limb& arm = m.arms[k];
        limbSegment(arm.upper, arm.lower, deleva::upperArmCom, deleva::upperArmMass, BodyPart::UpperArm, sides[k]);
        limbSegment(arm.lower, arm.end, deleva::foreArmCom, deleva::foreArmMass, BodyPart::ForeArm, sides[k]);
        if (arm.end >= 0) {
            // The hand ends at the knuckles: the nearest joint below the wrist that lies ahead
            // of it (within 60 degrees of the forearm); else at finger tips given by an End
            // Site; else it is extrapolated along the forearm.
            const Eigen::Vector3d wrist = b.rest.joints[size_t(arm.end)];
            const Eigen::Vector3d forward = arm.lower >= 0 ? Eigen::Vector3d(wrist - b.rest.joints[size_t(arm.lower)])
                                                           : Eigen::Vector3d::Zero();
            const double foreArm = forward.norm();
            auto ahead = [&](const Eigen::Vector3d& p) {
                const Eigen::Vector3d d = p - wrist;
                return d.norm() > b.eps && (foreArm <= b.eps || d.dot(forward) > 0.5 * d.norm() * foreArm)
                       && (foreArm <= b.eps || d.norm() < 1.5 * foreArm);
            };
            // The shallowest such joint; among equally deep ones (the finger bases) the one
            // most in line with the forearm (the middle finger).
            int knuckle = -1;
            size_t bestDepth = SIZE_MAX;
            double bestCos = -2.0;
            for (int j = arm.end + 1; j < skeleton.jointCount() && !b.path(arm.end, j).empty(); ++j) {
                const Eigen::Vector3d p = b.rest.joints[size_t(j)];
                if (!ahead(p))
                    continue;
                const size_t depth = b.path(arm.end, j).size();
                const double cos = foreArm > b.eps ? (p - wrist).normalized().dot(forward / foreArm) : 0.0;
                if (depth < bestDepth || (depth == bestDepth && cos > bestCos)) {
                    knuckle = j;
                    bestDepth = depth;
                    bestCos = cos;
                }
            }
            if (knuckle >= 0) {
                const std::vector<ChainPoint> chain = b.path(arm.end, knuckle);
                add(b.place(chain, deleva::handCom * b.chainLength(chain), deleva::handMass, BodyPart::Hand, sides[k]));
            } else if (b.hasEndSite(arm.end) && ahead(b.rest.endSites[size_t(arm.end)])) {
                const std::vector<ChainPoint> chain{{arm.end, false}, {arm.end, true}};
                add(b.place(chain, deleva::handCom * kMet3OfHandLength * b.chainLength(chain),
                            deleva::handMass, BodyPart::Hand, sides[k]));
            } else if (arm.lower >= 0) {
                const std::vector<ChainPoint> chain = b.path(arm.lower, arm.end);
                add(b.place(chain, (1.0 + deleva::handCom * kHandOverForeArm) * b.chainLength(chain),
                            deleva::handMass, BodyPart::Hand, sides[k]));
            }
        }

        const BodyLandmarks::Limb& leg = m.legs[k];
        limbSegment(leg.upper, leg.lower, deleva::thighCom, deleva::thighMass, BodyPart::Thigh, sides[k]);
        if (leg.end >= 0) {
            limbSegment(leg.lower, leg.end, deleva::shankCom, deleva::shankMass, BodyPart::Shank, sides[k]);
            // The foot: ankle to the tip of the toes (the last Toe joint, then its End Site).
            std::vector<ChainPoint> chain{{leg.end, false}};
            int last = leg.end;
            if (leg.tip >= 0) {
                chain = b.path(leg.end, leg.tip);
                last = leg.tip;
                for (bool more = true; more;) {
                    more = false;
                    for (const int c : skeleton.children(last)) {
                        if (parts[size_t(c)].part == BodyPart::Toe) {
                            chain.push_back({c, false});
                            last = c;
                            more = true;
                            break;
                        }
                    }
                }
            }
            if (b.hasEndSite(last))
                chain.push_back({last, true});
            if (b.chainLength(chain) > b.eps)
                add(b.place(chain, deleva::footCom * b.chainLength(chain), deleva::footMass, BodyPart::Foot, sides[k]));
            else // nothing past the ankle: the foot's mass sits at the ankle
                limbSegment(leg.lower, leg.end, 1.0, deleva::footMass, BodyPart::Foot, sides[k]);
        } else if (b.hasEndSite(leg.lower)) { // a shank ending in an End Site: no foot
            const std::vector<ChainPoint> chain{{leg.lower, false}, {leg.lower, true}};
            add(b.place(chain, deleva::shankCom * b.chainLength(chain), deleva::shankMass, BodyPart::Shank, sides[k]));
        }
    }

    MassModel model;
    model.anthropometric = true;
    double total = 0.0;
    for (const Segment& s : out)
        total += s.mass;
    for (Segment& s : out)
        s.mass /= total;
    model.segments = std::move(out);
    model.totalMass = 1.0;
    return model;
}

} // namespace

Eigen::Vector3d segmentCentre(const Segment& s, const Poses& poses, int frame)
{
    const Eigen::Vector3d& a = poses.position(frame, s.joint);
    return a + s.comFraction * (endOf(s, poses, frame) - a);
}

void segmentCentres(const MassModel& model, const Poses& poses, int frame, std::span<Eigen::Vector3d> out)
{
    for (size_t i = 0; i < model.segments.size(); ++i)
        out[i] = segmentCentre(model.segments[i], poses, frame);
}

std::vector<Eigen::Vector3d> segmentCentres(const MassModel& model, const Poses& poses, int frame)
{
    std::vector<Eigen::Vector3d> out(model.segments.size());
    segmentCentres(model, poses, frame, out);
    return out;
}

Eigen::Vector3d centreOfMass(const MassModel& model, const Poses& poses, int frame)
{
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double mass = 0.0;
    for (const Segment& s : model.segments) {
        sum += s.mass * segmentCentre(s, poses, frame);
        mass += s.mass;
    }
    return mass > 0.0 ? Eigen::Vector3d(sum / mass) : Eigen::Vector3d::Zero();
}

} // namespace evo
