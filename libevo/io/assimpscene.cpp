#include "libevo/io/assimpscene.h"

#include "libevo/motion/rotation.h"

#include <assimp/scene.h>

#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace evo {

namespace {

constexpr RotationOrder kOrder{2, 0, 1}; // Zrotation Xrotation Yrotation
const std::vector<Channel> kRotationChannels{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};

QString nodeName(const aiNode* node)
{
    return QString::fromUtf8(node->mName.C_Str());
}

bool isPivotHelper(const aiNode* node)
{
    return std::strstr(node->mName.C_Str(), "_$AssimpFbx$_") != nullptr;
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m)
{
    Eigen::Matrix4d r;
    r << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return r;
}

// A local transform split into translation, rotation and (per-axis) scale.
struct Trs {
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d s = Eigen::Vector3d::Ones();
};

Trs decompose(const Eigen::Matrix4d& m)
{
    Trs out;
    out.t = m.block<3, 1>(0, 3);
    Eigen::Matrix3d a = m.block<3, 3>(0, 0);
    for (int i = 0; i < 3; ++i) {
        out.s[i] = a.col(i).norm();
        if (out.s[i] > 1e-12)
            a.col(i) /= out.s[i];
    }
    if (a.determinant() < 0) { // a mirror: keep the rotation proper, put the sign in the scale
        a.col(0) = -a.col(0);
        out.s[0] = -out.s[0];
    }
    // Re-orthonormalise against rounding in the file.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    out.r = svd.matrixU() * svd.matrixV().transpose();
    return out;
}

template <typename Key>
std::pair<size_t, double> bracket(const Key* keys, unsigned count, double tick)
{
    // Index i and weight w such that the value is keys[i] + w (keys[i+1] - keys[i]).
    if (count <= 1 || tick <= keys[0].mTime)
        return {0, 0.0};
    if (tick >= keys[count - 1].mTime)
        return {count - 1, 0.0};
    const Key* hit = std::upper_bound(keys, keys + count, tick,
                                      [](double t, const Key& k) { return t < k.mTime; });
    const size_t i = std::min(size_t(hit - keys), size_t(count) - 1) - 1; // stays a segment even for odd key times
    const double span = keys[i + 1].mTime - keys[i].mTime;
    return {i, span > 0 ? (tick - keys[i].mTime) / span : 0.0};
}

Eigen::Vector3d sampleVector(const aiVectorKey* keys, unsigned count, double tick, const Eigen::Vector3d& fallback)
{
    if (count == 0)
        return fallback;
    const auto [i, w] = bracket(keys, count, tick);
    const aiVector3D& a = keys[i].mValue;
    if (w == 0.0)
        return {a.x, a.y, a.z};
    const aiVector3D& b = keys[i + 1].mValue;
    return Eigen::Vector3d(a.x, a.y, a.z) * (1 - w) + Eigen::Vector3d(b.x, b.y, b.z) * w;
}

Eigen::Matrix3d sampleRotation(const aiQuatKey* keys, unsigned count, double tick, const Eigen::Matrix3d& fallback)
{
    if (count == 0)
        return fallback;
    const auto [i, w] = bracket(keys, count, tick);
    const aiQuaternion& a = keys[i].mValue;
    Eigen::Quaterniond qa(a.w, a.x, a.y, a.z);
    if (w != 0.0) {
        const aiQuaternion& b = keys[i + 1].mValue;
        qa = qa.slerp(w, Eigen::Quaterniond(b.w, b.x, b.y, b.z));
    }
    return qa.normalized().toRotationMatrix();
}

// Everything about the scene's node tree the conversion needs, indexed by node.
class SceneTree {
public:
    SceneTree(const aiScene& scene, const aiAnimation* animation)
    {
        collect(scene.mRootNode, nullptr);
        if (animation) {
            for (unsigned c = 0; c < animation->mNumChannels; ++c) {
                const aiNodeAnim* channel = animation->mChannels[c];
                if (const aiNode* node = find(QString::fromUtf8(channel->mNodeName.C_Str())))
                    mChannels.insert(node, channel);
            }
        }
        for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
            const aiMesh* mesh = scene.mMeshes[m];
            for (unsigned b = 0; b < mesh->mNumBones; ++b) {
                if (const aiNode* node = find(QString::fromUtf8(mesh->mBones[b]->mName.C_Str())))
                    mBones.insert(node);
            }
        }
    }

