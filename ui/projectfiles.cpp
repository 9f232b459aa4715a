// MainWindow's project files: opening (in the background, with a take picker when a file has
// several), importing a clip, saving, recent files, the title, dropping files on the window,
// autosave and recovery after a crash.

#include "ui/mainwindow.h"

#include "ui/channeltree.h"
#include "ui/document.h"
#include "ui/filefilters.h"
#include "ui/populationview.h"
#include "ui/statusline.h"
#include "ui/takedialog.h"

#include <QCloseEvent>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>

namespace evo {

namespace {
constexpr int kMaxRecent = 8;
} // namespace


QString MainWindow::autosavePath()
{
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return QDir(dir).filePath(QStringLiteral("autosave.motionevo"));
}

void MainWindow::importMotion()
{
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Motion"), settings.value(QStringLiteral("lastFolder")).toString(),
                                                      motionFileFilters());
    if (path.isEmpty())
        return;
    QString take;
    auto all = Document::loadTakes(path);
    if (all && all.value().size() > 1) {
        const int chosen = askTake(path, all.value());
        if (chosen < 0)
            return;
        take = QString::number(chosen);
    }
    if (Status s = mDocument->importMotion(path, take); !s)
        showError(tr("Cannot import"), s.error().toString());
}

int MainWindow::askTake(const QString& path, const std::vector<Document::Loaded>& loaded)
{
    const QStringList takes = loaded.front().takes;
    std::vector<TakeChoice> choices;
    for (qsizetype t = 0; t < takes.size(); ++t)
        choices.push_back({takes[t], size_t(t) < loaded.size() ? loaded[size_t(t)].project.input.motion.frameCount() : 0});
    QSettings settings;
    const QString last = settings.value(QStringLiteral("lastTake")).toString();
    const int chosen = mChooseTake ? mChooseTake(path, choices)
                                   : chooseTake(this, path, choices, int(std::max<qsizetype>(0, takes.indexOf(last))));
    if (chosen >= 0 && chosen < int(takes.size()))
        settings.setValue(QStringLiteral("lastTake"), takes[chosen]);
    return chosen >= 0 && chosen < int(takes.size()) ? chosen : -1;
}

void MainWindow::openFileInBackground(const QString& path)
{
    const int ticket = ++mLoadTicket;
    if (mLoadCancel)
        *mLoadCancel = true; // superseded
    mLoadCancel = std::make_shared<std::atomic<bool>>(false);
    mStatus->setState(tr("Reading %1…").arg(path)); // until it is read, cancelled or superseded
    mBusy->show();
    // Every take is read (a file with several is small enough), so the picker can show their
    // frame counts and the chosen one needs no second read.
    auto* watcher = new QFutureWatcher<Result<std::vector<Document::Loaded>>>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, ticket, path] {
        watcher->deleteLater();
        if (ticket != mLoadTicket)
            return; // cancelled or superseded: keep what is open
        mBusy->hide();
        mStatus->setState(QString());
        auto loaded = watcher->result();
        if (!loaded) {
            showError(tr("Cannot open"), loaded.error().toString());
            return;
        }
        std::vector<Document::Loaded>& takes = loaded.value();
        int chosen = 0;
        if (takes.size() > 1) {
            chosen = askTake(path, takes);
            if (chosen < 0) {
                mStatus->setText(tr("No take chosen; the open project is unchanged"));
                return;
            }
        }
        mDocument->adopt(std::move(takes[size_t(chosen)]), path);
        afterOpen(path);
    });
    watcher->setFuture(QtConcurrent::run([path, cancel = std::shared_ptr<const std::atomic<bool>>(mLoadCancel)] {
        return Document::loadTakes(path, cancel);
    }));
}

bool MainWindow::openFile(const QString& path, bool quiet, const QString& take)
{
    if (take.isEmpty() && !quiet) {
        auto all = Document::loadTakes(path);
        if (all && all.value().size() > 1) {
            const int chosen = askTake(path, all.value());
            if (chosen < 0)
                return false;
            mDocument->adopt(std::move(all.value()[size_t(chosen)]), path);
            afterOpen(path);
            return true;
        }
    }
    if (Status s = mDocument->open(path, take); !s) {
        if (!quiet)
            showError(tr("Cannot open"), s.error().toString());
        else
            mStatus->setText(s.error().toString());
        return false;
    }
    afterOpen(path);
    return true;
}

