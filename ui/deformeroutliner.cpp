#include "ui/deformeroutliner.h"

#include "ui/document.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QScrollBar>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace evo {

namespace {

constexpr int kDeformerRole = Qt::UserRole;

QStringList channelLabels(const Deformer& d)
{
    QStringList labels;
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, LatticeDeformer> || std::is_same_v<T, ScaleOffsetDeformer>) {
                for (const auto& c : x.channels)
                    labels << c.ref.label();
            } else if constexpr (std::is_same_v<T, DisplacementDeformer>) {
                for (const ChannelRef& c : x.channels)
                    labels << c.label();
            }
        },
        d);
    return labels;
}

QString kindName(const Deformer& d)
{
    switch (d.index()) {
    case 0: return DeformerOutliner::tr("Lattice");
    case 1: return DeformerOutliner::tr("Scale/offset");
    case 2: return DeformerOutliner::tr("Displacement");
    case 3: return DeformerOutliner::tr("Tempo");
    default: return DeformerOutliner::tr("Mirror");
    }
}

// "LeftArm.Zrotation, LeftForeArm.Zrotation" for up to three, else "9 channels: Spine…, …".
QString channelsText(const QStringList& labels)
{
    if (labels.isEmpty())
        return DeformerOutliner::tr("the whole clip");
    if (labels.size() <= 3)
        return labels.join(QStringLiteral(", "));
    return DeformerOutliner::tr("%1 channels: %2, %3, …").arg(labels.size()).arg(labels[0], labels[1]);
}

} // namespace

DeformerOutliner::DeformerOutliner(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    mTree = new QTreeWidget(this);
    mTree->setColumnCount(6);
    mTree->setHeaderLabels({tr("Deformer"), tr("Kind"), tr("Channels"), tr("Window"), tr("Grid"), tr("Genes")});
    mTree->setRootIsDecorated(false);
    mTree->setUniformRowHeights(true);
    mTree->setAlternatingRowColors(true);
    mTree->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    mTree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    mTree->setToolTip(tr("The search space's deformers in the order they apply. F2 or double-click renames, "
                         "Delete removes one with its genes, Edit changes a lattice's window and grid."));
    mEdit = new QPushButton(tr("Edit…"), this);
    mEdit->setToolTip(tr("Change the selected lattice's window (frames) and grid (columns × rows)"));
    mRemove = new QPushButton(tr("Delete"), this);
    mRemove->setToolTip(tr("Remove the selected deformer and the genes bound to it (Delete; Ctrl+Z brings it back)"));
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(mEdit);
    buttons->addWidget(mRemove);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mTree, 1);
    layout->addLayout(buttons);

    connect(mEdit, &QPushButton::clicked, this, &DeformerOutliner::editCurrent);
    connect(mRemove, &QPushButton::clicked, this, &DeformerOutliner::removeCurrent);
    connect(mTree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        const int d = item ? item->data(0, kDeformerRole).toInt() : -1;
        const bool lattice = d >= 0 && d < int(mDocument->space().deformers.size())
                             && std::holds_alternative<LatticeDeformer>(mDocument->space().deformers[size_t(d)]);
        mEdit->setEnabled(lattice);
        mRemove->setEnabled(d >= 0);
        if (!mRebuilding && d >= 0)
            emit deformerActivated(d);
    });
    connect(mTree, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (mRebuilding || column != 0)
            return;
        const int d = item->data(0, kDeformerRole).toInt();
        const QString name = item->text(0);
        // Applied once the editor has closed: the rename rebuilds the list.
        QMetaObject::invokeMethod(
            this,
            [this, d, name] {
                if (Status s = mDocument->renameDeformer(d, name); !s) {
                    emit refused(s.error().message);
                    rebuild();
                }
            },
            Qt::QueuedConnection);
    });
    mTree->installEventFilter(this);
    connect(document, &Document::spaceChanged, this, &DeformerOutliner::rebuild);
    connect(document, &Document::projectReset, this, &DeformerOutliner::rebuild);
    rebuild();
}

QStringList DeformerOutliner::describe(const Document& document, int deformer)
{
    const SearchSpace& space = document.space();
    if (deformer < 0 || deformer >= int(space.deformers.size()))
        return {};
    const Deformer& d = space.deformers[size_t(deformer)];
    QString window = tr("all frames"), grid;
    if (const auto* lattice = std::get_if<LatticeDeformer>(&d)) {
        window = tr("frames %1–%2").arg(lattice->startFrame, 0, 'g', 6).arg(lattice->endFrame, 0, 'g', 6);
        grid = tr("%1 × %2").arg(lattice->columns).arg(lattice->rows);
    } else if (const auto* displacement = std::get_if<DisplacementDeformer>(&d)) {
        grid = tr("%n harmonic(s)", nullptr, displacement->harmonics);
    }
    QStringList genes;
    for (const Gene& g : space.genes)
        for (const GeneLink& b : g.bindings())
            if (b.deformer == deformer) {
                genes << g.name;
                break;
            }
    const QString genesText = genes.isEmpty() ? tr("none")
                              : genes.size() <= 3 ? genes.join(QStringLiteral(", "))
                                                  : tr("%1: %2, %3, …").arg(genes.size()).arg(genes[0], genes[1]);
    return {deformerName(d), kindName(d), channelsText(channelLabels(d)), window, grid, genesText};
}

