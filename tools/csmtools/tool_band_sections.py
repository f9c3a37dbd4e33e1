"""band_sections: void ratio e and cohesive coordination Zc along sections perpendicular to
the shear band (the paper's Figs. 8-10), the maximum void ratio in the band core, the band width
and the three zones (core, transition, outside) of each section.

The band axis comes from the von Mises strain (csmtools/band.py); the sampling rule, the zone
and the width criteria are in csmtools/sections.py and in the summary. Writes
band_sections.png (e and Zc against the distance to the axis, one column per section) and
band_sections.json.
"""
import argparse
import os

import numpy as np

from . import plotting
from . import sections as micro
from .cli import add_step_arguments, default_out, locate, requested_step
from .curve import PAPER
from .fields import FieldsFile, element_size
from .summary import output_folder, write_summary

ZONE_COLOURS = {1: "tab:red", 2: "tab:orange", 3: "tab:blue"}
ZONE_LABELS = {1: "I core", 2: "II transition", 3: "III outside"}


def _count(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} sections: at least one is needed")
    return value


def _length(text):
    value = float(text)
    if not value > 0:
        raise argparse.ArgumentTypeError(f"strip width {value} m is not positive")
    return value


def build_parser():
    parser = argparse.ArgumentParser(prog="band_sections", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    add_step_arguments(parser)
    parser.add_argument("--sections", type=_count, default=3,
                        help="number of sections, at k/(n+1) of the band chord (default 3)")
    parser.add_argument("--strip-width", type=_length,
                        help="width of the strip of gps per section (m; default one element size)")
    return parser


def _element_size(fields, step, configuration):
    nodes = fields.current_nodes(step) if configuration == "current" else fields.nodes
    return element_size(nodes, fields.elements)


def _draw(sections, far, path):
    figure, axes = plotting.new_figure(columns=len(sections), rows=2, width=3.4, height=3.0)
    for column, s in enumerate(sections):
        d = 1e3 * np.asarray(s["distance_m"])
        for row, (key, label) in enumerate((("void_ratio", "void ratio e"),
                                            ("cohesive_coordination", "cohesive coordination Zc"))):
            axis = axes[row, column]
            axis.plot(d, s[key], "-", color="0.6", linewidth=0.8)
            zones = s["zone"] if s["zone"] is not None else np.full(len(d), 3)
            for zone in (1, 2, 3):
                mask = zones == zone
                axis.plot(d[mask], np.asarray(s[key])[mask], "o", markersize=4,
                          color=ZONE_COLOURS[zone], label=ZONE_LABELS[zone])
            if s["zone_bounds_m"]:
                for bound in s["zone_bounds_m"]["core"]:
                    if bound is not None:
                        axis.axvline(1e3 * bound, color="tab:red", linestyle=":", linewidth=0.8)
            if row == 0:
                axis.axhline(far, color="tab:blue", linestyle="--", linewidth=0.8)
                axis.set_title(f"section {s['section']}-{s['section']}: "
                               f"e max {s['core_max_void_ratio']:.3f}", fontsize=9)
            axis.set(xlabel="distance to band axis x_SB (mm)", ylabel=label)
            axis.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    return plotting.save(figure, path)


def run(args):
    path = locate(args.run, "fields.h5")
    out = output_folder(args.out or default_out(args.run))
    with FieldsFile(path) as fields:
        step = requested_step(fields, args)
        initial = fields.read_step(fields.step_names[0])
        located = micro.locate_band(fields, step, args.configuration)
        strip = args.strip_width or _element_size(fields, step, args.configuration)
    fractions = micro.section_fractions(args.sections)
    far, sections = micro.sections_across(located, step, fractions, strip)
    figure_path = _draw(sections, far, os.path.join(out, "band_sections.png"))
    band = located.band
    core_max = [s["core_max_void_ratio"] for s in sections]
    summary = {
        "tool": "band_sections", "fields": path, "step": step["step"],
        "axial_strain": step["axial_strain"], "configuration": args.configuration,
        "angle_deg": band.angle_deg, "inclination_deg": band.inclination_deg,
        "centre_m": band.centre, "direction": band.direction, "length_m": band.length,
        "strip_width_m": strip,
        # Neighbouring sections share gps when they are closer than a strip width.
        "strips_overlap": bool(strip > band.length / (args.sections + 1)),
        "sampling_rule": micro.SAMPLING_RULE.format(half=strip / 2),
        "zone_criterion": micro.ZONE_CRITERION, "width_criterion": micro.WIDTH_CRITERION,
        "far_void_ratio": far,
        "initial_void_ratio_mean": float(np.mean(initial["void_ratio"])),
        "initial_step": initial["step"],
        "core_max_void_ratio": max(core_max),
        "paper_core_max_void_ratio": PAPER["compression"]["core_max_void_ratio"],
        "sections": sections,
    }
    summary_path = os.path.join(out, "band_sections.json")
    summary["files"] = [figure_path, summary_path]
    write_summary(summary_path, summary)
    return summary
