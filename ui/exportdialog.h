#pragma once

#include "libevo/motion/motion.h"

#include <QDialog>

#include <functional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QRadioButton;

namespace evo {

// What the designer exports from the population view, and how files are named.
struct ExportRequest {
    enum class Source { Selection, Library, Generation };
    Source source = Source::Selection;
    QString folder;
    QString extension = QStringLiteral("bvh"); // a writable format's key (writableFormatKeys()), also the files' extension
    // Tokens: {project} (the project's file name without extension), {generation}, {index}
    // (the individual's place in its generation, or the entry's in the library), {name} (the
    // library entry's name; for individuals "g<generation>-<index>").
    QString pattern = QStringLiteral("{project}_g{generation}_{index}");
    // Spaces in names are kept only when asked: by default they become '_' like the
    // characters no file system takes.
    bool keepSpaces = false;
    // An engine profile ("blender", "unity", "unreal", "maya"; libevo/io/exportprofile.h):
    // units, axes and root motion for that engine. Empty: the numbers as they are.
    QString profile;
    // A motion file whose skeleton every motion is written on (retargeted by body role before
    // the profile; libevo/motion/retarget.h). Empty: the input's own skeleton.
    QString targetSkeleton;
};

// One motion to write.
struct ExportItem {
    QString name;
    int generation = -1; // -1 for a library entry
    int index = 0;
    Clip clip;
};

// The file name (no folder) for an item: the pattern with its tokens replaced, leading and
// trailing spaces removed, characters no file system takes (/ \ : * ? " < > | and control
// characters) replaced by '_', and spaces too unless `keepSpaces`; leading dots are dropped
// and the extension added. An empty result becomes "motion".
QString exportFileName(const QString& pattern, const QString& project, const ExportItem& item, const QString& extension,
                       bool keepSpaces = false);

// File names for all items, made unique case-insensitively (a clash gets "_2", "_3", … before
// the extension; " 2", " 3" when `keepSpaces`).
QStringList exportFileNames(const QString& pattern, const QString& project, const std::vector<ExportItem>& items,
                            const QString& extension, bool keepSpaces = false);

// Asks what to export (with how many motions each source has; empty sources are disabled),
// where, in which format and under which names (spaces kept or not), with a preview of the
// real first file name of the chosen source. The last choices are remembered.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    // The first item a source would export, without its clip (name, generation, index: what
    // the file name is made of). Asked only for sources with motions.
    using FirstItem = std::function<ExportItem(ExportRequest::Source)>;
    ExportDialog(int selected, int library, int generation, const QString& project, FirstItem firstItem,
                 QWidget* parent = nullptr);
    // Without the first items: the preview shows a made-up example. Kept for callers not yet
    // passing them.
    ExportDialog(int selected, int library, int generation, const QString& project, QWidget* parent = nullptr);
    ExportRequest request() const;
    // The preview line as shown: "First file: walk_g8_0.fbx (and 24 more)".
    QString preview() const;

private:
    void updatePreview();
    QComboBox* mProfile = nullptr;
    QLineEdit* mTarget = nullptr; // ExportRequest::targetSkeleton

    QString mProject;
    FirstItem mFirstItem;
    int mCounts[3] = {0, 0, 0}; // selection, library, generation
    QCheckBox* mKeepSpaces;
    QRadioButton* mSelection;
    QRadioButton* mLibrary;
    QRadioButton* mGeneration;
    QLineEdit* mFolder;
    QComboBox* mFormat;
    QLineEdit* mPattern;
    QLabel* mPreview;
};

} // namespace evo
