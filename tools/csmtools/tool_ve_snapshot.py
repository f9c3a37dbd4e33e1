"""ve_snapshot: one volume element drawn as the paper's Fig. 3 — disks, bonds, force chains.

Reads a VE from an HDF5 file of VE states (a checkpoint or `csm prepare` output; the expected
datasets are listed in csmtools/ve.py and any missing one is named). Grey disks in their
periodic cell; force chains as red lines between contacting centres (nearest periodic image)
with width proportional to the compressive normal force (or to the overlap, fn/kn, when
the file stores no force); intact bonds as short green ticks at
the contact points, broken bonds as black crosses. Writes ve_snapshot.png and ve_snapshot.json.
"""
import argparse
import os

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle, Polygon

from . import plotting
from .cli import assert_hdf5, default_out
from .summary import output_folder, write_summary
from .ve import read_ve_state


def build_parser():
    parser = argparse.ArgumentParser(prog="ve_snapshot", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", help="HDF5 file holding VE states")
    parser.add_argument("--ve", type=int, default=0, help="index of the VE (gp id) to draw")
    parser.add_argument("--group", help="HDF5 group of the VE tables (default: searched)")
    parser.add_argument("--max-width", type=float, default=4.0,
                        help="line width of the largest normal force (points)")
    parser.add_argument("--out", help="output folder (default: the file's folder /post)")
    return parser


def _draw(state, max_width, title, path):
    figure, axes = plotting.new_figure(width=6.0, height=6.0)
    axis = axes[0, 0]
    disks = [Circle(p, r) for p, r in zip(state.positions, state.radius)]
    axis.add_collection(PatchCollection(disks, facecolor="0.85", edgecolor="0.4", linewidth=0.3))
    cell = np.array([[0, 0], state.cell[:, 0], state.cell[:, 0] + state.cell[:, 1],
                     state.cell[:, 1]])
    axis.add_patch(Polygon(cell, closed=True, fill=False, edgecolor="black", linewidth=1.0))
    start = state.positions[state.pairs[:, 0]]
    branch = state.branch_vectors()
    compressive = state.fn > 0
    if np.any(compressive):
        widths = max_width * state.fn[compressive] / state.fn[compressive].max()
        chains = np.stack([start[compressive], start[compressive] + branch[compressive]], axis=1)
        axis.add_collection(LineCollection(chains, colors="tab:red", linewidths=widths))
    radius_i = state.radius[state.pairs[:, 0]]
    contact_points = start + branch * (radius_i / np.linalg.norm(branch, axis=1))[:, None]
    if np.any(state.bonded):
        axis.plot(*contact_points[state.bonded].T, "|", color="tab:green", markersize=5,
                  label="intact bond")
    if np.any(state.broken):
        axis.plot(*contact_points[state.broken].T, "x", color="black", markersize=4,
                  label="broken bond")
    axis.set_aspect("equal")
    axis.autoscale_view()
    axis.set_title(title, fontsize=9)
    if np.any(state.bonded) or np.any(state.broken):
        axis.legend(fontsize=8, loc="upper right")
    return plotting.save(figure, path)


def run(args):
    assert_hdf5(args.file)
    state = read_ve_state(args.file, args.ve, args.group)
    out = output_folder(args.out or default_out(args.file))
    n = len(state.radius)
    summary = {
        "tool": "ve_snapshot", "file": args.file, "ve": args.ve, "grains": n,
        "contacts": int(len(state.fn)), "intact_bonds": int(np.sum(state.bonded)),
        "broken_bonds": int(np.sum(state.broken)),
        "coordination": 2.0 * len(state.fn) / n if n else 0.0,
        "cohesive_coordination": 2.0 * float(np.sum(state.bonded)) / n if n else 0.0,
        "force_source": state.force_source,
        "max_normal_force": float(state.fn.max()) if len(state.fn) else 0.0,
        "max_normal_force_unit": "N/m" if state.force_source == "fn" else "m of overlap (fn/kn)",
        "cell_m": state.cell,
    }
    title = (f"VE {args.ve}: {n} grains, Z = {summary['coordination']:.2f}, "
             f"Zc = {summary['cohesive_coordination']:.2f}")
    figure_path = _draw(state, args.max_width, title, os.path.join(out, f"ve_snapshot_{args.ve}.png"))
    summary_path = os.path.join(out, f"ve_snapshot_{args.ve}.json")
    summary["files"] = [figure_path, summary_path]
    write_summary(summary_path, summary)
    return summary
