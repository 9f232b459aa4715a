#!/usr/bin/env bash
#SBATCH --job-name=motionevo-amplify
#SBATCH --output=motionevo-amplify-%A_%a.out
# One shard of a crowd per array task: task i of N runs `motionevo-cli amplify --shard i/N`.
#
#   sbatch --array=1-N packaging/slurm/amplify.sbatch PROJECT OUT COUNT SEED [amplify options…]
#
# Every task writes its variants and its manifest.shard-i-of-N.json into OUT (a folder all nodes
# see); `motionevo-cli merge OUT` then checks them and writes OUT/manifest.json. A task that is
# run again rewrites only the files that are missing or damaged and ends with the same bytes.
# Re-running single tasks of an N-task run with a new array (sbatch --array=3 …) needs the
# run's task count: set MOTIONEVO_SHARDS=N (sbatch --export=ALL,MOTIONEVO_SHARDS=N …).
# The CLI is $MOTIONEVO_CLI, else motionevo-cli on PATH.
set -euo pipefail
if [ $# -lt 4 ]; then
    echo "usage: sbatch --array=1-N $0 PROJECT OUT COUNT SEED [amplify options...]" >&2
    exit 2
fi
project=$1 out=$2 count=$3 seed=$4
shift 4
task=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
shards=${MOTIONEVO_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?no SLURM_ARRAY_TASK_COUNT: set MOTIONEVO_SHARDS}}
cli=${MOTIONEVO_CLI:-motionevo-cli}
mkdir -p "$out"
echo "motionevo-amplify: shard $task/$shards of $count variants (seed $seed) into $out on $(hostname)" >&2
exec "$cli" amplify "$project" --count "$count" --seed "$seed" --shard "$task/$shards" --out "$out" "$@"
