#include "ui/populationview.h"

#include "ui/document.h"
#include "ui/evolutionpanels.h"
#include "ui/historypanels.h"
#include "ui/render/charactermesh.h"
#include "ui/render/characterscene.h"
#include "ui/render/playback.h"
#include "ui/render/posesketch.h"

#include "libevo/core/limits.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/io/sessionfile.h"
#include "libevo/motion/bodyparts.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QToolBar>
#include <QToolTip>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>
#include <numeric>

namespace evo {

namespace {

const QColor kBodyColour(224, 138, 60);
const QColor kSelectedColour(255, 196, 80); // with the ring: clear at a glance
const QColor kBestEffortColour(150, 120, 120);
const QColor kFrozenJointColour(110, 175, 255); // a joint whose mutation is off

// Merge ids for settings edits: one undo step per field while it is being stepped.
constexpr int kGaMerge = 100;
constexpr int kFilterMerge = 200;

// The box of every drawn joint over every frame, in scene axes, relative to where the
// character stands (no offset).
Eigen::AlignedBox3d sceneBounds(const Poses& poses, const Eigen::Matrix3d& axes, const std::vector<bool>& helper)
{
    Eigen::AlignedBox3d box;
    for (size_t k = 0; k < poses.positions.size(); ++k)
        if (!helper[k % helper.size()])
            box.extend(axes * poses.positions[k]);
    return box;
}

// The poses with the root's travel over the ground taken out (the up axis kept), so a clip that
// walks away stays in its cell of the grid; the poses themselves when it travels less than
// half a body height.
std::shared_ptr<const Poses> inPlace(const std::shared_ptr<const Poses>& poses, int up, double bodyHeight)
{
    if (poses->frameCount == 0 || poses->jointCount == 0)
        return poses;
    std::vector<Eigen::Vector3d> travel(size_t(poses->frameCount));
    double farthest = 0.0;
    for (int f = 0; f < poses->frameCount; ++f) {
        Eigen::Vector3d d = poses->position(f, 0) - poses->position(0, 0);
        d[up] = 0.0;
        travel[size_t(f)] = d;
        farthest = std::max(farthest, d.norm());
    }
    if (farthest < 0.5 * bodyHeight)
        return poses;
    auto out = std::make_shared<Poses>(*poses);
    for (int f = 0; f < out->frameCount; ++f) {
        for (int j = 0; j < out->jointCount; ++j) {
            const size_t k = size_t(f) * size_t(out->jointCount) + size_t(j);
            out->positions[k] -= travel[size_t(f)];
            if (k < out->endSites.size())
                out->endSites[k] -= travel[size_t(f)]; // NaN (no End Site) stays NaN
        }
    }
    return out;
}

} // namespace

Clip PopulationView::clipWith(const Clip& input, Motion motion)
{
    Clip clip = input;
    clip.motion = std::move(motion);
    return clip;
}

PopulationView::PopulationView(Document* document, PlaybackController* playback, QWidget* parent)
    : QMainWindow(parent), mDocument(document), mPlayback(playback), mCancel(std::make_shared<std::atomic<bool>>(false))
{
    setWindowFlags(Qt::Widget); // a view inside the main window, with docks of its own
    setDockOptions(AnimatedDocks | AllowTabbedDocks);
    mScene = createCharacterScene(this);
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->addWidget(mScene->widget(), 1);
    mTimeline = new QSlider(Qt::Horizontal, centre);
    mTimeline->setToolTip(tr("Scrub through the motions (Space plays and pauses)"));
    centreLayout->addWidget(mTimeline);
    setCentralWidget(centre);
    connect(mTimeline, &QSlider::valueChanged, this, [this](int frame) {
        if (std::lround(mPlayback->frame()) != frame)
            mPlayback->setFrame(frame);
    });

    SceneInteraction interaction;
    interaction.clicked = [this](SceneHit hit, Qt::KeyboardModifiers modifiers) { onClicked(hit, modifiers); };
    interaction.doubleClicked = [this](SceneHit hit) {
        if (!mPlayingLibrary.isEmpty())
            playLibraryEntry({});
        else
            enlarge(mFocus >= 0 || hit.character < 0 ? -1 : hit.character);
    };
    interaction.contextMenu = [this](SceneHit hit, QPoint globalPos) { onContextMenu(hit, globalPos); };
    interaction.hovered = [this](SceneHit hit, QPoint globalPos) {
        if (hit.character >= 0 && mPlayingLibrary.isEmpty())
            QToolTip::showText(globalPos, describe(hit.character), mScene->widget());
        else
            QToolTip::hideText();
    };
    mScene->setInteraction(std::move(interaction));

    createDocks();
    createActions();

    mSpaceTimer.setSingleShot(true);
    mSpaceTimer.setInterval(150);
    connect(&mSpaceTimer, &QTimer::timeout, this, [this] {
        mStale = false;
        reloadSession();
    });
    connect(mPlayback, &PlaybackController::frameChanged, this, [this](double f) {
        mScene->setTime(f);
        const QSignalBlocker blocker(mTimeline);
        mTimeline->setValue(int(std::lround(f)));
    });
    connect(document, &Document::projectReset, this, [this] {
        mSelected.clear();
        mFocus = -1;
        mPlayingLibrary.clear();
        mThumbnails.clear();
        mShownGenomes.clear();
        reloadSession();
    });
    connect(document, &Document::evolutionChanged, this, [this] {
        if (!mApplying)
            reloadSession(); // undo or redo
    });
    connect(document, &Document::spaceChanged, this, [this] {
        mThumbnails.clear();
        mShownGenomes.clear(); // every motion changes with the space
        if (isVisible())
            mSpaceTimer.start();
        else
            mStale = true;
    });
    connect(&mWatcher, &QFutureWatcherBase::finished, this, [this] {
        const bool cancelled = mCancel->load();
        Outcome outcome = mWatcher.result();
        mBreed->setEnabled(true);
        if (!cancelled && outcome.generation) {
            mSession->commit(outcome.job, std::move(*outcome.generation));
            mSelected.clear();
            mFocus = -1;
            mPlayingLibrary.clear();
            commitSession(tr("Breed generation %1").arg(mSession->current()));
            refresh(false);
        }
        emit busyChanged(false, cancelled             ? tr("Breeding cancelled; the generation on screen is unchanged")
                                : outcome.generation ? tr("Generation %1 is ready").arg(mSession->current())
                                                     : outcome.error);
    });
    reloadSession();
}

PopulationView::~PopulationView()
{
    cancel();
    mWatcher.waitForFinished(); // never let a job outlive the session it reads
}

void PopulationView::createDocks()
{
    auto dock = [this](const QString& title, const QString& objectName, QWidget* content, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(objectName);
        d->setWidget(content);
        d->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
        addDockWidget(area, d, Qt::Vertical);
        return d;
    };

    // Individuals: the selection as a list too (keyboard, screen readers), with their marks.
    auto* individuals = new QWidget(this);
    mList = new QListWidget(individuals);
    mList->setToolTip(tr("Check the individuals to breed from — or click them in the grid: one to mutate, two or more to mate"));
    mBreed = new QPushButton(tr("Breed (N)"), individuals);
    mBreed->setToolTip(tr("Make the next generation from the selected individuals and the library entries checked as parents"));
    mBack = new QPushButton(tr("Back"), individuals);
    mBack->setToolTip(tr("Step back to the generation these were bred from; breeding then branches from it (Alt+Left)"));
    mInfo = new QLabel(individuals);
    mInfo->setWordWrap(true);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(mBreed);
    buttons->addWidget(mBack);
    auto* layout = new QVBoxLayout(individuals);
    layout->addWidget(mInfo);
    layout->addWidget(mList, 1);
    layout->addLayout(buttons);
    QDockWidget* individualsDock = dock(tr("Individuals"), QStringLiteral("individuals"), individuals, Qt::RightDockWidgetArea);

    mGa = new GaPanel(this);
    QDockWidget* gaDock = dock(tr("Breeding"), QStringLiteral("breeding"), mGa, Qt::RightDockWidgetArea);
    mFilters = new FilterPanel(this);
    QDockWidget* filterDock = dock(tr("Filters"), QStringLiteral("filters"), mFilters, Qt::RightDockWidgetArea);
    tabifyDockWidget(individualsDock, gaDock);
    tabifyDockWidget(gaDock, filterDock);
    individualsDock->raise();

    mHistory = new HistoryPanel(this);
    QDockWidget* historyDock = dock(tr("History"), QStringLiteral("history"), mHistory, Qt::LeftDockWidgetArea);
    mLibrary = new LibraryPanel(this);
    QDockWidget* libraryDock = dock(tr("Library"), QStringLiteral("library"), mLibrary, Qt::LeftDockWidgetArea);
    // The grid is what the designer looks at: the docks start narrow.

    connect(mBreed, &QPushButton::clicked, this, &PopulationView::breed);
    connect(mBack, &QPushButton::clicked, this, &PopulationView::back);
    connect(mList, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int i = mList->row(item);
        const bool on = item->checkState() == Qt::Checked;
        const bool was = std::binary_search(mSelected.begin(), mSelected.end(), i);
        if (on != was)
            toggleSelected(i);
    });
    connect(mGa, &GaPanel::edited, this, [this](int field) {
        if (!mSession)
            return;
        mSession->ga = mGa->settings();
        commitSession(tr("Change breeding settings"), kGaMerge + field);
    });
    connect(mFilters, &FilterPanel::edited, this, [this](int field) {
        if (!mSession)
            return;
        mSession->filters = mFilters->settings();
        commitSession(tr("Change filter settings"), kFilterMerge + field);
    });
    connect(mHistory, &HistoryPanel::generationActivated, this, [this](int g) {
        if (mSession && g != mSession->current())
            if (Status s = backstep(g); !s)
                warn(s.error().message);
    });
    connect(mLibrary, &LibraryPanel::saveRequested, this, [this] {
        if (mSelected.empty()) {
            warn(tr("Select the individuals to save first (click them in the grid)."));
            return;
        }
        bool ok = false;
        const QString suggestion = tr("Generation %1 #%2").arg(mSession->current()).arg(mSelected.front());
        const QString name = QInputDialog::getText(this, tr("Save to Library"),
                                                   mSelected.size() == 1 ? tr("Name:") : tr("Name (numbered for each of the %1):").arg(mSelected.size()),
                                                   QLineEdit::Normal, suggestion, &ok);
        if (ok)
            if (Status s = saveSelectionToLibrary(name.trimmed()); !s)
                warn(s.error().message);
    });
    connect(mLibrary, &LibraryPanel::renameRequested, this, [this](const QString& name, const QString& newName) {
        if (Status s = renameLibraryEntry(name, newName); !s) {
            warn(s.error().message);
            mLibrary->setLibrary(mSession.get());
        }
    });
    connect(mLibrary, &LibraryPanel::removeRequested, this, [this](const QString& name) {
        if (Status s = removeLibraryEntry(name); !s)
            warn(s.error().message);
    });
    connect(mLibrary, &LibraryPanel::playRequested, this, &PopulationView::playLibraryEntry);
    connect(mLibrary, &LibraryPanel::parentsChanged, this, &PopulationView::updateInfo);

