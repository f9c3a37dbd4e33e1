"""tradeoffs: the speed-accuracy table of a study folder (jobs/tradeoffs.sh): one run folder
per variant, each compared with a reference variant. Over 250 lines because this docstring, 34
lines, is the table's documentation (--help prints it), and the table's columns share helpers.

A variant is a sub-folder of OUT_DIR holding curve.csv or variant.txt (the job's record of
its --set overrides and ranks); status.txt (exit status and seconds of the whole csm process,
also written by the job) says how it ended: completed (0), stopped (1: a load step fell below
solver.min_increment), timed out (124), failed (other), unfinished (no status.txt). Per variant:
  wall_s       sum of curve.csv's wall_s (load steps on the ranks used, failed attempts
               included; VE preparation excluded, it is in job_wall_s); wall_to_peak_s the
               same sum up to the row of the peak, the cost of the peak whatever follows it
  dem_steps    sum of curve.csv's dem_steps (every VE, failed attempts included), and
               dem_steps_to_peak the same up to the peak; dem_evaluations the gp evaluations
               that ran the DEM: exact, whatever the load of the machine (None for curves
               without these columns)
  newton       sum of the Newton iterations of the converged attempts
  steps        load steps, reached_strain the |axial strain| of the last one
  job_wall_s   seconds of the whole csm process (status.txt), load the machine's 1-minute
               load average before and after it
  peak q, strain at peak, plateau q (mean q over the last 20 % of the strain range; completed
               runs only): csmtools.curve.summarize_curve; peak_passed when q fell at least
               outcome.PEAK_DROP (2 %) below the peak after it, else the "peak" of a run that stopped
               on a rise or a flat top is only a lower bound
  band angle   inclination to the horizontal of the band at the last step of fields.h5
               (shear_band's analysis, csmtools/band.py), 'none' when it is not localised,
               'no fields.h5' when the run wrote none
and the relative error of each quantity against the reference, (x - x_ref) / |x_ref|.
The reference must have passed its peak. The Pareto front is taken over the variants that
passed their peak, in (cost to the peak, |error in peak q|): a variant is on it when no other
is at most as costly and at most as wrong, and better in one. The cost is dem_steps_to_peak
when every such variant has it (exact), else wall_to_peak_s. To the peak, not to the end,
because runs that stop in the post-peak drop spend their last seconds cutting steps.
Writes tradeoffs.json, tradeoffs.md (the table) and pareto.png.
"""
import argparse
import os

import numpy as np
from matplotlib.ticker import FuncFormatter

from . import plotting
from .band import BandError, is_localised
from .curve import WORK_COLUMNS, CurveError, read_curve, summarize_curve
from .fields import FieldsFile
from .outcome import job_status, key_values, last_line, passed_peak
from .summary import output_folder, write_summary
from .tool_shear_band import analyse
from .tool_shear_band import build_parser as shear_band_parser

COMPARED = ("peak_q_pa", "axial_strain_at_peak", "plateau_q_pa", "band_angle_deg")


class StudyError(CurveError):
    """A study folder whose runs cannot be compared."""