void MainWindow::afterOpen(const QString& path)
{
    if (!path.startsWith(QLatin1Char(':')))
        addRecent(path);
    // Start on something to look at: the channels of the lattice whose curves move most (a
    // thigh's swing, not a clavicle that barely moves; not the body-wide timing lattice), the
    // first one on a tie.
    const SearchSpace& space = mDocument->space();
    const Motion& motion = mDocument->input().motion;
    std::vector<int> shown;
    double most = -1.0;
    for (const Deformer& d : space.deformers) {
        if (!std::holds_alternative<LatticeDeformer>(d))
            continue;
        std::vector<int> channels;
        double range = 0.0;
        for (const ChannelRef& ref : deformerChannels(d)) {
            auto c = resolveChannel(mDocument->input().skeleton, ref);
            if (!c)
                continue;
            channels.push_back(c.value());
            double lo = 0.0, hi = 0.0;
            for (int f = 0; f < motion.frameCount(); ++f) {
                const double v = motion.value(f, c.value());
                lo = f == 0 ? v : std::min(lo, v);
                hi = f == 0 ? v : std::max(hi, v);
            }
            range = std::max(range, hi - lo);
        }
        if (!channels.empty() && channels.size() <= 4 && range > most + 1e-9) {
            most = range;
            shown = std::move(channels);
        }
    }
    if (!shown.empty())
        mChannels->selectChannels(shown);
    // Say what body was found: a clip read as "other" gets no foot-based filters, and the
    // designer should know why before breeding.
    const BodyRoles roles = findBodyRoles(mDocument->input());
    const QString body = roles.kind == BodyKind::Other
                             ? tr("no biped or quadruped found (%1)").arg(roles.note)
                             : tr("a %1, up %2, facing %3").arg(bodyKindName(roles.kind), roles.up.name(), roles.forward.name());
    mStatus->setText(tr("Opened %1: %2").arg(path.startsWith(QLatin1Char(':')) ? tr("the bundled sample") : path, body));
}

void MainWindow::chooseAndOpen(bool motionOnly)
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(this, motionOnly ? tr("New Project from Motion") : tr("Open"),
                                                      settings.value(QStringLiteral("lastFolder")).toString(),
                                                      motionOnly ? motionFileFilters() : openFileFilters());
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
    openFileInBackground(path);
}

bool MainWindow::save()
{
    if (mDocument->filePath().isEmpty())
        return saveAs();
    if (Status s = mDocument->save(mDocument->filePath()); !s) {
        showError(tr("Cannot save"), s.error().toString());
        return false;
    }
    QFile::remove(autosavePath()); // "Saved …" comes from Document::saved
    return true;
}

bool MainWindow::saveAs()
{
    QSettings settings;
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), settings.value(QStringLiteral("lastFolder")).toString(),
                                                tr("MotionEvo projects (*.motionevo)"));
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".motionevo");
    settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
    if (Status s = mDocument->save(path); !s) {
        showError(tr("Cannot save"), s.error().toString());
        return false;
    }
    addRecent(path);
    QFile::remove(autosavePath());
    return true;
}

bool MainWindow::maybeSave()
{
    if (!mDocument->isModified())
        return true;
    const auto answer = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to this project first?"),
                                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel)
        return false;
    return answer == QMessageBox::Discard || save();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    mPopulation->saveLayout();
    setView(View::Editor); // the layout is saved with the editor's docks showing
    settings.setValue(QStringLiteral("window/state"), saveState());
    QFile::remove(autosavePath()); // a clean exit: nothing to recover
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile() && maybeSave())
        openFileInBackground(urls.first().toLocalFile());
}

void MainWindow::addRecent(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    recent.removeAll(path);
    recent.prepend(path);
    settings.setValue(QStringLiteral("recentFiles"), recent.mid(0, kMaxRecent));
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    mRecentMenu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent)
        mRecentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            if (maybeSave())
                openFileInBackground(path);
        })->setToolTip(path);
    mRecentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle()
{
    const QString name = mDocument->filePath().isEmpty() ? mDocument->input().name : QFileInfo(mDocument->filePath()).fileName();
    setWindowTitle(tr("%1%2 — MotionEvo").arg(name.isEmpty() ? tr("Untitled") : name, mDocument->isModified() ? QStringLiteral(" *") : QString()));
}

void MainWindow::autosave()
{
    // Modified work, and a project that has no file of its own yet (a new one from a motion,
    // unmodified but not worth losing to a crash).
    const bool untitled = mDocument->filePath().isEmpty() && mDocument->input().motion.frameCount() > 0;
    if (!mDocument->isModified() && !untitled)
        return;
    if (Status s = mDocument->saveCopy(autosavePath()); !s)
        mStatus->setText(tr("Autosave failed: %1").arg(s.error().toString()));
}

bool MainWindow::offerRecovery()
{
    const QString path = autosavePath();
    if (!QFile::exists(path))
        return false;
    const auto answer = QMessageBox::question(this, tr("Recover work"),
                                              tr("MotionEvo did not close cleanly last time. Recover the autosaved project from %1?")
                                                  .arg(QFileInfo(path).lastModified().toString()),
                                              QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
    if (answer != QMessageBox::Yes) {
        QFile::remove(path);
        return false;
    }
    if (!openFile(path))
        return false;
    mDocument->detachFromFile(); // not a file of the user's: Save asks where it goes
    mStatus->setText(tr("Recovered the autosaved project; save it to keep it"));
    return true;
}

} // namespace evo
