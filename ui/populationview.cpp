#include "ui/populationview.h"

#include "ui/document.h"
#include "ui/evolutionpanels.h"
#include "ui/historypanels.h"
#include "ui/inspectorpanel.h"
#include "sketch/charactermesh.h"
#include "ui/render/playback.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/motion/bodyparts.h"

#include <QAction>
#include <QCursor>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QToolBar>
#include <QToolTip>
#include <QVBoxLayout>

#include <cmath>
#include <numeric>

namespace evo {

namespace {

// Merge ids for settings edits: one undo step per field while it is being stepped.
constexpr int kGaMerge = 100;
constexpr int kFilterMerge = 200;

} // namespace

PopulationView::PopulationView(Document* document, PlaybackController* playback, QWidget* parent)
    : QMainWindow(parent), mDocument(document), mPlayback(playback), mController(new EvolutionController(document, this)),
      mExportCancel(std::make_shared<std::atomic<bool>>(false))
{
    setWindowFlags(Qt::Widget); // a view inside the main window, with docks of its own
    setDockOptions(AnimatedDocks | AllowTabbedDocks);
    auto* centre = new QWidget(this);
    auto* centreLayout = new QVBoxLayout(centre);
    centreLayout->setContentsMargins(0, 0, 0, 0);
    centreLayout->setSpacing(0);
    mTiles = new TileView(centre);
    mTiles->setFocusPolicy(Qt::StrongFocus);
    mTiles->setToolTip(QString()); // the hover text is per tile (describe())
    centreLayout->addWidget(mTiles, 1);
    mTimeline = new TimelineBar(centre);
    mTimeline->setToolTip(tr("Frames of the motions: click or drag to scrub (P plays and pauses); coloured spans are "
                             "where the enlarged or current individual fails a filter"));
    centreLayout->addWidget(mTimeline);
    setCentralWidget(centre);
    connect(mTimeline, &TimelineBar::scrubbed, this, [this](double frame) { mPlayback->setFrame(frame); });

    connect(mTiles, &TileView::clicked, this, &PopulationView::onClicked);
    connect(mTiles, &TileView::doubleClicked, this, [this](int tile) {
        if (!mPlayingLibrary.isEmpty())
            playLibraryEntry({});
        else
            enlarge(mFocus >= 0 || tile < 0 ? -1 : tile);
    });
    connect(mTiles, &TileView::contextMenuRequested, this, &PopulationView::onContextMenu);
    connect(mTiles, &TileView::hovered, this, [this](int tile, QPoint globalPos) {
        if (tile >= 0 && mPlayingLibrary.isEmpty())
            QToolTip::showText(globalPos, describe(tile), mTiles);
        else
            QToolTip::hideText();
    });
    connect(&mAnalysisWatcher, &QFutureWatcherBase::finished, this, &PopulationView::applyAnalysis);

    createDocks();
    createActions();

    connect(mPlayback, &PlaybackController::frameChanged, this, [this](double f) {
        mTiles->setTime(f);
        mTimeline->setFrame(f);
    });
    connect(document, &Document::projectReset, this, [this] {
        mFocus = -1;
        mCompare = {-1, -1};
        mPlayingLibrary.clear();
        mLastReport.clear();
        mThumbnails.clear();
        mShownGenomes.clear();
    });
    connect(document, &Document::spaceChanged, this, [this] {
        mThumbnails.clear();
        mShownGenomes.clear(); // every motion changes with the space
    });
    connect(mController, &EvolutionController::sessionReset, this, [this] {
        const EvolutionSession* session = mController->session();
        if (session && mPlayingLibrary.size()
            && std::none_of(session->library().begin(), session->library().end(),
                            [&](const LibraryEntry& e) { return e.name == mPlayingLibrary; }))
            mPlayingLibrary.clear();
        refresh(false);
    });
    connect(mController, &EvolutionController::generationChanged, this, [this] {
        mPlayingLibrary.clear();
        refresh(false);
    });
    connect(mController, &EvolutionController::selectionChanged, this, [this] {
        syncList();
        updateInfo();
        updateMarks();
        updateInspector();
        mLibrary->setParents(mController->libraryParents());
        showStatus();
    });
    connect(mController, &EvolutionController::currentIndividualChanged, this, [this](int i) {
        if (i >= 0 && i < mList->count() && mList->currentRow() != i) {
            const QSignalBlocker blocker(mList);
            mList->setCurrentRow(i);
        }
        updateMarks();
        updateInspector();
        analyse();
    });
    connect(mController, &EvolutionController::libraryChanged, this, [this] {
        mLibrary->setLibrary(mController->session(), [this](int k) { return libraryThumbnail(k); });
        mLibrary->setParents(mController->libraryParents());
        updateInfo();
        updateMarks(); // the library badge
        syncList();
        showStatus();
    });
    connect(mController, &EvolutionController::settingsChanged, this, [this] {
        if (const EvolutionSession* session = mController->session()) {
            mGa->setSettings(session->ga);
            mFilters->setSettings(session->filters, mController->defaultFilters(), session->evaluator().phenotyper().input());
        }
        rebuildTiles(); // frozen joints are drawn in their own colour
        updateInspector();
    });
    connect(mController, &EvolutionController::breedingStarted, this, [this](int generation) {
        mBreed->setEnabled(false);
        emit busyChanged(true, tr("Breeding generation %1…").arg(generation));
    });
    connect(mController, &EvolutionController::breedingProgress, this, &PopulationView::progress);
    connect(mController, &EvolutionController::breedingFinished, this, &PopulationView::onBreedFinished);
    refresh(false);
}

PopulationView::~PopulationView()
{
    mExportCancel->store(true);
    mExportWatcher.waitForFinished();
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
    mList->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff); // long marks are elided; the tooltip has them all
    mList->setTextElideMode(Qt::ElideRight);
    mList->setToolTip(tr("Check the individuals to breed from — or click them in the grid: one to mutate, two or more to mate"));
    mBreed = new QPushButton(tr("Breed (N)"), individuals);
    mBreed->setToolTip(tr("Make the next generation from the selected individuals and the library entries checked as parents"));
    mBack = new QPushButton(tr("Back"), individuals);
    mBack->setToolTip(tr("Step back to the generation these were bred from; breeding then branches from it (Alt+Left)"));
    mInfo = new QLabel(individuals);
    mInfo->setWordWrap(true);
    // Room for the usual four lines, so the list below does not jump as the text changes.
    mInfo->setMinimumHeight(4 * mInfo->fontMetrics().lineSpacing());
    mInfo->setAlignment(Qt::AlignLeft | Qt::AlignTop);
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
    mInspector = new InspectorPanel(this);
    QDockWidget* inspectorDock = dock(tr("Inspector"), QStringLiteral("inspector"), mInspector, Qt::RightDockWidgetArea);
    tabifyDockWidget(individualsDock, inspectorDock);
    tabifyDockWidget(inspectorDock, gaDock);
    tabifyDockWidget(gaDock, filterDock);
    individualsDock->raise();

