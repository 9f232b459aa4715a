#pragma once

#include "libevo/deform/searchspace.h"
#include "ui/document.h"

#include <QMainWindow>
#include <QStringList>

#include <atomic>
#include <functional>
#include <vector>
#include <memory>

class QAction;
class QDockWidget;
class QImage;
class QLabel;
class QMenu;
class QStackedWidget;

namespace evo {

class CharacterScene;
class PlaybackController;
class ChannelTree;
class CurveView;
class Document;
class GenePanel;
class PopulationView;
class StatusLine;
struct TakeChoice;

// The main window: the editor view (channel tree, curve view with lattices, gene table) around
// one Document. Menus and shortcuts for files, undo and deformers; remembered layout, recent
// files and folders; drag and drop; a prompt before losing changes; an autosave every minute
// that a crashed session offers to recover on the next start.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a project or a motion file (a starter search space); errors are shown in a dialog
    // unless `quiet`, and what was open stays. Returns whether it opened.
    // `take` names one of several animations of a motion file (a name or a 0-based index in
    // digits). Empty: with several, the take picker asks (unless `quiet`: then the first).
    bool openFile(const QString& path, bool quiet = false, const QString& take = {});
    // The same without blocking the window: the file is read on another thread while the
    // status bar shows progress and a Cancel button (cancelling keeps what was open).
    void openFileInBackground(const QString& path);
    // Answers "which take?" for a motion file with several (Open, New Project from Motion,
    // Import Motion): an index into `takes`, or -1 to cancel. Default: the take picker dialog
    // (takedialog.h), the last take chosen selected. Tests set one that answers directly.
    using TakeChooser = std::function<int(const QString& path, const std::vector<TakeChoice>& takes)>;
    void setTakeChooser(TakeChooser chooser) { mChooseTake = std::move(chooser); }
    Document* document() const { return mDocument; }
    CurveView* curveView() const { return mCurves; }
    ChannelTree* channelTree() const { return mChannels; }
    GenePanel* genePanel() const { return mGenes; }
    PopulationView* populationView() const { return mPopulation; }
    PlaybackController* playback() const { return mPlayback; }
    // The editor's 3D preview (follows the root by default: Playback > Follow the Root).
    CharacterScene* previewScene() const { return mScene.get(); }
    // The status bar's text: messages that time out over the state that stays (statusline.h).
    StatusLine* statusLine() const { return mStatus; }

    enum class View { Editor, Population };
    void setView(View view);
    View view() const;

    // A picture of the whole window with the 3D preview in it (QWidget::grab() cannot see a
    // Qt3D window), passed to `done` once the preview has rendered.
    void captureWindow(std::function<void(QImage)> done);

    // Offers the autosave of a session that did not close cleanly; true when it was restored.
    bool offerRecovery();
    static QString autosavePath();

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createMenus();
    bool maybeSave();
    bool save();
    bool saveAs();
    void chooseAndOpen(bool motionOnly);
    void addRecent(const QString& path);
    void updateRecentMenu();
    void updateTitle();
    // The selected channels, or an explanation in a dialog (and none) when there are none.
    std::vector<int> selectedChannelsOrExplain(const QString& action);
    void addLattice();
    void addScaleOffset();
    void addDisplacement();
    void addMirrorGene();
    // Puts a space with a genotype built in one step (its deformer and genes) into the document
    // as one undo step; the genes added, or 0 after showing why not.
    int addGenotype(const QString& title, const QString& name, Result<SearchSpace> space);
    void bindSelectedPoint(bool time);
    void bindAttribute();
    // The Bind Gene dialog on this attribute (empty: chosen in the dialog), then one undo step.
    void bindGeneWithDialog(int deformer, const QString& attribute);
    void pinCurrentPose();
    void makeLoop();
    void mirrorClip();
    void autosave();
    void showError(const QString& title, const QString& message);
    void updatePreviewCharacters();
    void afterOpen(const QString& path);
    // The take to use of `takes` (several): the chooser's answer, remembered; -1 when cancelled.
    int askTake(const QString& path, const std::vector<Document::Loaded>& loaded); // the chosen take's index, -1: cancelled
    void importMotion();

    Document* mDocument;
    CurveView* mCurves;
    ChannelTree* mChannels;
    GenePanel* mGenes;
    PopulationView* mPopulation = nullptr;
    QStackedWidget* mViews = nullptr;
    QList<QDockWidget*> mEditorDocks;
    QList<QDockWidget*> mEditorDocksVisible; // shown when the editor was left
    bool mViewShown = false;
    QAction* mEditorAction = nullptr;
    QAction* mPlayAction = nullptr;
    class DeformerOutliner* mOutliner = nullptr; // Space in the editor, P in the population view
    QAction* mPopulationAction = nullptr;
    std::unique_ptr<CharacterScene> mScene;
    TakeChooser mChooseTake;
    QLabel* mFrameLabel = nullptr; // the preview's current frame
    PlaybackController* mPlayback = nullptr;
    QMenu* mRecentMenu = nullptr;
    StatusLine* mStatus = nullptr;
    QWidget* mBusy = nullptr;   // progress bar + Cancel while a file is read
    int mLoadTicket = 0;        // a newer request or Cancel makes older results stale
    std::shared_ptr<std::atomic<bool>> mLoadCancel; // and ends the read in progress, if it can
};

} // namespace evo
