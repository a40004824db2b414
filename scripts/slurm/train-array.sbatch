#!/usr/bin/env bash
# One array task of a sharded training run: trains its share of the training
# trajectories into a part file. Submit through scripts/slurm/submit-training,
# or by hand:
#   sbatch --array=0-$((N - 1)) scripts/slurm/train-array.sbatch PROJECT PARTS_DIR N
# Each task uses the CPUs Slurm gives it (--cpus-per-task) as training threads.
#SBATCH --job-name=stampforge-train
#SBATCH --output=stampforge-train-%A_%a.out
set -euo pipefail
PROJECT="$1"; PARTS="$2"; N="$3"
CLI="${STAMPFORGE_CLI:-stampforge-cli}"
K="${SLURM_ARRAY_TASK_ID:?run this as an array task (sbatch --array=0-N-1)}"
mkdir -p "$PARTS"
exec "$CLI" train "$PROJECT" --shard "$K/$N" --out "$PARTS/part-$K.sfproj" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --quiet
