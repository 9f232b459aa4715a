#include "sketch/sheet.h"

#include "sketch/posesketch.h"

#include "libevo/io/motionformat.h"
#include "libevo/io/projectfile.h"
#include "libevo/io/sessionfile.h"

#include <QRegularExpression>
#include <QDir>
#include <QFileInfo>

#include <cmath>

namespace evo {

namespace {

// File-name order with runs of digits compared as numbers: variant_2 before variant_10.
bool naturalLess(const QString& a, const QString& b)
{
    qsizetype i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i].isDigit() && b[j].isDigit()) {
            qsizetype ei = i, ej = j;
            while (ei < a.size() && a[ei].isDigit())
                ++ei;
            while (ej < b.size() && b[ej].isDigit())
                ++ej;
            const QString na = a.mid(i, ei - i), nb = b.mid(j, ej - j);
            const QString ta = na.size() > 1 ? QString(na).remove(QRegularExpression(QStringLiteral("^0+"))) : na;
            const QString tb = nb.size() > 1 ? QString(nb).remove(QRegularExpression(QStringLiteral("^0+"))) : nb;
            if (ta.size() != tb.size())
                return ta.size() < tb.size();
            if (ta != tb)
                return ta < tb;
            i = ei;
            j = ej;
            continue;
        }
        const int c = QString::compare(a.mid(i, 1), b.mid(j, 1), Qt::CaseInsensitive);
        if (c != 0)
            return c < 0;
        ++i;
        ++j;
    }
    return a.size() - i < b.size() - j;
}

bool isProject(const QFileInfo& info)
{
    return info.suffix().compare(QLatin1String("motionevo"), Qt::CaseInsensitive) == 0;
}

Status gatherFile(const QFileInfo& info, std::vector<SheetMotion>& out)
{
    const QString path = info.filePath();
    if (!isProject(info)) {
        auto loaded = readMotionFile(path);
        if (!loaded)
            return loaded.error();
        out.push_back({info.fileName(), std::move(loaded.value().clip)});
        return Ok{};
    }
    auto project = loadProject(path);
    if (!project)
        return project.error();
    auto session = openSession(project.value());
    if (!session)
        return Error{path, 0, session.error().message};
    if (session.value().library().empty()) {
        out.push_back({info.completeBaseName(), project.value().input});
        return Ok{};
    }
    for (const LibraryEntry& entry : session.value().library()) {
        Clip clip = project.value().input;
        clip.motion = entry.motion;
        out.push_back({entry.name, std::move(clip)});
    }
    return Ok{};
}

} // namespace

Result<std::vector<SheetMotion>> gatherSheetMotions(const QString& path, int limit, QStringList* warnings)
{
    const QFileInfo info(path);
    if (!info.exists())
        return Error{path, 0, QStringLiteral("no such file or folder")};
    std::vector<SheetMotion> motions;
    if (!info.isDir()) {
        if (Status s = gatherFile(info, motions); !s)
            return s.error();
    } else {
        QFileInfoList files;
        for (const QFileInfo& f : QDir(path).entryInfoList(QDir::Files | QDir::Readable))
            if (isProject(f) || formatForPath(f.filePath()))
                files << f;
        std::sort(files.begin(), files.end(),
                  [](const QFileInfo& a, const QFileInfo& b) { return naturalLess(a.fileName(), b.fileName()); });
        for (const QFileInfo& f : files) {
            if (int(motions.size()) >= limit) {
                if (warnings)
                    *warnings << QStringLiteral("%1: %2 files; the sheet stops at %3 motions").arg(path).arg(files.size()).arg(limit);
                break;
            }
            if (Status s = gatherFile(f, motions); !s && warnings)
                *warnings << QStringLiteral("%1: skipped: %2").arg(f.fileName(), s.error().message);
        }
        if (motions.empty())
            return Error{path, 0, QStringLiteral("no motion file in this folder could be read")};
    }
    if (int(motions.size()) > limit) { // a project with a large library
        if (warnings)
            *warnings << QStringLiteral("%1: only the first %2 of %3 motions are drawn").arg(path).arg(limit).arg(motions.size());
        motions.resize(size_t(limit));
    }
    return motions;
}

QImage drawSheet(const std::vector<SheetMotion>& motions, QSize cell, int columns)
{
    if (motions.empty())
        return {};
    if (columns <= 0)
        columns = int(std::ceil(std::sqrt(double(motions.size()))));
    std::vector<SketchEntry> entries;
    entries.reserve(motions.size());
    for (const SheetMotion& m : motions) {
        SketchEntry e;
        e.skeleton = &m.clip.skeleton;
        e.poses = std::make_shared<const Poses>(computePoses(m.clip, true));
        e.label = m.label;
        e.frameStep = sketchStep(m.clip.motion.frameTime());
        entries.push_back(std::move(e));
    }
    return contactSheet(entries, cell, columns);
}

} // namespace evo
