#pragma once

#include "libevo/motion/motion.h"

#include <QDialog>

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
    QString extension = QStringLiteral("bvh"); // bvh, fbx, glb, gltf or dae
    // Tokens: {project} (the project's file name without extension), {generation}, {index}
    // (the individual's place in its generation, or the entry's in the library), {name} (the
    // library entry's name; for individuals "g<generation>-<index>").
    QString pattern = QStringLiteral("{project}_g{generation}_{index}");
};

// One motion to write.
struct ExportItem {
    QString name;
    int generation = -1; // -1 for a library entry
    int index = 0;
    Clip clip;
};

// The file name (no folder) for an item: the pattern with its tokens replaced, characters no
// file system takes (/ \ : * ? " < > | and control characters) replaced by '_', and the
// extension added. An empty result becomes "motion".
QString exportFileName(const QString& pattern, const QString& project, const ExportItem& item, const QString& extension);

// File names for all items, made unique (a clash gets " 2", " 3", … before the extension).
QStringList exportFileNames(const QString& pattern, const QString& project, const std::vector<ExportItem>& items,
                            const QString& extension);

// Asks what to export (with how many motions each source has; empty sources are disabled),
// where, in which format and under which names, with a preview of the first file name. The
// last choices are remembered.
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(int selected, int library, int generation, const QString& project, QWidget* parent = nullptr);
    ExportRequest request() const;

private:
    void updatePreview();

    QString mProject;
    QRadioButton* mSelection;
    QRadioButton* mLibrary;
    QRadioButton* mGeneration;
    QLineEdit* mFolder;
    QComboBox* mFormat;
    QLineEdit* mPattern;
    QLabel* mPreview;
};

} // namespace evo
