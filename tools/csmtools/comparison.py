"""The paper against csm: the table at the top of a report.

One column per compression run at the paper's confinement (sigma3 = 7 MPa, within 1 %), and
a row per quantity of the paper: how the run ended, peak q, axial strain at the peak, plateau q
(mean over 5-7 %, where the paper's curve is flat; "not reached" when the run did not get to
7 %), the band's inclination and the largest void ratio in its core (at the last stored step),
and c, phi of the Mohr-Coulomb fit when the report has a sweep. Each cell is a text and a mark:
'off' when the value comes from a row not in equilibrium (curve.csv equilibrium 0), 'short'
when the run did not get there (stopped, peak not passed, plateau not reached, no band), ''
otherwise.
"""
import numpy as np

from .curve import PAPER, plateau
from .outcome import passed_peak

REFERENCE = PAPER["compression"]


def at_paper_confinement(summary):
    """Whether a curve summary (summarize_curve) is a compression run at the paper's sigma3."""
    return summary["peak_q_pa"] > 0 and \
        abs(summary["sigma3_at_peak_pa"] - REFERENCE["sigma3_pa"]) <= 0.01 * REFERENCE["sigma3_pa"]


def _cell(text, mark=""):
    return {"text": text, "mark": mark}


def _percent(strain):
    return f"{100 * strain:.4g} %"


def _ended(run):
    outcome = run["outcome"]
    if outcome["complete"]:
        return _cell(f"completed at {_percent(outcome['reached_strain'])}")
    target = outcome["final_axial_strain"]
    of = f" of the scene's {_percent(target)}" if target is not None else ""
    exit_status = "" if outcome["exit_status"] is None else f" (exit {outcome['exit_status']})"
    message = f": {outcome['message']}" if outcome["message"] else ""
    return _cell(f"{outcome['status']} at {_percent(outcome['reached_strain'])}{of}"
                 f"{exit_status}{message}", "short")


def _peak(run, text):
    """A peak cell: marked short when q has not fallen after it, off when its row was not in
    equilibrium."""
    curve = run["curve"]
    row = int(np.argmax(np.abs(curve["q"])))
    notes, mark = [], ""
    if not passed_peak(curve["q"]):
        notes, mark = ["the largest q reached; q did not fall after it, so not a peak"], "short"
    if "equilibrium" in curve and curve["equilibrium"][row] != 1:
        notes, mark = notes + ["that row is not in equilibrium"], "off"
    return _cell(text + (f" ({'; '.join(notes)})" if notes else ""), mark)


def _plateau(run):
    found = plateau(run["curve"], REFERENCE["plateau_strains"])
    if found is None:
        return _cell(f"not reached (the run ended at {_percent(run['outcome']['reached_strain'])})",
                     "short")
    text = f"{found['q_pa'] / 1e6:.1f} MPa ({found['rows']} rows)"
    if found["rows_not_in_equilibrium"]:
        return _cell(text + f", {found['rows_not_in_equilibrium']} of them not in equilibrium",
                     "off")
    return _cell(text)


def _band(run):
    band = run["band"]
    if band is None:
        return _cell("not available (the run's Shear band section says why)", "short")
    where = f"at {_percent(band['axial_strain'])} (step {band['step']})"
    if not band["localised"]:
        return _cell(f"no localised band {where}", "short")
    resolution = band.get("resolution_deg")
    spread = f" ± {resolution:.0f}° (one gp spacing over the band)" if resolution else ""
    return _cell(f"{band['inclination_deg']:.1f}°{spread} {where}")


def _core(run):
    sections = run["sections"]
    if sections is None:
        return _cell("no sections: no localised band", "short")
    return _cell(f"{sections['core_max_void_ratio']:.3f} at "
                 f"{_percent(sections['axial_strain'])} (largest over "
                 f"{len(sections['sections'])} sections)")


def _mohr(mohr):
    if mohr is None:
        return _cell("no sweep: the runs span fewer than two confining pressures", "short")
    return _cell(f"{mohr['c_mpa']:.2f} MPa, {mohr['phi_deg']:.1f}° "
                 f"({len(mohr['points'])} peaks)")


def table(runs, mohr):
    """(names of the compared runs, rows): each row a dict with quantity, paper and cells (one
    per compared run, or for the study-wide c, phi a single cell and wide True). `runs` holds, per run of the
    report: name, curve (read_curve), summary (summarize_curve), outcome (run_outcome), band
    (shear_band summary or None) and sections (band_sections summary or None)."""
    compared = [r for r in runs if at_paper_confinement(r["summary"])]
    per_run = (
        ("how the run ended", "to 7 %", _ended),
        ("peak q", f"{REFERENCE['peak_q_pa'] / 1e6:.0f} MPa",
         lambda r: _peak(r, f"{r['summary']['peak_q_mpa']:.1f} MPa")),
        ("axial strain at the peak", _percent(REFERENCE["axial_strain_at_peak"]),
         lambda r: _peak(r, _percent(r["summary"]["axial_strain_at_peak"]))),
        ("plateau q, mean over 5–7 %", f"≈ {REFERENCE['plateau_q_pa'] / 1e6:.0f} MPa", _plateau),
        ("band inclination to the horizontal", f"≈ {REFERENCE['band_inclination_deg']:.0f}°",
         _band),
        ("largest void ratio in the band core", f"≈ {REFERENCE['core_max_void_ratio']}", _core),
    )
    rows = [{"quantity": q, "paper": p, "cells": [make(r) for r in compared]}
            for q, p, make in per_run] if compared else []
    rows.append({"quantity": "Mohr–Coulomb c, φ",
                 "paper": f"{REFERENCE['c_mpa']} MPa, {REFERENCE['phi_deg']:.0f}°",
                 "cells": [_mohr(mohr)], "wide": True})
    return [r["name"] for r in compared], rows
