#pragma once

#include "libevo/io/motionformat.h"

#include <QByteArray>
#include <QString>

namespace evo {

// The import helper: a small program (motionevo-import, app/import/main.cpp) that reads one
// FBX, glTF or Collada file with Assimp in its own process and sends the clip back on its
// standard output. Debian's Assimp 5.2.5 dereferences null on some malformed glTF and asks
// for gigabytes on some malformed FBX; in the helper that costs one failed import, not the
// program and the user's unsaved work.
//
// The helper is invoked as `motionevo-import FILE_NAME [TAKE]` with the file's bytes on its
// standard input; FILE_NAME names the input in errors and is what relative references (glTF
// buffers) resolve against. Its standard output is encodeImport() of what it read.
inline constexpr const char* kImportHelperName = "motionevo-import";

// The longest an import may take before it is stopped and reported as hanging.
inline constexpr int kImportTimeoutSeconds = 600;

// Where the helper is: $MOTIONEVO_IMPORT_HELPER if that is set (set and empty: none, import
// in this process); else beside the running program (the build tree); else
// ../libexec/motionevo/ from it (the installed layout); else the helper of the build tree this
// library was built in (tests run from there). Empty when there is none.
QString importHelperPath();

// Runs the helper at `helper` on the bytes and returns the clip it read, or an Error naming
// options.fileName: the helper's own import error unchanged, or what happened to it (it
// crashed, ran out of memory, hung for kImportTimeoutSeconds, could not start, or
// options.cancel was set: the helper is then ended within 50 ms).
Result<LoadedClip> importInHelper(const QString& helper, const QByteArray& bytes, const ReadOptions& options);

// The helper's answer: a clip with its warnings and takes, or an error (its line and
// message; the file is the caller's name for the input). Exact: every double as written.
QByteArray encodeImport(const Result<LoadedClip>& result);
// Reads an answer back. A truncated or malformed answer, or a clip that does not
// validate, is an Error naming `fileName`.
Result<LoadedClip> decodeImport(const QByteArray& answer, const QString& fileName);

} // namespace evo