    mHistory = new HistoryPanel(this);
    dock(tr("History"), QStringLiteral("history"), mHistory, Qt::LeftDockWidgetArea);
    mLibrary = new LibraryPanel(this);
    dock(tr("Library"), QStringLiteral("library"), mLibrary, Qt::LeftDockWidgetArea);

    connect(mBreed, &QPushButton::clicked, this, &PopulationView::breed);
    connect(mBack, &QPushButton::clicked, this, &PopulationView::back);
    connect(mList, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const int i = mList->row(item);
        if ((item->checkState() == Qt::Checked) != mController->isSelected(i))
            mController->toggleSelected(i);
    });
    connect(mList, &QListWidget::currentRowChanged, this, [this](int row) { mController->setCurrentIndividual(row); });
    connect(mGa, &GaPanel::edited, this, [this](int field) { mController->setGaSettings(mGa->settings(), kGaMerge + field); });
    connect(mFilters, &FilterPanel::edited, this,
            [this](int field) { mController->setFilterSettings(mFilters->settings(), kFilterMerge + field); });
    connect(mHistory, &HistoryPanel::generationActivated, this, [this](int g) {
        if (Status s = mController->backstep(g); !s)
            warn(s.error().message);
    });
    // Enter in a dock field hands the keys back to the grid (N, Space, arrows).
    connect(mGa, &GaPanel::editingDone, this, [this] { mTiles->setFocus(); });
    connect(mFilters, &FilterPanel::editingDone, this, [this] { mTiles->setFocus(); });
    connect(mInspector, &InspectorPanel::openInEditorRequested, this, &PopulationView::openInEditorRequested);
    connect(mLibrary, &LibraryPanel::saveRequested, this, [this] {
        const std::vector<int>& selected = mController->selection();
        if (selected.empty()) {
            warn(tr("Select the individuals to save first (click them in the grid, or Space on one)."));
            return;
        }
        bool ok = false;
        const QString suggestion = tr("generation %1 #%2").arg(session()->current()).arg(selected.front());
        const QString name = QInputDialog::getText(this, tr("Save to Library"),
                                                   selected.size() == 1 ? tr("Name:") : tr("Name (numbered for each of the %1):").arg(selected.size()),
                                                   QLineEdit::Normal, suggestion, &ok);
        if (ok)
            if (Status s = saveSelectionToLibrary(name.trimmed()); !s)
                warn(s.error().message);
    });
    connect(mLibrary, &LibraryPanel::renameRequested, this, [this](const QString& name, const QString& newName) {
        if (Status s = renameLibraryEntry(name, newName); !s) {
            warn(s.error().message);
            mLibrary->setLibrary(mController->session(), [this](int k) { return libraryThumbnail(k); });
        }
    });
    connect(mLibrary, &LibraryPanel::removeRequested, this, [this](const QString& name) {
        if (Status s = removeLibraryEntry(name); !s)
            warn(s.error().message);
    });
    connect(mLibrary, &LibraryPanel::playRequested, this, &PopulationView::playLibraryEntry);
    connect(mLibrary, &LibraryPanel::parentsChanged, this, [this] { mController->setLibraryParents(mLibrary->parents()); });
    connect(mLibrary, &LibraryPanel::contactSheetRequested, this, [this] {
        if (Status s = exportLibrarySheet(); !s)
            QMessageBox::warning(this, tr("Library Contact Sheet"), s.error().message);
    });

    QSettings settings;
    mLayoutRestored = restoreState(settings.value(QStringLiteral("population/state")).toByteArray());
}

