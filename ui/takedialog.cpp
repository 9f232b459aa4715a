#include "ui/takedialog.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace evo {

int chooseTake(QWidget* parent, const QString& fileName, const std::vector<TakeChoice>& takes, int preselected)
{
    if (takes.empty())
        return -1;
    QDialog dialog(parent);
    dialog.setObjectName(QStringLiteral("takeDialog"));
    dialog.setWindowTitle(QDialog::tr("Choose a Take"));
    auto* layout = new QVBoxLayout(&dialog);
    layout->addWidget(new QLabel(QDialog::tr("%1 holds %2 animations. Which one?").arg(QFileInfo(fileName).fileName()).arg(takes.size()), &dialog));
    auto* list = new QListWidget(&dialog);
    list->setObjectName(QStringLiteral("takes"));
    for (const TakeChoice& t : takes)
        list->addItem(QDialog::tr("%1 — %n frame(s)", nullptr, t.frameCount).arg(t.name));
    list->setCurrentRow(std::clamp(preselected, 0, int(takes.size()) - 1));
    layout->addWidget(list);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    layout->addWidget(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    QObject::connect(list, &QListWidget::itemDoubleClicked, &dialog, &QDialog::accept);
    if (dialog.exec() != QDialog::Accepted || list->currentRow() < 0)
        return -1;
    return list->currentRow();
}

} // namespace evo
