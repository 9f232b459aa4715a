#include "ui/document.h"

#include "libevo/deform/starterspace.h"
#include "libevo/io/motionformat.h"

#include <QFileInfo>

#include <algorithm>

namespace evo {

namespace {

// One edit as the whole value before and after: a search space (a few deformers and genes), a
// clip, or the evolution state (typed values, never JSON). `apply` puts a value into the document.
// Commands of one kind with the same merge id ≥ 0 merge into one step (a drag).
template <class T>
class ReplaceCommand : public QUndoCommand {
public:
    using Apply = void (*)(Document*, const T&);
    ReplaceCommand(Document* document, Apply apply, int kind, T before, T after, const QString& text, int mergeId)
        : QUndoCommand(text), mDocument(document), mApply(apply), mKind(kind), mBefore(std::move(before)),
          mAfter(std::move(after)), mMergeId(mergeId)
    {
    }
    void undo() override { mApply(mDocument, mBefore); }
    void redo() override { mApply(mDocument, mAfter); }
    int id() const override { return mMergeId < 0 ? -1 : mKind; }
    bool mergeWith(const QUndoCommand* other) override
    {
        const auto* next = static_cast<const ReplaceCommand*>(other);
        if (next->mMergeId != mMergeId)
            return false;
        mAfter = next->mAfter;
        setText(next->text()); // a drag is named by what it ended up moving
        return true;
    }

private:
    Document* mDocument;
    Apply mApply;
    int mKind;
    T mBefore, mAfter;
    int mMergeId;
};

QUndoCommand* spaceCommand(Document* d, SearchSpace before, SearchSpace after, const QString& text, int mergeId)
{
    return new ReplaceCommand<SearchSpace>(
        d, [](Document* doc, const SearchSpace& s) { doc->replaceSpace(s); }, 1, std::move(before), std::move(after), text, mergeId);
}

QUndoCommand* clipCommand(Document* d, Clip before, Clip after, const QString& text)
{
    return new ReplaceCommand<Clip>(
        d, [](Document* doc, const Clip& c) { doc->replaceInput(c); }, 3, std::move(before), std::move(after), text, -1);
}

QUndoCommand* evolutionCommand(Document* d, EvolutionState before, EvolutionState after, const QString& text, int mergeId)
{
    return new ReplaceCommand<EvolutionState>(
        d, [](Document* doc, const EvolutionState& e) { doc->replaceEvolution(e); }, 2,
        std::move(before), std::move(after), text, mergeId);
}

} // namespace

Document::Document(QObject* parent) : QObject(parent)
{
    connect(&mUndo, &QUndoStack::cleanChanged, this, [this](bool) { emit modifiedChanged(isModified()); });
}

Result<Document::Loaded> Document::load(const QString& path, std::shared_ptr<const std::atomic<bool>> cancel, const QString& take)
{
    Loaded out;
    out.isProject = QFileInfo(path).suffix().compare(QLatin1String("motionevo"), Qt::CaseInsensitive) == 0;
    if (out.isProject) {
        auto loaded = loadProject(path);
        if (!loaded)
            return loaded.error();
        out.project = std::move(loaded.value());
        return out;
    }
    ReadOptions options;
    options.cancel = std::move(cancel);
    options.take = take;
    auto loaded = readMotionFile(path, options);
    if (!loaded)
        return loaded.error();
    out.takes = loaded.value().takes;
    // As the readers resolve it: a take's name first, then a 0-based index.
    bool isIndex = false;
    const int index = take.toInt(&isIndex);
    const qsizetype byName = take.isEmpty() ? -1 : out.takes.indexOf(take);
    out.take = byName >= 0 ? int(byName) : isIndex ? index : 0;
    out.project.input = std::move(loaded.value().clip);
    auto space = starterSearchSpace(out.project.input);
    if (!space)
        return Error{path, 0, space.error().message};
    out.project.space = std::move(space.value());
    return out;
}

Result<std::vector<Document::Loaded>> Document::loadTakes(const QString& path, std::shared_ptr<const std::atomic<bool>> cancel)
{
    std::vector<Loaded> all;
    auto first = load(path, cancel);
    if (!first)
        return first.error();
    all.push_back(std::move(first.value()));
    const qsizetype count = all.front().takes.size();
    for (qsizetype t = 1; t < count; ++t) {
        auto next = load(path, cancel, QString::number(t));
        if (!next)
            return next.error();
        all.push_back(std::move(next.value()));
    }
    return all;
}

void Document::adopt(Loaded loaded, const QString& path)
{
    mProject = std::move(loaded.project);
    mPath = loaded.isProject && !path.startsWith(QLatin1Char(':')) ? path : QString();
    // A new project from a motion is what reading the file again gives: nothing to save until
    // the first edit (autosave still keeps it, see MainWindow::autosave).
    mDirtyOutsideUndo = false;
    mUndo.clear();
    mUndo.setClean();
    resetPreview();
    emit projectReset();
    emit modifiedChanged(isModified());
}

Status Document::open(const QString& path, const QString& take)
{
    auto loaded = load(path, {}, take);
    if (!loaded)
        return loaded.error();
    adopt(std::move(loaded.value()), path);
    return Ok{};
}

Status Document::save(const QString& path)
{
    if (Status s = saveProject(path, mProject); !s)
        return s;
    mPath = path;
    mDirtyOutsideUndo = false;
    mUndo.setClean();
    emit modifiedChanged(false);
    emit saved(path);
    return Ok{};
}

void Document::detachFromFile()
{
    mPath.clear();
    mDirtyOutsideUndo = true;
    emit modifiedChanged(true);
}

Status Document::saveCopy(const QString& path) const
{
    return saveProject(path, mProject);
}

Status Document::pushSpace(const SearchSpace& after, const QString& text, int mergeId)
{
    if (Status s = validateSearchSpace(after, mProject.input); !s)
        return s;
    mUndo.push(spaceCommand(this, mProject.space, after, text, mergeId));
    return Ok{};
}

void Document::replaceSpace(const SearchSpace& space)
{
    const bool genesChanged = space.genes.size() != mProject.space.genes.size();
    if (genesChanged || mPreview.size() != space.genes.size()) {
        mPreview = space.defaultGenome();
    } else {
        // A default that moved (a bound attribute was dragged) moves the preview with it.
        for (size_t g = 0; g < space.genes.size(); ++g) {
            if (space.genes[g].defaultValue != mProject.space.genes[g].defaultValue)
                mPreview[g] = space.genes[g].defaultValue;
        }
    }
    mProject.space = space;
    for (size_t g = 0; g < mPreview.size(); ++g)
        mPreview[g] = std::clamp(mPreview[g], space.genes[g].minimum, space.genes[g].maximum);
    emit spaceChanged();
    recomputePreview();
}

Status Document::importMotion(const QString& path, const QString& take)
{
    ReadOptions options;
    options.take = take;
    auto loaded = readMotionFile(path, options);
    if (!loaded)
        return loaded.error();
    Clip clip = std::move(loaded.value().clip);
    if (Status s = validateSearchSpace(mProject.space, clip); !s)
        return Error{path, 0, tr("the search space does not fit this clip: %1").arg(s.error().message)};
    mUndo.push(clipCommand(this, mProject.input, std::move(clip), tr("Import %1").arg(QFileInfo(path).fileName())));
    return Ok{};
}

Status Document::replaceClip(Clip clip, SearchSpace space, const QString& text)
{
    if (!mProject.evolution.generations.empty())
        return Error{QString(), 0, tr("%1 generations were bred from this clip: start a new project from the changed clip "
                                      "(export it, then File ▸ New Project from Motion) to keep them apart")
                                       .arg(mProject.evolution.generations.size())};
    if (Status s = validateSearchSpace(space, clip); !s)
        return Error{QString(), 0, tr("the search space does not fit the changed clip: %1").arg(s.error().message)};
    // Space first: it fits both clips while the clip changes (a shorter window still lies in
    // the longer clip), and undo restores the clip before the longer windows.
    mUndo.beginMacro(text);
    mUndo.push(spaceCommand(this, mProject.space, std::move(space), text, -1));
    mUndo.push(clipCommand(this, mProject.input, std::move(clip), text));
    mUndo.endMacro();
    return Ok{};
}

void Document::replaceInput(const Clip& input)
{
    mProject.input = input;
    recomputePreview();
    emit projectReset();
}

void Document::setAttribute(int deformer, int attribute, double value, int mergeId, const QString& text)
{
    SearchSpace after = mProject.space;
    if (deformer < 0 || deformer >= int(after.deformers.size()))
        return;
    std::vector<double>& values = attributeValues(after.deformers[size_t(deformer)]);
    if (attribute < 0 || attribute >= int(values.size()) || !std::isfinite(value))
        return;
    const QString name = attributeNames(after.deformers[size_t(deformer)])[attribute];
    const int gene = after.findGene(deformer, name);
    if (gene >= 0) {
        // The gene's value that gives this attribute value, clamped to its range; the gene's
        // default moves there with every attribute it drives.
        const Gene& g = after.genes[size_t(gene)];
        double factor = 1.0;
        for (const GeneLink& b : g.bindings()) {
            if (b.deformer == deformer && b.attribute == name)
                factor = b.factor;
        }
        const double geneValue = factor == 1.0 ? value : g.defaultValue + (value - values[size_t(attribute)]) / factor;
        after.setGeneDefault(gene, std::clamp(geneValue, g.minimum, g.maximum));
    } else {
        values[size_t(attribute)] = value;
    }
    if (after == mProject.space)
        return; // nothing moved (a drag straight up leaves its column's time as it was)
    (void)pushSpace(after, text.isEmpty() ? tr("Move %1 of %2").arg(name, deformerName(after.deformers[size_t(deformer)])) : text,
                    mergeId);
}

void Document::addDeformer(Deformer deformer, const QString& text)
{
    SearchSpace after = mProject.space;
    after.deformers.push_back(std::move(deformer));
    (void)pushSpace(after, text);
}

void Document::removeDeformer(int deformer)
{
    SearchSpace after = mProject.space;
    if (deformer < 0 || deformer >= int(after.deformers.size()))
        return;
    const QString name = deformerName(after.deformers[size_t(deformer)]);
    after.deformers.erase(after.deformers.begin() + deformer);
    std::vector<Gene> genes;
    for (Gene g : after.genes) {
        if (g.deformer == deformer)
            continue;
        if (g.deformer > deformer)
            --g.deformer;
        g.links.erase(std::remove_if(g.links.begin(), g.links.end(), [&](const GeneLink& l) { return l.deformer == deformer; }),
                      g.links.end());
        for (GeneLink& l : g.links)
            l.deformer -= l.deformer > deformer;
        genes.push_back(g);
    }
    after.genes = std::move(genes);
    (void)pushSpace(after, tr("Remove %1").arg(name));
}

namespace {
Error editRefused(const QString& message)
{
    return Error{QString(), 0, message};
}
} // namespace

Status Document::setSpace(const SearchSpace& space, const QString& text)
{
    return pushSpace(space, text);
}

Status Document::renameDeformer(int deformer, const QString& name)
{
    SearchSpace after = mProject.space;
    if (deformer < 0 || deformer >= int(after.deformers.size()))
        return editRefused(tr("there is no deformer %1").arg(deformer));
    const QString trimmed = name.trimmed();
    const QString old = deformerName(after.deformers[size_t(deformer)]);
    if (trimmed.isEmpty())
        return editRefused(tr("a deformer needs a name"));
    if (trimmed == old)
        return Ok{};
    for (const Deformer& d : after.deformers)
        if (deformerName(d) == trimmed)
            return editRefused(tr("there is a deformer “%1” already").arg(trimmed));
    std::visit([&](auto& x) { x.name = trimmed; }, after.deformers[size_t(deformer)]);
    return pushSpace(after, tr("Rename %1 to %2").arg(old, trimmed));
}

Status Document::setLatticeWindow(int deformer, double startFrame, double endFrame)
{
    SearchSpace after = mProject.space;
    if (deformer < 0 || deformer >= int(after.deformers.size()) || !std::holds_alternative<LatticeDeformer>(after.deformers[size_t(deformer)]))
        return editRefused(tr("deformer %1 is no lattice").arg(deformer));
    auto& lattice = std::get<LatticeDeformer>(after.deformers[size_t(deformer)]);
    const double last = std::max(0, mProject.input.motion.frameCount() - 1);
    if (!(startFrame >= 0.0 && endFrame <= last && startFrame < endFrame))
        return editRefused(tr("a window runs from frame 0 to %1, its start before its end (asked: %2 to %3)")
                               .arg(last)
                               .arg(startFrame)
                               .arg(endFrame));
    lattice.startFrame = startFrame;
    lattice.endFrame = endFrame;
    return pushSpace(after, tr("Window of %1: frames %2 to %3").arg(lattice.name).arg(startFrame).arg(endFrame));
}

Status Document::setLatticeGrid(int deformer, int columns, int rows)
{
    SearchSpace after = mProject.space;
    if (deformer < 0 || deformer >= int(after.deformers.size()) || !std::holds_alternative<LatticeDeformer>(after.deformers[size_t(deformer)]))
        return editRefused(tr("deformer %1 is no lattice").arg(deformer));
    const auto& lattice = std::get<LatticeDeformer>(after.deformers[size_t(deformer)]);
    if (columns < 3 || rows < 2 || columns > 64 || rows > 64)
        return editRefused(tr("a lattice has 3 to 64 columns and 2 to 64 rows (asked: %1 × %2)").arg(columns).arg(rows));
    if (columns == lattice.columns && rows == lattice.rows)
        return Ok{};
    // Column and point attributes are numbered by the grid: a gene on one would point elsewhere.
    QStringList bound;
    for (const Gene& g : after.genes)
        for (const GeneLink& b : g.bindings())
            if (b.deformer == deformer && b.attribute != QLatin1String("scale") && b.attribute != QLatin1String("offset")
                && b.attribute != QLatin1String("shift"))
                bound << g.name;
    bound.removeDuplicates();
    if (!bound.isEmpty())
        return editRefused(tr("the genes %1 drive columns or points of %2: unbind them before changing its grid")
                               .arg(bound.join(QStringLiteral(", ")), lattice.name));
    LatticeDeformer changed = LatticeDeformer::create(lattice.name, lattice.channels, lattice.startFrame, lattice.endFrame, columns, rows);
    // The whole-lattice attributes (scale, offset, shift) keep their values.
    for (int k : {LatticeDeformer::kScale, LatticeDeformer::kOffset, LatticeDeformer::kShift})
        changed.attributes[size_t(k)] = lattice.attributes[size_t(k)];
    const QString name = lattice.name;
    after.deformers[size_t(deformer)] = std::move(changed);
    return pushSpace(after, tr("Grid of %1: %2 × %3").arg(name).arg(columns).arg(rows));
}

Status Document::bindGene(Gene gene)
{
    SearchSpace after = mProject.space;
    // A gene in its attribute's own units (no unit, factor 1) starts at the attribute's value;
    // one in a designer's unit keeps its default (0° is the curve as it is).
    if (gene.unit.isEmpty() && gene.factor == 1.0 && gene.deformer >= 0 && gene.deformer < int(after.deformers.size())) {
        const Deformer& d = after.deformers[size_t(gene.deformer)];
        const qsizetype a = attributeNames(d).indexOf(gene.attribute);
        if (a >= 0)
            gene.defaultValue = attributeValues(d)[size_t(a)];
    }
    after.genes.push_back(gene);
    return pushSpace(after, tr("Bind gene %1").arg(gene.name));
}

Status Document::editGene(int gene, const Gene& edited)
{
    SearchSpace after = mProject.space;
    if (gene < 0 || gene >= int(after.genes.size()))
        return Error{QString(), 0, tr("there is no gene %1").arg(gene)};
    after.genes[size_t(gene)] = edited;
    return pushSpace(after, tr("Edit gene %1").arg(edited.name));
}

Status Document::pinPose(const std::vector<int>& channels, int frame)
{
    SearchSpace after = mProject.space;
    const Skeleton& skeleton = mProject.input.skeleton;
    int pinned = 0;
    for (Deformer& d : after.deformers) {
        auto* displacement = std::get_if<DisplacementDeformer>(&d);
        if (!displacement)
            continue;
        for (int ch : channels) {
            const ChannelRef ref = channelRefAt(skeleton, ch);
            if (std::find(displacement->channels.begin(), displacement->channels.end(), ref) == displacement->channels.end()
                || displacement->maskedJoints.contains(ref.joint))
                continue;
            auto& pins = displacement->pins;
            pins.erase(std::remove_if(pins.begin(), pins.end(), [&](const Pin& p) { return p.ref == ref && p.frame == frame; }),
                       pins.end());
            pins.push_back({ref, frame, mPreviewMotion.value(frame, ch)});
            ++pinned;
        }
    }
    if (pinned == 0)
        return Error{QString(), 0, tr("none of the selected channels is deformed by an unmasked displacement deformer")};
    return pushSpace(after, tr("Pin pose at frame %1").arg(frame));
}

void Document::removeGene(int gene)
{
    SearchSpace after = mProject.space;
    if (gene < 0 || gene >= int(after.genes.size()))
        return;
    const QString name = after.genes[size_t(gene)].name;
    after.genes.erase(after.genes.begin() + gene);
    (void)pushSpace(after, tr("Unbind gene %1").arg(name));
}

void Document::setEvolution(EvolutionState state, const QString& text, int mergeId)
{
    if (state == mProject.evolution)
        return;
    mUndo.push(evolutionCommand(this, mProject.evolution, std::move(state), text, mergeId));
}

void Document::replaceEvolution(const EvolutionState& state)
{
    mProject.evolution = state;
    emit evolutionChanged();
}

Status Document::pinJointPose(const QString& joint, int frame, const Motion& motion)
{
    const Skeleton& skeleton = mProject.input.skeleton;
    const int j = skeleton.findJoint(joint);
    if (j < 0)
        return Error{QString(), 0, tr("there is no joint named %1").arg(joint)};
    if (motion.channelCount() != skeleton.channelCount() || frame < 0 || frame >= motion.frameCount())
        return Error{QString(), 0, tr("frame %1 is not in the motion").arg(frame)};
    std::vector<int> channels;
    const std::vector<Channel>& layout = skeleton.joint(j).channels;
    for (int c = 0; c < int(layout.size()); ++c)
        if (isRotation(layout[size_t(c)]))
            channels.push_back(skeleton.firstChannel(j) + c);
    if (channels.empty())
        return Error{QString(), 0, tr("%1 has no rotation channels to pin").arg(joint)};

    SearchSpace after = mProject.space;
    auto* pins = after.deformers.empty() ? nullptr : std::get_if<DisplacementDeformer>(&after.deformers.back());
    if (!pins || pins->name != QLatin1String("Pins")) {
        after.deformers.push_back(DisplacementDeformer::create(QStringLiteral("Pins"), {}, 0));
        pins = std::get_if<DisplacementDeformer>(&after.deformers.back());
    }
    for (int ch : channels) {
        const ChannelRef ref = channelRefAt(skeleton, ch);
        if (std::find(pins->channels.begin(), pins->channels.end(), ref) == pins->channels.end()) {
            pins->channels.push_back(ref);
            pins->attributes.push_back(0.0); // a0, the only coefficient with no harmonics: identity
        }
        pins->maskedJoints.removeAll(ref.joint);
        auto& list = pins->pins;
        list.erase(std::remove_if(list.begin(), list.end(), [&](const Pin& p) { return p.ref == ref && p.frame == frame; }),
                   list.end());
        list.push_back({ref, frame, motion.value(frame, ch)});
    }
    return pushSpace(after, tr("Pin %1 at frame %2").arg(joint).arg(frame));
}

void Document::setPreviewGene(int gene, double value)
{
    if (gene < 0 || gene >= int(mPreview.size()))
        return;
    const Gene& g = mProject.space.genes[size_t(gene)];
    mPreview[size_t(gene)] = std::clamp(value, g.minimum, g.maximum);
    recomputePreview();
}

bool Document::setPreviewGenome(const Genome& genome)
{
    if (genome.size() != mProject.space.genes.size())
        return false;
    for (size_t k = 0; k < genome.size(); ++k) {
        const Gene& g = mProject.space.genes[k];
        mPreview[k] = std::clamp(genome[k], g.minimum, g.maximum);
    }
    recomputePreview();
    return true;
}

void Document::resetPreview()
{
    mPreview = mProject.space.defaultGenome();
    recomputePreview();
}

void Document::recomputePreview()
{
    auto motion = applySearchSpace(mProject.space, mPreview, mProject.input);
    mPreviewMotion = motion ? std::move(motion.value()) : mProject.input.motion;
    emit previewChanged();
}

} // namespace evo