void PopulationView::createActions()
{
    auto action = [this](const QString& text, const QKeySequence& key, auto slot, const QString& tip = {}) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::ApplicationShortcut); // the 3D view is a window of its own
        a->setEnabled(false);
        if (!tip.isEmpty())
            a->setToolTip(tip);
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
        else if (mCompare.first >= 0)
            compare(-1, -1);
        else if (isBusy())
            cancel();
    });
    action(tr("Save to Library"), QKeySequence(Qt::Key_L), [this] { emit mLibrary->saveRequested(); });
    action(tr("Export Motions…"), QKeySequence(Qt::CTRL | Qt::Key_E), [this] { exportMotions(); });
    action(tr("Export Contact Sheet…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E), [this] {
        if (Status s = exportContactSheet(); !s)
            QMessageBox::warning(this, tr("Export Contact Sheet"), s.error().message);
    });
    mSketchAction = action(tr("Sketchbook"), QKeySequence(Qt::Key_K), [this] { setSketchbook(mSketchAction->isChecked()); },
                           tr("Draw every 4th frame of each character along its path (K)"));
    mSketchAction->setCheckable(true);
    // The keyboard's way through the grid: arrows move the current individual (a dotted frame),
    // Space picks it, Return enlarges it, C compares the two picked side by side.
    // These keys mean something in the docks' fields and lists too: they act only while the grid
    // (or the Individuals list) has the focus.
    auto gridKey = [this](QAction* a) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        removeAction(a); // not the whole view: its docks have fields
        centralWidget()->addAction(a);
        mList->addAction(a);
        return a;
    };
    // Left and Right step through the numbers; Up and Down go to the cell drawn above or below.
    auto step = [this](int dx, int dy) {
        const int n = mController->individualCount();
        if (n == 0)
            return;
        const int current = mController->currentIndividual();
        int next = current < 0 ? 0 : std::clamp(current + dx, 0, n - 1);
        if (current >= 0 && dy != 0) {
            const QRect cell = mTiles->tileRect(current);
            const int below = cell.isEmpty() ? -1 : mTiles->tileAt(cell.center() + QPoint(0, dy * cell.height()));
            next = below >= 0 ? below : current;
        }
        mController->setCurrentIndividual(next);
    };
    gridKey(action(tr("Next Individual"), QKeySequence(Qt::Key_Right), [step] { step(1, 0); }));
    gridKey(action(tr("Previous Individual"), QKeySequence(Qt::Key_Left), [step] { step(-1, 0); }));
    gridKey(action(tr("Individual Below"), QKeySequence(Qt::Key_Down), [step] { step(0, 1); }));
    gridKey(action(tr("Individual Above"), QKeySequence(Qt::Key_Up), [step] { step(0, -1); }));
    // Space picks from anywhere in the view (a dock field gives it back, see FieldKeys).
    action(tr("Pick"), QKeySequence(Qt::Key_Space), [this] {
        if (mController->currentIndividual() < 0)
            mController->setCurrentIndividual(0);
        mController->toggleSelected(mController->currentIndividual());
    });
    gridKey(action(tr("Enlarge"), QKeySequence(Qt::Key_Return), [this] {
        const int i = mController->currentIndividual();
        enlarge(mFocus >= 0 || i < 0 ? -1 : i);
    }));
    action(tr("Compare Two"), QKeySequence(Qt::Key_C), [this] {
        const std::vector<int>& picked = mController->selection();
        if (mCompare.first >= 0)
            compare(-1, -1);
        else if (picked.size() >= 2)
            compare(picked[0], picked[1]);
        else
            warn(tr("Pick two individuals to compare them side by side (C)."));
    });
    gridKey(action(tr("Frame All"), QKeySequence(Qt::Key_Home), [this] { mTiles->frameAll(); },
                   tr("Fit every shown character in its cell again (Home or F)")));
    gridKey(action(tr("Front View"), QKeySequence(Qt::Key_1), [this] { mTiles->setViewPreset(TileView::ViewPreset::Front); }));
    gridKey(action(tr("Side View"), QKeySequence(Qt::Key_3), [this] { mTiles->setViewPreset(TileView::ViewPreset::Side); }));
    gridKey(action(tr("Top View"), QKeySequence(Qt::Key_7), [this] { mTiles->setViewPreset(TileView::ViewPreset::Top); }));
    gridKey(action(tr("Three-Quarter View"), QKeySequence(Qt::Key_9),
                   [this] { mTiles->setViewPreset(TileView::ViewPreset::ThreeQuarter); }));

    auto* tools = addToolBar(tr("Population"));
    tools->setObjectName(QStringLiteral("populationTools"));
    tools->addAction(mSketchAction);
    for (QAction* a : mViewActions)
        if (a->text() == tr("Select All") || a->text() == tr("Select None") || a->text() == tr("Invert Selection")
            || a->text() == tr("Compare Two") || a->text() == tr("Frame All") || a->text().endsWith(tr(" View")))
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
        resizeDocks({history, individuals}, {250, 290}, Qt::Horizontal);
        resizeDocks({history, library}, {height() / 2, height() / 2}, Qt::Vertical);
    }
    mController->setActive(true);
    showStatus();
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
    mController->setActive(false);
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

