// Collada export through Assimp's exporter: we build the aiScene, Assimp writes the XML.
//
// Why through Assimp here (FBX and glTF have writers of our own): Collada is a large XML schema
// whose readers each accept a different subset; Assimp's exporter writes the subset Assimp's own
// importer reads, and Blender 3.4's importer (OpenCOLLADA) reads it too, as the interop test
// proves. What we own is the scene: nodes, rest pose, skin and keys.
//
// Assimp 5.2.5's exporter, as it behaves (tests/io/test_colladawriter.cpp checks the result):
// - a node is written type="JOINT" only when some mesh has a bone of its name, and a mesh is
//   written (with its skin controller) only when it has faces: hence the one-triangle anchor;
// - an animation channel is written only when it has as many position, rotation and scaling
//   keys; it becomes one <matrix> sampler whose input is the keys' mTime, unscaled (seconds in
//   Collada), targeting "<id>/matrix" with the id derived from the node's name, while node ids
//   are derived from names and then made unique: two names with the same derived id would make
//   one joint's animation drive another node. writeCollada() checks the written file for that;
// - it derives ids by indexing a table with each byte of the name modulo its size, which reads
//   outside the table for bytes above 127: names must be ASCII;
// - a skinned mesh needs a material (the instance refers to one by index).

#include "libevo/io/colladawriter.h"

#include "libevo/io/floatrange.h"

#include "libevo/motion/forwardkinematics.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <QIODevice>
#include <QSet>
#include <QXmlStreamReader>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <vector>

namespace evo {

namespace {

// Rest offsets shorter than this fraction of the skeleton's size are written as zero, and the
// root rests at the origin. Blender's Collada importer gives every bone the length of the
// shortest parent-to-child distance in the rest pose (over 1e-6 units); a bone shorter than
// float precision at its position collapses and is dropped with everything below it (Blender's
// own CMU FBX has a hip joint 7e-5 units from the hips, in a skeleton 2,000 units tall and
// 3,600 from the origin: Blender kept 7 of 38 bones). Joints are keyed with their exact
// translation every frame, so this moves only End Sites, by less than this fraction.
constexpr double kShortestRestOffset = 1e-4;

aiString toAiString(const QString& s)
{
    return aiString(s.toStdString());
}

aiMatrix4x4 translation(const Eigen::Vector3d& t)
{
    aiMatrix4x4 m; // identity
    m.a4 = ai_real(t.x());
    m.b4 = ai_real(t.y());
    m.c4 = ai_real(t.z());
    return m;
}

// Printable ASCII only (see the file comment).
bool isPlainAscii(const QString& name)
{
    return std::all_of(name.begin(), name.end(), [](QChar c) { return c.unicode() >= 0x20 && c.unicode() <= 0x7e; });
}

// The clip's name with every character outside printable ASCII replaced by '_'.
QString asciiName(const QString& name)
{
    QString out = name;
    for (QChar& c : out)
        if (!isPlainAscii(QString(c)))
            c = QLatin1Char('_');
    return out;
}

// The joint (and frame, or -1 for its offsets) whose offset, End Site or position value does not
// fit Assimp's 32-bit floats (it would be written as "inf"); empty when all fit.
QString tooLargeForFloat(const Clip& clip)
{
    const Skeleton& skeleton = clip.skeleton;
    for (const Joint& joint : skeleton.joints()) {
        if (!fitsFloat(joint.offset) || (joint.endSite && !fitsFloat(*joint.endSite)))
            return QStringLiteral("joint \"%1\": its offset").arg(joint.name);
    }
    for (int f = 0; f < clip.motion.frameCount(); ++f) {
        const auto frame = clip.motion.frame(f);
        for (int j = 0; j < skeleton.jointCount(); ++j) {
            const Joint& joint = skeleton.joint(j);
            for (size_t c = 0; c < joint.channels.size(); ++c)
                if (isPosition(joint.channels[c]) && !fitsFloat(frame[size_t(skeleton.firstChannel(j)) + c]))
                    return QStringLiteral("joint \"%1\", frame %2: its position").arg(joint.name).arg(f);
        }
    }
    return {};
}

void setChildren(aiNode* node, std::vector<aiNode*> children)
{
    if (children.empty())
        return;
    node->mNumChildren = unsigned(children.size());
    node->mChildren = new aiNode*[children.size()];
    for (size_t i = 0; i < children.size(); ++i) {
        node->mChildren[i] = children[i];
        children[i]->mParent = node;
    }
}

// The scene for a valid clip, and the names of its nodes in the order the exporter writes them
// (depth first), with which of them are the animated joints.
struct SceneParts {
    std::unique_ptr<aiScene> scene;
    std::vector<QString> nodeOrder;
    std::vector<bool> isJoint;
};

SceneParts buildScene(const Clip& clip)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int jointCount = skeleton.jointCount();
    const int frames = motion.frameCount();
    const QString name = clip.name.isEmpty() ? QStringLiteral("Take 001") : asciiName(clip.name);

