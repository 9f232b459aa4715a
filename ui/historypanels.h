#pragma once

#include "libevo/evolve/history.h"

#include <QIcon>
#include <QStringList>
#include <QWidget>

#include <functional>
#include <vector>

class QComboBox;
class QListWidget;
class QListWidgetItem;
class QPushButton;
class QTreeWidget;

namespace evo {

class EvolutionSession;

// The history of generations (seed 1's backstep) as a flat list a narrow dock can show, one
// row per generation in the order they were bred: "Generation 7 · from 5 · 3 parents ·
// 25 bred, 4 replaced, 1 best effort", with a thumbnail from the caller. A generation bred
// from one other than the row above it (a branch, after going back) is marked "↳"; the
// current one is bold. Clicking a row asks to go back to it.
class HistoryPanel : public QWidget {
    Q_OBJECT
public:
    explicit HistoryPanel(QWidget* parent = nullptr);
    // Rebuilds the list; `thumbnail` gives each generation's picture (it may cache).
    void setHistory(const EvolutionSession* session, const std::function<QIcon(int generation)>& thumbnail);
    // One top-level item per generation, in id order (the item's data(0, Qt::UserRole) is the id).
    QTreeWidget* tree() const { return mTree; }
    // A generation's row text (what setHistory shows; no branch mark).
    static QString describe(const Generation& generation);

signals:
    void generationActivated(int generation);

private:
    QTreeWidget* mTree;
};

// The library (motions saved for crowds): one row per entry with its thumbnail, its name, where
// it came from ("generation 4 · #7") and its filter scores with units, sortable by name, by
// generation or by a score. Checked entries are brought back as parents of the next breed;
// double-click or F2 renames in place; Play shows one on its own; Delete removes; Contact Sheet…
// asks for a sheet of the library.
class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    enum class Sort { Library, Name, Generation, Balance, Collision, Skate };

    explicit LibraryPanel(QWidget* parent = nullptr);
    // Rebuilds the list from the session's library; `thumbnail` gives an entry's picture by its
    // index in session->library() (none: no pictures). Checks and the current entry are kept
    // by name.
    void setLibrary(const EvolutionSession* session, const std::function<QIcon(int entryIndex)>& thumbnail = {});
    // The entries checked as parents, in library order (whatever the sort).
    QStringList parents() const;
    void setParents(const QStringList& names);
    QString currentName() const;
    // Rows in the order shown; an item's text is the entry's name, data(Qt::UserRole + 2) the
    // line under it (origin and scores).
    QListWidget* list() const { return mList; }
    void setSort(Sort sort);
    Sort sort() const;
    // The line under an entry's name: "generation 4 · #7 · balance 1.2 cm · self-collision 0 cm³ ·
    // foot skate 3 cm/s", or "origin unknown" for entries saved before origins were kept.
    static QString describe(const LibraryEntry& entry);

signals:
    void saveRequested();
    void playRequested(const QString& name);
    void renameRequested(const QString& name, const QString& newName);
    void removeRequested(const QString& name);
    void parentsChanged();
    void contactSheetRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    // What a row shows, copied from the session (setLibrary), so sorting needs no session.
    struct Row {
        QString name;
        QStringList tags;
        int generation = -1;
        int individual = -1;
        FilterScores scores;
        QString detail;
        QIcon icon;
        bool checked = false;
    };
    void rebuild();

    std::vector<Row> mRows; // in library order
    QListWidget* mList;
    QComboBox* mSort;
    QPushButton* mPlay;
    QPushButton* mRemove;
};

} // namespace evo
