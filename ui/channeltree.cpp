#include "ui/channeltree.h"

#include "ui/channelcolours.h"
#include "ui/document.h"

#include "libevo/motion/bodyroles.h"

#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QTreeWidgetItemIterator>

#include <algorithm>

namespace evo {

namespace {
constexpr int kChannelRole = Qt::UserRole + 1; // frame channel index, or -1 - joint index

// The names of the deformers that touch each frame channel of the document's skeleton.
std::vector<QString> deformedBy(const Document& document)
{
    const Skeleton& skeleton = document.input().skeleton;
    std::vector<QStringList> by(size_t(skeleton.channelCount()));
    for (const Deformer& d : document.space().deformers) {
        for (const ChannelRef& ref : deformerChannels(d)) {
            if (auto c = resolveChannel(skeleton, ref))
                by[size_t(c.value())] << deformerName(d);
        }
    }
    std::vector<QString> out;
    out.reserve(by.size());
    for (const QStringList& names : by)
        out.push_back(names.join(QStringLiteral(", ")));
    return out;
}
} // namespace

ChannelTree::ChannelTree(Document* document, QWidget* parent) : QTreeWidget(parent), mDocument(document)
{
    // The second column fills what the names leave and is cut (never scrolled to) when that is
    // little: a stretched last section keeps at least the default size it was made with.
    header()->setMinimumSectionSize(4 * fontMetrics().averageCharWidth());
    header()->setDefaultSectionSize(header()->minimumSectionSize());
    setHeaderLabels({tr("Joint / channel"), tr("Role / deformed by")});
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    connect(document, &Document::projectReset, this, &ChannelTree::rebuild);
    connect(document, &Document::spaceChanged, this, &ChannelTree::updateDeformedBy);
    connect(this, &QTreeWidget::itemSelectionChanged, this, [this] { emit channelsSelected(selectedChannels()); });
    connect(this, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        const int v = item->data(0, kChannelRole).toInt();
        const bool hidden = std::find(mHidden.begin(), mHidden.end(), v) != mHidden.end();
        if (column == 0 && v >= 0 && (item->checkState(0) == Qt::Unchecked) != hidden)
            setChannelShown(v, item->checkState(0) == Qt::Checked);
    });
    setContextMenuPolicy(Qt::CustomContextMenu);
    connect(this, &QWidget::customContextMenuRequested, this, &ChannelTree::contextMenu);
    rebuild();
}

void ChannelTree::rebuild()
{
    const std::vector<int> keep = selectedChannels();
    const QSignalBlocker blocker(this);
    clear();
    mCurrent = -1;
    const bool had = !mHidden.empty() || !mSolo.empty() || !mLocked.empty();
    mHidden.clear();
    mSolo.clear();
    mLocked.clear();
    if (had)
        emit channelStatesChanged();
    const Skeleton& skeleton = mDocument->input().skeleton;
    const std::vector<QString> by = deformedBy(*mDocument);
    // Each joint's body role, found by the skeleton's shape, beside its name.
    const std::vector<QString> roles = roleLabels(findBodyRoles(mDocument->input()), skeleton.jointCount());
    std::vector<QTreeWidgetItem*> items(size_t(skeleton.jointCount()));
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& joint = skeleton.joint(j);
        auto* item = joint.parent < 0 ? new QTreeWidgetItem(this) : new QTreeWidgetItem(items[size_t(joint.parent)]);
        item->setText(0, joint.name);
        if (!roles[size_t(j)].isEmpty()) {
            item->setText(1, roles[size_t(j)]);
            item->setForeground(1, palette().color(QPalette::PlaceholderText));
            item->setToolTip(0, tr("%1: the %2 (found by the skeleton's shape)").arg(joint.name, roles[size_t(j)]));
            item->setToolTip(1, item->toolTip(0));
        }
        item->setData(0, kChannelRole, -1 - j);
        items[size_t(j)] = item;
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const int index = skeleton.firstChannel(j) + int(c);
            auto* channel = new QTreeWidgetItem(item, {channelName(joint.channels[c]), by[size_t(index)]});
            channel->setData(0, kChannelRole, index);
            channel->setToolTip(1, by[size_t(index)]); // the column may be cut
            // The curve's colour in the graph editor: fixed by joint and axis, not by selection.
            channel->setIcon(0, channelSwatch(channelColour(skeleton, index)));
            channel->setToolTip(0, channelLabel(skeleton, index));
            channel->setForeground(0, palette().color(QPalette::PlaceholderText));
            channel->setFlags(channel->flags() | Qt::ItemIsUserCheckable);
            channel->setCheckState(0, Qt::Checked); // shown
            if (std::find(keep.begin(), keep.end(), index) != keep.end())
                channel->setSelected(true);
        }
    }
    expandAll();
    scrollToTop();
}

void ChannelTree::updateDeformedBy()
{
    // In place: rebuilding the items would lose the scroll position and the collapsed joints.
    const std::vector<QString> by = deformedBy(*mDocument);
    for (QTreeWidgetItemIterator it(this); *it; ++it) {
        const int v = (*it)->data(0, kChannelRole).toInt();
        if (v >= 0 && size_t(v) < by.size()) {
            (*it)->setToolTip(1, by[size_t(v)]);
            showStates(v, *it, by[size_t(v)]);
        }
    }
}