def build_parser():
    parser = argparse.ArgumentParser(prog="tradeoffs", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("study", help="study folder: one run folder per variant")
    parser.add_argument("--reference", default="finest",
                        help="variant the others are compared with (default: finest)")
    parser.add_argument("--out", help="output folder (default: STUDY/post)")
    return parser


def _band(folder):
    """('localised', inclination in deg) of the band at the last stored step of fields.h5,
    ('none', None) when the strain is not localised, ('no fields.h5', None) without the file."""
    path = os.path.join(folder, "fields.h5")
    if not os.path.isfile(path):
        return "no fields.h5", None
    with FieldsFile(path) as fields:
        step = fields.read_step(fields.resolve_step())
        try:
            result = analyse(fields, step, shear_band_parser().parse_args([folder]))
        except BandError:
            return "none", None
    if not is_localised(result["far"], result["peak"]):
        return "none", None
    return "localised", result["band"].inclination_deg


def measure(folder):
    """The numbers of one variant folder (module docstring)."""
    record_path = os.path.join(folder, "variant.txt")
    record = key_values(record_path) if os.path.isfile(record_path) else {}
    ended = job_status(folder)
    row = {"variant": os.path.basename(folder), "folder": folder,
           "changes": record.get("set", []), "np": int(record["np"][0]) if "np" in record else None,
           **ended,
           "message": last_line(os.path.join(folder, "log.txt")),
           "steps": 0, "band": "no curve", "wall_s": None, "wall_to_peak_s": None,
           "dem_steps": None, "dem_steps_to_peak": None, "dem_evaluations": None,
           "newton": None, "reached_strain": None, "peak_passed": False,
           **{key: None for key in COMPARED}}
    curve_path = os.path.join(folder, "curve.csv")
    if not os.path.isfile(curve_path):
        return row
    curve = read_curve(curve_path)
    summary = summarize_curve(curve)
    band, angle = _band(folder)
    peak = int(np.argmax(np.abs(curve["q"])))
    row.update(band=band, steps=summary["rows"], wall_s=float(np.sum(curve["wall_s"])),
               wall_to_peak_s=float(np.sum(curve["wall_s"][: peak + 1])),
               peak_passed=passed_peak(curve["q"]),
               newton=int(np.sum(curve["newton_iterations"])),
               reached_strain=abs(summary["final_axial_strain"]),
               peak_q_pa=summary["peak_q_pa"], axial_strain_at_peak=summary["axial_strain_at_peak"],
               plateau_q_pa=summary["residual_q_pa"] if ended["status"] == "completed" else None,
               band_angle_deg=angle)
    if all(column in curve for column in WORK_COLUMNS):
        row.update(dem_steps=int(np.sum(curve["dem_steps"])),
                   dem_steps_to_peak=int(np.sum(curve["dem_steps"][: peak + 1])),
                   dem_evaluations=int(np.sum(curve["dem_evaluations"])))
    return row


def relative_errors(row, reference):
    """(x - x_ref) / |x_ref| of each compared quantity; None where one is missing or x_ref = 0."""
    return {key: None if row[key] is None or not reference[key] else
            (row[key] - reference[key]) / abs(reference[key]) for key in COMPARED}


def on_front(row):
    """Whether a row competes for the Pareto front: its peak was passed and compared."""
    return row["peak_passed"] and row["error"]["peak_q_pa"] is not None


def cost_key(rows):
    """The cost the front is taken in: dem_steps_to_peak if every candidate has it."""
    candidates = [r for r in rows if on_front(r)]
    exact = candidates and all(r["dem_steps_to_peak"] is not None for r in candidates)
    return "dem_steps_to_peak" if exact else "wall_to_peak_s"


def pareto_front(rows):
    """Names of the rows that no other dominates in (cost to the peak, |peak error|)."""
    key = cost_key(rows)
    points = [(r["variant"], r[key], abs(r["error"]["peak_q_pa"])) for r in rows
              if on_front(r)]
    return [name for name, wall, err in points
            if not any(w <= wall and e <= err and (w < wall or e < err) for _, w, e in points)]


def variant_folders(study):
    if not os.path.isdir(study):
        raise FileNotFoundError(f"no study folder {study}")
    folders = sorted(os.path.join(study, name) for name in os.listdir(study)
                     if any(os.path.isfile(os.path.join(study, name, f))
                            for f in ("curve.csv", "variant.txt")))
    if not folders:
        raise StudyError(f"{study}: no variant folder (a sub-folder with curve.csv or variant.txt)")
    return folders


def _fmt(value, scale=1.0, digits=3):
    return "—" if value is None else f"{value * scale:.{digits}g}"


def _seconds(value):
    return "—" if value is None else f"{value:.0f}" if value >= 10 else f"{value:.2g}"


def _pct(value):
    return "—" if value is None else f"{100 * value:+.1f} %"


def _state(row):
    if row["reached_strain"] is None:
        return row["status"]
    ended = "" if row["status"] == "completed" else \
        f" at {100 * row['reached_strain']:.2f} %"
    return row["status"] + ended + ("" if row["peak_passed"] else ", peak not passed")


def table(rows, reference):
    """The markdown table of the study, one line per variant."""
    head = ("| variant | change | status | steps | Newton | wall s | to peak s | job s "
            "| load | DEM steps M | to peak M | VE evals | peak q MPa | err | ε at peak % | err | plateau q MPa | err | band ° | err "
            "| front |")
    lines = [head, "|" + " --- |" * (head.count("|") - 1)]
    for r in rows:
        e = r["error"]
        band = _fmt(r["band_angle_deg"]) if r["band"] == "localised" else r["band"]
        cells = [r["variant"] + (" (reference)" if r["variant"] == reference else ""),
                 ", ".join(r["changes"]) or "—", _state(r), str(r["steps"]),
                 _fmt(r["newton"], 1, 6), _seconds(r["wall_s"]), _seconds(r["wall_to_peak_s"]),
                 _seconds(r["job_wall_s"]),
                 "—" if r["load"] is None else "–".join(f"{x:.1f}" for x in r["load"]),
                 _fmt(r["dem_steps"], 1e-6), _fmt(r["dem_steps_to_peak"], 1e-6),
                 _fmt(r["dem_evaluations"], 1, 7), _fmt(r["peak_q_pa"], 1e-6),
                 _pct(e["peak_q_pa"]), _fmt(r["axial_strain_at_peak"], 100),
                 _pct(e["axial_strain_at_peak"]), _fmt(r["plateau_q_pa"], 1e-6),
                 _pct(e["plateau_q_pa"]), band, _pct(e["band_angle_deg"]),
                 "yes" if r["pareto"] else ""]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _label_offsets(axis, points, labels, fontsize=7):
    """Vertical offsets (points) that keep the labels of nearby markers from overlapping:
    each label goes to the first row below its marker that no earlier label occupies."""
    axis.figure.canvas.draw()
    scale = axis.figure.dpi / 72.0
    height, width = 1.3 * fontsize * scale, 0.6 * fontsize * scale
    placed, offsets = [], []
    for (x, y), text in zip(axis.transData.transform(points), labels):
        row = 0
        while any(abs(y - row * height - py) < height and x < px + pw and px < x + len(text) * width
                  for px, py, pw in placed):
            row += 1
        placed.append((x, y - row * height, len(text) * width))
        offsets.append(3 - row * height / scale)
    return offsets


def draw_pareto(rows, reference, path):
    """Cost to the peak (cost_key) against |error in peak q|, the front joined; the reference
    at 0. Runs that did not pass their peak are crosses (their peak is a lower bound)."""
    figure, axes = plotting.new_figure(width=7.5, height=5.0)
    axis = axes[0, 0]
    key = cost_key(rows)
    scale = 1e-6 if key == "dem_steps_to_peak" else 1.0  # DEM steps in millions
    shown = sorted((r for r in rows if r[key] is not None and
                    r["error"]["peak_q_pa"] is not None), key=lambda r: r[key])
    points = [(scale * r[key], 100 * abs(r["error"]["peak_q_pa"])) for r in shown]
    for r, point in zip(shown, points):
        axis.plot(*point, "o" if r["peak_passed"] else "x",
                  color="tab:red" if r["pareto"] else "0.35")
    front = sorted(point for r, point in zip(shown, points) if r["pareto"])
    if front:
        axis.step(*zip(*front), where="post", color="tab:red", linewidth=1, label="Pareto front")
        axis.legend(fontsize=8)
    axis.set_xscale("log")
    axis.xaxis.set_major_formatter(FuncFormatter(lambda value, _: f"{value:g}"))
    axis.set_yscale("symlog", linthresh=1.0)
    axis.set_ylim(0, 2 * max([error for _, error in points] + [1.0]))
    axis.margins(x=0.15)
    axis.set(xlabel="DEM steps of all VEs up to the peak (millions)" if scale != 1.0 else
             "wall time of the load steps up to the peak (s)",
             ylabel=f"|error in peak q| vs {reference} (%)")
    axis.grid(alpha=0.3, which="both")
    labels = [r["variant"] + ("" if r["peak_passed"] else " (peak not passed)") for r in shown]
    for point, text, dy in zip(points, labels, _label_offsets(axis, points, labels)):
        leader = dict(arrowstyle="-", color="0.6", linewidth=0.5) if dy < 0 else None
        axis.annotate(text, point, fontsize=7, xytext=(3, dy), textcoords="offset points",
                      arrowprops=leader)
    return plotting.save(figure, path)


def run(args):
    rows = [measure(folder) for folder in variant_folders(args.study)]
    by_name = {r["variant"]: r for r in rows}
    if args.reference not in by_name:
        raise StudyError(f"{args.study}: no reference variant '{args.reference}' "
                         f"(variants: {', '.join(by_name)})")
    reference = by_name[args.reference]
    if not reference["peak_passed"]:
        raise StudyError(f"reference variant '{args.reference}' did not pass its peak "
                         f"({_state(reference)}): nothing to compare with")
    for r in rows:
        r["error"] = relative_errors(r, reference)
    front = pareto_front(rows)
    for r in rows:
        r["pareto"] = r["variant"] in front
    out = output_folder(args.out or os.path.join(args.study, "post"))
    md_path = os.path.join(out, "tradeoffs.md")
    with open(md_path, "w", encoding="utf-8") as stream:
        stream.write(table(rows, args.reference))
    plot_path = draw_pareto(rows, args.reference, os.path.join(out, "pareto.png"))
    json_path = os.path.join(out, "tradeoffs.json")
    summary = {"tool": "tradeoffs", "study": args.study, "reference": args.reference,
               "variants": rows, "pareto_front": front, "pareto_cost": cost_key(rows),
               "definitions": {"error": "(x - x_ref) / |x_ref|",
                               "pareto": "variants past their peak not dominated in "
                                         "(pareto_cost, |error in peak q|)",
                               "plateau": "mean q over the last 20 % of the axial strain range",
                               "band_angle_deg": "inclination of the localised band at the "
                                                 "last step of fields.h5"},
               "files": [md_path, plot_path, json_path]}
    write_summary(json_path, summary)
    return summary
