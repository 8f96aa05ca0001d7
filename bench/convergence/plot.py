#!/usr/bin/env python3
"""Plots of `tide bench convergence`: one PNG per scene, convergence-<scene>.png, with MSE and
relMSE against render time on log-log axes, one line per configuration (markers at the
doubling spp), and a dotted line at the reference's own error (from convergence.json beside the
CSV): the floor every measured error includes. Usage: plot.py convergence.csv OUTDIR. Needs
matplotlib (python3-matplotlib)."""
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def scene_stem(scene):
    stem = os.path.splitext(os.path.basename(scene))[0]
    return re.sub(r"[^A-Za-z0-9_-]", "_", stem) or "scene"


def main():
    csv_path, out_dir = sys.argv[1], sys.argv[2]
    scenes = {}
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            configs = scenes.setdefault(row["scene"], {})
            configs.setdefault(row["config"], []).append(
                (float(row["seconds"]), float(row["mse"]), float(row["rel_mse"])))
    own = {}
    doc_path = os.path.join(os.path.dirname(os.path.abspath(csv_path)), "convergence.json")
    if os.path.exists(doc_path):
        for sc in json.load(open(doc_path)).get("scenes", []):
            ref = sc["reference"]
            own[sc["scene"]] = (ref["own_mse"], ref["own_rel_mse"], ref["spp"])
    markers = "os^vD<>ph*"
    for scene, configs in scenes.items():
        fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), dpi=80)
        for i, (name, pts) in enumerate(configs.items()):
            pts = [p for p in pts if p[0] > 0 and p[1] > 0]
            if not pts:
                continue
            t = [p[0] for p in pts]
            style = dict(marker=markers[i % len(markers)], markersize=3, linewidth=1.2,
                         label=name)
            if name == "baseline":
                style.update(color="black", linewidth=2.2)
            elif name.startswith("sampler="):
                style.update(linestyle="--", linewidth=2.0)
            axes[0].loglog(t, [p[1] for p in pts], **style)
            axes[1].loglog(t, [p[2] for p in pts], **style)
        if scene in own:
            mse, rel, spp = own[scene]
            for ax, v in zip(axes, [mse, rel]):
                ax.axhline(v, color="grey", linestyle=":", linewidth=1.0,
                           label=f"reference's own ({spp} spp)")
        for ax, label in zip(axes, ["MSE", "relMSE"]):
            ax.set_xlabel("render time (s)")
            ax.set_ylabel(label)
            ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
        axes[1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        fig.suptitle(f"tide bench convergence: {scene}", fontsize=10)
        fig.tight_layout()
        path = os.path.join(out_dir, f"convergence-{scene_stem(scene)}.png")
        fig.savefig(path)
        plt.close(fig)
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
