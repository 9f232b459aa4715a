#pragma once

#include "libevo/evolve/breeding.h"
#include "libevo/evolve/session.h"

#include <QStringList>

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace evo {

// Crowd amplification (issue 7): many variants bred around a project's parents, filtered,
// optionally dispersed and retimed, handed one by one to a sink (io/amplifyfolder.h writes
// them as files with a manifest). The engine half: no file formats here.
//
// Determinism. Variants are bred in fixed blocks of kAmplifyBlock: block b holds variants
// b·B … b·B + B − 1 (0-based) and has its own generator, seeded from (seed, b) only
// (amplifyBlockSeed()). A block always breeds all B places (plus dispersion's extra
// candidates) even when the count ends inside it, and dispersion chooses within the block.
// So variant k is a pure function of the session's parents, GA and filter settings, the
// timing bounds, the seed and k: the same in every run that reaches k, with 1 thread or many,
// sharded or not.
//
// Sharding. With n shards of a count of N (ceil(N / B) blocks), shard i (1-based, 1 ≤ i ≤ n)
// takes the contiguous blocks floor((i − 1)·blocks / n) … floor(i·blocks / n) − 1; the shards
// together cover every variant once. A shard may be empty when n exceeds the blocks.
constexpr int kAmplifyBlock = 25;

// Per-variant timing for crowds, drawn from the variant's own generator (a stream apart
// from its breeding, so switching timing on or off never changes a genome).
//   speed: a ratio r uniform in [minSpeed, maxSpeed] (1 = as bred); the variant is resampled
//          to round(F / r) frames at the same frame time (see applyTiming);
//   offset: a start frame floor(u · maxOffset · M), u uniform in [0, 1), M the resampled
//          frame count: whole frames in [0, maxOffset · M); maxOffset is a fraction of the
//          clip in [0, 1] (0 = none, 1 = anywhere in the cycle).
struct TimingVariety {
    double maxOffset = 0.0;
    double minSpeed = 1.0;
    double maxSpeed = 1.0;

    bool enabled() const { return maxOffset > 0.0 || minSpeed != 1.0 || maxSpeed != 1.0; }
    bool operator==(const TimingVariety&) const = default;
};

struct AmplifyOptions {
    int count = 100; // variants in the whole run, 1 … kAmplifyMaxCount
    // Parents: the library motions' genomes ("library:<name>"; an error when the library is
    // empty), or else the individuals of the current generation ("g<id>:<i>"): those listed in
    // `selection`, or all of them when it is empty (a project file stores no selection). With
    // no generation yet: the default genome ("default"), mutation only.
    bool fromLibrary = false;
    std::vector<int> selection;
    // The filters switched on, by name ("balance", "collision", "skate", "dispersion"; the
    // others off), with the session's thresholds and maxTries. nullopt: the session's filter
    // settings as they are (stored in the project, else FilterSettings::defaults).
    std::optional<QStringList> enabledFilters;
    // Overrides the session's FilterSettings::footLock (the ankles held over the input's
    // contacts before the filters judge, and in the written motion) when set.
    std::optional<bool> footLock;
    std::uint64_t seed = 1;
    int shardIndex = 1; // 1-based, 1 … shardCount
    int shardCount = 1;
    TimingVariety timing;
};
constexpr int kAmplifyMaxCount = 10000000;

// One variant as the manifest records it (the motion goes to the sink only).
struct AmplifiedVariant {
    int index = 0;            // 0-based k in the whole run
    std::uint64_t seed = 0;   // its place's generator seed: Rng(seed) drives its tries
    Genome genome;
    std::vector<int> parents; // indices into AmplifyReport::parents
    FilterScores scores;      // of the bred motion, before timing (what the filters judged)
    int tries = 1;            // children bred for it (1 = the first passed)
    bool bestEffort = false;  // every try failed an enabled filter: the least bad was kept
    int offset = 0;           // start frame, in the resampled frames
    double speed = 1.0;       // the drawn speed ratio
    int frames = 0;           // frame count of the timed motion
    // With a timing offset (the input loops): the bred motion's wrap step as a fraction of body
    // height, and whether it still loops (clipLoops: the deformers keep a loop's ends, the check
    // confirms it on every variant); -1 and true when not checked.
    double wrap = -1.0;
    bool loops = true;
    // The feet's locked spans (the input's contacts that FootLock held) on the timed motion's
    // frames (retimedContacts()); empty when the lock is off or locks nothing.
    std::vector<FootContacts> contacts;
};

struct AmplifyReport {
    std::vector<Parent> parents;
    FilterSettings filters;               // as used
    FilterApplicability applicable;       // which filters could judge the input at all
    int count = 0;                        // of the whole run
    int firstVariant = 0, endVariant = 0; // this shard's variants: [firstVariant, endVariant)
    // This shard's, in index order, when amplify() was given no VariantRecord (else empty: they
    // went to the record, and memory stays bounded whatever the count).
    std::vector<AmplifiedVariant> variants;
    int rejected = 0;   // tries that failed a filter, over this shard's variants
    int bestEffort = 0; // variants kept although failing
    int dispersed = 0;  // candidates dropped by dispersion, over this shard's blocks
    int notLooping = 0; // with a timing offset: variants whose wrap jumps (clipLoops false)
};

// Receives each variant with its timed motion (the input clip's channel layout and frame
// time). Called from worker threads, several at once, in no particular order; an error stops
// the run and is returned by amplify().
using VariantSink = std::function<Status(const AmplifiedVariant&, const Motion&)>;
// Receives each variant after the sink had it, in index order, from one thread at a time (a
// streamed manifest). `run` is the report as far as it is settled before breeding: parents,
// filters, applicable, count, firstVariant and endVariant (not its counters or variants). An
// error stops the run and is returned by amplify().
using VariantRecord = std::function<Status(const AmplifyReport& run, const AmplifiedVariant&)>;

// Breeds this shard's variants (see above) and hands each to `sink`. Every variant is a child
// of the parents (makeChild with the session's GA settings, elitism ignored, frozen joints
// kept), evaluated with the filters and bred again while it fails, up to maxTries, keeping
// the least bad (as breedGeneration does); with dispersion on, each block breeds
// extraCandidates(dispersion, B) more and keeps the B most spread, passing ones first (passingFirstSubset, measured from
// the parents). `control.progress(done, total)` counts this shard's variants (from worker
// threads); `control.cancel` is polled between tries and gives an Error "cancelled" (the
// variants already sunk stay sunk). Errors (before any work) name a bad count, shard, timing,
// filter name, selection index or frozen joint, or an empty library.
// With `record`, each variant goes to it once its block and all earlier ones are bred, and the
// report keeps none: at most limits::kAmplifyBlocksAhead blocks wait for an earlier one, so
// memory does not grow with the count. Without, the report's `variants` holds them all.
Result<AmplifyReport> amplify(const EvolutionSession& session, const AmplifyOptions& options, const VariantSink& sink,
                              const BreedControl& control = {}, const VariantRecord& record = {});

// The generator seed of block `block` of a run seeded with `seed`.
std::uint64_t amplifyBlockSeed(std::uint64_t seed, int block);
// Shard `index` of `shards` (1-based) of a run of `count` variants: its variants
// [first, end), whole blocks (see above). Preconditions: count ≥ 0, 1 ≤ index ≤ shards.
struct VariantRange {
    int first = 0, end = 0;
};
VariantRange shardVariants(int count, int index, int shards);

// Switches on exactly the named filters ("balance", "collision", "skate", "dispersion"),
// keeping thresholds; an error names an unknown one.
Status enableFilters(FilterSettings& settings, const QStringList& names);

// A looping clip retimed (crowd timing). `speed` r > 0 resamples it to M = max(1, round(F / r))
// frames at the same frame time: frame k samples the source at s = k·F / M, so one cycle stays
// one cycle (the actual ratio F / M is r within half a frame per cycle). Channels are
// interpolated linearly; a rotation channel's next value is first unwrapped to within 180°
// of the previous one (Euler angles through ±180° turn the short way). Then `offset`
// (clamped to 0 … M − 1) rotates the frames: frame f is frame (f + offset) mod M.
// The loop assumption: frame F would be frame 0 again, moved on by the cycle's travel — the
// root's position channels on the two ground axes (those other than `upAxis`) advance by
// (last − first) + (last − second last) per cycle; every other channel simply repeats. So a
// walk cycle keeps walking forward across the wrap instead of jumping back; a clip that does
// not loop gets a jump at the wrap. speed 1 and offset 0 (or a speed that is not a positive
// number) return the motion unchanged.
Motion applyTiming(const Motion& motion, const Skeleton& skeleton, int upAxis, double speed, int offset);

// Contact spans of a motion of `frames` frames (spans past its end cut there) carried through applyTiming() to `timedFrames`
// frames (M = max(1, round(F / speed))) and `offset`: a span [a, b] covers the timed frames k
// whose sample s = k·F / M lies in [a, b] (none when no sample does); then the offset rotates
// them (timed frame f shows frame (f + offset) mod M), a span across the wrap splitting in two,
// and spans that meet (a contact across the loop's wrap) join. Ascending and disjoint.
std::vector<FootContacts> retimedContacts(const std::vector<FootContacts>& contacts, int frames, int timedFrames, int offset);

} // namespace evo
