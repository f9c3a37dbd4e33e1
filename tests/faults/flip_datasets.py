#!/usr/bin/python3
"""Flips three bytes in the middle of the stored data of each dataset of a file in turn (its
first chunk, located with HDF5's chunk index) and asserts that every damaged copy is refused
with exit 2 and a message naming the dataset and its failed checksum:
  flip_datasets.py checkpoint CSM SCENE CHECKPOINT WORK   by csm run --restart
  flip_datasets.py fields FIELDS_TOOL RUN WORK             by tools/fields on RUN's fields.h5
                                                           (the mesh and the last step: what it reads)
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


def damaged_copy(kind, a, k):
    """(the damaged file's path, the command that must refuse it) of attempt k."""
    if kind == "checkpoint":
        damaged = os.path.join(a.work, f"damaged_{k}.h5")
        return damaged, [a.program, "run", a.input, "--out", os.path.join(a.work, f"run_{k}"), "--restart", damaged]
    run = os.path.join(a.work, f"run_{k}")
    os.makedirs(run)
    return os.path.join(run, "fields.h5"), [a.program, run]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("kind", choices=("checkpoint", "fields"))
    parser.add_argument("program", help="csm, or tools/fields")
    parser.add_argument("input", help="the scene, or the run folder")
    parser.add_argument("file", nargs="?", help="the checkpoint (kind checkpoint)")
    parser.add_argument("work")
    parser.add_argument("--sample", type=int, default=0)
    a = parser.parse_args()
    source = a.file if a.kind == "checkpoint" else os.path.join(a.input, "fields.h5")
    targets = stored_datasets(source)
    if a.kind == "fields":
        last = max(name.split("/")[1] for name, _, _ in targets if name.startswith("steps/"))
        targets = [t for t in targets if t[0].startswith(("mesh/", f"steps/{last}/"))]
    if a.sample and a.sample < len(targets):
        targets = [targets[round(k * (len(targets) - 1) / (a.sample - 1))] for k in range(a.sample)]
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    failures = 0
    for k, (name, offset, size) in enumerate(targets):
        damaged, command = damaged_copy(a.kind, a, k)
        shutil.copy(source, damaged)
        flip(damaged, offset, size)
        run = subprocess.run(command, capture_output=True, text=True, timeout=120)
        named = name in run.stderr and "Fletcher32" in run.stderr
        if run.returncode != 2 or not named:
            failures += 1
            print(f"NOT REFUSED as expected: {name}: exit {run.returncode}: {run.stderr.strip()}")
    print(f"{len(targets) - failures} of {len(targets)} damaged datasets refused with exit 2, naming the dataset")
    return 1 if failures or not targets else 0


if __name__ == "__main__":
    sys.exit(main())
