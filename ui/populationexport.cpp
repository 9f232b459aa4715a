// PopulationView's way out: the Export Motions dialog and its background writer, and the
// contact sheet (split from populationview.cpp, which builds and drives the view).

#include "ui/populationview.h"

#include "ui/document.h"
#include "ui/exportdialog.h"
#include "sketch/sheet.h"

#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>

namespace evo {

QString PopulationView::projectName() const
{
    const QString path = mDocument->filePath();
    return path.isEmpty() ? tr("untitled") : QFileInfo(path).completeBaseName();
}

std::vector<ExportItem> PopulationView::exportItems(ExportRequest::Source source) const
{
    std::vector<ExportItem> items;
    const EvolutionSession* session = mController->session();
    if (!session)
        return items;
    auto individual = [&](int i) {
        ExportItem item;
        item.generation = session->current();
        item.index = i;
        item.name = tr("g%1-%2").arg(item.generation).arg(i);
        item.clip = mController->clipWith(session->motionOf(i));
        // Shown with the feet locked (motionOf() locks with the session's settings): the files
        // say where (the input's contact spans, the same frames). Library motions do not record
        // how they were made, so they carry none.
        item.clip.contacts = session->contactsOf(i);
        items.push_back(std::move(item));
    };
    switch (source) {
    case ExportRequest::Source::Selection:
        if (session->current() >= 0)
            for (int i : mController->selection())
                individual(i);
        break;
    case ExportRequest::Source::Generation:
        for (int i = 0; i < mController->individualCount(); ++i)
            individual(i);
        break;
    case ExportRequest::Source::Library:
        for (int k = 0; k < int(session->library().size()); ++k) {
            const LibraryEntry& entry = session->library()[size_t(k)];
            ExportItem item;
            item.index = k;
            item.name = entry.name;
            item.clip = mController->clipWith(entry.motion);
            items.push_back(std::move(item));
        }
        break;
    }
    return items;
}

void PopulationView::exportMotions()
{
    const EvolutionSession* session = mController->session();
    if (!session || isBusy())
        return;
    // The preview names the real first file: what exportItems() would give first, without its clip.
    auto first = [this, session](ExportRequest::Source source) {
        ExportItem item;
        const std::vector<int>& picked = mController->selection();
        if (source == ExportRequest::Source::Library) {
            if (!session->library().empty()) {
                item.index = 0;
                item.name = session->library().front().name;
            }
        } else {
            item.generation = session->current();
            item.index = source == ExportRequest::Source::Selection && !picked.empty() ? picked.front() : 0;
            item.name = tr("g%1-%2").arg(item.generation).arg(item.index);
        }
        return item;
    };
    ExportDialog dialog(int(mController->selection().size()), int(session->library().size()), mController->individualCount(),
                        projectName(), first, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    if (Status s = startExport(dialog.request()); !s)
        QMessageBox::warning(this, tr("Export"), s.error().message);
}

Status PopulationView::startExport(const ExportRequest& request, Existing existing)
{
    if (isBusy())
        return Error{QString(), 0, tr("wait for the current job to finish, or cancel it")};
    if (request.folder.isEmpty())
        return Error{QString(), 0, tr("choose a folder to export to")};
    auto planned = planExport(exportItems(request.source), request, projectName(), mDocument->input());
    if (!planned)
        return planned.error();
    ExportPlan plan = std::move(planned.value());
    if (plan.items.empty())
        return Error{QString(), 0, tr("there is nothing to export: select individuals, save to the library or breed first")};
    bool replace = existing == Existing::Replace;
    if (existing == Existing::Ask && !plan.existing.isEmpty()) {
        QMessageBox box(QMessageBox::Question, tr("Export"),
                        tr("%1 of the %2 files exist already in %3.").arg(plan.existing.size()).arg(plan.paths.size()).arg(request.folder),
                        QMessageBox::Cancel, this);
        box.setInformativeText(tr("Replace them, or keep them and write only the others?"));
        QPushButton* replaceButton = box.addButton(tr("Replace"), QMessageBox::DestructiveRole);
        QPushButton* keepButton = box.addButton(tr("Keep Existing"), QMessageBox::AcceptRole);
        box.setDefaultButton(keepButton);
        box.exec();
        if (box.clickedButton() != replaceButton && box.clickedButton() != keepButton)
            return Ok{}; // the designer cancelled: nothing written
        replace = box.clickedButton() == replaceButton;
    }
    mExportCancel->store(false);
    const int total = int(plan.items.size());
    emit busyChanged(true, tr("Exporting %1 motions to %2…").arg(total).arg(request.folder));
    auto cancel = mExportCancel;
    QPointer<PopulationView> self(this);
    const QString folder = request.folder;
    mExportWatcher.setFuture(QtConcurrent::run([plan = std::move(plan), replace, cancel, self] {
        return runExport(plan, replace, cancel.get(), [self](int done, int all) {
            QMetaObject::invokeMethod(qApp, [self, done, all] {
                if (self)
                    emit self->progress(done, all);
            });
        });
    }));
    disconnect(&mExportWatcher, nullptr, this, nullptr);
    connect(&mExportWatcher, &QFutureWatcherBase::finished, this, [this, folder, total] {
        mLastExport = mExportWatcher.result();
        const ExportOutcome& o = mLastExport;
        QString message = o.cancelled ? tr("Export cancelled: %1 of %2 files written to %3").arg(o.written).arg(total).arg(folder)
                                      : tr("Exported %1 files to %2").arg(o.written).arg(folder);
        if (o.skipped > 0)
            message += tr("; %1 existing files kept").arg(o.skipped);
        if (!o.errors.isEmpty())
            message += tr("; %1 failed: %2").arg(o.errors.size()).arg(o.errors.front());
        emit busyChanged(false, message);
    });
    return Ok{};
}

Status PopulationView::exportContactSheet(QString path)
{
    const bool picked = !mController->selection().empty();
    std::vector<ExportItem> items = exportItems(picked ? ExportRequest::Source::Selection : ExportRequest::Source::Generation);
    if (items.empty())
        return Error{QString(), 0, tr("there is no generation to draw yet: breed first")};
    return writeSheet(std::move(items), std::move(path), tr("%1 generation %2.png").arg(projectName()).arg(session()->current()), false);
}

Status PopulationView::exportLibrarySheet(QString path)
{
    std::vector<ExportItem> items = exportItems(ExportRequest::Source::Library);
    if (items.empty())
        return Error{QString(), 0, tr("the library is empty: save motions to it first (L)")};
    return writeSheet(std::move(items), std::move(path), tr("%1 library.png").arg(projectName()), true);
}

Status PopulationView::writeSheet(std::vector<ExportItem> items, QString path, const QString& suggestion, bool library)
{
    if (path.isEmpty()) {
        QSettings settings;
        const QString proposed = QDir(settings.value(QStringLiteral("export/folder"), QDir::homePath()).toString()).filePath(suggestion);
        path = QFileDialog::getSaveFileName(this, library ? tr("Library Contact Sheet") : tr("Export Contact Sheet"), proposed,
                                            tr("PNG images (*.png)"));
        if (path.isEmpty())
            return Ok{};
        if (!path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
            path += QLatin1String(".png");
    }
    const EvolutionSession* session = mController->session();
    std::vector<SheetMotion> motions;
    for (ExportItem& item : items) {
        QString label = tr("generation %1 #%2").arg(item.generation).arg(item.index);
        if (library) {
            const LibraryEntry& e = session->library()[size_t(item.index)];
            label = e.generation >= 0 ? tr("%1 (generation %2 #%3)").arg(e.name).arg(e.generation).arg(e.individual) : e.name;
        }
        motions.push_back({label, std::move(item.clip)});
    }
    const QImage sheet = drawSheet(motions);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !sheet.save(&file, "PNG") || !file.commit())
        return Error{path, 0, tr("cannot write the picture: %1").arg(file.errorString())};
    emit busyChanged(false, tr("Contact sheet of %1 motions saved to %2").arg(motions.size()).arg(path));
    return Ok{};
}

} // namespace evo
