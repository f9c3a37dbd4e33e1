"""Independent readers for test_increment_convergence.py: a run's curve.csv rows, the first
stored step of fields.h5 at or past a strain, the JSON of a tool at a step, and the corner a
band heads for, found by clipping its axis to the specimen's box (no csmtools code)."""
import csv
import json
import os

import h5py
import numpy as np

import toolsupport

REACHED = 1 - 1e-9


def read_rows(run):
    with open(os.path.join(run, "curve.csv"), newline="", encoding="utf-8") as stream:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(stream)]


def column(rows, name):
    return np.array([r[name] for r in rows])


def scene_value(scene, key):
    for part in key.split("."):
        scene = scene[part]
    return float(scene)


def first_step_at(run, strain):
    """(name, step group attributes) of the first stored step at or past the strain."""
    with h5py.File(os.path.join(run, "fields.h5"), "r") as h5:
        for name in sorted(h5["steps"]):
            if abs(h5["steps"][name].attrs["axial_strain"]) >= strain * REACHED:
                group = h5["steps"][name]
                return int(group.attrs["step"]), float(np.mean(group["broken_bonds"][()]))
    return None, None


def tool_json(name, run, step, out):
    done = toolsupport.run_tool(name, run, "--step", step, "--configuration", "reference",
                                "--out", out)
    assert done.returncode in (0, 2), done.stderr
    if done.returncode == 2:
        return None
    with open(os.path.join(out, f"{name}.json"), encoding="utf-8") as stream:
        return json.load(stream)


def chord_course(band, nodes, weak_centre):
    """The corner a band heads for, found here by clipping its axis to the specimen's box."""
    low, high = nodes.min(axis=0), nodes.max(axis=0)
    centre, direction = np.array(band["centre_m"]), np.array(band["direction"])
    hits = []
    for axis in (0, 1):
        for bound in (low[axis], high[axis]):
            if abs(direction[axis]) > 1e-12:
                point = centre + (bound - centre[axis]) / direction[axis] * direction
                if np.all(point >= low - 1e-12) and np.all(point <= high + 1e-12):
                    hits.append(point)
    ends = [min(hits, key=lambda p: p @ direction), max(hits, key=lambda p: p @ direction)]
    far = max(ends, key=lambda p: np.linalg.norm(p - weak_centre))
    corners = {"bottom-left": low, "bottom-right": np.array([high[0], low[1]]),
               "top-right": high, "top-left": np.array([low[0], high[1]])}
    return min(corners, key=lambda c: np.linalg.norm(far - corners[c]))
