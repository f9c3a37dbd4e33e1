#!/usr/bin/python3
"""A stand-in for `csm run` in the job-script tests: it logs its command line and writes the
files of a run (curve.csv with a Mohr-Coulomb peak for its sigma3, the synthetic fields.h5,
a VE checkpoint), so that the scripts' calls and their report step can be checked."""
import math
import os
import shutil
import sys

import toolsupport


def option_values(argv, name):
    return [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == name]


def main(argv):
    with open(os.environ["CSM_FAKE_LOG"], "a", encoding="utf-8") as log:
        log.write(" ".join(argv) + "\n")
    if argv[:1] != ["run"]:
        return 2
    out = option_values(argv, "--out")[0]
    os.makedirs(out, exist_ok=True)
    sets = dict(s.split("=", 1) for s in option_values(argv, "--set"))
    sigma3 = float(sets.get("loading.confining_pressure", 7e6))
    kp = math.tan(math.radians(65.0)) ** 2  # c = 3 MPa, phi = 40 deg
    q_peak = (kp - 1) * sigma3 + 2 * 3e6 * math.sqrt(kp)
    eps, q = toolsupport.peak_plateau_curve(modulus=q_peak / 0.022, plateau=0.5 * q_peak)
    toolsupport.write_curve(os.path.join(out, "curve.csv"), eps, q, sigma3=sigma3)
    shutil.copy(os.path.join(toolsupport.synthetic_run("paper"), "fields.h5"), out)
    checkpoint = os.path.join(out, "checkpoint_0005.h5")
    if not os.path.exists(checkpoint):
        toolsupport.write_ve_file(checkpoint)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
