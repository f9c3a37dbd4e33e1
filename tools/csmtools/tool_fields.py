"""fields: von Mises strain maps on the deformed mesh at chosen axial strains.

For each requested axial strain (percent; default 1, 4, 7 as the paper's Fig. 7) the stored step
nearest to it is drawn: each gp colours the quarter of its element it stands for, on the
deformed mesh (dashed red element edges), with the undeformed outline in black. Writes
fields.png and fields.json (chosen steps, their strains, field range).
"""
import argparse
import os

import numpy as np
from matplotlib.colors import Normalize

from . import plotting
from .cli import default_out, locate
from .fields import FieldsFile, boundary_segments, element_polygons, gauss_point_quadrants
from .summary import output_folder, write_summary


def build_parser():
    parser = argparse.ArgumentParser(prog="fields", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="run folder or fields.h5")
    parser.add_argument("--strains", type=float, nargs="+", default=[1.0, 4.0, 7.0],
                        help="axial strains in percent (nearest stored step each)")
    parser.add_argument("--out", help="output folder (default: RUN/post)")
    return parser


def run(args):
    path = locate(args.run, "fields.h5")
    out = output_folder(args.out or default_out(args.run))
    maps = []
    with FieldsFile(path) as fields:
        names = list(dict.fromkeys(fields.nearest_step(s / 100.0) for s in args.strains))
        steps = [fields.read_step(n) for n in names]
        top = max(float(np.max(s["von_mises_strain"])) for s in steps)
        norm = Normalize(0.0, top if top > 0 else 1.0)
        figure, axes = plotting.new_figure(columns=len(steps), width=3.2, height=5.0)
        reference_outline = boundary_segments(fields.nodes, fields.elements)
        for axis, step in zip(axes[0], steps):
            current = fields.current_nodes(step)
            quads = gauss_point_quadrants(current, fields.elements)
            colours = plotting.draw_polygons(axis, quads, step["von_mises_strain"], norm=norm)
            plotting.draw_outline(axis, element_polygons(current, fields.elements),
                                  colors="red", linestyles="dashed", linewidths=0.4)
            plotting.draw_outline(axis, reference_outline, colors="black", linewidths=1.0)
            axis.set_title(f"ε11 = {100 * step['axial_strain']:.2f} % (step {step['step']})",
                           fontsize=9)
            axis.set_xticks([])
            axis.set_yticks([])
            vm = step["von_mises_strain"]
            maps.append({"step": step["step"], "axial_strain": step["axial_strain"],
                         "von_mises_min": float(vm.min()), "von_mises_max": float(vm.max()),
                         "von_mises_mean": float(vm.mean())})
        plotting.colorbar(figure, colours, list(axes[0]), "von Mises strain")
        figure_path = os.path.join(out, "fields.png")
        figure.savefig(figure_path, dpi=110)
        plotting.plt.close(figure)
    summary = {"tool": "fields", "fields": path, "requested_strains_percent": args.strains,
               "maps": maps}
    summary_path = os.path.join(out, "fields.json")
    summary["files"] = [figure_path, summary_path]
    write_summary(summary_path, summary)
    return summary