namespace {
void toggle(std::vector<int>& set, int channel, bool on)
{
    const auto it = std::find(set.begin(), set.end(), channel);
    if (on && it == set.end())
        set.push_back(channel);
    else if (!on && it != set.end())
        set.erase(it);
}
} // namespace

void ChannelTree::showStates(int channel, QTreeWidgetItem* item, const QString& deformers)
{
    if (!item)
        return;
    const QSignalBlocker blocker(this);
    auto in = [](const std::vector<int>& v, int ch) { return std::find(v.begin(), v.end(), ch) != v.end(); };
    QStringList marks;
    if (in(mSolo, channel))
        marks << tr("solo");
    if (in(mLocked, channel))
        marks << tr("locked");
    item->setText(1, marks.isEmpty() ? deformers : marks.join(QStringLiteral(", ")) + QStringLiteral(" · ") + deformers);
    item->setCheckState(0, in(mHidden, channel) ? Qt::Unchecked : Qt::Checked);
}

void ChannelTree::setChannelShown(int channel, bool shown)
{
    toggle(mHidden, channel, !shown);
    showStates(channel, channelItem(channel), channelItem(channel) ? channelItem(channel)->toolTip(1) : QString());
    emit channelStatesChanged();
}

void ChannelTree::setChannelSolo(int channel, bool solo)
{
    toggle(mSolo, channel, solo);
    showStates(channel, channelItem(channel), channelItem(channel) ? channelItem(channel)->toolTip(1) : QString());
    emit channelStatesChanged();
}

void ChannelTree::setChannelLocked(int channel, bool locked)
{
    toggle(mLocked, channel, locked);
    showStates(channel, channelItem(channel), channelItem(channel) ? channelItem(channel)->toolTip(1) : QString());
    emit channelStatesChanged();
}

void ChannelTree::contextMenu(const QPoint& at)
{
    QTreeWidgetItem* item = itemAt(at);
    const int channel = item ? item->data(0, kChannelRole).toInt() : -1;
    if (channel < 0)
        return;
    auto in = [](const std::vector<int>& v, int ch) { return std::find(v.begin(), v.end(), ch) != v.end(); };
    QMenu menu(this);
    QAction* shown = menu.addAction(tr("Show Curve"));
    shown->setCheckable(true);
    shown->setChecked(!in(mHidden, channel));
    QAction* solo = menu.addAction(tr("Solo (Only Solo Curves Drawn)"));
    solo->setCheckable(true);
    solo->setChecked(in(mSolo, channel));
    QAction* locked = menu.addAction(tr("Lock (Its Lattice Points Stay Put)"));
    locked->setCheckable(true);
    locked->setChecked(in(mLocked, channel));
    QAction* chosen = menu.exec(viewport()->mapToGlobal(at));
    if (chosen == shown)
        setChannelShown(channel, shown->isChecked());
    else if (chosen == solo)
        setChannelSolo(channel, solo->isChecked());
    else if (chosen == locked)
        setChannelLocked(channel, locked->isChecked());
}

QTreeWidgetItem* ChannelTree::channelItem(int channel) const
{
    if (channel < 0)
        return nullptr;
    for (QTreeWidgetItemIterator it(const_cast<ChannelTree*>(this)); *it; ++it)
        if ((*it)->data(0, kChannelRole).toInt() == channel)
            return *it;
    return nullptr;
}

void ChannelTree::setCurrentChannel(int channel)
{
    if (QTreeWidgetItem* old = channelItem(mCurrent)) {
        QFont f = old->font(0);
        f.setBold(false);
        old->setFont(0, f);
    }
    QTreeWidgetItem* item = channelItem(channel);
    mCurrent = item ? channel : -1;
    if (!item)
        return;
    QFont f = item->font(0);
    f.setBold(true);
    item->setFont(0, f);
    setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
    scrollToItem(item); // opens its joint if collapsed
}

int ChannelTree::contentWidth() const
{
    // The second column (roles, deformer names) may be long: it gets what its header needs,
    // or up to 12 average characters of its text.
    const int second = std::max(header()->sectionSizeHint(1),
                                std::min(sizeHintForColumn(1), 12 * fontMetrics().averageCharWidth()));
    return std::max(sizeHintForColumn(0), header()->sectionSizeHint(0)) + second + 2 * frameWidth()
           + verticalScrollBar()->sizeHint().width();
}

void ChannelTree::selectChannels(const std::vector<int>& channels)
{
    {
        const QSignalBlocker blocker(this);
        clearSelection();
        for (QTreeWidgetItemIterator it(this); *it; ++it) {
            const int v = (*it)->data(0, kChannelRole).toInt();
            if (v >= 0 && std::find(channels.begin(), channels.end(), v) != channels.end()) {
                (*it)->setSelected(true);
                scrollToItem(*it);
            }
        }
    }
    emit channelsSelected(selectedChannels());
}

std::vector<int> ChannelTree::selectedChannels() const
{
    std::vector<int> out;
    const Skeleton& skeleton = mDocument->input().skeleton;
    for (const QTreeWidgetItem* item : selectedItems()) {
        const int v = item->data(0, kChannelRole).toInt();
        if (v >= 0) {
            out.push_back(v);
        } else {
            const int j = -1 - v;
            if (j >= skeleton.jointCount())
                continue;
            for (size_t c = 0; c < skeleton.joint(j).channels.size(); ++c)
                if (isRotation(skeleton.joint(j).channels[c]))
                    out.push_back(skeleton.firstChannel(j) + int(c));
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

} // namespace evo
