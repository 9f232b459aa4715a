#include "ui/inspectorpanel.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/evolve/session.h"
#include "ui/figures.h"

#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <cmath>

namespace evo {

namespace {

QTreeWidget* table(QWidget* parent, const QStringList& headers)
{
    auto* t = new QTreeWidget(parent);
    t->setColumnCount(int(headers.size()));
    t->setHeaderLabels(headers);
    t->setRootIsDecorated(false);
    t->setIndentation(0);
    t->setUniformRowHeights(true);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    t->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->header()->setStretchLastSection(true);
    return t;
}

// "+2.5°", "−1 frames", "0°": a signed difference.
QString signedValue(double value, const QString& unit)
{
    const QString text = figureWithUnit(std::abs(value), unit);
    if (text.startsWith(QLatin1Char('0')) && roundedFigure(std::abs(value)) == QLatin1String("0"))
        return text;
    return (value < 0 ? QStringLiteral("−") : QStringLiteral("+")) + text;
}

} // namespace

InspectorPanel::InspectorPanel(QWidget* parent) : QWidget(parent)
{
    mPages = new QStackedWidget(this);
    mEmpty = new QLabel(mPages);
    mEmpty->setWordWrap(true);
    mEmpty->setAlignment(Qt::AlignCenter);
    mEmpty->setMargin(12);

    auto* page = new QWidget(mPages);
    mTitle = new QLabel(page);
    QFont bold = mTitle->font();
    bold.setBold(true);
    mTitle->setFont(bold);
    mState = new QLabel(page);
    mState->setWordWrap(true);
    mGenes = table(page, {tr("Gene"), tr("Value"), tr("Range"), tr("From default")});
    mGenes->setToolTip(tr("This character's values: each within its range, and how far from the value the search space "
                          "starts from"));
    mScores = table(page, {tr("Filter"), tr("Score"), tr("Tolerance"), tr("Result"), tr("Why")});
    mScores->setToolTip(tr("What each filter measured of this character, beyond what the input clip does, against the "
                           "largest amount it accepts"));
    mParents = new QLabel(page);
    mParents->setWordWrap(true);
    mOpen = new QPushButton(tr("Open in Editor"), page);
    mOpen->setToolTip(tr("Edit the search space in the editor, starting from this character's values"));
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mTitle);
    layout->addWidget(mState);
    layout->addWidget(new QLabel(tr("Genes"), page));
    layout->addWidget(mGenes, 2);
    layout->addWidget(new QLabel(tr("Filters"), page));
    layout->addWidget(mScores, 1);
    layout->addWidget(mParents);
    layout->addWidget(mOpen);

    mPages->addWidget(mEmpty);
    mPages->addWidget(page);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(mPages);
    connect(mOpen, &QPushButton::clicked, this, [this] {
        if (mIndividual >= 0)
            emit openInEditorRequested(mIndividual);
    });
    showEmpty(tr("Open a project and breed a generation; then click a character to see its values and what "
                 "the filters said of it."));
}

QString InspectorPanel::parentName(const QString& source)
{
    if (source.startsWith(QLatin1String("library:")))
        return tr("library “%1”").arg(source.mid(8));
    if (source == QLatin1String("default"))
        return tr("the input clip");
    if (source.startsWith(QLatin1Char('g'))) {
        const qsizetype colon = source.indexOf(QLatin1Char(':'));
        bool okG = false, okI = false;
        const int g = source.mid(1, colon - 1).toInt(&okG);
        const int i = source.mid(colon + 1).toInt(&okI);
        if (colon > 1 && okG && okI)
            return tr("generation %1 · #%2").arg(g).arg(i);
    }
    return source;
}

QString InspectorPanel::geneValue(const Gene& gene, double value)
{
    return figureWithUnit(value, gene.unit);
}

void InspectorPanel::showEmpty(const QString& text)
{
    mIndividual = -1;
    mEmpty->setText(text);
    mPages->setCurrentWidget(mEmpty);
    mGenes->clear();
    mScores->clear();
}

bool InspectorPanel::isEmptyState() const
{
    return mPages->currentWidget() == mEmpty;
}

QString InspectorPanel::emptyText() const
{
    return mEmpty->text();
}

QString InspectorPanel::title() const
{
    return mTitle->text();
}

QString InspectorPanel::parentsText() const
{
    return mParents->text();
}

