#include "ui/genepanel.h"
#include "ui/figures.h"

#include "ui/document.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollBar>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <array>

namespace evo {

namespace {
enum Column { Name, Target, Minimum, Maximum, Default, Value, Now, ColumnCount };

// A gene value with its unit as the designer reads it: "12.5°", "104%", "3.20 frames" (a
// no-break space: the cell never wraps the unit onto a line of its own).
QString withUnit(double value, const QString& unit)
{
    if (unit == kSwitchUnit)
        return figureWithUnit(value, unit);
    const QString number = QString::number(value, 'f', std::abs(value) >= 100 ? 0 : std::abs(value) >= 10 ? 1 : 2);
    if (unit.isEmpty())
        return number;
    if (unit == QStringLiteral("°") || unit == QStringLiteral("%"))
        return number + unit;
    return number + QChar(0x00A0) + unit; // no break between them
}
constexpr int kSteps = 1000;
// A cut text column keeps this many average characters.
constexpr int kTargetMinimumChars = 5;
constexpr int kNameMinimumChars = 10;
} // namespace

GenePanel::GenePanel(Document* document, QWidget* parent) : QWidget(parent), mDocument(document)
{
    mTable = new QTableWidget(0, ColumnCount, this);
    mTable->setHorizontalHeaderLabels({tr("Gene"), tr("Target"), tr("Min"), tr("Max"), tr("Default"), tr("Preview"), tr("Value")});
    // Widths set by fitColumns() on every rebuild and resize; the designer may drag them between.
    mTable->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    mTable->horizontalHeader()->setSectionResizeMode(Value, QHeaderView::Stretch);
    mTable->horizontalHeader()->setStretchLastSection(false);
    mTable->verticalHeader()->hide();
    mTable->viewport()->installEventFilter(this);
    auto* reset = new QPushButton(tr("Reset preview"), this);
    reset->setToolTip(tr("Put every slider back to its gene's default"));
    auto* remove = new QPushButton(tr("Unbind"), this);
    remove->setToolTip(tr("Remove the selected gene; its attribute keeps its value"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(reset);
    buttons->addWidget(remove);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mTable);
    layout->addLayout(buttons);

    connect(reset, &QPushButton::clicked, document, &Document::resetPreview);
    connect(remove, &QPushButton::clicked, this, [this] {
        if (mTable->currentRow() >= 0)
            mDocument->removeGene(mTable->currentRow());
    });
    connect(mTable, &QTableWidget::cellChanged, this, &GenePanel::cellEdited);
    connect(document, &Document::projectReset, this, &GenePanel::rebuild);
    // Queued: an edit made from a cell of this table must not rebuild it under its own signal.
    connect(document, &Document::spaceChanged, this, &GenePanel::rebuild, Qt::QueuedConnection);
    connect(document, &Document::previewChanged, this, [this] {
        const Genome& g = mDocument->previewGenome();
        for (int row = 0; row < mTable->rowCount() && row < int(g.size()); ++row) {
            auto* slider = qobject_cast<QSlider*>(mTable->cellWidget(row, Value));
            const Gene& gene = mDocument->space().genes[size_t(row)];
            if (slider && !slider->isSliderDown()) {
                const QSignalBlocker b(slider);
                slider->setValue(int(std::lround((g[size_t(row)] - gene.minimum) / (gene.maximum - gene.minimum) * kSteps)));
            }
            if (QTableWidgetItem* now = mTable->item(row, Now)) {
                const QSignalBlocker b(mTable);
                now->setText(withUnit(g[size_t(row)], gene.unit));
            }
        }
    });
    rebuild();
}

void GenePanel::rebuild()
{
    mRebuilding = true;
    const SearchSpace& space = mDocument->space();
    const int before = mTable->rowCount();
    const int scroll = mTable->verticalScrollBar()->value();
    mTable->setRowCount(int(space.genes.size()));
    for (int row = 0; row < int(space.genes.size()); ++row) {
        const Gene& g = space.genes[size_t(row)];
        auto set = [&](int column, const QString& text, bool editable) {
            auto* item = new QTableWidgetItem(text);
            if (!editable)
                item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            mTable->setItem(row, column, item);
        };
        set(Name, g.name, true);
        set(Target, deformerName(space.deformers[size_t(g.deformer)]) + QLatin1Char('.') + g.attribute, false);
        for (int column : {Name, Target})
            mTable->item(row, column)->setToolTip(mTable->item(row, column)->text()); // when it is cut
        set(Minimum, QString::number(g.minimum), true);
        set(Maximum, QString::number(g.maximum), true);
        set(Default, QString::number(g.defaultValue), false);
        // "°", "frames", "%": what Min, Max, Default and the slider are in (the Value column
        // shows it); none when the gene is in its attribute's own units (box heights, factors).
        const QString unitText = g.unit.isEmpty() ? tr("the attribute's own units") : g.unit;
        for (int column : {Minimum, Maximum, Default})
            mTable->item(row, column)->setToolTip(tr("In %1").arg(unitText));
        auto* slider = new QSlider(Qt::Horizontal);
        slider->setRange(0, kSteps);
        const double value = row < int(mDocument->previewGenome().size()) ? mDocument->previewGenome()[size_t(row)] : g.defaultValue;
        slider->setValue(int(std::lround((value - g.minimum) / (g.maximum - g.minimum) * kSteps)));
        const QString unit = g.unit.isEmpty() || g.unit == QStringLiteral("°") || g.unit == QStringLiteral("%") ? g.unit
                                                                                                                : QLatin1Char(' ') + g.unit;
        slider->setToolTip(tr("Drag to preview %1 between %2%4 and %3%4").arg(g.name).arg(g.minimum).arg(g.maximum).arg(unit));
        connect(slider, &QSlider::valueChanged, this, [this, row](int v) {
            const Gene& gene = mDocument->space().genes[size_t(row)];
            mDocument->setPreviewGene(row, gene.minimum + (gene.maximum - gene.minimum) * v / kSteps);
        });
        mTable->setCellWidget(row, Value, slider);
        // The slider's value in the gene's unit, kept up to date by previewChanged.
        set(Now, withUnit(value, g.unit), false);
        mTable->item(row, Now)->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        mTable->item(row, Now)->setToolTip(tr("The value the preview shows for %1, in %2").arg(g.name, unitText));
    }
    // Genes just bound (a gene, a genotype's many) are selected and shown; otherwise the table
    // stays where it was.
    const int count = int(space.genes.size());
    if (count > before && before > 0) {
        mTable->setRangeSelected(QTableWidgetSelectionRange(0, 0, count - 1, ColumnCount - 1), false);
        mTable->setCurrentCell(before, Name);
        mTable->setRangeSelected(QTableWidgetSelectionRange(before, 0, count - 1, ColumnCount - 1), true);
        mTable->scrollToItem(mTable->item(before, Name), QAbstractItemView::PositionAtTop);
    } else {
        mTable->verticalScrollBar()->setValue(scroll);
    }
    mRebuilding = false;
    fitColumns();
}

bool GenePanel::eventFilter(QObject* watched, QEvent* event)
{
    // After the resize, not in it: the table lays its scroll bars out in there, and a scroll bar
    // that appears then narrows the viewport without another event.
    if (watched == mTable->viewport() && event->type() == QEvent::Resize && !mFitPending) {
        mFitPending = true;
        QMetaObject::invokeMethod(this, [this] {
            mFitPending = false;
            fitColumns();
        }, Qt::QueuedConnection);
    }
    return QWidget::eventFilter(watched, event);
}

void GenePanel::fitColumns()
{
    const int available = mTable->viewport()->width();
    if (available <= 0)
        return;
    QHeaderView* header = mTable->horizontalHeader();
    const QAbstractItemView* cells = mTable; // sizeHintForColumn() is protected in QTableView
    std::array<int, ColumnCount> width{};
    int others = 0;
    for (int c = 0; c < ColumnCount; ++c) {
        if (c == Value)
            continue;
        width[size_t(c)] = std::max(header->sectionSizeHint(c), cells->sizeHintForColumn(c));
        others += width[size_t(c)];
    }
    // What the slider column lacks is taken from the text columns: the target first (its
    // deformer is also in the outliner), then the value's unit (the number stays), then the
    // gene's name, which says most and keeps the most.
    int excess = others - (available - kSliderMinimum);
    const int chars = fontMetrics().averageCharWidth();
    const std::pair<int, int> floors[] = {{Target, kTargetMinimumChars * chars},
                                          {Now, fontMetrics().horizontalAdvance(QStringLiteral("-0.00°")) + 6},
                                          {Name, kNameMinimumChars * chars}};
    for (auto [c, floor] : floors) {
        const int give = std::clamp(width[size_t(c)] - floor, 0, std::max(0, excess));
        width[size_t(c)] -= give;
        excess -= give;
    }
    for (int c = 0; c < ColumnCount; ++c)
        if (c != Value)
            header->resizeSection(c, width[size_t(c)]);
}

void GenePanel::cellEdited(int row, int column)
{
    if (mRebuilding || row < 0 || row >= int(mDocument->space().genes.size()))
        return;
    Gene g = mDocument->space().genes[size_t(row)];
    const QString text = mTable->item(row, column)->text();
    bool ok = true;
    if (column == Name)
        g.name = text.trimmed();
    else if (column == Minimum)
        g.minimum = text.toDouble(&ok);
    else if (column == Maximum)
        g.maximum = text.toDouble(&ok);
    else
        return;
    Status s = ok ? mDocument->editGene(row, g) : Status(Error{QString(), 0, tr("\"%1\" is not a number").arg(text)});
    if (!s) {
        QMessageBox::warning(this, tr("Cannot change the gene"), s.error().message);
        QMetaObject::invokeMethod(this, &GenePanel::rebuild, Qt::QueuedConnection); // back to what the document holds
    }
}

} // namespace evo