    QSettings settings;
    mLayoutRestored = restoreState(settings.value(QStringLiteral("population/state")).toByteArray());
}

void PopulationView::createActions()
{
    auto action = [this](const QString& text, const QKeySequence& key, auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::ApplicationShortcut); // the 3D view is a window of its own
        a->setEnabled(false);
        connect(a, &QAction::triggered, this, slot);
        addAction(a);
        mViewActions << a;
        return a;
    };
    action(tr("Breed"), QKeySequence(Qt::Key_N), [this] { breed(); });
    action(tr("Select All"), QKeySequence::SelectAll, [this] { selectAll(); });
    action(tr("Select None"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), [this] { selectNone(); });
    action(tr("Invert Selection"), QKeySequence(Qt::CTRL | Qt::Key_I), [this] { invertSelection(); });
    action(tr("Back"), QKeySequence(Qt::ALT | Qt::Key_Left), [this] { back(); });
    action(tr("Back to the Grid"), QKeySequence(Qt::Key_Escape), [this] {
        if (!mPlayingLibrary.isEmpty())
            playLibraryEntry({});
        else if (mFocus >= 0)
            enlarge(-1);
        else if (isBusy())
            cancel();
    });
    action(tr("Save to Library"), QKeySequence(Qt::Key_L), [this] { emit mLibrary->saveRequested(); });
    action(tr("Export Motions…"), QKeySequence(Qt::CTRL | Qt::Key_E), [this] { exportMotions(); });
    action(tr("Export Contact Sheet…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), [this] {
        if (Status s = exportContactSheet(); !s)
            QMessageBox::warning(this, tr("Export Contact Sheet"), s.error().message);
    });
    mSketchAction = action(tr("Sketchbook"), QKeySequence(Qt::Key_K), [this] { setSketchbook(mSketchAction->isChecked()); });
    mSketchAction->setCheckable(true);
    mSketchAction->setToolTip(tr("Draw every 4th frame of each character along its path, like seed 1's figure 4 (K)"));

    auto* tools = addToolBar(tr("Population"));
    tools->setObjectName(QStringLiteral("populationTools"));
    tools->addAction(mSketchAction);
    for (QAction* a : mViewActions)
        if (a != mSketchAction && (a->text() == tr("Select All") || a->text() == tr("Select None") || a->text() == tr("Invert Selection")))
            tools->addAction(a);
}