    const aiNode* find(const QString& name) const { return mByName.value(name, nullptr); }
    const aiNode* parent(const aiNode* node) const { return mParent.value(node, nullptr); }
    const aiNodeAnim* channel(const aiNode* node) const { return mChannels.value(node, nullptr); }
    bool isBone(const aiNode* node) const { return mBones.contains(node); }
    const QHash<const aiNode*, const aiNodeAnim*>& channels() const { return mChannels; }
    const QSet<const aiNode*>& bones() const { return mBones; }

    // The node's local transform at `tick` of the animation (its own matrix when not animated).
    Trs local(const aiNode* node, double tick) const
    {
        Trs rest = mRest.value(node);
        const aiNodeAnim* c = channel(node);
        if (!c)
            return rest;
        rest.t = sampleVector(c->mPositionKeys, c->mNumPositionKeys, tick, rest.t);
        rest.r = sampleRotation(c->mRotationKeys, c->mNumRotationKeys, tick, rest.r);
        rest.s = sampleVector(c->mScalingKeys, c->mNumScalingKeys, tick, rest.s);
        return rest;
    }

    static Eigen::Matrix4d matrix(const Trs& x)
    {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        m.block<3, 3>(0, 0) = x.r * x.s.asDiagonal();
        m.block<3, 1>(0, 3) = x.t;
        return m;
    }

    // Product of the local transforms of the nodes from below `above` (exclusive; nullptr
    // for the scene root's parent) down to `node` (inclusive).
    Eigen::Matrix4d pathTransform(const aiNode* above, const aiNode* node, double tick) const
    {
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        for (const aiNode* n = node; n && n != above; n = parent(n))
            m = matrix(local(n, tick)) * m;
        return m;
    }

    // True when the node's local transform is the same at every key of its channel.
    bool isConstant(const aiNode* node) const
    {
        const aiNodeAnim* c = channel(node);
        if (!c)
            return true;
        auto same = [](const aiVector3D& a, const aiVector3D& b) {
            return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z) < 1e-6f;
        };
        for (unsigned k = 1; k < c->mNumPositionKeys; ++k)
            if (!same(c->mPositionKeys[k].mValue, c->mPositionKeys[0].mValue)) return false;
        for (unsigned k = 1; k < c->mNumScalingKeys; ++k)
            if (!same(c->mScalingKeys[k].mValue, c->mScalingKeys[0].mValue)) return false;
        for (unsigned k = 1; k < c->mNumRotationKeys; ++k) {
            const aiQuaternion& a = c->mRotationKeys[k].mValue;
            const aiQuaternion& b = c->mRotationKeys[0].mValue;
            if (std::abs(std::abs(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) - 1.0f) > 1e-6f) return false;
        }
        return true;
    }

private:
    void collect(const aiNode* node, const aiNode* parent)
    {
        mParent.insert(node, parent);
        // Decomposed once here, not at every frame a joint is sampled at.
        mRest.insert(node, decompose(toEigen(node->mTransformation)));
        const QString name = nodeName(node);
        if (!mByName.contains(name))
            mByName.insert(name, node);
        for (unsigned i = 0; i < node->mNumChildren; ++i)
            collect(node->mChildren[i], node);
    }

    QHash<QString, const aiNode*> mByName;
    QHash<const aiNode*, const aiNode*> mParent;
    QHash<const aiNode*, Trs> mRest; // each node's own transform, decomposed
    QHash<const aiNode*, const aiNodeAnim*> mChannels;
    QSet<const aiNode*> mBones;
};

// An animation's name as the file gives it. Assimp 5.2.5's Collada importer prefixes the name
// of a top-level <animation name="X"> that holds channels with X again ("X_X"); that is undone.
QString animationName(const aiAnimation& animation, const QString& fileName)
{
    const QString name = QString::fromUtf8(animation.mName.C_Str());
    if (!fileName.endsWith(QLatin1String(".dae"), Qt::CaseInsensitive) || name.size() < 3 || name.size() % 2 == 0)
        return name;
    const qsizetype half = name.size() / 2;
    if (name.at(half) == QLatin1Char('_') && QStringView(name).left(half) == QStringView(name).mid(half + 1))
        return name.left(half);
    return name;
}

