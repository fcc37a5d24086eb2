#!/usr/bin/env bash
# A Slurm array job: slice I of N of a population benchmark per task.
# Submit from the source tree; the logs' folder must exist before the job
# starts (Slurm opens --output before the script runs):
#   mkdir -p slices && sbatch --array=1-32 examples/cluster/bench_array.slurm
# Merge:   build/bin/haptic bench merge paper_population.json slices/slice_*.json
# The environment (sbatch exports it) may set HAPTIC (default build/bin/haptic),
# OPERATORS (default 200) and SLICES (the folder of the slices, default slices).
#SBATCH --job-name=haptic-bench
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=slices/slice_%a.log
set -euo pipefail
haptic=${HAPTIC:-build/bin/haptic} operators=${OPERATORS:-200} slices=${SLICES:-slices}
mkdir -p "$slices"
"$haptic" bench scenes/paper/flat_surface.json --operators "$operators" \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" --jobs "${SLURM_CPUS_PER_TASK}" --no-progress \
  --json "$slices/slice_${SLURM_ARRAY_TASK_ID}.json"
