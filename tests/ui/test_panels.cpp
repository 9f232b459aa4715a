// The population view's docks on a real session of the bundled sample, without the 3D grid
// (offscreen): the flat history, the library's rows, sorting and renaming, the inspector's
// genes and filter scores with their units, the dock fields' words and figures.

#include "ui/evolutionpanels.h"
#include "ui/figures.h"
#include "ui/historypanels.h"
#include "ui/inspectorpanel.h"
#include "tests/support/testdata.h"

#include "libevo/deform/starterspace.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/io/sessionfile.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace evo;

namespace {

// The sample's session, seeded: generation 0, generation 1 from #4 of it, then back to 0 and
// generation 2 from #9 of it (a branch).
std::unique_ptr<EvolutionSession> branchedSession()
{
    auto project = loadProject(QStringLiteral(EVO_SAMPLE_DIR "/walk.motionevo"));
    EXPECT_TRUE(project.ok()) << qPrintable(project.error().toString());
    if (!project)
        return {};
    auto opened = openSession(project.value(), 7);
    EXPECT_TRUE(opened.ok()) << qPrintable(opened.error().toString());
    if (!opened)
        return {};
    auto session = std::make_unique<EvolutionSession>(std::move(opened.value()));
    EXPECT_TRUE(session->breed({}).ok());
    EXPECT_TRUE(session->breed({4}).ok());
    EXPECT_TRUE(session->backstep(0).ok());
    EXPECT_TRUE(session->breed({9}).ok());
    return session;
}

// The number in a figure with a unit ("12.5°", "3 cm"), as written.
double numberIn(const QString& text, const QString& unit)
{
    QString number = text;
    number.chop(unit.size());
    return QLocale().toDouble(number.trimmed().replace(QChar(0x2212), QLatin1Char('-')));
}

} // namespace

TEST(Panels, FiguresAreRoundedForReading)
{
    EXPECT_EQ(roundedFigure(135.354), QStringLiteral("135"));
    EXPECT_EQ(roundedFigure(3.0), QStringLiteral("3"));
    EXPECT_EQ(roundedFigure(2.96), QStringLiteral("2.96"));
    EXPECT_EQ(roundedFigure(0.25), QStringLiteral("0.25"));
    EXPECT_EQ(roundedFigure(0.041349), QStringLiteral("0.0413"));
    EXPECT_EQ(roundedFigure(123456.0), QStringLiteral("123000"));
    EXPECT_EQ(roundedFigure(-1.5), QStringLiteral("-1.5"));
    EXPECT_EQ(roundedFigure(0.0), QStringLiteral("0"));
    EXPECT_EQ(figureWithUnit(3.0, QStringLiteral("cm")), QStringLiteral("3 cm"));
    EXPECT_EQ(figureWithUnit(12.54, QStringLiteral("°")), QStringLiteral("12.5°"));
    EXPECT_EQ(figureWithUnit(40.0, QStringLiteral("%")), QStringLiteral("40%"));
    EXPECT_EQ(figureWithUnit(2.0, QStringLiteral("frames")), QStringLiteral("2 frames"));
}