void InspectorPanel::setIndividual(const EvolutionSession* session, int individual)
{
    if (!session || session->current() < 0) {
        showEmpty(tr("Breed a first generation (N); then click a character to see its values and what the filters "
                     "said of it."));
        return;
    }
    const Generation& g = session->currentGeneration();
    if (individual < 0 || individual >= int(g.individuals.size())) {
        showEmpty(tr("Click a character in the grid to see its values and what the filters said of it."));
        return;
    }
    mIndividual = individual;
    mPages->setCurrentIndex(1);
    const Individual& ind = g.individuals[size_t(individual)];

    QString state, detail;
    if (ind.elite) {
        state = tr("kept from the parents");
        detail = tr("A selected parent, carried over unchanged.");
    } else if (ind.bestEffort) {
        state = tr("best effort");
        detail = tr("All %1 tries failed a filter; the least bad one is shown.").arg(ind.tries);
    } else if (ind.tries > 1) {
        state = tr("replaced on try %1").arg(ind.tries);
        detail = ind.tries == 2 ? tr("An earlier child for this place failed a filter.")
                                : tr("%1 earlier children for this place failed a filter.").arg(ind.tries - 1);
    } else {
        state = tr("passed on the first try");
    }
    mTitle->setText(tr("#%1 — %2").arg(individual).arg(state));
    mState->setText(detail);
    mState->setVisible(!detail.isEmpty());

    // Genes: value in the gene's unit, its range, the distance from its default.
    mGenes->clear();
    const SearchSpace& space = session->evaluator().phenotyper().space();
    for (int i = 0; i < int(space.genes.size()) && i < int(ind.genome.size()); ++i) {
        const Gene& gene = space.genes[size_t(i)];
        const double value = ind.genome[size_t(i)];
        auto* item = new QTreeWidgetItem(mGenes);
        item->setText(0, gene.name);
        item->setText(1, geneValue(gene, value));
        item->setText(2, tr("%1 to %2").arg(geneValue(gene, gene.minimum), geneValue(gene, gene.maximum)));
        item->setText(3, signedValue(value - gene.defaultValue, gene.unit));
        const double span = gene.maximum - gene.minimum;
        if (span > 0)
            item->setToolTip(3, tr("%1 % of the gene's range from its default")
                                    .arg(roundedFigure(100.0 * std::abs(value - gene.defaultValue) / span)));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        item->setTextAlignment(3, Qt::AlignRight | Qt::AlignVCenter);
    }

    // Filters: against the settings this generation was bred with.
    mScores->clear();
    const FilterApplicability& applicable = session->evaluator().applicability();
    for (const FilterDescriptor& d : filterTable()) {
        auto* item = new QTreeWidgetItem(mScores);
        const QString unit = QString::fromUtf8(d.unit);
        item->setText(0, tr(d.label));
        if (!d.applicable(applicable)) {
            item->setText(3, tr("not applicable"));
            item->setText(4, d.note(applicable));
            item->setToolTip(4, d.note(applicable));
            continue;
        }
        if (!d.enabled(g.filters)) {
            item->setText(3, tr("off"));
            item->setText(4, tr("switched off when this generation was bred"));
            continue;
        }
        item->setText(1, figureWithUnit(d.score(ind.scores), unit));
        item->setText(2, figureWithUnit(d.tolerance(g.filters), unit));
        const bool pass = d.pass(ind.scores);
        item->setText(3, pass ? tr("pass") : tr("fail"));
        item->setForeground(3, pass ? palette().text() : QBrush(QColor(200, 40, 40)));
        QStringList why;
        if (d.worstFrame(ind.scores) >= 0)
            why << tr("worst at frame %1").arg(d.worstFrame(ind.scores));
        if (d.id == FilterId::Collision && !ind.scores.collisionPair.isEmpty())
            why << ind.scores.collisionPair;
        item->setText(4, why.join(QStringLiteral(", ")));
        item->setToolTip(4, item->text(4));
        item->setTextAlignment(1, Qt::AlignRight | Qt::AlignVCenter);
        item->setTextAlignment(2, Qt::AlignRight | Qt::AlignVCenter);
    }

    QStringList parents;
    for (int p : ind.parents)
        if (p >= 0 && p < int(g.parents.size()))
            parents << parentName(g.parents[size_t(p)].source);
    mParents->setText(ind.elite            ? tr("Parent: itself, carried over from the selection")
                      : parents.isEmpty() ? tr("Parents: none recorded")
                                        : (parents.size() == 1 ? tr("Parent: %1") : tr("Parents: %1"))
                                              .arg(parents.join(QStringLiteral(" × "))));
}

} // namespace evo
