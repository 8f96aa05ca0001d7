#!/usr/bin/env python3
"""Summarizes PoCL's vectorizer remarks per kernel: which work-item loops vectorized, and why
the others did not. Usage:
    rm -rf /tmp/vr && POCL_CACHE_DIR=/tmp/vr POCL_VECTORIZER_REMARKS=1 \\
        build/tide render cornell --spp 1 --width 64 --height 64 --quiet 2>&1 \\
        | scripts/vectorizer-report.py
(An empty cache is needed: cached kernels are not recompiled and print nothing.)"""
import collections
import re
import sys

text = sys.stdin.read()
kernel = None
report = collections.OrderedDict()
for msg in text.split("<unknown>:0:0: "):
    m = re.match(r"'_pocl_kernel_(\w+)' inlined into '_pocl_kernel_\w+_workgroup", msg)
    if m:
        kernel = m.group(1)
        report.setdefault(kernel, collections.Counter())
        continue
    if kernel is None:
        continue
    m = re.match(r"vectorized loop \(vectorization width: (\d+)", msg)
    if m:
        report[kernel]["vectorized x" + m.group(1)] += 1
    elif msg.startswith("loop not vectorized:"):
        report[kernel][msg.strip()] += 1
for k, c in report.items():
    print(f"{k}:")
    for what, n in c.items():
        print(f"    {n} x {what}")
