#include "ui/exportdialog.h"

#include "ui/filefilters.h"

#include "libevo/io/motionformat.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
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

QString exportFileName(const QString& pattern, const QString& project, const ExportItem& item, const QString& extension,
                       bool keepSpaces)
{
    QString name = pattern;
    const QString individual = item.generation >= 0 ? QStringLiteral("g%1-%2").arg(item.generation).arg(item.index) : item.name;
    name.replace(QLatin1String("{project}"), project);
    name.replace(QLatin1String("{generation}"), item.generation >= 0 ? QString::number(item.generation) : QStringLiteral("library"));
    name.replace(QLatin1String("{index}"), QString::number(item.index));
    name.replace(QLatin1String("{name}"), item.generation >= 0 ? individual : item.name);
    name = name.trimmed();
    for (QChar& c : name)
        if (c.unicode() < 32 || QStringLiteral("/\\:*?\"<>|").contains(c) || (!keepSpaces && c.isSpace()))
            c = QLatin1Char('_');
    while (name.startsWith(QLatin1Char('.')))
        name.remove(0, 1); // no hidden files, no ".."
    if (name.isEmpty())
        name = QStringLiteral("motion");
    return name + QLatin1Char('.') + extension;
}

QStringList exportFileNames(const QString& pattern, const QString& project, const std::vector<ExportItem>& items,
                            const QString& extension, bool keepSpaces)
{
    QStringList names;
    QSet<QString> taken;
    for (const ExportItem& item : items) {
        const QString base = exportFileName(pattern, project, item, extension, keepSpaces);
        QString name = base;
        const QString stem = base.left(base.size() - extension.size() - 1);
        for (int k = 2; taken.contains(name.toLower()); ++k)
            name = stem + (keepSpaces ? QLatin1Char(' ') : QLatin1Char('_')) + QString::number(k) + QLatin1Char('.') + extension;
        taken.insert(name.toLower());
        names << name;
    }
    return names;
}

ExportDialog::ExportDialog(int selected, int library, int generation, const QString& project, QWidget* parent)
    : ExportDialog(selected, library, generation, project, FirstItem(), parent)
{
}

