#!/usr/bin/env python3
"""Renders a Tide scene file (Mitsuba 3 XML) with Mitsuba 3 for `tide bench peers`.

    mitsuba_render.py --probe
        prints one JSON line: the Mitsuba and Dr.Jit versions, the variants, the LLVM library
        found for the llvm_* variants.
    mitsuba_render.py SCENE.xml --variant V --width W --height H --spp N --max-depth D
                      --threads T --repeats R --out PREFIX [--seed S]
        loads the scene with the film, sampler and integrator overridden (below), renders it
        once untimed (warm-up: the llvm variants JIT-compile their kernel on the first render),
        then R timed renders with seeds S, S+1, ...; writes PREFIX<r>.exr for each and prints one
        JSON line with the times.
    mitsuba_render.py SCENE.xml ... --serve
        loads and warms up as above, prints the JSON line, then reads lines "SEED OUT.exr" from
        stdin and answers each with a timed render written to OUT.exr and a JSON line
        {"seconds": S}: the bench interleaves renderers render by render this way.
    mitsuba_render.py SCENE.xml ... --passes P --out FILE.exr
        the reference: P renders of N spp (seeds S, S+1, ...) averaged into FILE.exr, with the
        variance of that mean per pixel, averaged over pixels and channels, in the JSON
        (the sample variance across passes over P).

The overrides make Mitsuba render what Tide renders for the same file and options, and
nothing else of the file changes:
- film: width x height, RGB float32; its reconstruction filter as the file says (Mitsuba's
  default, a Gaussian, where it says none, as Tide's), or a box with --box-filter;
- sampler: independent, N samples per pixel;
- integrator: the file's `path` (one with Mitsuba's defaults where it has none), with
  max_depth D where --max-depth is given (> 0).
Dr.Jit's thread pool (the llvm variants' kernels and the scalar variants' image blocks) is set
to T threads before anything runs.
"""
import argparse
import glob
import json
import os
import re
import sys
import time
import xml.etree.ElementTree as ET


def find_libllvm():
    """A libLLVM for Dr.Jit's LLVM backend. Dr.Jit emits llvm.minimum/maximum, which x86 code
    generation learned in LLVM 17, so older ones (Debian 12's default 14 and 15) abort on the
    first kernel. DRJIT_LIBLLVM_PATH wins where set; else the newest libLLVM >= 17 found."""
    if os.environ.get("DRJIT_LIBLLVM_PATH"):
        return os.environ["DRJIT_LIBLLVM_PATH"]
    found = []
    for pattern in ("/usr/lib/x86_64-linux-gnu/libLLVM-*.so*", "/usr/lib/x86_64-linux-gnu/libLLVM.so.*",
                    "/usr/lib/llvm-*/lib/libLLVM*.so*", "/usr/lib64/libLLVM*.so*"):
        for path in glob.glob(pattern):
            m = re.search(r"libLLVM[-.](?:so\.)?(\d+)", os.path.basename(path))
            if m and int(m.group(1)) >= 17:
                found.append((int(m.group(1)), path))
    return max(found)[1] if found else ""


def set_child(parent, tag, name, value):
    """Sets <tag name=NAME value=VALUE/> under parent, replacing one that is there."""
    for c in parent.findall(tag):
        if c.get("name") == name:
            parent.remove(c)
    ET.SubElement(parent, tag, {"name": name, "value": str(value)})


def first_or_new(parent, tag, type_):
    node = parent.find(tag)
    if node is None:
        node = ET.SubElement(parent, tag, {"type": type_})
    return node


