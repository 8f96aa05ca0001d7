#!/usr/bin/env python3
"""Summarizes PoCL's vectorizer remarks per kernel: which work-item loops vectorized, and why
the others did not. Usage:
    rm -rf /tmp/vr && POCL_CACHE_DIR=/tmp/vr TIDE_CACHE_DIR=/tmp/vr/tide \\
        POCL_VECTORIZER_REMARKS=1 \\
        build/tide render cornell --spp 1 --width 64 --height 64 --quiet 2>&1 \\
        | scripts/vectorizer-report.py
(Empty caches are needed: cached kernels are not recompiled and print nothing.) The remarks
carry no source location, so a kernel counts as vectorized when any loop compiled for it is:
its work-item loop, or a loop inside it. tests/vectorizer_check.py uses report()."""
import collections
import re
import sys


def report(text):
    """{kernel: Counter of remarks}, in the order the kernels were compiled."""
    kernel = None
    out = collections.OrderedDict()
    for msg in text.split("<unknown>:0:0: "):
        m = re.match(r"'_pocl_kernel_(\w+)' inlined into '_pocl_kernel_\w+_workgroup", msg)
        if m:
            kernel = m.group(1)
            out.setdefault(kernel, collections.Counter())
            continue
        if kernel is None:
            continue
        m = re.match(r"vectorized loop \(vectorization width: (\d+)", msg)
        if m:
            out[kernel]["vectorized x" + m.group(1)] += 1
        elif msg.startswith("loop not vectorized:"):
            out[kernel][msg.strip()] += 1
    return out


def vectorized(counter):
    return any(what.startswith("vectorized") for what in counter)


if __name__ == "__main__":
    for k, c in report(sys.stdin.read()).items():
        print(f"{k}:")
        for what, n in c.items():
            print(f"    {n} x {what}")