    SceneParts parts;
    parts.scene = std::make_unique<aiScene>();
    aiScene& scene = *parts.scene;
    scene.mRootNode = new aiNode("MotionEvo_scene"); // the visual scene's id: unlikely as a joint name

    // Joints and End Sites, rest pose = offsets (the root at the origin, short ones zero: see
    // kShortestRestOffset); world rest positions for the bind matrices.
    const double shortest = kShortestRestOffset * skeleton.restSize();
    auto restOffset = [&](const Eigen::Vector3d& offset) {
        return offset.norm() < shortest ? Eigen::Vector3d::Zero() : offset;
    };
    std::vector<aiNode*> joints(static_cast<size_t>(jointCount));
    std::vector<std::vector<aiNode*>> children(static_cast<size_t>(jointCount));
    std::vector<Eigen::Vector3d> restWorld(static_cast<size_t>(jointCount));
    std::vector<std::pair<aiNode*, Eigen::Vector3d>> bones; // node, rest world position
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        aiNode* node = new aiNode(joint.name.toStdString());
        const Eigen::Vector3d rest = joint.parent < 0 ? Eigen::Vector3d::Zero() : restOffset(joint.offset);
        node->mTransformation = translation(rest);
        joints[size_t(j)] = node;
        restWorld[size_t(j)] = (joint.parent < 0 ? Eigen::Vector3d::Zero() : restWorld[size_t(joint.parent)]) + rest;
        bones.emplace_back(node, restWorld[size_t(j)]);
        if (joint.parent >= 0)
            children[size_t(joint.parent)].push_back(node);
    }
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        if (!joint.endSite)
            continue;
        aiNode* end = new aiNode((joint.name + QStringLiteral("_end")).toStdString());
        const Eigen::Vector3d rest = restOffset(*joint.endSite);
        end->mTransformation = translation(rest);
        children[size_t(j)].push_back(end); // after the joint's child joints, as in the glTF writer
        bones.emplace_back(end, restWorld[size_t(j)] + rest);
    }
    for (int j = 0; j < jointCount; ++j)
        setChildren(joints[size_t(j)], children[size_t(j)]);

    // The anchor: a triangle at the root, 1/100 of the skeleton's size, weighted to the root.
    aiNode* anchorNode = new aiNode((name + QStringLiteral("_anchor")).toStdString());
    anchorNode->mNumMeshes = 1;
    anchorNode->mMeshes = new unsigned[1]{0};
    setChildren(scene.mRootNode, {joints.front(), anchorNode});

    auto* mesh = new aiMesh;
    mesh->mName = toAiString(name + QStringLiteral("_anchor"));
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    const Eigen::Vector3d& root = restWorld.front();
    const double size = 0.01 * skeleton.restSize();
    const Eigen::Vector3d corners[3] = {root, root + Eigen::Vector3d(size, 0, 0), root + Eigen::Vector3d(0, 0, size)};
    mesh->mNumVertices = 3;
    mesh->mVertices = new aiVector3D[3];
    for (int v = 0; v < 3; ++v)
        mesh->mVertices[v] = aiVector3D(ai_real(corners[v].x()), ai_real(corners[v].y()), ai_real(corners[v].z()));
    mesh->mNumFaces = 1;
    mesh->mFaces = new aiFace[1];
    mesh->mFaces[0].mNumIndices = 3;
    mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
    mesh->mNumBones = unsigned(bones.size());
    mesh->mBones = new aiBone*[bones.size()];
    for (size_t b = 0; b < bones.size(); ++b) {
        auto* bone = new aiBone;
        bone->mName = bones[b].first->mName;
        bone->mOffsetMatrix = translation(-bones[b].second); // inverse of the rest world transform
        if (b == 0) {
            bone->mNumWeights = 3;
            bone->mWeights = new aiVertexWeight[3]{{0, 1.0f}, {1, 1.0f}, {2, 1.0f}};
        }
        mesh->mBones[b] = bone;
    }
    scene.mNumMeshes = 1;
    scene.mMeshes = new aiMesh*[1]{mesh};
    scene.mNumMaterials = 1;
    scene.mMaterials = new aiMaterial*[1]{new aiMaterial};
    const aiString materialName("MotionEvo_default");
    scene.mMaterials[0]->AddProperty(&materialName, AI_MATKEY_NAME);

    // The animation: every frame a key of the joint's local transform, at k × frameTime seconds.
    auto* animation = new aiAnimation;
    animation->mName = toAiString(name);
    animation->mTicksPerSecond = 1.0; // key times are seconds (the exporter ignores this field)
    animation->mDuration = motion.duration();
    animation->mNumChannels = unsigned(jointCount);
    animation->mChannels = new aiNodeAnim*[size_t(jointCount)];
    for (int j = 0; j < jointCount; ++j) {
        const Joint& joint = skeleton.joint(j);
        auto* channel = new aiNodeAnim;
        channel->mNodeName = joints[size_t(j)]->mName;
        channel->mNumPositionKeys = channel->mNumRotationKeys = channel->mNumScalingKeys = unsigned(frames);
        channel->mPositionKeys = new aiVectorKey[size_t(frames)];
        channel->mRotationKeys = new aiQuatKey[size_t(frames)];
        channel->mScalingKeys = new aiVectorKey[size_t(frames)];
        for (int k = 0; k < frames; ++k) {
            Eigen::Matrix3d rotation;
            Eigen::Vector3d offset;
            localTransform(joint, motion.frame(k).subspan(size_t(skeleton.firstChannel(j)), joint.channels.size()),
                           rotation, offset);
            const Eigen::Quaterniond q(rotation);
            const double time = k * motion.frameTime();
            channel->mPositionKeys[k] = aiVectorKey(time, aiVector3D(ai_real(offset.x()), ai_real(offset.y()), ai_real(offset.z())));
            channel->mRotationKeys[k] = aiQuatKey(time, aiQuaternion(ai_real(q.w()), ai_real(q.x()), ai_real(q.y()), ai_real(q.z())));
            channel->mScalingKeys[k] = aiVectorKey(time, aiVector3D(1, 1, 1));
        }
        animation->mChannels[j] = channel;
    }
    scene.mNumAnimations = 1;
    scene.mAnimations = new aiAnimation*[1]{animation};

    // The order the exporter writes nodes in.
    std::vector<const aiNode*> stack{anchorNode, joints.front()};
    while (!stack.empty()) {
        const aiNode* node = stack.back();
        stack.pop_back();
        parts.nodeOrder.push_back(QString::fromUtf8(node->mName.C_Str()));
        parts.isJoint.push_back(std::find(joints.begin(), joints.end(), node) != joints.end());
        for (unsigned c = node->mNumChildren; c-- > 0;)
            stack.push_back(node->mChildren[c]);
    }
    return parts;
}

