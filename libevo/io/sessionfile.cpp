#include "libevo/io/sessionfile.h"

#include "libevo/evolve/filtertable.h"
#include "libevo/io/jsonreader.h"

#include <cmath>

namespace evo {

namespace {

// NaN ("estimate it") and infinity ("no limit") have no JSON spelling: both are null, and
// the reader puts back the meaning the field gives null.
QJsonValue finiteOrNull(double v)
{
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

QJsonObject gaJson(const GaSettings& g)
{
    QJsonObject o{{QStringLiteral("populationSize"), g.populationSize},
                  {QStringLiteral("crossoverProbability"), g.crossoverProbability},
                  {QStringLiteral("mutationProbability"), g.mutationProbability},
                  {QStringLiteral("mutationAmount"), g.mutationAmount},
                  {QStringLiteral("elitism"), g.elitism}};
    if (!g.frozenJoints.isEmpty()) // only when set, so files without frozen joints stay as they were
        o[QStringLiteral("frozenJoints")] = QJsonArray::fromStringList(g.frozenJoints);
    return o;
}

QJsonObject filtersJson(const FilterSettings& f)
{
    QJsonArray joints;
    for (int j : f.dispersion.joints)
        joints.append(j);
    return {
        {QStringLiteral("balance"),
         QJsonObject{{QStringLiteral("enabled"), f.balance.enabled},
                     {QStringLiteral("tolerance"), finiteOrNull(f.balance.tolerance)},
                     {QStringLiteral("supportScale"), f.balance.supportScale},
                     {QStringLiteral("contactHeight"), f.balance.contactHeight},
                     {QStringLiteral("contactSpeed"), f.balance.contactSpeed},
                     {QStringLiteral("upAxis"), f.balance.upAxis},
                     {QStringLiteral("gravity"), f.balance.gravity},
                     {QStringLiteral("groundLevel"), finiteOrNull(f.balance.groundLevel)},
                     {QStringLiteral("footWidth"), f.balance.footWidth},
                     {QStringLiteral("smoothingTime"), f.balance.smoothingTime},
                     {QStringLiteral("maxSoleOffset"), finiteOrNull(f.balance.maxSoleOffset)}}},
        {QStringLiteral("collision"),
         QJsonObject{{QStringLiteral("enabled"), f.collision.enabled}, {QStringLiteral("tolerance"), finiteOrNull(f.collision.tolerance)}}},
        {QStringLiteral("skate"),
         QJsonObject{{QStringLiteral("enabled"), f.skate.enabled},
                     {QStringLiteral("tolerance"), finiteOrNull(f.skate.tolerance)},
                     {QStringLiteral("contactHeight"), f.skate.contactHeight},
                     {QStringLiteral("contactSpeed"), f.skate.contactSpeed},
                     {QStringLiteral("upAxis"), f.skate.upAxis},
                     {QStringLiteral("groundLevel"), finiteOrNull(f.skate.groundLevel)},
                     {QStringLiteral("maxSoleOffset"), finiteOrNull(f.skate.maxSoleOffset)}}},
        {QStringLiteral("dispersion"),
         QJsonObject{{QStringLiteral("enabled"), f.dispersion.enabled},
                     {QStringLiteral("level"), f.dispersion.level},
                     {QStringLiteral("maxReplacements"), f.dispersion.maxReplacements},
                     {QStringLiteral("joints"), joints}}},
        {QStringLiteral("maxTries"), f.maxTries},
        {QStringLiteral("footLock"), f.footLock}};
}

QJsonObject scoresJson(const FilterScores& s)
{
    QJsonObject o;
    for (const FilterDescriptor& d : filterTable()) {
        const QString key = QLatin1String(d.key);
        o[key] = d.score(s);
        o[key + QStringLiteral("Pass")] = d.pass(s);
        if (d.worstFrame(s) >= 0) // the "why": only when there is one, so passing individuals stay short
            o[key + QStringLiteral("Frame")] = d.worstFrame(s);
    }
    if (!s.collisionPair.isEmpty())
        o[QStringLiteral("collisionPair")] = s.collisionPair;
    return o;
}

// The session's values on top of the generic reader; `o[key]` lookups name their path.
class SessionReader : public JsonReader {
public:
    using JsonReader::JsonReader;

    double number(const QJsonObject& o, const QString& path, const char* key) { return JsonReader::number(o[QLatin1String(key)], member(path, key)); }
    int integer(const QJsonObject& o, const QString& path, const char* key, int lo, int hi)
    {
        return JsonReader::integer(o[QLatin1String(key)], member(path, key), lo, hi);
    }
    bool boolean(const QJsonObject& o, const QString& path, const char* key) { return JsonReader::boolean(o[QLatin1String(key)], member(path, key)); }
    QString string(const QJsonObject& o, const QString& path, const char* key) { return JsonReader::string(o[QLatin1String(key)], member(path, key)); }
    QJsonObject object(const QJsonObject& o, const QString& path, const char* key) { return JsonReader::object(o[QLatin1String(key)], member(path, key)); }
    QJsonArray array(const QJsonObject& o, const QString& path, const char* key) { return JsonReader::array(o[QLatin1String(key)], member(path, key)); }
    std::vector<double> numbers(const QJsonObject& o, const QString& path, const char* key)
    {
        return JsonReader::numbers(o[QLatin1String(key)], member(path, key));
    }
    // A number, or null for `ifNull` (NaN or infinity, see finiteOrNull()).
    double numberOr(const QJsonObject& o, const QString& path, const char* key, double ifNull)
    {
        const QJsonValue v = o[QLatin1String(key)];
        return v.isNull() ? ifNull : JsonReader::number(v, member(path, key));
    }
    std::vector<int> indices(const QJsonObject& o, const QString& path, const char* key, int count)
    {
        std::vector<int> out;
        for (double d : numbers(o, path, key)) {
            if (d != std::floor(d) || d < 0 || d >= count) {
                fail(member(path, key), QStringLiteral("expected indices from 0 to %1").arg(count - 1));
                break;
            }
            out.push_back(int(d));
        }
        return out;
    }

    GaSettings ga(const QJsonObject& o, const QString& path)
    {
        GaSettings g;
        g.populationSize = integer(o, path, "populationSize", 1, 10000);
        g.crossoverProbability = number(o, path, "crossoverProbability");
        g.mutationProbability = number(o, path, "mutationProbability");
        g.mutationAmount = number(o, path, "mutationAmount");
        g.elitism = boolean(o, path, "elitism");
        if (const QJsonValue v = o[QLatin1String("frozenJoints")]; !v.isUndefined()) { // optional: none frozen
            const QString fp = member(path, "frozenJoints");
            const QJsonArray joints = JsonReader::array(v, fp);
            for (qsizetype k = 0; k < joints.size() && !failed(); ++k)
                g.frozenJoints << JsonReader::string(joints[k], element(fp, k));
        }
        return g;
    }
    FilterSettings filters(const QJsonObject& o, const QString& path, int jointCount)
    {
        FilterSettings f;
        const QString bp = member(path, "balance"), cp = member(path, "collision"), sp = member(path, "skate"),
                      dp = member(path, "dispersion");
        const QJsonObject b = object(o, path, "balance");
        f.balance.enabled = boolean(b, bp, "enabled");
        f.balance.tolerance = numberOr(b, bp, "tolerance", INFINITY); // null: no limit
        f.balance.supportScale = number(b, bp, "supportScale");
        f.balance.contactHeight = number(b, bp, "contactHeight");
        f.balance.contactSpeed = number(b, bp, "contactSpeed");
        f.balance.upAxis = integer(b, bp, "upAxis", 0, 2);
        f.balance.gravity = number(b, bp, "gravity");
        f.balance.groundLevel = numberOr(b, bp, "groundLevel", NAN);
        f.balance.footWidth = number(b, bp, "footWidth");
        f.balance.smoothingTime = number(b, bp, "smoothingTime");
        f.balance.maxSoleOffset = numberOr(b, bp, "maxSoleOffset", INFINITY);
        const QJsonObject c = object(o, path, "collision");
        f.collision.enabled = boolean(c, cp, "enabled");
        f.collision.tolerance = numberOr(c, cp, "tolerance", INFINITY);
        const QJsonObject s = object(o, path, "skate");
        f.skate.enabled = boolean(s, sp, "enabled");
        f.skate.tolerance = numberOr(s, sp, "tolerance", INFINITY);
        f.skate.contactHeight = number(s, sp, "contactHeight");
        f.skate.contactSpeed = number(s, sp, "contactSpeed");
        f.skate.upAxis = integer(s, sp, "upAxis", 0, 2);
        f.skate.groundLevel = numberOr(s, sp, "groundLevel", NAN);
        f.skate.maxSoleOffset = numberOr(s, sp, "maxSoleOffset", INFINITY);
        const QJsonObject d = object(o, path, "dispersion");
        f.dispersion.enabled = boolean(d, dp, "enabled");
        f.dispersion.level = number(d, dp, "level");
        f.dispersion.maxReplacements = integer(d, dp, "maxReplacements", 0, 100000);
        f.dispersion.joints = indices(d, dp, "joints", jointCount);
        f.maxTries = integer(o, path, "maxTries", 1, 1000);
        // Absent in projects saved before the setting existed: those were bred without the
        // lock, so they keep it off (their generations replay as saved); new sessions have it
        // on (FilterSettings::footLock's default) and always write the key.
        f.footLock = o.contains(QLatin1String("footLock")) ? boolean(o, path, "footLock") : false;
        return f;
    }
    FilterScores scores(const QJsonObject& o, const QString& path)
    {
        FilterScores s;
        for (const FilterDescriptor& d : filterTable()) {
            const QByteArray key = d.key;
            d.scoreRef(s) = number(o, path, key.constData());
            d.passRef(s) = boolean(o, path, (key + "Pass").constData());
            const QByteArray frame = key + "Frame"; // optional: -1 (no worst frame)
            d.worstFrameRef(s) = o.contains(QLatin1String(frame)) ? integer(o, path, frame.constData(), 0, 100000000) : -1;
        }
        if (o.contains(QLatin1String("collisionPair")))
            s.collisionPair = string(o, path, "collisionPair");
        return s;
    }
};

} // namespace

EvolutionJson writeEvolution(const EvolutionState& state, const Clip& input)
{
    EvolutionJson out;
    if (state.settings) {
        out.settings[QStringLiteral("ga")] = gaJson(state.settings->ga);
        out.settings[QStringLiteral("filters")] = filtersJson(state.settings->filters);
        out.settings[QStringLiteral("rng")] = state.settings->rng.state();
    }
    if (!state.generations.empty() || state.current >= 0) {
        QJsonArray gens;
        for (const Generation& g : state.generations) {
            QJsonArray parents;
            for (const Parent& p : g.parents)
                parents.append(QJsonObject{{QStringLiteral("source"), p.source}, {QStringLiteral("genome"), numbersJson(p.genome)}});
            QJsonArray individuals;
            for (const Individual& i : g.individuals) {
                QJsonArray from;
                for (int p : i.parents)
                    from.append(p);
                individuals.append(QJsonObject{{QStringLiteral("genome"), numbersJson(i.genome)},
                                               {QStringLiteral("parents"), from},
                                               {QStringLiteral("tries"), i.tries},
                                               {QStringLiteral("bestEffort"), i.bestEffort},
                                               {QStringLiteral("elite"), i.elite},
                                               {QStringLiteral("scores"), scoresJson(i.scores)}});
            }
            gens.append(QJsonObject{{QStringLiteral("id"), g.id},
                                    {QStringLiteral("parentGeneration"), g.parentGeneration},
                                    {QStringLiteral("rngState"), g.rngState},
                                    {QStringLiteral("ga"), gaJson(g.ga)},
                                    {QStringLiteral("filters"), filtersJson(g.filters)},
                                    {QStringLiteral("parents"), parents},
                                    {QStringLiteral("individuals"), individuals},
                                    {QStringLiteral("rejected"), g.rejected},
                                    {QStringLiteral("dispersed"), g.dispersed}});
        }
        out.history = QJsonObject{{QStringLiteral("current"), state.current}, {QStringLiteral("generations"), gens}};
    }
    if (state.settings || !state.library.empty()) {
        QJsonArray entries;
        for (const LibraryEntry& e : state.library) {
            QJsonObject o{{QStringLiteral("name"), e.name},
                          {QStringLiteral("tags"), QJsonArray::fromStringList(e.tags)},
                          {QStringLiteral("genome"), numbersJson(e.genome)},
                          {QStringLiteral("values"), numbersJson(e.motion.values())}};
            // Optional: only a motion whose tempo differs from the clip's (a tempo gene) has its own.
            if (e.motion.frameTime() != input.motion.frameTime())
                o[QStringLiteral("frameTime")] = e.motion.frameTime();
            if (e.generation >= 0) { // optional: entries saved before origins were kept have none
                o[QStringLiteral("generation")] = e.generation;
                o[QStringLiteral("individual")] = e.individual;
                o[QStringLiteral("scores")] = scoresJson(e.scores);
            }
            entries.append(o);
        }
        out.library = QJsonObject{{QStringLiteral("entries"), entries}};
    }
    return out;
}

Result<EvolutionState> readEvolution(const EvolutionJson& json, const Clip& input, const QString& fileName)
{
    SessionReader in{fileName};
    EvolutionState state;
    const int joints = input.skeleton.jointCount();
    if (!json.settings.isEmpty()) {
        EvolutionState::Settings settings;
        settings.ga = in.ga(in.object(json.settings, QStringLiteral("settings"), "ga"), QStringLiteral("settings.ga"));
        settings.filters = in.filters(in.object(json.settings, QStringLiteral("settings"), "filters"),
                                      QStringLiteral("settings.filters"), joints);
        const QString rng = in.string(json.settings, QStringLiteral("settings"), "rng");
        if (const auto restored = Rng::fromState(rng))
            settings.rng = *restored;
        else if (!in.failed())
            in.fail(QStringLiteral("settings.rng"), QStringLiteral("expected a generator state of 64 hex digits"));
        state.settings = settings;
    }
    if (!json.history.isEmpty()) {
        const QJsonArray list = in.array(json.history, QStringLiteral("history"), "generations");
        for (qsizetype k = 0; k < list.size() && !in.failed(); ++k) {
            const QString path = element(QStringLiteral("history.generations"), k);
            const QJsonObject o = in.JsonReader::object(list[k], path);
            Generation g;
            g.id = in.integer(o, path, "id", 0, 1000000);
            g.parentGeneration = in.integer(o, path, "parentGeneration", -1, 1000000);
            g.rngState = in.string(o, path, "rngState");
            g.ga = in.ga(in.object(o, path, "ga"), member(path, "ga"));
            g.filters = in.filters(in.object(o, path, "filters"), member(path, "filters"), joints);
            const QJsonArray parents = in.array(o, path, "parents");
            for (qsizetype p = 0; p < parents.size() && !in.failed(); ++p) {
                const QString pp = element(member(path, "parents"), p);
                const QJsonObject po = in.JsonReader::object(parents[p], pp);
                g.parents.push_back({in.numbers(po, pp, "genome"), in.string(po, pp, "source")});
            }
            const QJsonArray individuals = in.array(o, path, "individuals");
            for (qsizetype i = 0; i < individuals.size() && !in.failed(); ++i) {
                const QString ip = element(member(path, "individuals"), i);
                const QJsonObject io = in.JsonReader::object(individuals[i], ip);
                Individual ind;
                ind.genome = in.numbers(io, ip, "genome");
                ind.parents = in.indices(io, ip, "parents", int(g.parents.size()));
                ind.tries = in.integer(io, ip, "tries", 1, 1000);
                ind.bestEffort = in.boolean(io, ip, "bestEffort");
                ind.elite = in.boolean(io, ip, "elite");
                ind.scores = in.scores(in.object(io, ip, "scores"), member(ip, "scores"));
                g.individuals.push_back(std::move(ind));
            }
            g.rejected = in.integer(o, path, "rejected", 0, 100000000);
            g.dispersed = in.integer(o, path, "dispersed", 0, 100000000);
            state.generations.push_back(std::move(g));
        }
        state.current = in.integer(json.history, QStringLiteral("history"), "current", -1, 1000000);
    }
    if (!json.library.isEmpty()) {
        const QJsonArray entries = in.array(json.library, QStringLiteral("library"), "entries");
        const Motion& clip = input.motion;
        for (qsizetype k = 0; k < entries.size() && !in.failed(); ++k) {
            const QString path = element(QStringLiteral("library.entries"), k);
            const QJsonObject o = in.JsonReader::object(entries[k], path);
            LibraryEntry e;
            e.name = in.string(o, path, "name");
            const QJsonArray tags = in.array(o, path, "tags");
            for (qsizetype t = 0; t < tags.size(); ++t)
                e.tags << in.JsonReader::string(tags[t], element(member(path, "tags"), t));
            e.genome = in.numbers(o, path, "genome");
            std::vector<double> values = in.numbers(o, path, "values");
            if (!in.failed() && values.size() != clip.values().size())
                in.fail(member(path, "values"), QStringLiteral("expected %1 values (the clip's frames × channels), found %2")
                                                    .arg(clip.values().size()).arg(values.size()));
            double frameTime = clip.frameTime();
            if (o.contains(QLatin1String("frameTime"))) {
                frameTime = in.number(o, path, "frameTime");
                if (!in.failed() && !(frameTime > 0.0 && std::isfinite(frameTime)))
                    in.fail(member(path, "frameTime"), QStringLiteral("expected a frame time above 0 seconds, found %1").arg(frameTime));
            }
            e.motion = Motion(clip.channelCount(), frameTime, std::move(values));
            if (o.contains(QLatin1String("generation"))) {
                e.generation = in.integer(o, path, "generation", 0, 1000000);
                e.individual = in.integer(o, path, "individual", 0, 1000000);
                e.scores = in.scores(in.object(o, path, "scores"), member(path, "scores"));
            }
            state.library.push_back(std::move(e));
        }
    }
    if (in.failed())
        return in.error();
    return state;
}

void storeSession(const EvolutionSession& session, Project& project)
{
    project.evolution = session.state();
}

namespace {

// Version 1 tolerances were in other units: the clip's defaults replace them.
void upgradeTolerances(FilterSettings& f, const FilterSettings& defaults)
{
    f.balance.tolerance = defaults.balance.tolerance;
    f.collision.tolerance = defaults.collision.tolerance;
    f.skate.tolerance = defaults.skate.tolerance;
}

} // namespace

Result<EvolutionSession> openSession(const Project& project, std::uint64_t seed, QStringList* warnings)
{
    auto created = EvolutionSession::create(project.space, project.input, seed);
    if (!created)
        return created.error();
    EvolutionSession& session = created.value();
    EvolutionState state = project.evolution;
    Rng rng = session.rng();
    if (state.settings) {
        session.ga = state.settings->ga;
        session.filters = state.settings->filters;
        rng = state.settings->rng;
    }
    if (project.version < 2 && (state.settings || !state.generations.empty())) {
        const FilterSettings defaults = FilterSettings::defaults(project.input);
        upgradeTolerances(session.filters, defaults);
        for (Generation& g : state.generations) {
            upgradeTolerances(g.filters, defaults);
            for (Individual& ind : g.individuals) {
                if (validateGenome(project.space, ind.genome))
                    ind.scores = session.evaluator().evaluate(ind.genome, g.filters).scores;
            }
        }
        if (warnings)
            *warnings << QStringLiteral("a version 1 project: its filter tolerances (absolute sums in file units) were "
                                        "replaced by this clip's defaults (balance %1 cm, self-collision %2 cm³, foot skate "
                                        "%3 cm/s) and its history's scores judged again against the input")
                             .arg(defaults.balance.tolerance)
                             .arg(defaults.collision.tolerance)
                             .arg(defaults.skate.tolerance);
    }
    if (Status s = session.restore(std::move(state.generations), std::move(state.library), state.current, rng); !s)
        return s.error();
    return created;
}

} // namespace evo