QString PopulationView::statusText() const
{
    const EvolutionSession* session = mController->session();
    if (!session)
        return mController->problem();
    if (!mPlayingLibrary.isEmpty())
        return tr("Playing the library motion “%1” — Esc returns to the grid").arg(mPlayingLibrary);
    if (session->current() < 0)
        return tr("No generation yet: Breed (N) makes the first %1 variants").arg(session->ga.populationSize);
    const Generation& g = session->currentGeneration();
    QString text = g.parentGeneration < 0 ? tr("Generation %1 shown (the first)").arg(g.id)
                                          : tr("Generation %1 shown (bred from generation %2)").arg(g.id).arg(g.parentGeneration);
    text += tr(" · %1 of %2 generations").arg(session->current() + 1).arg(session->generations().size());
    if (mFocus >= 0)
        text += tr(" · #%1 enlarged").arg(mFocus);
    else if (mCompare.first >= 0)
        text += tr(" · comparing #%1 and #%2").arg(mCompare.first).arg(mCompare.second);
    text += tr(" · %1 picked").arg(mController->selection().size());
    if (!mLastReport.isEmpty())
        text += QStringLiteral(" · ") + mLastReport;
    return text;
}

void PopulationView::showStatus()
{
    if (isVisible() && !isBusy())
        emit busyChanged(false, statusText());
}

