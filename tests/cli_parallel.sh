#!/usr/bin/env bash
# scripts/parallel/tide-parallel.sh: a 32x32 Cornell box as 3 sample ranges (uneven: 128 / 3)
# rendered by GNU parallel two at a time and merged; the result must equal one render bit for
# bit. Exits 77 (skipped) when GNU parallel is not installed.
# Usage: cli_parallel.sh path/to/tide source-dir
set -u
tide=$(realpath "$1")
src=$(realpath "$2")
command -v parallel >/dev/null || {
    echo "SKIP: GNU parallel not found (scripts/install-deps.sh --test installs it)"
    exit 77
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
size=(--width 32 --height 32 --max-depth 4)
TIDE=$tide JOBS=2 "$src/scripts/parallel/tide-parallel.sh" 3 cornell 128 "$tmp/box.exr" \
    "${size[@]}" || { echo "FAIL: tide-parallel.sh"; exit 1; }
ls "$tmp"/box.exr.parts
"$tide" render cornell "${size[@]}" --spp 128 --quiet --out "$tmp/single.exr" || exit 1
"$tide" compare --exact "$tmp/box.exr" "$tmp/single.exr" ||
    { echo "FAIL: merged parts != single render"; exit 1; }
echo "ok   GNU parallel parts merged = single render, bit for bit"
