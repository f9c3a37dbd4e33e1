#!/usr/bin/python3
"""Asserts that every checkpoint_*.h5 of a run folder is intact: it opens, has format version 3
and every dataset reads back (HDF5 verifies each chunk's Fletcher32 checksum on reading).
A stale checkpoint_*.h5.tmp of a killed write is reported, not an error: it is never read.
Usage: check_checkpoints.py RUN_DIR   (exit 1 naming the first damaged file and dataset)"""
import glob
import os
import sys

import h5py


def check(path):
    with h5py.File(path, "r") as f:
        if f.attrs["format_version"] != 3:
            raise ValueError(f"format version {f.attrs['format_version']}, not 3")
        names = []
        f.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
        for name in names:
            try:
                f[name][()]
            except OSError as e:
                raise ValueError(f"dataset {name}: {e}") from e
        return len(names)


def main():
    folder = sys.argv[1]
    files = sorted(glob.glob(os.path.join(folder, "checkpoint_*.h5")))
    for path in files:
        try:
            datasets = check(path)
        except (OSError, ValueError, KeyError) as e:
            print(f"damaged checkpoint {path}: {e}", file=sys.stderr)
            return 1
        print(f"intact: {os.path.basename(path)} ({datasets} datasets)")
    stale = glob.glob(os.path.join(folder, "checkpoint_*.h5.tmp"))
    print(f"{len(files)} checkpoints intact, {len(stale)} stale .tmp of an interrupted write")
    return 0


if __name__ == "__main__":
    sys.exit(main())
