#pragma once

#include <QObject>

class QWidget;

namespace evo {

// Keeps the window's keys working while a dock's field has focus. A spin box or line edit
// normally claims every key it could type (Qt's ShortcutOverride): after the designer edits a
// tolerance, N would not breed, Space would not play and Ctrl+Z would undo inside the field
// instead of in the document. FieldKeys refuses that claim for keys a number field never needs:
// letters and digits typed with Ctrl (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y: undo and redo go to the
// document; Ctrl+A, C, V and X stay with the field), plain letters (N breeds, K sketches, L saves) and Space. Digits, signs, the decimal
// point, arrows, Backspace and Delete stay with the field. Enter in a field emits editingDone()
// (after the field has taken its value) so the owner can give focus back to what the designer
// looks at.
class FieldKeys : public QObject {
    Q_OBJECT
public:
    explicit FieldKeys(QObject* parent = nullptr);
    // Watches every spin box, line edit, check box and group box under `panel` (and those added
    // later are not watched: call again after adding fields). Owned by `panel`.
    static FieldKeys* install(QWidget* panel);
    // Watches one field.
    void watch(QWidget* field);

signals:
    void editingDone();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace evo
