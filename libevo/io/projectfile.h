#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/motion/motion.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace evo {

struct SaveFaults;

// The .motionevo project (JSON, versioned): the input clip embedded, the search space, and
// the designer's settings, history and library (kept as JSON objects until the evolution
// issue gives them types; a project read and written keeps them unchanged).
struct Project {
    Clip input;
    SearchSpace space;
    QJsonObject settings;
    QJsonObject history;
    QJsonObject library;
    // The schema version it was read from (kProjectVersion for new ones); written files always
    // carry kProjectVersion. openSession() upgrades older settings (see sessionfile.h).
    int version = 2;

    // The content: `version` says where it came from, not what it holds (a version 1 file read
    // and written again is the same project).
    bool operator==(const Project& o) const
    {
        return input == o.input && space == o.space && settings == o.settings && history == o.history && library == o.library;
    }
};

// The schema version this build writes; it reads versions 1 … kProjectVersion.
// 2: filter tolerances and scores are judged against the input, in cm (balance), cm³
//    (collision) and cm/s (skate); version 1's were absolute sums in file units.
constexpr int kProjectVersion = 2;

// JSON text of a project (UTF-8, indented).
QByteArray writeProject(const Project& project);
// Parses project text. Errors name the file and, for JSON syntax errors, the line; a
// version newer than kProjectVersion is refused with a message saying so; the embedded clip
// and the search space are validated (validateSearchSpace) before returning.
Result<Project> readProject(const QByteArray& text, const QString& fileName);

// Reads a .motionevo file.
Result<Project> loadProject(const QString& path);
// Writes atomically (temporary file, flush, rename; QSaveFile): on any failure the previous
// file is untouched.
Status saveProject(const QString& path, const Project& project);
// The same with faults injected (tests only; libevo/io/atomicsave.h).
Status saveProject(const QString& path, const Project& project, const SaveFaults& faults);

} // namespace evo
