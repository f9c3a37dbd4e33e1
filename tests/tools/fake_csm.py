#!/usr/bin/python3
"""A stand-in for `csm run`, `csm prepare` and `csm check` in the job-script tests: it logs its
command line and writes the files of a run (curve.csv with a Mohr-Coulomb peak for its sigma3,
the synthetic fields.h5, a VE checkpoint, log.txt) or of a preparation (a VE file), or prints a
resolved scene (RESOLVED with the --set overrides, an unknown key refused with exit 2), so that
the scripts' calls and their report step can be checked. With CSM_FAKE_STOP_AT=STRAIN (a
fraction) the run stops as csm does when a load step falls below min_increment: its curve ends
at that axial strain, log.txt ends with the stop message, exit status 1."""
import math
import os
import shutil
import sys

import yaml

import toolsupport

# The part of a resolved scene that the job scripts read.
RESOLVED = {"name": "fake", "grains": {"count": 400},
            "solver": {"initial_increment": 1e-3, "max_increment": 2.5e-3, "residual_rtol": 1e-3,
                       "residual_atol": 25.0},
            "path": {"control": "lateral", "max_increment": 1e-3},
            "dem": {"stress_tolerance": 1e-4}, "preparation": {"cache": ""}}


def option_values(argv, name):
    return [argv[i + 1] for i, a in enumerate(argv[:-1]) if a == name]


def check(argv):
    """Prints RESOLVED with the --set overrides of argv applied; exit 2 on an unknown key."""
    scene = yaml.safe_load(yaml.safe_dump(RESOLVED))
    for change in option_values(argv, "--set"):
        key, value = change.split("=", 1)
        *path, leaf = key.split(".")
        node = scene
        for part in path:
            node = node.get(part) if isinstance(node, dict) else None
        if not isinstance(node, dict) or leaf not in node:
            print(f"csm check: unknown key {key}", file=sys.stderr)
            return 2
        node[leaf] = yaml.safe_load(value)
    print(yaml.safe_dump(scene, sort_keys=False), end="")
    return 0


def main(argv):
    with open(os.environ["CSM_FAKE_LOG"], "a", encoding="utf-8") as log:
        log.write(" ".join(argv) + "\n")
    if argv[:1] == ["prepare"]:
        toolsupport.write_ve_file(option_values(argv, "--out")[0])
        return 0
    if argv[:1] == ["check"]:
        return check(argv)
    if argv[:1] != ["run"]:
        return 2
    out = option_values(argv, "--out")[0]
    os.makedirs(out, exist_ok=True)
    stop = float(os.environ.get("CSM_FAKE_STOP_AT", "inf"))
    sets = dict(s.split("=", 1) for s in option_values(argv, "--set"))
    sigma3 = float(sets.get("loading.confining_pressure", 7e6))
    kp = math.tan(math.radians(65.0)) ** 2  # c = 3 MPa, phi = 40 deg
    q_peak = (kp - 1) * sigma3 + 2 * 3e6 * math.sqrt(kp)
    eps, q = toolsupport.peak_plateau_curve(modulus=q_peak / 0.022, plateau=0.5 * q_peak)
    reached = eps <= stop
    toolsupport.write_curve(os.path.join(out, "curve.csv"), eps[reached], q[reached], sigma3=sigma3)
    shutil.copy(os.path.join(toolsupport.synthetic_run("paper"), "fields.h5"), out)
    checkpoint = os.path.join(out, "checkpoint_0005.h5")
    if not os.path.exists(checkpoint):
        toolsupport.write_ve_file(checkpoint)
    ended = f"stopped at axial strain {eps[reached][-1]:f}" if stop < eps[-1] else \
        f"reached the final axial strain {eps[-1]:f}"
    with open(os.path.join(out, "log.txt"), "a", encoding="utf-8") as log:
        log.write(ended + "\n")
    return 1 if stop < eps[-1] else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
