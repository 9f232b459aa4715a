#include "ui/mainwindow.h"

#include "libevo/deform/genotypes.h"

#include "libevo/motion/bodyroles.h"

#include "ui/channeltree.h"
#include "ui/curveview.h"
#include "ui/deformeroutliner.h"
#include "ui/document.h"
#include "ui/genepanel.h"
#include "ui/populationview.h"
#include "ui/statusline.h"
#include "ui/takedialog.h"
#include "ui/render/tileview.h"
#include "ui/render/characterscene.h"
#include "ui/render/playback.h"

#include "libevo/deform/starterspace.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSettings>
#include <QActionGroup>
#include <QStackedWidget>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QProgressBar>
#include <QPushButton>
#include <QtConcurrent/QtConcurrentRun>
#include <QSlider>
#include <QVBoxLayout>
#include <QComboBox>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>

#include <algorithm>

namespace evo {

namespace {
constexpr int kMaxRecent = 8;
const char* const kFilters = "MotionEvo projects and motions (*.motionevo *.bvh *.fbx *.glb *.gltf *.dae);;"
                             "MotionEvo projects (*.motionevo);;Motion files (*.bvh *.fbx *.glb *.gltf *.dae);;All files (*)";
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), mDocument(new Document(this))
{
    setAcceptDrops(true);
    mCurves = new CurveView(mDocument, this);
    mViews = new QStackedWidget(this);
    mViews->addWidget(mCurves);
    setCentralWidget(mViews);

    mChannels = new ChannelTree(mDocument, this);
    auto* channelDock = new QDockWidget(tr("Channels"), this);
    channelDock->setObjectName(QStringLiteral("channels"));
    channelDock->setWidget(mChannels);
    addDockWidget(Qt::LeftDockWidgetArea, channelDock);

    mGenes = new GenePanel(mDocument, this);
    auto* geneDock = new QDockWidget(tr("Genes"), this);
    geneDock->setObjectName(QStringLiteral("genes"));
    geneDock->setWidget(mGenes);
    addDockWidget(Qt::RightDockWidgetArea, geneDock);

    // The 3D preview: the character playing the motion for the current gene values.
    mScene = createCharacterScene(this);
    mScene->setFollowRoot(true); // a walking clip stays in view
    auto* previewDock = new QDockWidget(tr("Preview"), this);
    previewDock->setObjectName(QStringLiteral("preview"));
    auto* previewPane = new QWidget(this);
    auto* previewLayout = new QVBoxLayout(previewPane);
    previewLayout->setContentsMargins(0, 0, 0, 0);
    previewLayout->addWidget(mScene->widget(), 1);
    auto* timeline = new QSlider(Qt::Horizontal, previewPane);
    timeline->setToolTip(tr("Scrub through the clip (Space plays and pauses)"));
    mFrameLabel = new QLabel(previewPane);
    mFrameLabel->setObjectName(QStringLiteral("previewFrame"));
    mFrameLabel->setMinimumWidth(mFrameLabel->fontMetrics().horizontalAdvance(tr("frame 0000 / 0000")));
    auto* timeRow = new QHBoxLayout;
    timeRow->addWidget(timeline, 1);
    timeRow->addWidget(mFrameLabel);
    previewLayout->addLayout(timeRow);
    previewDock->setWidget(previewPane);
    mScene->widget()->setMinimumSize(320, 260);
    addDockWidget(Qt::RightDockWidgetArea, previewDock);
    // The search space as a list: rename, delete, a lattice's window and grid.
    mOutliner = new DeformerOutliner(mDocument, this);
    auto* outlinerDock = new QDockWidget(tr("Deformers"), this);
    outlinerDock->setObjectName(QStringLiteral("deformers"));
    outlinerDock->setWidget(mOutliner);
    addDockWidget(Qt::LeftDockWidgetArea, outlinerDock);
    splitDockWidget(channelDock, outlinerDock, Qt::Vertical);
    connect(mOutliner, &DeformerOutliner::refused, this, [this](const QString& message) { mStatus->setText(message); });
    mEditorDocks = {channelDock, geneDock, previewDock, outlinerDock};
    mPlayback = new PlaybackController(this);
    mPopulation = new PopulationView(mDocument, mPlayback, this);
    mViews->addWidget(mPopulation);
    // Only the view shown counts toward the window's minimum width: the population view's
    // toolbars must not squeeze the editor's docks (a stack takes the largest minimum of its pages).
    const std::vector<QSizePolicy> policies{mCurves->sizePolicy(), mPopulation->sizePolicy()};
    auto onlyShownCounts = [this, policies](int shown) {
        for (int i = 0; i < mViews->count(); ++i)
            mViews->widget(i)->setSizePolicy(i == shown ? policies[size_t(i)] : QSizePolicy(QSizePolicy::Ignored, QSizePolicy::Ignored));
    };
    connect(mViews, &QStackedWidget::currentChanged, this, onlyShownCounts);
    onlyShownCounts(mViews->currentIndex());
    connect(mPlayback, &PlaybackController::frameChanged, this, [this, timeline](double frame) {
        mScene->setTime(frame);
        mCurves->setPlayhead(frame);
        const QSignalBlocker blocker(timeline);
        timeline->setValue(int(std::lround(frame)));
        mFrameLabel->setText(tr("frame %1 / %2").arg(int(std::lround(frame))).arg(std::max(0, mDocument->input().motion.frameCount() - 1)));
    });
    connect(timeline, &QSlider::valueChanged, this, [this](int frame) { mPlayback->setFrame(frame); });
    connect(mDocument, &Document::previewChanged, this, &MainWindow::updatePreviewCharacters);
    connect(mDocument, &Document::projectReset, this, [this, timeline] {
        const Motion& m = mDocument->input().motion;
        mPlayback->setClip(m.frameCount(), m.frameTime());
        timeline->setRange(0, std::max(0, m.frameCount() - 1));
        mFrameLabel->setText(tr("frame %1 / %2").arg(int(std::lround(mPlayback->frame()))).arg(std::max(0, m.frameCount() - 1)));
        updatePreviewCharacters();
        QTimer::singleShot(0, this, [this] { mScene->frameAll(); }); // once the dock has its size
    });

    connect(mChannels, &ChannelTree::channelsSelected, mCurves, &CurveView::setChannels);
    // A curve clicked in the graph editor is found in the tree; the selection stays.
    connect(mCurves, &CurveView::activeChannelChanged, mChannels, &ChannelTree::setCurrentChannel);
    connect(mCurves, &CurveView::scrubbed, mPlayback, [this](double frame) { mPlayback->setFrame(frame); }); // the ruler scrubs
    connect(mDocument, &Document::projectReset, this, &MainWindow::updateTitle);
    connect(mDocument, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(mCurves, &CurveView::handleSelected, this, [this] {
        const auto h = mCurves->selectedHandle();
        mStatus->setState(h ? tr("Control point column %1, row %2 of %3 — drag it, or bind it to a gene (Deformers menu)")
                                 .arg(h->column).arg(h->row).arg(deformerName(mDocument->space().deformers[size_t(h->deformer)]))
                           : QString());
    });

    mStatus = new StatusLine(this);
    statusBar()->addWidget(mStatus, 1);
    // Save and Save As alike: the file written, named.
    connect(mDocument, &Document::saved, this, [this](const QString& path) { mStatus->setText(tr("Saved %1").arg(path)); });
    mBusy = new QWidget(this);
    auto* busyLayout = new QHBoxLayout(mBusy);
    busyLayout->setContentsMargins(0, 0, 0, 0);
    auto* progress = new QProgressBar(mBusy);
    progress->setRange(0, 0); // reading gives no fraction: a busy bar
    progress->setMaximumWidth(160);
    auto* cancel = new QPushButton(tr("Cancel"), mBusy);
    connect(cancel, &QPushButton::clicked, this, [this] {
        if (mPopulation->isBusy()) {
            mPopulation->cancel();
            return;
        }
        ++mLoadTicket;
        if (mLoadCancel)
            *mLoadCancel = true;
        mBusy->hide();
        mStatus->setText(tr("Cancelled; the open project is unchanged"));
    });
    connect(mPopulation, &PopulationView::busyChanged, this, [this, progress](bool busy, const QString& message) {
        // What it is doing stays while it works; what it did is news that times out.
        mStatus->setState(busy ? message : QString());
        if (!busy)
            mStatus->setText(message);
        progress->setRange(0, 0);
        mBusy->setVisible(busy);
    });
    // "Open in Editor": the individual's genome in the preview, its curves in the graph editor.
    connect(mPopulation, &PopulationView::openInEditorRequested, this, [this](int individual) {
        const EvolutionSession* session = mPopulation->session();
        if (!session || session->current() < 0 || individual < 0
            || individual >= int(session->currentGeneration().individuals.size()))
            return;
        mDocument->setPreviewGenome(session->currentGeneration().individuals[size_t(individual)].genome);
        setView(View::Editor);
        mStatus->setText(tr("Previewing #%1 of generation %2 in the editor: the gene sliders show its values")
                             .arg(individual)
                             .arg(session->current()));
    });
    connect(mPopulation, &PopulationView::progress, this, [progress](int done, int total) {
        progress->setRange(0, total);
        progress->setValue(done);
    });
    busyLayout->addWidget(progress);
    busyLayout->addWidget(cancel);
    statusBar()->addPermanentWidget(mBusy);
    mBusy->hide();
    createMenus();

    QSettings settings;
    resize(1280, 800);
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    // First start (no saved layout): the docks take the widths their contents need, once the
    // window has its size — the genes and preview column 30 % of the window (400 to 640 px), and
    // the Channels dock the open clip's joint names (up to 30 % of the window), on every new
    // project until the designer sizes it. A saved layout is the designer's and is left alone.
    if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray())) {
        auto fitted = std::make_shared<int>(-1); // the Channels dock's width as last fitted
        auto fit = [this, channelDock, geneDock, fitted] {
            if (*fitted >= 0 && channelDock->width() != *fitted)
                return; // the designer has sized it
            const int frame = std::max(0, channelDock->width() - mChannels->width());
            const int channels = std::min(mChannels->contentWidth() + frame, width() * 3 / 10);
            if (*fitted < 0)
                resizeDocks({channelDock, geneDock}, {channels, std::clamp(width() * 3 / 10, 400, 640)}, Qt::Horizontal);
            else
                resizeDocks({channelDock}, {channels}, Qt::Horizontal);
            layout()->activate(); // the width it got, which the constraints may have changed
            *fitted = channelDock->width();
        };
        connect(mDocument, &Document::projectReset, this, [this, fit] { QTimer::singleShot(0, this, fit); });
    }
    updateRecentMenu();

