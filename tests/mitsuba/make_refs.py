#!/usr/bin/env python3
"""Renders the references of Mitsuba's render test (tests/mitsuba/cases.txt) with Mitsuba 3.

    make_refs.py [--case NAME ...] [--spp N] [--pass-spp N] [--variant V] [--threads T]

For every `pass` case (or the named ones): SCENE as it is, with the case's defines, its film's
width and height set to the case's and its integrator wrapped in Mitsuba's `moment` integrator
(unless it is one; a scene without one gets Mitsuba's default, a `path` integrator). N samples
per pixel in passes of --pass-spp with seeds 0, 1, ...; the passes' first and second moments
(XYZ, as the moment integrator writes them) are averaged, and refs/NAME.exr (the mean) and
refs/NAME_var.exr (the per-sample variance, second moment less the squared mean) are written
as RGB float EXRs, the layout Mitsuba's own test reads. Around an aov integrator, both files
also get its layers (dd.T, img.R, ...), each channel's mean and variance as it is. refs/refs.json records Mitsuba's
version, the variant, the samples and the seconds of each case.
"""
import argparse
import datetime
import json
import os
import re
import sys
import time

import numpy as np
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench", "peers"))
from mitsuba_render import find_libllvm, first_or_new, set_child  # noqa: E402


def read_cases():
    cases = []
    with open(os.path.join(HERE, "cases.txt"), encoding="utf-8") as f:
        for line in f:
            words = line.split("#", 1)[0].split()
            if not words:
                continue
            name, scene, width, height, expect = words[:5]
            # -D NAME=VALUE pairs reach Mitsuba; Tide's sampling options (--light-pick uniform)
            # change Tide's noise only, so Mitsuba's reference ignores them.
            rest, defines = words[5:], {}
            for i, w in enumerate(rest):
                if i > 0 and rest[i - 1] == "-D":
                    defines.update([w.split("=", 1)])
            cases.append(dict(name=name, scene=os.path.join(ROOT, scene), width=int(width),
                              height=int(height), expect=expect, defines=defines))
    return cases


def moment_xml(case):
    """The scene file's text with the film's size set and the integrator in a moment wrapper."""
    with open(case["scene"], encoding="utf-8") as f:
        text = re.sub(r"<!--.*?-->", "", f.read(), flags=re.S)  # "--" in comments: see peers
    root = ET.fromstring(text)
    sensors = root.findall("sensor")
    if len(sensors) != 1:
        raise SystemExit(f"{case['scene']}: {len(sensors)} sensors (one expected)")
    film = first_or_new(sensors[0], "film", "hdrfilm")
    set_child(film, "integer", "width", case["width"])
    set_child(film, "integer", "height", case["height"])
    integrators = root.findall("integrator")
    if len(integrators) > 1:
        raise SystemExit(f"{case['scene']}: {len(integrators)} integrators")
    if integrators and integrators[0].get("type") == "moment":
        return ET.tostring(root, encoding="unicode")  # the file's own moment integrator
    inner = integrators[0] if integrators else ET.Element("integrator", {"type": "path"})
    # Where the integrator was, else after the <default>s (which must precede their uses).
    at = list(root).index(inner) if integrators else sum(1 for c in root if c.tag == "default")
    if integrators:
        root.remove(inner)
    moment = ET.Element("integrator", {"type": "moment"})
    moment.append(inner)
    root.insert(at, moment)
    return ET.tostring(root, encoding="unicode")


def moment_layers(case, bitmap):
    """The moment integrator's first and second moments as dicts: "" maps to the image (XYZ,
    an array (height, width, 3)), and for an aov integrator inside it, each channel of its
    layers, named as Tide names it (dd.T, img.R, ...), to an array (height, width). Channels are
    matched by name: Mitsuba's second-moment layers may list them in another order."""
    layers = {n: b for n, b in bitmap.split() if n != "<root>"}
    prefix = min((n for n in layers if not n.startswith("m2_")), key=len, default=None)
    if prefix is None or "m2_" + prefix not in layers:
        raise SystemExit(f"{case['name']}: unexpected moment layers {list(layers)}")
    moments = ({}, {})
    for n, b in layers.items():
        second = n.startswith("m2_")
        sub = n[3:] if second else n
        if sub != prefix and not sub.startswith(prefix + "."):
            raise SystemExit(f"{case['name']}: unexpected moment layer {n}")
        x = np.array(b, copy=True, dtype=np.float64)
        x = x.reshape(x.shape[0], x.shape[1], -1)
        if sub == prefix:
            moments[second][""] = x
            continue
        layer = sub[len(prefix) + 1:]
        for i in range(b.channel_count()):
            moments[second][f"{layer}.{b.struct_()[i].name}"] = x[:, :, i]
    return moments


