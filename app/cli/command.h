#pragma once

// motionevo-cli's commands: one table, one entry per command, each with its own options.
// main.cpp finds the command named first on the command line, parses the rest with that
// command's options only (an option of another command is a usage error, exit 2) and runs it.

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

namespace cli {

// Exit codes (README, `motionevo-cli --help`).
constexpr int kDone = 0;
constexpr int kFailed = 1; // an input or run error; the message on stderr says which
constexpr int kUsage = 2;  // a usage error; the command's usage follows the message on stderr

struct Command;

// One run of a command: its parsed options and its positional arguments (the command's name
// is not among them).
class Invocation {
public:
    Invocation(const Command& command, const QCommandLineParser& parser);

    const Command& command() const { return mCommand; }
    const QStringList& args() const { return mArgs; }
    QString arg(qsizetype i) const { return mArgs.value(i); }

    bool isSet(const QString& option) const { return mParser.isSet(option); }
    QString value(const QString& option) const { return mParser.value(option); }

    // Prints "motionevo-cli: MESSAGE" and the command's usage on stderr; returns kUsage.
    int usage(const QString& message) const;

    // --OPTION as a number or a whole number, left unchanged when the option is not given
    // (or given its default); false after printing what is wrong.
    bool number(const QString& option, double& target) const;
    bool integer(const QString& option, int& target) const;

private:
    const Command& mCommand;
    const QCommandLineParser& mParser;
    QStringList mArgs;
};

struct Command {
    using Run = int (*)(const Invocation&); // returns kDone, kFailed or kUsage

    Command(QString name, QString synopsis, QString summary, QList<QCommandLineOption> options, Run run, bool draws = false,
            QString drawsWith = QString())
        : name(std::move(name)), synopsis(std::move(synopsis)), summary(std::move(summary)), options(std::move(options)), run(run),
          draws(draws), drawsWith(std::move(drawsWith))
    {
    }

    QString name;     // "info"
    QString synopsis; // what follows the name in the usage line: "FILE [--take T]"
    QString summary;  // what it does, one or more lines of at most ~64 characters
    QList<QCommandLineOption> options;
    Run run;
    // The command draws (text needs a QGuiApplication, on the offscreen platform): always, or
    // only when the option `drawsWith` is given.
    bool draws;
    QString drawsWith;

    // The usage printed on a usage error and by `motionevo-cli COMMAND --help`.
    QString usageText() const;
};

// Every command, in the order the help lists them. The groups live one per file.
const std::vector<Command>& commands();
const Command* findCommand(const QString& name);
// The top-level help: every command's usage line and summary, and the exit codes.
QString overview();

std::vector<Command> clipCommands();    // clipcommands.cpp: info, positions, body, convert, loop, mirror, retarget
std::vector<Command> projectCommands(); // projectcommands.cpp: init, genes, phenotype, filters
std::vector<Command> crowdCommands();   // crowdcommands.cpp: evolve, amplify, merge, bench
std::vector<Command> sheetCommands();   // sheetcommand.cpp: sheet

} // namespace cli