Result<const aiAnimation*> pickAnimation(const aiScene& scene, const ReadOptions& options, QStringList& takes)
{
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
        const QString name = animationName(*scene.mAnimations[a], options.fileName);
        takes << (name.isEmpty() ? QStringLiteral("take %1").arg(a) : name);
    }
    if (scene.mNumAnimations == 0)
        return static_cast<const aiAnimation*>(nullptr);
    if (options.take.isEmpty())
        return static_cast<const aiAnimation*>(scene.mAnimations[0]);
    const int byName = int(takes.indexOf(options.take));
    if (byName >= 0)
        return static_cast<const aiAnimation*>(scene.mAnimations[byName]);
    bool isIndex = false;
    const int index = options.take.toInt(&isIndex);
    if (isIndex && index >= 0 && index < int(scene.mNumAnimations))
        return static_cast<const aiAnimation*>(scene.mAnimations[index]);
    return Error{options.fileName, 0, QStringLiteral("no animation \"%1\"; the file has: %2 (by name or index 0–%3)")
                                          .arg(options.take, takes.join(QStringLiteral(", "))).arg(takes.size() - 1)};
}

// Frame rate and tick range of the animation.
struct Timing {
    double fps = 30.0;
    double firstTick = 0.0;
    double ticksPerSecond = 1.0;
    double frames = 1; // may be absurd for a broken file: checked before use
};

double snapFrameRate(double fps)
{
    static constexpr std::array<double, 15> standard{12, 15, 23.976, 24, 25, 29.97, 30, 48, 50, 59.94, 60, 90, 100, 120, 240};
    const double* nearest = std::min_element(standard.begin(), standard.end(), [fps](double a, double b) {
        return std::abs(fps - a) / a < std::abs(fps - b) / b;
    });
    if (std::abs(fps - *nearest) <= 0.005 * *nearest)
        return *nearest;
    return std::clamp(std::round(fps), 1.0, 1000.0);
}

Timing timing(const aiAnimation& animation)
{
    Timing out;
    // Assimp gives FBX in frames (ticks per second = the file's frame rate) and glTF in
    // milliseconds (1000); anything outside a frame-rate range is inferred from key spacing.
    out.ticksPerSecond = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
    std::vector<double> ticks;
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
        const aiNodeAnim* ch = animation.mChannels[c];
        for (unsigned k = 0; k < ch->mNumPositionKeys; ++k) ticks.push_back(ch->mPositionKeys[k].mTime);
        for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) ticks.push_back(ch->mRotationKeys[k].mTime);
        for (unsigned k = 0; k < ch->mNumScalingKeys; ++k) ticks.push_back(ch->mScalingKeys[k].mTime);
    }
    ticks.erase(std::remove_if(ticks.begin(), ticks.end(), [](double t) { return !std::isfinite(t); }), ticks.end());
    std::sort(ticks.begin(), ticks.end());
    if (ticks.empty())
        return out;
    const double ticksPerSecond = out.ticksPerSecond;
    double smallest = INFINITY;
    for (size_t i = 1; i < ticks.size(); ++i) {
        const double gap = (ticks[i] - ticks[i - 1]) / ticksPerSecond;
        if (gap > 1e-5)
            smallest = std::min(smallest, gap);
    }
    if (ticksPerSecond >= 10 && ticksPerSecond <= 240)
        out.fps = ticksPerSecond;
    else if (std::isfinite(smallest))
        out.fps = snapFrameRate(1.0 / smallest);
    out.firstTick = ticks.front();
    const double seconds = (ticks.back() - ticks.front()) / ticksPerSecond;
    out.frames = std::min(1e12, std::round(seconds * out.fps)) + 1;
    return out;
}

// The most frames and channel values an imported clip may have (160 MB of doubles).
constexpr long long kMaxFrames = 1'000'000;
constexpr long long kMaxValues = 20'000'000;

