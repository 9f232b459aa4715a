#pragma once

#include "libevo/evolve/session.h"
#include "ui/evolutioncontroller.h"
#include "ui/exportjob.h"
#include "ui/render/tileview.h"
#include "ui/timelinebar.h"

#include <QFutureWatcher>
#include <QHash>
#include <QIcon>
#include <QMainWindow>
#include <QTimer>

#include <atomic>
#include <memory>

class QAction;
class QDockWidget;
class QLabel;
class QListWidget;
class QPushButton;

namespace evo {

class Document;
class TileView;
class TimelineBar;
struct Tile;
class FilterPanel;
class GaPanel;
class HistoryPanel;
class InspectorPanel;
class LibraryPanel;
class PlaybackController;

// The designer's view (seed 1 §3, figure 1): the current generation as a grid of characters
// playing in sync, picked by clicking them; Breed (N) makes the next generation in the
// background while the grid keeps playing; docks for the GA settings, the filters, the
// inspector, the history (backstep) and the library. Pro-active control (seed 2): Shift+click
// a joint to switch its mutation off or on, or pin its pose from the context menu.
//
// The evolution itself (session, selection, breeding, backstep, library, masks, pins) is the
// EvolutionController's; this view only shows it and turns input into its calls. What is on
// screen besides — the enlarged individual, the A/B pair, the library motion playing, the
// sketchbook — is view state.
class PopulationView : public QMainWindow {
    Q_OBJECT
public:
    PopulationView(Document* document, PlaybackController* playback, QWidget* parent = nullptr);
    ~PopulationView() override;

    EvolutionController* controller() const { return mController; }
    const EvolutionSession* session() const { return mController->session(); }
    // Individuals of the current generation selected as parents, ascending.
    std::vector<int> selection() const { return mController->selection(); }
    void setSelection(std::vector<int> individuals) { mController->setSelection(std::move(individuals)); }
    void selectAll() { mController->selectAll(); }
    void selectNone() { mController->selectNone(); }
    void invertSelection() { mController->invertSelection(); }
    bool isBreeding() const { return mController->isBreeding(); }
    bool isExporting() const { return mExportWatcher.isRunning(); }
    bool isBusy() const { return isBreeding() || isExporting(); }
    // The grid of tiles (for pictures of the window: QWidget::grab() cannot see its OpenGL).
    TileView* tiles() const { return mTiles; }
    TimelineBar* timeline() const { return mTimeline; }

    // Breeds from the selection and the library entries checked as parents (the first
    // generation when there is none yet); the grid keeps playing meanwhile. cancel() stops it
    // and keeps the current generation (and stops an export between files).
    void breed();
    void cancel();

    // Export (issue 7): the motions a source names, baked, ready to write.
    std::vector<ExportItem> exportItems(ExportRequest::Source source) const;
    // Asks what to export and where (ExportDialog), then exports.
    void exportMotions();
    // Writes the request's files in the background with progress and Cancel. Existing files:
    // `ask` asks whether to replace them or keep them (a Cancel there stops); otherwise they are
    // replaced when `replaceExisting` and kept when not. Refused for an empty source.
    enum class Existing { Ask, Replace, Keep };
    Status startExport(const ExportRequest& request, Existing existing = Existing::Ask);
    // The last export's result (after isExporting() turns false).
    const ExportOutcome& lastExport() const { return mLastExport; }
    // A contact sheet (every 4th frame along the path, labelled) of the selection, or of the
    // whole generation when nothing is selected, saved as PNG; asks where when `path` is empty.
    Status exportContactSheet(QString path = {});
    // The same of every library motion, labelled with its name and origin.
    Status exportLibrarySheet(QString path = {});
    // The view's commands (for the main window's menus), enabled while the view is shown.
    QList<QAction*> viewActions() const { return mViewActions; }
    // Back to the generation the current one was bred from; backstep() to any.
    void back();
    Status backstep(int generation) { return mController->backstep(generation); }

    // Saves each selected individual to the library: `name` for one, "name 1", "name 2", …
    // for several. Refused (nothing saved) for an empty selection or a name already used.
    Status saveSelectionToLibrary(const QString& name);
    Status renameLibraryEntry(const QString& name, const QString& newName);
    Status removeLibraryEntry(const QString& name);
    // Library entries brought back as parents of the next breed.
    void setLibraryParents(const QStringList& names) { mController->setLibraryParents(names); }
    QStringList libraryParents() const { return mController->libraryParents(); }
    // Shows one library motion alone (empty name: back to the grid).
    void playLibraryEntry(const QString& name);
    QString playingLibraryEntry() const { return mPlayingLibrary; }

    // Pro-active control: switches a joint's mutation off or back on; "solo" leaves only this
    // joint mutating (seed 2, figure 2). Undoable. A joint no gene moves is said so.
    void toggleJointMutation(const QString& joint);
    void soloJointMutation(const QString& joint);
    // Pins the pose of `joint` of an individual at the frame on screen (Document::pinJointPose).
    Status pinJoint(int individual, const QString& joint);

