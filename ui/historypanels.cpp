#include "ui/historypanels.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/evolve/session.h"
#include "ui/figures.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStyledItemDelegate>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace evo {

namespace {

constexpr int kGenerationRole = Qt::UserRole;
constexpr int kNameRole = Qt::UserRole + 1;
constexpr int kDetailRole = Qt::UserRole + 2;
constexpr int kEntryRole = Qt::UserRole + 3; // the entry's index in the session's library

// A library row: the entry's name (what the item's text is, and what editing changes) over a
// line of details.
class TwoLineDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QStyleOptionViewItem opt(option);
        initStyleOption(&opt, index);
        const QWidget* widget = option.widget;
        QStyle* style = widget ? widget->style() : QApplication::style();
        // Wrapped to the list's width (less the check box), so a narrow dock shows every word.
        if (const auto* view = qobject_cast<const QAbstractItemView*>(widget)) {
            const int check = style->pixelMetric(QStyle::PM_IndicatorWidth, &opt, widget) + 8;
            opt.rect.setWidth(std::max(80, view->viewport()->width() - check));
            opt.features |= QStyleOptionViewItem::WrapText;
        }
        return style->sizeFromContents(QStyle::CT_ItemViewItem, &opt, QSize(), widget);
    }
    // The name's editor covers the name's line only, not the details under it.
    void updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QStyledItemDelegate::updateEditorGeometry(editor, option, index);
        QRect r = editor->geometry();
        r.setHeight(std::min(r.height(), editor->sizeHint().height()));
        editor->setGeometry(r);
    }

protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        const QString detail = index.data(kDetailRole).toString();
        if (!detail.isEmpty())
            option->text += QChar(QChar::LineSeparator) + detail; // a break that wrapping keeps
        option->features |= QStyleOptionViewItem::WrapText;
    }
};

} // namespace

// ---------------------------------------------------------------------------------------------
// History

HistoryPanel::HistoryPanel(QWidget* parent) : QWidget(parent)
{
    mTree = new QTreeWidget(this);
    mTree->setHeaderHidden(true);
    mTree->setRootIsDecorated(false);
    mTree->setIndentation(0);
    mTree->setIconSize(QSize(40, 40));
    mTree->setWordWrap(true);
    mTree->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    mTree->header()->setStretchLastSection(true);
    mTree->setMinimumHeight(140);
    mTree->setToolTip(tr("Click a generation to go back to it; the next breed branches from there"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mTree);
    connect(mTree, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        emit generationActivated(item->data(0, kGenerationRole).toInt());
    });
}

QString HistoryPanel::describe(const Generation& g)
{
    int replaced = 0, bestEffort = 0;
    for (const Individual& ind : g.individuals) {
        replaced += ind.tries > 1 && !ind.bestEffort;
        bestEffort += ind.bestEffort;
    }
    QStringList parts{tr("Generation %1").arg(g.id)};
    if (g.parentGeneration < 0)
        parts << tr("from the input");
    else
        parts << tr("from %1").arg(g.parentGeneration)
              << (g.parents.size() == 1 ? tr("1 parent") : tr("%1 parents").arg(g.parents.size()));
    QString bred = tr("%1 bred").arg(g.individuals.size());
    if (replaced > 0)
        bred += tr(", %1 replaced").arg(replaced);
    if (bestEffort > 0)
        bred += tr(", %1 best effort").arg(bestEffort);
    parts << bred;
    return parts.join(QStringLiteral(" · "));
}