    // Autosaves every minute. MOTIONEVO_AUTOSAVE_SECONDS (a whole number > 0) shortens the
    // interval for tests that kill the process and recover (tests/ui/test_recovery.cpp); it is
    // read once here and is not a user option.
    bool intervalSet = false;
    const int autosaveSeconds = qEnvironmentVariableIntValue("MOTIONEVO_AUTOSAVE_SECONDS", &intervalSet);
    auto* timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &MainWindow::autosave);
    timer->start((intervalSet && autosaveSeconds > 0 ? autosaveSeconds : 60) * 1000);
    updateTitle();
}

MainWindow::~MainWindow()
{
    // The document is a child, destroyed after this window's own members: its undo stack says
    // "clean changed" as it goes, which must not reach a half-destroyed window (found by UBSan).
    mDocument->disconnect(this);
}

QString MainWindow::autosavePath()
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return QDir(dir).filePath(QStringLiteral("autosave.motionevo"));
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newProject = file->addAction(tr("&New Project from Motion…"), this, [this] { chooseAndOpen(true); });
    newProject->setShortcut(QKeySequence::New);
    newProject->setToolTip(tr("Read a BVH, FBX, glTF or Collada clip and start a search space for it"));
    QAction* open = file->addAction(tr("&Open…"), this, [this] { chooseAndOpen(false); });
    open->setShortcut(QKeySequence::Open);
    mRecentMenu = file->addMenu(tr("Open &Recent"));
    file->addAction(tr("&Import Motion…"), this, &MainWindow::importMotion)->setToolTip(tr("Replace this project's clip with another take of the same skeleton, keeping the search space"));
    file->addSeparator();
    QAction* saveAction = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAction->setShortcut(QKeySequence::Save);
    QAction* saveAsAction = file->addAction(tr("Save &As…"), this, [this] { saveAs(); });
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = mDocument->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = mDocument->undoStack()->createRedoAction(this, tr("&Redo"));
    // Exactly these two: QKeySequence::Redo is Ctrl+Shift+Z on Linux, and listing a key twice
    // makes it an "ambiguous shortcut" that does nothing.
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* deformers = menuBar()->addMenu(tr("&Deformers"));
    QAction* lattice = deformers->addAction(tr("Add &Lattice on Selected Channels…"), this, &MainWindow::addLattice);
    lattice->setShortcut(QKeySequence(QStringLiteral("Ctrl+L")));
    deformers->addAction(tr("Add &Scale/Offset Genes on Selected Channels"), this, &MainWindow::addScaleOffset)
        ->setToolTip(tr("A scale and an offset gene for each selected channel, made at once"));
    deformers->addAction(tr("Add &Blueprint Genotype on Selected Joints"), this, &MainWindow::addDisplacement)
        ->setToolTip(tr("A smooth displacement of every rotation of the selected channels' joints, its Fourier "
                        "coefficients bound to genes in degrees, made at once"));
    deformers->addSeparator();
    QAction* bindValue = deformers->addAction(tr("&Bind Selected Point's Value to a Gene…"), this, [this] { bindSelectedPoint(false); });
    bindValue->setShortcut(QKeySequence(QStringLiteral("Ctrl+B")));
    deformers->addAction(tr("Bind Selected Point's &Column Time to a Gene…"), this, [this] { bindSelectedPoint(true); });
    deformers->addAction(tr("Bind &Any Attribute to a Gene…"), this, &MainWindow::bindAttribute);
    deformers->addAction(tr("&Pin Current Pose of Selected Channels"), this, &MainWindow::pinCurrentPose)
        ->setToolTip(tr("Every child of the displacement deformers on these channels will meet this pose at this frame"));

    // The designer's commands: enabled while the population view is shown.
    QMenu* population = menuBar()->addMenu(tr("&Population"));
    population->addActions(mPopulation->viewActions());
    file->insertSeparator(quit);
    for (QAction* a : mPopulation->viewActions())
        if (a->text().startsWith(tr("Export")))
            file->insertAction(quit, a);
    file->insertSeparator(quit);

    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    auto* views = new QActionGroup(this);
    mEditorAction = viewMenu->addAction(tr("&Editor"), this, [this] { setView(View::Editor); });
    // Ctrl+1 and Ctrl+2, not F2: F2 renames in lists and tables (the library, the genes).
    mEditorAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_1));
    mPopulationAction = viewMenu->addAction(tr("&Population"), this, [this] { setView(View::Population); });
    mPopulationAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_2));
    for (QAction* a : {mEditorAction, mPopulationAction}) {
        a->setCheckable(true);
        views->addAction(a);
    }
    mEditorAction->setChecked(true);

    QMenu* playback = menuBar()->addMenu(tr("&Playback"));
    QAction* play = playback->addAction(tr("&Play / Pause"), mPlayback, &PlaybackController::toggle);
    mPlayAction = play;
    play->setShortcut(QKeySequence(Qt::Key_Space));
    play->setShortcutContext(Qt::ApplicationShortcut); // also while the 3D view has focus
    playback->addAction(tr("&Rewind"), this, [this] { mPlayback->setFrame(0); })->setShortcut(QKeySequence(Qt::ShiftModifier | Qt::Key_Home));
    QAction* follow = playback->addAction(tr("&Follow the Root"), this, [this](bool on) {
        mScene->setFollowRoot(on);
        mScene->frameAll();
    });
    follow->setCheckable(true);
    follow->setChecked(mScene->followRoot());
    follow->setToolTip(tr("The preview's camera follows the character's hips over the ground"));
    playback->addAction(tr("F&rame the Character"), this, [this] { mScene->frameAll(); })
        ->setToolTip(tr("F or Home in the preview"));

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName(QStringLiteral("main"));
    tools->addAction(open);
    tools->addAction(saveAction);
    // Undo and Redo say what they undo ("Undo Move p2_1 of …"): in the menu that is useful, in
    // the toolbar it would move every button after them. There they keep a fixed label and say
    // the rest in the tooltip.
    for (auto [full, label] : {std::pair{undo, tr("Undo")}, std::pair{redo, tr("Redo")}}) {
        auto* fixed = new QAction(label, tools);
        connect(fixed, &QAction::triggered, full, &QAction::trigger);
        auto follow = [fixed, full = full] {
            fixed->setEnabled(full->isEnabled());
            fixed->setToolTip(full->toolTip()); // the text without its mnemonic
        };
        connect(full, &QAction::changed, fixed, follow);
        follow();
        tools->addAction(fixed);
    }
    tools->addAction(lattice);
    tools->addAction(play);
    tools->addSeparator();
    tools->addAction(mEditorAction);
    tools->addAction(mPopulationAction);
}

