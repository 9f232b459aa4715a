// The real main window's keys, under X: every shortcut of every action (menus, the population
// view's commands, docks) unique where they can both fire, none set empty; Redo by
// Ctrl+Shift+Z and by Ctrl+Y; and after a dock's spin box was edited, undo, redo, N and Space
// still reach the window, not the field.

#include "ui/document.h"
#include "ui/evolutionpanels.h"
#include "ui/historypanels.h"
#include "ui/mainwindow.h"
#include "ui/populationview.h"
#include "ui/render/playback.h"
#include "tests/support/testdata.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QSet>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>
#include <gtest/gtest.h>

#include <map>

using namespace evo;

namespace {

struct Fixture {
    MainWindow window;
    PopulationView* view = nullptr;
    Document* doc = nullptr;

    explicit Fixture(MainWindow::View shown = MainWindow::View::Population)
    {
        EXPECT_TRUE(window.openFile(QStringLiteral(":/samples/walk.motionevo"), true));
        window.setView(shown);
        window.resize(1280, 800);
        window.show();
        window.activateWindow();
        EXPECT_TRUE(QTest::qWaitForWindowActive(&window));
        view = window.populationView();
        doc = window.document();
    }
};

// Every action reachable from the window: its children and those added to any widget in it.
QList<QAction*> everyAction(QWidget* window)
{
    QList<QAction*> out;
    QSet<QAction*> seen;
    auto add = [&](QAction* a) {
        if (a && !seen.contains(a)) {
            seen.insert(a);
            out << a;
        }
    };
    for (QAction* a : window->findChildren<QAction*>())
        add(a);
    for (QAction* a : window->actions())
        add(a);
    for (QWidget* w : window->findChildren<QWidget*>())
        for (QAction* a : w->actions())
            add(a);
    return out;
}

// The widgets an action's shortcut listens on.
QList<QWidget*> owners(QAction* a)
{
    QList<QWidget*> out;
    for (QObject* o : a->associatedObjects())
        if (auto* w = qobject_cast<QWidget*>(o))
            out << w;
    return out;
}

// Whether two actions' shortcuts can be live at the same time: one is window- or
// application-wide, or both watch related widgets.
bool overlap(QAction* a, QAction* b)
{
    auto local = [](QAction* x) {
        return x->shortcutContext() == Qt::WidgetShortcut || x->shortcutContext() == Qt::WidgetWithChildrenShortcut;
    };
    if (!local(a) || !local(b))
        return true;
    for (QWidget* wa : owners(a))
        for (QWidget* wb : owners(b))
            if (wa == wb || wa->isAncestorOf(wb) || wb->isAncestorOf(wa))
                return true;
    return false;
}

} // namespace

