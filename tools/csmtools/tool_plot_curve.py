"""plot_curve: q-axial strain and volumetric strain of one or more runs, with their summaries.

Each run is a run folder (its curve.csv) or a curve.csv path. Optional overlays: the paper's
reference (`--paper compression`: peak 38 MPa at 2.2 %, plateau 20 MPa) and any CSV with
columns axial_strain and q (fraction, Pa) given by `--reference`. Each row of a curve is a
marker: filled when the step was accepted in equilibrium, hollow (legend "not in equilibrium")
when it was accepted on its Newton correction alone (curve.csv's column equilibrium = 0).
Writes curve.png and curve_summary.json (peak q, strain at peak, residual, initial modulus, the
rows not in equilibrium and the largest residual ratio per run).
"""
import argparse
import csv
import os

import numpy as np

from . import plotting
from .cli import default_out, locate
from .curve import PAPER, CurveError, equilibrium_summary, read_curve, summarize_curve
from .summary import output_folder, write_summary


def build_parser():
    parser = argparse.ArgumentParser(prog="plot_curve", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run folders or curve.csv files")
    parser.add_argument("--label", action="append", help="legend label per run (repeat)")
    parser.add_argument("--paper", choices=sorted(PAPER), help="overlay the paper's reference")
    parser.add_argument("--reference", help="CSV with axial_strain,q columns to overlay")
    parser.add_argument("--out", help="output folder (default: RUN/post of the first run)")
    return parser


def _read_reference(path):
    with open(path, newline="", encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    if not rows or not {"axial_strain", "q"} <= set(rows[0]):
        raise CurveError(f"{path}: a reference curve needs columns axial_strain and q")
    return (np.array([float(r["axial_strain"]) for r in rows]),
            np.array([float(r["q"]) for r in rows]))


def _draw_paper(axis, reference):
    axis.plot([100 * reference["axial_strain_at_peak"]], [reference["peak_q_pa"] / 1e6], "k*",
              markersize=11, label="paper: peak")
    axis.axhline(reference["plateau_q_pa"] / 1e6, color="k", linestyle=":", label="paper: plateau")


def _draw_rows(axis, line, eps, values, curve):
    """The rows of one curve as markers in its line's colour, hollow where not in equilibrium;
    returns whether any was hollow."""
    balanced = curve["equilibrium"] == 1 if "equilibrium" in curve else np.ones(eps.size, bool)
    colour = line.get_color()
    axis.plot(eps[balanced], values[balanced], "o", color=colour, markersize=3)
    axis.plot(eps[~balanced], values[~balanced], "o", markerfacecolor="none",
              markeredgecolor=colour, markersize=5)
    return bool(np.any(~balanced))


def run(args):
    paths = [locate(r, "curve.csv") for r in args.runs]
    labels = list(args.label or [])
    labels += [os.path.basename(os.path.dirname(os.path.abspath(p))) or p
               for p in paths[len(labels):]]
    out = output_folder(args.out or default_out(args.runs[0]))
    figure, axes = plotting.new_figure(columns=2)
    q_axis, v_axis = axes[0]
    runs = []
    hollow = False
    for path, label in zip(paths, labels):
        curve = read_curve(path)
        eps = 100 * curve["axial_strain"]
        for axis, values in ((q_axis, curve["q"] / 1e6), (v_axis, 100 * curve["volumetric_strain"])):
            line, = axis.plot(eps, values, label=label)
            hollow = _draw_rows(axis, line, eps, values, curve) or hollow
        runs.append({"label": label, "curve": path, **summarize_curve(curve),
                     **(equilibrium_summary(curve) or {})})
    if hollow:
        for axis in (q_axis, v_axis):
            axis.plot([], [], "o", markerfacecolor="none", markeredgecolor="grey",
                      label="not in equilibrium")
    if args.paper:
        _draw_paper(q_axis, PAPER[args.paper])
    if args.reference:
        eps, q = _read_reference(args.reference)
        q_axis.plot(100 * eps, q / 1e6, "k--", label="reference")
    q_axis.set(xlabel="axial strain ε11 (%)", ylabel="q = σ1 − σ3 (MPa)")
    v_axis.set(xlabel="axial strain ε11 (%)", ylabel="volumetric strain εv (%)")
    for axis in (q_axis, v_axis):
        axis.grid(alpha=0.3)
        axis.legend(fontsize=8)
    figure_path = plotting.save(figure, os.path.join(out, "curve.png"))
    summary = {"tool": "plot_curve", "runs": runs, "paper": PAPER.get(args.paper)}
    summary_path = os.path.join(out, "curve_summary.json")
    summary["files"] = [figure_path, summary_path]
    write_summary(summary_path, summary)
    return summary