void HistoryPanel::setHistory(const EvolutionSession* session, const std::function<QIcon(int)>& thumbnail)
{
    const QSignalBlocker blocker(mTree);
    mTree->clear();
    if (!session)
        return;
    QTreeWidgetItem* current = nullptr;
    int previous = -1;
    for (const Generation& g : session->generations()) {
        // A branch: bred from a generation other than the row above (the designer went back).
        const bool branch = g.parentGeneration >= 0 && g.parentGeneration != previous;
        auto* item = new QTreeWidgetItem(mTree);
        item->setText(0, (branch ? QStringLiteral("↳ ") : QString()) + describe(g));
        item->setData(0, kGenerationRole, g.id);
        if (thumbnail)
            item->setIcon(0, thumbnail(g.id));
        QString tip = tr("%1 children failed a filter and were bred again, %2 dropped to spread the generation apart.")
                          .arg(g.rejected).arg(g.dispersed);
        if (branch)
            tip = tr("A branch: bred from generation %1 after going back to it.").arg(g.parentGeneration) + QLatin1Char(' ') + tip;
        item->setToolTip(0, tip + QLatin1Char(' ') + tr("Click to go back here."));
        if (g.id == session->current()) {
            QFont bold = item->font(0);
            bold.setBold(true);
            item->setFont(0, bold);
            current = item;
        }
        previous = g.id;
    }
    if (current) {
        mTree->setCurrentItem(current);
        mTree->scrollToItem(current);
    }
}

// ---------------------------------------------------------------------------------------------
// Library

LibraryPanel::LibraryPanel(QWidget* parent) : QWidget(parent)
{
    mList = new QListWidget(this);
    mList->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    mList->setIconSize(QSize(40, 40));
    mList->setItemDelegate(new TwoLineDelegate(mList));
    mList->setWordWrap(true);
    mList->setResizeMode(QListView::Adjust); // rows wrap again when the dock is resized
    mList->setMinimumHeight(140);
    mList->setToolTip(tr("Saved motions. Check one to breed from it with the next Breed; double-click or F2 to rename"));
    mList->installEventFilter(this);
    mSort = new QComboBox(this);
    mSort->addItem(tr("In the order saved"), int(Sort::Library));
    mSort->addItem(tr("By name"), int(Sort::Name));
    mSort->addItem(tr("By generation"), int(Sort::Generation));
    for (const FilterDescriptor& d : filterTable()) {
        const Sort sort = d.id == FilterId::Balance ? Sort::Balance : d.id == FilterId::Collision ? Sort::Collision : Sort::Skate;
        mSort->addItem(tr("By %1 (least first)").arg(tr(d.label).toLower()), int(sort));
    }
    mSort->setToolTip(tr("The order of the list; checked parents are used in the order saved whatever the order shown"));
    auto* sortRow = new QHBoxLayout;
    sortRow->addWidget(new QLabel(tr("Sort"), this));
    sortRow->addWidget(mSort, 1);

    auto* save = new QPushButton(tr("Save Selected…"), this);
    save->setToolTip(tr("Save the individuals selected in the grid to the library (L)"));
    mPlay = new QPushButton(tr("Play"), this);
    mPlay->setToolTip(tr("Show this motion on its own (Esc returns to the grid)"));
    mRemove = new QPushButton(tr("Delete"), this);
    mRemove->setToolTip(tr("Remove this motion from the library (Delete); Undo brings it back"));
    auto* sheet = new QPushButton(tr("Contact Sheet…"), this);
    sheet->setToolTip(tr("A picture of every library motion side by side, to print or share"));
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
    layout->addLayout(sortRow);
    layout->addWidget(mList, 1);
    layout->addLayout(buttons);
    layout->addWidget(sheet);

    connect(save, &QPushButton::clicked, this, &LibraryPanel::saveRequested);
    connect(sheet, &QPushButton::clicked, this, &LibraryPanel::contactSheetRequested);
    connect(mSort, &QComboBox::currentIndexChanged, this, &LibraryPanel::rebuild);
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
        const int entry = item->data(kEntryRole).toInt();
        if (entry >= 0 && entry < int(mRows.size()))
            mRows[size_t(entry)].checked = item->checkState() == Qt::Checked;
        emit parentsChanged();
    });
    connect(mList, &QListWidget::currentRowChanged, this, [this](int row) {
        mPlay->setEnabled(row >= 0);
        mRemove->setEnabled(row >= 0);
    });
    mPlay->setEnabled(false);
    mRemove->setEnabled(false);
}

