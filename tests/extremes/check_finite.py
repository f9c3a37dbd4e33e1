"""Asserts that no NaN or infinity reached a run's outputs: every number of each .csv file, every
float dataset of each .h5 file (fields, checkpoints), every number of each .vtu file.

Usage: /usr/bin/python3 check_finite.py RUN_FOLDER
Prints one line per file checked and exits 1 naming the first non-finite value of each bad file.
"""
import csv
import math
import pathlib
import sys
import xml.etree.ElementTree as ElementTree

import h5py
import numpy


def csv_problem(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    for line, row in enumerate(rows[1:], start=2):
        for column, text in zip(rows[0], row):
            if not math.isfinite(float(text)):
                return f"line {line}, {column} = {text}"
    return None


def h5_problem(path):
    problems = []

    def visit(name, item):
        if problems or not isinstance(item, h5py.Dataset) or item.dtype.kind != "f":
            return
        if not numpy.all(numpy.isfinite(item[()])):
            problems.append(f"dataset /{name}")

    with h5py.File(path, "r") as f:
        f.visititems(visit)
    return problems[0] if problems else None


def vtu_problem(path):
    for array in ElementTree.parse(path).iter("DataArray"):
        for token in (array.text or "").split():
            if not math.isfinite(float(token)):
                return f"DataArray {array.get('Name')}: {token}"
    return None


def main(folder):
    checks = {".csv": csv_problem, ".h5": h5_problem, ".vtu": vtu_problem}
    files = sorted(p for p in pathlib.Path(folder).rglob("*") if p.suffix in checks)
    bad = 0
    for path in files:
        problem = checks[path.suffix](path)
        if problem:
            print(f"non-finite value in {path}: {problem}")
            bad += 1
    print(f"{len(files)} output files checked in {folder}, {bad} with a non-finite value")
    return 1 if bad or not files else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
