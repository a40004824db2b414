#!/usr/bin/env bash
# The merge after a sharded training run (a job that depends on the array:
# --dependency=afterok:ARRAY_JOB): folds every part into the project, or
# changes nothing if one is missing or bad.
#   sbatch --dependency=afterok:JOB scripts/slurm/merge.sbatch PROJECT PARTS_DIR N
#SBATCH --job-name=stampforge-merge
#SBATCH --output=stampforge-merge-%j.out
set -euo pipefail
PROJECT="$1"; PARTS="$2"; N="$3"
CLI="${STAMPFORGE_CLI:-stampforge-cli}"
parts=()
for ((k = 0; k < N; ++k)); do parts+=("$PARTS/part-$k.sfproj"); done
exec "$CLI" merge "$PROJECT" "${parts[@]}" --json
