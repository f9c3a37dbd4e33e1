"""The figures of one run that tools/increment_convergence compares with another run's: read
from its curve.csv, fields.h5, status.txt and post/check_equilibrium.json.

Rules (also written into the summary, DEFINITIONS): a strain is reached by a curve when some row
has |axial strain| at or past it; a field figure at a strain is read at the first stored step of
fields.h5 (in step order) at or past it; q at a strain is interpolated linearly between the
last row before and the first row at or past it; the peak is the row of largest |q| and counts
only when q falls outcome.PEAK_DROP below it after it; the band is tools/shear_band's axis
(csmtools/band.py), its angle the inclination to the horizontal, compared only when localised.
An absent figure is None with a note saying why (not reached, peak not passed, no band, no
fields.h5).
"""
import csv
import json
import os

import numpy as np

from . import band as geometry
from . import sections as micro
from .course import band_course, weak_block_centre
from .curve import equilibrium_summary, plateau, read_curve, summarize_curve
from .fields import FieldsFile, element_size
from .outcome import passed_peak, run_outcome, stored_scene

# The columns of curve.csv that describe the state of a row; every other integer-valued
# column is a count of work and is summed over the rows (wall_s is summed too).
STATE_COLUMNS = ("step", "axial_strain", "q", "p", "sigma1", "sigma3", "volumetric_strain",
                 "residual_ratio", "equilibrium", "wall_s")
REACHED = 1 - 1e-9  # a row at 0.0699999999 has reached 7 %
DEFINITIONS = {
    "reached": "some row (stored step) has |axial strain| >= the strain",
    "field_step": "the first stored step of fields.h5 at or past the strain",
    "q_at": "q interpolated linearly between the last row before and the first row at or past "
            "the strain",
    "peak": "row of largest |q|, a peak only when q falls 2 % below it after it "
            "(outcome.passed_peak)",
    "plateau": "mean q over the rows in the plateau's strain range (curve.plateau)",
    "broken_bonds": "mean over the gps of fields.h5's broken_bonds at the field step",
    "band": "tools/shear_band's axis (csmtools/band.py): inclination to the horizontal, "
            "resolution atan(gp spacing / band length); only a localised band counts",
    "core": "band_sections' three sections (csmtools/sections.py): mean e and Zc over the "
            "zone-I gps of the three sections together, and the largest e",
    "costs": "sums over curve.csv's rows; wall_s = the load steps' time, job_wall_s = the "
             "whole csm process (status.txt)",
}


def absent(note):
    return {"value": None, "note": note}


def first_at(strains, target):
    """Index of the first entry with |strain| at or past `target`, None when none is."""
    hits = np.flatnonzero(np.abs(np.asarray(strains)) >= target * REACHED)
    return int(hits[0]) if hits.size else None


def q_at(curve, strain):
    row = first_at(curve["axial_strain"], strain)
    if row is None:
        return absent("not reached")
    eps, q = np.abs(curve["axial_strain"]), curve["q"]
    if row == 0 or eps[row] == eps[row - 1]:
        return {"value": float(q[row]), "row": row}
    t = (strain - eps[row - 1]) / (eps[row] - eps[row - 1])
    return {"value": float(q[row - 1] + t * (q[row] - q[row - 1])), "row": row}


def peak_figures(curve):
    """Peak q and the strain at it, both absent when the peak was not passed."""
    summary = summarize_curve(curve)
    if not passed_peak(curve["q"]):
        return absent("peak not passed"), absent("peak not passed")
    step = int(curve["step"][int(np.argmax(np.abs(curve["q"])))])
    return ({"value": summary["peak_q_pa"], "step": step},
            {"value": summary["axial_strain_at_peak"], "step": step})


def all_columns(path):
    """Every column of curve.csv as floats (a non-numeric cell is nan), in header order."""
    with open(path, newline="", encoding="utf-8") as stream:
        reader = csv.DictReader(stream)
        rows = list(reader)
        names = reader.fieldnames or []

    def number(text):
        try:
            return float(text)
        except (TypeError, ValueError):
            return float("nan")
    return {name: np.array([number(r[name]) for r in rows]) for name in names}


def costs(path, curve):
    """Rows, wall time and the sum of every count column of curve.csv; the equilibrium."""
    out = {"rows": int(curve["step"].size), "wall_s": float(np.sum(curve["wall_s"])),
           "counts": {}, "not_summed": []}
    for name, values in all_columns(path).items():
        if name in STATE_COLUMNS:
            continue
        if np.all(np.isfinite(values)) and np.all(values == np.round(values)):
            out["counts"][name] = int(np.sum(values))
        else:
            out["not_summed"].append(name)
    balance = equilibrium_summary(curve)
    out["largest_residual_ratio"] = None if balance is None else balance["largest_residual_ratio"]
    out["all_in_equilibrium"] = None if balance is None else \
        balance["rows_not_in_equilibrium"] == 0
    return out


