#!/usr/bin/python3
"""The halving table of the explicit scheme's rate check (jobs/rate-convergence.sh): one column
per run at inertial number I, I/2, ...; per quantity its value and, against the run at twice the
rate, whether it moved within the bound (peak 2 %, strain at the peak 0.1 % of strain, plateau
over 5-7 % 3 %, broken bonds at 0.75 / 1 / 2.2 % 5 %, band angle at 4 / 7 % max(2 deg, the
band's angular resolution)). Also the largest kinetic-energy ratio (mesh + VEs over the external
work, after the rate's start), the largest out-of-balance ratio before the peak, and the cost.
With --plot, also the trade as a figure: peak and plateau against I (LABEL "I = <value>"), and
the cost as DEM steps per VE (exact, where wall times on a shared machine are not).
    usage: rate_convergence_table.py [--plot PNG] RUN_DIR[:LABEL] ...   (fastest first)"""
import csv
import json
import os
import subprocess
import sys

import numpy as np

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools")
sys.path.insert(0, TOOLS)
from csmtools.fields import FieldsFile  # noqa: E402


def read_rows(path):
    with open(path, newline="", encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def band_angle(run, strain_percent):
    """The band's inclination in the reference configuration, as VALIDATION's figures are."""
    out = os.path.join(run, "post", f"band_{strain_percent:g}")
    done = subprocess.run([os.path.join(TOOLS, "shear_band"), run, "--strain", str(strain_percent),
                           "--configuration", "reference", "--out", out],
                          capture_output=True, text=True)
    if done.returncode != 0:
        return None
    with open(os.path.join(out, "shear_band.json"), encoding="utf-8") as stream:
        band = json.load(stream)
    return band["inclination_deg"], band["resolution_deg"], band["axial_strain"]


def summarize(run):
    c = read_rows(os.path.join(run, "curve.csv"))
    eps, q = c["axial_strain"], c["q"]
    peak = int(np.argmax(q))
    plateau = (eps >= 0.05) & (eps <= 0.07 * (1 + 1e-9))
    s = {"peak": q[peak], "strain_at_peak": eps[peak], "reached": eps[-1],
         "plateau": float(np.mean(q[plateau])) if eps[-1] >= 0.07 * (1 - 1e-9) else None,
         "largest_ratio_before_peak": float(np.max(c["residual_ratio"][:peak + 1])),
         "wall_s": float(np.sum(c["wall_s"])), "macro_steps": int(np.sum(c["newton_iterations"])),
         "dem_steps": float(np.sum(c["dem_steps"]))}
    started = c["external_work"] > 0.05 * np.max(c["external_work"])
    kinetic = (c["kinetic_energy"] + c["ve_kinetic_energy"]) / np.where(started, c["external_work"], 1)
    s["kinetic_ratio"] = float(np.max(kinetic[started]))
    with FieldsFile(os.path.join(run, "fields.h5")) as fields:
        gps = len(fields.gauss_points)
        s["dem_steps_per_ve"] = s["dem_steps"] / gps
        for strain in (0.0075, 0.01, 0.022):
            name = fields.nearest_step(strain)
            step = fields.read_step(name)
            s[f"bonds_{strain}"] = float(np.sum(step["broken_bonds"])) \
                if abs(step["axial_strain"] - strain) < 1e-3 else None
    for strain in (4, 7):
        s[f"band_{strain}"] = band_angle(run, strain) if eps[-1] >= strain / 100 * (1 - 1e-3) else None
    return s


def moved(a, b, kind):
    """(text, within) of quantity b (the slower run) against a."""
    if a is None or b is None:
        return "n/a", None
    if kind == "band":
        bound = max(2.0, a[1], b[1])
        return f"{b[0] - a[0]:+.1f}° (bound {bound:.1f}°)", abs(b[0] - a[0]) <= bound
    if kind == "strain":
        return f"{100 * (b - a):+.3f} %", abs(b - a) <= 1e-3
    bound = {"peak": 0.02, "plateau": 0.03, "bonds": 0.05}[kind]
    change = (b - a) / abs(a) if a else float("inf")
    return f"{100 * change:+.1f} %", abs(change) <= bound


def plot_trade(summaries, path):
    """Peak and plateau q against I (log scale), the DEM steps per VE on the right axis."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rate = [float(label.split("=")[-1]) for label, _ in summaries]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.plot(rate, [s["peak"] / 1e6 for _, s in summaries], "o-", label="peak q")
    plateau = [(r, s["plateau"] / 1e6) for r, (_, s) in zip(rate, summaries) if s["plateau"]]
    if plateau:
        ax.plot(*zip(*plateau), "s-", label="plateau q (5-7 %)")
    ax.set_xscale("log")
    ax.set_xlabel("inertial number I of the loading")
    ax.set_ylabel("q (MPa)")
    cost = ax.twinx()
    cost.plot(rate, [s["dem_steps_per_ve"] for _, s in summaries], "k^--",
              label="DEM steps per VE (right)")
    cost.set_yscale("log")
    cost.set_ylabel("DEM steps per VE")
    lines = ax.get_legend_handles_labels()[0] + cost.get_legend_handles_labels()[0]
    ax.legend(lines, [line.get_label() for line in lines], loc="center right")
    ax.set_title("FBS02 under the explicit scheme: the rate's trade")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(args):
    plot = None
    if args[:1] == ["--plot"]:
        plot, args = args[1], args[2:]
    runs = [(a.split(":")[0], a.split(":")[1] if ":" in a else a) for a in args]
    summaries = [(label, summarize(run)) for run, label in runs]
    if plot:
        plot_trade(summaries, plot)
    quantities = [("peak q (MPa)", "peak", "peak", lambda v: f"{v / 1e6:.2f}"),
                  ("strain at peak", "strain_at_peak", "strain", lambda v: f"{100 * v:.3f} %"),
                  ("plateau 5-7 % (MPa)", "plateau", "plateau", lambda v: f"{v / 1e6:.2f}")]
    quantities += [(f"broken bonds at {100 * e:g} %", f"bonds_{e}", "bonds", lambda v: f"{v:.0f}")
                   for e in (0.0075, 0.01, 0.022)]
    quantities += [(f"band angle at {e} %", f"band_{e}", "band",
                    lambda v: f"{v[0]:.1f}° ± {v[1]:.1f}°") for e in (4, 7)]
    print("| quantity | " + " | ".join(label for label, _ in summaries) + " |")
    print("| --- |" + " --- |" * len(summaries))
    verdicts = []
    for title, key, kind, fmt in quantities:
        cells = []
        for k, (_, s) in enumerate(summaries):
            value = s[key]
            text = "n/a" if value is None else fmt(value)
            if k > 0:
                change, within = moved(summaries[k - 1][1][key], value, kind)
                text += f" ({change}{'' if within is None else ', ok' if within else ', MOVED'})"
                verdicts.append(within)
            cells.append(text)
        print(f"| {title} | " + " | ".join(cells) + " |")
    for title, key, fmt in (("reached", "reached", lambda v: f"{100 * v:.2f} %"),
                            ("largest KE / W_ext", "kinetic_ratio", lambda v: f"{v:.2e}"),
                            ("largest inertia ratio before the peak", "largest_ratio_before_peak",
                             lambda v: f"{v:.2e}"),
                            ("macro steps", "macro_steps", lambda v: f"{v}"),
                            ("DEM steps per VE", "dem_steps_per_ve", lambda v: f"{v:.0f}"),
                            ("wall time of the rows (s)", "wall_s", lambda v: f"{v:.0f}")):
        print(f"| {title} | " + " | ".join(fmt(s[key]) for _, s in summaries) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
