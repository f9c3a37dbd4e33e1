"""report: one self-contained HTML page of a run, or of a study of several runs.

For each run folder: the q-eps11 curve (plot_curve, with the paper's reference for
compression runs when `--paper compression`; how many of its rows are not in equilibrium, i.e.
were accepted on their Newton correction alone, and the largest residual ratio), von Mises
strain maps (fields), the band
analysis (shear_band), the void ratio and Zc sections across the band (band_sections) when
the run has a localised band, and a VE snapshot (ve_snapshot) from the latest checkpoint_*.h5
when there is one. With several runs: their curves together and, when they span two confining
pressures or more, the Mohr-Coulomb fit. Images are embedded in the page; the summaries are
shown as tables and also kept as JSON beside it. A part that cannot be made says why on the
page instead of stopping the report.
"""
import argparse
import base64
import glob
import html
import json
import os

from . import (tool_band_sections, tool_fields, tool_mohr_coulomb, tool_plot_curve,
               tool_shear_band, tool_ve_snapshot)
from .cli import KNOWN_ERRORS, default_out
from .summary import output_folder

RUN_KEYS = {
    "plot_curve": ("peak_q_mpa", "axial_strain_at_peak", "residual_q_mpa", "initial_modulus_pa",
                   "rows", "rows_not_in_equilibrium", "largest_residual_ratio"),
    "shear_band": ("step", "axial_strain", "localised", "inclination_deg", "angle_deg",
                   "thickness_m", "length_m", "detection_criterion", "zone_criterion"),
    "band_sections": ("step", "axial_strain", "core_max_void_ratio", "paper_core_max_void_ratio",
                      "far_void_ratio", "initial_void_ratio_mean", "sampling_rule",
                      "zone_criterion", "width_criterion", "section", "fraction",
                      "core_width_m", "band_width_m", "core_min_cohesive_coordination",
                      "zone_means"),
    "mohr_coulomb": ("c_mpa", "phi_deg", "A_pa", "B", "fit"),
    "ve_snapshot": ("file", "ve", "grains", "contacts", "intact_bonds", "broken_bonds",
                    "coordination", "cohesive_coordination"),
}


def build_parser():
    parser = argparse.ArgumentParser(prog="report", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="run folders (curve.csv, fields.h5, checkpoints)")
    parser.add_argument("--paper", choices=["compression"], help="overlay the paper's curve")
    parser.add_argument("--strains", type=float, nargs="+", default=[1.0, 4.0, 7.0],
                        help="axial strains (percent) of the strain maps")
    parser.add_argument("--out", help="output folder (default: RUN/post of the first run)")
    return parser


def latest_checkpoint(run):
    found = sorted(glob.glob(os.path.join(run, "checkpoint_*.h5")))
    return found[-1] if found else None


def _image(path):
    with open(path, "rb") as stream:
        data = base64.b64encode(stream.read()).decode()
    return f'<img src="data:image/png;base64,{data}" alt="{html.escape(os.path.basename(path))}">'


def _table(summary, keys):
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(_fmt(summary.get(k)))}</td></tr>"
                   for k in keys if k in summary)
    return f"<table>{rows}</table>"


def _fmt(value):
    if isinstance(value, float):
        return f"{value:.5g}"
    return json.dumps(value) if isinstance(value, (list, dict)) else str(value)


class Page:
    """The HTML sections of the report, in order."""

    def __init__(self):
        self.parts = []

    def heading(self, text, level=2):
        self.parts.append(f"<h{level}>{html.escape(text)}</h{level}>")

    def tool(self, title, module, argv, keys=None, table_of=None):
        """Runs one tool in-process; shows its figures and summary, or why it could not run."""
        self.heading(title, 3)
        try:
            summary = module.run(module.build_parser().parse_args(argv))
        except KNOWN_ERRORS as error:
            self.parts.append(f'<p class="missing">not available: {html.escape(str(error))}</p>')
            return None
        images = [f for f in summary["files"] if f.endswith(".png")]
        self.parts.append('<div class="row">' + "".join(_image(f) for f in images) + "</div>")
        for entry in (table_of(summary) if table_of else [summary]):
            self.parts.append(_table(entry, keys or RUN_KEYS[summary["tool"]]))
        return summary

    def note(self, text):
        self.parts.append(f'<p class="missing">{html.escape(text)}</p>')

    def html(self, title):
        style = ("body{font-family:sans-serif;margin:2em}img{max-width:100%;margin:4px}"
                 ".row{display:flex;flex-wrap:wrap}table{border-collapse:collapse;margin:6px 0}"
                 "th,td{border:1px solid #bbb;padding:2px 8px;text-align:left}"
                 ".missing{color:#a33}")
        return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
                f"</title><style>{style}</style></head><body><h1>{html.escape(title)}</h1>"
                + "\n".join(self.parts) + "</body></html>\n")


def _run_section(page, run, out, args):
    page.heading(f"Run {run}")
    paper = ["--paper", args.paper] if args.paper else []
    curve = page.tool("Stress-strain curve", tool_plot_curve, [run, "--out", out] + paper,
                      table_of=lambda s: s["runs"])
    if curve and "rows_not_in_equilibrium" not in curve["runs"][0]:
        page.note("curve.csv has no equilibrium columns (written before csm measured them)")
    elif curve and curve["runs"][0]["rows_not_in_equilibrium"]:
        summary = curve["runs"][0]
        page.note(f"{summary['rows_not_in_equilibrium']} of {summary['rows']} rows are not in "
                  f"equilibrium (accepted on their Newton correction alone): steps "
                  f"{', '.join(map(str, summary['steps_not_in_equilibrium']))}; the largest "
                  f"residual ratio |R_free|/|f_boundary| is {summary['largest_residual_ratio']:.3g}")
    page.tool("Von Mises strain maps", tool_fields,
              [run, "--out", out, "--strains"] + [str(s) for s in args.strains],
              keys=("step", "axial_strain", "von_mises_min", "von_mises_max"),
              table_of=lambda s: s["maps"])
    band = page.tool("Shear band", tool_shear_band, [run, "--out", out])
    if band and band["localised"]:
        page.tool("Sections across the band", tool_band_sections, [run, "--out", out],
                  table_of=lambda s: [s] + s["sections"])
    elif band:
        page.note("no localised band: no sections across it")
    checkpoint = latest_checkpoint(run)
    if checkpoint:
        page.tool("Volume element", tool_ve_snapshot, [checkpoint, "--out", out])
    else:
        page.note("no checkpoint_*.h5 in the run folder: no VE snapshot")


def run(args):
    missing = [r for r in args.runs if not os.path.isdir(r)]
    if missing:
        raise FileNotFoundError(f"not a run folder: {', '.join(missing)}")
    out = output_folder(args.out or default_out(args.runs[0]))
    page = Page()
    several = len(args.runs) > 1
    for number, run_folder in enumerate(args.runs):
        run_out = output_folder(os.path.join(out, f"run{number}")) if several else out
        _run_section(page, run_folder, run_out, args)
    if several:
        page.heading("Study")
        page.tool("All curves", tool_plot_curve, args.runs + ["--out", out],
                  table_of=lambda s: s["runs"])
        page.tool("Mohr-Coulomb", tool_mohr_coulomb, args.runs + ["--out", out])
    path = os.path.join(out, "report.html")
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(page.html("csm report: " + ", ".join(args.runs)))
    return {"tool": "report", "files": [path]}
