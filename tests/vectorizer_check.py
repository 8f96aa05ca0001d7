#!/usr/bin/env python3
"""Fails when PoCL reports a stage kernel not vectorized (POCL_VECTORIZER_REMARKS=1, empty
PoCL and Tide kernel caches), except the kernels listed in EXCEPTIONS below, the one place
that names them, each with the reason measured here (PoCL 3.1, LLVM 15, skylake-avx512).
Renders: the Cornell box, the gallery (every BRDF type, sorted by material so the sort
kernels are compiled; its anisotropic Beckmann aluminium keeps rough_conductor scalar), the
Veach scene (GGX plates, sphere lights, a constant environment), the textured scene (bitmap
and checkerboard, point light), the environment-map scene, the Cornell box with contribution
picking (a listed exception) and with spherical triangle sampling, and the Cornell box and the
gallery with --sampler sobol.
The exceptions hold for the CPU target they were measured on, an AVX-512 one (PoCL's device
name carries it: pthread-skylake-avx512-...). On another target (a CPU without AVX-512, which
PoCL 3.1 compiles for as haswell) most shade kernels stay scalar (docs/pocl.md); there the check
asserts only that `generate` vectorizes, in the runs of GENERATE_RUNS (independent and Sobol
samples: the two samplers of generate), and reports the other kernels of those runs.
Usage: vectorizer_check.py path/to/tide workdir"""
import importlib.util
import os
import pathlib
import re
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("vr", ROOT / "scripts" / "vectorizer-report.py")
vr = importlib.util.module_from_spec(spec)
spec.loader.exec_module(vr)

RUNS = {
    "cornell": ["cornell"],
    "gallery": ["gallery", "--sort", "material"],
    "veach": [str(ROOT / "scenes" / "veach-mis.xml")],
    "textured": [str(ROOT / "scenes" / "textured.xml")],
    "env-lit": [str(ROOT / "scenes" / "env-lit.xml")],
    "cornell-contribution": ["cornell", "--light-pick", "contribution"],
    "cornell-spherical": ["cornell", "--triangle-sampling", "spherical"],
    "cornell-sobol": ["cornell", "--sampler", "sobol"],
    "gallery-sobol": ["gallery", "--sort", "material", "--sampler", "sobol"],
}
ALL = set(RUNS)
GENERATE_RUNS = ("cornell", "cornell-sobol")
TRAVERSAL = "BVH traversal, a data-dependent while loop: 'loop control flow is not understood'"
CONTRIBUTION = ("--light-pick contribution loops over the lights (light_weight_sum, "
                "light_pick_weighted): 'call instruction cannot be vectorized', 'instruction "
                "cannot be vectorized'")
BECKMANN = ("Beckmann visible-normal sampling (a scene with a Beckmann material, "
            "TIDE_BECKMANN): the Newton iteration of beckmann_visible_slopes is a "
            "data-dependent loop, 'could not determine number of loop iterations'")
HOST_DEPENDENT = ("scalar on some AVX-512 hosts of the same target name only (docs/pocl.md, "
                  "Vectorization): 'could not determine number of loop iterations', "
                  "'instruction return type cannot be vectorized' (for rough_conductor, SLP "
                  "packing in mf_g2, since undone: kept until other hosts confirm it)")
# kernel: (runs where it may stay scalar, why)
EXCEPTIONS = {
    "extend": (ALL, TRAVERSAL),
    "connect": (ALL, TRAVERSAL),
    "accumulate": (ALL, "the loop over a pixel's samples (a data-dependent trip count) with "
                   "the NaN and clamp counts: 'could not determine number of loop iterations', "
                   "'value that could not be identified as reduction is used outside the loop'"),
    "sort_count": (ALL, "serial per block by design (a stable sort without atomics): the "
                   "histogram update through computed addresses, 'unsafe dependent memory "
                   "operations'"),
    "sort_scan": (ALL, "serial prefix sum of one key's row per work-item"),
    "sort_scatter": (ALL, "serial per block by design, as sort_count"),
    "shade_lambert": ({"cornell-contribution"}, CONTRIBUTION),
    "shade_rough_conductor": (ALL, BECKMANN + "; elsewhere " + HOST_DEPENDENT),
    "shade_rough_plastic": (ALL, HOST_DEPENDENT),
}



def device_name(tide, work):
    """PoCL's device as tide render names it: 'tide 0.1.0: cornell on DEVICE (PLATFORM)'."""
    work.mkdir(parents=True, exist_ok=True)
    p = subprocess.run([tide, "render", "cornell", "--spp", "1", "--width", "2", "--height", "2",
                        "--out", str(work / "probe.exr")], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    m = re.search(r": cornell on (.*) \(", p.stdout)
    return m.group(1) if m else ""


def main():
    tide, work = sys.argv[1], pathlib.Path(sys.argv[2]) / "vectorizer"
    device = device_name(tide, work)
    measured = "avx512" in device
    print(f"device: {device or '?'}: " + ("the exceptions' target" if measured else
          "not the exceptions' AVX-512 target: only generate must vectorize"))
    failures = []
    for name, args in RUNS.items():
        if not measured and name not in GENERATE_RUNS:
            continue
        cache = work / name
        shutil.rmtree(cache, ignore_errors=True)
        env = dict(os.environ, POCL_VECTORIZER_REMARKS="1", POCL_CACHE_DIR=str(cache / "pocl"),
                   TIDE_CACHE_DIR=str(cache / "tide"))
        cmd = [tide, "render", *args, "--spp", "1", "--width", "16", "--height", "8", "--quiet"]
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           text=True)
        if p.returncode != 0:
            failures.append(f"{name}: {' '.join(cmd)} exited {p.returncode}\n{p.stdout[-2000:]}")
            continue
        kernels = vr.report(p.stdout)
        if "generate" not in kernels:
            failures.append(f"{name}: no vectorizer remarks (were the caches empty?)")
            continue
        for kernel, remarks in kernels.items():
            runs, why = EXCEPTIONS.get(kernel, (set(), ""))
            ok = vr.vectorized(remarks)
            if not measured and kernel != "generate":
                print(f"     {name}: {kernel} {'vectorized' if ok else 'scalar'} (not checked here)")
                continue
            if ok and name in runs:
                print(f"note {name}: {kernel} vectorized; its exception may go ({why})")
            elif not ok and name not in runs:
                reasons = "; ".join(sorted(set(r for r in remarks if "vectorized" in r)))
                failures.append(f"{name}: {kernel} not vectorized: {reasons}")
            else:
                print(f"ok   {name}: {kernel} {'vectorized' if ok else 'scalar: ' + why}")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
