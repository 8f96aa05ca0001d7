#!/usr/bin/env bash
# Memory safety under Oclgrind (an OpenCL device simulator with data-race, uninitialized-value
# and API checks): tiny renders (the built-in scenes, scenes/, the megakernel and every hard
# case of scenes/hard/) and the BVH test's kernels. Oclgrind is also a second OpenCL
# implementation, so code that works only on PoCL fails here. Any report fails the test.
# Usage: oclgrind_check.sh oclgrind tide tide_tests workdir
set -u
oclgrind=$1 tide=$2 tests=$3 work=$4/oclgrind
mkdir -p "$work"
rm -f "$work"/*.log
checks=(--data-races --uninitialized --check-api)
# Oclgrind 21.10 (LLVM 13) cannot run the llvm.experimental.noalias.scope.decl intrinsic that
# optimized inlining of by-value struct parameters produces: it checks unoptimized code.
export OCLGRIND_BUILD_OPTIONS=-cl-opt-disable
# A fresh kernel cache: programs are built (and checked) from source, and the option above,
# which the cache key does not see, never reaches a user's cache.
export TIDE_CACHE_DIR=$work/tide-cache
rm -rf "$TIDE_CACHE_DIR"
fail=0

run() {  # name, then the command
    local name=$1
    shift
    local log="$work/$name.log"
    "$oclgrind" "${checks[@]}" --log "$log" "$@" >"$work/$name.out" 2>&1
    local rc=$?
    if [[ $rc -ne 0 ]]; then
        echo "FAIL $name: exit code $rc under oclgrind"
        tail -20 "$work/$name.out"
        fail=1
    elif [[ -s $log ]]; then
        echo "FAIL $name: oclgrind reported:"
        head -50 "$log"
        fail=1
    else
        echo "ok   $name"
    fi
}

run render "$tide" render cornell --width 16 --height 16 --spp 1 --quiet --sort material --out "$work/tiny.exr"
# Analytic spheres seen from inside and outside, every shade kernel (and the sort by type).
run furnace "$tide" render furnace --width 8 --height 8 --spp 1 --quiet --out "$work/furnace.exr"
# Generic kernels (every feature, zero vertex normals and uvs) with the sort by type.
run generic "$tide" render cornell --width 8 --height 8 --spp 1 --quiet --kernels generic \
    --sort type --out "$work/generic.exr"
run gallery "$tide" render gallery --width 16 --height 8 --spp 1 --quiet --out "$work/gallery.exr"
# The megakernel (every BRDF type in one kernel), waves of 64 paths.
run megakernel "$tide" render gallery --width 16 --height 8 --spp 1 --quiet --pipeline megakernel \
    --paths 64 --out "$work/megakernel.exr"
# Textures, a point light, an environment map with its sampling tables (oclgrind_check.sh is
# in tests/, the scenes in ../scenes).
scenes=$(dirname "$0")/../scenes
run textured "$tide" render "$scenes/textured.xml" --width 8 --height 8 --spp 1 --quiet \
    --out "$work/textured.exr"
run env-lit "$tide" render "$scenes/env-lit.xml" --width 8 --height 8 --spp 1 --quiet \
    --out "$work/env-lit.exr"
# Mitsuba's instances: the two-level BVH (the group's tree entered from the top-level one).
run instances "$tide" render "$(dirname "$0")/mitsuba/scenes/instances.xml" --width 8 --height 8 \
    --spp 1 --paths 16 --quiet --out "$work/instances.exr"
# Every hard case of scenes/hard/ (issue 8), tiny: 4 x 4 pixels, 2 samples, depth 4, and a pool
# of 16 paths (--paths: the default pool makes Oclgrind interpret thousands of idle
# work-items per launch). About 1 s each; the tiny light again with the firefly clamp.
for scene in "$scenes"/hard/*.xml; do
    name=$(basename "$scene" .xml)
    [[ $name == nan-vertex ]] && continue  # rejected at load (tests/hard_test.cpp)
    run "hard-$name" "$tide" render "$scene" --width 4 --height 4 --spp 2 --max-depth 4 \
        --paths 16 --quiet --out "$work/hard-$name.exr"
done
run hard-tiny-light-clamp "$tide" render "$scenes/hard/tiny-light.xml" --width 4 --height 4 \
    --spp 2 --max-depth 4 --paths 16 --clamp 1 --quiet --out "$work/hard-tiny-light-clamp.exr"
# The double-precision kernels (--precision double) on two hard cases, tiny as above (the
# furnace in double, every shade kernel, took 3 minutes here: left out).
for name in cornell-ref glass-tir; do
    run "hard-$name-double" "$tide" render "$scenes/hard/$name.xml" --width 4 --height 4 \
        --spp 2 --max-depth 4 --paths 16 --precision double --quiet \
        --out "$work/hard-$name-double.exr"
done
TIDE_TEST_SMALL=1 run bvh "$tests" --gtest_filter='BvhDevice.*'
exit $fail
