#pragma once

#include "libevo/core/error.h"
#include "libevo/deform/searchspace.h"
#include "libevo/evolve/history.h"
#include "libevo/motion/motion.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

namespace evo {

struct SaveFaults;

// The .motionevo project (JSON, versioned): the input clip embedded, the search space, and
// the designer's settings, history and library (kept as JSON objects until the evolution
// issue gives them types; a project read and written keeps them unchanged).
// A project file's "settings", "history" and "library" objects as JSON (io/sessionfile.h).
struct EvolutionJson {
    QJsonObject settings, history, library;
    bool empty() const { return settings.isEmpty() && history.isEmpty() && library.isEmpty(); }
    bool operator==(const EvolutionJson&) const = default;
};

struct Project {
    Clip input;
    SearchSpace space;
    // The designer's evolution (io/sessionfile.h writes it as "settings", "history", "library").
    EvolutionState evolution;
    // A file whose evolution objects cannot be read (an early version's, or damaged) still opens:
    // `evolution` is empty, `evolutionProblem` says why (a sentence naming the JSON path) and the
    // objects are kept here, written back unchanged for as long as `evolution` stays empty, so
    // nothing is lost until the designer starts a new evolution.
    EvolutionJson unreadEvolution;
    QString evolutionProblem;
    // The schema version it was read from (kProjectVersion for new ones); written files always
    // carry kProjectVersion. openSession() upgrades older settings (see sessionfile.h).
    int version = 2;

    // The content: `version` says where it came from, not what it holds (a version 1 file read
    // and written again is the same project).
    bool operator==(const Project& o) const
    {
        return input == o.input && space == o.space && evolution == o.evolution && unreadEvolution == o.unreadEvolution;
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
