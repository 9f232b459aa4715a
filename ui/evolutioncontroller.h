#pragma once

#include "libevo/evolve/session.h"
#include "libevo/motion/bodyparts.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <atomic>
#include <memory>
#include <vector>

namespace evo {

class Document;

// What one breed did, for the status bar and the warning after it.
struct BreedReport {
    int generation = -1;  // the generation it made (-1: none — cancelled or failed)
    int bred = 0;         // individuals in it
    int kept = 0;         // parents carried over unchanged (elitism)
    int replaced = 0;     // children that failed a filter and were bred again until one passed
    int bestEffort = 0;   // places where every try failed: the least bad child is shown
    bool cancelled = false;
    QString error;        // why it failed (empty when it did not)
    // Most of the bred children (over half of those not kept) are best effort: the filters are
    // too strict for this search space.
    bool mostlyBestEffort() const { return bred - kept > 0 && 2 * bestEffort > bred - kept; }
};

// The designer's evolution without widgets: the session rebuilt from the document's typed
// evolution state, the selection of parents, breeding in the background with progress and
// cancel, backstep, library edits, joint masks and pins. Every change of the state goes into
// the document as one undo step (Document::setEvolution); undo and redo come back through
// Document::evolutionChanged and the session is restored from the state, so the session always
// is what Save writes. The selection and the current individual (the keyboard's) are not saved.
// PopulationView shows it; tests drive it offscreen.
class EvolutionController : public QObject {
    Q_OBJECT
public:
    explicit EvolutionController(Document* document, QObject* parent = nullptr);
    ~EvolutionController() override;

    Document* document() const { return mDocument; }
    // Inactive (the view is hidden), a change of the search space waits until it is active
    // again; active, consecutive changes within 150 ms rebuild the session once. reload()
    // rebuilds it now.
    void setActive(bool active);
    void reload();
    // Null when the project cannot be evolved (problem() says why).
    const EvolutionSession* session() const { return mSession.get(); }
    std::shared_ptr<const EvolutionSession> sharedSession() const { return mSession; }
    // Why there is no session, or why the saved history could not be used (a new evolution
    // started); empty when neither. note(): what opening the saved state changed (a version 1
    // project's tolerances). A sentence each.
    QString problem() const { return mProblem; }
    QString historyProblem() const { return mHistoryProblem; }
    QString note() const { return mNote; }
    // The input clip's body (bodyFrame(clip)) and its default filter settings, measured once
    // per clip.
    const BodyFrame& body() const { return mBody; }
    const FilterSettings& defaultFilters() const { return mDefaultFilters; }

    // The current generation's size (0 before the first).
    int individualCount() const;
    // Individuals of the current generation selected as parents, ascending.
    const std::vector<int>& selection() const { return mSelected; }
    bool isSelected(int individual) const;
    void setSelection(std::vector<int> individuals);
    void toggleSelected(int individual);
    void selectAll();
    void selectNone();
    void invertSelection();
    // The individual the keyboard is on (arrows move it, Space picks it); -1 for none.
    int currentIndividual() const { return mCurrentIndividual; }
    void setCurrentIndividual(int individual);

    // Library entries brought back as parents of the next breed, in library order.
    const QStringList& libraryParents() const { return mLibraryParents; }
    void setLibraryParents(const QStringList& names);

    // Breeds from the selection and the library parents (the first generation when there is
    // none yet) in the background. Refused with a message when there is nothing to breed from
    // or a breed is running. cancel() stops it (between children) and keeps the generation on
    // screen.
    Status breed();
    void cancel();
    bool isBreeding() const { return mBreedPending; }
    // Waits for a running breed to end and applies its result (tests; closing).
    void waitForBreed();
    const BreedReport& lastBreed() const { return mLastBreed; }

    // Back to the generation the current one was bred from; backstep() to any. Undoable.
    Status back();
    Status backstep(int generation);

    // Saves each selected individual to the library: `name` for one, "name 1", "name 2", …
    // for several. Refused (nothing saved) for an empty selection or a name already used.
    Status saveSelectionToLibrary(const QString& name);
    Status renameLibraryEntry(const QString& name, const QString& newName);
    Status removeLibraryEntry(const QString& name);

    // Breeding and filter settings, one undo step per `mergeId` (a spin box being stepped).
    void setGaSettings(const GaSettings& settings, int mergeId = -1);
    void setFilterSettings(const FilterSettings& settings, int mergeId = -1);

    // Joint masks: switches a joint's mutation off or back on; solo leaves only this joint
    // mutating; setFrozen sets the whole mask. Undoable. A joint that no gene moves changes
    // nothing a child does: the returned sentence says so (empty otherwise).
    QString toggleJointMutation(const QString& joint);
    QString soloJointMutation(const QString& joint);
    void setFrozen(QStringList joints, const QString& text);
    // Whether any gene's deformers act on a channel of this joint.
    bool jointHasGenes(const QString& joint) const;
    // Pins the pose of `joint` of an individual at its frame `frame` (Document::pinJointPose).
    Status pinJoint(int individual, const QString& joint, int frame);

    // The motion of an individual of the current generation, and of a library entry.
    Motion motionOf(int individual) const;
    // The input clip with another motion in it (a phenotype, a library motion).
    Clip clipWith(Motion motion) const;

signals:
    // The session was rebuilt (open, undo, redo, a new search space): everything may differ.
    void sessionReset();
    // The generation on screen changed (a breed, a backstep, an undo of either).
    void generationChanged();
    void selectionChanged();
    void currentIndividualChanged(int individual);
    void libraryChanged();
    void settingsChanged();
    void breedingStarted(int generation);
    void breedingProgress(int done, int total);
    void breedingFinished(const BreedReport& report);

private:
    struct Outcome {
        std::optional<Generation> generation;
        QString error;
        EvolutionSession::Job job; // with its generator advanced by the breeding
    };
    void commit(const QString& text, int mergeId = -1);
    void finishBreed();
    std::vector<int> validSelection(std::vector<int> individuals) const;

    Document* mDocument;
    std::shared_ptr<EvolutionSession> mSession;
    BodyFrame mBody;
    FilterSettings mDefaultFilters;
    QString mProblem, mHistoryProblem, mNote;
    std::vector<int> mSelected;
    int mCurrentIndividual = -1;
    QStringList mLibraryParents;
    int mShownGeneration = -1;
    bool mApplying = false; // our own setEvolution(): the session already has it
    bool mActive = true;
    bool mBreedPending = false; // started, its result not applied yet
    bool mStale = false;    // the search space changed while inactive
    QTimer mSpaceTimer;
    BreedReport mLastBreed;
    QFutureWatcher<Outcome> mWatcher;
    std::shared_ptr<std::atomic<bool>> mCancel;
};

} // namespace evo
