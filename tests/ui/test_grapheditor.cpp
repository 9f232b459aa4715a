// The graph editor (CurveView and the channel tree's swatches) on the bundled sample and a
// real clip, offscreen: fixed channel colours, the normalized mapping, picking a curve, the
// time ruler, and every lattice on the selected channels drawn.

#include "ui/channelcolours.h"
#include "ui/channeltree.h"
#include "ui/curveview.h"
#include "ui/document.h"
#include "ui/mainwindow.h"
#include "ui/statusline.h"
#include "tests/support/testdata.h"

#include "libevo/deform/channelref.h"

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTreeWidgetItemIterator>
#include <QWheelEvent>
#include <gtest/gtest.h>

#include <algorithm>

using namespace evo;

namespace {

int channelIndex(const Document& doc, const QString& label)
{
    const auto ref = parseChannelLabel(label);
    if (!ref)
        return -1;
    const auto c = resolveChannel(doc.input().skeleton, ref.value());
    return c ? c.value() : -1;
}

int deformerIndex(const Document& doc, const QString& name)
{
    for (int d = 0; d < int(doc.space().deformers.size()); ++d)
        if (deformerName(doc.space().deformers[size_t(d)]) == name)
            return d;
    return -1;
}

// Saves the view when EVO_GRAPH_PNG names a folder (for looking at it), else nothing.
void maybeSave(CurveView& view, const char* name)
{
    const QByteArray dir = qgetenv("EVO_GRAPH_PNG");
    if (!dir.isEmpty())
        view.grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/graph-%1.png").arg(QLatin1String(name)));
}

// A frame where the drawn point of `target` (one of `channels`) is right of the legend and at
// least 12 px from every other curve's point and every lattice point of the frames around it:
// a click there picks `target`. -1 when there is none.
int clearFrame(const Document& doc, const CurveView& view, const std::vector<int>& channels, int target)
{
    const int frames = doc.input().motion.frameCount();
    for (int frame = 2; frame + 2 < frames; ++frame) {
        const QPointF at = view.curvePoint(target, frame);
        bool clear = view.plotArea().adjusted(200, 0, 0, 0).contains(at); // right of the legend
        for (int other : channels)
            for (int g = frame - 2; g <= frame + 2 && other != target; ++g)
                clear = clear && QLineF(at, view.curvePoint(other, g)).length() > 12;
        for (int d = 0; d < int(doc.space().deformers.size()); ++d)
            for (int i = 0; i < 9; ++i)
                for (int j = 0; j < 5; ++j)
                    if (auto p = view.handlePosition({d, i, j}))
                        clear = clear && QLineF(at, *p).length() > 12;
        if (clear)
            return frame;
    }
    return -1;
}

struct Fixture {
    Document doc;
    CurveView view{&doc};
    explicit Fixture(const QString& path)
    {
        const Status opened = doc.open(path);
        EXPECT_TRUE(opened.ok()) << opened.error().toString().toStdString();
        view.resize(1000, 560);
        view.show();
        QApplication::processEvents();
    }
};

} // namespace

