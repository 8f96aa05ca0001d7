#!/usr/bin/env python3
"""Smoke test of `tide bench throughput`: tiny batches on the Cornell box. Asserts the table
has its three rows (primary and diffuse extend, shadow connect), that no hit differs from
Embree's on the checked rays, that the counters counted, that the profiled render printed its
bounces, and that the JSON holds the printed figures. Timings are never asserted. Usage: smoke_test.py TIDE WORKDIR"""
import json
import os
import subprocess
import sys

tide, work = sys.argv[1], sys.argv[2]
os.makedirs(work, exist_ok=True)
out_json = os.path.join(work, "throughput.json")
rays = 8192
cmd = [tide, "bench", "throughput", "--scenes", "cornell", "--rays", str(rays), "--repeats",
       "2", "--min-time", "0.01", "--check", str(rays), "--render-size", "16", "--render-spp",
       "1", "--pipeline-spp", "2", "--json", out_json]
run = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
print(run.stdout, run.stderr)
assert run.returncode == 0, f"exit status {run.returncode}"

rows = {}
for line in run.stdout.splitlines():
    f = line.split()
    if len(f) > 2 and f[0] in ("primary", "diffuse", "shadow") and f[2] == str(rays):
        rows[f[0]] = f
assert sorted(rows) == ["diffuse", "primary", "shadow"], f"rows found: {sorted(rows)}"
assert rows["primary"][1] == "extend" and rows["shadow"][1] == "connect"

doc = json.load(open(out_json))
(scene,) = doc["scenes"]
assert scene["scene"] == "cornell" and scene["triangles"] == 32
for b in scene["batches"]:
    f = rows[b["batch"]]
    # ... | mismatch cl native "of" N at the end of the row
    assert f[-4:-2] == ["0", "0"] and f[-1] == str(rays), f"mismatches against Embree: {f}"
    assert b["mismatches"] == {"opencl": 0, "native": 0} and b["checked_rays"] == rays
    assert b["node_visits_per_ray"] >= 1.0 and b["tri_tests_per_ray"] > 0.0
    printed = [x.split("/") for x in f[4:8]]  # median/best Mrays/s per tracer
    for (median, best), name in zip(printed, ["opencl", "native", "embree1", "embree1M"]):
        t = b["mrays_per_s"][name]
        assert len(t["repeat_ms"]) == 2
        assert f"{t['median_mrays_per_s']:.2f}" == median and f"{t['best_mrays_per_s']:.2f}" == best
    for k in ("opencl/native", "opencl/embree1", "opencl/embree1M"):
        assert b["ratios_of_median"][k] > 0.0
assert "render profile: cornell 16x16, 1 spp" in run.stdout
prof = scene["render_profile"]
assert prof["bounces"][0]["extended"] == 256 and prof["bounces"][0]["occupancy"] == 1.0
assert prof["mitems_per_s"]["extend"] > 0.0 and prof["mitems_per_s"]["connect"] > 0.0

# Wavefront against megakernel: the per-scene row and the summary row, as in the JSON.
pipes = [l.split() for l in run.stdout.splitlines() if l.startswith(("pipelines ", "summary "))]
(row,) = [f for f in pipes if f[0] == "pipelines" and f[1] == "cornell"]
(summary,) = [f for f in pipes if f[0] == "summary" and f[1] == "cornell"]
pj = scene["pipelines"]
assert pj["size"] == 16 and pj["spp"] == 2 and pj["samples_per_pass"] == 512, pj
assert pj["brdf_types"] == 1 and summary[2] == "1"
for i, name in enumerate(["wavefront", "megakernel"]):
    t = pj[name]
    assert len(t["repeat_ms"]) == 2 and t["median_msamples_per_s"] > 0.0
    assert row[2 + i] == f"{t['median_msamples_per_s']:.3f}", (row, t)
    assert summary[3 + i] == f"{t['median_msamples_per_s']:.3f}/{t['best_msamples_per_s']:.3f}"
assert row[-1] == summary[-1] == f"{pj['wavefront/megakernel']:.2f}", (row, summary)
print("smoke test passed")