void PopulationView::onBreedFinished(const BreedReport& report)
{
    mBreed->setEnabled(true);
    if (report.cancelled) {
        emit busyChanged(false, tr("Breeding cancelled; the generation on screen is unchanged"));
        return;
    }
    if (report.generation < 0) {
        emit busyChanged(false, tr("Breeding failed: %1").arg(report.error));
        return;
    }
    mLastReport = tr("bred %1: %2 passed first time, %3 replaced, %4 best effort")
                      .arg(report.bred - report.kept)
                      .arg(report.bred - report.kept - report.replaced - report.bestEffort)
                      .arg(report.replaced)
                      .arg(report.bestEffort);
    if (report.kept > 0)
        mLastReport += tr(", %1 kept").arg(report.kept);
    if (!mPlayedOnce) {
        mPlayedOnce = true;
        mPlayback->play(); // the first generation moves as soon as it is there
    }
    emit busyChanged(false, statusText());
    if (report.mostlyBestEffort()) {
        // Not modal: the grid keeps playing and the designer can look before answering.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("Most Children Failed the Filters"),
                                    tr("%1 of the %2 children of generation %3 failed a filter on every try: they are "
                                       "shown as the least bad (red marks).")
                                        .arg(report.bestEffort)
                                        .arg(report.bred - report.kept)
                                        .arg(report.generation),
                                    QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("bestEffortWarning"));
        box->setInformativeText(tr("Widen the failing filter's tolerance or switch it off (Filters dock), or vary fewer "
                                   "genes (switch joints off with Shift+click); the Inspector shows which filter fails."));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->setModal(false);
        box->show();
    }
}

