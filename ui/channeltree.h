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

signals:
    void channelsSelected(const std::vector<int>& channels);

private:
    void rebuild();
    void updateDeformedBy();

    Document* mDocument;
};

} // namespace evo
