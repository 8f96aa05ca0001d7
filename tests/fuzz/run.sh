#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang++ and runs each for a bounded time from
# a seed corpus of the repository's scenes. Fails on any finding: a crash, an ASan or UBSan
# report, a leak, an input running past -timeout, or memory past -rss_limit_mb.
# Usage: run.sh SOURCE_DIR BUILD_DIR [SECONDS_PER_TARGET (20)]
set -euo pipefail
src=$1
build=$2
seconds=${3:-20}
cxx=${TIDE_FUZZ_CXX:-$(command -v clang++-14 || command -v clang++ || true)}
if [[ -z $cxx ]]; then
    echo "fuzz: no clang++ (scripts/install-deps.sh --test installs clang-14 and libclang-rt-14-dev)"
    exit 1
fi
mkdir -p "$build"
cmake -S "$src/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$build/configure.log" ||
    { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j 2 >"$build/build.log" 2>&1 || { tail -50 "$build/build.log"; exit 1; }

# A fresh corpus each run, so that every run starts from the same seeds (with -seed=1).
work=$build/run
rm -rf "$work"
mkdir -p "$work/xml" "$work/obj" "$work/ply" "$work/serialized" "$work/artifacts"
cp "$src"/scenes/*.xml "$src"/tests/fuzz/seeds/*.xml "$work/xml/"
cp "$src"/scenes/*.obj "$src"/scenes/*/*.obj "$work/obj/"
{   # obj-demo with its MTL file after the "#fuzz-mtl" line (see fuzz_obj.cpp)
    echo "mtllib fuzz.mtl"
    grep -v '^mtllib' "$src/scenes/obj-demo.obj"
    echo "#fuzz-mtl"
    cat "$src/scenes/obj-demo.mtl"
} >"$work/obj/obj-demo-with-mtl.obj"
cp "$src"/scenes/*.ply "$src"/tests/fuzz/seeds/*.ply "$work/ply/"
cp "$src"/tests/mitsuba/scenes/assets/*.serialized "$work/serialized/"

# The targets' scratch files (fuzz_util.h) stay in the build tree, even after a crash.
mkdir -p "$work/tmp"
export TMPDIR=$work/tmp
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$src/tests/fuzz/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
fail=0
for reader in xml obj ply serialized; do
    log=$work/$reader.log
    set +e
    # The readers' warnings on stderr are dropped from the log; sanitizer reports are kept.
    (cd "$work" && "$build/fuzz_$reader" -seed=1 -max_total_time="$seconds" -rss_limit_mb=2048 \
        -timeout=10 -print_final_stats=1 -artifact_prefix="$work/artifacts/$reader-" \
        "$work/$reader") 2>&1 | grep -a -v '^tide: warning:' >"$log"
    rc=${PIPESTATUS[0]}
    set -e
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    corpus=$(find "$work/$reader" -type f | wc -l)
    if [[ $rc -ne 0 ]]; then
        echo "FAIL fuzz_$reader: exit code $rc after ${execs:-?} executions; its report:"
        grep -v '^#[0-9]' "$log" | tail -60
        ls "$work/artifacts/" 2>/dev/null | sed "s|^|  artifact: $work/artifacts/|"
        fail=1
    else
        echo "ok   fuzz_$reader: $execs executions in $seconds s, corpus $corpus inputs"
    fi
done
exit $fail
