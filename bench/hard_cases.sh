#!/usr/bin/env bash
# The hard cases of scenes/hard/ (issue 8) as a table: per case the image mean with its
# standard error and the per-stage counters tide render prints (samples dropped for NaN/Inf in
# shade, connect and accumulate; samples clamped). Float kernels only: Tide has no double
# build yet. Usage: bench/hard_cases.sh [path/to/tide] [spp]   (defaults: build/tide, 16)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tide=${1:-$root/build/tide}
spp=${2:-16}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '| case | mean radiance | 1 s.e. | NaN shade | NaN connect | NaN accumulate | clamped |\n'
printf '|---|---|---|---|---|---|---|\n'
row() {  # name, then render arguments
    local name=$1
    shift
    local log
    if ! log=$("$tide" render "$@" --spp "$spp" --out "$out/x.exr" 2>&1); then
        printf '| %s | rejected: %s | | | | | |\n' "$name" "$(tail -1 <<<"$log" | sed 's/|/\\|/g')"
        return
    fi
    local m se d
    m=$(sed -n 's/.*mean radiance \([^ ]*\) +- \([^ ]*\) .*/\1/p' <<<"$log")
    se=$(sed -n 's/.*mean radiance \([^ ]*\) +- \([^ ]*\) .*/\2/p' <<<"$log")
    d=$(sed -n 's/dropped for NaN\/Inf: shade \([0-9]*\), connect \([0-9]*\), accumulate \([0-9]*\); clamped \([0-9]*\) samples/\1 | \2 | \3 | \4/p' <<<"$log")
    printf '| %s | %s | %s | %s |\n' "$name" "$m" "$se" "$d"
}
for scene in "$root"/scenes/hard/*.xml; do
    name=$(basename "$scene" .xml)
    [[ $name == cornell-parts ]] && continue  # an include of the others
    row "$name" "$scene"
done
row "tiny-light --clamp 1" "$root/scenes/hard/tiny-light.xml" --clamp 1