// One flat row per generation, in the order bred: "from N", the parents, what was bred; the
// branch marked; the current one bold; a click asks for that generation.
TEST(Panels, TheHistoryIsOneFlatRowPerGeneration)
{
    auto session = branchedSession();
    ASSERT_TRUE(session);
    HistoryPanel panel;
    std::vector<int> asked;
    panel.setHistory(session.get(), [&asked](int g) {
        asked.push_back(g);
        QPixmap picture(8, 8);
        picture.fill(Qt::red);
        return QIcon(picture);
    });
    EXPECT_EQ(asked, (std::vector<int>{0, 1, 2}));
    QTreeWidget* tree = panel.tree();
    ASSERT_EQ(tree->topLevelItemCount(), 3);
    EXPECT_EQ(tree->indentation(), 0);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(tree->topLevelItem(i)->childCount(), 0);
        EXPECT_EQ(tree->topLevelItem(i)->data(0, Qt::UserRole).toInt(), i);
        EXPECT_FALSE(tree->topLevelItem(i)->icon(0).isNull());
    }
    // What each generation's individuals say, counted here from the session.
    auto bred = [&](int g) {
        int replaced = 0, best = 0;
        for (const Individual& ind : session->generations()[size_t(g)].individuals) {
            replaced += ind.tries > 1 && !ind.bestEffort;
            best += ind.bestEffort;
        }
        QString text = QStringLiteral("25 bred");
        if (replaced)
            text += QStringLiteral(", %1 replaced").arg(replaced);
        if (best)
            text += QStringLiteral(", %1 best effort").arg(best);
        return text;
    };
    EXPECT_EQ(tree->topLevelItem(0)->text(0), QStringLiteral("Generation 0 · from the input · ") + bred(0));
    EXPECT_EQ(tree->topLevelItem(1)->text(0), QStringLiteral("Generation 1 · from 0 · 1 parent · ") + bred(1));
    // Generation 2 was bred from 0, not from the row above it: a branch.
    EXPECT_EQ(tree->topLevelItem(2)->text(0), QStringLiteral("↳ Generation 2 · from 0 · 1 parent · ") + bred(2));
    EXPECT_TRUE(tree->topLevelItem(2)->toolTip(0).startsWith(QStringLiteral("A branch: bred from generation 0")));
    EXPECT_TRUE(tree->topLevelItem(2)->font(0).bold());
    EXPECT_FALSE(tree->topLevelItem(1)->font(0).bold());
    EXPECT_EQ(tree->currentItem(), tree->topLevelItem(2));

    QSignalSpy activated(&panel, &HistoryPanel::generationActivated);
    emit tree->itemClicked(tree->topLevelItem(1), 0);
    ASSERT_EQ(activated.count(), 1);
    EXPECT_EQ(activated.at(0).at(0).toInt(), 1);

    // A generation with replacements and best efforts says so.
    Generation g;
    g.id = 7;
    g.parentGeneration = 5;
    g.parents.resize(3);
    g.individuals.resize(25);
    for (int i = 0; i < 4; ++i)
        g.individuals[size_t(i)].tries = 3;
    g.individuals[4].tries = 8;
    g.individuals[4].bestEffort = true;
    EXPECT_EQ(HistoryPanel::describe(g), QStringLiteral("Generation 7 · from 5 · 3 parents · 25 bred, 4 replaced, 1 best effort"));

    panel.setHistory(nullptr, {});
    EXPECT_EQ(tree->topLevelItemCount(), 0);
}

