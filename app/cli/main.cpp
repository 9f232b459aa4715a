// motionevo-cli: the engine, scripted. `motionevo-cli COMMAND [arguments] [options]`: JSON on
// stdout, errors on stderr; exit code 0 done, 1 an input or run error, 2 a usage error.
// Only dispatch here: the commands are in app/cli/*commands.cpp, the work is libevo's.

#include "app/cli/command.h"
#include "app/cli/common.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>
#include <cstring>
#include <memory>

namespace {

// Whether this command line draws text, which needs a QGuiApplication (and no display: the
// offscreen platform).
bool draws(const cli::Command& command, int argc, char* argv[])
{
    if (command.draws)
        return true;
    if (command.drawsWith.isEmpty())
        return false;
    const QByteArray option = "--" + command.drawsWith.toUtf8();
    for (int i = 2; i < argc; ++i)
        if (std::strcmp(argv[i], option.constData()) == 0 || std::strncmp(argv[i], (option + '=').constData(), size_t(option.size()) + 1) == 0)
            return true;
    return false;
}

std::unique_ptr<QCoreApplication> makeApplication(bool drawing, int& argc, char* argv[])
{
    if (!drawing)
        return std::make_unique<QCoreApplication>(argc, argv);
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    // stderr is for our errors: Qt's note that it made a runtime folder itself is noise here.
    qInstallMessageHandler([](QtMsgType type, const QMessageLogContext& context, const QString& message) {
        if (!message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR not set")))
            std::fprintf(stderr, "%s\n", qUtf8Printable(qFormatLogMessage(type, context, message)));
    });
    return std::make_unique<QGuiApplication>(argc, argv);
}

int overviewAnd(int code, const QString& error = QString())
{
    if (!error.isEmpty())
        cli::printError(error);
    std::fputs(qUtf8Printable(cli::overview()), code == cli::kDone ? stdout : stderr);
    return code;
}

} // namespace

int main(int argc, char* argv[])
{
    const QString first = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();
    const cli::Command* command = cli::findCommand(first);
    std::unique_ptr<QCoreApplication> app = makeApplication(command && draws(*command, argc, argv), argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("motionevo-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONEVO_VERSION));
    QStringList arguments = QCoreApplication::arguments();

    if (!command) {
        if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
            std::printf("motionevo-cli %s\n", MOTIONEVO_VERSION);
            return cli::kDone;
        }
        if (first == QLatin1String("--help") || first == QLatin1String("-h"))
            return overviewAnd(cli::kDone);
        if (first == QLatin1String("help")) { // help [COMMAND]
            if (argc == 2)
                return overviewAnd(cli::kDone);
            if (const cli::Command* asked = cli::findCommand(arguments.value(2)); asked && argc == 3) {
                std::fputs(qUtf8Printable(asked->usageText()), stdout);
                return cli::kDone;
            }
            return overviewAnd(cli::kUsage, QStringLiteral("help: expected one command"));
        }
        if (first.isEmpty())
            return overviewAnd(cli::kUsage, QStringLiteral("no command given"));
        if (first.startsWith(QLatin1Char('-')))
            return overviewAnd(cli::kUsage, QStringLiteral("expected a command before the options, not %1").arg(first));
        return overviewAnd(cli::kUsage, QStringLiteral("unknown command \"%1\"").arg(first));
    }

    // The command's own options only: anything else is a usage error, with its usage.
    QCommandLineParser parser;
    parser.addOptions(command->options);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")}, QStringLiteral("This command's usage."));
    parser.addOption(help);
    arguments.removeAt(1); // the command's name: the parser sees the program and then the command's arguments
    if (!parser.parse(arguments)) {
        cli::printError(parser.errorText());
        std::fputs(qUtf8Printable(command->usageText()), stderr);
        return cli::kUsage;
    }
    if (parser.isSet(help)) {
        std::fputs(qUtf8Printable(command->usageText()), stdout);
        return cli::kDone;
    }
    return command->run(cli::Invocation(*command, parser));
}