// The channel list's switches on the CMU walk: unticking a channel hides its curve, solo draws
// the solo curves alone, and a locked channel's lattice points do not move when dragged (the
// status says why); a new project clears them.
TEST(GraphEditor, ChannelsCanBeHiddenSoloedAndLocked)
{
    MainWindow window;
    ASSERT_TRUE(window.openFile(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), true));
    window.resize(1280, 800);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ChannelTree* tree = window.channelTree();
    CurveView* view = window.curveView();
    Document& doc = *window.document();
    const int thigh = channelIndex(doc, QStringLiteral("LeftUpLeg.Xrotation")), knee = channelIndex(doc, QStringLiteral("LeftLeg.Xrotation")),
              spine = channelIndex(doc, QStringLiteral("Spine.Xrotation"));
    tree->selectChannels({thigh, knee, spine});
    ASSERT_EQ(view->channels(), (std::vector<int>{thigh, knee, spine}));

    // Hidden by its check box.
    QTreeWidgetItem* kneeRow = nullptr;
    for (QTreeWidgetItemIterator it(tree); *it; ++it)
        if ((*it)->toolTip(0) == QStringLiteral("LeftLeg.Xrotation"))
            kneeRow = *it;
    ASSERT_NE(kneeRow, nullptr);
    kneeRow->setCheckState(0, Qt::Unchecked);
    EXPECT_EQ(view->channels(), (std::vector<int>{thigh, spine}));
    kneeRow->setCheckState(0, Qt::Checked);
    EXPECT_EQ(view->channels(), (std::vector<int>{thigh, knee, spine}));

    // Solo: only the solo curves.
    tree->setChannelSolo(spine, true);
    EXPECT_EQ(view->channels(), std::vector<int>{spine});
    tree->setChannelSolo(thigh, true);
    EXPECT_EQ(view->channels(), (std::vector<int>{thigh, spine}));
    tree->setChannelSolo(spine, false);
    tree->setChannelSolo(thigh, false);
    EXPECT_EQ(view->channels(), (std::vector<int>{thigh, knee, spine}));

    // Locked: a drag on the thigh's lattice point moves nothing, and says why.
    tree->selectChannels({thigh});
    view->resize(900, 500);
    view->frameAll();
    QApplication::processEvents();
    tree->setChannelLocked(thigh, true);
    EXPECT_TRUE(tree->lockedChannels() == std::vector<int>{thigh});
    EXPECT_TRUE(tree->topLevelItem(0) != nullptr);
    int lattice = -1;
    for (int d : view->drawnLattices())
        if (std::get<LatticeDeformer>(doc.space().deformers[size_t(d)]).channels.size() == 1)
            lattice = d;
    ASSERT_GE(lattice, 0);
    const auto at = view->handlePosition({lattice, 1, 0});
    ASSERT_TRUE(at.has_value());
    const SearchSpace before = doc.space();
    QTest::mousePress(view, Qt::LeftButton, {}, at->toPoint());
    for (int dy = 5; dy <= 40; dy += 5)
        QTest::mouseMove(view, at->toPoint() - QPoint(0, dy));
    QTest::mouseRelease(view, Qt::LeftButton, {}, at->toPoint() - QPoint(0, 40));
    EXPECT_EQ(doc.space(), before);
    EXPECT_TRUE(window.statusLine()->text().startsWith(QStringLiteral("LeftUpLeg.Xrotation is locked"))) << qPrintable(window.statusLine()->text());
    ASSERT_TRUE(view->selectedHandle().has_value()); // still selected: it can be bound
    // Unlocked, the same drag moves it.
    tree->setChannelLocked(thigh, false);
    QTest::mousePress(view, Qt::LeftButton, {}, at->toPoint());
    for (int dy = 5; dy <= 40; dy += 5)
        QTest::mouseMove(view, at->toPoint() - QPoint(0, dy));
    QTest::mouseRelease(view, Qt::LeftButton, {}, at->toPoint() - QPoint(0, 40));
    EXPECT_FALSE(doc.space() == before);

    // A new project clears the switches.
    tree->setChannelShown(spine, false);
    ASSERT_TRUE(window.openFile(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), true));
    EXPECT_TRUE(tree->hiddenChannels().empty());
}

