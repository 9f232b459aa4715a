#pragma once

#include <QWidget>

class QTableWidget;

namespace evo {

class Document;

// Every gene of the search space: name, target, range and default (editable: an edit is an
// undo step, an invalid range is refused with a message), and a slider per gene that previews
// the motion live (not an edit).
//
// The columns fit the table's width: the slider column keeps at least kSliderMinimum pixels
// inside the view, the text columns (Target, Unit, Gene) giving up width for it, down to a few
// characters each (elided, the whole text in the tooltip); the numbers are never cut. Only a
// table too narrow for all that gives the sliders less (or scrolls).
class GenePanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kSliderMinimum = 100; // pixels: 1000 slider steps, 10 per pixel

    explicit GenePanel(Document* document, QWidget* parent = nullptr);
    QTableWidget* table() const { return mTable; }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void rebuild();
    void cellEdited(int row, int column);
    void fitColumns();

    Document* mDocument;
    QTableWidget* mTable;
    bool mRebuilding = false;
    bool mFitPending = false; // a fitColumns() is queued
};

} // namespace evo
