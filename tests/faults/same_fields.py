#!/usr/bin/python3
"""Asserts that two fields.h5 files hold the same mesh and the same steps bit for bit (every
dataset and attribute of /mesh and /steps/NNNNNN), but for ve_cost, a wall time. Steps a
restart superseded (/superseded) are not compared.
Usage: same_fields.py REFERENCE_RUN RUN   (exit 1 naming the first difference)"""
import os
import sys

import h5py
import numpy as np

TIMING = {"ve_cost"}


def same_group(a, b, where):
    if sorted(a.keys()) != sorted(b.keys()):
        return f"{where}: members {sorted(a.keys())} != {sorted(b.keys())}"
    for key in a.attrs:
        if key not in b.attrs or not np.array_equal(a.attrs[key], b.attrs[key]):
            return f"{where}: attribute {key} differs"
    for name in a:
        if name in TIMING:
            continue
        x, y = a[name][()], b[name][()]
        if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
            return f"{where}/{name} differs"
    return None


def main():
    with h5py.File(os.path.join(sys.argv[1], "fields.h5"), "r") as ref, \
            h5py.File(os.path.join(sys.argv[2], "fields.h5"), "r") as run:
        problem = same_group(ref["mesh"], run["mesh"], "/mesh")
        steps = sorted(ref["steps"].keys())
        if problem is None and steps != sorted(run["steps"].keys()):
            problem = f"/steps: {steps} != {sorted(run['steps'].keys())}"
        for step in steps:
            problem = problem or same_group(ref["steps"][step], run["steps"][step], f"/steps/{step}")
    if problem:
        print(f"fields differ: {problem}", file=sys.stderr)
        return 1
    print(f"fields identical: {len(steps)} steps")
    return 0


if __name__ == "__main__":
    sys.exit(main())