// Every joint's node is the target of exactly one animation channel (see the file comment):
// the written nodes, in document order, are `parts.nodeOrder`, the ids of the joints among
// them are exactly the channel targets, and no id is used twice. Returns the name of a node
// (or the id) that fails, or empty.
QString misdirectedJoint(const QByteArray& xml, const SceneParts& parts)
{
    QXmlStreamReader reader(xml);
    std::vector<std::pair<QString, QString>> nodes; // id, name
    QStringList targets;
    QSet<QString> ids;
    while (!reader.atEnd()) {
        if (reader.readNext() != QXmlStreamReader::StartElement)
            continue;
        const auto attributes = reader.attributes();
        if (const QString id = attributes.value(QLatin1String("id")).toString(); !id.isEmpty()) {
            if (ids.contains(id)) // e.g. a joint named like another's "<name>_matrix-input" source
                return id;
            ids.insert(id);
        }
        if (reader.name() == QLatin1String("node"))
            nodes.emplace_back(attributes.value(QLatin1String("id")).toString(), attributes.value(QLatin1String("name")).toString());
        else if (reader.name() == QLatin1String("channel"))
            targets << attributes.value(QLatin1String("target")).toString();
    }
    if (reader.hasError() || nodes.size() != parts.nodeOrder.size())
        return parts.nodeOrder.front();
    QStringList jointTargets;
    for (size_t n = 0; n < nodes.size(); ++n) {
        if (nodes[n].second != parts.nodeOrder[n])
            return parts.nodeOrder[n];
        if (parts.isJoint[n]) {
            const QString target = nodes[n].first + QStringLiteral("/matrix");
            if (targets.count(target) != 1)
                return nodes[n].second;
            jointTargets << target;
        }
    }
    jointTargets.sort();
    targets.sort();
    return jointTargets == targets ? QString() : parts.nodeOrder.front();
}

} // namespace

