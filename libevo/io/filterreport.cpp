#include "libevo/io/filterreport.h"

#include "libevo/core/numbers.h"
#include "libevo/evolve/filtertable.h"
#include "libevo/filters/judging.h"
#include "libevo/io/jsonreader.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace evo {

namespace {

// Why `clip` cannot be judged against `reference` frame by frame; empty when it can.
QString layoutMismatch(const Clip& clip, const Clip& reference)
{
    const Skeleton& a = clip.skeleton;
    const Skeleton& b = reference.skeleton;
    if (a.jointCount() != b.jointCount())
        return QStringLiteral("the clip has %1 joints and the reference %2: the same skeleton layout is required")
            .arg(a.jointCount())
            .arg(b.jointCount());
    for (int j = 0; j < a.jointCount(); ++j) {
        const Joint& x = a.joint(j);
        const Joint& y = b.joint(j);
        if (x.name != y.name || x.parent != y.parent || x.channels != y.channels)
            return QStringLiteral("joint %1 is \"%2\" in the clip and \"%3\" in the reference, or differs in its parent "
                                  "or channels: the same skeleton layout is required")
                .arg(j)
                .arg(x.name, y.name);
    }
    if (clip.motion.frameCount() != reference.motion.frameCount())
        return QStringLiteral("the clip has %1 frames and the reference %2: frames are compared by index, so both need "
                              "the same number (resample one of them first)")
            .arg(clip.motion.frameCount())
            .arg(reference.motion.frameCount());
    return {};
}

} // namespace

Result<FilterReport> filterReport(const Clip& clip, const FilterSettings& settings, const Clip* reference)
{
    if (reference) {
        if (const QString why = layoutMismatch(clip, *reference); !why.isEmpty())
            return Error{QString(), 0, why};
    }
    auto phenotyper = Phenotyper::prepare(SearchSpace{}, reference ? *reference : clip);
    if (!phenotyper)
        return phenotyper.error();
    using Judged = IndividualEvaluator::Judged;
    auto evaluator = IndividualEvaluator::prepare(phenotyper.value(), reference ? Judged::AgainstInput : Judged::Absolute);
    if (!evaluator)
        return evaluator.error();
    FilterReport r;
    r.settings = settings;
    r.frames = clip.motion.frameCount();
    r.againstReference = reference != nullptr;
    FilterSettings all = settings;
    for (const FilterDescriptor& d : filterTable())
        d.setEnabled(all, true);
    r.judgement = evaluator->judge(clip.motion, computePoses(clip, true), all);
    for (const auto& pair : r.judgement.collision.worstPair)
        r.worstPairNames << evaluator->pairName(pair);
    return r;
}

namespace {
void point(QByteArray& out, const Eigen::Vector2d& p)
{
    out += '[';
    appendShortest(out, p.x());
    out += ',';
    appendShortest(out, p.y());
    out += ']';
}
void field(QByteArray& out, const char* name, double v)
{
    out += '"';
    out += name;
    out += "\":";
    appendShortest(out, v);
    out += ',';
}
void flag(QByteArray& out, const char* name, bool v)
{
    out += '"';
    out += name;
    out += v ? "\":true," : "\":false,";
}
QJsonArray frameTerms(const std::vector<double>& perFrame)
{
    QJsonArray out;
    for (const FrameTerm& t : worstFrames(perFrame, kReportedWorst))
        out.append(QJsonObject{{QStringLiteral("frame"), t.frame}, {QStringLiteral("value"), t.value}});
    return out;
}
// The keys a reader needs to trust the figures, as JSON members without the braces.
QByteArray judgementMembers(const FilterReport& r)
{
    const FilterJudgement& j = r.judgement;
    const FilterApplicability& a = j.applicable;
    QJsonObject applicable, notes, units, worst, added;
    for (const FilterDescriptor& d : filterTable()) {
        const QString key = QLatin1String(d.key);
        applicable[key] = d.applicable(a);
        if (!d.applicable(a))
            notes[key] = d.note(a);
        units[key] = QLatin1String(d.asciiUnit);
        worst[key] = frameTerms(d.perFrame(j));
        added[key] = numbersJson(d.perFrame(j));
    }
    QJsonArray pairs;
    for (int i = 0; i < std::min(int(r.worstPairNames.size()), kReportedWorst); ++i)
        pairs.append(
            QJsonObject{{QStringLiteral("pair"), r.worstPairNames[i]}, {QStringLiteral("volume"), j.collision.worstPairVolume[size_t(i)]}});
    const QJsonObject o{{QStringLiteral("judged"), r.againstReference ? QStringLiteral("reference") : QStringLiteral("absolute")},
                        {QStringLiteral("applicable"), applicable},
                        {QStringLiteral("notes"), notes},
                        {QStringLiteral("units"), units},
                        {QStringLiteral("worst_frames"), worst},
                        {QStringLiteral("worst_pairs"), pairs},
                        {QStringLiteral("added"), added}};
    QByteArray text = QJsonDocument(o).toJson(QJsonDocument::Compact);
    return text.mid(1, text.size() - 2);
}
} // namespace

