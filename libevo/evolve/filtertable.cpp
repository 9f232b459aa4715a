#include "libevo/evolve/filtertable.h"

namespace evo {

namespace {

// Each row's accessors, spelled once: F is the settings member, S the scores prefix.
#define EVO_FILTER_ROW(ID, KEY, LABEL, UNIT, ASCII, REPORT, PASS, SETTINGS, SCORE, JUDGED, JUDGEDSCORE, PERFRAME)          \
    FilterDescriptor{                                                                                                   \
        ID, KEY, LABEL, UNIT, ASCII, REPORT, PASS,                                                                      \
        [](const FilterSettings& f) { return f.SETTINGS.enabled; },                                                     \
        [](FilterSettings& f, bool on) { f.SETTINGS.enabled = on; },                                                    \
        [](const FilterSettings& f) { return f.SETTINGS.tolerance; },                                                   \
        [](FilterSettings& f, double t) { f.SETTINGS.tolerance = t; },                                                  \
        [](const FilterScores& s) { return s.SCORE; },                                                                  \
        [](const FilterScores& s) { return s.SCORE##Pass; },                                                            \
        [](const FilterScores& s) { return s.SCORE##Frame; },                                                           \
        [](FilterScores& s) -> double& { return s.SCORE; },                                                             \
        [](FilterScores& s) -> bool& { return s.SCORE##Pass; },                                                         \
        [](FilterScores& s) -> int& { return s.SCORE##Frame; },                                                         \
        [](const FilterJudgement& j) { return j.JUDGED.JUDGEDSCORE; },                                                  \
        [](const FilterJudgement& j) { return j.JUDGED.pass; },                                                         \
        [](const FilterJudgement& j) -> const std::vector<double>& { return j.JUDGED.PERFRAME; },                       \
        [](const FilterApplicability& a) { return a.SCORE; },                                                           \
        [](const FilterApplicability& a) -> const QString& { return a.SCORE##Note; }}

const std::array<FilterDescriptor, 3> kTable{
    EVO_FILTER_ROW(FilterId::Balance, "balance", "Balance", "cm", "cm", "balance_error", "balance_pass", balance, balance,
                   balance, error, addedError),
    EVO_FILTER_ROW(FilterId::Collision, "collision", "Self-collision", "cm\u00b3", "cm3", "collision_volume", "collision_pass",
                   collision, collision, collision, volume, frameVolume),
    EVO_FILTER_ROW(FilterId::Skate, "skate", "Foot skate", "cm/s", "cm/s", "foot_skate", "skate_pass", skate, skate, skate,
                   skate, addedSlide),
};

#undef EVO_FILTER_ROW

} // namespace

const std::array<FilterDescriptor, 3>& filterTable()
{
    return kTable;
}

const FilterDescriptor& filterDescriptor(FilterId id)
{
    return kTable[size_t(id)];
}

QStringList filterNames()
{
    QStringList names;
    for (const FilterDescriptor& d : kTable)
        names << QLatin1String(d.key);
    names << QLatin1String(kDispersionName);
    return names;
}

QString filterNameList()
{
    const QStringList names = filterNames();
    return names.mid(0, names.size() - 1).join(QStringLiteral(", ")) + QStringLiteral(" or ") + names.back();
}

} // namespace evo
