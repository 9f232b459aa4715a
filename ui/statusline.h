#pragma once

#include <QString>
#include <QWidget>

class QLabel;
class QTimer;

namespace evo {

// The main window's status line. Two kinds of text:
//  - a message (setText): news of something done or refused — saved, added, pinned, an
//    error. Shown at once and cleared after timeoutMs() (kMessageMs by default), so it never
//    outlives what it told;
//  - the state (setState): what is true now — the selected control point, work in progress.
//    It stays until it is replaced or cleared, and shows whenever no message does.
// The newest text wins: a new message hides the state until it times out; a new non-empty
// state replaces a message still showing. Clearing the state does not clear a message.
class StatusLine : public QWidget {
    Q_OBJECT
public:
    static constexpr int kMessageMs = 8000; // long enough to read a path, short enough not to go stale

    explicit StatusLine(QWidget* parent = nullptr);

    void setText(const QString& message); // an empty message clears the message now
    void setState(const QString& state);
    // What the line shows now: the message while it lasts, else the state.
    QString text() const;
    QString state() const { return mState; }
    bool showsMessage() const { return !mMessage.isEmpty(); }

    // How long a message stays, in milliseconds (> 0); tests shorten it. Applies from the next
    // message on.
    void setTimeoutMs(int ms);
    int timeoutMs() const { return mTimeoutMs; }

private:
    void display(const QString& text);

    QLabel* mLabel;
    QTimer* mTimer;
    QString mMessage;
    QString mState;
    int mTimeoutMs = kMessageMs;
};

} // namespace evo
