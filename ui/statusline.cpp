#include "ui/statusline.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>

namespace evo {

StatusLine::StatusLine(QWidget* parent) : QWidget(parent), mLabel(new QLabel(this)), mTimer(new QTimer(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(mLabel);
    mLabel->setObjectName(QStringLiteral("statusText"));
    mTimer->setSingleShot(true);
    connect(mTimer, &QTimer::timeout, this, [this] {
        mMessage.clear();
        display(mState);
    });
}

void StatusLine::setText(const QString& message)
{
    mMessage = message;
    if (message.isEmpty()) {
        mTimer->stop();
        display(mState);
        return;
    }
    mTimer->start(mTimeoutMs);
    display(message);
}

void StatusLine::setState(const QString& state)
{
    mState = state;
    if (!state.isEmpty() || mMessage.isEmpty()) {
        mMessage.clear();
        mTimer->stop();
        display(state);
    }
}

QString StatusLine::text() const
{
    return mLabel->text();
}

void StatusLine::setTimeoutMs(int ms)
{
    mTimeoutMs = ms > 0 ? ms : kMessageMs;
}

void StatusLine::display(const QString& text)
{
    mLabel->setText(text);
    mLabel->setToolTip(text); // a long path may not fit the window
}

} // namespace evo