void PopulationView::showEvent(QShowEvent* event)
{
    QMainWindow::showEvent(event);
    for (QAction* a : mViewActions)
        a->setEnabled(true);
    for (QDockWidget* dock : std::exchange(mFloatingDocks, {}))
        dock->show();
    if (!mLayoutRestored) {
        // First start: the grid is what the designer looks at, so the docks start compact (dock
        // sizes can only be set once the window is laid out).
        mLayoutRestored = true;
        auto* history = findChild<QDockWidget*>(QStringLiteral("history"));
        auto* library = findChild<QDockWidget*>(QStringLiteral("library"));
        auto* individuals = findChild<QDockWidget*>(QStringLiteral("individuals"));
        resizeDocks({history, individuals}, {240, 270}, Qt::Horizontal);
        resizeDocks({history, library}, {3 * height() / 5, 2 * height() / 5}, Qt::Vertical);
    }
    if (mStale) {
        mStale = false;
        reloadSession();
    }
}

void PopulationView::hideEvent(QHideEvent* event)
{
    for (QAction* a : mViewActions)
        a->setEnabled(false);
    // Floating docks are windows of their own: they leave with the view and come back with it.
    mFloatingDocks.clear();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        if (dock->isFloating() && dock->isVisible()) {
            mFloatingDocks << dock;
            dock->hide();
        }
    QMainWindow::hideEvent(event);
}

