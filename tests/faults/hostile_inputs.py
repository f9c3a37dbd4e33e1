#!/usr/bin/python3
"""Hostile files for every reader of csm (issue 37): writes, from valid files, hostile variants
of each kind and runs the reader on each under an address-space and a time limit:
  checkpoint  csm run tiny.yaml --restart VARIANT --out OUT
  cache       csm run tiny.yaml --set preparation.cache=VARIANT --out OUT
  fields      tools/fields RUN --out OUT, RUN/fields.h5 the variant
  scene       csm check VARIANT (and csm run VARIANT --out OUT for the inflated sizes)
  path        csm ve tiny.yaml --ve VE.h5 --path VARIANT --out OUT
Every variant must be refused (exit 2, one message naming the file, OUT left absent or empty)
or, where it is in fact valid, run to completion; hostile_run.py has the verdicts. The valid
files are made first, in WORK/base, from tests/faults/tiny.yaml (one element, 20-grain VEs).
  hostile_inputs.py CSM FIELDS_TOOL WORK [--kinds K ...] [--sample N] [--json FILE]
prints one line per failed variant and a table of the verdicts per kind; exit 1 if any failed."""
import argparse
import json
import os
import shutil
import subprocess
import sys

import h5py

import hostile_hdf5 as structure
import hostile_states as states
import hostile_text as text
from hostile_run import OUTCOMES, Variant, judge

HERE = os.path.dirname(os.path.abspath(__file__))
TINY = os.path.join(HERE, "tiny.yaml")
KINDS = ("checkpoint", "cache", "fields", "scene", "path")


