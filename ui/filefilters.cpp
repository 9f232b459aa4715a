#include "ui/filefilters.h"

#include "libevo/io/motionformat.h"

#include <QCoreApplication>
#include <QStringList>

namespace evo {

namespace {
QString allFiles()
{
    return QCoreApplication::translate("FileFilters", "All files (*)");
}

QString joined(const QStringList& filters)
{
    return filters.join(QStringLiteral(";;"));
}
} // namespace

QString openFileFilters()
{
    return joined(
        QStringList{QCoreApplication::translate("FileFilters", "MotionEvo projects and motions (*.motionevo %1)").arg(readablePatterns()),
                    QCoreApplication::translate("FileFilters", "MotionEvo projects (*.motionevo)")}
        + readableFormatFilters() + QStringList{allFiles()});
}

QString motionFileFilters()
{
    return joined(readableFormatFilters());
}

QString skeletonFileFilters()
{
    return joined(readableFormatFilters() + QStringList{allFiles()});
}

} // namespace evo