void PopulationView::saveLayout() const
{
    QSettings().setValue(QStringLiteral("population/state"), saveState());
}

void PopulationView::warn(const QString& message)
{
    emit busyChanged(false, message);
}

namespace {
// Why the clip is too long for the population view (limits::kPopulationFrameJoints), or empty.
QString tooLongToEvolve(const Clip& clip)
{
    const std::int64_t frames = clip.motion.frameCount(), joints = clip.skeleton.jointCount();
    if (frames * joints <= limits::kPopulationFrameJoints)
        return {};
    return PopulationView::tr("This clip is too long to evolve: %1 frames × %2 joints; the population view shows 25 "
                              "characters of up to %3 frame·joints (%4 frames of this skeleton). Trim the clip in "
                              "the editor or a motion editor and open it again.")
        .arg(frames)
        .arg(joints)
        .arg(limits::kPopulationFrameJoints)
        .arg(limits::kPopulationFrameJoints / std::max<std::int64_t>(joints, 1));
}
} // namespace

void PopulationView::reloadSession()
{
    cancel();
    mWatcher.waitForFinished();
    const Project& project = mDocument->project();
    mSessionProblem.clear();
    mSessionNote.clear();
    // Too long a clip for 25 characters' poses is refused before anything is computed.
    if (!tooLongToEvolve(project.input).isEmpty()) {
        mSession = nullptr;
        mTimeline->setRange(0, std::max(0, project.input.motion.frameCount() - 1));
        refresh(false);
        return;
    }
    QStringList warnings;
    auto opened = openSession(project, 1, &warnings);
    mSessionNote = warnings.join(QLatin1Char(' ')); // e.g. a version 1 project's tolerances upgraded
    if (!opened) {
        // A history that no longer fits the search space (genes were added or removed): a new
        // evolution starts; the old history stays in the undo stack and in the file until the
        // first breed replaces it.
        mSessionProblem = opened.error().message;
        Project fresh = project;
        fresh.settings = {};
        fresh.history = {};
        fresh.library = {};
        opened = openSession(fresh, 1);
    }
    mSession = opened ? std::make_shared<EvolutionSession>(std::move(opened.value())) : nullptr;
    mTimeline->setRange(0, std::max(0, project.input.motion.frameCount() - 1));
    mBody = bodyFrame(project.input); // once per clip: every grid character shares it
    mDefaultFilters = FilterSettings::defaults(project.input, mBody);
    if (mSession && mPlayingLibrary.size() && std::none_of(mSession->library().begin(), mSession->library().end(),
                                                          [&](const LibraryEntry& e) { return e.name == mPlayingLibrary; }))
        mPlayingLibrary.clear();
    refresh(false);
}

void PopulationView::commitSession(const QString& text, int mergeId)
{
    if (!mSession)
        return;
    Project project = mDocument->project();
    storeSession(*mSession, project);
    mApplying = true;
    mDocument->setEvolution(project.settings, project.history, project.library, text, mergeId);
    mApplying = false;
}

void PopulationView::refresh(bool force)
{
    if (mSession) {
        mGa->setSettings(mSession->ga);
        mFilters->setSettings(mSession->filters, mDefaultFilters, mSession->evaluator().phenotyper().input());
    }
    mGa->setEnabled(bool(mSession));
    mFilters->setEnabled(bool(mSession));
    mHistory->setHistory(mSession.get(), [this](int g) { return thumbnail(g); });
    mLibrary->setLibrary(mSession.get());

    std::vector<Genome> genomes;
    if (mSession && mSession->current() >= 0)
        for (const Individual& ind : mSession->currentGeneration().individuals)
            genomes.push_back(ind.genome);
    const int current = mSession ? mSession->current() : -1;
    const bool changed = force || genomes != mShownGenomes || current != mShownGeneration;
    if (changed) {
        if (current != mShownGeneration || genomes.size() != mShownGenomes.size()) {
            mSelected.clear();
            mFocus = -1;
        }
        mPoses.clear();
        mGridPoses.clear();
        mSpeeds.clear();
        if (current >= 0) {
            const Clip& input = mSession->evaluator().phenotyper().input();
            for (int i = 0; i < int(genomes.size()); ++i) {
                const Motion motion = mSession->motionOf(i);
                mPoses.push_back(std::make_shared<const Poses>(computePoses(clipWith(input, motion), true)));
                mSpeeds.push_back(input.motion.frameTime() / motion.frameTime()); // a tempo gene plays faster or slower
            }
            const int up = mBody.upAxis;
            const double h = mBody.height;
            mGridPoses.clear();
            for (const auto& poses : mPoses)
                mGridPoses.push_back(inPlace(poses, up, h));
        }
        mShownGenomes = std::move(genomes);
        mShownGeneration = current;
    }
    mLibraryPoses.reset();
    if (mSession && !mPlayingLibrary.isEmpty())
        for (const LibraryEntry& e : mSession->library())
            if (e.name == mPlayingLibrary)
                mLibraryPoses = std::make_shared<const Poses>(computePoses(clipWith(mSession->evaluator().phenotyper().input(), e.motion), true));
    syncList();
    updateInfo();
    updateCharacters();
    if (changed) {
        if (mFocus >= 0)
            mScene->frameCharacter(mFocus);
        else
            mScene->frameAll();
    }
}

