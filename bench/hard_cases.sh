#!/usr/bin/env bash
# The hard cases of scenes/hard/ (issue 8) as a table: per case the image mean of the float
# kernels and of the double-precision kernels (--precision double, the reference), their
# difference, the relative error |float - double| / double and the float render's standard
# error, the RMS per-pixel difference (tide compare), and the per-stage counters tide render
# prints for each build (samples dropped for NaN/Inf in shade, connect and accumulate; samples
# clamped), as "float / double". Both builds use the same seed and the same float random
# numbers, so they trace mostly the same paths: a difference far above the s.e. is the float
# build's error, one below it is noise from paths that diverged.
# Usage: bench/hard_cases.sh [path/to/tide] [spp]   (defaults: build/tide, 16)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
tide=${1:-$root/build/tide}
spp=${2:-16}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '| case | float mean | double mean | float - double | relative error | float 1 s.e. |'
printf ' RMS pixel difference | NaN shade | NaN connect | NaN accumulate | clamped |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|\n'
mean_of() { sed -n 's/.*mean radiance \([^ ]*\) +- \([^ ]*\) .*/\1/p' <<<"$1"; }
se_of() { sed -n 's/.*mean radiance \([^ ]*\) +- \([^ ]*\) .*/\2/p' <<<"$1"; }
counters_of() {  # "shade connect accumulate clamped"
    sed -n 's/dropped for NaN\/Inf: shade \([0-9]*\), connect \([0-9]*\), accumulate \([0-9]*\); clamped \([0-9]*\) samples/\1 \2 \3 \4/p' <<<"$1"
}
row() {  # name, then render arguments
    local name=$1
    shift
    local logf logd
    if ! logf=$("$tide" render "$@" --spp "$spp" --out "$out/f.exr" 2>&1); then
        printf '| %s | rejected: %s |||||||||\n' "$name" "$(tail -1 <<<"$logf" | sed 's/|/\\|/g')"
        return
    fi
    if ! logd=$("$tide" render "$@" --spp "$spp" --precision double --out "$out/d.exr" 2>&1); then
        printf '| %s | double failed: %s |||||||||\n' "$name" \
            "$(tail -1 <<<"$logd" | sed 's/|/\\|/g')"
        return
    fi
    local mf md se rms
    mf=$(mean_of "$logf")
    md=$(mean_of "$logd")
    se=$(se_of "$logf")
    rms=$("$tide" compare "$out/f.exr" "$out/d.exr" 2>&1 | sed -n 's/.*RMS error = \(.*\)/\1/p' || true)
    read -r fs fc fa fcl <<<"$(counters_of "$logf")"
    read -r ds dc da dcl <<<"$(counters_of "$logd")"
    awk -v n="$name" -v mf="$mf" -v md="$md" -v se="$se" -v rms="$rms" \
        -v c="$fs / $ds | $fc / $dc | $fa / $da | $fcl / $dcl" 'BEGIN {
        d = mf - md
        rel = md != 0 ? (d < 0 ? -d : d) / md : (d == 0 ? 0 : "inf")
        printf "| %s | %s | %s | %.3g | %.3g | %s | %s | %s |\n", n, mf, md, d, rel, se, rms, c
    }'
}
for scene in "$root"/scenes/hard/*.xml; do
    name=$(basename "$scene" .xml)
    [[ $name == cornell-parts ]] && continue  # an include of the others
    row "$name" "$scene"
done
row "tiny-light --clamp 1" "$root/scenes/hard/tiny-light.xml" --clamp 1
