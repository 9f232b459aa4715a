#include "app/cli/command.h"

#include "app/cli/common.h"

#include <cstdio>

namespace cli {

Invocation::Invocation(const Command& command, const QCommandLineParser& parser)
    : mCommand(command), mParser(parser), mArgs(parser.positionalArguments())
{
}

int Invocation::usage(const QString& message) const
{
    printError(message);
    std::fputs(qUtf8Printable(mCommand.usageText()), stderr);
    return kUsage;
}

bool Invocation::number(const QString& option, double& target) const
{
    if (!isSet(option))
        return true;
    bool ok = false;
    const double v = value(option).toDouble(&ok);
    if (!ok) {
        usage(QStringLiteral("--%1: \"%2\" is not a number").arg(option, value(option)));
        return false;
    }
    target = v;
    return true;
}

bool Invocation::integer(const QString& option, int& target) const
{
    if (value(option).isEmpty())
        return true;
    bool ok = false;
    const int v = value(option).toInt(&ok);
    if (!ok) {
        usage(QStringLiteral("--%1: \"%2\" is not a whole number").arg(option, value(option)));
        return false;
    }
    target = v;
    return true;
}

QString Command::usageText() const
{
    QString text = QStringLiteral("Usage: motionevo-cli %1 %2\n").arg(name, synopsis);
    for (const QString& line : summary.split(QLatin1Char('\n')))
        text += QStringLiteral("  %1\n").arg(line);
    if (options.isEmpty())
        return text;
    // The options' help as QCommandLineParser lays it out, without its own usage line.
    QCommandLineParser parser;
    parser.addOptions(options);
    const QString help = parser.helpText();
    const qsizetype start = help.indexOf(QLatin1String("Options:"));
    if (start >= 0)
        text += QLatin1Char('\n') + help.mid(start);
    return text;
}

const std::vector<Command>& commands()
{
    static const std::vector<Command> all = [] {
        std::vector<Command> list;
        for (auto group : {clipCommands, projectCommands, crowdCommands, sheetCommands})
            for (Command& c : group())
                list.push_back(std::move(c));
        return list;
    }();
    return all;
}

const Command* findCommand(const QString& name)
{
    for (const Command& c : commands())
        if (c.name == name)
            return &c;
    return nullptr;
}

QString overview()
{
    QString text = QStringLiteral("Usage: motionevo-cli COMMAND [arguments] [options]\n"
                                  "       motionevo-cli COMMAND --help     that command's options\n\n"
                                  "MotionEvo engine on the command line: JSON on stdout, errors on stderr.\n\n"
                                  "Commands:\n");
    for (const Command& c : commands()) {
        text += QStringLiteral("  %1 %2\n").arg(c.name, c.synopsis);
        for (const QString& line : c.summary.split(QLatin1Char('\n')))
            text += QStringLiteral("      %1\n").arg(line);
    }
    text += QStringLiteral("\nExit codes: 0 done, 1 an input or run error (the message says which), 2 a usage error.\n");
    return text;
}

} // namespace cli
