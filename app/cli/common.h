#pragma once

// What several command groups share: printing, loading inputs, writing outputs, and the
// options more than one command takes. Errors go to stderr as "motionevo-cli: MESSAGE".

#include "libevo/core/error.h"
#include "libevo/io/exportprofile.h"
#include "libevo/io/projectfile.h"
#include "libevo/motion/retarget.h"

#include <QByteArray>
#include <QCommandLineOption>
#include <QString>

#include <cstdint>
#include <optional>

namespace cli {

class Invocation;

void printError(const QString& message);
void printLine(const QByteArray& json); // one line on stdout, flushed

// A project, or nullopt after printing why not.
std::optional<evo::Project> loadProject(const QString& path);
// A motion file (warnings to stderr), or a project's input clip; nullopt after printing the error.
std::optional<evo::Clip> loadClip(const QString& path, const QString& take = QString());
// Writes `clip` in the format `path`'s extension names; kDone, or kFailed after printing why not.
int writeClip(const QString& path, const evo::Clip& clip);
// Writes `bytes` to `path` atomically (the previous file stays on any error).
evo::Status saveBytes(const QString& path, const QByteArray& bytes);

// The joint map from `source` onto `target` by body role, overridden by the file at `mapPath`
// when it is not empty; nullopt after printing why not (`context` starts the message).
std::optional<evo::RetargetMap> jointMapFor(const evo::Clip& source, const evo::Clip& target, const QString& context,
                                            const QString& mapPath);

// Options shared by several commands.
QCommandLineOption takeOption();
QCommandLineOption outOption(const QString& description);
QCommandLineOption jsonOption();
QCommandLineOption footLockOption(const QString& description);
QCommandLineOption seedOption();
QCommandLineOption filtersOption();
QList<QCommandLineOption> profileOptions(); // --profile, --root-motion, --height

// --profile with --root-motion and --height: `ok` false after printing a usage error;
// `profile` empty without --profile.
struct ProfileArguments {
    bool ok = true;
    std::optional<evo::ExportProfile> profile;
};
ProfileArguments parseProfile(const Invocation& call);
// The plan of a profile for `input`, its note (how big the character was taken to be) on
// stderr; nullopt after printing the error.
std::optional<evo::ProfilePlan> planAndNote(const evo::Clip& input, const evo::ExportProfile& profile, const QString& what);
// --foot-lock on|off: `ok` false after printing a usage error; `on` empty when not given.
struct FootLockArgument {
    bool ok = true;
    std::optional<bool> on;
};
FootLockArgument parseFootLock(const Invocation& call);
// --seed S (a whole number 0 … 2^64 − 1): false after printing a usage error.
bool parseSeed(const Invocation& call, std::uint64_t& seed);

} // namespace cli