void DeformerOutliner::rebuild()
{
    mRebuilding = true;
    const int current = currentDeformer();
    const int scroll = mTree->verticalScrollBar()->value();
    const int count = int(mDocument->space().deformers.size());
    if (mTree->topLevelItemCount() != count)
        mTree->clear();
    for (int d = 0; d < count; ++d) {
        QTreeWidgetItem* item = d < mTree->topLevelItemCount() ? mTree->topLevelItem(d) : new QTreeWidgetItem(mTree);
        const QStringList columns = describe(*mDocument, d);
        for (int c = 0; c < columns.size(); ++c)
            item->setText(c, columns[c]);
        item->setData(0, kDeformerRole, d);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
        item->setToolTip(2, channelLabels(mDocument->space().deformers[size_t(d)]).join(QLatin1Char('\n')));
    }
    if (current >= 0 && current < count)
        mTree->setCurrentItem(mTree->topLevelItem(current));
    mTree->verticalScrollBar()->setValue(scroll);
    const int now = currentDeformer();
    mEdit->setEnabled(now >= 0 && std::holds_alternative<LatticeDeformer>(mDocument->space().deformers[size_t(now)]));
    mRemove->setEnabled(now >= 0);
    mRebuilding = false;
}

int DeformerOutliner::currentDeformer() const
{
    const QTreeWidgetItem* item = mTree->currentItem();
    return item ? item->data(0, kDeformerRole).toInt() : -1;
}

void DeformerOutliner::setCurrentDeformer(int deformer)
{
    if (deformer >= 0 && deformer < mTree->topLevelItemCount())
        mTree->setCurrentItem(mTree->topLevelItem(deformer));
}

void DeformerOutliner::removeCurrent()
{
    const int d = currentDeformer();
    if (d >= 0)
        mDocument->removeDeformer(d);
}

void DeformerOutliner::editCurrent()
{
    const int d = currentDeformer();
    if (d < 0 || !std::holds_alternative<LatticeDeformer>(mDocument->space().deformers[size_t(d)]))
        return;
    const auto lattice = std::get<LatticeDeformer>(mDocument->space().deformers[size_t(d)]);
    const int last = std::max(1, mDocument->input().motion.frameCount() - 1);
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Edit %1").arg(lattice.name));
    auto* start = new QDoubleSpinBox(&dialog);
    auto* end = new QDoubleSpinBox(&dialog);
    for (QDoubleSpinBox* box : {start, end}) {
        box->setRange(0, last);
        box->setDecimals(1);
        box->setSuffix(tr(" frames"));
    }
    start->setValue(lattice.startFrame);
    end->setValue(lattice.endFrame);
    start->setToolTip(tr("The first frame the lattice deforms"));
    end->setToolTip(tr("The last frame the lattice deforms"));
    auto* columns = new QSpinBox(&dialog);
    columns->setRange(3, 64);
    columns->setValue(lattice.columns);
    columns->setToolTip(tr("Columns across time: more give finer timing control (only while no gene drives its columns or points)"));
    auto* rows = new QSpinBox(&dialog);
    rows->setRange(2, 64);
    rows->setValue(lattice.rows);
    rows->setToolTip(tr("Rows across the value range: more give finer shape control"));
    auto* form = new QFormLayout(&dialog);
    form->addRow(new QLabel(tr("Channels: %1").arg(channelsText(channelLabels(lattice)))));
    form->addRow(tr("Start:"), start);
    form->addRow(tr("End:"), end);
    form->addRow(tr("Columns:"), columns);
    form->addRow(tr("Rows:"), rows);
    auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    form->addRow(box);
    connect(box, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(box, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (start->value() != lattice.startFrame || end->value() != lattice.endFrame)
        if (Status s = mDocument->setLatticeWindow(d, start->value(), end->value()); !s)
            emit refused(s.error().message);
    if (columns->value() != lattice.columns || rows->value() != lattice.rows)
        if (Status s = mDocument->setLatticeGrid(d, columns->value(), rows->value()); !s)
            emit refused(s.error().message);
}

bool DeformerOutliner::eventFilter(QObject* watched, QEvent* event)
{
    // Delete removes here, whatever the window binds to it; F2 renames (the tree's own edit key).
    if (watched == mTree && event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if ((key->key() == Qt::Key_Delete || key->key() == Qt::Key_F2) && key->modifiers() == Qt::NoModifier) {
            event->accept();
            return true;
        }
    }
    if (watched == mTree && event->type() == QEvent::KeyPress) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == Qt::Key_Delete && key->modifiers() == Qt::NoModifier) { // an open name editor gets its own keys
            removeCurrent();
            return true;
        }
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace evo