void MainWindow::setView(View view)
{
    if (view == this->view() && mViewShown)
        return;
    mViewShown = true;
    // The editor's docks belong to the editor: the population view has docks of its own and
    // needs the room. Which of them the user had closed is remembered across the switch.
    // isHidden(), not isVisible(): before the window is shown every dock is invisible, while one
    // the designer closed (or restoreState() put back closed) is hidden.
    if (view == View::Population) {
        mEditorDocksVisible.clear();
        for (QDockWidget* dock : mEditorDocks) {
            if (!dock->isHidden())
                mEditorDocksVisible << dock;
            dock->hide();
        }
    } else {
        for (QDockWidget* dock : mEditorDocksVisible)
            dock->show();
        mEditorDocksVisible.clear();
    }
    mViews->setCurrentIndex(view == View::Editor ? 0 : 1);
    (view == View::Editor ? mEditorAction : mPopulationAction)->setChecked(true);
    // In the grid Space picks the individual under the keyboard: playback moves to P there.
    mPlayAction->setShortcut(view == View::Editor ? QKeySequence(Qt::Key_Space) : QKeySequence(Qt::Key_P));
}

MainWindow::View MainWindow::view() const
{
    return mViews->currentIndex() == 0 ? View::Editor : View::Population;
}

void MainWindow::updatePreviewCharacters()
{
    Clip clip = mDocument->input();
    if (mDocument->previewMotion().frameCount() == clip.motion.frameCount())
        clip.motion = mDocument->previewMotion();
    CharacterInstance character;
    character.skeleton = &mDocument->input().skeleton;
    character.poses = std::make_shared<Poses>(computePoses(clip, true));
    mScene->setCharacters({character});
    mScene->setTime(mPlayback->frame());
}

