#!/usr/bin/env bash
# A Slurm array job that runs a lawrun scenario file as N shards, one array task each, and a
# dependent job that merges them (examples/cluster/README.md):
#
#   sbatch --array=1-16 lawrun-array.sbatch SCENARIOS.toml OUT [LAWRUN OPTIONS...]
#
# Task K runs `lawrun SCENARIOS.toml --shard K/N --out OUT.shards/K`, N being the array's size.
# The merge is a second job, queued to start once every task has succeeded (README.md):
#
#   sbatch --dependency=afterok:JOBID --wrap 'lawrun merge OUT OUT.shards/*'
#
# Every node must see the same lawrun (LAWRUN, default: lawrun on the PATH) and the same scenario
# file (the same path: the report quotes it); the merge refuses shards cut by another lawrun
# version or from another file, and names a missing one. A failed task is rerun alone with
# `sbatch --array=K ...` (N stays the size of the first submission: pass SHARDS=N).
#SBATCH --job-name=lawrun
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=lawrun-%A_%a.log
set -euo pipefail

scenarios=${1:?usage: sbatch --array=1-N lawrun-array.sbatch SCENARIOS.toml OUT}
out=${2:?usage: sbatch --array=1-N lawrun-array.sbatch SCENARIOS.toml OUT}
lawrun=${LAWRUN:-lawrun}
k=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=1-N}
n=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?not an array task: submit with sbatch --array=1-N}}

mkdir -p "$out.shards"
# --quiet: a batch log needs no progress lines; one thread per CPU Slurm gave the task.
# Options after OUT (--derivation FILE, say) go to lawrun as they are.
"$lawrun" "$scenarios" --shard "$k/$n" --out "$out.shards/$k" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet "${@:3}"
