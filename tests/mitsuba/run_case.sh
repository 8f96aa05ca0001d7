#!/usr/bin/env bash
# One case of tests/mitsuba/cases.txt: Tide renders SCENE at WIDTH x HEIGHT with
# 2,000,000 / pixels samples per pixel (Mitsuba's budget) and the defines, and
# `tide compare --variance` runs Mitsuba's render test against refs/REF.exr and refs/REF_var.exr.
# EXPECT pass: the test must pass; fail:REF (a negative control): it must fail (exit 1).
# Usage: run_case.sh TIDE ROOT NAME SCENE WIDTH HEIGHT EXPECT [-D NAME=VALUE ...]
set -u
tide=$1 root=$2 name=$3 scene=$4 width=$5 height=$6 expect=$7
shift 7
here=$(dirname "$(realpath "$0")")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ref=$name
[[ $expect == fail:* ]] && ref=${expect#fail:}
for f in "$here/refs/$ref.exr" "$here/refs/${ref}_var.exr"; do
    if [[ ! -f $f ]]; then
        echo "FAIL $name: no reference $f (scripts/mitsuba-refs.sh --case $ref makes it)"
        exit 1
    fi
done
spp=$((2000000 / (width * height)))
"$tide" render "$root/$scene" --width "$width" --height "$height" --spp "$spp" --seed 0 "$@" \
    --out "$tmp/$name.exr" -q || { echo "FAIL $name: tide render failed"; exit 1; }
"$tide" compare "$tmp/$name.exr" "$here/refs/$ref.exr" --variance "$here/refs/${ref}_var.exr" \
    --diff "$tmp/${name}_z.exr"
rc=$?
if [[ $expect == pass ]]; then
    exit $rc
fi
if [[ $rc -eq 1 ]]; then
    echo "ok   $name: the control fails Mitsuba's test against $ref, as it must"
    exit 0
fi
echo "FAIL $name: the control must fail against $ref (compare exited $rc)"
exit 1
