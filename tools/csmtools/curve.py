"""curve.csv of a run: reading, the summary of a stress-strain curve, the paper's reference.

Columns (DESIGN.md): step, axial_strain, q, p, sigma1, sigma3, volumetric_strain,
newton_iterations, wall_s, dem_steps, dem_evaluations (the last three: the step's cost; the
DEM work is optional, so curves written before it was added still load), residual_ratio
(|R_free| / |f_boundary| of the accepted state) and equilibrium (1 when the row met the
acceptance test; both optional likewise), rupture_passes, and under dem.solver implicit or
auto implicit_evaluations, implicit_iterations and fallbacks (the gp evaluations the implicit
increment answered, its Newton corrections, the evaluations that fell back on the DEM; optional
likewise), and avalanches (the evaluations that avalanched under dem.avalanche_windows;
optional likewise). Stresses in
Pa, compression positive; q = sigma1 - sigma3 < 0 and axial_strain < 0 in extension; strains
as fractions.
"""
import csv

import numpy as np

COLUMNS = ("step", "axial_strain", "q", "p", "sigma1", "sigma3", "volumetric_strain",
           "newton_iterations", "wall_s")
# The VE work of each step, read when present (curves of older csm versions lack it).
WORK_COLUMNS = ("dem_steps", "dem_evaluations")
# The equilibrium of each accepted step, read when present (older curves lack it).
EQUILIBRIUM_COLUMNS = ("residual_ratio", "equilibrium")
# Where the VE work went under the implicit solver, read when present (older curves lack it).
IMPLICIT_COLUMNS = ("implicit_evaluations", "implicit_iterations", "fallbacks", "avalanches")

# The paper's biaxial compression at sigma3 = 7 MPa: peak and residual plateau (Fig. 5a; the
# plateau is read over 5-7 %, where the paper's curve is flat), the band's inclination to the
# horizontal (Fig. 7), the largest void ratio in its core (Fig. 9), c and phi of its numerical
# Mohr-Coulomb fit (Fig. 6).
PAPER = {
    "compression": {"peak_q_pa": 38e6, "axial_strain_at_peak": 0.022, "plateau_q_pa": 20e6,
                    "plateau_strains": (0.05, 0.07), "sigma3_pa": 7e6,
                    "band_inclination_deg": 51.0, "core_max_void_ratio": 0.3,
                    "c_mpa": 2.94, "phi_deg": 40.0},
}


class CurveError(ValueError):
    """A curve.csv that cannot be read as one."""


def read_curve(path):
    """Returns a dict of numpy arrays, one per column of curve.csv (COLUMNS, and WORK_COLUMNS,
    EQUILIBRIUM_COLUMNS and IMPLICIT_COLUMNS when the file has them), in row order."""
    with open(path, newline="", encoding="utf-8") as stream:
        reader = csv.DictReader(stream)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise CurveError(f"{path}: not a csm curve.csv, missing column(s) {', '.join(missing)}")
        columns = COLUMNS + tuple(c for c in WORK_COLUMNS + EQUILIBRIUM_COLUMNS + IMPLICIT_COLUMNS
                                  if c in reader.fieldnames)
        rows = list(reader)
    if not rows:
        raise CurveError(f"{path}: curve.csv has no data row")
    try:
        return {c: np.array([float(r[c]) for r in rows]) for c in columns}
    except ValueError as error:
        raise CurveError(f"{path}: non-numeric value in curve.csv ({error})") from None


def equilibrium_summary(curve):
    """How many rows were not in equilibrium (accepted on their correction alone, or from a
    checkpoint older than the test) and the largest residual ratio; None without the columns."""
    if "equilibrium" not in curve:
        return None
    out_of_balance = curve["equilibrium"] != 1
    ratios = curve["residual_ratio"][np.isfinite(curve["residual_ratio"])]
    return {"rows_not_in_equilibrium": int(np.count_nonzero(out_of_balance)),
            "steps_not_in_equilibrium": curve["step"][out_of_balance].astype(int).tolist(),
            "largest_residual_ratio": float(np.max(ratios)) if ratios.size else float("nan")}


def summarize_curve(curve, residual_fraction=0.2, modulus_fraction=0.3):
    """Peak, residual and initial modulus of a q-axial strain curve.

    peak: the row of largest |q| (q < 0 in extension keeps its sign);
    residual: the mean q over the rows whose |axial strain| lies in the last
      `residual_fraction` of the strain range reached;
    initial modulus: least-squares slope dq/d(axial strain) through the rows before the peak
      with |q| <= modulus_fraction * |q_peak| (at least the first two rows).
    """
    eps, q = curve["axial_strain"], curve["q"]
    peak = int(np.argmax(np.abs(q)))
    reach = np.max(np.abs(eps))
    last = np.abs(eps) >= (1.0 - residual_fraction) * reach
    early = np.flatnonzero(np.abs(q[: peak + 1]) <= modulus_fraction * abs(q[peak]))
    if early.size < 2:
        early = np.arange(min(2, eps.size))
    modulus = float(np.polyfit(eps[early], q[early], 1)[0]) if early.size >= 2 and \
        np.ptp(eps[early]) > 0 else float("nan")
    return {
        "rows": int(eps.size),
        "peak_q_pa": float(q[peak]),
        "peak_q_mpa": float(q[peak]) / 1e6,
        "axial_strain_at_peak": float(eps[peak]),
        "sigma3_at_peak_pa": float(curve["sigma3"][peak]),
        "sigma1_at_peak_pa": float(curve["sigma1"][peak]),
        "residual_q_pa": float(np.mean(q[last])),
        "residual_q_mpa": float(np.mean(q[last])) / 1e6,
        "initial_modulus_pa": modulus,
        "final_axial_strain": float(eps[-1]),
        "definitions": {
            "peak": "row of largest |q|",
            "residual": f"mean q over the last {residual_fraction:.0%} of the axial strain range",
            "initial_modulus": f"least-squares dq/d(eps11) before the peak, |q| <= "
                               f"{modulus_fraction:.0%} of the peak",
        },
    }


def plateau(curve, strains):
    """Mean q over the rows with |axial strain| in [strains[0], strains[1]] and how many of them
    are not in equilibrium, or None when the curve did not reach strains[1]."""
    eps = np.abs(curve["axial_strain"])
    if eps.max() < strains[1] * (1 - 1e-9):
        return None
    rows = (eps >= strains[0]) & (eps <= strains[1] * (1 + 1e-9))
    off = curve["equilibrium"][rows] != 1 if "equilibrium" in curve else np.zeros(0, bool)
    return {"q_pa": float(np.mean(curve["q"][rows])), "rows": int(np.count_nonzero(rows)),
            "rows_not_in_equilibrium": int(np.count_nonzero(off))}