QByteArray filterReportJson(const FilterReport& r)
{
    const FilterJudgement& j = r.judgement;
    QByteArray out = "{";
    for (const FilterDescriptor& d : filterTable())
        field(out, d.reportKey, d.judgedScore(j));
    for (const FilterDescriptor& d : filterTable())
        flag(out, d.passKey, d.judgedPass(j));
    out += "\"frames\":" + QByteArray::number(r.frames) + ",\"flight_frames\":" + QByteArray::number(j.balance.flightFrames);
    out += ',' + judgementMembers(r);
    out += ",\"tolerances\":{";
    for (const FilterDescriptor& d : filterTable())
        field(out, d.key, d.tolerance(r.settings));
    field(out, "support_scale", r.settings.balance.supportScale);
    out.chop(1);
    out += "},\"zmp\":[";
    for (size_t f = 0; f < j.balance.zmp.size(); ++f) {
        if (f)
            out += ',';
        if (j.balance.zmp[f])
            point(out, *j.balance.zmp[f]);
        else
            out += "null";
    }
    out += "],\"support\":[";
    for (size_t f = 0; f < j.balance.support.size(); ++f) {
        out += f ? ",[" : "[";
        for (size_t i = 0; i < j.balance.support[f].size(); ++i) {
            if (i)
                out += ',';
            point(out, j.balance.support[f][i]);
        }
        out += ']';
    }
    out += "]}";
    return out;
}

QByteArray filterReportText(const FilterReport& r)
{
    const FilterJudgement& j = r.judgement;
    const FilterApplicability& a = j.applicable;
    QByteArray out = r.againstReference ? "judged against the reference (what the clip adds over it)\n" : "absolute figures\n";
    for (const FilterDescriptor& d : filterTable()) {
        const QString name = QString::fromUtf8(d.label).toLower();
        if (!d.applicable(a)) {
            out += QStringLiteral("%1 not applicable: %2\n").arg(name, -16).arg(d.note(a)).toUtf8();
            continue;
        }
        QString text = QStringLiteral("%1 %2 %3 (tolerance %4 %3): %5")
                           .arg(name, -16)
                           .arg(d.judgedScore(j), 0, 'g', 6)
                           .arg(QString::fromUtf8(d.unit))
                           .arg(d.tolerance(r.settings), 0, 'g', 6)
                           .arg(d.judgedPass(j) ? QStringLiteral("pass") : QStringLiteral("FAIL"));
        if (const int worst = worstFrame(d.perFrame(j)); worst >= 0)
            text += QStringLiteral(", worst frame %1").arg(worst);
        out += (text + QLatin1Char('\n')).toUtf8();
        if (d.id == FilterId::Collision && !r.worstPairNames.isEmpty())
            out += QStringLiteral("  worst pair: %1\n").arg(r.worstPairNames.front()).toUtf8();
    }
    out += QStringLiteral("%1 frames, %2 in flight\n").arg(r.frames).arg(j.balance.flightFrames).toUtf8();
    return out;
}

std::vector<FailingSpan> failingSpans(const FilterReport& report, double frameTime)
{
    std::vector<FailingSpan> spans;
    for (const FilterDescriptor& d : filterTable()) {
        if (!d.enabled(report.settings) || !d.applicable(report.judgement.applicable))
            continue;
        const double tolerance = d.tolerance(report.settings);
        const double perSecond = d.id == FilterId::Skate && frameTime > 0.0 ? 1.0 / frameTime : 1.0;
        const std::vector<double>& terms = d.perFrame(report.judgement);
        int start = -1;
        for (int f = 0; f <= int(terms.size()); ++f) {
            const bool over = f < int(terms.size()) && terms[size_t(f)] * perSecond > tolerance;
            if (over && start < 0)
                start = f;
            if (!over && start >= 0) {
                spans.push_back({d.id, start, f - 1});
                start = -1;
            }
        }
    }
    return spans;
}

} // namespace evo