// Library rows: the name, then where it came from and its scores with units; sorting by name,
// generation or a score; parents in library order whatever the sort; thumbnails by entry.
TEST(Panels, TheLibraryShowsOriginScoresAndSorts)
{
    auto session = branchedSession();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->addToLibrary(3, QStringLiteral("Zed walk")).ok());
    ASSERT_TRUE(session->backstep(1).ok());
    ASSERT_TRUE(session->addToLibrary(7, QStringLiteral("Alpha")).ok());
    // An entry saved before origins were kept.
    std::vector<LibraryEntry> library = session->library();
    LibraryEntry old = library[0];
    old.name = QStringLiteral("Middle");
    old.generation = -1;
    old.individual = -1;
    old.scores = {};
    library.push_back(old);
    ASSERT_TRUE(session->restore(session->generations(), library, session->current(), session->rng()).ok());

    LibraryPanel panel;
    std::vector<int> asked;
    panel.setLibrary(session.get(), [&asked](int entry) {
        asked.push_back(entry);
        QPixmap picture(8, 8);
        picture.fill(Qt::blue);
        return QIcon(picture);
    });
    EXPECT_EQ(asked, (std::vector<int>{0, 1, 2}));
    QListWidget* list = panel.list();
    ASSERT_EQ(list->count(), 3);
    EXPECT_EQ(list->item(0)->text(), QStringLiteral("Zed walk"));
    EXPECT_FALSE(list->item(0)->icon().isNull());
    const LibraryEntry& zed = session->library()[0];
    EXPECT_EQ(zed.generation, 2);
    EXPECT_EQ(zed.individual, 3);
    const QString zedLine = list->item(0)->data(Qt::UserRole + 2).toString();
    EXPECT_EQ(zedLine, QStringLiteral("generation 2 · #3 · balance %1 cm · self-collision %2 cm³ · foot skate %3 cm/s")
                           .arg(roundedFigure(zed.scores.balance), roundedFigure(zed.scores.collision),
                                roundedFigure(zed.scores.skate)));
    EXPECT_EQ(list->item(2)->data(Qt::UserRole + 2).toString(), QStringLiteral("origin unknown"));

    LibraryEntry made;
    made.generation = 4;
    made.individual = 7;
    made.scores.balance = 1.234;
    made.scores.skate = 12.5;
    EXPECT_EQ(LibraryPanel::describe(made), QStringLiteral("generation 4 · #7 · balance 1.23 cm · self-collision 0 cm³ · foot skate 12.5 cm/s"));

    auto names = [list] {
        QStringList out;
        for (int i = 0; i < list->count(); ++i)
            out << list->item(i)->text();
        return out;
    };
    list->item(0)->setCheckState(Qt::Checked); // Zed walk
    list->item(1)->setCheckState(Qt::Checked); // Alpha
    panel.setSort(LibraryPanel::Sort::Name);
    EXPECT_EQ(names(), (QStringList{QStringLiteral("Alpha"), QStringLiteral("Middle"), QStringLiteral("Zed walk")}));
    EXPECT_EQ(panel.parents(), (QStringList{QStringLiteral("Zed walk"), QStringLiteral("Alpha")}));
    EXPECT_EQ(list->item(0)->checkState(), Qt::Checked);
    EXPECT_EQ(list->item(1)->checkState(), Qt::Unchecked);
    panel.setSort(LibraryPanel::Sort::Generation); // Alpha (generation 1), Zed walk (2), unknown last
    EXPECT_EQ(names(), (QStringList{QStringLiteral("Alpha"), QStringLiteral("Zed walk"), QStringLiteral("Middle")}));
    panel.setSort(LibraryPanel::Sort::Balance);
    const double alphaBalance = session->library()[1].scores.balance;
    EXPECT_EQ(names().first(), alphaBalance <= zed.scores.balance ? QStringLiteral("Alpha") : QStringLiteral("Zed walk"));
    EXPECT_EQ(names().last(), QStringLiteral("Middle"));
    // A rebuild keeps the sort, the checks and the current entry.
    list->setCurrentRow(names().indexOf(QStringLiteral("Alpha")));
    panel.setLibrary(session.get());
    EXPECT_EQ(panel.currentName(), QStringLiteral("Alpha"));
    EXPECT_EQ(panel.parents(), (QStringList{QStringLiteral("Zed walk"), QStringLiteral("Alpha")}));
    panel.setParents({QStringLiteral("Middle")});
    EXPECT_EQ(panel.parents(), QStringList{QStringLiteral("Middle")});

    QSignalSpy sheet(&panel, &LibraryPanel::contactSheetRequested);
    QPushButton* sheetButton = nullptr;
    for (QPushButton* b : panel.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Contact Sheet…"))
            sheetButton = b;
    ASSERT_NE(sheetButton, nullptr);
    sheetButton->click();
    EXPECT_EQ(sheet.count(), 1);
}

// F2 on the library's list opens the name for editing in place; Enter asks to rename.
TEST(Panels, F2RenamesALibraryEntryInPlace)
{
    auto session = branchedSession();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->addToLibrary(3, QStringLiteral("Four")).ok());
    LibraryPanel panel;
    panel.setLibrary(session.get());
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    QListWidget* list = panel.list();
    list->setFocus();
    list->setCurrentRow(0);
    QSignalSpy renamed(&panel, &LibraryPanel::renameRequested);
    QTest::keyClick(list, Qt::Key_F2);
    QApplication::processEvents();
    auto* editor = list->findChild<QLineEdit*>(); // the item editor, over the row
    ASSERT_NE(editor, nullptr);
    EXPECT_TRUE(editor->isVisible());
    EXPECT_EQ(editor->text(), QStringLiteral("Four"));
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("Strut"));
    QTest::keyClick(editor, Qt::Key_Return);
    EXPECT_TRUE(QTest::qWaitFor([&] { return renamed.count() == 1; }, 2000));
    ASSERT_EQ(renamed.count(), 1);
    EXPECT_EQ(renamed.at(0).at(0).toString(), QStringLiteral("Four"));
    EXPECT_EQ(renamed.at(0).at(1).toString(), QStringLiteral("Strut"));
}

