#!/usr/bin/python3
"""Flips three bytes in the middle of the stored data of each dataset of a checkpoint in turn
(its first chunk, located with HDF5's chunk index) and asserts that a restart from every damaged
copy is refused with exit 2 and a message naming the dataset and its failed checksum.
Usage: flip_datasets.py CSM SCENE CHECKPOINT WORK [--sample N]
--sample N damages N datasets spread over the file's list (all by default)."""
import argparse
import os
import shutil
import subprocess
import sys

import h5py


def stored_datasets(path):
    """(name, byte offset, size) of the first chunk of every dataset that stores data."""
    found = []
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and obj.chunks and obj.id.get_num_chunks() > 0:
                chunk = obj.id.get_chunk_info(0)
                found.append((name, chunk.byte_offset, chunk.size))
        f.visititems(visit)
    return found


def flip(path, offset, size):
    with open(path, "r+b") as f:
        f.seek(offset + size // 2)
        data = f.read(3)
        f.seek(offset + size // 2)
        f.write(bytes(b ^ 0x5A for b in data))


def main():
    parser = argparse.ArgumentParser()
    for name in ("csm", "scene", "checkpoint", "work"):
        parser.add_argument(name)
    parser.add_argument("--sample", type=int, default=0)
    a = parser.parse_args()
    targets = stored_datasets(a.checkpoint)
    if a.sample and a.sample < len(targets):
        targets = [targets[round(k * (len(targets) - 1) / (a.sample - 1))] for k in range(a.sample)]
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    failures = 0
    for k, (name, offset, size) in enumerate(targets):
        damaged = os.path.join(a.work, f"damaged_{k}.h5")
        shutil.copy(a.checkpoint, damaged)
        flip(damaged, offset, size)
        run = subprocess.run([a.csm, "run", a.scene, "--out", os.path.join(a.work, f"run_{k}"),
                              "--restart", damaged], capture_output=True, text=True, timeout=120)
        named = name in run.stderr and "Fletcher32" in run.stderr
        if run.returncode != 2 or not named:
            failures += 1
            print(f"NOT REFUSED as expected: {name}: exit {run.returncode}: {run.stderr.strip()}")
    print(f"{len(targets) - failures} of {len(targets)} damaged datasets refused with exit 2, naming the dataset")
    return 1 if failures or not targets else 0


if __name__ == "__main__":
    sys.exit(main())
