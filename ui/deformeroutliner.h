#pragma once

#include <QWidget>

class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace evo {

class Document;

// The search space as a list (a dock of the editor): one row per deformer, in the order they
// apply, with its kind, the channels it covers, its window and grid (lattices) and the genes
// bound to it. F2 or double-click renames in place, Delete removes (with its genes), and Edit
// asks for a lattice's window and grid. Every edit is one undo step in the document; the list
// keeps its current row and scroll position when the space changes.
class DeformerOutliner : public QWidget {
    Q_OBJECT
public:
    explicit DeformerOutliner(Document* document, QWidget* parent = nullptr);

    QTreeWidget* tree() const { return mTree; }
    // The deformer of the current row, -1 for none.
    int currentDeformer() const;
    void setCurrentDeformer(int deformer);
    // What a deformer's row says in each column (for tests and screen readers).
    static QStringList describe(const Document& document, int deformer);

    // Edit Window and Grid of the current lattice through a dialog.
    void editCurrent();
    void removeCurrent();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

signals:
    // A row was made current (the editor can select its channels).
    void deformerActivated(int deformer);
    // An edit was refused: the message says why.
    void refused(const QString& message);

private:
    void rebuild();

    Document* mDocument;
    QTreeWidget* mTree;
    QPushButton* mEdit;
    QPushButton* mRemove;
    bool mRebuilding = false;
};

} // namespace evo
