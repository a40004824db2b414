#!/usr/bin/env bash
# Sharded training on a real (one-node) Slurm cluster: starts the cluster of
# scripts/slurm/local-cluster in a folder of its own, submits the training
# array and the dependent merge with scripts/slurm/submit-training, and
# checks that the merged project is byte for byte the single-machine one;
# then a run whose tasks fail: the merge is cancelled and the project kept.
# Stops the daemons it started. Exit 77 (CTest: skipped) where Slurm or munge
# is not installed, saying so.
#   tests/slurm/tst_slurm_training.sh STAMPFORGE_CLI
set -euo pipefail
CLI="$(realpath "$1")"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
WORK="$(mktemp -d /tmp/stampforge-slurm-test.XXXXXX)"
export STAMPFORGE_SLURM_DIR="$WORK/cluster" STAMPFORGE_CLI="$CLI" SLURM_CONF="$WORK/cluster/slurm.conf"
export PATH="$PATH:/usr/sbin"
cleanup() { "$ROOT/scripts/slurm/local-cluster" stop || true; rm -rf "$WORK"; }
trap cleanup EXIT
status=0
"$ROOT/scripts/slurm/local-cluster" start || status=$?
if [ "$status" -eq 77 ]; then
  echo "SKIPPED: Slurm (slurm-wlm) or munge is not installed on this machine; the sharded run was not tested"
  trap - EXIT; rm -rf "$WORK"
  exit 77
fi
[ "$status" -eq 0 ] || { echo "FAIL: the local cluster did not start"; exit 1; }

cd "$WORK"
"$CLI" new p.sfproj --mesh "$ROOT/resources/samples/bumpy-capsule.obj" > /dev/null
"$CLI" grid p.sfproj --cells 5 --accurate-cells 10 --support bottom > /dev/null
"$CLI" trajectory p.sfproj --generate grid --count 3 --frames 40 > /dev/null
cp p.sfproj single.sfproj
"$CLI" train single.sfproj --threads 1 --quiet > /dev/null

# Waits for job $1 to leave PENDING and RUNNING (at most 300 s); prints its states.
wait_job() {
  for _ in $(seq 1 600); do
    states="$(scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u | tr '\n' ' ')"
    case "$states" in *PENDING*|*RUNNING*|*CONFIGURING*|*COMPLETING*|"") sleep 0.5 ;; *) echo "$states"; return 0 ;; esac
  done
  echo "TIMEOUT"
}

read -r array merge < <("$ROOT/scripts/slurm/submit-training" p.sfproj parts 3 1 --chdir="$WORK" --export=ALL)
array_states="$(wait_job "$array")"; merge_states="$(wait_job "$merge")"
echo "array $array: $array_states; merge $merge: $merge_states"
[ "$array_states" = "JobState=COMPLETED " ] || { echo "FAIL: the training array did not complete"; cat stampforge-train-*.out; exit 1; }
[ "$merge_states" = "JobState=COMPLETED " ] || { echo "FAIL: the merge did not complete"; cat stampforge-merge-*.out; exit 1; }
for k in 0 1 2; do [ -f "parts/part-$k.sfproj" ] || { echo "FAIL: part $k is missing"; exit 1; }; done
cmp p.sfproj single.sfproj || { echo "FAIL: the merged project differs from the single-machine run"; exit 1; }
echo "merged project identical to the single-machine run ($(stat -c %s p.sfproj) bytes)"

# Tasks that fail (a corrupt project): the merge never runs, nothing changes.
cp single.sfproj kept.sfproj
head -c 2000 p.sfproj > broken.sfproj
read -r array merge < <("$ROOT/scripts/slurm/submit-training" broken.sfproj bad-parts 2 1 --chdir="$WORK" --export=ALL)
array_states="$(wait_job "$array")"; merge_states="$(wait_job "$merge")"
echo "failing array $array: $array_states; merge $merge: $merge_states"
case "$array_states" in *FAILED*) ;; *) echo "FAIL: the tasks on a corrupt project did not fail"; exit 1 ;; esac
case "$merge_states" in *CANCELLED*) ;; *) echo "FAIL: the merge after failed tasks was not cancelled"; exit 1 ;; esac
cmp kept.sfproj single.sfproj
echo "PASS"