bool LibraryPanel::eventFilter(QObject* watched, QEvent* event)
{
    // F2 renames here, whatever the window binds to it.
    if (watched == mList && event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_F2 && key->modifiers() == Qt::NoModifier) {
            event->accept();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

QString LibraryPanel::describe(const LibraryEntry& entry)
{
    if (entry.generation < 0)
        return tr("origin unknown");
    QStringList parts{tr("generation %1 · #%2").arg(entry.generation).arg(entry.individual)};
    for (const FilterDescriptor& d : filterTable())
        parts << tr("%1 %2").arg(tr(d.label).toLower(), figureWithUnit(d.score(entry.scores), QString::fromUtf8(d.unit)));
    return parts.join(QStringLiteral(" · "));
}

void LibraryPanel::setLibrary(const EvolutionSession* session, const std::function<QIcon(int)>& thumbnail)
{
    const QStringList checked = parents();
    mRows.clear();
    if (session) {
        const auto& library = session->library();
        for (int i = 0; i < int(library.size()); ++i) {
            const LibraryEntry& entry = library[size_t(i)];
            Row row;
            row.name = entry.name;
            row.tags = entry.tags;
            row.generation = entry.generation;
            row.individual = entry.individual;
            row.scores = entry.scores;
            row.detail = describe(entry);
            row.checked = checked.contains(entry.name);
            if (thumbnail)
                row.icon = thumbnail(i);
            mRows.push_back(std::move(row));
        }
    }
    rebuild();
}

void LibraryPanel::rebuild()
{
    const QString current = currentName();
    std::vector<int> order(mRows.size());
    for (int i = 0; i < int(order.size()); ++i)
        order[size_t(i)] = i;
    const Sort by = sort();
    auto key = [this, by](int i) -> double {
        const Row& r = mRows[size_t(i)];
        const double unknown = std::numeric_limits<double>::infinity(); // unknown origins last
        if (by == Sort::Generation)
            return r.generation < 0 ? unknown : r.generation + r.individual * 1e-6;
        if (r.generation < 0)
            return unknown;
        const FilterId id = by == Sort::Balance ? FilterId::Balance : by == Sort::Collision ? FilterId::Collision : FilterId::Skate;
        return filterDescriptor(id).score(r.scores);
    };
    if (by == Sort::Name)
        std::stable_sort(order.begin(), order.end(), [this](int a, int b) {
            return QString::localeAwareCompare(mRows[size_t(a)].name, mRows[size_t(b)].name) < 0;
        });
    else if (by != Sort::Library)
        std::stable_sort(order.begin(), order.end(), [&key](int a, int b) { return key(a) < key(b); });

    const QSignalBlocker blocker(mList);
    mList->clear();
    for (int i : order) {
        const Row& r = mRows[size_t(i)];
        auto* item = new QListWidgetItem(r.name, mList);
        item->setData(kNameRole, r.name);
        item->setData(kEntryRole, i);
        item->setData(kDetailRole, r.detail);
        item->setIcon(r.icon);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsEditable);
        item->setCheckState(r.checked ? Qt::Checked : Qt::Unchecked);
        QString tip = r.name;
        if (!r.tags.isEmpty())
            tip += tr(" — %1").arg(r.tags.join(QStringLiteral(", ")));
        item->setToolTip(tip + QLatin1Char('\n') + r.detail + QLatin1Char('\n') + tr("Check to breed from it; F2 renames"));
        if (r.name == current)
            mList->setCurrentItem(item);
    }
    mPlay->setEnabled(mList->currentRow() >= 0);
    mRemove->setEnabled(mList->currentRow() >= 0);
}

void LibraryPanel::setSort(Sort sort)
{
    mSort->setCurrentIndex(std::max(0, mSort->findData(int(sort))));
}

LibraryPanel::Sort LibraryPanel::sort() const
{
    return Sort(mSort->currentData().toInt());
}

QStringList LibraryPanel::parents() const
{
    QStringList out;
    for (const Row& r : mRows)
        if (r.checked)
            out << r.name;
    return out;
}

void LibraryPanel::setParents(const QStringList& names)
{
    for (Row& r : mRows)
        r.checked = names.contains(r.name);
    for (int i = 0; i < mList->count(); ++i)
        mList->item(i)->setCheckState(names.contains(mList->item(i)->data(kNameRole).toString()) ? Qt::Checked : Qt::Unchecked);
}

QString LibraryPanel::currentName() const
{
    const QListWidgetItem* item = mList->currentItem();
    return item ? item->data(kNameRole).toString() : QString();
}

} // namespace evo
