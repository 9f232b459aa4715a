#include "ui/mainwindow.h"

#include "ui/channeltree.h"
#include "ui/curveview.h"
#include "ui/deformeroutliner.h"
#include "ui/document.h"
#include "ui/genepanel.h"
#include "ui/populationview.h"
#include "ui/statusline.h"
#include "ui/render/characterscene.h"
#include "ui/render/playback.h"
#include "ui/render/tileview.h"

#include <QActionGroup>
#include <QDockWidget>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>

namespace evo {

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
    connect(mChannels, &ChannelTree::channelStatesChanged, this, [this] {
        mCurves->setChannelStates(mChannels->hiddenChannels(), mChannels->soloChannels(), mChannels->lockedChannels());
    });
    connect(mCurves, &CurveView::editRefused, this, [this](const QString& why) { mStatus->setText(why); });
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
        mStatus->setState(QString());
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

    // The clip itself: one undo step each, the search space carried along.
    QMenu* clipMenu = menuBar()->addMenu(tr("&Clip"));
    clipMenu->addAction(tr("Make &Loop"), this, &MainWindow::makeLoop)
        ->setToolTip(tr("Keep the best cycle of at least 0.8 s and close it, so the clip plays on without a jump; "
                        "the body keeps travelling and turning"));
    clipMenu->addAction(tr("&Mirror Left and Right"), this, &MainWindow::mirrorClip)
        ->setToolTip(tr("Mirror the clip across the body's middle: the left side does what the right side did"));

    QMenu* deformers = menuBar()->addMenu(tr("&Deformers"));
    QAction* lattice = deformers->addAction(tr("Add &Lattice on Selected Channels…"), this, &MainWindow::addLattice);
    lattice->setShortcut(QKeySequence(QStringLiteral("Ctrl+L")));
    deformers->addAction(tr("Add &Scale/Offset Genes on Selected Channels"), this, &MainWindow::addScaleOffset)
        ->setToolTip(tr("A scale and an offset gene for each selected channel, made at once"));
    deformers->addAction(tr("Add &Blueprint Genotype on Selected Joints"), this, &MainWindow::addDisplacement)
        ->setToolTip(tr("A smooth displacement of every rotation of the selected channels' joints, its Fourier "
                        "coefficients bound to genes in degrees, made at once"));
    deformers->addAction(tr("Add &Mirror Gene"), this, &MainWindow::addMirrorGene)
        ->setToolTip(tr("A gene that swaps left and right (0 as it is, 1 mirrored): children walk on either foot"));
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

} // namespace evo
