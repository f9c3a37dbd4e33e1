"""increment_convergence: compare a run with its twin at halved load increments (or any two
runs, e.g. an explicit run at rates I and I/2), figure by figure, each against its bound.

Checked (B against A; the bounds a figure must meet to count as a result):
  peak q                          |qB - qA| / |qA| <= 2 %
  axial strain at the peak        |eB - eA| <= 0.1 % (absolute strain)
  plateau, mean q over 5-7 %      relative <= 3 %
  mean broken bonds per gp at 0.75, 1 and 2.2 %   relative <= 5 %
  band inclination at 4 and 7 %   |difference| <= max(2 deg, the larger of the runs' resolutions)
For information: which diagonal and corner each band runs to (same or differs), q at 2.2, 3, 4,
6 and 7 %, the band core's mean void ratio e and cohesive coordination Zc at 7 %, and both runs'
costs (the sums of curve.csv's count columns, the wall time, the largest residual ratio, whether
every row is in equilibrium, tools/check_equilibrium's verdict when RUN/post holds it).

A figure that a run did not reach (its curve ends before the strain, its peak was not passed,
no fields.h5) is "not reached" or says why, never a failure of the other run; a band localised
in one run only is a failure. How each figure is read: csmtools/convergence.py (also in the
summary). Writes increment_convergence.json and increment_convergence.md (the table) into --out
(default RUN_B/post); exit status 1 when a checked figure fails, 2 on bad input.
"""
import argparse
import math
import os
from types import SimpleNamespace

from . import convergence_table as table
from .cli import locate
from .convergence import DEFINITIONS, measure
from .course import COURSE_CRITERION
from .curve import CurveError
from .summary import output_folder, write_summary

ANGLE_BOUND_DEG = 2.0
# kind of difference, bound, unit of the values (convergence_table.UNITS)
BOUNDS = {"peak_q": ("relative", 0.02, "MPa"), "peak_strain": ("absolute", 0.001, "%"),
          "plateau": ("relative", 0.03, "MPa"), "bonds": ("relative", 0.05, "")}