// Every key time and value finite: NaN times would break the interpolation's bracketing.
Status checkKeys(const aiAnimation& animation)
{
    const QString take = QString::fromUtf8(animation.mName.C_Str());
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
        const aiNodeAnim* ch = animation.mChannels[c];
        bool finite = true;
        auto vectors = [&](const aiVectorKey* keys, unsigned n) {
            for (unsigned k = 0; k < n; ++k)
                finite = finite && std::isfinite(keys[k].mTime) && std::isfinite(keys[k].mValue.x)
                         && std::isfinite(keys[k].mValue.y) && std::isfinite(keys[k].mValue.z);
        };
        vectors(ch->mPositionKeys, ch->mNumPositionKeys);
        vectors(ch->mScalingKeys, ch->mNumScalingKeys);
        for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
            const aiQuatKey& key = ch->mRotationKeys[k];
            finite = finite && std::isfinite(key.mTime) && std::isfinite(key.mValue.w) && std::isfinite(key.mValue.x)
                     && std::isfinite(key.mValue.y) && std::isfinite(key.mValue.z);
        }
        if (!finite) {
            return Error{QString(), 0, QStringLiteral("animation \"%1\": a key of node \"%2\" holds a time or value that is "
                                                      "not a finite number").arg(take, QString::fromUtf8(ch->mNodeName.C_Str()))};
        }
    }
    return Ok{};
}

// The node's name as a BVH-writable joint name: one line, no braces, trimmed; "joint<N>"
// when nothing is left.
QString jointName(const aiNode* node, int index)
{
    QString name = nodeName(node);
    for (QChar& c : name) {
        if (c == QLatin1Char('\n') || c == QLatin1Char('\r') || c == QLatin1Char('\t') || c == QLatin1Char('{')
            || c == QLatin1Char('}'))
            c = QLatin1Char('_');
    }
    name = name.trimmed();
    return name.isEmpty() ? QStringLiteral("joint%1").arg(index) : name;
}

} // namespace

namespace {

// What the file says one of its units is: glTF is metres by its specification; FBX says its
// centimetres per unit (GlobalSettings UnitScaleFactor, which Assimp keeps as metadata without
// applying it); 0 for anything else.
double fileMetresPerUnit(const aiScene& scene, const QString& file)
{
    const QString suffix = QFileInfo(file).suffix().toLower();
    if (suffix == QLatin1String("glb") || suffix == QLatin1String("gltf"))
        return 1.0;
    if (suffix != QLatin1String("fbx") || !scene.mMetaData)
        return 0.0;
    double centimetres = 0.0;
    float single = 0.0f;
    if (!scene.mMetaData->Get("UnitScaleFactor", centimetres) && scene.mMetaData->Get("UnitScaleFactor", single))
        centimetres = single;
    return std::isfinite(centimetres) && centimetres > 0.0 ? centimetres / 100.0 : 0.0;
}

} // namespace

