#!/bin/bash
# The README's figure strip from a real run of the paper's compression: the report of the demo
# (jobs/demo.sh, which runs tools/report with --paper compression into RUN_DIR/post) already
# holds the figures; they are copied into docs/figures/ as
#   readme-curve.png      q and the volumetric strain against eps11 with the paper's peak and
#                         plateau (the paper's Fig. 5a)
#   readme-von-mises.png  von Mises strain at the stored steps nearest to 1, 4 and 7 % (Fig. 7)
#   readme-e-zc.png       void ratio and Zc across the band (Figs. 9-10): band_sections when the
#                         band is localised at the last step, else shear_band's profiles along
#                         the most strained direction (no band yet: said in readme-figures.txt)
# with docs/figures/readme-figures.txt saying what the run reached and what each figure shows.
#   usage: jobs/readme-figures.sh [RUN_DIR]   (without RUN_DIR: a fresh demo into
#          out/readme-figures first; a demo that stops early still gives its figures)
source "$(dirname "$0")/common.sh"
run=${1:-}
if [ -z "$run" ]; then
  run=$CSM_TOP/out/readme-figures
  may_stop bash "$CSM_TOP/jobs/demo.sh" "$run" || echo "job: the demo stopped early; its figures are provisional"
fi
post=$run/post
[ -e "$post/report.html" ] || { echo "job: $post holds no report: run jobs/demo.sh first" >&2; exit 2; }
figures=$CSM_TOP/docs/figures
sections=$post/band_sections.png
[ -e "$sections" ] || sections=$post/band_profiles.png
cp "$post/curve.png" "$figures/readme-curve.png"
cp "$post/fields.png" "$figures/readme-von-mises.png"
if [ -e "$sections" ]; then
  cp "$sections" "$figures/readme-e-zc.png"
else
  rm -f "$figures/readme-e-zc.png"
fi
/usr/bin/python3 - "$CSM_TOOLS" "$run" > "$figures/readme-figures.txt" <<'PY'
import json
import os
import sys

sys.path.insert(0, sys.argv[1])
from csmtools.outcome import job_status  # noqa: E402

run = sys.argv[2]
post = os.path.join(run, "post")


def load(name):
    path = os.path.join(post, name)
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


ended = job_status(run)
curve = load("curve_summary.json")["runs"][0]
band = load("shear_band.json")
reached = f"{100 * abs(curve['final_axial_strain']):.3g} % axial strain"
if ended["job_wall_s"] is None:  # a run not made by a job: no status.txt
    print(f"run: {os.path.basename(run)}, {ended['status']} at {reached} (no status.txt)")
else:
    print(f"run: {os.path.basename(run)}, {ended['status']} (exit {ended['exit_status']}) at "
          f"{reached} in {ended['job_wall_s']:.0f} s of csm (load average {ended['load'][0]} at "
          f"the start, {ended['load'][1]} at the end)")
print(f"readme-curve.png: {curve['rows']} rows, largest q {curve['peak_q_mpa']:.2f} MPa at "
      f"{100 * curve['axial_strain_at_peak']:.3g} %, {curve.get('rows_not_in_equilibrium')} "
      "rows not in equilibrium")
print("readme-von-mises.png: steps " + ", ".join(
    f"{m['step']} ({100 * m['axial_strain']:.3g} %)" for m in load("fields.json")["maps"]))
if load("band_sections.json"):
    print(f"readme-e-zc.png: band_sections at step {band['step']} "
          f"({100 * band['axial_strain']:.3g} %), band inclined {band['inclination_deg']:.1f} deg")
elif band:
    print(f"readme-e-zc.png: shear_band's profiles at step {band['step']} "
          f"({100 * band['axial_strain']:.3g} %): the strain is not localised, no band yet")
else:
    print("readme-e-zc.png: none (shear_band could not analyse the last step: see the report)")
PY
cat "$figures/readme-figures.txt"
