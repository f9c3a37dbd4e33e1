"""report: one self-contained HTML page of a run, or of a study of several runs.

At the top, the paper against csm (csmtools/comparison.py): peak, strain at the peak, plateau
over 5-7 %, band inclination, largest void ratio in the band core, and c, phi when the runs
form a sweep; cells from rows not in equilibrium are marked, and so are quantities a run did
not reach. For each run folder: how it ended (csmtools/outcome.py: the job's status.txt, the
scene's final strain, csm's last message; a run that stopped early says so at the top of its
section), the q-eps11 curve (plot_curve, with the paper's reference when `--paper
compression`; hollow markers for the rows not in equilibrium, i.e. accepted on their Newton
correction alone, and how many there are), von Mises strain maps (fields), the band analysis
(shear_band), the void ratio and Zc sections across the band (band_sections) when the run has
a localised band, and a VE snapshot (ve_snapshot) from the latest checkpoint_*.h5 when there
is one. With several runs: their curves together (with the paper's reference likewise) and,
when they span two confining pressures or more, the Mohr-Coulomb fit. Each figure is captioned
with the paper's figure it corresponds to. Images are embedded in the page; the summaries are
shown as tables and also kept as JSON beside it. A part that cannot be made says why on the
page instead of stopping the report.
"""
import argparse
import base64
import html
import json
import os

from . import (comparison, tool_band_sections, tool_fields, tool_mohr_coulomb, tool_plot_curve,
               tool_shear_band, tool_ve_snapshot)
from .cli import KNOWN_ERRORS, default_out, locate
from .curve import read_curve
from .outcome import latest_checkpoint, run_outcome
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


# The paper's figure each of the tools' figures corresponds to, by the start of its file name.
CAPTIONS = (
    ("curve", "Paper Fig. 5(a) (compression; 5(b) for extension): q = σ1 − σ3 and the "
              "volumetric strain against the axial strain ε11; the star is the paper's peak, the "
              "dotted line its plateau (with --paper); hollow markers are rows not in equilibrium."),
    ("fields", "Paper Fig. 7: von Mises strain on the deformed mesh (dashed red), the initial "
               "outline in black, at the stored steps nearest to the requested strains; the "
               "titles give the strains shown."),
    ("band_map", "Paper Figs. 7 and 8: the band axis fitted to the most strained Gauss points, "
                 "its zones and the three sections across it."),
    ("band_profiles", "Paper Figs. 9 and 10: void ratio e and cohesive coordination Zc along "
                      "the three sections, against the distance to the band axis, by zone "
                      "(I core, II adjacent, III outside)."),
    ("band_sections", "Paper Figs. 8–10: e (Fig. 9) and Zc (Fig. 10) against the distance "
                      "x_SB to the band axis in sections 1-1, 2-2, 3-3 (Fig. 8); the far-field "
                      "e dashed, the core bounds dotted."),
    ("mohr_coulomb", "Paper Fig. 6: Mohr circles at the peaks of the runs and the fitted "
                     "envelope τ = c + σn tan φ."),
    ("ve_snapshot", "Paper Fig. 3(a): one VE of the latest checkpoint: grains, force chains "
                    "(red, width by normal force), intact (green) and broken (black) bonds."),
)


def _caption(path):
    name = os.path.basename(path)
    return next((text for start, text in CAPTIONS if name.startswith(start)), "")


def _figure(path):
    with open(path, "rb") as stream:
        data = base64.b64encode(stream.read()).decode()
    return (f'<figure><img src="data:image/png;base64,{data}" '
            f'alt="{html.escape(os.path.basename(path))}">'
            f"<figcaption>{html.escape(_caption(path))}</figcaption></figure>")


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
        self.parts.append('<div class="row">' + "".join(_figure(f) for f in images) + "</div>")
        for entry in (table_of(summary) if table_of else [summary]):
            self.parts.append(_table(entry, keys or RUN_KEYS[summary["tool"]]))
        return summary

    def note(self, text, kind="missing"):
        self.parts.append(f'<p class="{kind}">{html.escape(text)}</p>')

    def html(self, title):
        style = ("body{font-family:sans-serif;margin:2em}img{max-width:100%}"
                 "figure{margin:4px;max-width:100%}figcaption{font-size:85%;color:#444;"
                 "max-width:60em}.row{display:flex;flex-wrap:wrap}"
                 "table{border-collapse:collapse;margin:6px 0}"
                 "th,td{border:1px solid #bbb;padding:2px 8px;text-align:left}"
                 ".missing{color:#a33}.stopped{color:#fff;background:#a33;padding:6px}"
                 ".completed{color:#262}td.short{color:#a33}"
                 "td.off{background:#fde7c8;font-style:italic}")
        return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
                f"</title><style>{style}</style></head><body><h1>{html.escape(title)}</h1>"
                + "\n".join(self.parts) + "</body></html>\n")


