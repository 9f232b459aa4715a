#include "libevo/io/pipeline.h"

#include "libevo/evolve/amplify.h"
#include "libevo/evolve/variety.h"

#include "libevo/io/motionformat.h"
#include "libevo/io/sessionfile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace evo {

Status runScriptedEvolution(const Project& project, const QString& projectName, const ScriptedEvolution& run,
                            const std::function<void(const QByteArray&)>& report)
{
    if (run.generations < 1 || run.population < 1 || run.select < 1)
        return Error{QString(), 0, QStringLiteral("generations, population and select must be at least 1")};
    FilterSettings chosen;
    if (Status s = enableFilters(chosen, run.filters); !s) // the names are checked before any work
        return s.error();
    // A fresh run: the project's search space and clip, seeded by `run.seed`, whatever history
    // the project already holds (the result replaces it).
    auto opened = EvolutionSession::create(project.space, project.input, run.seed);
    if (!opened)
        return opened.error();
    EvolutionSession& session = opened.value();
    session.ga.populationSize = run.population;
    (void)enableFilters(session.filters, run.filters); // exactly the ones listed, checked above
    session.filters.footLock = run.footLock;

    const QDir out(run.outDir);
    if (!out.mkpath(QStringLiteral(".")))
        return Error{run.outDir, 0, QStringLiteral("cannot create the output folder")};
    Rng picker(run.seed ^ 0x5e1ec7ed5e1ec7edULL);
    for (int g = 0; g < run.generations; ++g) {
        std::vector<int> selected;
        if (session.current() >= 0) {
            const int size = int(session.currentGeneration().individuals.size());
            std::vector<int> pool(static_cast<size_t>(size));
            for (int i = 0; i < size; ++i)
                pool[size_t(i)] = i;
            for (int k = 0; k < std::min(run.select, size); ++k) {
                const int pick = k + int(picker.below(std::uint64_t(size - k)));
                std::swap(pool[size_t(k)], pool[size_t(pick)]);
                selected.push_back(pool[size_t(k)]);
            }
            std::sort(selected.begin(), selected.end());
        }
        QElapsedTimer timer;
        timer.start();
        auto bred = session.breed(selected);
        if (!bred)
            return bred.error();
        const double ms = double(timer.nsecsElapsed()) / 1e6;
        const Generation& gen = session.currentGeneration();
        const QString folder = QStringLiteral("gen_%1").arg(gen.id, 2, 10, QLatin1Char('0'));
        out.mkpath(folder);
        int bestEffort = 0;
        std::vector<Motion> motions;
        for (int i = 0; i < int(gen.individuals.size()); ++i) {
            bestEffort += gen.individuals[size_t(i)].bestEffort;
            Clip clip = project.input;
            clip.motion = session.motionOf(i);
            motions.push_back(clip.motion);
            const QString path = out.filePath(QStringLiteral("%1/ind_%2.bvh").arg(folder).arg(i, 2, 10, QLatin1Char('0')));
            if (Status s = writeMotionFile(path, clip); !s)
                return s;
        }
        QJsonArray parents;
        for (int p : selected)
            parents.append(p);
        const VarietyFigures variety = measureVariety(project.input, motions);
        const QJsonObject varietyJson{{QStringLiteral("median"), variety.median},
                                      {QStringLiteral("most"), variety.most},
                                      {QStringLiteral("spread16"), variety.groupSpread},
                                      {QStringLiteral("distinct3"), variety.distinct}};
        report(QJsonDocument(QJsonObject{{QStringLiteral("generation"), gen.id},
                                         {QStringLiteral("ms"), ms},
                                         {QStringLiteral("rejected"), gen.rejected},
                                         {QStringLiteral("best_effort"), bestEffort},
                                         {QStringLiteral("dispersed"), gen.dispersed},
                                         {QStringLiteral("parents"), parents},
                                         {QStringLiteral("variety"), varietyJson}})
                   .toJson(QJsonDocument::Compact));
    }
    Project result = project;
    storeSession(session, result);
    return saveProject(out.filePath(projectName + QStringLiteral(".motionevo")), result);
}

} // namespace evo
