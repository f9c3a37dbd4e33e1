"""What the module's tests share: the smoke scene made smaller (fewer grains, two load steps),
the drained biaxial path of one VE, and the csm executable of this build."""
import os
import subprocess
from pathlib import Path

import numpy as np

import csm
from csm import _paths

SOURCE = Path(os.environ.get("CSM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SMOKE = str(SOURCE / "config" / "scenes" / "smoke.yaml")
# 30-grain VEs and four load steps of 5e-4: seconds, not minutes.
SMALL = {"grains.count": 30, "loading.final_axial_strain": 0.002,
         "solver.initial_increment": 5e-4, "solver.max_increment": 5e-4}
CSM = _paths.CSM_EXECUTABLE


def small_scene(**more):
    return csm.Scene.load(SMOKE, {**SMALL, **more})


def set_arguments(overrides):
    """The --set arguments of csm's command line for `overrides`."""
    out = []
    for key, value in overrides.items():
        out += ["--set", f"{key}={value!r}"]
    return out


def drained_path(sigma3, rows, strain=0.01):
    """The drained biaxial test of one VE: F22 shortened in `rows` equal steps to 1 - strain,
    s11 held at -sigma3, no shear."""
    return {"s11": -sigma3, "F12": 0.0, "F21": 0.0,
            "F22": 1.0 - strain * np.arange(1, rows + 1) / rows}


def run_csm(*arguments, expect=0):
    done = subprocess.run([CSM, *map(str, arguments)], capture_output=True, text=True,
                          check=False)
    assert done.returncode == expect, done.stderr
    return done