TEST(Panels, TheInspectorSaysWhatAnIndividualIs)
{
    InspectorPanel panel;
    EXPECT_TRUE(panel.isEmptyState());
    EXPECT_TRUE(panel.emptyText().contains(QStringLiteral("breed")));
    panel.setIndividual(nullptr, 3);
    EXPECT_TRUE(panel.isEmptyState());
    EXPECT_EQ(panel.individual(), -1);

    auto session = branchedSession();
    ASSERT_TRUE(session);
    panel.setIndividual(session.get(), -1);
    EXPECT_TRUE(panel.isEmptyState());
    EXPECT_EQ(panel.emptyText(), QStringLiteral("Click a character in the grid to see its values and what the filters said of it."));

    const Generation& g = session->currentGeneration(); // generation 2, from g0:9
    const int i = 5;
    const Individual& ind = g.individuals[size_t(i)];
    panel.setIndividual(session.get(), i);
    EXPECT_FALSE(panel.isEmptyState());
    const QString state = ind.bestEffort ? QStringLiteral("best effort")
                          : ind.tries > 1 ? QStringLiteral("replaced on try %1").arg(ind.tries)
                                          : QStringLiteral("passed on the first try");
    EXPECT_EQ(panel.title(), QStringLiteral("#5 — ") + state);
    EXPECT_EQ(panel.parentsText(), QStringLiteral("Parent: generation 0 · #9"));

    // Genes: value with its unit, the range, the distance from the default.
    const SearchSpace& space = session->evaluator().phenotyper().space();
    QTreeWidget* genes = panel.geneTable();
    ASSERT_EQ(genes->topLevelItemCount(), int(space.genes.size()));
    int degrees = 0, percent = 0, frames = 0;
    for (int k = 0; k < genes->topLevelItemCount(); ++k) {
        const Gene& gene = space.genes[size_t(k)];
        const QTreeWidgetItem* row = genes->topLevelItem(k);
        EXPECT_EQ(row->text(0), gene.name);
        const QString value = row->text(1);
        EXPECT_TRUE(value.endsWith(gene.unit)) << value.toStdString();
        // Three significant digits of the real value.
        const double v = ind.genome[size_t(k)];
        EXPECT_NEAR(numberIn(value, gene.unit), v, std::max(1e-9, std::abs(v) * 5e-3)) << value.toStdString();
        EXPECT_EQ(row->text(2), QStringLiteral("%1 to %2").arg(figureWithUnit(gene.minimum, gene.unit), figureWithUnit(gene.maximum, gene.unit)));
        const double off = v - gene.defaultValue;
        const QString from = row->text(3);
        EXPECT_NEAR(numberIn(from.mid(from.startsWith(QStringLiteral("0")) ? 0 : 1), gene.unit) * (from.startsWith(QChar(0x2212)) ? -1 : 1),
                    off, std::max(1e-3, std::abs(off) * 5e-3)) << from.toStdString();
        degrees += gene.unit == QStringLiteral("°");
        percent += gene.unit == QStringLiteral("%");
        frames += gene.unit == QStringLiteral("frames");
    }
    EXPECT_EQ(degrees, 38); // the sample's genes, by unit
    EXPECT_EQ(percent, 16);
    EXPECT_EQ(frames, 3);
    // A literal one: 12.54° shows as "12.5°".
    Gene knee;
    knee.unit = QStringLiteral("°");
    EXPECT_EQ(InspectorPanel::geneValue(knee, 12.54), QStringLiteral("12.5°"));

    // Filter scores against the generation's tolerances, in their units.
    QTreeWidget* scores = panel.scoreTable();
    ASSERT_EQ(scores->topLevelItemCount(), 3);
    const QTreeWidgetItem* balance = scores->topLevelItem(0);
    EXPECT_EQ(balance->text(0), QStringLiteral("Balance"));
    EXPECT_EQ(balance->text(1), figureWithUnit(ind.scores.balance, QStringLiteral("cm")));
    EXPECT_TRUE(balance->text(1).endsWith(QStringLiteral(" cm")));
    EXPECT_EQ(balance->text(2), figureWithUnit(g.filters.balance.tolerance, QStringLiteral("cm")));
    EXPECT_EQ(balance->text(3), ind.scores.balancePass ? QStringLiteral("pass") : QStringLiteral("fail"));
    EXPECT_EQ(scores->topLevelItem(1)->text(0), QStringLiteral("Self-collision"));
    EXPECT_TRUE(scores->topLevelItem(1)->text(2).endsWith(QStringLiteral(" cm³")));
    // Foot skate is off by default: said so, no figure.
    const QTreeWidgetItem* skate = scores->topLevelItem(2);
    EXPECT_FALSE(g.filters.skate.enabled);
    EXPECT_EQ(skate->text(3), QStringLiteral("off"));
    EXPECT_TRUE(skate->text(1).isEmpty());

    QSignalSpy open(&panel, &InspectorPanel::openInEditorRequested);
    for (QPushButton* b : panel.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Open in Editor"))
            b->click();
    ASSERT_EQ(open.count(), 1);
    EXPECT_EQ(open.at(0).at(0).toInt(), 5);
}

// A generation bred with no tolerance at all: every child fails, and the inspector says why
// (the worst frame, the bone pair) and that the one shown is a best effort.
TEST(Panels, TheInspectorSaysWhyAChildFailed)
{
    auto session = branchedSession();
    ASSERT_TRUE(session);
    ASSERT_TRUE(session->addToLibrary(2, QStringLiteral("Proud walk")).ok());
    session->filters.balance.tolerance = 0.0;
    session->filters.collision.tolerance = 0.0;
    session->filters.maxTries = 2;
    session->ga.populationSize = 6;
    ASSERT_TRUE(session->breed({1}, {QStringLiteral("Proud walk")}).ok());
    const Generation& g = session->currentGeneration();
    int failing = -1;
    for (int i = 0; i < int(g.individuals.size()) && failing < 0; ++i)
        if (!g.individuals[size_t(i)].scores.balancePass && g.individuals[size_t(i)].scores.balanceFrame >= 0)
            failing = i;
    ASSERT_GE(failing, 0) << "no child failed balance with a tolerance of 0 cm";
    const Individual& ind = g.individuals[size_t(failing)];
    InspectorPanel panel;
    panel.setIndividual(session.get(), failing);
    EXPECT_TRUE(ind.bestEffort);
    EXPECT_EQ(panel.title(), QStringLiteral("#%1 — best effort").arg(failing));
    const QTreeWidgetItem* balance = panel.scoreTable()->topLevelItem(0);
    EXPECT_EQ(balance->text(2), QStringLiteral("0 cm"));
    EXPECT_EQ(balance->text(3), QStringLiteral("fail"));
    EXPECT_EQ(balance->text(4), QStringLiteral("worst at frame %1").arg(ind.scores.balanceFrame));
    const QTreeWidgetItem* collision = panel.scoreTable()->topLevelItem(1);
    if (!ind.scores.collisionPass && !ind.scores.collisionPair.isEmpty()) {
        EXPECT_TRUE(collision->text(4).endsWith(ind.scores.collisionPair));
        EXPECT_TRUE(collision->text(4).contains(QStringLiteral("×")));
    }
    // Its parents by name: the individual of generation 2 and the library motion.
    QStringList expected;
    for (int p : ind.parents)
        expected << (g.parents[size_t(p)].source.startsWith(QStringLiteral("library:")) ? QStringLiteral("library “Proud walk”")
                                                                                        : QStringLiteral("generation 2 · #1"));
    EXPECT_EQ(panel.parentsText(), (expected.size() == 1 ? QStringLiteral("Parent: ") : QStringLiteral("Parents: ")) + expected.join(QStringLiteral(" × ")));
    EXPECT_EQ(InspectorPanel::parentName(QStringLiteral("g3:7")), QStringLiteral("generation 3 · #7"));
    EXPECT_EQ(InspectorPanel::parentName(QStringLiteral("library:Proud walk")), QStringLiteral("library “Proud walk”"));
    EXPECT_EQ(InspectorPanel::parentName(QStringLiteral("default")), QStringLiteral("the input clip"));
}

// A clip the filters cannot judge (two bones, no feet): each filter says why, in words.
TEST(Panels, TheInspectorSaysWhyAFilterDoesNotApply)
{
    const Clip bones = test::loadOrFail(QStringLiteral(EVO_TEST_DATA "/two_bones.dae")).clip;
    auto space = starterSearchSpace(bones);
    ASSERT_TRUE(space.ok()) << qPrintable(space.error().toString());
    auto created = EvolutionSession::create(space.value(), bones, 3);
    ASSERT_TRUE(created.ok()) << qPrintable(created.error().toString());
    EvolutionSession& session = created.value();
    session.ga.populationSize = 4;
    ASSERT_TRUE(session.breed({}).ok());
    const FilterApplicability& a = session.evaluator().applicability();
    ASSERT_FALSE(a.balance);
    ASSERT_FALSE(a.collision);
    InspectorPanel panel;
    panel.setIndividual(&session, 0);
    EXPECT_EQ(panel.title(), QStringLiteral("#0 — passed on the first try"));
    EXPECT_EQ(panel.parentsText(), QStringLiteral("Parent: the input clip"));
    const QTreeWidgetItem* balance = panel.scoreTable()->topLevelItem(0);
    EXPECT_EQ(balance->text(3), QStringLiteral("not applicable"));
    EXPECT_EQ(balance->text(4), a.balanceNote);
    EXPECT_FALSE(a.balanceNote.isEmpty());
    EXPECT_TRUE(balance->text(1).isEmpty()); // no score that means nothing
    const QTreeWidgetItem* collision = panel.scoreTable()->topLevelItem(1);
    EXPECT_EQ(collision->text(3), QStringLiteral("not applicable"));
    EXPECT_EQ(collision->text(4), a.collisionNote);
}

// The docks' fields: percentages and units, a tooltip on each, no paper references.
TEST(Panels, DockFieldsSpeakToDesigners)
{
    GaPanel ga;
    GaSettings s;
    s.crossoverProbability = 0.25;
    ga.setSettings(s);
    const auto boxes = ga.findChildren<QDoubleSpinBox*>();
    ASSERT_EQ(boxes.size(), 3);
    EXPECT_EQ(boxes[0]->text(), QStringLiteral("25 %"));
    EXPECT_EQ(ga.findChild<QSpinBox*>()->text(), QStringLiteral("25 characters"));
    boxes[1]->setValue(40); // mutation
    EXPECT_DOUBLE_EQ(ga.settings().mutationProbability, 0.4);
    EXPECT_DOUBLE_EQ(ga.settings().crossoverProbability, 0.25);

    FilterPanel filters;
    const Clip walk = test::loadOrFail(QStringLiteral(EVO_SAMPLE_DIR "/walk.bvh")).clip;
    FilterSettings f = FilterSettings::defaults(walk);
    f.collision.tolerance = 135.354;
    f.balance.tolerance = 3.0;
    filters.setSettings(f, f, walk);
    QDoubleSpinBox* collision = nullptr;
    QDoubleSpinBox* balance = nullptr;
    for (QDoubleSpinBox* box : filters.findChildren<QDoubleSpinBox*>()) {
        if (box->suffix() == QStringLiteral(" cm³"))
            collision = box;
        if (box->suffix() == QStringLiteral(" cm"))
            balance = box;
    }
    ASSERT_NE(collision, nullptr);
    ASSERT_NE(balance, nullptr);
    EXPECT_EQ(collision->text(), QStringLiteral("135 cm³"));
    EXPECT_EQ(balance->text(), QStringLiteral("3 cm"));
    EXPECT_DOUBLE_EQ(filters.settings().collision.tolerance, 135.354); // shown rounded, kept exact
    // Planted feet: on as the defaults say, one edit when unticked, the rest kept.
    QCheckBox* plant = nullptr;
    for (QCheckBox* box : filters.findChildren<QCheckBox*>())
        if (box->text() == QStringLiteral("Plant the feet before judging"))
            plant = box;
    ASSERT_NE(plant, nullptr);
    EXPECT_TRUE(plant->isChecked());
    int edits = 0;
    QObject::connect(&filters, &FilterPanel::edited, [&edits](int) { ++edits; });
    plant->setChecked(false);
    EXPECT_FALSE(filters.settings().footLock);
    EXPECT_EQ(edits, 1);
    EXPECT_DOUBLE_EQ(filters.settings().collision.tolerance, 135.354);

    for (QWidget* panel : std::initializer_list<QWidget*>{&ga, &filters}) {
        for (QWidget* w : panel->findChildren<QWidget*>()) {
            const bool field = qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QAbstractButton*>(w) || qobject_cast<QGroupBox*>(w);
            if (field)
                EXPECT_FALSE(w->toolTip().isEmpty()) << w->metaObject()->className() << " " << w->objectName().toStdString();
            for (const QString& text : {w->toolTip(), qobject_cast<QLabel*>(w) ? qobject_cast<QLabel*>(w)->text() : QString(),
                                        qobject_cast<QAbstractButton*>(w) ? qobject_cast<QAbstractButton*>(w)->text() : QString()}) {
                EXPECT_FALSE(text.contains(QStringLiteral("§"))) << text.toStdString();
                EXPECT_FALSE(text.contains(QStringLiteral("seed"), Qt::CaseInsensitive)) << text.toStdString();
            }
        }
    }
}

// Which keys a dock's field gives up to the window: the window's commands, not what a number
// is typed with.
TEST(Panels, FieldsGiveTheWindowItsKeys)
{
    GaPanel panel;
    QSpinBox* size = panel.findChild<QSpinBox*>();
    ASSERT_NE(size, nullptr);
    auto claimed = [size](int key, Qt::KeyboardModifiers mods, const QString& text = {}) {
        QKeyEvent e(QEvent::ShortcutOverride, key, mods, text);
        e.ignore();
        QApplication::sendEvent(size, &e);
        return e.isAccepted();
    };
    EXPECT_FALSE(claimed(Qt::Key_N, Qt::NoModifier, QStringLiteral("n")));
    EXPECT_FALSE(claimed(Qt::Key_Space, Qt::NoModifier, QStringLiteral(" ")));
    EXPECT_FALSE(claimed(Qt::Key_Z, Qt::ControlModifier));
    EXPECT_FALSE(claimed(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier));
    EXPECT_FALSE(claimed(Qt::Key_Y, Qt::ControlModifier));
    EXPECT_FALSE(claimed(Qt::Key_1, Qt::ControlModifier));
    // Typing and editing the number stay with the field.
    EXPECT_TRUE(claimed(Qt::Key_7, Qt::NoModifier, QStringLiteral("7")));
    EXPECT_TRUE(claimed(Qt::Key_A, Qt::ControlModifier)); // select the field's text
    EXPECT_TRUE(claimed(Qt::Key_Backspace, Qt::NoModifier));

    // Enter hands focus back: editingDone() once the field has its value.
    QSignalSpy done(&panel, &GaPanel::editingDone);
    QSignalSpy edited(&panel, &GaPanel::edited);
    size->selectAll();
    QTest::keyClicks(size, QStringLiteral("12"));
    QTest::keyClick(size, Qt::Key_Return);
    EXPECT_TRUE(QTest::qWaitFor([&done] { return done.count() == 1; }, 1000));
    EXPECT_EQ(panel.settings().populationSize, 12);
    EXPECT_GE(edited.count(), 1);
    EXPECT_EQ(edited.last().at(0).toInt(), 0); // the population field
}
