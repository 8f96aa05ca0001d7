#!/usr/bin/env bash
# Submits one image as a Slurm job array of N sample ranges (scripts/slurm/tide-array.sh) and a
# merge job that runs when every part has succeeded (tide merge, bit for bit the image of one
# render of all the samples). Prints the merge job's id.
#   scripts/slurm/tide-submit.sh [--wait] N SCENE SPP OUT [tide render options...]
# --wait: return when the merge job has finished, with its exit status. The parts go to
# OUT.parts/. TIDE: the tide binary (default: tide on PATH); extra sbatch options: SBATCH_ARGS.
set -euo pipefail
wait=()
if [[ ${1:-} == --wait ]]; then
    wait=(--wait)
    shift
fi
if (($# < 4)); then
    echo "usage: scripts/slurm/tide-submit.sh [--wait] N SCENE SPP OUT [options]" >&2
    exit 2
fi
n=$1 scene=$2 spp=$3 out=$4
shift 4
here=$(cd "$(dirname "$0")" && pwd)
tide=${TIDE:-tide}
parts="$out.parts"
mkdir -p "$parts"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_ARGS:-} --array="0-$((n - 1))" --output="$parts/part-%a.log" \
    --export=ALL,TIDE="$tide" "$here/tide-array.sh" "$scene" "$spp" "$parts" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
sbatch --parsable ${SBATCH_ARGS:-} "${wait[@]}" --job-name=tide-merge \
    --dependency=afterok:"$array" --kill-on-invalid-dep=yes --output="$parts/merge.log" \
    --wrap="'$tide' merge --quiet '$parts'/part-*.exr -o '$out'"
