// The one command that draws a picture of many motions: sheet.

#include "app/cli/command.h"
#include "app/cli/common.h"

#include "sketch/sheet.h"

#include <QImage>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cstdio>

namespace cli {
namespace {

int sheet(const Invocation& call)
{
    if (call.args().size() != 1 || !call.isSet(QStringLiteral("out")))
        return call.usage(QStringLiteral("expected: sheet FILE_OR_DIR --out sheet.png"));
    bool ok = false;
    const int columnCount = call.value(QStringLiteral("columns")).toInt(&ok);
    if (!ok || columnCount < 0 || columnCount > 1000)
        return call.usage(QStringLiteral("--columns: expected a number from 0 to 1000"));
    const QStringList size = call.value(QStringLiteral("cell")).split(QLatin1Char('x'));
    const int width = size.value(0).toInt(&ok), height = ok ? size.value(1).toInt(&ok) : 0;
    if (size.size() != 2 || !ok || width < 40 || height < 40 || width > 4000 || height > 4000)
        return call.usage(QStringLiteral("--cell: expected WIDTHxHEIGHT in pixels, each from 40 to 4000 (e.g. 320x220)"));
    const int most = call.value(QStringLiteral("limit")).toInt(&ok);
    if (!ok || most < 1 || most > 10000)
        return call.usage(QStringLiteral("--limit: expected a number from 1 to 10000"));
    QStringList warnings;
    auto motions = evo::gatherSheetMotions(call.arg(0), most, &warnings);
    for (const QString& w : warnings)
        std::fprintf(stderr, "sheet: %s\n", qUtf8Printable(w));
    if (!motions) {
        printError(motions.error().toString());
        return kFailed;
    }
    const QString out = call.value(QStringLiteral("out"));
    const QImage image = evo::drawSheet(motions.value(), QSize(width, height), columnCount);
    QSaveFile file(out);
    if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
        printError(QStringLiteral("%1: cannot write the picture (%2)").arg(out, file.errorString()));
        return kFailed;
    }
    printLine(QJsonDocument(QJsonObject{{QStringLiteral("motions"), int(motions.value().size())},
                                        {QStringLiteral("width"), image.width()},
                                        {QStringLiteral("height"), image.height()},
                                        {QStringLiteral("out"), out}})
                  .toJson(QJsonDocument::Compact));
    return kDone;
}

} // namespace

std::vector<Command> sheetCommands()
{
    std::vector<Command> list;
    list.push_back({QStringLiteral("sheet"), QStringLiteral("FILE_OR_DIR --out sheet.png [--columns N] [--cell WxH] [--limit N]"),
                    QStringLiteral("contact sheet: every 4th frame of each motion along its path (a\n"
                                   "file, a project's library, or a folder of files)"),
                    {outOption(QStringLiteral("The PNG to write.")),
                     {QStringLiteral("columns"), QStringLiteral("Columns (0: as square as fits)."), QStringLiteral("N"), QStringLiteral("0")},
                     {QStringLiteral("cell"), QStringLiteral("Cell size in pixels."), QStringLiteral("WxH"), QStringLiteral("320x220")},
                     {QStringLiteral("limit"), QStringLiteral("Most motions on the sheet."), QStringLiteral("N"), QStringLiteral("100")}},
                    sheet, true});
    return list;
}

} // namespace cli