def _percent(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a strain in percent") from None
    if not 0 < value < 100:
        raise argparse.ArgumentTypeError(f"strain {value} % is not inside (0, 100)")
    return value


def build_parser():
    parser = argparse.ArgumentParser(prog="increment_convergence", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run_a", metavar="RUN_A", help="run folder (the reference: base)")
    parser.add_argument("run_b", metavar="RUN_B", help="run folder (its twin: halved)")
    parser.add_argument("--names", nargs=2, metavar=("A", "B"),
                        help="names of the runs in the table (default: the folder names)")
    parser.add_argument("--out", help="output folder (default: RUN_B/post)")
    parser.add_argument("--configuration", choices=("reference", "current"),
                        default="reference",
                        help="gp positions the band is fitted on (default reference, as "
                             "docs/VALIDATION.md's table)")
    for flag, default, what in (("--bond-strains", [0.75, 1.0, 2.2], "broken bonds"),
                                ("--band-strains", [4.0, 7.0], "band angle and course"),
                                ("--q-strains", [2.2, 3.0, 4.0, 6.0, 7.0], "q")):
        parser.add_argument(flag, type=_percent, nargs="+", default=default,
                            help=f"strains (%%) of the {what} (default "
                                 f"{' '.join(f'{s:g}' for s in default)})")
    parser.add_argument("--core-strain", type=_percent, default=7.0,
                        help="strain (%%) of the band core's e and Zc (default 7)")
    parser.add_argument("--plateau", type=_percent, nargs=2, default=[5.0, 7.0],
                        metavar=("LOW", "HIGH"), help="strain range (%%) of the plateau "
                                                      "(default 5 7)")
    return parser


def compare(figure, a, b, kind, bound, unit, names):
    """A checked row: B against A within `bound` (kind relative, absolute or degrees)."""
    row = {"figure": figure, "a": a, "b": b, "kind": kind, "bound": bound, "unit": unit,
           "difference": None}
    if a["value"] is None and b["value"] is None and a["note"] == b["note"] == "no band":
        return {**row, "verdict": "not compared", "reason": "no band in either"}
    if (a["value"] is None) != (b["value"] is None) and "no band" in (a.get("note"),
                                                                      b.get("note")):
        alone = names[0] if b["value"] is None else names[1]
        return {**row, "verdict": "fail", "reason": f"a band in {alone} only"}
    if a["value"] is None or b["value"] is None:
        reasons = [f"{f['note']} ({n})" for n, f in zip(names, (a, b)) if f["value"] is None]
        return {**row, "verdict": "not compared", "reason": "; ".join(reasons)}
    difference = b["value"] - a["value"]
    if kind == "relative":
        difference = difference / abs(a["value"]) if a["value"] else \
            (0.0 if difference == 0 else math.inf)
    passes = abs(difference) <= bound * (1 + 1e-12)
    return {**row, "difference": difference, "verdict": "pass" if passes else "fail",
            "reason": None}


def inform(figure, a, b, names, unit, key="value"):
    """An information row: both values and the relative difference of B on A, no bound."""
    va, vb = a.get(key), b.get(key)
    row = {"figure": figure, "a": a, "b": b, "key": key, "unit": unit, "difference": None}
    if va is None or vb is None:
        reasons = [f"{f['note']} ({n})" for n, f in zip(names, (a, b)) if f.get(key) is None]
        return {**row, "reason": "; ".join(reasons)}
    if isinstance(va, str):
        return {**row, "reason": "same" if va == vb else "differs"}
    return {**row, "difference": (vb - va) / abs(va) if va else None, "reason": None}


def checked_rows(a, b, strains, names):
    rows = [compare("peak q", a["peak_q"], b["peak_q"], *BOUNDS["peak_q"], names),
            compare("axial strain at the peak", a["peak_strain"], b["peak_strain"],
                    *BOUNDS["peak_strain"], names),
            compare(f"plateau (mean q over {table.pct(strains.plateau[0])}–"
                    f"{table.pct(strains.plateau[1])} %)", a["plateau"], b["plateau"],
                    *BOUNDS["plateau"], names)]
    for strain, fa, fb in zip(strains.bonds, a["bonds"], b["bonds"]):
        rows.append(compare(f"mean broken bonds per gp at {table.pct(strain)} %", fa, fb,
                            *BOUNDS["bonds"], names))
    for strain, fa, fb in zip(strains.band, a["band"], b["band"]):
        resolution = max([ANGLE_BOUND_DEG] + [f["resolution_deg"] for f in (fa, fb)
                                              if "resolution_deg" in f])
        rows.append(compare(f"band inclination at {table.pct(strain)} %", fa, fb, "degrees",
                            resolution, "deg", names))
    return rows


def information_rows(a, b, strains, names):
    rows = [inform(f"band course at {table.pct(s)} %", fa, fb, names, "text", "course")
            for s, fa, fb in zip(strains.band, a["band"], b["band"])]
    rows += [inform(f"band diagonal at {table.pct(s)} %", fa, fb, names, "text", "diagonal")
             for s, fa, fb in zip(strains.band, a["band"], b["band"])]
    rows += [inform(f"q at {table.pct(s)} %", fa, fb, names, "MPa")
             for s, fa, fb in zip(strains.q, a["q_at"], b["q_at"])]
    core = f"at {table.pct(strains.core)} %"
    rows += [inform(f"band core mean e {core}", a["core"], b["core"], names, ""),
             inform(f"band core largest e {core}", a["core"], b["core"], names, "",
                    "largest_void_ratio"),
             inform(f"band core mean Zc {core}", a["core"], b["core"], names, "",
                    "cohesive_coordination")]
    return rows


def run(args):
    runs = [args.run_a, args.run_b]
    curves = [locate(r, "curve.csv") for r in runs]
    folders = [os.path.dirname(os.path.abspath(c)) for c in curves]
    names = args.names or [os.path.basename(f) for f in folders]
    if names[0] == names[1]:
        raise CurveError(f"both runs are named '{names[0]}': give --names A B")
    strains = SimpleNamespace(bonds=[s / 100 for s in args.bond_strains],
                              band=[s / 100 for s in args.band_strains],
                              q=[s / 100 for s in args.q_strains], core=args.core_strain / 100,
                              plateau=tuple(sorted(s / 100 for s in args.plateau)))
    a, b = (measure(f, c, strains, args.configuration) for f, c in zip(folders, curves))
    checked = checked_rows(a, b, strains, names)
    verdicts = {v: [r["figure"] for r in checked if r["verdict"] == v]
                for v in ("pass", "fail", "not compared")}
    summary = {"tool": "increment_convergence", "names": names,
               "runs": {names[0]: a, names[1]: b}, "configuration": args.configuration,
               "checked": checked, "information": information_rows(a, b, strains, names),
               "passed": verdicts["pass"], "failed_figures": verdicts["fail"],
               "not_compared": verdicts["not compared"], "failed": bool(verdicts["fail"]),
               "definitions": {**DEFINITIONS, "course": COURSE_CRITERION,
                               "difference": "relative (B - A) / |A|, absolute B - A for the "
                                             "strain at the peak, degrees for the band"}}
    out = output_folder(args.out or os.path.join(folders[1], "post"))
    md_path = os.path.join(out, "increment_convergence.md")
    with open(md_path, "w", encoding="utf-8") as stream:
        stream.write(table.markdown(summary))
    json_path = os.path.join(out, "increment_convergence.json")
    summary["files"] = [md_path, json_path]
    write_summary(json_path, summary)
    return summary
