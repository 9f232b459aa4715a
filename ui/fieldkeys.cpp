#include "ui/fieldkeys.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWidget>

namespace evo {

namespace {

// Whether a key belongs to the window rather than to a number field.
bool windowKey(const QKeyEvent* key)
{
    const Qt::KeyboardModifiers mods = key->modifiers() & ~Qt::KeypadModifier;
    const int k = key->key();
    const bool letter = k >= Qt::Key_A && k <= Qt::Key_Z;
    const bool digit = k >= Qt::Key_0 && k <= Qt::Key_9;
    if (mods & (Qt::ControlModifier | Qt::MetaModifier)) {
        // Select all and the clipboard stay with the field; undo, redo, the view switch … not.
        const bool editing = k == Qt::Key_A || k == Qt::Key_C || k == Qt::Key_V || k == Qt::Key_X;
        return (letter && !editing) || digit;
    }
    if (mods & Qt::AltModifier)
        return false;
    return letter || k == Qt::Key_Space; // Shift or nothing: N, K, L, Space
}

} // namespace

FieldKeys::FieldKeys(QObject* parent) : QObject(parent) {}

FieldKeys* FieldKeys::install(QWidget* panel)
{
    auto* keys = new FieldKeys(panel);
    for (QWidget* w : panel->findChildren<QWidget*>())
        if (qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QLineEdit*>(w) || qobject_cast<QAbstractButton*>(w)
            || qobject_cast<QGroupBox*>(w))
            keys->watch(w);
    return keys;
}

void FieldKeys::watch(QWidget* field)
{
    field->installEventFilter(this);
}

bool FieldKeys::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::ShortcutOverride && windowKey(static_cast<QKeyEvent*>(event))) {
        event->ignore(); // not ours: the window's shortcut runs
        return true;
    }
    if (event->type() == QEvent::KeyPress) {
        const int k = static_cast<QKeyEvent*>(event)->key();
        if ((k == Qt::Key_Return || k == Qt::Key_Enter) && qobject_cast<QAbstractSpinBox*>(watched)) {
            // After the spin box has handled Enter (and emitted editingFinished).
            QMetaObject::invokeMethod(this, &FieldKeys::editingDone, Qt::QueuedConnection);
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace evo
