#pragma once

// Size limits, in one place, with the reason for each. Figures measured on the 2-core test
// machine (tests/io/test_limits.cpp prints them; the README's reliability table lists them).

#include <cstdint>

namespace evo::limits {

// The population view keeps world poses of every individual of a generation for the whole
// clip: per frame and joint a position, a rotation and an end site (120 bytes), twice (as
// animated and in place for the grid), so 25 individuals cost 6 kB per frame·joint. Above
// this budget the view refuses the clip with a message to trim it: 200,000 frame·joints
// (a 31-joint CMU skeleton up to 6,451 frames, 54 s at 120 fps) is about 1.2 GB of poses.
// A 100,000-frame clip of that skeleton would need 18.6 GB.
constexpr std::int64_t kPopulationFrameJoints = 200'000;

// An evaluator keeps the input's own per-frame filter terms for each set of contact and balance
// settings it has been asked about (a designer trying support scales K in the dock): a few
// doubles and contact lists per frame each, 60 kB for a 3,000-frame clip. The oldest is dropped
// past this many; it is computed again if asked for again.
constexpr int kInputReferences = 8;

// amplify hands its variants to the manifest in index order while blocks finish in any order:
// a block is started only while fewer than this many blocks separate it from the oldest one not
// yet recorded, so the variants waiting (25 a block, a genome and a few spans each: a few kB a
// block) stay bounded whatever the count. Far more than the threads, so none waits in practice.
constexpr int kAmplifyBlocksAhead = 64;

// merge lists at most this many missing or damaged files per shard, then one line counting the
// rest: a shard whose files are all gone (250,000 of a 10^6-variant run over four tasks) is one
// task to re-run, not a quarter of a million lines held and printed.
constexpr int kMergeProblemsPerShard = 1000;

} // namespace evo::limits