Status writeCollada(QIODevice& device, const Clip& clip, const QString& fileName)
{
    if (Status s = clip.validate(); !s)
        return Error{fileName, 0, QStringLiteral("cannot write an invalid clip: %1").arg(s.error().message)};
    if (!device.isWritable())
        return Error{fileName, 0, QStringLiteral("cannot write: the device is not open for writing")};
    for (const Joint& joint : clip.skeleton.joints()) {
        if (!isPlainAscii(joint.name))
            return Error{fileName, 0, QStringLiteral("joint \"%1\": Collada export takes joint names of printable ASCII "
                                                     "characters only").arg(joint.name)};
    }

    if (const QString what = tooLargeForFloat(clip); !what.isEmpty())
        return Error{fileName, 0, QStringLiteral("%1 is too large for Collada's 32-bit floats").arg(what)};

    const SceneParts parts = buildScene(clip);
    QByteArray xml;
    try {
        Assimp::Exporter exporter;
        const aiExportDataBlob* blob = exporter.ExportToBlob(parts.scene.get(), "collada", 0);
        if (!blob)
            return Error{fileName, 0, QStringLiteral("Assimp could not export Collada: %1").arg(QString::fromUtf8(exporter.GetErrorString()))};
        xml = QByteArray(static_cast<const char*>(blob->data), qsizetype(blob->size));
    } catch (const std::exception& e) { // Assimp's internal checks throw (assimpformat.cpp)
        return Error{fileName, 0, QStringLiteral("Assimp could not export Collada: %1").arg(QString::fromUtf8(e.what()))};
    }
    if (const QString joint = misdirectedJoint(xml, parts); !joint.isEmpty())
        return Error{fileName, 0, QStringLiteral("\"%1\": its Collada id collides with another node's or element's, so "
                                                 "an animation would move the wrong node; rename the joint").arg(joint)};
    if (device.write(xml) != xml.size())
        return Error{fileName, 0, QStringLiteral("cannot write: %1").arg(device.errorString())};
    return Ok{};
}

} // namespace evo