void MainWindow::captureWindow(std::function<void(QImage)> done)
{
    // Each visible 3D view renders its own picture; they are painted over the window's grab.
    auto paste = [this](QImage& window, QWidget* w, const QImage& view) {
        if (view.isNull() || !w->isVisible())
            return;
        QPainter painter(&window);
        const QPoint at = w->mapTo(this, QPoint(0, 0)) * window.devicePixelRatio();
        painter.drawImage(QRect(at, w->size() * window.devicePixelRatio()), view);
    };
    // Only visible views render (Qt3D draws nothing for a hidden window), so only they are asked.
    auto withGrid = [this, done, paste](QImage preview) {
        QImage window = grab().toImage();
        paste(window, mScene->widget(), preview);
        TileView* grid = mPopulation->tiles();
        if (grid->isVisible())
            paste(window, grid, grid->grabFramebuffer());
        done(window);
    };
    if (mScene->widget()->isVisible())
        mScene->captureImage(withGrid);
    else
        withGrid(QImage());
}

void MainWindow::showError(const QString& title, const QString& message)
{
    mStatus->setText(message);
    QMessageBox::warning(this, title, message);
}

void MainWindow::importMotion()
{
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Motion"), settings.value(QStringLiteral("lastFolder")).toString(),
                                                      tr("Motion files (*.bvh *.fbx *.glb *.gltf *.dae)"));
    if (path.isEmpty())
        return;
    QString take;
    auto all = Document::loadTakes(path);
    if (all && all.value().size() > 1) {
        std::vector<int> frames;
        for (const Document::Loaded& l : all.value())
            frames.push_back(l.project.input.motion.frameCount());
        const int chosen = askTake(path, all.value().front().takes, frames);
        if (chosen < 0)
            return;
        take = QString::number(chosen);
    }
    if (Status s = mDocument->importMotion(path, take); !s)
        showError(tr("Cannot import"), s.error().toString());
}