def make_bases(a, base):
    """The valid files: a run (its first checkpoint, its fields.h5) and a prepared VE."""
    if not os.path.isfile(os.path.join(base, "ve.h5")):  # made whole, or again
        shutil.rmtree(base, ignore_errors=True)
        os.makedirs(base)
        subprocess.run([a.csm, "run", TINY, "--out", os.path.join(base, "run")], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run([a.csm, "prepare", TINY, "--out", os.path.join(base, "ve.h5")], check=True,
                       stdout=subprocess.DEVNULL)
    return {"checkpoint": os.path.join(base, "run", "checkpoint_0001.h5"),
            "cache": os.path.join(base, "ve.h5"), "fields": os.path.join(base, "run", "fields.h5")}


def hdf5_mutations(kind, source):
    """(label, mutation, must_refuse) of an HDF5 kind, the mutations applied to a copy."""
    with h5py.File(source, "r") as f:
        if kind == "fields":
            last = sorted(f["steps"])[-1]
            names = structure.all_datasets(f, "mesh/") + structure.all_datasets(f, f"steps/{last}/")
            found = structure.dataset_variants(f, names)
            found += structure.group_variants(f, ["mesh", "steps", "loading", f"steps/{last}"])
            found += structure.attribute_variants(f, "/", {"format": [b"csm-other", 7],
                                                           "version": [0, 3, 2**62, b"2"]})
            for where in ("mesh", "loading", f"steps/{last}"):
                found += structure.attribute_variants(f, where, {})
            return found + states.fields_variants(f)
        found = structure.dataset_variants(f, structure.all_datasets(f))
        found += structure.group_variants(f, structure.all_groups(f))
        found += structure.attribute_variants(
            f, "/", {"format_version": [0, 1, 2, 4, -1, 2**62, b"3"],
                     "gp_count": [0, -1, 10**9, int(f.attrs["gp_count"]) + 1, 2**62],
                     "rank_count": [0, -1, 10**9, 2**40]})
        found += structure.attribute_variants(f, "points", {"columns": [b"", b"garbage",
                                                                        b"real grain radius\n" * 2]})
        return found + states.state_variants(f, has_macro=kind == "checkpoint")


def file_level(kind, source):
    """Whole files that are not the kind at all: (label, writer of the variant path)."""
    def writer(content):
        return lambda path: open(path, "wb").write(content)
    body = open(source, "rb").read()
    return [("an empty file", writer(b"")), ("a text file", writer(b"hello\n" * 100)),
            ("the first half of the file", writer(body[:len(body) // 2])),
            ("the file with 1 MB of zeros appended", writer(body + bytes(1 << 20))),
            ("a link to /dev/zero", lambda path: os.symlink("/dev/zero", path)),
            ("a named pipe nobody writes", lambda path: os.mkfifo(path)),
            ("a folder", lambda path: os.mkdir(path))]


def command_of(kind, a, bases, path, out):
    if kind == "checkpoint":
        return [a.csm, "run", TINY, "--restart", path, "--out", out], ("curve.csv",)
    if kind == "cache":
        return [a.csm, "run", TINY, "--set", f"preparation.cache={path}", "--out", out], ("curve.csv",)
    if kind == "fields":
        return [a.fields_tool, os.path.dirname(path), "--out", out], ("fields.png",)
    if kind == "path":
        return [a.csm, "ve", TINY, "--ve", bases["cache"], "--path", path, "--out", out], ("ve.csv",)
    return [a.csm, "check", path], ()


def variants_of(kind, a, bases, work):
    """Yields each Variant of `kind` after writing its file (sampled by --sample)."""
    if kind in ("checkpoint", "cache", "fields"):
        plans = [(label, ("h5", m), refuse) for label, m, refuse in hdf5_mutations(kind, bases[kind])]
        plans += [(label, ("file", w), "appended" not in label)  # HDF5 ignores trailing bytes
                  for label, w in file_level(kind, bases[kind])]
    elif kind == "scene":
        plans = [(label, ("text", t), refuse) for label, t, refuse in
                 text.scene_variants(open(TINY, encoding="utf-8").read())]
        plans += [(label, ("run", t), True) for label, t in text.inflated_scenes()]
    else:
        plans = [(label, ("text", t), refuse) for label, t, refuse in text.path_variants()]
    if a.match:
        plans = [p for p in plans if a.match in p[0]]
    if a.sample and a.sample < len(plans):
        plans = [plans[round(k * (len(plans) - 1) / (a.sample - 1))] for k in range(a.sample)]
    suffix = {"scene": ".yaml", "path": ".csv"}.get(kind, ".h5")
    for k, (label, (how, what), refuse) in enumerate(plans):
        folder = os.path.join(work, kind, f"{k:04d}")
        os.makedirs(folder)
        path = os.path.join(folder, "fields.h5" if kind == "fields" else f"variant{suffix}")
        if how == "h5":
            shutil.copy(bases[kind], path)
            with h5py.File(path, "r+") as f:
                what(f)
        elif how == "file":
            what(path)
        else:
            with open(path, "w", encoding="utf-8", errors="surrogateescape", newline="") as f:
                f.write(what)
        out = os.path.join(folder, "out")
        command, outputs = command_of(kind, a, bases, path, out)
        if how == "run":
            command = [a.csm, "run", path, "--out", out]
        yield Variant(f"{kind}: {label}", path, command, out, refuse, outputs)


def campaign(a):
    bases = make_bases(a, os.path.join(a.work, "base"))
    table, failures = {}, []
    for kind in a.kinds:
        shutil.rmtree(os.path.join(a.work, kind), ignore_errors=True)
        counts = dict.fromkeys(OUTCOMES, 0)
        slowest, largest = 0.0, 0.0
        for variant in variants_of(kind, a, bases, a.work):
            result = judge(variant, a.seconds, a.memory, os.path.dirname(variant.path))
            counts[result.outcome] += 1
            slowest, largest = max(slowest, result.seconds), max(largest, result.peak_mb)
            if a.show:
                print(f"{result.outcome}: {variant.label[:70]}: {result.message[:300]}")
            if result.outcome in ("refused", "valid"):
                shutil.rmtree(os.path.dirname(variant.path), ignore_errors=True)
            else:
                failures.append(result)
                print(f"{result.outcome.upper()}: {variant.label} (exit {result.status}, "
                      f"{result.seconds:.1f} s, {result.peak_mb:.0f} MB): {result.detail}", flush=True)
        table[kind] = counts
        print(f"{kind}: {sum(counts.values())} variants: " +
              ", ".join(f"{counts[o]} {o}" for o in OUTCOMES) +
              f"; slowest {slowest:.1f} s, largest resident peak {largest:.0f} MB", flush=True)
    return table, failures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csm")
    parser.add_argument("fields_tool")
    parser.add_argument("work")
    parser.add_argument("--kinds", nargs="+", choices=KINDS, default=list(KINDS))
    parser.add_argument("--sample", type=int, default=0, help="variants per kind, spread over all")
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--memory", type=int, default=1 << 30,
                        help="address-space limit, bytes (0: none, as under AddressSanitizer)")
    parser.add_argument("--json", help="write the table of verdicts here")
    parser.add_argument("--match", help="only the variants whose label holds this text")
    parser.add_argument("--show", action="store_true", help="print every verdict and message")
    a = parser.parse_args()
    os.makedirs(a.work, exist_ok=True)
    table, failures = campaign(a)
    print(f"{'kind':<11}{'tried':>7}" + "".join(f"{o:>9}" for o in OUTCOMES))
    for kind, counts in table.items():
        print(f"{kind:<11}{sum(counts.values()):>7}" + "".join(f"{counts[o]:>9}" for o in OUTCOMES))
    if a.json:
        with open(a.json, "w", encoding="utf-8") as stream:
            json.dump(table, stream, indent=2)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