TEST(Shortcuts, EveryKeyIsUniqueAndNoneIsEmpty)
{
    Fixture f;
    const QList<QAction*> actions = everyAction(&f.window);
    // The population view's commands are among them (Breed is N).
    bool breed = false;
    for (QAction* a : f.view->viewActions())
        breed |= actions.contains(a) && a->shortcut() == QKeySequence(Qt::Key_N);
    EXPECT_TRUE(breed);

    std::map<QString, QList<QAction*>> byKey;
    int keys = 0;
    for (QAction* a : actions) {
        const QList<QKeySequence> shortcuts = a->shortcuts();
        QSet<QString> own;
        for (const QKeySequence& k : shortcuts) {
            const QString text = k.toString(QKeySequence::PortableText);
            EXPECT_FALSE(k.isEmpty()) << "an empty shortcut set on " << a->text().toStdString();
            EXPECT_FALSE(own.contains(text)) << a->text().toStdString() << " lists " << text.toStdString() << " twice";
            own.insert(text);
            byKey[text] << a;
            ++keys;
        }
    }
    EXPECT_GE(keys, 20);
    for (const auto& [key, list] : byKey)
        for (int i = 0; i < list.size(); ++i)
            for (int j = i + 1; j < list.size(); ++j)
                EXPECT_FALSE(overlap(list[i], list[j]))
                    << key.toStdString() << ": " << list[i]->text().toStdString() << " and " << list[j]->text().toStdString();

    // Redo has exactly Ctrl+Shift+Z and Ctrl+Y; the view switch is Ctrl+1 / Ctrl+2, not F2.
    QAction* redo = nullptr;
    for (QAction* a : actions)
        if (a->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::Key_Y)))
            redo = a;
    ASSERT_NE(redo, nullptr);
    EXPECT_EQ(redo->shortcuts(), (QList<QKeySequence>{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)}));
    EXPECT_EQ(byKey.count(QStringLiteral("F2")), 0u);
    ASSERT_EQ(byKey.count(QStringLiteral("Ctrl+1")), 1u);
    QTest::keyClick(&f.window, Qt::Key_1, Qt::ControlModifier);
    EXPECT_EQ(f.window.view(), MainWindow::View::Editor);
    QTest::keyClick(&f.window, Qt::Key_2, Qt::ControlModifier);
    EXPECT_EQ(f.window.view(), MainWindow::View::Population);
}

