"""check_equilibrium: recompute every stored step's residual ratio from fields.h5 alone.

For each step of RUN/fields.h5 it rebuilds the internal forces from the nodal displacements
and the gps' Cauchy stresses (P = J sigma F^-T, Q8 shape functions, 2x2 Gauss), the confining
pressure's nodal forces on the deformed lateral faces (3-point Gauss per quadratic edge) and the
Dirichlet dofs of the biaxial test (csmtools/equilibrium.py), and compares
|R_free| / |f_boundary| with the row of RUN/curve.csv (column residual_ratio). With --rtol (and
--atol, N/m) it also checks every row marked equilibrium 1 against the acceptance test
|R_free| <= max(rtol |f_boundary|, atol). Rows whose stored ratio is nan (restored from a
checkpoint written before csm measured it) are listed as unmeasured. Writes
check_equilibrium.json; exit status 1 when a stored ratio differs by more than --tolerance or a
row fails the test, 2 on bad input.
It shares no code with csm: it is the independent check of csm's claim.
"""
import argparse
import os

import numpy as np

from .cli import default_out, locate
from .curve import CurveError, read_curve
from .equilibrium import balance, ratio
from .fields import FieldsFile
from .summary import output_folder, write_summary


def build_parser():
    parser = argparse.ArgumentParser(prog="check_equilibrium", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="run folder (fields.h5 and curve.csv)")
    parser.add_argument("--tolerance", type=float, default=1e-8,
                        help="largest |recomputed - stored| residual ratio (default 1e-8)")
    parser.add_argument("--rtol", type=float, help="solver.residual_rtol of the run")
    parser.add_argument("--atol", type=float, default=0.0, help="solver.residual_atol (N/m)")
    parser.add_argument("--out", help="output folder (default: RUN/post)")
    return parser


def _row_of(curve, step):
    rows = np.flatnonzero(curve["step"] == step)
    if rows.size != 1:
        raise CurveError(f"curve.csv has {rows.size} rows for the stored step {step}")
    return int(rows[0])


def run(args):
    fields_path = locate(args.run, "fields.h5")
    curve = read_curve(locate(os.path.dirname(fields_path), "curve.csv"))
    if "residual_ratio" not in curve:
        raise CurveError("curve.csv has no residual_ratio column (written before csm measured "
                         "equilibrium)")
    steps = []
    with FieldsFile(fields_path) as fields:
        loading = fields.loading()
        for name in fields.step_names:
            data = fields.read_step(name)
            free, bound, F = balance(fields.nodes, fields.elements, data["displacement"],
                                     data["cauchy"], loading["confining_pressure"],
                                     loading["platen"])
            row = _row_of(curve, data["step"])
            stored = float(curve["residual_ratio"][row])
            recomputed = ratio(free, bound)
            in_equilibrium = int(curve["equilibrium"][row]) == 1
            passes = args.rtol is None or not in_equilibrium or \
                free <= max(args.rtol * bound, args.atol)
            steps.append({"step": data["step"], "axial_strain": data["axial_strain"],
                          "free_norm": free, "boundary_norm": bound, "recomputed": recomputed,
                          "stored": stored, "difference": abs(recomputed - stored),
                          "equilibrium": int(in_equilibrium), "passes_test": passes,
                          "F_difference": float(np.max(np.abs(F.reshape(-1, 4) - data["F"])))})
    # A row restored from a checkpoint older than the test has no ratio (nan): nothing to check.
    unmeasured = [s["step"] for s in steps if np.isnan(s["stored"])]
    mismatched = [s["step"] for s in steps
                  if not s["difference"] <= args.tolerance and s["step"] not in unmeasured]
    failing = [s["step"] for s in steps if not s["passes_test"]]
    print(f"{'step':>6} {'|R_free| N/m':>13} {'|f_bnd| N/m':>12} {'recomputed':>11} "
          f"{'curve.csv':>11} {'eq':>3}")
    for s in steps:
        print(f"{s['step']:6d} {s['free_norm']:13.4e} {s['boundary_norm']:12.4e} "
              f"{s['recomputed']:11.4e} {s['stored']:11.4e} {s['equilibrium']:3d}")
    summary = {
        "steps": steps, "tolerance": args.tolerance, "rtol": args.rtol, "atol": args.atol,
        "mismatched_steps": mismatched, "steps_failing_the_test": failing,
        "unmeasured_steps": unmeasured,
        "largest_difference": max((s["difference"] for s in steps
                                   if s["step"] not in unmeasured), default=float("nan")),
        "largest_F_difference": max(s["F_difference"] for s in steps),
        "failed": bool(mismatched or failing),
    }
    out = output_folder(args.out or default_out(args.run))
    summary["files"] = [write_summary(os.path.join(out, "check_equilibrium.json"), summary)]
    print(f"check_equilibrium: {len(steps)} steps, largest |recomputed - stored| "
          f"{summary['largest_difference']:.2e}; {len(mismatched)} mismatched, "
          f"{len(failing)} failing the test, {len(unmeasured)} without a stored ratio")
    return summary
