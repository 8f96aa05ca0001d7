#!/usr/bin/env bash
# tide batch: two good jobs and one bad (an unknown scene) spread over all devices. The bad job
# fails alone: the good ones write their images (bitwise those of the same tide render
# command), the summary table and the JSON report list all three, and the exit status is 1.
# A job with a bad option fails with tide render's own message. Usage: cli_batch.sh path/to/tide
set -u
source "$(dirname "$0")/cli_lib.sh"
cd "$tmp" || exit 1
cat >jobs.json <<'JSON'
{"jobs": [
  {"name": "box", "scene": "cornell", "spp": 8, "out": ["out/box.exr", "out/box.png"],
   "options": {"width": 32, "height": 24, "max-depth": 3, "seed": 5}},
  {"name": "missing", "scene": "no-such-scene.xml", "spp": 4, "out": "out/missing.exr"},
  {"name": "depth0", "scene": "cornell", "options": {"max-depth": 0}, "out": "out/depth0.exr"},
  {"name": "part", "scene": "cornell", "samples": "2:6",
   "options": {"width": 16, "height": 16, "max-depth": 3, "quiet": true}, "out": "out/part.exr"}
]}
JSON
mkdir out
"$tide" batch jobs.json --devices all --report report.json >batch.log 2>&1
rc=$?
cat batch.log
[[ $rc -eq 1 ]] || { echo "FAIL: exit code $rc (want 1: one job failed)"; fail=1; }
python3 - report.json <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
status = {j["name"]: j["status"] for j in r["jobs"]}
want = {"box": "ok", "missing": "failed", "depth0": "failed", "part": "ok"}
assert status == want, f"statuses {status}, want {want}"
assert r["failed"] == 2 and r["total"] == 4, r
missing = next(j for j in r["jobs"] if j["name"] == "missing")
assert "no-such-scene.xml" in missing["error"], missing["error"]
depth0 = next(j for j in r["jobs"] if j["name"] == "depth0")
assert depth0["error"] == ("--max-depth must be a whole number from 1 to 2147483647 or -1 "
                           "(unlimited), got 0"), depth0["error"]
box = next(j for j in r["jobs"] if j["name"] == "box")
assert abs(box["spp"] - 8) < 1e-9 and box["mean"] > 0, box
print("ok   report:", status)
PY
grep -q "^missing  *failed" batch.log || { echo "FAIL: no summary row for the failed job"; fail=1; }
[[ -f out/box.png ]] || { echo "FAIL: out/box.png not written"; fail=1; }
"$tide" render cornell --spp 8 --width 32 --height 24 --max-depth 3 --seed 5 --quiet --out box.exr
"$tide" compare --exact -q out/box.exr box.exr ||
    { echo "FAIL: the batch job differs from tide render"; fail=1; }
"$tide" render cornell --samples 2:6 --width 16 --height 16 --max-depth 3 --quiet --out part.exr
"$tide" compare --exact -q out/part.exr part.exr ||
    { echo "FAIL: the sample-range job differs from tide render"; fail=1; }
echo '[{"scene": "cornell", "colour": "red"}]' >bad-key.json
"$tide" batch bad-key.json -q
[[ $? -eq 1 ]] || { echo "FAIL: a job with an unknown key should fail"; fail=1; }
echo '{"jobs": [' >broken.json
"$tide" batch broken.json -q 2>err
[[ $? -eq 1 ]] && grep -q "broken.json" err || { echo "FAIL: a broken jobs file"; fail=1; }
[[ $fail -eq 0 ]] && echo "ok   batch"
exit $fail
