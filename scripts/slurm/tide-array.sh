#!/usr/bin/env bash
# Slurm job array: task i of n renders samples [i*SPP/n, (i+1)*SPP/n) of one image into
# OUTDIR/part-i.exr (tide render --samples; the parts merge bit for bit with tide merge).
#   sbatch --array=0-7 scripts/slurm/tide-array.sh SCENE SPP OUTDIR [tide render options...]
# or submit the array and its merge together with scripts/slurm/tide-submit.sh.
# TIDE: the tide binary (default: tide on PATH).
#SBATCH --job-name=tide-part
#SBATCH --ntasks=1
#SBATCH --output=tide-part-%A_%a.log
set -euo pipefail
if (($# < 3)); then
    echo "usage: sbatch --array=0-N scripts/slurm/tide-array.sh SCENE SPP OUTDIR [options]" >&2
    exit 2
fi
scene=$1 spp=$2 outdir=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?run this script through sbatch --array}"
i=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX + 1))}
first=$((i * spp / n))
last=$(((i + 1) * spp / n))
mkdir -p "$outdir"
if ((last > first)); then
    exec "${TIDE:-tide}" render "$scene" --samples "$first:$last" --quiet \
        --out "$outdir/part-$i.exr" "$@"
fi
