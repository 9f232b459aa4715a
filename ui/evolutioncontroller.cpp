#include "ui/evolutioncontroller.h"

#include "ui/document.h"

#include "libevo/core/limits.h"
#include "libevo/io/sessionfile.h"

#include <QCoreApplication>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <numeric>

namespace evo {

namespace {

Error refusal(const QString& message)
{
    return Error{QString(), 0, message};
}

// Why the clip is too long for the population view (limits::kPopulationFrameJoints), or empty.
QString tooLongToEvolve(const Clip& clip)
{
    const std::int64_t frames = clip.motion.frameCount(), joints = clip.skeleton.jointCount();
    if (frames * joints <= limits::kPopulationFrameJoints)
        return {};
    return EvolutionController::tr("This clip is too long to evolve: %1 frames × %2 joints; the population view shows 25 "
                                   "characters of up to %3 frame·joints (%4 frames of this skeleton). Trim the clip in "
                                   "the editor or a motion editor and open it again.")
        .arg(frames)
        .arg(joints)
        .arg(limits::kPopulationFrameJoints)
        .arg(limits::kPopulationFrameJoints / std::max<std::int64_t>(joints, 1));
}

BreedReport reportOf(const Generation& g)
{
    BreedReport r;
    r.bred = int(g.individuals.size());
    for (const Individual& ind : g.individuals) {
        r.kept += ind.elite ? 1 : 0;
        r.bestEffort += ind.bestEffort ? 1 : 0;
        r.replaced += !ind.bestEffort && ind.tries > 1 ? 1 : 0;
    }
    return r;
}

} // namespace

EvolutionController::EvolutionController(Document* document, QObject* parent)
    : QObject(parent), mDocument(document), mCancel(std::make_shared<std::atomic<bool>>(false))
{
    connect(document, &Document::projectReset, this, [this] {
        mSelected.clear();
        mCurrentIndividual = -1;
        mLibraryParents.clear();
        mShownGeneration = -1;
        reload();
    });
    connect(document, &Document::evolutionChanged, this, [this] {
        if (!mApplying)
            reload(); // undo or redo
    });
    // A search-space edit (a drag in the editor) is coalesced, and waits while nobody looks.
    mSpaceTimer.setSingleShot(true);
    mSpaceTimer.setInterval(150);
    connect(&mSpaceTimer, &QTimer::timeout, this, &EvolutionController::reload);
    connect(document, &Document::spaceChanged, this, [this] {
        if (mActive)
            mSpaceTimer.start();
        else
            mStale = true;
    });
    connect(&mWatcher, &QFutureWatcherBase::finished, this, &EvolutionController::finishBreed);
    reload();
}

EvolutionController::~EvolutionController()
{
    cancel();
    mWatcher.waitForFinished(); // never let a job outlive the session it reads
}

void EvolutionController::setActive(bool active)
{
    mActive = active;
    if (active && mStale)
        reload();
}

void EvolutionController::reload()
{
    mStale = false;
    mSpaceTimer.stop();
    cancel();
    mWatcher.waitForFinished();
    const Project& project = mDocument->project();
    mProblem.clear();
    mHistoryProblem.clear();
    mNote.clear();
    mBody = bodyFrame(project.input); // once per clip: every character shares it
    mDefaultFilters = FilterSettings::defaults(project.input, mBody);
    // Too long a clip for 25 characters' poses is refused before anything is computed.
    if (const QString tooLong = tooLongToEvolve(project.input); !tooLong.isEmpty()) {
        mSession = nullptr;
        mProblem = tooLong;
    } else {
        QStringList warnings;
        auto opened = openSession(project, 1, &warnings);
        if (opened && !project.evolutionProblem.isEmpty())
            mHistoryProblem = project.evolutionProblem; // the file's evolution could not be read
        mNote = warnings.join(QLatin1Char(' ')); // e.g. a version 1 project's tolerances upgraded
        if (!opened) {
            // A history that no longer fits the search space (genes were added or removed): a
            // new evolution starts; the old history stays in the undo stack and in the file
            // until the first breed replaces it.
            mHistoryProblem = opened.error().message;
            Project fresh = project;
            fresh.evolution = {};
            opened = openSession(fresh, 1);
        }
        mSession = opened ? std::make_shared<EvolutionSession>(std::move(opened.value())) : nullptr;
        if (!mSession)
            mProblem = tr("This project cannot be evolved: %1").arg(opened.error().message);
    }
    const int current = mSession ? mSession->current() : -1;
    if (current != mShownGeneration) {
        mSelected.clear();
        mCurrentIndividual = -1;
    }
    mSelected = validSelection(std::move(mSelected));
    if (mCurrentIndividual >= individualCount())
        mCurrentIndividual = -1;
    QStringList parents;
    if (mSession)
        for (const LibraryEntry& e : mSession->library())
            if (mLibraryParents.contains(e.name))
                parents << e.name;
    mLibraryParents = parents;
    mShownGeneration = current;
    emit sessionReset();
}

void EvolutionController::commit(const QString& text, int mergeId)
{
    if (!mSession)
        return;
    mApplying = true;
    mDocument->setEvolution(mSession->state(), text, mergeId);
    mApplying = false;
}

int EvolutionController::individualCount() const
{
    return mSession && mSession->current() >= 0 ? int(mSession->currentGeneration().individuals.size()) : 0;
}

std::vector<int> EvolutionController::validSelection(std::vector<int> individuals) const
{
    const int n = individualCount();
    individuals.erase(std::remove_if(individuals.begin(), individuals.end(), [n](int i) { return i < 0 || i >= n; }),
                      individuals.end());
    std::sort(individuals.begin(), individuals.end());
    individuals.erase(std::unique(individuals.begin(), individuals.end()), individuals.end());
    return individuals;
}

bool EvolutionController::isSelected(int individual) const
{
    return std::binary_search(mSelected.begin(), mSelected.end(), individual);
}

void EvolutionController::setSelection(std::vector<int> individuals)
{
    individuals = validSelection(std::move(individuals));
    if (individuals == mSelected)
        return;
    mSelected = std::move(individuals);
    emit selectionChanged();
}

void EvolutionController::toggleSelected(int individual)
{
    if (individual < 0 || individual >= individualCount())
        return;
    std::vector<int> next = mSelected;
    auto it = std::lower_bound(next.begin(), next.end(), individual);
    if (it != next.end() && *it == individual)
        next.erase(it);
    else
        next.insert(it, individual);
    setSelection(std::move(next));
}

void EvolutionController::selectAll()
{
    std::vector<int> all(static_cast<size_t>(individualCount()));
    std::iota(all.begin(), all.end(), 0);
    setSelection(std::move(all));
}

void EvolutionController::selectNone()
{
    setSelection({});
}

void EvolutionController::invertSelection()
{
    std::vector<int> inverted;
    for (int i = 0; i < individualCount(); ++i)
        if (!isSelected(i))
            inverted.push_back(i);
    setSelection(std::move(inverted));
}

void EvolutionController::setCurrentIndividual(int individual)
{
    if (individual < -1 || individual >= individualCount() || individual == mCurrentIndividual)
        return;
    mCurrentIndividual = individual;
    emit currentIndividualChanged(individual);
}

void EvolutionController::setLibraryParents(const QStringList& names)
{
    QStringList parents;
    if (mSession)
        for (const LibraryEntry& e : mSession->library())
            if (names.contains(e.name))
                parents << e.name;
    if (parents == mLibraryParents)
        return;
    mLibraryParents = parents;
    emit selectionChanged();
}

Status EvolutionController::breed()
{
    if (!mSession)
        return refusal(mProblem);
    if (mBreedPending)
        return refusal(tr("A breed is running: wait for it or cancel it (Esc)."));
    if (mSession->current() >= 0 && mSelected.empty() && mLibraryParents.isEmpty())
        return refusal(tr("Select one or more parents first: click the characters you like (or press Space on one)."));
    auto job = mSession->makeJob(mSession->current() < 0 ? std::vector<int>{} : mSelected, mLibraryParents);
    if (!job)
        return job.error();
    mCancel->store(false);
    mBreedPending = true;
    const int next = int(mSession->generations().size());
    emit breedingStarted(next);
    std::shared_ptr<const EvolutionSession> session = mSession;
    auto cancel = mCancel;
    QPointer<EvolutionController> self(this);
    mWatcher.setFuture(QtConcurrent::run([session, work = std::move(job.value()), cancel, self]() mutable {
        BreedControl control;
        control.cancel = cancel.get();
        control.progress = [self](int done, int total) {
            QMetaObject::invokeMethod(qApp, [self, done, total] {
                if (self)
                    emit self->breedingProgress(done, total);
            });
        };
        Outcome outcome;
        auto result = session->run(work, control);
        if (result)
            outcome.generation = std::move(result.value());
        else
            outcome.error = result.error().message;
        outcome.job = std::move(work);
        return outcome;
    }));
    return Ok{};
}

void EvolutionController::finishBreed()
{
    mBreedPending = false;
    const bool cancelled = mCancel->load();
    Outcome outcome = mWatcher.result();
    BreedReport report;
    if (!cancelled && outcome.generation && mSession) {
        report = reportOf(*outcome.generation);
        report.generation = mSession->commit(outcome.job, std::move(*outcome.generation)); // the id is given here
        mSelected.clear();
        mCurrentIndividual = -1;
        mShownGeneration = mSession->current();
        commit(tr("Breed generation %1").arg(mSession->current()));
        emit generationChanged();
    } else {
        report.cancelled = cancelled;
        report.error = cancelled ? QString() : outcome.error;
    }
    mLastBreed = report;
    emit breedingFinished(report);
}

void EvolutionController::cancel()
{
    if (mBreedPending)
        mCancel->store(true);
}

void EvolutionController::waitForBreed()
{
    if (!mBreedPending)
        return;
    mWatcher.waitForFinished();
    // The watcher's finished signal comes as an event posted by the worker, maybe a moment
    // after the future reports finished.
    while (mBreedPending)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
}

Status EvolutionController::back()
{
    if (!mSession || mSession->current() < 0)
        return refusal(tr("there is no generation to step back from"));
    const int parent = mSession->currentGeneration().parentGeneration;
    if (parent < 0)
        return refusal(tr("generation %1 is the first: there is nothing before it").arg(mSession->current()));
    return backstep(parent);
}

Status EvolutionController::backstep(int generation)
{
    if (!mSession)
        return refusal(tr("there is no evolution in this project"));
    if (mBreedPending)
        return refusal(tr("wait for the breeding to finish, or cancel it"));
    if (generation == mSession->current())
        return Ok{};
    if (Status s = mSession->backstep(generation); !s)
        return s;
    mSelected.clear();
    mCurrentIndividual = -1;
    mShownGeneration = mSession->current();
    commit(tr("Back to generation %1").arg(generation));
    emit generationChanged();
    return Ok{};
}

Status EvolutionController::saveSelectionToLibrary(const QString& name)
{
    if (!mSession)
        return refusal(tr("there is no evolution in this project"));
    if (mSelected.empty())
        return refusal(tr("select the individuals to save first"));
    const QString base = name.trimmed();
    if (base.isEmpty())
        return refusal(tr("a library motion needs a name"));
    QStringList names;
    for (size_t k = 0; k < mSelected.size(); ++k)
        names << (mSelected.size() == 1 ? base : QStringLiteral("%1 %2").arg(base).arg(k + 1));
    for (const QString& n : names)
        for (const LibraryEntry& e : mSession->library())
            if (e.name == n)
                return refusal(tr("the library already has a motion “%1”").arg(n));
    // Tried on a copy first so that a refused name saves nothing; then added in place, since a
    // running breed reads the session's evaluator (assigning the copy would replace it).
    const QStringList tags{tr("generation %1").arg(mSession->current())};
    EvolutionSession trial = *mSession;
    for (size_t k = 0; k < mSelected.size(); ++k)
        if (Status s = trial.addToLibrary(mSelected[k], names[int(k)], tags); !s)
            return s;
    for (size_t k = 0; k < mSelected.size(); ++k)
        (void)mSession->addToLibrary(mSelected[k], names[int(k)], tags);
    commit(mSelected.size() == 1 ? tr("Save “%1” to the library").arg(base)
                                 : tr("Save %1 motions to the library as “%2 …”").arg(mSelected.size()).arg(base));
    emit libraryChanged();
    return Ok{};
}

Status EvolutionController::renameLibraryEntry(const QString& name, const QString& newName)
{
    if (!mSession)
        return refusal(tr("there is no evolution in this project"));
    const QString trimmed = newName.trimmed();
    if (trimmed == name)
        return Ok{};
    if (Status s = mSession->renameInLibrary(name, trimmed); !s)
        return s;
    if (const qsizetype k = mLibraryParents.indexOf(name); k >= 0)
        mLibraryParents[k] = trimmed;
    commit(tr("Rename “%1” to “%2”").arg(name, trimmed));
    emit libraryChanged();
    return Ok{};
}

Status EvolutionController::removeLibraryEntry(const QString& name)
{
    if (!mSession)
        return refusal(tr("there is no evolution in this project"));
    if (Status s = mSession->removeFromLibrary(name); !s)
        return s;
    mLibraryParents.removeAll(name);
    commit(tr("Remove “%1” from the library").arg(name));
    emit libraryChanged();
    return Ok{};
}

void EvolutionController::setGaSettings(const GaSettings& settings, int mergeId)
{
    if (!mSession || settings == mSession->ga)
        return;
    mSession->ga = settings;
    commit(tr("Change breeding settings"), mergeId);
    emit settingsChanged();
}

void EvolutionController::setFilterSettings(const FilterSettings& settings, int mergeId)
{
    if (!mSession || settings == mSession->filters)
        return;
    mSession->filters = settings;
    commit(tr("Change filter settings"), mergeId);
    emit settingsChanged();
}

bool EvolutionController::jointHasGenes(const QString& joint) const
{
    if (!mSession)
        return false;
    const std::vector<bool> frozen = frozenGenes(mSession->evaluator().phenotyper().space(), {joint});
    return std::find(frozen.begin(), frozen.end(), true) != frozen.end();
}

void EvolutionController::setFrozen(QStringList joints, const QString& text)
{
    if (!mSession)
        return;
    joints.sort();
    joints.removeDuplicates();
    if (joints == mSession->ga.frozenJoints)
        return;
    mSession->ga.frozenJoints = joints;
    commit(text);
    emit settingsChanged();
}

QString EvolutionController::toggleJointMutation(const QString& joint)
{
    if (!mSession || mSession->evaluator().phenotyper().input().skeleton.findJoint(joint) < 0)
        return tr("There is no joint %1 in this clip.").arg(joint);
    QStringList frozen = mSession->ga.frozenJoints;
    const bool wasFrozen = frozen.removeAll(joint) > 0;
    if (!wasFrozen)
        frozen << joint;
    setFrozen(frozen, wasFrozen ? tr("Switch mutation of %1 on").arg(joint) : tr("Switch mutation of %1 off").arg(joint));
    if (!jointHasGenes(joint))
        return tr("No gene moves %1, so switching its mutation %2 changes no child; add a lattice on its channels in the "
                  "editor to vary it.")
            .arg(joint, wasFrozen ? tr("on") : tr("off"));
    return {};
}

QString EvolutionController::soloJointMutation(const QString& joint)
{
    if (!mSession)
        return {};
    QStringList frozen;
    for (const Joint& j : mSession->evaluator().phenotyper().input().skeleton.joints())
        if (j.name != joint)
            frozen << j.name;
    setFrozen(frozen, tr("Mutate only %1").arg(joint));
    if (!jointHasGenes(joint))
        return tr("No gene moves %1: with every other joint switched off, no child will differ from its parents.").arg(joint);
    return {};
}

Status EvolutionController::pinJoint(int individual, const QString& joint, int frame)
{
    if (!mSession || individual < 0 || individual >= individualCount())
        return refusal(tr("there is no individual %1 on screen").arg(individual));
    return mDocument->pinJointPose(joint, frame, mSession->motionOf(individual));
}

Motion EvolutionController::motionOf(int individual) const
{
    return mSession->motionOf(individual);
}

Clip EvolutionController::clipWith(Motion motion) const
{
    Clip clip = mDocument->project().input;
    clip.motion = std::move(motion);
    return clip;
}

} // namespace evo