ExportDialog::ExportDialog(int selected, int library, int generation, const QString& project, FirstItem firstItem,
                           QWidget* parent)
    : QDialog(parent), mProject(project), mFirstItem(std::move(firstItem)), mCounts{selected, library, generation}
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
    for (const MotionFormat* format : writableFormats())
        mFormat->addItem(format->description(), format->key()); // the key is what "export/format" stores
    mFormat->setCurrentIndex(std::max(0, mFormat->findData(settings.value(QStringLiteral("export/format"), QStringLiteral("bvh")))));

    mProfile = new QComboBox(this);
    mProfile->addItem(tr("None — the numbers as they are"), QString());
    mProfile->addItem(tr("Blender — metres, Z up, facing −Y"), QStringLiteral("blender"));
    mProfile->addItem(tr("Unity — metres, Y up, facing +Z"), QStringLiteral("unity"));
    mProfile->addItem(tr("Unreal — centimetres, Z up, facing +X, root motion on a root bone"), QStringLiteral("unreal"));
    mProfile->addItem(tr("Maya — centimetres, Y up, facing +Z"), QStringLiteral("maya"));
    mProfile->setToolTip(tr("Units, axes and root motion the engine expects; a character without units in its file is "
                            "taken to be 1.75 m tall"));
    mProfile->setCurrentIndex(std::max(0, mProfile->findData(settings.value(QStringLiteral("export/profile"), QString()))));

    mTarget = new QLineEdit(settings.value(QStringLiteral("export/target")).toString(), this);
    mTarget->setObjectName(QStringLiteral("targetSkeleton"));
    mTarget->setPlaceholderText(tr("The input's own skeleton"));
    mTarget->setClearButtonEnabled(true);
    mTarget->setToolTip(tr("A motion file (BVH, FBX, glTF) whose skeleton every motion is written on: joints are matched "
                           "by body role, each limb points as in the bred motion, the travel is scaled by the legs' length"));
    auto* browseTarget = new QPushButton(tr("Choose…"), this);
    auto* targetRow = new QHBoxLayout;
    targetRow->addWidget(mTarget, 1);
    targetRow->addWidget(browseTarget);

    mPattern = new QLineEdit(settings.value(QStringLiteral("export/pattern"), ExportRequest().pattern).toString(), this);
    mPattern->setObjectName(QStringLiteral("pattern"));
    mPattern->setToolTip(tr("{project}, {generation}, {index} and {name} are replaced; a name that is taken gets a number"));
    mKeepSpaces = new QCheckBox(tr("Keep spaces"), this);
    mKeepSpaces->setChecked(settings.value(QStringLiteral("export/keepSpaces"), false).toBool());
    mKeepSpaces->setToolTip(tr("Keep spaces in file names; otherwise they become '_', which every tool and command line takes"));
    mPreview = new QLabel(this);
    mPreview->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* sources = new QVBoxLayout;
    for (QRadioButton* b : {mSelection, mLibrary, mGeneration})
        sources->addWidget(b);
    auto* form = new QFormLayout;
    form->addRow(tr("Export"), sources);
    form->addRow(tr("Folder"), folderRow);
    form->addRow(tr("Format"), mFormat);
    form->addRow(tr("Engine"), mProfile);
    form->addRow(tr("Skeleton"), targetRow);
    form->addRow(tr("File names"), mPattern);
    form->addRow(QString(), mKeepSpaces);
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
    connect(browseTarget, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Skeleton to Write On"), QFileInfo(mTarget->text()).absolutePath(),
                                                          skeletonFileFilters());
        if (!file.isEmpty())
            mTarget->setText(file);
    });
    connect(mFormat, &QComboBox::currentIndexChanged, this, &ExportDialog::updatePreview);
    connect(mPattern, &QLineEdit::textChanged, this, &ExportDialog::updatePreview);
    connect(mKeepSpaces, &QCheckBox::toggled, this, &ExportDialog::updatePreview);
    for (QRadioButton* b : {mSelection, mLibrary, mGeneration})
        connect(b, &QRadioButton::toggled, this, &ExportDialog::updatePreview);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        QSettings settings;
        settings.setValue(QStringLiteral("export/folder"), mFolder->text());
        settings.setValue(QStringLiteral("export/format"), mFormat->currentData());
        settings.setValue(QStringLiteral("export/pattern"), mPattern->text());
        settings.setValue(QStringLiteral("export/keepSpaces"), mKeepSpaces->isChecked());
        settings.setValue(QStringLiteral("export/profile"), mProfile->currentData());
        settings.setValue(QStringLiteral("export/target"), mTarget->text().trimmed());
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
    r.keepSpaces = mKeepSpaces->isChecked();
    r.profile = mProfile->currentData().toString();
    r.targetSkeleton = mTarget->text().trimmed();
    return r;
}

QString ExportDialog::preview() const
{
    return mPreview->text();
}

void ExportDialog::updatePreview()
{
    const ExportRequest r = request();
    const QString extension = mFormat->currentData().toString();
    if (!mFirstItem) {
        ExportItem example;
        example.generation = r.source == ExportRequest::Source::Library ? -1 : 3;
        example.index = 7;
        example.name = r.source == ExportRequest::Source::Library ? tr("Proud walk") : QString();
        mPreview->setText(tr("For example: %1").arg(exportFileName(r.pattern, mProject, example, extension, r.keepSpaces)));
        return;
    }
    const int count = mCounts[r.source == ExportRequest::Source::Selection ? 0 : r.source == ExportRequest::Source::Library ? 1 : 2];
    if (count <= 0) {
        mPreview->setText(tr("Nothing to export from here"));
        return;
    }
    const QString first = exportFileName(r.pattern, mProject, mFirstItem(r.source), extension, r.keepSpaces);
    mPreview->setText(count == 1 ? tr("File: %1").arg(first) : tr("First file: %1 (and %2 more)").arg(first).arg(count - 1));
}

} // namespace evo