TEST(GraphEditor, AChannelsColourDependsOnItsJointAndAxisNotOnTheSelection)
{
    Fixture f(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    const Skeleton& skeleton = f.doc.input().skeleton;
    const int z = channelIndex(f.doc, QStringLiteral("LeftForeArm.Zrotation"));
    const int x = channelIndex(f.doc, QStringLiteral("LeftForeArm.Xrotation"));
    const int y = channelIndex(f.doc, QStringLiteral("LeftForeArm.Yrotation"));
    const int elbowZ = channelIndex(f.doc, QStringLiteral("RightForeArm.Zrotation"));
    ASSERT_GE(z, 0);
    ASSERT_GE(x, 0);
    ASSERT_GE(elbowZ, 0);
    EXPECT_EQ(channelLabel(skeleton, z), QStringLiteral("LeftForeArm.Zrotation"));
    const QColor cz = channelColour(skeleton, z), cx = channelColour(skeleton, x), cy = channelColour(skeleton, y);
    EXPECT_NE(cz, cx);
    // The axis convention: X red-dominant, Y green-dominant, Z blue-dominant.
    EXPECT_GT(cx.red(), std::max(cx.green(), cx.blue()));
    EXPECT_GT(cy.green(), std::max(cy.red(), cy.blue()));
    EXPECT_GT(cz.blue(), std::max(cz.red(), cz.green()));
    // Another joint's Z is another blue.
    EXPECT_NE(channelColour(skeleton, elbowZ), cz);
    EXPECT_GT(channelColour(skeleton, elbowZ).blue(), channelColour(skeleton, elbowZ).red());
    // A position channel is paler than a rotation one.
    const int hipsX = channelIndex(f.doc, QStringLiteral("Hips.Xposition"));
    ASSERT_GE(hipsX, 0);
    EXPECT_LT(channelColour(skeleton, hipsX).hsvSaturationF(), channelColour(skeleton, hipsX + 3).hsvSaturationF());

    // Drawn: the active curve's pixels are its colour, alone or with 8 others.
    auto pixelOn = [&](const std::vector<int>& channels, int frame) {
        f.view.setChannels(channels);
        f.view.setActiveChannel(z);
        const QImage image = f.view.grab().toImage();
        return image.pixelColor(f.view.curvePoint(z, frame).toPoint());
    };
    const int frame = f.doc.input().motion.frameCount() * 2 / 3;
    const QColor alone = pixelOn({z}, frame);
    std::vector<int> many{z};
    for (int c = x - 8; many.size() < 9; ++c)
        if (c != z && c >= 0)
            many.push_back(c);
    std::sort(many.begin(), many.end());
    const QColor withOthers = pixelOn(many, frame);
    EXPECT_EQ(alone, withOthers);
    EXPECT_NEAR(alone.red(), cz.red(), 12);
    EXPECT_NEAR(alone.green(), cz.green(), 12);
    EXPECT_NEAR(alone.blue(), cz.blue(), 12);
    maybeSave(f.view, "cmu-many");
    // Zoomed in past 12 px a frame, the keys show; the colour stays.
    const QPointF centre = f.view.curvePoint(z, frame);
    QWheelEvent wheel(centre, f.view.mapToGlobal(centre), {}, QPoint(0, 12 * 120), Qt::NoButton, {}, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&f.view, &wheel);
    EXPECT_GT(f.view.plotArea().width() / (f.view.frameAt(f.view.plotArea().right()) - f.view.frameAt(f.view.plotArea().left())), 12.0);
    EXPECT_EQ(f.view.grab().toImage().pixelColor(f.view.curvePoint(z, frame + 1).toPoint()).rgb(), alone.rgb());
    maybeSave(f.view, "cmu-zoomed");

    // The channel tree shows the same colour beside the channel.
    ChannelTree tree(&f.doc);
    bool found = false;
    for (QTreeWidgetItemIterator it(&tree); *it; ++it) {
        if ((*it)->toolTip(0) == QStringLiteral("LeftForeArm.Zrotation")) {
            const QImage swatch = (*it)->icon(0).pixmap(12, 12).toImage();
            EXPECT_EQ(swatch.pixelColor(6, 6).rgb(), cz.rgb());
            found = true;
        }
    }
    EXPECT_TRUE(found);
}

TEST(GraphEditor, NormalizeMapsEachCurvesMinAndMaxOntoTheSameBand)
{
    Fixture f(QStringLiteral(":/samples/walk.motionevo"));
    const int shin = channelIndex(f.doc, QStringLiteral("LeftLeg.Xrotation"));    // ~140° of swing
    const int clav = channelIndex(f.doc, QStringLiteral("LeftFoot.Yrotation")); // about a degree
    ASSERT_GE(shin, 0);
    ASSERT_GE(clav, 0);
    f.view.setChannels({clav, shin});
    EXPECT_FALSE(f.view.isNormalized());
    f.view.normalizeAction()->trigger();
    ASSERT_TRUE(f.view.isNormalized());
    const QRectF area = f.view.plotArea();
    // Framed with a margin of 6 % of the -1…1 band on each side.
    const double bottom = area.bottom() - area.height() * 0.12 / 2.24, top = area.top() + area.height() * 0.12 / 2.24;
    const int frames = f.doc.input().motion.frameCount();
    for (int ch : {clav, shin}) {
        double lowest = -1e9, highest = 1e9; // screen y grows downwards
        for (int frame = 0; frame < frames; ++frame) {
            lowest = std::max(lowest, f.view.curvePoint(ch, frame).y());
            highest = std::min(highest, f.view.curvePoint(ch, frame).y());
        }
        EXPECT_NEAR(lowest, bottom, 1.0) << ch;
        EXPECT_NEAR(highest, top, 1.0) << ch;
    }
    maybeSave(f.view, "normalized");
    f.view.normalizeAction()->trigger();
    EXPECT_FALSE(f.view.isNormalized());
    // The shortcuts work while the view or a child has focus.
    for (QAction* a : {f.view.frameAllAction(), f.view.frameSelectedAction(), f.view.normalizeAction()})
        EXPECT_EQ(a->shortcutContext(), Qt::WidgetWithChildrenShortcut);
    EXPECT_EQ(f.view.frameAllAction()->shortcut(), QKeySequence(Qt::Key_Home));
    EXPECT_EQ(f.view.frameSelectedAction()->shortcut(), QKeySequence(Qt::Key_F));
}

TEST(GraphEditor, ClickingACurveMakesItActiveAndClickingEmptySpaceClearsIt)
{
    Fixture f(QStringLiteral(":/samples/walk.motionevo"));
    const std::vector<int> channels{channelIndex(f.doc, QStringLiteral("LeftArm.Yrotation")),
                                    channelIndex(f.doc, QStringLiteral("LeftLeg.Xrotation")),
                                    channelIndex(f.doc, QStringLiteral("LeftFoot.Xrotation"))};
    f.view.setChannels(channels);
    const int target = channels[1];
    const int frames = f.doc.input().motion.frameCount();
    const int chosen = clearFrame(f.doc, f.view, channels, target);
    ASSERT_GE(chosen, 0);
    QSignalSpy spy(&f.view, &CurveView::activeChannelChanged);
    QTest::mouseClick(&f.view, Qt::LeftButton, {}, f.view.curvePoint(target, chosen).toPoint());
    EXPECT_EQ(f.view.activeChannel(), target);
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).toInt(), target);
    maybeSave(f.view, "active");
    // Frame Selected frames the active curve: its extremes fill the plot's height.
    f.view.frameSelectedAction()->trigger();
    double lowest = -1e9, highest = 1e9;
    for (int frame = 0; frame < frames; ++frame) {
        lowest = std::max(lowest, f.view.curvePoint(target, frame).y());
        highest = std::min(highest, f.view.curvePoint(target, frame).y());
    }
    const QRectF area = f.view.plotArea();
    EXPECT_NEAR(lowest, area.bottom() - area.height() * 0.06 / 1.12, 1.0);
    EXPECT_NEAR(highest, area.top() + area.height() * 0.06 / 1.12, 1.0);
    f.view.frameAllAction()->trigger();
    // Empty space (the top right corner of the plot, above every curve) clears it.
    QTest::mouseClick(&f.view, Qt::LeftButton, {}, (f.view.plotArea().topRight() + QPointF(-3, 3)).toPoint());
    EXPECT_EQ(f.view.activeChannel(), -1);
}

