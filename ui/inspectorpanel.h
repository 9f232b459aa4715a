#pragma once

#include <QWidget>

class QLabel;
class QPushButton;
class QStackedWidget;
class QTreeWidget;

namespace evo {

class EvolutionSession;
struct Gene;

// One individual of the current generation, for a dock beside the grid: its number and how
// it got its place (passed at once, replaced on try N, best effort, kept from the parents);
// its gene values in the genes' units with their range and how far from the default; each
// filter's score against its tolerance in physical units (cm, cm³, cm/s of what the child adds
// over the input) with pass or fail and why — the worst frame, the colliding bone pair — or
// why the filter does not apply to this clip; and its parents ("generation 3 · #7", "library
// “Name”"). "Open in Editor" asks to edit the search space from this individual.
class InspectorPanel : public QWidget {
    Q_OBJECT
public:
    explicit InspectorPanel(QWidget* parent = nullptr);
    // Shows `individual` of the session's current generation; no session, no generation or an
    // index out of range (-1) shows what to do instead. The panel keeps no pointer: call again
    // after the session changes.
    void setIndividual(const EvolutionSession* session, int individual);
    int individual() const { return mIndividual; }

    // What is shown, for tests and screen readers.
    QString title() const;             // "#7 — replaced on try 3"
    QString parentsText() const;       // "Parents: generation 3 · #7 × library “Proud walk”"
    QTreeWidget* geneTable() const { return mGenes; }   // gene, value, range, from default
    QTreeWidget* scoreTable() const { return mScores; } // filter, score, tolerance, result, why
    bool isEmptyState() const;
    QString emptyText() const;

    // A parent's source as people read it: "g3:7" → "generation 3 · #7", "library:Name" →
    // "library “Name”", "default" → "the input clip".
    static QString parentName(const QString& source);
    // A gene value with its unit, rounded for reading: "12.5°", "3 frames", "0.25".
    static QString geneValue(const Gene& gene, double value);

signals:
    void openInEditorRequested(int individual);

private:
    void showEmpty(const QString& text);

    int mIndividual = -1;
    QStackedWidget* mPages;
    QLabel* mEmpty;
    QLabel* mTitle;
    QLabel* mState;
    QTreeWidget* mGenes;
    QTreeWidget* mScores;
    QLabel* mParents;
    QPushButton* mOpen;
};

} // namespace evo