void PopulationView::refresh(bool force)
{
    const EvolutionSession* session = mController->session();
    if (session) {
        mGa->setSettings(session->ga);
        mFilters->setSettings(session->filters, mController->defaultFilters(), session->evaluator().phenotyper().input());
    }
    mGa->setEnabled(bool(session));
    mFilters->setEnabled(bool(session));
    mHistory->setHistory(session, [this](int g) { return thumbnail(g); });
    mLibrary->setLibrary(session, [this](int k) { return libraryThumbnail(k); });
    mLibrary->setParents(mController->libraryParents());
    const Clip& input = mDocument->project().input;
    mTimeline->setRange(std::max(1, input.motion.frameCount()));

    std::vector<Genome> genomes;
    if (session && session->current() >= 0)
        for (const Individual& ind : session->currentGeneration().individuals)
            genomes.push_back(ind.genome);
    const int current = session ? session->current() : -1;
    const bool changed = force || genomes != mShownGenomes || current != mShownGeneration;
    if (changed) {
        if (current != mShownGeneration || genomes.size() != mShownGenomes.size()) {
            mFocus = -1;
            mCompare = {-1, -1};
        }
        if (current != mShownGeneration)
            mLastReport.clear();
        mPoses.clear();
        mGridPoses.clear();
        mSpeeds.clear();
        if (current >= 0) {
            for (int i = 0; i < int(genomes.size()); ++i) {
                const Motion motion = mController->motionOf(i);
                mPoses.push_back(std::make_shared<const Poses>(computePoses(mController->clipWith(motion), true)));
                mSpeeds.push_back(input.motion.frameTime() / motion.frameTime()); // a tempo gene plays faster or slower
            }
            const BodyFrame& body = mController->body();
            for (const auto& poses : mPoses)
                mGridPoses.push_back(inPlace(poses, body.upAxis, body.height));
            mInputPoses = inPlace(std::make_shared<const Poses>(computePoses(input, true)), body.upAxis, body.height);
        }
        mShownGenomes = std::move(genomes);
        mShownGeneration = current;
    }
    mLibraryPoses.reset();
    if (session && !mPlayingLibrary.isEmpty())
        for (const LibraryEntry& e : session->library())
            if (e.name == mPlayingLibrary)
                mLibraryPoses = std::make_shared<const Poses>(computePoses(mController->clipWith(e.motion), true));
    syncList();
    updateInfo();
    rebuildTiles();
    updateInspector();
    if (changed) {
        mAnalysis = {};
        analyse();
    }
    showStatus();
}

