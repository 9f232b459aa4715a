#include "libevo/io/atomicsave.h"

#include <QSaveFile>

namespace evo {

Status saveAtomically(const QString& path, const std::function<Status(QIODevice&)>& write, const SaveFaults& faults)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error{path, 0, QStringLiteral("cannot open for writing: %1").arg(file.errorString())};
    std::unique_ptr<QIODevice> wrapper = faults.through ? faults.through(file) : nullptr;
    Status written = write(wrapper ? *wrapper : file);
    wrapper.reset();
    if (written && faults.beforeCommit && !faults.beforeCommit())
        written = Error{path, 0, QStringLiteral("cannot save: the commit failed (injected fault)")};
    if (!written) {
        file.cancelWriting(); // the destructor removes the temporary file
        return written;
    }
    if (!file.commit())
        return Error{path, 0, QStringLiteral("cannot save: %1").arg(file.errorString())};
    return Ok{};
}

} // namespace evo
