#!/usr/bin/env bash
# Bad input to `tide render` (and to `tide bench`, `tide compare`) gives a one-line error on
# stderr and a non-zero exit, never a crash. A numeric option out of its range says what it
# accepts and what it got (host/app/option_values.h), exit status 2; `tide` alone lists the
# subcommands. Usage: cli_bad_input.sh path/to/tide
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
expect_error "--spp 0" "^tide: error: --spp must be a whole number from 1 to 4294967295, got 0$" \
    render cornell --spp 0 --width 8 --height 8
expect_error "impossible --device index" "" render cornell --spp 1 --device 99
expect_error "impossible --device name" "" render cornell --spp 1 --device no-such-device-xyz
expect_error "--paths too large" "^tide: error: --paths 4000000000 needs .* of device memory" \
    render cornell --spp 1 --width 8 --height 8 --paths 4000000000
# Mitsuba's aov integrator: an unknown AOV type names the element's line and Tide's types.
printf '<scene version="3.0.0">\n<integrator type="aov">\n<string name="aovs" value="d:depth,n:normals"/>\n</integrator>\n<shape type="sphere"/>\n</scene>\n' >"$tmp/aov.xml"
expect_error "unknown aov type" "aov.xml:3: <string>: aovs: unknown AOV type 'normals' \(Tide writes: albedo, depth, position, uv, geo_normal, sh_normal, dp_du, dp_dv, duv_dx, duv_dy, shape_index, prim_index\)$" \
    render "$tmp/aov.xml" --spp 1 --width 8 --height 8
expect_error "unknown output format" "" render cornell --spp 1 --width 8 --height 8 --out "$tmp/x.nosuchformat"
expect_error "unwritable output" "" render cornell --spp 1 --width 8 --height 8 --out /nonexistent-dir/x.exr
# A rough dielectric takes light through its back, which picking by contribution never picks.
expect_error "--light-pick contribution with rough glass" \
    "^tide: error: --light-pick contribution does not support a rough dielectric" \
    render "$(dirname "$0")/../scenes/hard/roughglass-furnace.xml" --spp 1 --width 8 --height 8 \
    --light-pick contribution
expect_error "--sort with the megakernel" "" render cornell --spp 1 --width 8 --height 8 --pipeline megakernel --sort type
expect_error "megakernel --paths too large" "^tide: error: --paths 4000000000 needs " \
    render cornell --spp 1 --width 8 --height 8 --pipeline megakernel --paths 4000000000
expect_error "bench convergence: unknown configuration" "" bench convergence --configs no-such \
    --out "$tmp/conv"
expect_error "bench convergence: unknown scene" "" bench convergence --scenes no-such-scene \
    --out "$tmp/conv"
expect_error "bench convergence: --max-spp below --min-spp" \
    "^tide: error: --max-spp must be at least --min-spp \(4\), got 2$" \
    bench convergence --min-spp 4 --max-spp 2 --out "$tmp/conv"

# Numeric options: what they accept and what they got, before anything loads.
# The option, its value, the pattern of what it accepts, then tide's arguments before the option.
range_error() {
    local flag=$1 value=$2 pattern=$3
    shift 3
    expect_error "$* $flag $value" "^tide: error: $flag must be $pattern, got $value\$" \
        "$@" "$flag" "$value"
}
range_error --width 0 "a whole number from 1 to 16384" render cornell
range_error --width 99999 "a whole number from 1 to 16384" render cornell
range_error --height -5 "a whole number from 1 to 16384" render cornell
range_error --spp -3 "a whole number from 1 to 4294967295" render cornell
range_error --spp abc "a whole number from 1 to 4294967295" render cornell
range_error --spp 1e3 "a whole number from 1 to 4294967295" render cornell
range_error --spp 4294967296 "a whole number from 1 to 4294967295" render cornell
range_error --time-limit -1 "a number of seconds >= 0" render cornell
range_error --time-limit abc "a number of seconds >= 0" render cornell
range_error --checkpoint 0 "a number of seconds > 0" render cornell
range_error --max-depth 0 "a whole number from 1 to 2147483647 or -1 \(unlimited\)" render cornell
range_error --seed -1 "a whole number from 0 to 4294967295" render cornell
range_error --paths 100000000000 "a whole number from 1 to 4294967295" render cornell
range_error --memory 0 "a number of MiB > 0 and <= 1073741824" render cornell
range_error --clamp 0 "a number > 0 or inf \(no clamp\)" render cornell
range_error --failpercent 101 "a number from 0 to 100" compare a.exr b.exr
range_error --fail -1 "a number >= 0" compare a.exr b.exr
range_error --hardfail x "a number >= 0 or inf \(never\)" compare a.exr b.exr
range_error --rays 0 "a whole number from 1 to 67108864" bench throughput
range_error --min-time -1 "a number of seconds >= 0" bench throughput
range_error --spp abc "a whole number from 1 to 1048576" bench peers
range_error --width 0 "a whole number from 1 to 16384" bench convergence
range_error --reference-factor 8 "a whole number from 16 to 1024" bench convergence
check "a command-line error exits 2" 2 "$tide" render cornell --width 0
check "compare: a command-line error exits 2 (error, not 1: differ)" 2 \
    "$tide" compare a.exr b.exr --fail x
expect_error "an unknown option" "^tide: error: .*--no-such-option" render --no-such-option

# A command without its subcommand: the usage, each subcommand with its description, then the
# error, on stderr; exit 2.
lists_subcommands() {  # description, the subcommands, then tide's arguments after --
    local what=$1 subs=()
    shift
    while [[ $1 != -- ]]; do subs+=("$1"); shift; done
    shift
    "$tide" "$@" >"$tmp/out" 2>"$tmp/err"
    local rc=$? missing=""
    for c in "${subs[@]}"; do
        grep -Eq "^  $c +[^ ]" "$tmp/err" || missing+=" $c"
    done
    if [[ $rc -ne 2 || -n $missing || -s $tmp/out ]] ||
        ! tail -n 1 "$tmp/err" | grep -q "^tide: error: a subcommand is required"; then
        echo "FAIL $what: exit code $rc (want 2), subcommands missing:${missing:- none}"
        cat "$tmp/out" "$tmp/err"
        fail=1
    else
        echo "ok   $what: ${subs[*]}"
    fi
}
lists_subcommands "tide alone lists the subcommands" \
    render merge compare batch bench info devices --
lists_subcommands "tide bench alone lists its subcommands" throughput peers convergence -- bench
check "tide --help exits 0" 0 "$tide" --help
exit $fail