def render_case(mi, dr, case, a):
    # Loaded from a file beside the scene's, so that relative names (<path>, <include>, meshes)
    # resolve as they do for the scene file itself.
    tmp = os.path.join(os.path.dirname(case["scene"]), f".{case['name']}.moment.xml")
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(moment_xml(case))
    try:
        scene = mi.load_file(tmp, **case["defines"])
    finally:
        os.remove(tmp)
    m1 = m2 = None
    passes = max(1, a.spp // a.pass_spp)
    t = time.perf_counter()
    for seed in range(passes):
        mi.render(scene, seed=seed, spp=a.pass_spp)
        x1, x2 = moment_layers(case, scene.sensors()[0].film().bitmap(raw=False))
        m1 = x1 if m1 is None else {k: m1[k] + v for k, v in x1.items()}
        m2 = x2 if m2 is None else {k: m2[k] + v for k, v in x2.items()}
    seconds = time.perf_counter() - t
    var = {k: m2[k] / passes - (m1[k] / passes) ** 2 for k in m1}
    m1 = {k: v / passes for k, v in m1.items()}

    def write(layers, path):
        # The image (XYZ) as RGB, then the other channels as they are, in Mitsuba's order.
        b = mi.Bitmap(layers[""].astype("float32"), mi.Bitmap.PixelFormat.XYZ)
        rgb = b.convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.Float32, False)
        names = [k for k in layers if k]
        if not names:
            rgb.write(path)
            return
        data = np.concatenate([np.array(rgb)] + [layers[k][:, :, None] for k in names], axis=2)
        mi.Bitmap(data.astype("float32"), mi.Bitmap.PixelFormat.MultiChannel,
                  ["R", "G", "B"] + names).write(path)

    os.makedirs(os.path.join(HERE, "refs"), exist_ok=True)
    # Mitsuba 3.9.1 hangs writing an EXR of many channels with a pool of 1 or 2 threads (here,
    # 30 channels); it writes with 4.
    dr.set_thread_count(max(4, a.threads))
    write(m1, os.path.join(HERE, "refs", case["name"] + ".exr"))
    write(var, os.path.join(HERE, "refs", case["name"] + "_var.exr"))
    dr.set_thread_count(a.threads)
    return dict(spp=passes * a.pass_spp, seconds=round(seconds, 1))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--case", action="append", default=[], help="only these cases")
    p.add_argument("--spp", type=int, default=16384, help="samples per pixel of a reference")
    p.add_argument("--pass-spp", type=int, default=1024, help="samples per pixel of one pass")
    p.add_argument("--variant", default="llvm_ad_rgb")
    p.add_argument("--threads", type=int, default=os.cpu_count())
    a = p.parse_args()

    if a.variant.startswith("llvm"):
        libllvm = find_libllvm()
        if not libllvm:
            raise SystemExit("no libLLVM >= 17 for the llvm variants (Debian: apt-get install "
                             "libllvm19), or use --variant scalar_rgb")
        os.environ["DRJIT_LIBLLVM_PATH"] = libllvm
    import drjit as dr
    import mitsuba as mi
    mi.set_variant(a.variant)
    dr.set_thread_count(a.threads)

    cases = [c for c in read_cases() if c["expect"] == "pass"]
    unknown = set(a.case) - {c["name"] for c in cases}
    if unknown:
        raise SystemExit(f"no such pass case: {', '.join(sorted(unknown))}")
    meta_path = os.path.join(HERE, "refs", "refs.json")
    meta = {}
    if os.path.exists(meta_path):
        with open(meta_path, encoding="utf-8") as f:
            meta = json.load(f)
    for case in cases:
        if a.case and case["name"] not in a.case:
            continue
        print(f"{case['name']}: {os.path.relpath(case['scene'], ROOT)} at "
              f"{case['width']} x {case['height']}", flush=True)
        info = render_case(mi, dr, case, a)
        info.update(mitsuba=mi.__version__, drjit=dr.__version__, variant=a.variant,
                    date=datetime.date.today().isoformat())
        meta[case["name"]] = info
        print(f"  {info['spp']} spp in {info['seconds']} s", flush=True)
        with open(meta_path, "w", encoding="utf-8") as f:
            json.dump(meta, f, indent=1, sort_keys=True)
            f.write("\n")


if __name__ == "__main__":
    main()
