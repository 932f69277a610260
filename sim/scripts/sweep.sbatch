#!/bin/bash
# A sweep as a Slurm array job, one shard per task. From the repository, with N shards:
#   SPEC=sim/sweeps/ideal.toml SHARDS=N sbatch --array=0-$((N - 1)) sim/scripts/sweep.sbatch
# and when every task is done:
#   kirchhoff sweep-merge --out out/ideal shards/*
# (KIRCHHOFF is the command, by default `kirchhoff` on the PATH; OUT the shards' folder.)
#SBATCH --job-name=kirchhoff-sweep
#SBATCH --cpus-per-task=2
set -euo pipefail
: "${SPEC:?set SPEC to the spec file of the sweep}"
: "${SHARDS:?set SHARDS to the number of shards, the size of the array}"
"${KIRCHHOFF:-kirchhoff}" sweep --spec "$SPEC" \
    --shard "${SLURM_ARRAY_TASK_ID}/${SHARDS}" --out "${OUT:-shards}/${SLURM_ARRAY_TASK_ID}"