void PopulationView::syncList()
{
    const QSignalBlocker blocker(mList);
    const int count = mSession && mSession->current() >= 0 ? int(mSession->currentGeneration().individuals.size()) : 0;
    if (mList->count() != count)
        mList->clear(); // otherwise updated in place: the current row and the scroll position stay
    if (count == 0)
        return;
    const Generation& g = mSession->currentGeneration();
    for (int i = 0; i < int(g.individuals.size()); ++i) {
        const Individual& ind = g.individuals[size_t(i)];
        const QString mark = ind.elite ? tr(" — kept") : ind.bestEffort ? tr(" — best effort") : ind.tries > 1 ? tr(" — replaced") : QString();
        QListWidgetItem* item = i < mList->count() ? mList->item(i) : new QListWidgetItem(mList);
        item->setText(tr("#%1%2").arg(i).arg(mark));
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(std::binary_search(mSelected.begin(), mSelected.end(), i) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(describe(i));
        if (ind.bestEffort)
            item->setForeground(QColor(200, 70, 70));
        else if (ind.tries > 1)
            item->setForeground(QColor(70, 120, 210));
        else
            item->setData(Qt::ForegroundRole, QVariant());
    }
}

void PopulationView::updateInfo()
{
    QString text;
    if (const QString tooLong = tooLongToEvolve(mDocument->project().input); !mSession && !tooLong.isEmpty()) {
        text = tooLong;
    } else if (!mSession) {
        text = tr("This project cannot be evolved: its search space does not fit its clip.");
    } else if (!mPlayingLibrary.isEmpty()) {
        text = tr("Playing the library motion “%1”. Esc or double-click returns to the grid.").arg(mPlayingLibrary);
    } else if (mSession->current() < 0) {
        text = tr("No generation yet: Breed (N) makes %1 variants of the project's motion.").arg(mSession->ga.populationSize);
    } else {
        const Generation& g = mSession->currentGeneration();
        text = g.parentGeneration < 0 ? tr("Generation %1: mutated clones of the input.").arg(g.id)
                                      : tr("Generation %1, bred from generation %2.").arg(g.id).arg(g.parentGeneration);
        const QStringList fromLibrary = mLibrary->parents();
        text += QLatin1Char(' ')
                + (mSelected.empty() && fromLibrary.isEmpty()
                       ? tr("Click the characters you like, then Breed (N).")
                       : tr("%1 selected").arg(mSelected.size())
                             + (fromLibrary.isEmpty() ? QString() : tr(" + %1 from the library").arg(fromLibrary.size()))
                             + tr(": one mutates, two or more mate."));
    }
    if (!mSessionProblem.isEmpty())
        text += tr("\nThe saved history does not fit the search space any more (%1): a new evolution starts.").arg(mSessionProblem);
    if (!mSessionNote.isEmpty())
        text += QLatin1Char('\n') + mSessionNote;
    mInfo->setText(text);
    mBack->setEnabled(mSession && mSession->current() >= 0 && mSession->currentGeneration().parentGeneration >= 0);
}

void PopulationView::updateCharacters()
{
    mScene->setCharacters(gridCharacters());
    mScene->setTime(mPlayback->frame());
}

std::vector<CharacterInstance> PopulationView::gridCharacters() const
{
    std::vector<CharacterInstance> characters;
    if (!mSession)
        return characters;
    const Skeleton& skeleton = mSession->evaluator().phenotyper().input().skeleton;
    std::vector<QColor> jointColours;
    if (!mSession->ga.frozenJoints.isEmpty()) {
        jointColours.resize(size_t(skeleton.jointCount()));
        for (int j = 0; j < skeleton.jointCount(); ++j)
            if (mSession->ga.frozenJoints.contains(skeleton.joint(j).name))
                jointColours[size_t(j)] = kFrozenJointColour;
    }
    if (mLibraryPoses) {
        CharacterInstance c;
        c.skeleton = &skeleton;
        c.poses = mLibraryPoses;
        c.body = mBody;
        characters.push_back(c);
        return characters;
    }
    if (mSession->current() < 0 || mPoses.empty())
        return characters;

    // Animated, characters walk in place (a clip that travels far would otherwise make every
    // cell, and so every character, small); the sketchbook draws the path. Cells are as large
    // as the largest character over all its frames, so neighbours never overlap.
    const auto& shown = mScene->sketchbook() ? mPoses : mGridPoses;
    const Eigen::Matrix3d axes = sceneAxes(mBody.upAxis);
    const double h = mBody.height;
    std::vector<Eigen::AlignedBox3d> boxes;
    Eigen::Vector3d cell(0.8 * h, 0, 0.8 * h);
    const std::vector<bool> helper = rigHelperJoints(skeleton);
    for (const auto& poses : shown) {
        boxes.push_back(sceneBounds(*poses, axes, helper));
        cell = cell.cwiseMax(boxes.back().sizes());
    }
    cell += Eigen::Vector3d(0.45 * h, 0, 0.45 * h);
    const int n = int(mPoses.size());
    const int columns = std::max(1, int(std::ceil(std::sqrt(double(n)))));
    const int rows = (n + columns - 1) / columns;
    const Generation& g = mSession->currentGeneration();
    for (int i = 0; i < n; ++i) {
        const Individual& ind = g.individuals[size_t(i)];
        CharacterInstance c;
        c.skeleton = &skeleton;
        c.poses = shown[size_t(i)];
        c.body = mBody;
        c.highlighted = std::binary_search(mSelected.begin(), mSelected.end(), i);
        c.colour = c.highlighted ? kSelectedColour : ind.bestEffort ? kBestEffortColour : kBodyColour;
        c.jointColours = jointColours;
        c.mark = ind.bestEffort ? CharacterMark::BestEffort : ind.tries > 1 ? CharacterMark::Replaced : CharacterMark::None;
        c.speed = size_t(i) < mSpeeds.size() ? mSpeeds[size_t(i)] : 1.0;
        const Eigen::Vector3d corner((i % columns - 0.5 * columns) * cell.x(), 0, (i / columns - 0.5 * rows) * cell.z());
        const Eigen::AlignedBox3d& box = boxes[size_t(i)];
        // Centred in its cell horizontally; the feet stay where the clip puts them vertically.
        c.offset = corner + 0.5 * cell - Eigen::Vector3d(box.center().x(), 0.5 * cell.y(), box.center().z());
        c.offset.y() = 0;
        characters.push_back(c);
    }
    return characters;
}

QIcon PopulationView::thumbnail(int generation)
{
    if (!mSession || generation < 0 || generation >= int(mSession->generations().size()))
        return {};
    const Generation& g = mSession->generations()[size_t(generation)];
    if (g.individuals.empty())
        return {};
    const Genome& genome = g.individuals.front().genome;
    QByteArray key(reinterpret_cast<const char*>(genome.data()), qsizetype(genome.size() * sizeof(double)));
    key.prepend(QByteArray::number(generation) + ':');
    if (auto it = mThumbnails.constFind(key); it != mThumbnails.constEnd())
        return *it;
    const Phenotyper& phenotyper = mSession->evaluator().phenotyper();
    const Poses poses = computePoses(clipWith(phenotyper.input(), phenotyper.applyValid(genome)), true);
    const QIcon icon(QPixmap::fromImage(poseImage(phenotyper.input().skeleton, poses, poses.frameCount / 3, QSize(80, 80))));
    mThumbnails.insert(key, icon);
    return icon;
}

void PopulationView::toggleSelected(int individual)
{
    if (!mSession || mSession->current() < 0 || individual < 0 || individual >= int(mPoses.size()))
        return;
    auto it = std::lower_bound(mSelected.begin(), mSelected.end(), individual);
    if (it != mSelected.end() && *it == individual)
        mSelected.erase(it);
    else
        mSelected.insert(it, individual);
    syncList();
    updateInfo();
    updateCharacters();
}

void PopulationView::setSelection(std::vector<int> individuals)
{
    const int n = int(mPoses.size());
    individuals.erase(std::remove_if(individuals.begin(), individuals.end(), [n](int i) { return i < 0 || i >= n; }),
                      individuals.end());
    std::sort(individuals.begin(), individuals.end());
    individuals.erase(std::unique(individuals.begin(), individuals.end()), individuals.end());
    mSelected = std::move(individuals);
    syncList();
    updateInfo();
    updateCharacters();
}

void PopulationView::selectAll()
{
    std::vector<int> all(mPoses.size());
    std::iota(all.begin(), all.end(), 0);
    setSelection(std::move(all));
}

void PopulationView::selectNone()
{
    setSelection({});
}

void PopulationView::invertSelection()
{
    std::vector<int> inverted;
    for (int i = 0; i < int(mPoses.size()); ++i)
        if (!std::binary_search(mSelected.begin(), mSelected.end(), i))
            inverted.push_back(i);
    setSelection(std::move(inverted));
}

void PopulationView::onClicked(const SceneHit& hit, Qt::KeyboardModifiers modifiers)
{
    if (!mPlayingLibrary.isEmpty() || hit.character < 0)
        return;
    if ((modifiers & Qt::ShiftModifier) && hit.joint >= 0 && mSession) {
        toggleJointMutation(mSession->evaluator().phenotyper().input().skeleton.joint(hit.joint).name);
        return;
    }
    toggleSelected(hit.character);
}

void PopulationView::onContextMenu(const SceneHit& hit, const QPoint& globalPos)
{
    if (!mSession || hit.character < 0 || !mPlayingLibrary.isEmpty())
        return;
    const int i = hit.character;
    const bool selected = std::binary_search(mSelected.begin(), mSelected.end(), i);
    QMenu menu;
    menu.addAction(selected ? tr("Deselect #%1").arg(i) : tr("Select #%1").arg(i), this, [this, i] { toggleSelected(i); });
    menu.addAction(mFocus == i ? tr("Back to the Grid") : tr("Enlarge #%1").arg(i), this, [this, i] { enlarge(mFocus == i ? -1 : i); });
    menu.addAction(tr("Save #%1 to Library…").arg(i), this, [this, i] {
        setSelection({i});
        emit mLibrary->saveRequested();
    });
    if (hit.joint >= 0) {
        const QString joint = mSession->evaluator().phenotyper().input().skeleton.joint(hit.joint).name;
        const bool frozen = mSession->ga.frozenJoints.contains(joint);
        menu.addSection(joint);
        menu.addAction(frozen ? tr("Switch Mutation of %1 On").arg(joint) : tr("Switch Mutation of %1 Off").arg(joint), this,
                       [this, joint] { toggleJointMutation(joint); })
            ->setShortcut(QKeySequence(tr("Shift+Click")));
        menu.addAction(tr("Mutate Only %1").arg(joint), this, [this, joint] { soloJointMutation(joint); });
        if (!mSession->ga.frozenJoints.isEmpty())
            menu.addAction(tr("Mutate Every Joint"), this, [this] { setFrozen({}, tr("Mutate every joint")); });
        const int frame = int(std::lround(mPlayback->frame()));
        menu.addAction(tr("Pin %1 of #%2 at Frame %3").arg(joint).arg(i).arg(frame), this, [this, i, joint] {
            if (Status s = pinJoint(i, joint); !s)
                warn(s.error().message);
        });
    }
    menu.exec(globalPos);
}

void PopulationView::breed()
{
    if (!mSession || mWatcher.isRunning())
        return;
    if (mSession->current() >= 0 && mSelected.empty() && mLibrary->parents().isEmpty()) {
        warn(tr("Select one or more parents first: click the characters you like."));
        return;
    }
    auto job = mSession->makeJob(mSession->current() < 0 ? std::vector<int>{} : mSelected, mLibrary->parents());
    if (!job) {
        warn(job.error().message);
        return;
    }
    mCancel->store(false);
    mBreed->setEnabled(false);
    emit busyChanged(true, tr("Breeding generation %1…").arg(mSession->generations().size()));
    std::shared_ptr<const EvolutionSession> session = mSession;
    auto cancel = mCancel;
    QPointer<PopulationView> self(this);
    mWatcher.setFuture(QtConcurrent::run([session, work = std::move(job.value()), cancel, self]() mutable {
        BreedControl control;
        control.cancel = cancel.get();
        control.progress = [self](int done, int total) {
            QMetaObject::invokeMethod(qApp, [self, done, total] {
                if (self)
                    emit self->progress(done, total);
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
}

void PopulationView::cancel()
{
    if (mWatcher.isRunning() || mExportWatcher.isRunning())
        mCancel->store(true);
}

void PopulationView::back()
{
    if (!mSession || mSession->current() < 0)
        return;
    const int parent = mSession->currentGeneration().parentGeneration;
    if (parent >= 0)
        (void)backstep(parent);
}

Status PopulationView::backstep(int generation)
{
    if (!mSession)
        return Error{QString(), 0, tr("there is no evolution in this project")};
    if (mWatcher.isRunning())
        return Error{QString(), 0, tr("wait for the breeding to finish, or cancel it")};
    if (Status s = mSession->backstep(generation); !s)
        return s;
    mPlayingLibrary.clear();
    commitSession(tr("Back to generation %1").arg(generation));
    refresh(false);
    return Ok{};
}

void PopulationView::setFrozen(QStringList joints, const QString& text)
{
    if (!mSession)
        return;
    joints.sort();
    mSession->ga.frozenJoints = joints;
    mGa->setSettings(mSession->ga);
    commitSession(text);
    updateCharacters();
}

void PopulationView::toggleJointMutation(const QString& joint)
{
    if (!mSession || mSession->evaluator().phenotyper().input().skeleton.findJoint(joint) < 0)
        return;
    QStringList frozen = mSession->ga.frozenJoints;
    const bool wasFrozen = frozen.removeAll(joint) > 0;
    if (!wasFrozen)
        frozen << joint;
    setFrozen(frozen, wasFrozen ? tr("Switch mutation of %1 on").arg(joint) : tr("Switch mutation of %1 off").arg(joint));
}

void PopulationView::soloJointMutation(const QString& joint)
{
    if (!mSession)
        return;
    QStringList frozen;
    for (const Joint& j : mSession->evaluator().phenotyper().input().skeleton.joints())
        if (j.name != joint)
            frozen << j.name;
    setFrozen(frozen, tr("Mutate only %1").arg(joint));
}

Status PopulationView::pinJoint(int individual, const QString& joint)
{
    if (!mSession || mSession->current() < 0 || individual < 0 || individual >= int(mPoses.size()))
        return Error{QString(), 0, tr("there is no individual %1 on screen").arg(individual)};
    const Motion motion = mSession->motionOf(individual);
    const int frames = motion.frameCount();
    // The frame this character shows: its own tempo runs its frames faster or slower.
    const double speed = size_t(individual) < mSpeeds.size() ? mSpeeds[size_t(individual)] : 1.0;
    const int frame = ((int(std::lround(mPlayback->frame() * speed)) % frames) + frames) % frames;
    return mDocument->pinJointPose(joint, frame, motion);
}

void PopulationView::enlarge(int individual)
{
    if (individual >= int(mPoses.size()))
        return;
    mFocus = individual;
    if (mFocus >= 0)
        mScene->frameCharacter(mFocus);
    else
        mScene->frameAll();
}

void PopulationView::setSketchbook(bool on)
{
    mSketchAction->setChecked(on);
    mScene->setSketchbook(on);
    updateCharacters(); // the sketch follows the path; the animated grid walks in place
    if (mFocus >= 0)
        mScene->frameCharacter(mFocus);
    else
        mScene->frameAll();
}

bool PopulationView::sketchbook() const
{
    return mScene->sketchbook();
}

QString PopulationView::describe(int individual) const
{
    if (!mSession || mSession->current() < 0 || individual < 0 || individual >= int(mSession->currentGeneration().individuals.size()))
        return {};
    const Generation& g = mSession->currentGeneration();
    const Individual& ind = g.individuals[size_t(individual)];
    const FilterSettings& f = g.filters;
    const FilterApplicability& a = mSession->evaluator().applicability();
    const FilterScores& s = ind.scores;
    // Scores are what the child adds over the input, with units, against the tolerance, and
    // where it is worst.
    auto line = [this](const QString& name, bool enabled, bool applicable, const QString& note, double score,
                       const QString& unit, double tolerance, bool pass, int frame, const QString& pair = {}) {
        if (!applicable)
            return tr("%1: not applicable — %2").arg(name, note);
        if (!enabled)
            return tr("%1: off").arg(name);
        QString text = tr("%1: %2 %3 over the input, tolerance %4 %3 — %5")
                           .arg(name)
                           .arg(score, 0, 'g', 3)
                           .arg(unit)
                           .arg(tolerance, 0, 'g', 3)
                           .arg(pass ? tr("pass") : tr("fail"));
        if (frame >= 0)
            text += tr("; worst at frame %1").arg(frame);
        if (!pair.isEmpty())
            text += tr(", %1").arg(pair);
        return text;
    };
    QStringList lines;
    lines << tr("#%1").arg(individual);
    for (const FilterDescriptor& d : filterTable())
        lines << line(tr(d.label), d.enabled(f), d.applicable(a), d.note(a), d.score(s), QString::fromUtf8(d.unit), d.tolerance(f),
                      d.pass(s), d.worstFrame(s), d.id == FilterId::Collision ? s.collisionPair : QString());
    if (ind.elite)
        lines << tr("Kept unchanged from the parents");
    else if (ind.bestEffort)
        lines << tr("Best effort: all %1 tries failed a filter; the least bad is shown").arg(ind.tries);
    else if (ind.tries > 1)
        lines << tr("Replaced: passed on try %1").arg(ind.tries);
    QStringList parents;
    for (int p : ind.parents)
        if (p >= 0 && p < int(g.parents.size()))
            parents << g.parents[size_t(p)].source;
    if (!parents.isEmpty())
        lines << tr("Parents: %1").arg(parents.join(QStringLiteral(" × ")));
    return lines.join(QLatin1Char('\n'));
}

} // namespace evo
