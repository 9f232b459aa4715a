#pragma once

#include <QTreeWidget>

#include <vector>

namespace evo {

class Document;

// The skeleton's joints with their channels; selecting channels (or a joint: all its
// rotation channels) shows their curves. A new project (Document::projectReset) builds the tree
// afresh, every joint expanded; an edit of the search space (and its undo and redo) only
// updates the "deformed by" texts, so the selection, the scroll position and which joints the
// designer collapsed stay as they were.
class ChannelTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit ChannelTree(Document* document, QWidget* parent = nullptr);
    std::vector<int> selectedChannels() const; // frame channel indices, ascending
    void selectChannels(const std::vector<int>& channels);

    // Makes the row of frame channel `channel` the current one, in bold, and scrolls to it
    // (expanding its joint), without changing the selection: the curve view keeps showing
    // every selected channel. -1 (or a channel not in the skeleton) clears the highlight.
    void setCurrentChannel(int channel);
    int currentChannel() const { return mCurrent; }

    // Wide enough for every row's indentation, swatch and name and for the second column's
    // text, in pixels (the window sizes its dock from this at first start).
    int contentWidth() const;

    // The graph editor's switches per channel, as in Blender's and Maya's channel lists: the
    // check box before a channel shows or hides its curve; its context menu makes it solo (only
    // solo curves are drawn while any is) or locked (its lattice points cannot be dragged). The
    // second column says "solo" / "locked". A new project clears them.
    void setChannelShown(int channel, bool shown);
    void setChannelSolo(int channel, bool solo);
    void setChannelLocked(int channel, bool locked);
    std::vector<int> hiddenChannels() const { return mHidden; }
    std::vector<int> soloChannels() const { return mSolo; }
    std::vector<int> lockedChannels() const { return mLocked; }

signals:
    void channelsSelected(const std::vector<int>& channels);
    void channelStatesChanged(); // hidden, solo or locked changed

private:
    void rebuild();
    void updateDeformedBy();
    QTreeWidgetItem* channelItem(int channel) const;

    // The row's check box and its second column ("solo, locked · deformers").
    void showStates(int channel, QTreeWidgetItem* item, const QString& deformers);
    void contextMenu(const QPoint& at);

    Document* mDocument;
    int mCurrent = -1;
    std::vector<int> mHidden, mSolo, mLocked;
};

} // namespace evo
