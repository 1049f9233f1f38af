#!/bin/sh
# One shard of a batch study as a task of a Slurm job array (docs/cluster.md):
#   sbatch --array=1-N slurm_array.sh PLAN.xml OUTDIR
# Task K of N runs the K-th part of the cases on the cores Slurm gives it.
#SBATCH --job-name=fdc-study
#SBATCH --cpus-per-task=1
#SBATCH --output=fdc-study-%A_%a.log
set -eu
plan=$1
outdir=$2
fdcrun=${FDCRUN:-fdcrun}
"$fdcrun" batch "$plan" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  -o "$outdir/part-$SLURM_ARRAY_TASK_ID.csv"