int MainWindow::askTake(const QString& path, const QStringList& takes, const std::vector<int>& frameCounts)
{
    std::vector<TakeChoice> choices;
    for (qsizetype t = 0; t < takes.size(); ++t)
        choices.push_back({takes[t], size_t(t) < frameCounts.size() ? frameCounts[size_t(t)] : 0});
    QSettings settings;
    const QString last = settings.value(QStringLiteral("lastTake")).toString();
    const int chosen = mChooseTake ? mChooseTake(path, choices)
                                   : chooseTake(this, path, choices, int(std::max<qsizetype>(0, takes.indexOf(last))));
    if (chosen >= 0 && chosen < int(takes.size()))
        settings.setValue(QStringLiteral("lastTake"), takes[chosen]);
    return chosen >= 0 && chosen < int(takes.size()) ? chosen : -1;
}

void MainWindow::openFileInBackground(const QString& path)
{
    const int ticket = ++mLoadTicket;
    if (mLoadCancel)
        *mLoadCancel = true; // superseded
    mLoadCancel = std::make_shared<std::atomic<bool>>(false);
    mStatus->setText(tr("Reading %1…").arg(path));
    mBusy->show();
    // Every take is read (a file with several is small enough), so the picker can show their
    // frame counts and the chosen one needs no second read.
    auto* watcher = new QFutureWatcher<Result<std::vector<Document::Loaded>>>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, ticket, path] {
        watcher->deleteLater();
        if (ticket != mLoadTicket)
            return; // cancelled or superseded: keep what is open
        mBusy->hide();
        auto loaded = watcher->result();
        if (!loaded) {
            showError(tr("Cannot open"), loaded.error().toString());
            return;
        }
        std::vector<Document::Loaded>& takes = loaded.value();
        int chosen = 0;
        if (takes.size() > 1) {
            std::vector<int> frames;
            for (const Document::Loaded& l : takes)
                frames.push_back(l.project.input.motion.frameCount());
            chosen = askTake(path, takes.front().takes, frames);
            if (chosen < 0) {
                mStatus->setText(tr("No take chosen; the open project is unchanged"));
                return;
            }
        }
        mDocument->adopt(std::move(takes[size_t(chosen)]), path);
        afterOpen(path);
    });
    watcher->setFuture(QtConcurrent::run([path, cancel = std::shared_ptr<const std::atomic<bool>>(mLoadCancel)] {
        return Document::loadTakes(path, cancel);
    }));
}

