#include "ui/exportdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace evo {

QString exportFileName(const QString& pattern, const QString& project, const ExportItem& item, const QString& extension)
{
    QString name = pattern;
    const QString individual = item.generation >= 0 ? QStringLiteral("g%1-%2").arg(item.generation).arg(item.index) : item.name;
    name.replace(QLatin1String("{project}"), project);
    name.replace(QLatin1String("{generation}"), item.generation >= 0 ? QString::number(item.generation) : QStringLiteral("library"));
    name.replace(QLatin1String("{index}"), QString::number(item.index));
    name.replace(QLatin1String("{name}"), item.generation >= 0 ? individual : item.name);
    for (QChar& c : name)
        if (c.unicode() < 32 || QStringLiteral("/\\:*?\"<>|").contains(c))
            c = QLatin1Char('_');
    name = name.trimmed();
    while (name.startsWith(QLatin1Char('.')))
        name.remove(0, 1); // no hidden files, no ".."
    if (name.isEmpty())
        name = QStringLiteral("motion");
    return name + QLatin1Char('.') + extension;
}

QStringList exportFileNames(const QString& pattern, const QString& project, const std::vector<ExportItem>& items,
                            const QString& extension)
{
    QStringList names;
    QSet<QString> taken;
    for (const ExportItem& item : items) {
        const QString base = exportFileName(pattern, project, item, extension);
        QString name = base;
        const QString stem = base.left(base.size() - extension.size() - 1);
        for (int k = 2; taken.contains(name.toLower()); ++k)
            name = QStringLiteral("%1 %2.%3").arg(stem).arg(k).arg(extension);
        taken.insert(name.toLower());
        names << name;
    }
    return names;
}

ExportDialog::ExportDialog(int selected, int library, int generation, const QString& project, QWidget* parent)
    : QDialog(parent), mProject(project)
{
    setWindowTitle(tr("Export Motions"));
    QSettings settings;
    mSelection = new QRadioButton(tr("The selected individuals (%1)").arg(selected), this);
    mLibrary = new QRadioButton(tr("The library (%1)").arg(library), this);
    mGeneration = new QRadioButton(tr("The whole generation (%1)").arg(generation), this);
    mSelection->setEnabled(selected > 0);
    mLibrary->setEnabled(library > 0);
    mGeneration->setEnabled(generation > 0);
    (selected > 0 ? mSelection : library > 0 ? mLibrary : mGeneration)->setChecked(true);

    mFolder = new QLineEdit(settings.value(QStringLiteral("export/folder"),
                                           QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                                .toString(),
                            this);
    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(mFolder, 1);
    folderRow->addWidget(browse);

    mFormat = new QComboBox(this);
    mFormat->addItem(tr("BVH — same skeleton and channels as the input"), QStringLiteral("bvh"));
    mFormat->addItem(tr("FBX 7.4 binary — Maya, MotionBuilder, Blender, Unreal, Unity"), QStringLiteral("fbx"));
    mFormat->addItem(tr("glTF 2.0 binary (.glb) — game engines, the web"), QStringLiteral("glb"));
    mFormat->addItem(tr("glTF 2.0 (.gltf, one file)"), QStringLiteral("gltf"));
    mFormat->addItem(tr("Collada 1.4 (.dae) — Blender, older tools"), QStringLiteral("dae"));
    mFormat->setCurrentIndex(std::max(0, mFormat->findData(settings.value(QStringLiteral("export/format"), QStringLiteral("bvh")))));

    mPattern = new QLineEdit(settings.value(QStringLiteral("export/pattern"), ExportRequest().pattern).toString(), this);
    mPattern->setToolTip(tr("{project}, {generation}, {index} and {name} are replaced; a name that is taken gets a number"));
    mPreview = new QLabel(this);

    auto* sources = new QVBoxLayout;
    for (QRadioButton* b : {mSelection, mLibrary, mGeneration})
        sources->addWidget(b);
    auto* form = new QFormLayout;
    form->addRow(tr("Export"), sources);
    form->addRow(tr("Folder"), folderRow);
    form->addRow(tr("Format"), mFormat);
    form->addRow(tr("File names"), mPattern);
    form->addRow(QString(), mPreview);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export to Folder"), mFolder->text());
        if (!dir.isEmpty())
            mFolder->setText(dir);
    });
    connect(mFormat, &QComboBox::currentIndexChanged, this, &ExportDialog::updatePreview);
    connect(mPattern, &QLineEdit::textChanged, this, &ExportDialog::updatePreview);
    for (QRadioButton* b : {mSelection, mLibrary, mGeneration})
        connect(b, &QRadioButton::toggled, this, &ExportDialog::updatePreview);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        QSettings settings;
        settings.setValue(QStringLiteral("export/folder"), mFolder->text());
        settings.setValue(QStringLiteral("export/format"), mFormat->currentData());
        settings.setValue(QStringLiteral("export/pattern"), mPattern->text());
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    updatePreview();
}

ExportRequest ExportDialog::request() const
{
    ExportRequest r;
    r.source = mSelection->isChecked() ? ExportRequest::Source::Selection
               : mLibrary->isChecked() ? ExportRequest::Source::Library
                                       : ExportRequest::Source::Generation;
    r.folder = mFolder->text().trimmed();
    r.extension = mFormat->currentData().toString();
    r.pattern = mPattern->text();
    return r;
}

void ExportDialog::updatePreview()
{
    ExportItem example;
    example.generation = mLibrary->isChecked() ? -1 : 3;
    example.index = 7;
    example.name = mLibrary->isChecked() ? tr("Proud walk") : QString();
    mPreview->setText(tr("For example: %1").arg(exportFileName(mPattern->text(), mProject, example, mFormat->currentData().toString())));
}

} // namespace evo