def independent_check(run):
    """What tools/check_equilibrium found for the run (RUN/post/check_equilibrium.json)."""
    path = os.path.join(run, "post", "check_equilibrium.json")
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as stream:
        found = json.load(stream)
    return {"failed": bool(found.get("failed")), "steps": len(found.get("steps", [])),
            "largest_difference": found.get("largest_difference"), "file": path}


def step_at(fields, strain):
    """The first stored step (in step order) at or past `strain`, None when none is."""
    rows = fields.step_attributes()
    index = first_at([r[2] for r in rows], strain)
    return None if index is None else fields.read_step(rows[index][0])


def bonds_at(fields, strain):
    step = step_at(fields, strain)
    if step is None:
        return absent("not reached")
    return {"value": float(np.mean(step["broken_bonds"])), "step": int(step["step"]),
            "axial_strain": float(step["axial_strain"])}


def band_at(fields, strain, configuration, scene):
    """The band's inclination, resolution and course at the field step of `strain`."""
    step = step_at(fields, strain)
    if step is None:
        return absent("not reached")
    where = {"step": int(step["step"]), "axial_strain": float(step["axial_strain"])}
    try:
        located = micro.locate_band(fields, step, configuration)
    except geometry.BandError as error:
        return {**absent("no band"), **where, "reason": str(error)}
    band = located.band
    weak = weak_block_centre(scene, located.nodes, fields.elements)
    size = element_size(located.nodes, fields.elements)
    return {"value": band.inclination_deg, **where, "angle_deg": band.angle_deg,
            "resolution_deg": geometry.angular_resolution_deg(band, located.points),
            **band_course(band, located.nodes, size, weak)}


def core_at(fields, strain, configuration):
    """Mean e and Zc of the band core (zone I of band_sections' three sections) and its
    largest e, at the field step of `strain`."""
    step = step_at(fields, strain)
    if step is None:
        return absent("not reached")
    try:
        located = micro.locate_band(fields, step, configuration)
        strip = element_size(located.nodes, fields.elements)
        _, sections = micro.sections_across(located, step, micro.section_fractions(3), strip)
    except geometry.BandError as error:
        return {**absent("no band"), "step": int(step["step"]), "reason": str(error)}
    core = [s for s in sections if s["dilating"]]
    e = np.concatenate([s["void_ratio"][s["zone"] == 1] for s in core] or [np.zeros(0)])
    zc = np.concatenate([s["cohesive_coordination"][s["zone"] == 1] for s in core]
                        or [np.zeros(0)])
    if e.size == 0:
        return {**absent("no dilating section"), "step": int(step["step"])}
    return {"value": float(np.mean(e)), "cohesive_coordination": float(np.mean(zc)),
            "largest_void_ratio": float(max(s["core_max_void_ratio"] for s in core)),
            "gps": int(e.size), "step": int(step["step"]),
            "axial_strain": float(step["axial_strain"])}


def field_figures(run, strains, configuration):
    """The fields.h5 figures (broken bonds, bands, core); every one absent without the file."""
    path = os.path.join(run, "fields.h5")
    if not os.path.isfile(path):
        missing = absent("no fields.h5")
        return {"bonds": [missing] * len(strains.bonds), "band": [missing] * len(strains.band),
                "core": missing}
    scene = stored_scene(run)
    with FieldsFile(path) as fields:
        return {"bonds": [bonds_at(fields, s) for s in strains.bonds],
                "band": [band_at(fields, s, configuration, scene) for s in strains.band],
                "core": core_at(fields, strains.core, configuration)}


def measure(run, curve_path, strains, configuration):
    """Every figure of one run (module docstring); `strains` holds the strains (fractions) at
    which they are read: bonds, band, q (lists), core, plateau (low, high)."""
    curve = read_curve(curve_path)
    reached = float(np.max(np.abs(curve["axial_strain"])))
    peak_q, peak_strain = peak_figures(curve)
    level = plateau(curve, strains.plateau)
    return {"folder": run, "outcome": run_outcome(run, reached),
            "peak_q": peak_q, "peak_strain": peak_strain,
            "plateau": absent("not reached") if level is None else
            {"value": level["q_pa"], "rows": level["rows"],
             "rows_not_in_equilibrium": level["rows_not_in_equilibrium"]},
            "q_at": [q_at(curve, s) for s in strains.q],
            **field_figures(run, strains, configuration),
            "costs": costs(curve_path, curve), "check_equilibrium": independent_check(run)}
