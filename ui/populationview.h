#pragma once

#include "libevo/evolve/session.h"
#include "ui/exportjob.h"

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
class QSlider;

namespace evo {

class CharacterScene;
struct CharacterInstance;
struct SceneHit;
class Document;
class FilterPanel;
class GaPanel;
class HistoryPanel;
class LibraryPanel;
class PlaybackController;

// The designer's view (seed 1 §3, figure 1): the current generation as a grid of characters
// playing in sync, picked by clicking them; Breed (N) makes the next generation in the
// background while the grid keeps playing; docks for the GA settings, the filters, the
// history tree (backstep) and the library. Pro-active control (seed 2): Shift+click a joint to
// switch its mutation off or on, or pin its pose from the context menu.
//
// Everything the designer changes — a breed, a backstep, a library edit, a setting — goes into
// the document's project as one undo step (Document::setEvolution); undo and redo come back
// through Document::evolutionChanged and the session is rebuilt from the project, so what is on
// screen is always what Save writes. The selection, the enlarged character and the sketchbook
// toggle are view state.
class PopulationView : public QMainWindow {
    Q_OBJECT
public:
    PopulationView(Document* document, PlaybackController* playback, QWidget* parent = nullptr);
    ~PopulationView() override;

    const EvolutionSession* session() const { return mSession.get(); }
    // Individuals of the current generation selected as parents, ascending.
    std::vector<int> selection() const { return mSelected; }
    void setSelection(std::vector<int> individuals);
    void selectAll();
    void selectNone();
    void invertSelection();
    bool isBreeding() const { return mWatcher.isRunning(); }
    bool isExporting() const { return mExportWatcher.isRunning(); }
    bool isBusy() const { return isBreeding() || isExporting(); }
    // The grid's 3D view, for pictures of the window (QWidget::grab() cannot see it).
    CharacterScene* scene() const { return mScene.get(); }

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
    // The view's commands (for the main window's menus), enabled while the view is shown.
    QList<QAction*> viewActions() const { return mViewActions; }
    // Back to the generation the current one was bred from; backstep() to any.
    void back();
    Status backstep(int generation);

    // Saves each selected individual to the library: `name` for one, "name 1", "name 2", …
    // for several. Refused (nothing saved) for an empty selection or a name already used.
    Status saveSelectionToLibrary(const QString& name);
    Status renameLibraryEntry(const QString& name, const QString& newName);
    Status removeLibraryEntry(const QString& name);
    // Library entries brought back as parents of the next breed.
    void setLibraryParents(const QStringList& names);
    QStringList libraryParents() const;
    // Shows one library motion alone (empty name: back to the grid).
    void playLibraryEntry(const QString& name);
    QString playingLibraryEntry() const { return mPlayingLibrary; }

    // Pro-active control: switches a joint's mutation off or back on; "solo" leaves only this
    // joint mutating (seed 2, figure 2); thawAll switches every joint back on. Undoable.
    void toggleJointMutation(const QString& joint);
    void soloJointMutation(const QString& joint);
    // Pins the pose of `joint` of an individual at the frame on screen (Document::pinJointPose).
    Status pinJoint(int individual, const QString& joint);

    // Double-click: one character fills the view; -1 goes back to the whole grid.
    void enlarge(int individual);
    int enlarged() const { return mFocus; }
    // Figure 4's sketchbook: every 4th frame of each character overlaid along its path.
    void setSketchbook(bool on);
    bool sketchbook() const;

    // What hovering a character shows: its filter scores and how it was bred.
    QString describe(int individual) const;

    // Remembers the docks' layout for the next start (the main window calls it when it closes:
    // while being destroyed the layout is already gone).
    void saveLayout() const;

    GaPanel* gaPanel() const { return mGa; }
    FilterPanel* filterPanel() const { return mFilters; }
    HistoryPanel* historyPanel() const { return mHistory; }
    LibraryPanel* libraryPanel() const { return mLibrary; }

signals:
    void busyChanged(bool busy, const QString& message);
    void progress(int done, int total);

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    // The input clip with another motion in it (a phenotype, a library motion).
    static Clip clipWith(const Clip& input, Motion motion);
    void createDocks();
    void createActions();
    // Rebuilds the session from the document's project (after open, undo, redo or a change of
    // the search space).
    void reloadSession();
    // Writes the session into the project as one undo step.
    void commitSession(const QString& text, int mergeId = -1);
    // Everything on screen from the session; poses are recomputed only when the generation's
    // genomes (or the search space) changed.
    void refresh(bool force);
    void updateCharacters();
    void updateInfo();
    std::vector<CharacterInstance> gridCharacters() const;
    QIcon thumbnail(int generation);
    void onClicked(const SceneHit& hit, Qt::KeyboardModifiers modifiers);
    void onContextMenu(const SceneHit& hit, const QPoint& globalPos);
    void toggleSelected(int individual);
    void syncList();
    void setFrozen(QStringList joints, const QString& text);
    void warn(const QString& message);
    QString projectName() const;

    Document* mDocument;
    PlaybackController* mPlayback;
    std::shared_ptr<EvolutionSession> mSession;
    BodyFrame mBody; // the input clip's body (bodyFrame(clip)), measured when the session loads
    FilterSettings mDefaultFilters;
    QString mSessionProblem;     // why the saved history could not be used, if it could not
    QString mSessionNote;        // what opening the saved session changed (openSession's warnings)
    std::unique_ptr<CharacterScene> mScene;
    GaPanel* mGa = nullptr;
    FilterPanel* mFilters = nullptr;
    HistoryPanel* mHistory = nullptr;
    LibraryPanel* mLibrary = nullptr;
    QListWidget* mList = nullptr;
    QPushButton* mBreed = nullptr;
    QPushButton* mBack = nullptr;
    QLabel* mInfo = nullptr;
    QSlider* mTimeline = nullptr;
    QAction* mSketchAction = nullptr;
    QList<QAction*> mViewActions; // shortcuts live only while the view is shown
    QList<QDockWidget*> mFloatingDocks; // hidden with the view

    std::vector<int> mSelected;
    int mFocus = -1;
    QString mPlayingLibrary;
    std::vector<Genome> mShownGenomes; // the genomes mPoses were computed for
    int mShownGeneration = -1;
    std::vector<std::shared_ptr<const Poses>> mPoses;     // every frame as the clip moves
    std::vector<std::shared_ptr<const Poses>> mGridPoses; // walking in place, unless sketching
    std::vector<double> mSpeeds; // per individual: the input's frame time / its own (its tempo)
    std::shared_ptr<const Poses> mLibraryPoses;
    QHash<QByteArray, QIcon> mThumbnails;
    bool mApplying = false;      // our own setEvolution(): the session already has it
    bool mLayoutRestored = false; // the docks' layout came from the settings, or was set once
    bool mStale = false;         // the search space changed while hidden
    QTimer mSpaceTimer;          // coalesces search-space edits (a drag) into one reload

    struct Outcome {
        std::optional<Generation> generation;
        QString error;
        EvolutionSession::Job job; // with its generator advanced by the breeding
    };
    QFutureWatcher<Outcome> mWatcher;
    QFutureWatcher<ExportOutcome> mExportWatcher;
    ExportOutcome mLastExport;
    std::shared_ptr<std::atomic<bool>> mCancel;
};

} // namespace evo
