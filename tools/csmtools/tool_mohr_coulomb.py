"""mohr_coulomb: cohesion c and friction angle phi from the peaks of runs at several sigma3.

Peaks come from curve.csv files or run folders (the row of largest |q|: sigma1, sigma3 there)
and/or from `--points SIGMA3:Q` pairs in MPa. Fit sigma1 = A + B sigma3 by least squares
(compression positive): sin(phi) = (B - 1)/(B + 1), c = A / (2 sqrt(B)). Draws the Mohr circles
and the envelope tau = c + sigma_n tan(phi). Writes mohr_coulomb.png and mohr_coulomb.json.
"""
import argparse
import os

import numpy as np

from . import plotting
from .cli import locate
from .curve import read_curve, summarize_curve
from .mohr import MohrError, circles, fit_envelope
from .summary import output_folder, write_summary


def build_parser():
    parser = argparse.ArgumentParser(prog="mohr_coulomb", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="*", help="run folders or curve.csv files")
    parser.add_argument("--points", nargs="+", default=[], metavar="SIGMA3:Q",
                        help="peak points in MPa, e.g. 7:38")
    parser.add_argument("--out", default="post", help="output folder (default ./post)")
    return parser


def _parse_point(text):
    try:
        sigma3, q = (float(v) for v in text.split(":"))
    except ValueError:
        raise MohrError(f"--points {text!r}: expected SIGMA3:Q in MPa, e.g. 7:38") from None
    return sigma3 * 1e6, (sigma3 + q) * 1e6


def peak_points(args):
    """(sources, sigma3, sigma1) in Pa, major and minor principal stresses at each peak."""
    sources, s3, s1 = [], [], []
    for run in args.runs:
        path = locate(run, "curve.csv")
        summary = summarize_curve(read_curve(path))
        pair = sorted((summary["sigma3_at_peak_pa"], summary["sigma1_at_peak_pa"]))
        sources.append(path)
        s3.append(pair[0])
        s1.append(pair[1])
    for text in args.points:
        sigma3, sigma1 = _parse_point(text)
        sources.append(f"--points {text}")
        s3.append(sigma3)
        s1.append(sigma1)
    return sources, np.array(s3), np.array(s1)


def _draw(sigma3, sigma1, fit, path):
    figure, axes = plotting.new_figure(width=6.0, height=4.0)
    axis = axes[0, 0]
    centres, radii = circles(sigma3 / 1e6, sigma1 / 1e6)
    angle = np.linspace(0, np.pi, 200)
    for c, r, s3 in zip(centres, radii, sigma3 / 1e6):
        axis.plot(c + r * np.cos(angle), r * np.sin(angle), label=f"σ3 = {s3:g} MPa")
    sigma_n = np.linspace(0, float(np.max(centres + radii)) * 1.05, 50)
    phi = np.radians(fit["phi_deg"])
    axis.plot(sigma_n, fit["c"] / 1e6 + sigma_n * np.tan(phi), "k--",
              label=f"c = {fit['c'] / 1e6:.2f} MPa, φ = {fit['phi_deg']:.1f}°")
    axis.set(xlabel="σn (MPa)", ylabel="τ (MPa)", aspect="equal")
    axis.set_ylim(bottom=0)
    axis.grid(alpha=0.3)
    axis.legend(fontsize=8)
    return plotting.save(figure, path)


def run(args):
    sources, sigma3, sigma1 = peak_points(args)
    fit = fit_envelope(sigma3, sigma1)
    out = output_folder(args.out)
    figure_path = _draw(sigma3, sigma1, fit, os.path.join(out, "mohr_coulomb.png"))
    summary = {"tool": "mohr_coulomb", "c_mpa": fit["c"] / 1e6, "phi_deg": fit["phi_deg"],
               "A_pa": fit["A"], "B": fit["B"],
               "points": [{"source": s, "sigma3_pa": a, "sigma1_pa": b, "residual_pa": r}
                          for s, a, b, r in zip(sources, sigma3, sigma1, fit["residuals"])],
               "fit": "least squares sigma1 = A + B sigma3; sin(phi) = (B-1)/(B+1); "
                      "c = A/(2 sqrt(B))"}
    summary_path = os.path.join(out, "mohr_coulomb.json")
    summary["files"] = [figure_path, summary_path]
    write_summary(summary_path, summary)
    return summary