Result<LoadedClip> clipFromScene(const aiScene& scene, const ReadOptions& options)
{
    const QString& file = options.fileName;
    LoadedClip result;
    auto picked = pickAnimation(scene, options, result.takes);
    if (!picked)
        return picked.error();
    const aiAnimation* animation = picked.value();
    if (animation) {
        if (Status s = checkKeys(*animation); !s)
            return Error{file, 0, s.error().message};
    }
    SceneTree tree(scene, animation);

    // 1. Which nodes are joints: animated or skinned nodes and everything above them.
    QSet<const aiNode*> joints;
    auto addWithAncestors = [&](const aiNode* node) {
        for (const aiNode* n = node; n && n != scene.mRootNode; n = tree.parent(n)) {
            if (!isPivotHelper(n))
                joints.insert(n);
        }
        // The scene root is a joint only when it moves or skins (Assimp makes a glTF scene's
        // single top node the root); otherwise it is the frame the skeleton stands in.
        if (node == scene.mRootNode)
            joints.insert(node);
    };
    for (auto it = tree.channels().begin(); it != tree.channels().end(); ++it) {
        const aiNode* node = it.key();
        // A pivot helper's motion belongs to the real node below it.
        while (isPivotHelper(node) && node->mNumChildren == 1)
            node = node->mChildren[0];
        addWithAncestors(node);
    }
    for (const aiNode* bone : tree.bones())
        addWithAncestors(bone);
    if (joints.isEmpty())
        return Error{file, 0, QStringLiteral("the file has no skeleton: no animated nodes and no skin bones")};

    // 2. The root: the topmost joint, after folding constant single-child nodes into it.
    auto jointChildren = [&](const aiNode* node) {
        std::vector<const aiNode*> out;
        std::vector<const aiNode*> stack(node->mChildren, node->mChildren + node->mNumChildren);
        std::reverse(stack.begin(), stack.end());
        while (!stack.empty()) { // look through helpers, which are not joints themselves
            const aiNode* c = stack.back();
            stack.pop_back();
            if (joints.contains(c))
                out.push_back(c);
            else if (isPivotHelper(c))
                for (unsigned i = c->mNumChildren; i-- > 0;) stack.push_back(c->mChildren[i]);
        }
        return out;
    };
    std::vector<const aiNode*> tops = jointChildren(scene.mRootNode);
    const aiNode* root = tops.size() == 1 && !joints.contains(scene.mRootNode) ? tops.front() : scene.mRootNode;
    if (root == scene.mRootNode)
        joints.insert(root);
    while (!tree.isBone(root) && tree.isConstant(root)) {
        const auto below = jointChildren(root);
        if (below.size() != 1)
            break;
        joints.remove(root);
        root = below.front();
    }

    // 3. Joints in pre-order with their parents.
    struct Node { const aiNode* node; int parent; const aiNode* above; };
    std::vector<Node> order;
    std::vector<std::pair<const aiNode*, int>> stack{{root, -1}};
    while (!stack.empty()) {
        auto [node, parent] = stack.back();
        stack.pop_back();
        const aiNode* above = parent < 0 ? nullptr : order[size_t(parent)].node;
        order.push_back({node, parent, above});
        const int self = int(order.size()) - 1;
        const auto children = jointChildren(node);
        for (auto it = children.rbegin(); it != children.rend(); ++it)
            stack.push_back({*it, self});
    }

    const Timing time = animation ? timing(*animation) : Timing{};
    const int jointCount = int(order.size());
    // Refuse what cannot be a real clip before sampling it (the channel count is at most 6
    // per joint): a few keys far apart at a fine frame rate would otherwise ask for gigabytes.
    if (time.frames > double(kMaxFrames) || time.frames * jointCount * 6 > double(kMaxValues)) {
        return Error{file, 0, QStringLiteral("the animation would be %1 frames at %2 fps for %3 joints, more than a clip "
                                             "may hold (%4 frames, %5 values); check its length and frame rate")
                                  .arg(time.frames, 0, 'f', 0).arg(time.fps).arg(jointCount).arg(kMaxFrames).arg(kMaxValues)};
    }
    const int frames = int(time.frames);

    // Each joint's transform relative to its parent joint at a frame. Computed twice (once to
    // decide the layout, once to fill it) rather than stored: memory stays that of the motion.
    auto sampleAt = [&](int f, int j) {
        const double tick = time.firstTick + f / time.fps * time.ticksPerSecond;
        return decompose(tree.pathTransform(order[size_t(j)].above, order[size_t(j)].node, tick));
    };

    // 4. Rest (first frame) transforms; scales: BVH has none, so the accumulated uniform scale
    //    multiplies the offsets; a mirror cannot be represented at all.
    std::vector<Trs> rest(static_cast<size_t>(jointCount));
    std::vector<double> worldScale(static_cast<size_t>(jointCount), 1.0);
    std::vector<bool> hasPosition(static_cast<size_t>(jointCount), false);
    bool nonUniform = false, animatedScale = false;
    for (int j = 0; j < jointCount; ++j) {
        rest[size_t(j)] = sampleAt(0, j);
        const int p = order[size_t(j)].parent;
        const Eigen::Vector3d& s = rest[size_t(j)].s;
        const double uniform = std::cbrt(std::abs(s.prod()));
        nonUniform |= (s.cwiseAbs().maxCoeff() - s.cwiseAbs().minCoeff()) > 1e-4 * uniform;
        worldScale[size_t(j)] = (p < 0 ? 1.0 : worldScale[size_t(p)]) * uniform;
        hasPosition[size_t(j)] = p < 0;
    }
    for (int f = 0; f < frames; ++f) {
        for (int j = 0; j < jointCount; ++j) {
            const Trs x = f == 0 ? rest[size_t(j)] : sampleAt(f, j);
            if (x.s.minCoeff() < 0) {
                return Error{file, 0, QStringLiteral("the transform of node \"%1\" is mirrored (a negative scale on it or a node "
                                                     "above it), which a joint hierarchy cannot represent; remove the "
                                                     "mirror or apply it in the source tool")
                                          .arg(nodeName(order[size_t(j)].node))};
            }
            const Trs& r = rest[size_t(j)];
            animatedScale |= (x.s - r.s).norm() > 1e-4 * r.s.norm();
            hasPosition[size_t(j)] = hasPosition[size_t(j)] || (x.t - r.t).norm() > 1e-6 * std::max(1.0, r.t.norm());
        }
    }
    if (nonUniform)
        result.warnings << QStringLiteral("%1: non-uniform node scales were replaced by their average").arg(file);
    if (animatedScale)
        result.warnings << QStringLiteral("%1: animated scale is not supported and was ignored").arg(file);

    // 5. The skeleton: rest offsets (any nodes between two joints are part of them), position
    //    channels where translation moves, End Sites; names made writable and unique-checked.
    Skeleton skeleton;
    QSet<QString> names;
    for (int j = 0; j < jointCount; ++j) {
        const Node& n = order[size_t(j)];
        const double parentScale = n.parent < 0 ? 1.0 : worldScale[size_t(n.parent)];
        Joint joint;
        joint.name = jointName(n.node, j);
        if (names.contains(joint.name))
            result.warnings << QStringLiteral("%1: joint name \"%2\" is used more than once").arg(file, joint.name);
        names.insert(joint.name);
        joint.parent = n.parent;
        joint.offset = rest[size_t(j)].t * parentScale;
        if (hasPosition[size_t(j)])
            joint.channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition};
        joint.channels.insert(joint.channels.end(), kRotationChannels.begin(), kRotationChannels.end());
        for (unsigned c = 0; c < n.node->mNumChildren; ++c) {
            const aiNode* child = n.node->mChildren[c];
            if (!joints.contains(child) && !isPivotHelper(child) && child->mNumChildren == 0 && child->mNumMeshes == 0) {
                joint.endSite = decompose(toEigen(child->mTransformation)).t * worldScale[size_t(j)];
                break;
            }
        }
        skeleton.addJoint(std::move(joint));
    }

    // 6. Channel values, Euler angles kept continuous frame to frame.
    Motion motion(skeleton.channelCount(), frames, 1.0 / time.fps);
    std::vector<Eigen::Vector3d> previous(static_cast<size_t>(jointCount), Eigen::Vector3d::Zero());
    for (int f = 0; f < frames; ++f) {
        auto row = motion.frame(f);
        for (int j = 0; j < jointCount; ++j) {
            const Trs x = f == 0 ? rest[size_t(j)] : sampleAt(f, j);
            size_t c = size_t(skeleton.firstChannel(j));
            if (hasPosition[size_t(j)]) {
                const int p = order[size_t(j)].parent;
                const double parentScale = p < 0 ? 1.0 : worldScale[size_t(p)];
                for (int a = 0; a < 3; ++a)
                    row[c++] = x.t[a] * parentScale;
            }
            const Eigen::Vector3d angles = matrixToEuler(kOrder, x.r, previous[size_t(j)]);
            previous[size_t(j)] = angles;
            for (int a = 0; a < 3; ++a)
                row[c++] = angles[a];
        }
    }

    result.clip.name = animation && animation->mName.length > 0 ? animationName(*animation, file)
                                                                 : QFileInfo(file).completeBaseName();
    result.clip.skeleton = std::move(skeleton);
    result.clip.motion = std::move(motion);
    result.clip.metresPerUnit = fileMetresPerUnit(scene, file);
    if (Status s = result.clip.validate(); !s)
        return Error{file, 0, QStringLiteral("the imported animation is not usable: %1").arg(s.error().message)};
    return result;
}

} // namespace evo