TEST(Shortcuts, RedoByCtrlShiftZAndByCtrlY)
{
    Fixture f;
    QSpinBox* size = f.view->gaPanel()->findChild<QSpinBox*>();
    ASSERT_NE(size, nullptr);
    const int start = f.doc->undoStack()->index();
    size->setValue(9); // an undoable edit
    ASSERT_EQ(f.doc->undoStack()->index(), start + 1);
    f.doc->undoStack()->undo();
    ASSERT_EQ(f.view->session()->ga.populationSize, 25);

    QWidget* target = QApplication::focusWidget() ? QApplication::focusWidget() : &f.window;
    QTest::keyClick(target, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(f.doc->undoStack()->index(), start + 1);
    EXPECT_EQ(f.view->session()->ga.populationSize, 9);

    f.doc->undoStack()->undo();
    ASSERT_EQ(f.doc->undoStack()->index(), start);
    target = QApplication::focusWidget() ? QApplication::focusWidget() : &f.window;
    QTest::keyClick(target, Qt::Key_Y, Qt::ControlModifier);
    EXPECT_EQ(f.doc->undoStack()->index(), start + 1);
    EXPECT_EQ(f.view->session()->ga.populationSize, 9);
}

// Typed into the Breeding dock's spin box, then the window's keys: Ctrl+Z undoes the document's
// step (not the field's text), the redo keys redo it, Enter hands focus back, P plays, N breeds,
// Space picks.
TEST(Shortcuts, KeysReachTheWindowFromADockField)
{
    Fixture f;
    QSpinBox* size = f.view->gaPanel()->findChild<QSpinBox*>();
    ASSERT_NE(size, nullptr);
    size->setFocus();
    ASSERT_TRUE(QTest::qWaitFor([size] { return size->hasFocus(); }, 2000));
    const int start = f.doc->undoStack()->index();
    size->selectAll();
    QTest::keyClicks(size, QStringLiteral("9"));
    EXPECT_EQ(size->value(), 9);
    EXPECT_EQ(f.view->session()->ga.populationSize, 9);
    ASSERT_EQ(f.doc->undoStack()->index(), start + 1);

    QTest::keyClick(size, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(f.doc->undoStack()->index(), start);
    EXPECT_EQ(f.view->session()->ga.populationSize, 25);
    EXPECT_EQ(size->value(), 25);
    QTest::keyClick(size, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    EXPECT_EQ(f.doc->undoStack()->index(), start + 1);
    EXPECT_EQ(size->value(), 9);
    QTest::keyClick(size, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_EQ(size->value(), 25);
    QTest::keyClick(size, Qt::Key_Y, Qt::ControlModifier);
    EXPECT_EQ(f.doc->undoStack()->index(), start + 1);
    EXPECT_EQ(size->value(), 9);

    // A tolerance in the Filters dock, the same way.
    QDoubleSpinBox* tolerance = nullptr;
    for (QDoubleSpinBox* box : f.view->filterPanel()->findChildren<QDoubleSpinBox*>())
        if (box->suffix() == QStringLiteral(" cm"))
            tolerance = box;
    ASSERT_NE(tolerance, nullptr);
    const double before = f.view->session()->filters.balance.tolerance;
    tolerance->setFocus();
    tolerance->selectAll();
    QTest::keyClicks(tolerance, QStringLiteral("7"));
    EXPECT_DOUBLE_EQ(f.view->session()->filters.balance.tolerance, 7.0);
    QSignalSpy done(f.view->filterPanel(), &FilterPanel::editingDone);
    QTest::keyClick(tolerance, Qt::Key_Return);
    EXPECT_TRUE(QTest::qWaitFor([&done] { return done.count() == 1; }, 1000));
    QTest::keyClick(tolerance, Qt::Key_Z, Qt::ControlModifier);
    EXPECT_DOUBLE_EQ(f.view->session()->filters.balance.tolerance, before);

    // In the population view P plays (or pauses), N breeds and Space picks the keyboard's
    // individual: none of them goes into the field.
    const bool playing = f.window.playback()->isPlaying();
    QTest::keyClick(size, Qt::Key_P);
    EXPECT_NE(f.window.playback()->isPlaying(), playing);
    const size_t generations = f.view->session()->generations().size();
    QTest::keyClick(size, Qt::Key_N);
    EXPECT_TRUE(QTest::qWaitFor([&] { return !f.view->isBreeding() && f.view->session()->generations().size() == generations + 1; },
                                30000));
    EXPECT_EQ(f.view->session()->currentGeneration().individuals.size(), 9u);
    ASSERT_TRUE(f.view->selection().empty());
    size->setFocus();
    QTest::keyClick(size, Qt::Key_Space);
    EXPECT_EQ(f.view->selection(), std::vector<int>{0});
    EXPECT_EQ(size->value(), 9);
}

// F2 in the library dock of the real window renames in place (it used to switch to the editor).
TEST(Shortcuts, F2RenamesInTheLibrary)
{
    Fixture f;
    f.view->breed();
    ASSERT_TRUE(QTest::qWaitFor([&f] { return !f.view->isBreeding() && f.view->session()->current() == 0; }, 30000));
    f.view->setSelection({4});
    ASSERT_TRUE(f.view->saveSelectionToLibrary(QStringLiteral("Four")).ok());
    QListWidget* list = f.view->libraryPanel()->list();
    // The dock may have been closed or tabbed away by a remembered layout (tests share settings).
    for (QDockWidget* dock : f.view->findChildren<QDockWidget*>())
        if (dock->widget() == f.view->libraryPanel()) {
            dock->show();
            dock->raise();
        }
    f.window.activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(&f.window));
    list->setFocus();
    list->setCurrentRow(0);
    ASSERT_TRUE(QTest::qWaitFor([list] { return list->hasFocus(); }, 2000)) << "the library list cannot take focus";
    QTest::keyClick(list, Qt::Key_F2);
    QApplication::processEvents();
    EXPECT_EQ(f.window.view(), MainWindow::View::Population);
    auto* editor = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    ASSERT_NE(editor, nullptr);
    EXPECT_EQ(editor->text(), QStringLiteral("Four"));
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("Strut"));
    QTest::keyClick(editor, Qt::Key_Return);
    EXPECT_TRUE(QTest::qWaitFor([&f] { return f.view->session()->library()[0].name == QStringLiteral("Strut"); }, 2000));
    EXPECT_EQ(f.doc->undoStack()->undoText(), QStringLiteral("Rename “Four” to “Strut”"));
}