def overridden_xml(path, a):
    # Comments dropped first: XML forbids "--" inside them, which Mitsuba's parser (pugixml) and
    # Tide's accept and Python's rejects (scenes/ply-demo.xml has one).
    with open(path, encoding="utf-8") as f:
        text = re.sub(r"<!--.*?-->", "", f.read(), flags=re.S)
    root = ET.fromstring(text)
    if root.tag != "scene":
        raise SystemExit(f"{path}: the root element is <{root.tag}>, not <scene>")
    sensors = root.findall("sensor")
    if len(sensors) != 1:
        raise SystemExit(f"{path}: {len(sensors)} <sensor> elements (the bench overrides the "
                         "film and sampler of exactly one)")
    sensor = sensors[0]

    film = first_or_new(sensor, "film", "hdrfilm")
    if film.get("type") != "hdrfilm":
        raise SystemExit(f"{path}: film type {film.get('type')} (hdrfilm expected)")
    for name, value in (("width", a.width), ("height", a.height)):
        set_child(film, "integer", name, value)
    for name, value in (("pixel_format", "rgb"), ("component_format", "float32")):
        set_child(film, "string", name, value)
    if a.box_filter:
        for rf in film.findall("rfilter"):
            film.remove(rf)
        ET.SubElement(film, "rfilter", {"type": "box"})

    for s in sensor.findall("sampler"):
        sensor.remove(s)
    sampler = ET.SubElement(sensor, "sampler", {"type": "independent"})
    ET.SubElement(sampler, "integer", {"name": "sample_count", "value": str(a.spp)})

    integrators = root.findall("integrator")
    for i in integrators[1:]:
        root.remove(i)
    if integrators and integrators[0].get("type") != "path":
        raise SystemExit(f"{path}: integrator {integrators[0].get('type')} (Tide renders `path`)")
    integrator = integrators[0] if integrators else ET.Element("integrator", {"type": "path"})
    if not integrators:
        root.insert(0, integrator)
    if a.max_depth > 0:
        set_child(integrator, "integer", "max_depth", a.max_depth)
    return ET.tostring(root, encoding="unicode")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("scene", nargs="?")
    p.add_argument("--probe", action="store_true")
    p.add_argument("--variant", default="llvm_ad_rgb")
    p.add_argument("--width", type=int, default=64)
    p.add_argument("--height", type=int, default=64)
    p.add_argument("--spp", type=int, default=16)
    p.add_argument("--max-depth", type=int, default=0, help="> 0: forced; 0: the file's")
    p.add_argument("--box-filter", action="store_true", help="replace the file's rfilter by a box")
    p.add_argument("--file-filter", dest="box_filter", action="store_false",
                   help="the file's rfilter (the default)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeats", type=int, default=1)
    p.add_argument("--passes", type=int, default=0, help="reference: passes averaged")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--serve", action="store_true",
                   help="after the warm-up, read lines 'SEED OUT.exr' from stdin and answer each "
                        "with a timed render and a JSON line; an empty line or EOF ends")
    p.add_argument("--out", default="")
    a = p.parse_args()

    libllvm = find_libllvm()
    if libllvm:
        os.environ["DRJIT_LIBLLVM_PATH"] = libllvm
    import drjit as dr
    import mitsuba as mi

    info = {"mitsuba": mi.__version__, "drjit": dr.__version__, "libllvm": libllvm}
    if a.probe:
        info["variants"] = mi.variants()
        print(json.dumps(info))
        return
    if not a.scene or not (a.out or a.serve):
        p.error("SCENE and --out (or --serve) are required (or --probe)")
    if a.variant not in mi.variants():
        raise SystemExit(f"variant {a.variant} is not in this Mitsuba build ({mi.variants()})")
    if a.variant.startswith("llvm") and not libllvm:
        raise SystemExit("no libLLVM >= 17 found for the llvm variants (Debian: apt-get install "
                         "libllvm19, or set DRJIT_LIBLLVM_PATH)")
    mi.set_variant(a.variant)
    dr.set_thread_count(a.threads)
    info.update(variant=a.variant, threads=dr.thread_count(), width=a.width, height=a.height,
                spp=a.spp, max_depth=a.max_depth)

    t = time.perf_counter()
    mi.file_resolver().prepend(os.path.dirname(os.path.abspath(a.scene)))
    try:
        scene = mi.load_string(overridden_xml(a.scene, a))
    except Exception as e:
        # Say why with the file's own line numbers: load it as it is.
        try:
            mi.load_file(a.scene)
        except Exception as e2:
            e = e2
        lines = [l for l in str(e).splitlines() if l.strip()]
        raise SystemExit(f"Mitsuba refuses {a.scene}: {lines[-1] if lines else e}")
    info["load_seconds"] = time.perf_counter() - t

    def render(seed):
        t = time.perf_counter()
        img = mi.render(scene, seed=seed, spp=a.spp)
        dr.eval(img)
        dr.sync_thread()
        return img, time.perf_counter() - t

    # Warm-up with a seed no timed render uses: JIT compile (llvm) and first-touch costs.
    _, info["first_render_seconds"] = render(a.seed + 1000003)
    if a.passes > 0:  # the reference: the mean of the passes and the variance of that mean
        total, total_sq, seconds = None, None, 0.0
        for k in range(a.passes):
            img, s = render(a.seed + k)
            seconds += s
            total = img if total is None else total + img
            total_sq = img * img if total_sq is None else total_sq + img * img
            dr.eval(total, total_sq)
        mean = total / a.passes
        var_of_mean = dr.maximum(total_sq / a.passes - mean * mean, 0) * (1.0 / (a.passes - 1))
        v = dr.mean(dr.ravel(var_of_mean), axis=None)  # a Float of one (llvm), a float (scalar)
        info.update(passes=a.passes, seconds=seconds,
                    var_of_mean=float(v if isinstance(v, float) else v[0]))
        mi.Bitmap(mean).write(a.out)
    elif a.serve:  # one timed render per request, so that the bench can interleave renderers
        print(json.dumps(info), flush=True)
        for line in sys.stdin:
            if not line.strip():
                break
            seed, out = line.split(maxsplit=1)
            img, s = render(int(seed))
            mi.Bitmap(img).write(out.strip())
            print(json.dumps({"seconds": s}), flush=True)
        return
    else:
        times = []
        for r in range(a.repeats):
            img, s = render(a.seed + r)
            times.append(s)
            mi.Bitmap(img).write(f"{a.out}{r}.exr")
        info["seconds"] = times
    print(json.dumps(info))


if __name__ == "__main__":
    main()
