#pragma once

#include "libevo/io/projectfile.h"

#include <QObject>
#include <QUndoStack>

#include <atomic>
#include <vector>
#include <memory>

namespace evo {

// The open project: the one QObject that owns the project value and the undo stack. Every
// edit of the search space goes through an undo command that stores whole search-space values
// (they are small), never widget pointers. The genome shown in the preview is view state, not
// an edit: it is not undoable and not saved.
class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(QObject* parent = nullptr);

    const Project& project() const { return mProject; }
    const SearchSpace& space() const { return mProject.space; }
    const Clip& input() const { return mProject.input; }
    QUndoStack* undoStack() { return &mUndo; }
    // Where it was last opened from or saved to; empty for a project not saved yet.
    QString filePath() const { return mPath; }
    bool isModified() const { return !mUndo.isClean() || mDirtyOutsideUndo; }

    // Replaces the document: a .motionevo project, or a motion file with a starter search
    // space. On error nothing changes and the error names the file.
    Status open(const QString& path, const QString& take = {});
    // The reading half of open(): pure and safe on any thread (the window runs it in the
    // background); adopt() installs its result. Setting `cancel` ends a motion import that
    // runs in the import helper (ReadOptions::cancel).
    struct Loaded {
        Project project;
        bool isProject = false;
        QStringList takes; // every animation in a motion file, in order; empty for a project
        int take = 0;      // the index in `takes` of the one read
    };
    // `take` picks one of several animations of a motion file (a name, or a 0-based index in
    // digits; empty: the first; ignored for a project); an unknown take is an error that lists
    // the file's takes.
    static Result<Loaded> load(const QString& path, std::shared_ptr<const std::atomic<bool>> cancel = {},
                               const QString& take = {});
    // Every take of a motion file, each as load() would give it, in file order (one entry for a
    // project or a file with a single take). The first error, if any, ends the read.
    static Result<std::vector<Loaded>> loadTakes(const QString& path, std::shared_ptr<const std::atomic<bool>> cancel = {});
    void adopt(Loaded loaded, const QString& path);
    // Saves atomically; on success the document is clean and remembers the path.
    Status save(const QString& path);
    // Forgets where the project came from and marks it unsaved (a recovered autosave: Save
    // then asks where to put it).
    void detachFromFile();
    // Saves a copy without changing the path or the clean state (autosave).
    Status saveCopy(const QString& path) const;

    // Undoable edits. `mergeId` ≥ 0 merges consecutive edits with the same id into one undo
    // step (a drag), named as the last of them; setAttribute's `text` names it (default: "Move
    // <attribute> of <deformer>"). A value equal to the current one is no edit. A bound attribute's gene default follows the attribute (clamped to its
    // range) so the default genome keeps reproducing the search space.
    void setAttribute(int deformer, int attribute, double value, int mergeId = -1, const QString& text = {});
    void addDeformer(Deformer deformer, const QString& text);
    // A whole new search space (a genotype built in one step: its deformer and genes) as one
    // undo step named `text`; refused with the reason when it does not fit the clip.
    Status setSpace(const SearchSpace& space, const QString& text);
    void removeDeformer(int deformer);
    // The deformer outliner's edits, each one undo step. A name must be new and not empty. A
    // lattice's window must lie inside the clip (0 ≤ start < end ≤ last frame); its grid (columns
    // ≥ 3, rows ≥ 2) can change only while no gene drives its columns or points, and comes back
    // at the identity. Errors say why and change nothing.
    Status renameDeformer(int deformer, const QString& name);
    Status setLatticeWindow(int deformer, double startFrame, double endFrame);
    Status setLatticeGrid(int deformer, int columns, int rows);
    // Binds an attribute to a new gene; refused with a message for an invalid range or name.
    Status bindGene(Gene gene);
    Status editGene(int gene, const Gene& edited);
    // Pins each channel's preview value at `frame` in every displacement deformer that deforms
    // it (replacing an earlier pin there); an error when none of them is deformed by one.
    Status pinPose(const std::vector<int>& channels, int frame);
    void removeGene(int gene);

    // Replaces the project's clip with a motion file's, keeping the search space, as an undo
    // step. Refused (nothing changes) when the space does not fit the new clip — the error says
    // which deformer or gene — or the file cannot be read.
    // `take` as for load().
    Status importMotion(const QString& path, const QString& take = {});
    // The clip and the search space replaced together as one undo step named `text` (Make Loop,
    // Mirror). Refused (nothing changes) when the space does not fit the clip, or when
    // generations were bred from the clip the project has now (they would no longer match it).
    Status replaceClip(Clip clip, SearchSpace space, const QString& text);

    // Applied by the undo commands; emit spaceChanged() / projectReset().
    void replaceSpace(const SearchSpace& space);
    void replaceInput(const Clip& input);

    // The designer's evolution state replaced as one undo step named `text`: a breed, a
    // backstep, a library edit, a settings change (`mergeId` ≥ 0 merges consecutive changes with
    // the same id, as a spin box being stepped). No step when nothing changed. The controller
    // that made the change is told like everyone else, through evolutionChanged().
    void setEvolution(EvolutionState state, const QString& text, int mergeId = -1);
    // Applied by the undo commands; emits evolutionChanged().
    void replaceEvolution(const EvolutionState& state);

    // Pro-active control (seed 2): pins the rotation channels of `joint` at `frame` to their
    // values in `motion` (a motion of the project's clip layout, e.g. an individual's), so that
    // every phenotype meets them. The pins live in a last displacement deformer named "Pins"
    // with no genes (added when missing), so no later deformer moves them; a pin already at
    // that channel and frame is replaced. One undo step; an error for an unknown joint or one
    // without rotation channels.
    Status pinJointPose(const QString& joint, int frame, const Motion& motion);

    // The preview genome (one value per gene) and its phenotype.
    const Genome& previewGenome() const { return mPreview; }
    void setPreviewGene(int gene, double value);
    // Every gene at once (an individual's genome, each clamped to its range); false, and no
    // change, for a genome of another size.
    bool setPreviewGenome(const Genome& genome);
    void resetPreview();
    const Motion& previewMotion() const { return mPreviewMotion; }

signals:
    void projectReset();   // a different project (open, new)
    void spaceChanged();   // deformers or genes changed
    void previewChanged(); // the preview genome or its motion changed
    void modifiedChanged(bool modified);
    void saved(const QString& path); // save() wrote the project to `path`
    void evolutionChanged(); // settings, history or library replaced (an edit, undo or redo)

private:
    Status pushSpace(const SearchSpace& after, const QString& text, int mergeId = -1);
    void recomputePreview();

    Project mProject;
    QUndoStack mUndo;
    QString mPath;
    bool mDirtyOutsideUndo = false; // changes no undo command holds: a recovered project (no file of its own)
    Genome mPreview;
    Motion mPreviewMotion;
};

} // namespace evo