    // Double-click: one character alone, large, with the input's ghost and its balance drawn;
    // -1 goes back to the whole grid.
    void enlarge(int individual);
    int enlarged() const { return mFocus; }
    // A/B: two individuals side by side (an empty pair goes back to the grid).
    void compare(int a, int b);
    std::pair<int, int> compared() const { return mCompare; }
    // What the status bar should say about what is on screen now.
    QString statusText() const;
    // Figure 4's sketchbook: every 4th frame of each character overlaid along its path.
    void setSketchbook(bool on);
    bool sketchbook() const;

    // What hovering a character shows: its filter scores and how it was bred.
    QString describe(int individual) const;

    // Remembers the docks' layout for the next start (the main window calls it when it closes:
    // while being destroyed the layout is already gone).
    void saveLayout() const;

    GaPanel* gaPanel() const { return mGa; }
    InspectorPanel* inspectorPanel() const { return mInspector; }
    FilterPanel* filterPanel() const { return mFilters; }
    HistoryPanel* historyPanel() const { return mHistory; }
    LibraryPanel* libraryPanel() const { return mLibrary; }

signals:
    // `message` says what is happening (busy) or what is on screen now (not busy).
    void busyChanged(bool busy, const QString& message);
    void progress(int done, int total);
    // "Open in Editor": the main window shows this individual's curves (its genome previewed).
    void openInEditorRequested(int individual);

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void createDocks();
    void createActions();
    // Everything on screen from the controller; poses are recomputed only when the
    // generation's genomes (or the search space) changed.
    void refresh(bool force);
    void updateCharacters();
    void updateInfo();
    void updateInspector();
    void showStatus();
    void onBreedFinished(const BreedReport& report);
    // The tiles from the poses (geometry: after a new generation, the sketchbook, a mask), and
    // their marks alone (the selection, the keyboard's individual).
    void rebuildTiles();
    void updateMarks();
    unsigned marksOf(int individual) const;
    // The individual the overlays and the timeline's marks are about: the enlarged one, the
    // first of an A/B pair, else the keyboard's; -1 for none.
    int analysedIndividual() const;
    // Starts judging it in the background (filter report: ZMP, support, contacts, failing frames).
    void analyse();
    void applyAnalysis();
    void showTiles();
    QIcon thumbnail(int generation);
    QIcon libraryThumbnail(int entry);
    void onClicked(int tile, Qt::KeyboardModifiers modifiers);
    void onContextMenu(int tile, const QPoint& globalPos);
    void stepCurrent(int delta);
    void syncList();
    void warn(const QString& message);
    QString projectName() const;
    Status writeSheet(std::vector<ExportItem> items, QString path, const QString& suggestion, bool library);

    Document* mDocument;
    PlaybackController* mPlayback;
    EvolutionController* mController;
    TileView* mTiles = nullptr;
    GaPanel* mGa = nullptr;
    FilterPanel* mFilters = nullptr;
    InspectorPanel* mInspector = nullptr;
    HistoryPanel* mHistory = nullptr;
    LibraryPanel* mLibrary = nullptr;
    QListWidget* mList = nullptr;
    QPushButton* mBreed = nullptr;
    QPushButton* mBack = nullptr;
    QLabel* mInfo = nullptr;
    TimelineBar* mTimeline = nullptr;
    QAction* mSketchAction = nullptr;
    QList<QAction*> mViewActions; // shortcuts live only while the view is shown
    QList<QDockWidget*> mFloatingDocks; // hidden with the view

    int mFocus = -1;
    std::pair<int, int> mCompare{-1, -1};
    QString mPlayingLibrary;
    QString mLastReport; // what the last breed did, until what is shown changes
    std::vector<Genome> mShownGenomes; // the genomes mPoses were computed for
    int mShownGeneration = -1;
    std::vector<std::shared_ptr<const Poses>> mPoses;     // every frame as the clip moves
    std::vector<std::shared_ptr<const Poses>> mGridPoses; // walking in place, unless sketching
    std::vector<double> mSpeeds; // per individual: the input's frame time / its own (its tempo)
    std::shared_ptr<const Poses> mLibraryPoses;
    std::shared_ptr<const Poses> mInputPoses; // the ghost: the input, in place
    bool mSketchbook = false;
    TileCamera mCameraBeforeSketch; // restored when the sketchbook is switched off
    // The analysed individual's filter report, made in the background.
    struct Analysis {
        int individual = -1;
        int generation = -1;
        TileOverlay overlay;                  // in the grid's in-place scene units
        std::vector<TimelineMark> marks;      // in view frames
    };
    QFutureWatcher<Analysis> mAnalysisWatcher;
    Analysis mAnalysis;
    int mAnalysisWanted = -1;
    QHash<QByteArray, QIcon> mThumbnails;
    bool mLayoutRestored = false; // the docks' layout came from the settings, or was set once
    bool mPlayedOnce = false;     // playback started with the first breed

    QFutureWatcher<ExportOutcome> mExportWatcher;
    ExportOutcome mLastExport;
    std::shared_ptr<std::atomic<bool>> mExportCancel;
};

} // namespace evo