void PopulationView::syncList()
{
    const QSignalBlocker blocker(mList);
    const int count = mController->individualCount();
    if (mList->count() != count)
        mList->clear(); // otherwise updated in place: the current row and the scroll position stay
    if (count == 0)
        return;
    const EvolutionSession* session = mController->session();
    const Generation& g = session->currentGeneration();
    for (int i = 0; i < count; ++i) {
        const Individual& ind = g.individuals[size_t(i)];
        QStringList marks;
        if (ind.elite)
            marks << tr("kept");
        else if (ind.bestEffort)
            marks << tr("best effort");
        else if (ind.tries > 1)
            marks << tr("replaced (try %1)").arg(ind.tries);
        for (const LibraryEntry& e : session->library())
            if (e.generation == g.id && e.individual == i)
                marks << tr("in library “%1”").arg(e.name);
        QStringList failing;
        for (const FilterDescriptor& d : filterTable())
            if (d.enabled(g.filters) && !d.pass(ind.scores))
                failing << tr(d.label).toLower();
        if (!failing.isEmpty())
            marks << tr("fails %1").arg(failing.join(QStringLiteral(", ")));
        QListWidgetItem* item = i < mList->count() ? mList->item(i) : new QListWidgetItem(mList);
        item->setText(marks.isEmpty() ? tr("#%1").arg(i) : tr("#%1 — %2").arg(i).arg(marks.join(QStringLiteral(" · "))));
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(mController->isSelected(i) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(describe(i));
        if (ind.bestEffort)
            item->setForeground(QColor(200, 70, 70));
        else if (ind.tries > 1)
            item->setForeground(QColor(70, 120, 210));
        else
            item->setData(Qt::ForegroundRole, QVariant());
    }
    if (mController->currentIndividual() >= 0 && mList->currentRow() != mController->currentIndividual())
        mList->setCurrentRow(mController->currentIndividual());
}

void PopulationView::updateInfo()
{
    const EvolutionSession* session = mController->session();
    QString text;
    if (!session) {
        text = mController->problem();
    } else if (!mPlayingLibrary.isEmpty()) {
        text = tr("Playing the library motion “%1”. Esc or double-click returns to the grid.").arg(mPlayingLibrary);
    } else if (session->current() < 0) {
        text = tr("No generation yet: Breed (N) makes %1 variants of the project's motion.").arg(session->ga.populationSize);
    } else {
        const Generation& g = session->currentGeneration();
        text = g.parentGeneration < 0 ? tr("Generation %1: mutated copies of the input.").arg(g.id)
                                      : tr("Generation %1, bred from generation %2.").arg(g.id).arg(g.parentGeneration);
        const QStringList& fromLibrary = mController->libraryParents();
        const std::vector<int>& picked = mController->selection();
        text += QLatin1Char(' ')
                + (picked.empty() && fromLibrary.isEmpty()
                       ? tr("Click the characters you like (or arrows and Space), then Breed (N).")
                       : tr("%1 picked").arg(picked.size())
                             + (fromLibrary.isEmpty() ? QString() : tr(" + %1 from the library").arg(fromLibrary.size()))
                             + tr(": one mutates, two or more mate."));
    }
    if (!mController->historyProblem().isEmpty())
        text += tr("\nThe saved history does not fit the search space any more (%1): a new evolution starts.").arg(mController->historyProblem());
    if (!mController->note().isEmpty())
        text += QLatin1Char('\n') + mController->note();
    mInfo->setText(text);
    mBack->setEnabled(session && session->current() >= 0 && session->currentGeneration().parentGeneration >= 0);
}

void PopulationView::updateInspector()
{
    int shown = mFocus >= 0 ? mFocus : mController->currentIndividual();
    if (shown < 0 && !mController->selection().empty())
        shown = mController->selection().back();
    mInspector->setIndividual(mController->session(), shown);
}

void PopulationView::onClicked(int tile, Qt::KeyboardModifiers modifiers)
{
    mTiles->setFocus(); // the grid's keys (arrows, Space) act from here on
    if (!mPlayingLibrary.isEmpty() || tile < 0)
        return;
    const EvolutionSession* session = mController->session();
    if ((modifiers & Qt::ShiftModifier) && session) {
        const int joint = mTiles->jointAt(tile, mTiles->mapFromGlobal(QCursor::pos()));
        if (joint >= 0)
            toggleJointMutation(session->evaluator().phenotyper().input().skeleton.joint(joint).name);
        else
            warn(tr("Shift+click a joint of a character to switch its mutation off or on."));
        return;
    }
    mController->setCurrentIndividual(tile);
    mController->toggleSelected(tile);
}

void PopulationView::onContextMenu(int tile, const QPoint& globalPos)
{
    const EvolutionSession* session = mController->session();
    if (!session || tile < 0 || !mPlayingLibrary.isEmpty())
        return;
    const int i = tile;
    const int hitJoint = mTiles->jointAt(tile, mTiles->mapFromGlobal(globalPos));
    const bool selected = mController->isSelected(i);
    QMenu menu;
    menu.addAction(selected ? tr("Unpick #%1").arg(i) : tr("Pick #%1").arg(i), this, [this, i] { mController->toggleSelected(i); });
    menu.addAction(mFocus == i ? tr("Back to the Grid") : tr("Enlarge #%1").arg(i), this, [this, i] { enlarge(mFocus == i ? -1 : i); });
    for (int other : mController->selection())
        if (other != i) {
            menu.addAction(tr("Compare #%1 with #%2").arg(i).arg(other), this, [this, i, other] { compare(i, other); });
            break;
        }
    menu.addAction(tr("Inspect #%1").arg(i), this, [this, i] {
        mController->setCurrentIndividual(i);
        if (auto* dock = findChild<QDockWidget*>(QStringLiteral("inspector"))) {
            dock->show();
            dock->raise();
        }
    });
    menu.addAction(tr("Save #%1 to Library…").arg(i), this, [this, i] {
        setSelection({i});
        emit mLibrary->saveRequested();
    });
    menu.addAction(tr("Open #%1 in the Editor").arg(i), this, [this, i] { emit openInEditorRequested(i); });
    if (hitJoint >= 0) {
        const QString joint = session->evaluator().phenotyper().input().skeleton.joint(hitJoint).name;
        const bool frozen = session->ga.frozenJoints.contains(joint);
        menu.addSection(joint);
        menu.addAction(frozen ? tr("Switch Mutation of %1 On").arg(joint) : tr("Switch Mutation of %1 Off").arg(joint), this,
                       [this, joint] { toggleJointMutation(joint); })
            ->setShortcut(QKeySequence(tr("Shift+Click")));
        menu.addAction(tr("Mutate Only %1").arg(joint), this, [this, joint] { soloJointMutation(joint); });
        if (!session->ga.frozenJoints.isEmpty())
            menu.addAction(tr("Mutate Every Joint"), this, [this] { mController->setFrozen({}, tr("Mutate every joint")); });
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
    if (Status s = mController->breed(); !s)
        warn(s.error().message);
}

void PopulationView::cancel()
{
    mController->cancel();
    if (mExportWatcher.isRunning())
        mExportCancel->store(true);
}

void PopulationView::back()
{
    const EvolutionSession* session = mController->session();
    if (session && session->current() >= 0 && session->currentGeneration().parentGeneration >= 0)
        if (Status s = mController->back(); !s)
            warn(s.error().message);
}

void PopulationView::toggleJointMutation(const QString& joint)
{
    const QString note = mController->toggleJointMutation(joint);
    warn(note.isEmpty() ? statusText() : note);
}

void PopulationView::soloJointMutation(const QString& joint)
{
    const QString note = mController->soloJointMutation(joint);
    warn(note.isEmpty() ? statusText() : note);
}

Status PopulationView::pinJoint(int individual, const QString& joint)
{
    if (individual < 0 || individual >= int(mPoses.size()))
        return Error{QString(), 0, tr("there is no individual %1 on screen").arg(individual)};
    const int frames = mPoses[size_t(individual)]->frameCount;
    // The frame this character shows: its own tempo runs its frames faster or slower.
    const double speed = size_t(individual) < mSpeeds.size() ? mSpeeds[size_t(individual)] : 1.0;
    const int frame = ((int(std::lround(mPlayback->frame() * speed)) % frames) + frames) % frames;
    return mController->pinJoint(individual, joint, frame);
}

void PopulationView::enlarge(int individual)
{
    if (individual >= int(mPoses.size()))
        return;
    mFocus = individual;
    mCompare = {-1, -1};
    if (individual >= 0)
        mController->setCurrentIndividual(individual);
    showTiles();
    updateInspector();
    analyse();
    if (individual < 0 && mAnalysis.individual != analysedIndividual())
        mTimeline->setMarks({});
    showStatus();
}

void PopulationView::compare(int a, int b)
{
    const int n = int(mPoses.size());
    if (a < 0 || b < 0 || a >= n || b >= n || a == b)
        mCompare = {-1, -1};
    else
        mCompare = {a, b};
    mFocus = -1;
    showTiles();
    analyse();
    showStatus();
}

void PopulationView::setSketchbook(bool on)
{
    if (on == mSketchbook)
        return;
    mSketchAction->setChecked(on);
    mSketchbook = on;
    // The strobe reads along the path, so it is seen from the side; the camera the designer
    // had comes back with the animated grid.
    if (on) {
        mCameraBeforeSketch = mTiles->camera();
        mTiles->setSketchbook(true); // the sketch follows the path; the animated grid walks in place
        mTiles->setViewPreset(TileView::ViewPreset::Side);
    } else {
        mTiles->setSketchbook(false);
        mTiles->setCamera(mCameraBeforeSketch);
    }
}

bool PopulationView::sketchbook() const
{
    return mSketchbook;
}

QString PopulationView::describe(int individual) const
{
    const EvolutionSession* session = mController->session();
    if (!session || individual < 0 || individual >= mController->individualCount())
        return {};
    const Generation& g = session->currentGeneration();
    const Individual& ind = g.individuals[size_t(individual)];
    const FilterSettings& f = g.filters;
    const FilterApplicability& a = session->evaluator().applicability();
    const FilterScores& s = ind.scores;
    // Scores are what the child adds over the input, with units, against the tolerance, and
    // where it is worst.
    auto line = [](const QString& name, bool enabled, bool applicable, const QString& note, double score,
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
