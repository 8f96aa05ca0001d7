#!/usr/bin/env bash
# scripts/bundle.sh and scripts/device-check.sh on this machine (docs/gpu.md): makes a bundle of
# TIDE with small references (32x32, 64 spp) and the fastest xz preset, checked against the real
# 60 MiB limit; copies it to another temporary folder and runs it there with an empty
# environment (no library path beyond the bundle's), with the host's glibc and with the
# bundle's copy; then runs device-check.sh on it with a short bench. Without a GPU platform
# device-check must exit 3 and say so, with every check passed on PoCL (0 on a GPU machine);
# the PoCL render of the same command must be bitwise the bundle's, and the statistical test
# must pass.
# Usage: bundle_check.sh TIDE ROOT
set -u
tide=$(realpath "$1")
root=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
has() {  # pattern, file, what it shows
    if grep -q -- "$1" "$2"; then ok "$3"; else bad "$3: no line matching '$1' in $(basename "$2")"; fi
}
for t in readelf nm strip gcc xz oiiotool; do
    command -v "$t" >/dev/null || { echo "skipped: $t is not installed (scripts/install-deps.sh --test)"; exit 77; }
done
clean=(env -i PATH=/usr/bin:/bin HOME="${HOME:-$tmp}" LD_LIBRARY_PATH= TIDE_BUNDLE_TMP="$tmp/unpacked")
[[ -n ${TIDE_CACHE_DIR:-} ]] && clean+=(TIDE_CACHE_DIR="$TIDE_CACHE_DIR")
[[ -n ${POCL_CACHE_DIR:-} ]] && clean+=(POCL_CACHE_DIR="$POCL_CACHE_DIR")

if "$root/scripts/bundle.sh" "$tmp/made" --tide "$tide" --ref-size 32 --ref-spp 64 --xz-level 0 \
    >"$tmp/bundle.log" 2>&1; then
    ok "bundle.sh: $(grep -o 'wrote .*' "$tmp/bundle.log" | head -1)"
else
    bad "bundle.sh failed:"; cat "$tmp/bundle.log"; exit 1
fi
has '^size: .*limit 60 MiB' "$tmp/made/MANIFEST" "MANIFEST records the size against the 60 MiB limit"

mkdir "$tmp/elsewhere"
cp -a "$tmp/made" "$tmp/elsewhere/b"
rm -rf "$tmp/made"
b=$tmp/elsewhere/b
if out=$("${clean[@]}" "$b/tide" info 2>&1) && grep -q '^scene cornell' <<<"$out"; then
    ok "the copied bundle runs with an empty environment (tide info)"
else
    bad "tide info from the copied bundle: $out"
fi
if out=$("${clean[@]}" TIDE_BUNDLE_GLIBC=bundled "$b/tide" devices 2>&1) && grep -q '^platform: ' <<<"$out"; then
    ok "the bundle's own glibc runs it too (tide devices)"
else
    bad "tide devices through the bundle's glibc: $out"
fi

rc=0
"${clean[@]}" "$b/device-check.sh" \
    --bench-args "--scenes cornell --rays 4096 --repeats 1 --check 1000 --render-spp 1 --render-size 16 --pipeline-spp 0" \
    >"$tmp/check.log" 2>&1 || rc=$?
sed 's/^/    /' "$tmp/check.log" | grep -vE '^    +\| +[0-9]+ +[0-9]'
case $rc in
    0) ok "device-check passed on a GPU" ;;
    3) has 'NO GPU PLATFORM FOUND' "$tmp/check.log" "device-check: exit 3, no GPU platform here, and it says so" ;;
    *) bad "device-check exited $rc" ;;
esac
if ((rc == 3)); then  # on PoCL, the same command gives the same bits
    has 'bitwise against PoCL: yes' "$tmp/check.log" "the render is bitwise the bundle's PoCL render"
fi
has 'statistical against PoCL: PASS' "$tmp/check.log" "the statistical comparison passed"
has 'bench: exit 0' "$tmp/check.log" "the bench ran to the end"
exit $fail
