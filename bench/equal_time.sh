#!/usr/bin/env bash
# Equal-time error of Tide's light-transport options: for each scene, a reference at high spp
# (cached in $OUT by scene, size and spp), then each configuration rendered for the same wall
# time; prints the RMS error of R, G, B against the reference (tide compare: idiff's
# measure; idiff itself would also count the EXR's exact-sum channels), its square
# (the MSE) and the samples per pixel reached (a pool of 65536 paths, whose waves are 4 x 65536
# samples or 4 spp, whichever is more, so the time limit bites finely). The configurations differ in one option each
# from the default (MIS, light picking by power, triangle lights by area, cosine
# hemisphere). Usage: bench/equal_time.sh [tide] [seconds] [out dir] [scene: all, cornell,
# veach-mis or many-lights]
set -euo pipefail
tide=${1:-build/tide}
secs=${2:-8}
out=${3:-/tmp/tide-equal-time}
mkdir -p "$out"
configs=("--estimator mis" "--estimator nee" "--estimator bsdf" "--light-pick contribution"
         "--light-pick uniform" "--triangle-sampling spherical" "--hemisphere uniform")
run() {  # scene label width height ref_spp
    local scene=$1 label=$2 w=$3 h=$4 rspp=$5
    local ref="$out/$label-$w-$h-$rspp.exr"
    [[ -f $ref ]] || "$tide" render "$scene" --width "$w" --height "$h" --spp "$rspp" --seed 999 \
        --quiet --out "$ref"
    printf '%-10s %-26s %12s %12s %8s\n' scene config "RMS error" MSE spp
    for c in "${configs[@]}"; do
        # shellcheck disable=SC2086
        spp=$("$tide" render "$scene" --width "$w" --height "$h" --spp 1000000 --time-limit "$secs" --paths 65536 \
            $c --out "$out/$label.exr" | sed -n 's/.*rendered [0-9x]*, \([0-9.]*\) spp.*/\1/p')
        # tide compare exits non-zero when the images differ, which they do.
        rms=$({ "$tide" compare "$out/$label.exr" "$ref" 2>/dev/null || true; } |
            sed -n 's/ *RMS error = //p')
        mse=$(awk -v r="$rms" 'BEGIN { printf "%.4g", r * r }')
        printf '%-10s %-26s %12s %12s %8s\n' "$label" "$c" "$rms" "$mse" "$spp"
    done
}
scenes=$(dirname "$0")/../scenes
case "${4:-all}" in
all | cornell) run cornell cornell 128 128 4096 ;;&
all | veach-mis) run "$scenes/veach-mis.xml" veach-mis 192 128 4096 ;;&
all | many-lights) run "$scenes/many-lights.xml" many-lights 192 128 2048 ;;
esac