bool MainWindow::openFile(const QString& path, bool quiet, const QString& take)
{
    if (take.isEmpty() && !quiet) {
        auto all = Document::loadTakes(path);
        if (all && all.value().size() > 1) {
            std::vector<int> frames;
            for (const Document::Loaded& l : all.value())
                frames.push_back(l.project.input.motion.frameCount());
            const int chosen = askTake(path, all.value().front().takes, frames);
            if (chosen < 0)
                return false;
            mDocument->adopt(std::move(all.value()[size_t(chosen)]), path);
            afterOpen(path);
            return true;
        }
    }
    if (Status s = mDocument->open(path, take); !s) {
        if (!quiet)
            showError(tr("Cannot open"), s.error().toString());
        else
            mStatus->setText(s.error().toString());
        return false;
    }
    afterOpen(path);
    return true;
}

void MainWindow::afterOpen(const QString& path)
{
    if (!path.startsWith(QLatin1Char(':')))
        addRecent(path);
    // Start on something to look at: the channels of the first deformer.
    const SearchSpace& space = mDocument->space();
    if (!space.deformers.empty()) {
        std::vector<int> channels;
        for (const ChannelRef& ref : deformerChannels(space.deformers.front()))
            if (auto c = resolveChannel(mDocument->input().skeleton, ref))
                channels.push_back(c.value());
        mChannels->selectChannels(channels);
    }
    // Say what body was found: a clip read as "other" gets no foot-based filters, and the
    // designer should know why before breeding.
    const BodyRoles roles = findBodyRoles(mDocument->input());
    const QString body = roles.kind == BodyKind::Other
                             ? tr("no biped or quadruped found (%1)").arg(roles.note)
                             : tr("a %1, up %2, facing %3").arg(bodyKindName(roles.kind), roles.up.name(), roles.forward.name());
    mStatus->setText(tr("Opened %1: %2").arg(path.startsWith(QLatin1Char(':')) ? tr("the bundled sample") : path, body));
}

void MainWindow::chooseAndOpen(bool motionOnly)
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        this, motionOnly ? tr("New Project from Motion") : tr("Open"), settings.value(QStringLiteral("lastFolder")).toString(),
        motionOnly ? tr("Motion files (*.bvh *.fbx *.glb *.gltf *.dae)") : tr(kFilters));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
    openFileInBackground(path);
}

bool MainWindow::save()
{
    if (mDocument->filePath().isEmpty())
        return saveAs();
    if (Status s = mDocument->save(mDocument->filePath()); !s) {
        showError(tr("Cannot save"), s.error().toString());
        return false;
    }
    QFile::remove(autosavePath());
    mStatus->setText(tr("Saved %1").arg(mDocument->filePath()));
    return true;
}

bool MainWindow::saveAs()
{
    QSettings settings;
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), settings.value(QStringLiteral("lastFolder")).toString(),
                                                tr("MotionEvo projects (*.motionevo)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".motionevo");
    settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
    if (Status s = mDocument->save(path); !s) {
        showError(tr("Cannot save"), s.error().toString());
        return false;
    }
    addRecent(path);
    QFile::remove(autosavePath());
    return true;
}

bool MainWindow::maybeSave()
{
    if (!mDocument->isModified())
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this project first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    return answer == QMessageBox::Discard || save();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    mPopulation->saveLayout();
    setView(View::Editor); // the layout is saved with the editor's docks showing
    settings.setValue(QStringLiteral("window/state"), saveState());
    QFile::remove(autosavePath()); // a clean exit: nothing to recover
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile() && maybeSave())
        openFileInBackground(urls.first().toLocalFile());
}

void MainWindow::addRecent(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    settings.setValue(QStringLiteral("recentFiles"), recent.mid(0, kMaxRecent));
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    mRecentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent)
        mRecentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openFileInBackground(path);
        })->setToolTip(path);
    mRecentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle()
{
    const QString name = mDocument->filePath().isEmpty() ? mDocument->input().name : QFileInfo(mDocument->filePath()).fileName();
    setWindowTitle(tr("%1%2 — MotionEvo").arg(name.isEmpty() ? tr("Untitled") : name, mDocument->isModified() ? QStringLiteral(" *") : QString()));
}

std::vector<int> MainWindow::selectedChannelsOrExplain(const QString& action)
{
    const std::vector<int> channels = mChannels->selectedChannels();
    if (channels.empty())
        showError(action, tr("Select one or more channels in the Channels panel first: the deformer works on them together."));
    return channels;
}

