#pragma once

#include "libevo/evolve/evaluation.h"

#include <QString>
#include <QStringList>

#include <array>
#include <vector>

namespace evo {

// The scoring filters, one row each (issue 12 item 6): what the CLI options, the filter report,
// the manifest, the session file, the filters dock and the population tooltip read instead of
// each spelling out balance, collision and skate. A new filter is a file pair in filters/, its
// settings and scores fields, and one row here. Dispersion is no scorer (it chooses among
// children); it is switched by name beside these (kDispersionName).
enum class FilterId { Balance, Collision, Skate };

struct FilterDescriptor {
    FilterId id;
    const char* key;        // JSON key and CLI name: "balance"
    const char* label;      // for people: "Balance"
    const char* unit;       // of score and tolerance: "cm", "cm³", "cm/s"
    const char* asciiUnit;  // the same in ASCII for JSON: "cm", "cm3", "cm/s"
    const char* reportKey;  // the filter report's score key: "balance_error" (kept from version 1)
    const char* passKey;    // the filter report's pass key: "balance_pass"
    // Settings access.
    bool (*enabled)(const FilterSettings&);
    void (*setEnabled)(FilterSettings&, bool);
    double (*tolerance)(const FilterSettings&);
    void (*setTolerance)(FilterSettings&, double);
    // Scorer: what the filter said of a phenotype (FilterScores) and in full (FilterJudgement).
    double (*score)(const FilterScores&);
    bool (*pass)(const FilterScores&);
    int (*worstFrame)(const FilterScores&);
    double& (*scoreRef)(FilterScores&);
    bool& (*passRef)(FilterScores&);
    int& (*worstFrameRef)(FilterScores&);
    double (*judgedScore)(const FilterJudgement&);
    bool (*judgedPass)(const FilterJudgement&);
    const std::vector<double>& (*perFrame)(const FilterJudgement&); // the added term per frame
    bool (*applicable)(const FilterApplicability&);
    const QString& (*note)(const FilterApplicability&);
};

// Every scoring filter, in report order.
const std::array<FilterDescriptor, 3>& filterTable();
const FilterDescriptor& filterDescriptor(FilterId id);

constexpr const char* kDispersionName = "dispersion";
// Every name `--filters` accepts: the table's keys, then "dispersion".
QStringList filterNames();
// "balance, collision, skate or dispersion": for messages.
QString filterNameList();

} // namespace evo
