#!/usr/bin/env python3
"""Smoke test of `tide bench peers` at tiny settings. Usage: smoke_test.py TIDE WORKDIR.

The Python that runs Mitsuba is $TIDE_PEERS_PYTHON, else python3. Always: with a Python that
does not exist, the bench is skipped with its message and exit status 0. Where that Python
cannot import mitsuba, the same holds for it. Where it can: on the Cornell box and the gallery
(which Mitsuba refuses: it has no Blinn-Phong BSDF), the table has a row per renderer with
positive figures, the gallery is skipped with Mitsuba's reason, the JSON holds the printed
figures and ratios, and a rerun takes both high-spp images from the cache. Bad options get an
error and a non-zero exit status. Timings are never asserted."""
import json
import os
import subprocess
import sys

tide, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
python = os.environ.get("TIDE_PEERS_PYTHON") or "python3"
cornell = os.path.join(root, "scenes", "cornell-box.xml")
gallery = os.path.join(root, "scenes", "gallery.xml")


def bench(*args):
    cmd = [tide, "bench", "peers", "--width", "16", "--spp", "2", "--max-depth", "3",
           "--repeats", "2", "--ref-spp", "8", "--tide-ref-spp", "8"] + list(args)
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=280)
    print(" ".join(cmd), "\n", run.stdout, run.stderr)
    assert run.returncode == 0, f"exit status {run.returncode}"
    return run.stdout


def skip_message(py):
    return f"skipped: Mitsuba 3 not importable by {py} (pip install mitsuba)"


for bad, message in ((["--width", "0"], "--width must be a whole number from 1 to 8192, got 0"),
                     (["--scenes", os.path.join(work, "none.xml")], "no scene file"),
                     (["--variants", "cuda_ad_rgb"], "unknown variant 'cuda_ad_rgb'"),
                     (["--ref-spp", "1"], "--ref-spp must be a whole number from 2 to 1048576, got 1")):
    run = subprocess.run([tide, "bench", "peers"] + bad, capture_output=True, text=True, timeout=60)
    assert run.returncode != 0 and message in run.stderr, (bad, run.returncode, run.stderr)

missing = os.path.join(work, "no-such-python")
out = bench("--python", missing, "--scenes", cornell)
assert skip_message(missing) in out, "no skip message for a missing Python"

importable = subprocess.run([python, "-c", "import mitsuba"], capture_output=True).returncode == 0
if not importable:
    out = bench("--python", python, "--scenes", cornell)
    assert skip_message(python) in out, "no skip message"
    print(f"smoke test passed (Mitsuba not importable by {python}: skip path only)")
    sys.exit(0)

out_json = os.path.join(work, "peers.json")
out = bench("--python", python, "--scenes", f"{cornell},{gallery}", "--json", out_json)
rows = {}
for line in out.splitlines():
    f = line.split()
    if len(f) == 9 and f[0] == "cornell-box" and f[1] in ("tide", "llvm_ad_rgb", "scalar_rgb"):
        rows[f[1]] = f
assert sorted(rows) == ["llvm_ad_rgb", "scalar_rgb", "tide"], f"rows found: {sorted(rows)}"
assert "gallery      skipped: Mitsuba refuses" in out and "blinnphong" in out, "gallery not skipped"
for name in ("tide/llvm_ad_rgb", "tide/scalar_rgb"):
    assert f"cornell-box  ratio {name}" in out, f"no ratio line {name}"

doc = json.load(open(out_json))
assert doc["bench"] == "peers" and doc["settings"]["spp"] == 2
cb, gal = doc["scenes"]
assert "blinnphong" in gal["skipped"]
assert cb["width"] == 16 and cb["height"] == 16
assert cb["reference"]["renderer"] == "llvm_ad_rgb" and cb["reference"]["spp"] == 8
assert cb["reference"]["var_of_mean"] > 0 and cb["tide_high_spp"]["spp"] == 8
assert cb["bias"]["mse"] > 0
for r in cb["renderers"]:
    f = rows[r["renderer"]]
    assert r["ok"] and len(r["seconds"]) == 2 and len(r["mse"]) == 2
    assert r["samples_per_s"] > 0 and r["mean_mse"] > 0 and r["efficiency"] > 0
    # renderer, load s, first s, render s, samples/s, MSE, relMSE, 1/(MSE s) as printed
    assert f[5] == f"{r['samples_per_s']:.4g}" and f[6] == f"{r['mean_mse']:.4g}", f
    assert f[8] == f"{r['efficiency']:.4g}", f
for name, ratio in cb["ratios"].items():
    other = next(r for r in cb["renderers"] if "tide/" + r["renderer"] == name)
    tide_row = cb["renderers"][0]
    assert tide_row["renderer"] == "tide"
    want = tide_row["samples_per_s"] / other["samples_per_s"]
    assert abs(ratio["samples_per_s"] - want) <= 1e-9 * want, (name, ratio)

out = bench("--python", python, "--scenes", cornell, "--variants", "scalar_rgb")
assert "reference llvm_ad_rgb 8 spp (cached" in out and "tide 8 spp (cached" in out, "no cache hit"
print("smoke test passed")
