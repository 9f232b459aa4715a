#include "ui/historypanels.h"

#include "libevo/evolve/session.h"

#include <QAction>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace evo {

namespace {
constexpr int kGenerationRole = Qt::UserRole;
constexpr int kNameRole = Qt::UserRole + 1;
} // namespace

HistoryPanel::HistoryPanel(QWidget* parent) : QWidget(parent)
{
    mTree = new QTreeWidget(this);
    mTree->setHeaderHidden(true);
    mTree->setIconSize(QSize(40, 40));
    mTree->setIndentation(14);
    mTree->setMinimumHeight(140);
    mTree->setToolTip(tr("Click a generation to go back to it; the next breed branches from there"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mTree);
    connect(mTree, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        emit generationActivated(item->data(0, kGenerationRole).toInt());
    });
}

void HistoryPanel::setHistory(const EvolutionSession* session, const std::function<QIcon(int)>& thumbnail)
{
    const QSignalBlocker blocker(mTree);
    mTree->clear();
    if (!session)
        return;
    const auto& generations = session->generations();
    std::vector<QTreeWidgetItem*> items(generations.size(), nullptr);
    for (const Generation& g : generations) {
        int replaced = 0, bestEffort = 0;
        for (const Individual& ind : g.individuals) {
            replaced += ind.tries > 1 && !ind.bestEffort;
            bestEffort += ind.bestEffort;
        }
        const QString parents = g.parents.size() == 1 ? tr("1 parent") : tr("%1 parents").arg(g.parents.size());
        const QString text = g.parentGeneration < 0
                                 ? tr("Generation %1\n%2 clones of the input").arg(g.id).arg(g.individuals.size())
                                 : tr("Generation %1\n%2 from %3").arg(g.id).arg(g.individuals.size()).arg(parents);
        const bool hasParent = g.parentGeneration >= 0 && g.parentGeneration < int(items.size()) && items[size_t(g.parentGeneration)];
        auto* item = hasParent ? new QTreeWidgetItem(items[size_t(g.parentGeneration)]) : new QTreeWidgetItem(mTree);
        item->setText(0, text);
        item->setData(0, kGenerationRole, g.id);
        item->setIcon(0, thumbnail(g.id));
        item->setToolTip(0, tr("%1 replaced by the filters, %2 kept as best effort; %3 children rejected, %4 dropped "
                               "by dispersion. Click to go back here.")
                                .arg(replaced).arg(bestEffort).arg(g.rejected).arg(g.dispersed));
        if (g.id == session->current()) {
            QFont bold = item->font(0);
            bold.setBold(true);
            item->setFont(0, bold);
        }
        items[size_t(g.id)] = item;
    }
    mTree->expandAll();
    if (session->current() >= 0 && items[size_t(session->current())]) {
        mTree->setCurrentItem(items[size_t(session->current())]);
        mTree->scrollToItem(items[size_t(session->current())]);
    }
}

LibraryPanel::LibraryPanel(QWidget* parent) : QWidget(parent)
{
    mList = new QListWidget(this);
    mList->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    mList->setMinimumHeight(140);
    mList->setToolTip(tr("Saved motions. Check one to breed from it with the next Breed; double-click to rename"));
    auto* save = new QPushButton(tr("Save Selected…"), this);
    save->setToolTip(tr("Save the individuals selected in the grid to the library (L)"));
    mPlay = new QPushButton(tr("Play"), this);
    mPlay->setToolTip(tr("Show this motion on its own (Esc returns to the grid)"));
    mRemove = new QPushButton(tr("Delete"), this);
    auto* remove = new QAction(this);
    remove->setShortcut(QKeySequence::Delete);
    remove->setShortcutContext(Qt::WidgetShortcut);
    mList->addAction(remove);

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(save);
    buttons->addWidget(mPlay);
    buttons->addWidget(mRemove);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mList, 1);
    layout->addLayout(buttons);

    connect(save, &QPushButton::clicked, this, &LibraryPanel::saveRequested);
    connect(mPlay, &QPushButton::clicked, this, [this] {
        if (!currentName().isEmpty())
            emit playRequested(currentName());
    });
    auto removeCurrent = [this] {
        if (!currentName().isEmpty())
            emit removeRequested(currentName());
    };
    connect(mRemove, &QPushButton::clicked, this, removeCurrent);
    connect(remove, &QAction::triggered, this, removeCurrent);
    connect(mList, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        const QString name = item->data(kNameRole).toString();
        const QString text = item->text().trimmed();
        if (text != name) {
            // The owner refuses or applies, then calls setLibrary(), which rebuilds the list: once
            // the item editor that made this change has closed.
            QMetaObject::invokeMethod(this, [this, name, text] { emit renameRequested(name, text); }, Qt::QueuedConnection);
            return;
        }
        emit parentsChanged();
    });
    connect(mList, &QListWidget::currentRowChanged, this, [this](int row) {
        mPlay->setEnabled(row >= 0);
        mRemove->setEnabled(row >= 0);
    });
    mPlay->setEnabled(false);
    mRemove->setEnabled(false);
}

void LibraryPanel::setLibrary(const EvolutionSession* session)
{
    const QStringList checked = parents();
    const QString current = currentName();
    const QSignalBlocker blocker(mList);
    mList->clear();
    if (!session)
        return;
    for (const LibraryEntry& entry : session->library()) {
        auto* item = new QListWidgetItem(entry.name, mList);
        item->setData(kNameRole, entry.name);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
        item->setCheckState(checked.contains(entry.name) ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(entry.tags.isEmpty() ? entry.name : tr("%1 — %2").arg(entry.name, entry.tags.join(QStringLiteral(", "))));
        if (entry.name == current)
            mList->setCurrentItem(item);
    }
    mPlay->setEnabled(mList->currentRow() >= 0);
    mRemove->setEnabled(mList->currentRow() >= 0);
}

QStringList LibraryPanel::parents() const
{
    QStringList out;
    for (int i = 0; i < mList->count(); ++i)
        if (mList->item(i)->checkState() == Qt::Checked)
            out << mList->item(i)->data(kNameRole).toString();
    return out;
}

void LibraryPanel::setParents(const QStringList& names)
{
    for (int i = 0; i < mList->count(); ++i)
        mList->item(i)->setCheckState(names.contains(mList->item(i)->data(kNameRole).toString()) ? Qt::Checked : Qt::Unchecked);
}

QString LibraryPanel::currentName() const
{
    const QListWidgetItem* item = mList->currentItem();
    return item ? item->data(kNameRole).toString() : QString();
}

} // namespace evo
