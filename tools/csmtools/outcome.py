"""How a run ended: the exit status its job recorded (status.txt: exit_status=, elapsed_s=,
load_start=, load_end=, as jobs/demo.sh and jobs/tradeoffs.sh write it), csm's last message
(the last line of log.txt), the axial strain the scene asked for (loading.final_axial_strain
of the resolved scene stored in the latest checkpoint) and whether the curve passed its peak.
"""
import glob
import os

import h5py
import numpy as np
import yaml

from .curve import CurveError

STATUS_OF_EXIT = {0: "completed", 1: "stopped", 124: "timed out"}
PEAK_DROP = 0.02  # well above the VEs' equilibrium noise (~1e-3 of the stresses)


class RecordError(CurveError):
    """A job record (status.txt, variant.txt) that cannot be read."""


def key_values(path):
    """The key=value lines of a job record, repeated keys collected in lists."""
    record = {}
    with open(path, encoding="utf-8") as stream:
        for line in stream:
            key, sep, value = line.strip().partition("=")
            if not sep:
                raise RecordError(f"{path}: line '{line.strip()}' is not key=value")
            record.setdefault(key, []).append(value)
    return record


def job_status(folder):
    """From the job's status.txt: status (completed, stopped, timed out, failed; unfinished
    without the file), exit status, seconds of the csm process, machine load before and after."""
    path = os.path.join(folder, "status.txt")
    if not os.path.isfile(path):
        return {"status": "unfinished", "exit_status": None, "job_wall_s": None, "load": None}
    record = key_values(path)
    try:
        code = int(record["exit_status"][0])
        numbers = {key: float(record[key][0]) if key in record else None
                   for key in ("elapsed_s", "load_start", "load_end")}
    except (KeyError, ValueError):
        raise RecordError(f"{path}: needs exit_status=<integer> and numbers for elapsed_s, "
                          "load_start, load_end") from None
    load = None if numbers["load_start"] is None else [numbers["load_start"], numbers["load_end"]]
    return {"status": STATUS_OF_EXIT.get(code, "failed"), "exit_status": code,
            "job_wall_s": numbers["elapsed_s"], "load": load}


def last_line(path):
    """The last non-empty line of a text file, None without the file or a line."""
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8", errors="replace") as stream:
        lines = [line.strip() for line in stream if line.strip()]
    return lines[-1] if lines else None


def latest_checkpoint(run):
    """The checkpoint_NNNN.h5 of a run folder with the highest step, None without one."""
    found = glob.glob(os.path.join(run, "checkpoint_*.h5"))
    return max(found, key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0])) if found else None


def stored_scene(run):
    """The resolved scene (a dict) stored in the run's latest checkpoint; None without a
    readable checkpoint."""
    checkpoint = latest_checkpoint(run)
    if checkpoint is None:
        return None
    try:
        with h5py.File(checkpoint, "r") as h5:
            text = h5["scene"][()].tobytes().decode()
        scene = yaml.safe_load(text)
    except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError):
        return None
    return scene if isinstance(scene, dict) else None


def target_strain(run):
    """|loading.final_axial_strain| of the scene in the run's latest checkpoint; None without a
    readable checkpoint."""
    try:
        return abs(float(stored_scene(run)["loading"]["final_axial_strain"]))
    except (KeyError, TypeError, ValueError):
        return None


def passed_peak(q):
    """Whether q fell at least PEAK_DROP below its largest |q| after it: otherwise the 'peak'
    of a run that ended on a rise or a flat top is only a lower bound."""
    peak = int(np.argmax(np.abs(q)))
    return bool(np.any(np.abs(q[peak:]) <= (1 - PEAK_DROP) * abs(q[peak])))


def run_outcome(run, reached_strain):
    """How the run in folder `run`, whose curve reached |axial strain| `reached_strain`, ended.

    status: the job's (status.txt) when it recorded one (csm exits 0 only at the scene's final
    strain); without it 'completed' when the curve reached the scene's final strain, 'stopped'
    when it ended before it, 'unknown' when the target cannot be read.
    """
    ended = job_status(run)
    target = target_strain(run)
    if ended["status"] == "unfinished":
        ended["status"] = "unknown" if target is None else \
            "completed" if reached_strain >= target * (1 - 1e-9) else "stopped"
    return {**ended, "reached_strain": reached_strain, "final_axial_strain": target,
            "complete": ended["status"] == "completed",
            "message": last_line(os.path.join(run, "log.txt"))}
