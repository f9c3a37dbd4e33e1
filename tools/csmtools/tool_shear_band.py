"""shear_band: locate the shear band of a step, its orientation and thickness, and the micro
profiles across it (the paper's Figs. 8-10).

The band is detected from the von Mises strain of the gps (criterion in csmtools/band.py and in
the summary): axis by a weighted principal-axis fit of the most strained gps, orientation to the
horizontal in degrees, thickness from the zone-I area. Three sections perpendicular to the axis
(default at 1/4, 1/2, 3/4 of its chord) collect the gps within `--section-width`/2 of each
section line; void ratio e and cohesive coordination Zc are plotted against the signed distance
to the axis, coloured by zone I (core), II (adjacent), III (outside). Writes band_map.png,
band_profiles.png and shear_band.json.
"""
import argparse
import os

import numpy as np

from . import band as geometry
from . import plotting
from .cli import add_step_arguments, default_out, locate, requested_step
from .fields import (FieldsFile, element_polygons, gauss_point_quadrants,
                     polygon_areas)
from .sections import detect_step_band
from .summary import output_folder, write_summary

ZONE_COLOURS = {1: "tab:red", 2: "tab:orange", 3: "tab:blue"}
ZONE_NAMES = {1: "I core", 2: "II adjacent", 3: "III outside"}


def build_parser():
    parser = argparse.ArgumentParser(prog="shear_band", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_step_arguments(parser)
    parser.add_argument("--quantile", type=float, default=0.8,
                        help="strain quantile above which gps define the band (default 0.8)")
    parser.add_argument("--sections", type=float, nargs="+", default=[0.25, 0.5, 0.75],
                        help="positions of the sections as fractions of the band chord")
    parser.add_argument("--section-width", type=float,
                        help="width of the strip of gps per section (m; default 1.5 gp spacings)")
    return parser


def analyse(fields, step, args):
    """Band, zones and sections of one step: the numbers of the summary."""
    if not 0.0 < args.quantile < 1.0:
        raise geometry.BandError(f"--quantile {args.quantile} is not inside (0, 1)")
    located = detect_step_band(fields, step, args.configuration, args.quantile)
    band, nodes, points = located.band, located.nodes, located.points
    far, peak = located.far, located.peak
    vm = step["von_mises_strain"]
    zones = geometry.classify_zones(vm, far, peak)
    areas = polygon_areas(gauss_point_quadrants(nodes, fields.elements))
    thickness = geometry.band_thickness(band, zones, areas)
    spacing = float(np.sqrt(np.mean(areas)))
    width = args.section_width or 1.5 * spacing
    distance = band.signed_distance(points)
    sections = []
    for fraction in args.sections:
        rows = geometry.section(band, points, fraction, width / 2)
        sections.append({"fraction": fraction, "centre": band.point_at(fraction),
                         "gp": rows, "distance": distance[rows],
                         "void_ratio": step["void_ratio"][rows],
                         "cohesive_coordination": step["cohesive_coordination"][rows],
                         "von_mises_strain": vm[rows], "zone": zones[rows]})
    zone_means = {ZONE_NAMES[z]: {"gps": int(np.sum(zones == z)),
                                  "void_ratio": float(np.mean(step["void_ratio"][zones == z])),
                                  "cohesive_coordination":
                                      float(np.mean(step["cohesive_coordination"][zones == z]))}
                  for z in (1, 2, 3) if np.any(zones == z)}
    return {"band": band, "nodes": nodes, "points": points, "zones": zones, "far": far,
            "peak": peak, "thickness": thickness, "section_width": width,
            "sections": sections, "zone_means": zone_means}


def _draw_map(fields, step, result, path):
    figure, axes = plotting.new_figure(width=4.0, height=6.0)
    axis = axes[0, 0]
    quads = gauss_point_quadrants(result["nodes"], fields.elements)
    colours = plotting.draw_polygons(axis, quads, step["von_mises_strain"])
    plotting.draw_outline(axis, element_polygons(result["nodes"], fields.elements),
                          colors="white", linewidths=0.3)
    band = result["band"]
    ends = np.array([band.point_at(0.0), band.point_at(1.0)])
    axis.plot(ends[:, 0], ends[:, 1], "w--", linewidth=1.5)
    half = 0.5 * max(band.length / 3, 3 * result["thickness"])
    for number, s in enumerate(result["sections"], start=1):
        a, b = s["centre"] - half * band.normal, s["centre"] + half * band.normal
        axis.plot([a[0], b[0]], [a[1], b[1]], "k-", linewidth=1.2)
        axis.annotate(f"{number}-{number}", b, fontsize=8)
    clear = "" if geometry.is_localised(result["far"], result["peak"]) else " (no clear band)"
    axis.set_title(f"band {band.inclination_deg:.1f}° to horizontal, step {step['step']}{clear}",
                   fontsize=9)
    plotting.colorbar(figure, colours, axis, "von Mises strain")
    return plotting.save(figure, path)


def _draw_profiles(result, path):
    figure, axes = plotting.new_figure(columns=len(result["sections"]), rows=2, width=3.4,
                                       height=3.0)
    for column, s in enumerate(result["sections"]):
        for row, (key, label) in enumerate((("void_ratio", "void ratio e"),
                                            ("cohesive_coordination", "Zc"))):
            axis = axes[row, column]
            axis.plot(1e3 * s["distance"], s[key], "-", color="0.6", linewidth=0.8)
            for zone in (1, 2, 3):
                mask = s["zone"] == zone
                axis.plot(1e3 * s["distance"][mask], s[key][mask], "o", markersize=4,
                          color=ZONE_COLOURS[zone], label=ZONE_NAMES[zone])
            axis.set(xlabel="distance to band axis x_SB (mm)", ylabel=label)
            axis.grid(alpha=0.3)
            if row == 0:
                axis.set_title(f"section {column + 1}-{column + 1}", fontsize=9)
    axes[0, 0].legend(fontsize=7)
    return plotting.save(figure, path)


def run(args):
    path = locate(args.run, "fields.h5")
    out = output_folder(args.out or default_out(args.run))
    with FieldsFile(path) as fields:
        step = requested_step(fields, args)
        result = analyse(fields, step, args)
        map_path = _draw_map(fields, step, result, os.path.join(out, "band_map.png"))
    profiles_path = _draw_profiles(result, os.path.join(out, "band_profiles.png"))
    band = result["band"]
    summary = {
        "tool": "shear_band", "fields": path, "step": step["step"],
        "axial_strain": step["axial_strain"], "configuration": args.configuration,
        "angle_deg": band.angle_deg, "inclination_deg": band.inclination_deg,
        "resolution_deg": geometry.angular_resolution_deg(band, result["points"]),
        "rises_to_the": "right" if band.angle_deg < 90 else "left",
        "centre_m": band.centre, "direction": band.direction, "length_m": band.length,
        "thickness_m": result["thickness"], "far_field_von_mises": result["far"],
        "band_von_mises": result["peak"],
        "localised": geometry.is_localised(result["far"], result["peak"]),
        "localised_criterion": f"band level >= {geometry.LOCALISED_RATIO} x far-field level",
        "detection_criterion": geometry.DETECTION_CRITERION.format(quantile=args.quantile),
        "zone_criterion": geometry.ZONE_CRITERION, "zone_means": result["zone_means"],
        "section_width_m": result["section_width"],
        "sections": result["sections"],
    }
    summary_path = os.path.join(out, "shear_band.json")
    summary["files"] = [map_path, profiles_path, summary_path]
    write_summary(summary_path, summary)
    return summary