// In the editor a clicked curve's channel becomes the Channels tree's current row, in bold and
// scrolled into view (its collapsed joint opened), while the selection — and so every curve
// shown — stays; clicking empty space takes the highlight away.
TEST(GraphEditor, ClickingACurveFindsItsChannelInTheTree)
{
    QSettings().remove(QStringLiteral("window")); // the first-start layout
    MainWindow window;
    ASSERT_TRUE(window.openFile(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")), true));
    window.resize(1280, 800);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    ChannelTree* tree = window.channelTree();
    CurveView* view = window.curveView();
    const Document& doc = *window.document();
    // The target is low in the tree (the right arm comes last), the others high.
    const std::vector<int> channels{channelIndex(doc, QStringLiteral("LeftUpLeg.Xrotation")),
                                    channelIndex(doc, QStringLiteral("Spine.Xrotation")),
                                    channelIndex(doc, QStringLiteral("RightForeArm.Xrotation"))};
    ASSERT_TRUE(std::is_sorted(channels.begin(), channels.end()) && channels.front() >= 0);
    const int target = channels[2];
    tree->selectChannels(channels);
    ASSERT_EQ(view->channels(), channels);
    QTreeWidgetItem* joint = nullptr;
    for (QTreeWidgetItemIterator it(tree); *it; ++it)
        if ((*it)->text(0) == QStringLiteral("RightForeArm"))
            joint = *it;
    ASSERT_NE(joint, nullptr);
    joint->setExpanded(false);
    tree->scrollToTop();
    QApplication::processEvents();
    ASSERT_FALSE(tree->viewport()->rect().intersects(tree->visualItemRect(joint))) << "the tree should need scrolling";

    const int chosen = clearFrame(doc, *view, channels, target);
    ASSERT_GE(chosen, 0);
    QTest::mouseClick(view, Qt::LeftButton, {}, view->curvePoint(target, chosen).toPoint());
    ASSERT_EQ(view->activeChannel(), target);
    EXPECT_EQ(tree->currentChannel(), target);
    QTreeWidgetItem* current = tree->currentItem();
    ASSERT_NE(current, nullptr);
    EXPECT_EQ(current->parent(), joint);
    EXPECT_EQ(current->text(0), channelName(Channel::Xrotation));
    EXPECT_TRUE(current->font(0).bold());
    EXPECT_TRUE(joint->isExpanded());
    QApplication::processEvents();
    const QRect row = tree->visualItemRect(current); // scrolled to: the row is within the viewport's height
    EXPECT_TRUE(row.top() >= 0 && row.bottom() < tree->viewport()->height())
        << "not scrolled to: row at y " << row.top() << ".." << row.bottom() << ", viewport " << tree->viewport()->height() << " tall";
    EXPECT_EQ(tree->selectedChannels(), channels);
    EXPECT_EQ(view->channels(), channels);

    QTest::mouseClick(view, Qt::LeftButton, {}, (view->plotArea().topRight() + QPointF(-3, 3)).toPoint());
    EXPECT_EQ(view->activeChannel(), -1);
    EXPECT_EQ(tree->currentChannel(), -1);
    EXPECT_FALSE(current->font(0).bold());
    EXPECT_EQ(view->channels(), channels);
}

TEST(GraphEditor, ClickingAndDraggingOnTheRulerScrubs)
{
    Fixture f(test::sharedMotion(QStringLiteral("cmu_02_01_walk.bvh")));
    f.view.setChannels({channelIndex(f.doc, QStringLiteral("LeftForeArm.Zrotation"))});
    QSignalSpy spy(&f.view, &CurveView::scrubbed);
    const QRectF ruler = f.view.rulerArea();
    const QPoint at(int(ruler.left() + ruler.width() * 0.37), int(ruler.center().y()));
    QTest::mouseClick(&f.view, Qt::LeftButton, {}, at);
    ASSERT_EQ(spy.count(), 1);
    const double frame = spy.at(0).at(0).toDouble();
    EXPECT_NEAR(frame, f.view.frameAt(at.x()), 0.5);
    EXPECT_EQ(frame, std::round(frame));
    EXPECT_EQ(f.view.playhead(), frame);
    // A drag keeps scrubbing, within the clip.
    const QPoint to(int(ruler.right() + 40), at.y());
    QMouseEvent press(QEvent::MouseButtonPress, at, f.view.mapToGlobal(at), Qt::LeftButton, Qt::LeftButton, {});
    QMouseEvent move(QEvent::MouseMove, to, f.view.mapToGlobal(to), Qt::NoButton, Qt::LeftButton, {});
    QMouseEvent release(QEvent::MouseButtonRelease, to, f.view.mapToGlobal(to), Qt::LeftButton, {}, {});
    QApplication::sendEvent(&f.view, &press);
    QApplication::sendEvent(&f.view, &move);
    QApplication::sendEvent(&f.view, &release);
    ASSERT_EQ(spy.count(), 3);
    EXPECT_EQ(spy.at(2).at(0).toDouble(), f.doc.input().motion.frameCount() - 1);
    // Clicking in the plot does not scrub.
    QTest::mouseClick(&f.view, Qt::LeftButton, {}, f.view.plotArea().center().toPoint());
    EXPECT_EQ(spy.count(), 3);
}

TEST(GraphEditor, EveryLatticeOnTheSelectedChannelsIsDrawn)
{
    Fixture f(QStringLiteral(":/samples/walk.motionevo"));
    const int arm = channelIndex(f.doc, QStringLiteral("LeftArm.Yrotation"));
    const int foreArm = channelIndex(f.doc, QStringLiteral("LeftForeArm.Yrotation"));
    const int upper = deformerIndex(f.doc, QStringLiteral("leftUpperArm"));
    const int fore = deformerIndex(f.doc, QStringLiteral("leftForearm"));
    ASSERT_GE(upper, 0);
    ASSERT_GE(fore, 0);
    f.view.setChannels({arm});
    auto drawn = [&](int d) {
        const std::vector<int> all = f.view.drawnLattices();
        return std::find(all.begin(), all.end(), d) != all.end();
    };
    EXPECT_TRUE(drawn(upper));
    EXPECT_FALSE(drawn(fore));
    f.view.setChannels({arm, foreArm});
    EXPECT_TRUE(drawn(upper));
    EXPECT_TRUE(drawn(fore));
    // The "timing" lattice over the whole body is there too, with a box on each channel.
    const int timing = deformerIndex(f.doc, QStringLiteral("timing"));
    ASSERT_GE(timing, 0);
    EXPECT_TRUE(drawn(timing));
    // The forearm's lattice is faint but its points are there, on the forearm's box; picking
    // one makes it the active lattice and the forearm the active curve.
    const auto point = f.view.handlePosition({fore, 2, 1});
    ASSERT_TRUE(point.has_value());
    QTest::mouseClick(&f.view, Qt::LeftButton, {}, point->toPoint());
    ASSERT_TRUE(f.view.selectedHandle().has_value());
    EXPECT_EQ(f.view.selectedHandle()->deformer, fore);
    EXPECT_EQ(f.view.activeChannel(), foreArm);
    maybeSave(f.view, "two-lattices");
}
