#!/usr/bin/env bash
# Bad input to `tide render` (and to `tide bench convergence`) gives a one-line error on stderr
# and a non-zero exit, never a crash.
# Usage: cli_bad_input.sh path/to/tide
set -u
source "$(dirname "$0")/cli_lib.sh"
touch "$tmp/unreadable.obj" && chmod 000 "$tmp/unreadable.obj"

expect_error "unknown scene name" "" render no-such-scene --spp 1 --width 8 --height 8
expect_error "missing file" "" render "$tmp/missing.xml" --spp 1
if [[ $(id -u) -ne 0 ]]; then
    expect_error "unreadable file" "" render "$tmp/unreadable.obj" --spp 1
else
    # root reads mode-000 files: a directory is unreadable as a scene for everyone.
    mkdir "$tmp/dir.obj"
    expect_error "unreadable file" "" render "$tmp/dir.obj" --spp 1
fi
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n' >"$tmp/huge.ply"
expect_error "PLY declaring 10^9 vertices" "" render "$tmp/huge.ply" --spp 1
printf 'ply\nformat ascii 9.0\n' >"$tmp/bad.ply"
expect_error "PLY with a bad format line" "" info "$tmp/bad.ply"
expect_error "--spp 0" "" render cornell --spp 0 --width 8 --height 8
expect_error "impossible --device index" "" render cornell --spp 1 --device 99
expect_error "impossible --device name" "" render cornell --spp 1 --device no-such-device-xyz
expect_error "--paths too large" "" render cornell --spp 1 --width 8 --height 8 --paths 100000000000
expect_error "unknown output format" "" render cornell --spp 1 --width 8 --height 8 --out "$tmp/x.nosuchformat"
expect_error "unwritable output" "" render cornell --spp 1 --width 8 --height 8 --out /nonexistent-dir/x.exr
expect_error "--sort with the megakernel" "" render cornell --spp 1 --width 8 --height 8 --pipeline megakernel --sort type
expect_error "megakernel --paths too large" "" render cornell --spp 1 --width 8 --height 8 --pipeline megakernel --paths 100000000000
expect_error "bench convergence: unknown configuration" "" bench convergence --configs no-such \
    --out "$tmp/conv"
expect_error "bench convergence: unknown scene" "" bench convergence --scenes no-such-scene \
    --out "$tmp/conv"
expect_error "bench convergence: --max-spp below --min-spp" "" bench convergence --min-spp 4 \
    --max-spp 2 --out "$tmp/conv"
exit $fail