def _ended_note(page, outcome):
    """How the run ended, at the top of its section: a stopped run says so plainly."""
    reached = f"{100 * outcome['reached_strain']:.4g} %"
    target = outcome["final_axial_strain"]
    message = f" csm: {outcome['message']}" if outcome["message"] else ""
    if outcome["complete"]:
        page.note(f"Completed: reached {reached} axial strain.{message}", "completed")
        return
    of = f", before the scene's final {100 * target:.4g} %" if target is not None else ""
    exit_status = "" if outcome["exit_status"] is None else f" (exit {outcome['exit_status']})"
    page.note(f"This run is not complete: {outcome['status']} at {reached} axial strain{of}"
              f"{exit_status}. Everything below shows what it reached.{message}", "stopped")


def _run_section(page, run, out, args):
    """The section of one run; returns what the comparison table needs of it (comparison.table)."""
    page.heading(f"Run {run}")
    curve_data = None
    try:
        curve_data = read_curve(locate(run, "curve.csv"))
    except KNOWN_ERRORS:
        pass  # the curve's own section below says why
    if curve_data is not None:
        outcome = run_outcome(run, float(max(abs(curve_data["axial_strain"]))))
        _ended_note(page, outcome)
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
    sections = None
    if band and band["localised"]:
        sections = page.tool("Sections across the band", tool_band_sections, [run, "--out", out],
                             table_of=lambda s: [s] + s["sections"])
    elif band:
        page.note("no localised band: no sections across it")
    checkpoint = latest_checkpoint(run)
    if checkpoint:
        page.tool("Volume element", tool_ve_snapshot, [checkpoint, "--out", out])
    else:
        page.note("no checkpoint_*.h5 in the run folder: no VE snapshot")
    if curve is None or curve_data is None:
        return None
    return {"name": curve["runs"][0]["label"], "curve": curve_data, "summary": curve["runs"][0],
            "outcome": outcome, "band": band, "sections": sections}


def _comparison(names, rows):
    """The paper-against-csm table as HTML (comparison.table's names and rows)."""
    span = max(1, len(names))
    head = "".join(f"<th>csm: {html.escape(n)}</th>" for n in names) or "<th>csm</th>"
    lines = [f"<tr><th>quantity</th><th>paper</th>{head}</tr>"]
    for row in rows:
        wide = f' colspan="{span}"' if row.get("wide") else ""
        cells = "".join(f'<td class="{c["mark"]}"{wide}>{html.escape(c["text"])}</td>'
                        for c in row["cells"])
        lines.append(f"<tr><th>{html.escape(row['quantity'])}</th>"
                     f"<td>{html.escape(row['paper'])}</td>{cells}</tr>")
    missing = "" if names else \
        '<p class="missing">no compression run at the paper\'s σ3 = 7 MPa among these runs</p>'
    legend = ('<p>Red: not reached by the run. Shaded italic: from a row not in equilibrium '
              "(curve.csv equilibrium 0, accepted on its Newton correction alone).</p>")
    return (f'<h2>The paper against csm</h2>{missing}<table class="comparison">'
            + "".join(lines) + f"</table>{legend}")


def run(args):
    missing = [r for r in args.runs if not os.path.isdir(r)]
    if missing:
        raise FileNotFoundError(f"not a run folder: {', '.join(missing)}")
    out = output_folder(args.out or default_out(args.runs[0]))
    page = Page()
    several = len(args.runs) > 1
    compared = []
    for number, run_folder in enumerate(args.runs):
        run_out = output_folder(os.path.join(out, f"run{number}")) if several else out
        compared.append(_run_section(page, run_folder, run_out, args))
    mohr = None
    if several:
        page.heading("Study")
        paper = ["--paper", args.paper] if args.paper else []
        page.tool("All curves", tool_plot_curve, args.runs + ["--out", out] + paper,
                  table_of=lambda s: s["runs"])
        mohr = page.tool("Mohr-Coulomb", tool_mohr_coulomb, args.runs + ["--out", out])
    page.parts.insert(0, _comparison(*comparison.table([c for c in compared if c], mohr)))
    path = os.path.join(out, "report.html")
    with open(path, "w", encoding="utf-8") as stream:
        stream.write(page.html("csm report: " + ", ".join(args.runs)))
    return {"tool": "report", "files": [path]}
