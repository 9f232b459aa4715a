#pragma once

#include <QIcon>
#include <QStringList>
#include <QWidget>

#include <functional>

class QListWidget;
class QListWidgetItem;
class QPushButton;
class QTreeWidget;

namespace evo {

class EvolutionSession;

// The history tree of generations (seed 1's backstep): one row per generation under the
// generation it was bred from, with a thumbnail, its size and how many children the filters
// replaced; the current one in bold. Clicking a row asks to go back to it.
class HistoryPanel : public QWidget {
    Q_OBJECT
public:
    explicit HistoryPanel(QWidget* parent = nullptr);
    // Rebuilds the tree; `thumbnail` gives each generation's picture (it may cache).
    void setHistory(const EvolutionSession* session, const std::function<QIcon(int generation)>& thumbnail);
    QTreeWidget* tree() const { return mTree; }

signals:
    void generationActivated(int generation);

private:
    QTreeWidget* mTree;
};

// The library (seed 1 §3: motions saved for crowds): named motions with their genomes. Checked
// entries are brought back as parents of the next breed; double-click or F2 renames; Play shows
// one on its own; Delete removes.
class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPanel(QWidget* parent = nullptr);
    void setLibrary(const EvolutionSession* session);
    // The entries checked as parents, in library order.
    QStringList parents() const;
    void setParents(const QStringList& names);
    QString currentName() const;
    QListWidget* list() const { return mList; }

signals:
    void saveRequested();
    void playRequested(const QString& name);
    void renameRequested(const QString& name, const QString& newName);
    void removeRequested(const QString& name);
    void parentsChanged();

private:
    QListWidget* mList;
    QPushButton* mPlay;
    QPushButton* mRemove;
};

} // namespace evo
