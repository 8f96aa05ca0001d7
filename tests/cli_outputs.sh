#!/usr/bin/env bash
# Outputs that cannot be written fail before any work (issue 19): a directory that does not
# exist, one that cannot be written, a path that is a directory, an extension OpenImageIO has
# no writer for; for tide render's --out (also with --checkpoint, which rewrites them), tide
# merge -o, tide compare --diff and every job of tide batch (all named before the first job
# starts; the other jobs still run). Each error names the file and the reason, and no kernel is
# built: the kernel caches, empty before, stay empty, and no build or progress line is printed.
# No timing is asserted. Usage: cli_outputs.sh path/to/tide
set -u
source "$(dirname "$0")/cli_lib.sh"
cd "$tmp" || exit 1
# Caches of this test alone, so that "no kernel was built" can be seen: they stay empty.
export TIDE_CACHE_DIR=$tmp/tide-cache POCL_CACHE_DIR=$tmp/pocl-cache
mkdir "$TIDE_CACHE_DIR" "$POCL_CACHE_DIR" outdir

# After a failed command: nothing built and nothing rendered. The caches to look at follow the
# description (default both; tide batch opens the OpenCL platform, where PoCL may leave a file
# in its cache before any build, so there only Tide's own cache counts).
no_build() {  # description [cache directories]
    local what=$1
    shift
    local caches=("$@")
    [[ ${#caches[@]} -gt 0 ]] || caches=("$TIDE_CACHE_DIR" "$POCL_CACHE_DIR")
    if [[ -n $(find "${caches[@]}" -mindepth 1) ]]; then
        echo "FAIL $what: a kernel cache was written (a kernel was built):"
        ls -AR "${caches[@]}"
        fail=1
    elif grep -Eq "^kernels:|built in [0-9]|^rendered |samples/s, ETA" "$tmp/out" "$tmp/err"; then
        echo "FAIL $what: it printed a build or progress line:"
        cat "$tmp/out" "$tmp/err"
        fail=1
    else
        echo "ok   $what: no kernel built"
    fi
}

long=(render cornell --spp 256)
expect_error "render --out in a missing directory" \
    "/nonexistent-dir/x\.exr: .*no such directory /nonexistent-dir" \
    "${long[@]}" --out /nonexistent-dir/x.exr
no_build "missing directory"
expect_error "render --out with no writer for .bmpx" "x\.bmpx: .*no writer for '\.bmpx'" \
    "${long[@]}" --out "$tmp/x.bmpx"
no_build "unknown extension"
expect_error "render --out that is a directory" "--out $tmp/outdir: .*is a directory" \
    "${long[@]}" --out "$tmp/outdir"
no_build "directory as output"
# Every bad output named in the one error line; the good one is not written.
expect_error "render: each bad --out named" \
    "/nonexistent-dir/a\.exr: .*no such directory.*b\.bmpx: .*no writer" \
    "${long[@]}" --out "$tmp/good.exr" --out /nonexistent-dir/a.exr --out "$tmp/b.bmpx"
[[ ! -e good.exr ]] || { echo "FAIL the good output was written"; fail=1; }
expect_error "render --checkpoint to a missing directory" "/nonexistent-dir/c\.exr: " \
    "${long[@]}" --checkpoint 1 --out /nonexistent-dir/c.exr
no_build "checkpoint target"
if [[ $(id -u) -ne 0 ]]; then  # root writes into mode-555 directories
    mkdir ro && chmod 555 ro
    expect_error "render --out in a read-only directory" "ro/x\.exr: .*[Pp]ermission denied" \
        "${long[@]}" --out "$tmp/ro/x.exr"
    no_build "read-only directory"
    [[ -z $(ls -A ro) ]] || { echo "FAIL files left in ro/"; fail=1; }
fi

# merge and compare check their outputs before they read their inputs (these are no images).
touch a.exr b.exr
expect_error "merge -o in a missing directory" "-o /nonexistent-dir/m\.exr: .*no such directory" \
    merge a.exr b.exr -o /nonexistent-dir/m.exr
expect_error "merge -o with no writer" "m\.bmpx: .*no writer" merge a.exr b.exr -o m.bmpx
expect_error "compare --diff in a missing directory" \
    "--diff /nonexistent-dir/d\.exr: .*no such directory" \
    compare a.exr b.exr --diff /nonexistent-dir/d.exr
check "compare --diff unwritable: exit status 2 (error)" 2 \
    "$tide" compare a.exr b.exr --diff /nonexistent-dir/d.exr

# batch: two bad jobs named before the first job starts; those fail without running.
cat >bad-jobs.json <<'JSON'
{"jobs": [
  {"name": "nodir", "scene": "cornell", "spp": 256, "out": "/nonexistent-dir/x.exr"},
  {"name": "noformat", "scene": "cornell", "spp": 256, "out": ["outdir/ok.exr", "outdir/x.bmpx"]}
]}
JSON
check "batch of bad outputs fails" 1 "$tide" batch bad-jobs.json --report report.json
grep -q "job nodir: --out /nonexistent-dir/x.exr: .*no such directory" err ||
    { echo "FAIL the nodir job is not named on stderr:"; cat err; fail=1; }
grep -q "job noformat: --out .*outdir/x.bmpx: .*no writer" err ||
    { echo "FAIL the noformat job is not named on stderr:"; cat err; fail=1; }
no_build "batch of bad outputs" "$TIDE_CACHE_DIR"
python3 - report.json <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
status = {j["name"]: (j["status"], j["seconds"]) for j in r["jobs"]}
assert status == {"nodir": ("failed", 0), "noformat": ("failed", 0)}, status
print("ok   batch report: both failed, neither ran")
PY
# The checks create and remove the atomic write's temporary file (.NAME.tmpPID.EXT): none is
# left behind, and no good output was written.
left=$(find "$tmp" -name '.*.tmp*' -o -name good.exr -o -name ok.exr)
[[ -z $left ]] || { echo "FAIL the output checks left files: $left"; fail=1; }

# A good job first: the bad ones are named before it has run (stderr is unbuffered, and the
# job's line is flushed when it ends), and it still runs.
cat >mixed-jobs.json <<'JSON'
[{"name": "good", "scene": "cornell", "spp": 1, "out": "outdir/good.exr",
  "options": {"width": 8, "height": 8}},
 {"name": "nodir", "scene": "cornell", "spp": 256, "out": "/nonexistent-dir/x.exr"}]
JSON
"$tide" batch mixed-jobs.json >mixed.log 2>&1
rc=$?
[[ $rc -eq 1 ]] || { echo "FAIL mixed batch: exit code $rc (want 1)"; cat mixed.log; fail=1; }
named=$(grep -n "tide: error: job nodir" mixed.log | cut -d: -f1)
ran=$(grep -n "^\[1/2\] good: ok" mixed.log | cut -d: -f1)
if [[ -z $named || -z $ran || $named -gt $ran || ! -f outdir/good.exr ]]; then
    echo "FAIL mixed batch: the bad job is not named before the good one ran:"
    cat mixed.log
    fail=1
else
    echo "ok   mixed batch: nodir named first (line $named), good ran (line $ran)"
fi
exit $fail
