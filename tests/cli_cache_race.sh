#!/usr/bin/env bash
# Several `tide render` processes starting at once with an empty kernel cache all build, all
# store the same entry (each through its own temporary file and a rename) and all succeed;
# a later run loads the entry, and no temporary file is left behind.
# Usage: cli_cache_race.sh path/to/tide workdir
set -u
tide=$1 dir=$2/cache-race
rm -rf "$dir" && mkdir -p "$dir"
export TIDE_CACHE_DIR=$dir/cache
export TIDE_BINARY_CACHE=on  # on PoCL it is off by default (host/cl/kernel_cache.h)
fail=0
pids=()
for i in 1 2 3 4; do
    "$tide" render cornell --spp 1 --width 16 --height 16 >"$dir/run$i.out" 2>&1 &
    pids+=($!)
done
for i in 1 2 3 4; do
    if ! wait "${pids[$((i - 1))]}"; then
        echo "FAIL run $i:" && cat "$dir/run$i.out"
        fail=1
    fi
done
"$tide" render cornell --spp 1 --width 16 --height 16 >"$dir/after.out" 2>&1 || fail=1
if ! grep -q "kernel cache hit" "$dir/after.out"; then
    echo "FAIL: the run after the race did not hit the cache:" && cat "$dir/after.out"
    fail=1
fi
entries=$(find "$TIDE_CACHE_DIR" -type f | wc -l)
if [[ $entries -ne 1 ]]; then
    echo "FAIL: $entries files in the cache (want 1):" && ls -la "$TIDE_CACHE_DIR"
    fail=1
fi
[[ $fail -eq 0 ]] && echo "ok: 4 concurrent builds, then a cache hit"
exit $fail
