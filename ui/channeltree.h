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

signals:
    void channelsSelected(const std::vector<int>& channels);

private:
    void rebuild();
    void updateDeformedBy();
    QTreeWidgetItem* channelItem(int channel) const;

    Document* mDocument;
    int mCurrent = -1;
};

} // namespace evo
