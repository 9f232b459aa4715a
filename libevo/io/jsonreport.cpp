#include "libevo/io/jsonreport.h"

#include "libevo/core/numbers.h"
#include "libevo/motion/forwardkinematics.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>


namespace evo {

namespace {

QJsonArray jointNames(const Skeleton& skeleton)
{
    QJsonArray names;
    for (const Joint& joint : skeleton.joints())
        names.append(joint.name);
    return names;
}


} // namespace

QByteArray clipInfoJson(const Clip& clip)
{
    QJsonObject o;
    o[QStringLiteral("joints")] = jointNames(clip.skeleton);
    o[QStringLiteral("joint_count")] = clip.skeleton.jointCount();
    o[QStringLiteral("frames")] = clip.motion.frameCount();
    o[QStringLiteral("frame_time")] = clip.motion.frameTime();
    o[QStringLiteral("channels")] = clip.skeleton.channelCount();
    o[QStringLiteral("end_sites")] = clip.skeleton.endSiteCount();
    return QJsonDocument(o).toJson(QJsonDocument::Compact);
}

QByteArray positionsJson(const Clip& clip)
{
    // Written by hand: a QJsonArray of 2,752 × 31 × 3 values is slow and large in memory.
    const Poses poses = computePoses(clip);
    QByteArray out = R"({"joints":)" + QJsonDocument(jointNames(clip.skeleton)).toJson(QJsonDocument::Compact);
    out.reserve(out.size() + qsizetype(poses.positions.size()) * 3 * 12);
    out += R"(,"positions":[)";
    for (int f = 0; f < poses.frameCount; ++f) {
        out += f ? ",[" : "[";
        for (int j = 0; j < poses.jointCount; ++j) {
            const Eigen::Vector3d& p = poses.position(f, j);
            out += j ? ",[" : "[";
            appendShortest(out, p.x());
            out += ',';
            appendShortest(out, p.y());
            out += ',';
            appendShortest(out, p.z());
            out += ']';
        }
        out += ']';
    }
    out += "]}";
    return out;
}

QByteArray genesJson(const SearchSpace& space)
{
    QJsonArray genes;
    for (const Gene& g : space.genes) {
        QJsonObject o;
        o[QStringLiteral("name")] = g.name;
        o[QStringLiteral("min")] = g.minimum;
        o[QStringLiteral("max")] = g.maximum;
        o[QStringLiteral("default")] = g.defaultValue;
        o[QStringLiteral("unit")] = g.unit;
        o[QStringLiteral("target")] = deformerName(space.deformers[size_t(g.deformer)]) + QLatin1Char('.') + g.attribute;
        if (!g.links.empty()) {
            QJsonArray also;
            for (const GeneLink& l : g.links)
                also.append(deformerName(space.deformers[size_t(l.deformer)]) + QLatin1Char('.') + l.attribute);
            o[QStringLiteral("also")] = also;
        }
        genes.append(o);
    }
    return QJsonDocument(genes).toJson(QJsonDocument::Compact);
}

} // namespace evo
