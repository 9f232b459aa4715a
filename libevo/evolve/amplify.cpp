#include "libevo/evolve/amplify.h"

#include "libevo/core/limits.h"
#include "libevo/deform/loop.h"
#include "libevo/evolve/filtertable.h"

#include <QMutex>
#include <QThread>
#include <QThreadPool>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <map>
#include <mutex>
#include <numeric>

namespace evo {

namespace {

Error failure(const QString& message)
{
    return Error{QString(), 0, message};
}

// A variant's timing draws come from a stream of their own, apart from its tries.
constexpr std::uint64_t kTimingStream = 0x7131e5eed7131e5eULL;

// One place of a block: its seed and the best of its tries.
struct Candidate {
    std::uint64_t seed = 0;
    Genome genome;
    std::vector<int> parents;
    FilterScores scores;
    int tries = 1;
    Motion motion;
    PointCloud cloud;
};

Status validateOptions(const AmplifyOptions& o)
{
    if (o.count < 1 || o.count > kAmplifyMaxCount)
        return failure(QStringLiteral("the count must be 1 to %1, not %2").arg(kAmplifyMaxCount).arg(o.count));
    if (o.shardCount < 1)
        return failure(QStringLiteral("the shard count must be at least 1, not %1").arg(o.shardCount));
    if (o.shardIndex < 1 || o.shardIndex > o.shardCount)
        return failure(QStringLiteral("shard %1 of %2 does not exist: shards are numbered 1 to %2").arg(o.shardIndex).arg(o.shardCount));
    const TimingVariety& t = o.timing;
    if (!(t.maxOffset >= 0.0 && t.maxOffset <= 1.0))
        return failure(QStringLiteral("the timing offset must be a fraction of the clip from 0 to 1, not %1").arg(t.maxOffset));
    if (!(t.minSpeed >= 0.1 && t.minSpeed <= t.maxSpeed && t.maxSpeed <= 10.0))
        return failure(QStringLiteral("the speed range must be A:B with 0.1 ≤ A ≤ B ≤ 10, not %1:%2").arg(t.minSpeed).arg(t.maxSpeed));
    return Ok{};
}

Result<std::vector<Parent>> amplifyParents(const EvolutionSession& session, const AmplifyOptions& o)
{
    std::vector<Parent> parents;
    if (o.fromLibrary) {
        if (session.library().empty())
            return failure(QStringLiteral("the library is empty: there are no library motions to breed from"));
        if (!o.selection.empty())
            return failure(QStringLiteral("choose either library motions or individuals of the generation as parents, not both"));
        for (const LibraryEntry& e : session.library())
            parents.push_back({e.genome, QStringLiteral("library:%1").arg(e.name)});
        return parents;
    }
    if (session.current() < 0) {
        if (!o.selection.empty())
            return failure(QStringLiteral("there is no generation to select from yet"));
        parents.push_back({session.evaluator().phenotyper().space().defaultGenome(), QStringLiteral("default")});
        return parents;
    }
    const Generation& g = session.currentGeneration();
    std::vector<int> chosen = o.selection;
    if (chosen.empty()) {
        chosen.resize(g.individuals.size());
        std::iota(chosen.begin(), chosen.end(), 0);
    }
    for (int i : chosen) {
        if (i < 0 || i >= int(g.individuals.size()))
            return failure(QStringLiteral("generation %1 has no individual %2").arg(g.id).arg(i));
        parents.push_back({g.individuals[size_t(i)].genome, QStringLiteral("g%1:%2").arg(g.id).arg(i)});
    }
    if (parents.empty())
        return failure(QStringLiteral("generation %1 has no individuals to breed from").arg(g.id));
    return parents;
}

} // namespace

std::uint64_t amplifyBlockSeed(std::uint64_t seed, int block)
{
    // The run's key is the first draw of Rng(seed); each block's generator is seeded with the
    // key moved on by (block + 1) steps of the golden ratio (Rng's splitmix64 seeding mixes it).
    const std::uint64_t key = Rng(seed).next();
    return key + 0x9e3779b97f4a7c15ULL * (std::uint64_t(block) + 1);
}

VariantRange shardVariants(int count, int index, int shards)
{
    const std::int64_t blocks = (std::int64_t(count) + kAmplifyBlock - 1) / kAmplifyBlock;
    const std::int64_t firstBlock = (index - 1) * blocks / shards;
    const std::int64_t endBlock = index * blocks / shards;
    return {int(std::min<std::int64_t>(count, firstBlock * kAmplifyBlock)),
            int(std::min<std::int64_t>(count, endBlock * kAmplifyBlock))};
}

Status enableFilters(FilterSettings& settings, const QStringList& names)
{
    const QStringList known = filterNames();
    for (const QString& name : names) {
        if (!known.contains(name))
            return failure(QStringLiteral("unknown filter \"%1\"; expected %2").arg(name, filterNameList()));
    }
    for (const FilterDescriptor& d : filterTable())
        d.setEnabled(settings, names.contains(QLatin1String(d.key)));
    settings.dispersion.enabled = names.contains(QLatin1String(kDispersionName));
    return Ok{};
}

Motion applyTiming(const Motion& motion, const Skeleton& skeleton, int upAxis, double speed, int offset)
{
    const int frames = motion.frameCount();
    const int channels = motion.channelCount();
    if (frames < 1 || !(speed > 0.0) || !std::isfinite(speed))
        return motion;
    const int target = std::max(1, int(std::lround(frames / speed)));
    offset = std::clamp(offset, 0, target - 1);
    if (target == frames && offset == 0)
        return motion;

    // The cycle's travel, per channel: the root's ground-axis positions only.
    std::vector<double> travel(size_t(channels), 0.0);
    std::vector<bool> rotation(size_t(channels), false);
    for (int j = 0; j < skeleton.jointCount(); ++j) {
        const Joint& joint = skeleton.joint(j);
        for (size_t c = 0; c < joint.channels.size(); ++c) {
            const int index = skeleton.firstChannel(j) + int(c);
            rotation[size_t(index)] = isRotation(joint.channels[c]);
            if (j == 0 && isPosition(joint.channels[c]) && channelAxis(joint.channels[c]) != upAxis && frames >= 2)
                travel[size_t(index)] = 2.0 * motion.value(frames - 1, index) - motion.value(0, index)
                                        - motion.value(frames - 2, index);
        }
    }

    Motion timed = motion;
    if (target != frames) {
        timed = Motion(channels, motion.frameTime(), std::vector<double>(size_t(channels) * size_t(target)));
        for (int k = 0; k < target; ++k) {
            const double s = double(k) * double(frames) / double(target);
            const int i = std::min(frames - 1, int(std::floor(s)));
            const double t = s - i;
            for (int c = 0; c < channels; ++c) {
                const double a = motion.value(i, c);
                double value = a;
                if (t > 0.0) {
                    double b = i + 1 < frames ? motion.value(i + 1, c) : motion.value(0, c) + travel[size_t(c)];
                    if (rotation[size_t(c)])
                        b += 360.0 * std::round((a - b) / 360.0);
                    value = a + t * (b - a);
                }
                timed.setValue(k, c, value);
            }
        }
    }
    if (offset <= 0)
        return timed;
    Motion rotated(channels, motion.frameTime(), std::vector<double>(size_t(channels) * size_t(target)));
    for (int f = 0; f < target; ++f) {
        const int from = f + offset;
        const bool wrapped = from >= target;
        const auto row = timed.frame(wrapped ? from - target : from);
        for (int c = 0; c < channels; ++c)
            rotated.setValue(f, c, wrapped ? row[size_t(c)] + travel[size_t(c)] : row[size_t(c)]);
    }
    return rotated;
}

std::vector<FootContacts> retimedContacts(const std::vector<FootContacts>& contacts, int frames, int timedFrames, int offset)
{
    std::vector<FootContacts> out;
    if (frames < 1 || timedFrames < 1)
        return out;
    offset = std::clamp(offset, 0, timedFrames - 1);
    for (const FootContacts& foot : contacts) {
        std::vector<std::pair<int, int>> spans;
        for (auto [a, b] : foot.spans) {
            b = std::min(b, frames - 1); // FootLock holds only the frames a motion has
            if (a > b)
                continue;
            // Timed frame k samples k·F / M: the first and last k inside [a, b] (exact in integers).
            const std::int64_t F = frames, M = timedFrames;
            const int first = int((std::int64_t(a) * M + F - 1) / F);
            const int last = std::min(timedFrames - 1, int((std::int64_t(b) * M) / F));
            if (first > last)
                continue;
            const int from = first - offset, to = last - offset;
            if (from >= 0)
                spans.emplace_back(from, to);
            else if (to < 0)
                spans.emplace_back(from + timedFrames, to + timedFrames);
            else {
                spans.emplace_back(from + timedFrames, timedFrames - 1);
                spans.emplace_back(0, to);
            }
        }
        std::sort(spans.begin(), spans.end());
        std::vector<std::pair<int, int>> joined;
        for (const auto& span : spans) {
            if (!joined.empty() && span.first <= joined.back().second + 1)
                joined.back().second = std::max(joined.back().second, span.second);
            else
                joined.push_back(span);
        }
        out.push_back({foot.foot, std::move(joined)});
    }
    return out;
}

Result<AmplifyReport> amplify(const EvolutionSession& session, const AmplifyOptions& options, const VariantSink& sink,
                              const BreedControl& control, const VariantRecord& record)
{
    if (Status s = validateOptions(options); !s)
        return s.error();
    FilterSettings filters = session.filters;
    if (options.enabledFilters) {
        if (Status s = enableFilters(filters, *options.enabledFilters); !s)
            return s.error();
    }
    if (options.footLock)
        filters.footLock = *options.footLock;
    const IndividualEvaluator& evaluator = session.evaluator();
    const SearchSpace& space = evaluator.phenotyper().space();
    const Clip& input = evaluator.phenotyper().input();
    GaSettings ga = session.ga;
    ga.elitism = false;
    for (const QString& joint : ga.frozenJoints) {
        if (input.skeleton.findJoint(joint) < 0)
            return failure(QStringLiteral("no joint named \"%1\" to freeze").arg(joint));
    }
    // An offset rotates the frames: only a clip that loops survives it without a jump.
    if (double wrap = 0.0; options.timing.maxOffset > 0.0 && !clipLoops(input, &wrap))
        return failure(QStringLiteral("a timing offset rotates the clip's frames, and this clip does not loop (its wrap step is %1 of "
                                      "body height, more than 1.5 × its typical step): make a loop first (motionevo-cli loop, or "
                                      "Make Loop in the editor) and breed on that")
                           .arg(wrap, 0, 'f', 3));
    auto parentList = amplifyParents(session, options);
    if (!parentList)
        return parentList.error();

    AmplifyReport report;
    report.parents = std::move(parentList.value());
    report.filters = filters;
    report.applicable = evaluator.applicability();
    report.count = options.count;
    const VariantRange range = shardVariants(options.count, options.shardIndex, options.shardCount);
    report.firstVariant = range.first;
    report.endVariant = range.end;

    const std::vector<std::vector<int>> units = crossoverUnits(space);
    const std::vector<bool> frozen = frozenGenes(space, ga.frozenJoints);
    std::vector<const Genome*> parentGenomes;
    for (const Parent& p : report.parents)
        parentGenomes.push_back(&p.genome);
    const int extra = extraCandidates(filters.dispersion, kAmplifyBlock);
    const bool dispersing = extra > 0;
    std::vector<PointCloud> fixed;
    if (dispersing) {
        for (const Parent& p : report.parents)
            fixed.push_back(pointCloud(evaluator.evaluate(p.genome, filters.none()).poses, filters.dispersion.joints,
                                       evaluator.upAxis()));
    }
    const TimingVariety timing = options.timing;
    // The spans each variant's feet are held over (the mirrored input's for a mirrored variant).
    const std::vector<FootContacts> held = filters.footLock ? evaluator.footLock().contacts() : std::vector<FootContacts>{};
    const std::vector<FootContacts> heldMirrored = filters.footLock ? evaluator.mirroredFootLock().contacts() : held;
    const int inputFrames = input.motion.frameCount();

    const int firstBlock = range.first / kAmplifyBlock;
    const int endBlock = (range.end + kAmplifyBlock - 1) / kAmplifyBlock;

    std::atomic<bool> stop{false};
    QMutex errorLock;
    std::optional<Error> firstError;
    auto fail = [&](const Error& error) {
        QMutexLocker lock(&errorLock);
        if (!firstError)
            firstError = error;
        stop = true;
    };
    std::atomic<int> done{0};
    const int total = range.end - range.first;
    auto cancelled = [&] { return stop.load() || (control.cancel && control.cancel->load()); };

    // A block's variants, sunk; nullopt when cancelled or the sink failed.
    auto breedBlock = [&](int block) -> std::optional<std::vector<AmplifiedVariant>> {
        if (cancelled())
            return std::nullopt;
        Rng rng(amplifyBlockSeed(options.seed, block));
        std::vector<Candidate> candidates(size_t(kAmplifyBlock + extra));
        for (Candidate& c : candidates)
            c.seed = rng.next();
        for (Candidate& c : candidates) {
            Rng local(c.seed);
            TriedChild child = breedUntilPass(evaluator, units, parentGenomes, ga, frozen, filters, local, cancelled);
            if (cancelled())
                return std::nullopt;
            c.genome = std::move(child.genome);
            c.parents = std::move(child.parents);
            c.scores = child.evaluated.scores;
            c.motion = std::move(child.evaluated.motion);
            c.tries = child.tries;
            if (dispersing)
                c.cloud = pointCloud(child.evaluated.poses, filters.dispersion.joints, evaluator.upAxis());
        }
        std::vector<int> keep(static_cast<size_t>(kAmplifyBlock));
        std::iota(keep.begin(), keep.end(), 0);
        if (dispersing) {
            std::vector<PointCloud> clouds;
            std::vector<bool> passes;
            for (const Candidate& c : candidates) {
                clouds.push_back(c.cloud);
                passes.push_back(c.scores.pass());
            }
            keep = passingFirstSubset(clouds, passes, fixed, kAmplifyBlock);
        }
        std::vector<AmplifiedVariant> variants;
        for (int j = 0; j < kAmplifyBlock; ++j) {
            const int k = block * kAmplifyBlock + j;
            if (k >= range.end)
                break;
            if (cancelled())
                return std::nullopt;
            Candidate& c = candidates[size_t(keep[size_t(j)])];
            AmplifiedVariant& v = variants.emplace_back();
            v.index = k;
            v.seed = c.seed;
            v.genome = std::move(c.genome);
            v.parents = std::move(c.parents);
            v.scores = c.scores;
            v.tries = c.tries;
            v.bestEffort = !c.scores.pass();
            Rng t(c.seed ^ kTimingStream);
            v.speed = t.uniform(timing.minSpeed, timing.maxSpeed);
            v.frames = std::max(1, int(std::lround(inputFrames / v.speed)));
            v.offset = std::min(v.frames - 1, int(std::floor(t.uniform() * timing.maxOffset * v.frames)));
            if (timing.maxOffset > 0.0)
                v.loops = clipLoops(Clip{QString(), input.skeleton, c.motion, 0.0, std::nullopt, {}}, &v.wrap);
            const Motion timed = applyTiming(c.motion, input.skeleton, evaluator.upAxis(), v.speed, v.offset);
            v.contacts = retimedContacts(evaluator.phenotyper().mirrored(v.genome) ? heldMirrored : held, c.motion.frameCount(),
                                         timed.frameCount(), v.offset);
            if (sink) {
                if (Status s = sink(v, timed); !s) {
                    fail(s.error());
                    return std::nullopt;
                }
            }
        }
        const int now = done += int(variants.size());
        if (control.progress)
            control.progress(now, total);
        return variants;
    };

    // Workers take the blocks in order; a finished block waits in `finished` until every earlier
    // one is recorded, and no block starts kAmplifyBlocksAhead or more past the oldest one not
    // recorded. The oldest block is always being bred (never waiting), so the run cannot stall.
    std::mutex orderLock;
    std::condition_variable orderChanged;
    int nextBlock = firstBlock, recordedBlock = firstBlock;
    std::map<int, std::vector<AmplifiedVariant>> finished;
    auto recordInOrder = [&] { // with orderLock held
        for (auto it = finished.find(recordedBlock); it != finished.end() && !stop; it = finished.find(recordedBlock)) {
            for (AmplifiedVariant& v : it->second) {
                report.rejected += v.tries - (v.scores.pass() ? 1 : 0);
                report.bestEffort += v.bestEffort;
                report.notLooping += !v.loops;
                if (!record) {
                    report.variants.push_back(std::move(v));
                } else if (Status s = record(report, v); !s) {
                    fail(s.error());
                    break;
                }
            }
            finished.erase(it);
            ++recordedBlock;
        }
    };
    auto work = [&] {
        for (;;) {
            int block = 0;
            {
                std::unique_lock lock(orderLock);
                orderChanged.wait(lock, [&] {
                    return cancelled() || nextBlock == endBlock || nextBlock - recordedBlock < limits::kAmplifyBlocksAhead;
                });
                if (cancelled() || nextBlock == endBlock)
                    return;
                block = nextBlock++;
            }
            std::optional<std::vector<AmplifiedVariant>> variants = breedBlock(block);
            {
                std::unique_lock lock(orderLock);
                if (variants) {
                    finished.emplace(block, std::move(*variants));
                    recordInOrder();
                }
            }
            orderChanged.notify_all();
        }
    };

    const int workers = control.threads > 0 ? control.threads : QThread::idealThreadCount();
    if (workers <= 1 || endBlock - firstBlock < 2) {
        work();
    } else {
        QThreadPool pool;
        pool.setMaxThreadCount(workers);
        std::vector<QFuture<void>> running;
        for (int w = 0; w < workers; ++w)
            running.push_back(QtConcurrent::run(&pool, work));
        for (QFuture<void>& f : running)
            f.waitForFinished();
    }
    if (firstError)
        return *firstError;
    if (cancelled())
        return failure(QStringLiteral("cancelled"));
    report.dispersed = extra * (endBlock - firstBlock);
    return report;
}

} // namespace evo
