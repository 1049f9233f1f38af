#!/bin/sh
# Joins the parts of a study once every array task has finished
# (docs/cluster.md):
#   sbatch --dependency=afterok:ARRAYJOB slurm_merge.sh OUTDIR N RESULTS.csv
#SBATCH --job-name=fdc-merge
#SBATCH --output=fdc-merge-%j.log
set -eu
outdir=$1
n=$2
results=$3
fdcrun=${FDCRUN:-fdcrun}
parts=""
k=1
while [ "$k" -le "$n" ]; do
  parts="$parts $outdir/part-$k.csv"
  k=$((k + 1))
done
# shellcheck disable=SC2086
"$fdcrun" batch merge -o "$results" $parts