void MainWindow::addLattice()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add lattice"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Add Lattice"));
    auto* start = new QSpinBox(&dialog);
    auto* end = new QSpinBox(&dialog);
    start->setRange(0, clip.motion.frameCount() - 2);
    end->setRange(1, clip.motion.frameCount() - 1);
    end->setValue(clip.motion.frameCount() - 1);
    auto* columns = new QSpinBox(&dialog);
    columns->setRange(3, 16);
    columns->setValue(5);
    auto* rows = new QSpinBox(&dialog);
    rows->setRange(2, 16);
    rows->setValue(3);
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("First frame"), start);
    form->addRow(tr("Last frame"), end);
    form->addRow(tr("Columns (time)"), columns);
    form->addRow(tr("Rows (value)"), rows);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (end->value() <= start->value()) {
        showError(tr("Add lattice"), tr("The last frame must come after the first."));
        return;
    }
    std::vector<LatticeChannel> boxes;
    for (int ch : channels)
        boxes.push_back(latticeChannelFor(clip, ch));
    const QString name = tr("lattice%1").arg(mDocument->space().deformers.size() + 1);
    mDocument->addDeformer(LatticeDeformer::create(name, std::move(boxes), start->value(), end->value(), columns->value(), rows->value()),
                           tr("Add %1").arg(name));
}

namespace {
// A deformer name from what it covers ("LeftUpLeg blueprint", "Spine scale/offset 2"): new in
// the space.
QString freeName(const SearchSpace& space, const QString& base)
{
    auto taken = [&](const QString& name) {
        return std::any_of(space.deformers.begin(), space.deformers.end(), [&](const Deformer& d) { return deformerName(d) == name; });
    };
    QString name = base;
    for (int k = 2; taken(name); ++k)
        name = QStringLiteral("%1 %2").arg(base).arg(k);
    return name;
}
} // namespace

void MainWindow::addScaleOffset()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add scale/offset"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    std::vector<ChannelRef> refs;
    for (int ch : channels)
        refs.push_back(channelRefAt(clip.skeleton, ch));
    // Seed 3's genotype: an s gene (%) and an o gene (°) per channel, made at once.
    const QString name = freeName(mDocument->space(), tr("%1 scale/offset").arg(refs.front().joint));
    if (const int genes = addGenotype(tr("Add Scale/Offset"), name, addScaleOffsetGenotype(mDocument->space(), clip, refs, name)); genes > 0)
        mStatus->setText(tr("Added %1: %2 genes (scale in %, offset in °), at the end of the Genes table").arg(name).arg(genes));
}

void MainWindow::addDisplacement()
{
    const std::vector<int> channels = selectedChannelsOrExplain(tr("Add blueprint genotype"));
    if (channels.empty())
        return;
    const Clip& clip = mDocument->input();
    QStringList joints;
    for (int ch : channels) {
        const QString joint = channelRefAt(clip.skeleton, ch).joint;
        if (!joints.contains(joint))
            joints << joint;
    }
    // Seed 2's blueprint: a displacement of every rotation channel of these joints, its Fourier
    // coefficients bound to genes in degrees, made at once.
    const QString name = freeName(mDocument->space(), joints.size() == 1 ? tr("%1 blueprint").arg(joints.front())
                                                                        : tr("%1 + %2 blueprint").arg(joints.front()).arg(joints.size() - 1));
    if (const int genes = addGenotype(tr("Add Blueprint Genotype"), name, addBlueprintGenotype(mDocument->space(), clip, joints, name));
        genes > 0)
        mStatus->setText(tr("Added %1: %2 genes (Fourier coefficients in °) on %3; each channel's curve mutates as one")
                             .arg(name)
                             .arg(genes)
                             .arg(joints.join(QStringLiteral(", "))));
}

int MainWindow::addGenotype(const QString& title, const QString& name, Result<SearchSpace> space)
{
    if (!space) {
        showError(title, space.error().message);
        return 0;
    }
    const int genes = int(space->genes.size() - mDocument->space().genes.size());
    if (Status s = mDocument->setSpace(space.value(), tr("Add %1 with %2 genes").arg(name).arg(genes)); !s) {
        showError(title, s.error().message);
        return 0;
    }
    return genes;
}

void MainWindow::bindSelectedPoint(bool time)
{
    const auto handle = mCurves->selectedHandle();
    if (!handle) {
        showError(tr("Bind gene"), tr("Click a lattice control point in the curve view first."));
        return;
    }
    const auto* lattice = std::get_if<LatticeDeformer>(&mDocument->space().deformers[size_t(handle->deformer)]);
    if (!lattice || handle->column == 0 || handle->column + 1 == lattice->columns) {
        showError(tr("Bind gene"), tr("The first and last columns of a lattice stay put; choose an inner point."));
        return;
    }
    const QString attribute = time ? QStringLiteral("t%1").arg(handle->column) : QStringLiteral("p%1_%2").arg(handle->column).arg(handle->row);
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Bind Gene"), tr("Gene name:"), QLineEdit::Normal,
                                               lattice->name + QLatin1Char('.') + attribute, &ok);
    if (!ok)
        return;
    const double spacing = (lattice->endFrame - lattice->startFrame) / (lattice->columns - 1);
    const qsizetype index = lattice->attributeNames().indexOf(attribute);
    const double value = lattice->attributes[size_t(index)];
    const double reach = time ? 0.45 * spacing : 0.5;
    Gene gene{name.trimmed(), handle->deformer, attribute, value - reach, value + reach, value};
    if (Status s = mDocument->bindGene(gene); !s)
        showError(tr("Cannot bind the gene"), s.error().message);
}

