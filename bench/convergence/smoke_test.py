#!/usr/bin/env python3
"""Smoke test of `tide bench convergence`: a tiny run (one scene, two configurations, 16x16,
1 to 4 spp, 2 rounds, a fresh reference cache). Asserts the outputs exist (the PNG, unless the
command says no matplotlib was found), the CSV has one row per (configuration, spp), every
configuration's MSE falls from the first to the last spp, the JSON agrees with the CSV,
summary.md ranks both configurations; then that a second run hits the reference cache, and
that changing the scene file's bytes builds a new reference. Timings are never asserted.
Usage: smoke_test.py TIDE WORKDIR SCENE.xml"""
import csv
import json
import os
import shutil
import subprocess
import sys

tide, work, scene_src = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
scene = os.path.join(work, "smoke-scene.xml")
shutil.copy(scene_src, scene)
cache, out = os.path.join(work, "cache"), os.path.join(work, "out")
configs = ["baseline", "sampler=sobol"]
cmd = [tide, "bench", "convergence", "--scenes", scene, "--configs", ",".join(configs),
       "--width", "16", "--height", "16", "--max-spp", "4", "--rounds", "2", "--out", out,
       "--cache", cache]


def run():
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=240)
    print(p.stdout, p.stderr)
    assert p.returncode == 0, f"exit status {p.returncode}"
    return p.stdout


first = run()
assert "reference rendered and stored" in first, "the first run must render the reference"
for f in ["convergence.csv", "convergence.json", "summary.md"]:
    assert os.path.getsize(os.path.join(out, f)) > 0, f"{f} missing or empty"
png = os.path.join(out, "convergence-smoke-scene.png")
if "plots skipped" in first:  # no python3 with matplotlib: said so, and no plot
    assert not os.path.exists(png), "plots skipped, yet a plot was written"
else:
    assert os.path.getsize(png) > 0, "plot missing"

rows = list(csv.DictReader(open(os.path.join(out, "convergence.csv"))))
assert [(r["config"], int(r["spp"])) for r in rows] == [
    (c, s) for c in configs for s in (1, 2, 4)], f"rows: {rows}"
for c in configs:
    mse = [float(r["mse"]) for r in rows if r["config"] == c]
    assert all(m > 0 for m in mse), f"{c}: MSE {mse}"
    assert mse[-1] < mse[0], f"{c}: MSE does not fall from 1 to 4 spp: {mse}"
    for r in rows:
        e = float(r["efficiency"])
        assert abs(e * float(r["mse"]) * float(r["seconds"]) - 1) < 1e-3, r

doc = json.load(open(os.path.join(out, "convergence.json")))
(s,) = doc["scenes"]
assert s["width"] == 16 and s["height"] == 16
assert s["reference"]["spp"] == 64 and not s["reference"]["cached"]
assert 0 < s["reference"]["own_mse"] < min(float(r["mse"]) for r in rows)
assert [c["name"] for c in s["configs"]] == configs
for c in s["configs"]:
    assert [p["spp"] for p in c["points"]] == [1, 2, 4]
summary = open(os.path.join(out, "summary.md")).read()
assert all(f"| {c} |" in summary for c in configs), summary

second = run()
assert "reference cache hit" in second, "the second run must read the cached reference"
assert json.load(open(os.path.join(out, "convergence.json")))["scenes"][0]["reference"]["cached"]

with open(scene, "a") as f:  # another scene file: another key
    f.write("\n<!-- changed -->\n")
third = run()
assert "reference rendered and stored" in third, "a changed scene file must rebuild the reference"
assert len([f for f in os.listdir(cache) if f.endswith(".exr")]) == 2
print("ok")
