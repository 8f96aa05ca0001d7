#!/usr/bin/env bash
# One image as N sample ranges rendered by GNU parallel (JOBS at once, default: one per CPU;
# `parallel --sshlogin` spreads them over machines), then merged with tide merge: bit for bit
# the image of one render of all the samples.
#   scripts/parallel/tide-parallel.sh N SCENE SPP OUT [tide render options...]
# The parts go to OUT.parts/. TIDE: the tide binary (default: tide on PATH); JOBS: jobs at once.
set -euo pipefail
if (($# < 4)); then
    echo "usage: scripts/parallel/tide-parallel.sh N SCENE SPP OUT [options]" >&2
    exit 2
fi
n=$1 scene=$2 spp=$3 out=$4
shift 4
tide=${TIDE:-tide}
parts="$out.parts"
mkdir -p "$parts"
# Task i renders samples [i*spp/n, (i+1)*spp/n); {} is i.
seq 0 $((n - 1)) | parallel --halt now,fail=1 -j "${JOBS:-100%}" \
    "$tide" render "$scene" --samples '{= $_ = ($_ * '"$spp"' / '"$n"' | 0) . ":" . (($_ + 1) * '"$spp"' / '"$n"' | 0) =}' \
    --quiet --out "$parts/part-{}.exr" "$@"
"$tide" merge --quiet "$parts"/part-*.exr -o "$out"