void MainWindow::bindAttribute()
{
    const SearchSpace& space = mDocument->space();
    if (space.deformers.empty()) {
        showError(tr("Bind gene"), tr("Add a deformer first."));
        return;
    }
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Bind Attribute to a Gene"));
    auto* deformer = new QComboBox(&dialog);
    for (const Deformer& d : space.deformers)
        deformer->addItem(QStringLiteral("%1 (%2)").arg(deformerName(d), deformerKind(d)));
    auto* attribute = new QComboBox(&dialog);
    auto* name = new QLineEdit(&dialog);
    auto* minimum = new QDoubleSpinBox(&dialog);
    auto* maximum = new QDoubleSpinBox(&dialog);
    for (QDoubleSpinBox* box : {minimum, maximum}) {
        box->setRange(-1e6, 1e6);
        box->setDecimals(4);
    }
    // Unbound attributes of the chosen deformer, with a range around their value to start from.
    auto fill = [&] {
        attribute->clear();
        const int d = deformer->currentIndex();
        const QStringList names = attributeNames(space.deformers[size_t(d)]);
        for (const QString& a : names)
            if (space.findGene(d, a) < 0)
                attribute->addItem(a);
    };
    auto suggest = [&] {
        const int d = deformer->currentIndex();
        const qsizetype a = attributeNames(space.deformers[size_t(d)]).indexOf(attribute->currentText());
        if (a < 0)
            return;
        const double value = attributeValues(space.deformers[size_t(d)])[size_t(a)];
        const QString text = attribute->currentText();
        const double reach = text.endsWith(QLatin1String(".s")) || text == QLatin1String("scale") ? 0.5
                             : std::holds_alternative<DisplacementDeformer>(space.deformers[size_t(d)]) ? 10.0 : 0.5;
        minimum->setValue(value - reach);
        maximum->setValue(value + reach);
        name->setText(deformerName(space.deformers[size_t(d)]) + QLatin1Char('.') + text);
    };
    connect(deformer, &QComboBox::currentIndexChanged, &dialog, [&] { fill(); suggest(); });
    connect(attribute, &QComboBox::currentIndexChanged, &dialog, suggest);
    fill();
    suggest();
    auto* form = new QFormLayout(&dialog);
    form->addRow(tr("Deformer"), deformer);
    form->addRow(tr("Attribute"), attribute);
    form->addRow(tr("Gene name"), name);
    form->addRow(tr("Minimum"), minimum);
    form->addRow(tr("Maximum"), maximum);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted || attribute->currentText().isEmpty())
        return;
    Gene gene{name->text().trimmed(), deformer->currentIndex(), attribute->currentText(), minimum->value(), maximum->value(), 0.0};
    if (Status s = mDocument->bindGene(gene); !s)
        showError(tr("Cannot bind the gene"), s.error().message);
}

void MainWindow::pinCurrentPose()
{
    const std::vector<int> channels = mChannels->selectedChannels();
    const int frame = int(std::lround(mPlayback->frame()));
    if (Status s = mDocument->pinPose(channels, frame); !s)
        showError(tr("Cannot pin the pose"), s.error().message);
    else
        mStatus->setText(tr("Pinned %1 channel(s) at frame %2").arg(channels.size()).arg(frame));
}

void MainWindow::autosave()
{
    if (!mDocument->isModified())
        return;
    if (Status s = mDocument->saveCopy(autosavePath()); !s)
        mStatus->setText(tr("Autosave failed: %1").arg(s.error().toString()));
}

bool MainWindow::offerRecovery()
{
    const QString path = autosavePath();
    if (!QFile::exists(path))
        return false;
    const auto answer = QMessageBox::question(this, tr("Recover work"),
                                              tr("MotionEvo did not close cleanly last time. Recover the autosaved project from %1?")
                                                  .arg(QFileInfo(path).lastModified().toString()),
                                              QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer != QMessageBox::Yes) {
        QFile::remove(path);
        return false;
    }
    if (!openFile(path))
        return false;
    mDocument->detachFromFile(); // not a file of the user's: Save asks where it goes
    mStatus->setText(tr("Recovered the autosaved project; save it to keep it"));
    return true;
}

} // namespace evo
