"""csm.run: csm run on this process (ranks=1, the command's own code path) or under mpirun
(ranks=N, the csm executable with the same scene and overrides); csm.Run: a run's folder read
back (curve.csv, fields.h5, the checkpoints, how it ended), with tools/csmtools' readers.
"""
import glob
import os
import subprocess

import numpy as np

from csmtools.fields import FieldsFile
from csmtools.outcome import run_outcome

from . import _csm, _paths


def _refuse_bad_inputs(scene, out, restart):
    problem = _csm._run_input_problem(scene, out, restart)
    if problem:
        raise _csm.InputError(problem)


def _mpirun_command(scene, out, ranks, restart):
    if not scene.path:
        raise ValueError("csm.run(ranks > 1) needs a scene loaded from a file (Scene.load)")
    command = [_paths.MPIEXEC, "-np", str(ranks)]
    if os.geteuid() == 0:
        command.append("--allow-run-as-root")
    if ranks > os.cpu_count():
        command.append("--oversubscribe")
    command += [_paths.CSM_EXECUTABLE, "run", scene.path, "--out", out]
    for argument in _csm._set_arguments(scene):
        command += ["--set", argument]
    return command + (["--restart", restart] if restart else [])


def run(scene, out, ranks=1, restart=None):
    """Runs the scene's biaxial test into folder `out` (continuing from checkpoint `restart`)
    and returns csm.Run(out). Inputs csm run refuses (an `out` that holds a run already, an
    unreadable cache or checkpoint) raise InputError before anything is written; a run that
    starts and stops early raises RunError (its folder keeps what it wrote)."""
    out, restart = os.fspath(out), os.fspath(restart) if restart else ""
    _refuse_bad_inputs(scene, out, restart)
    if ranks == 1:
        status = _csm._run_in_process(scene, out, restart)
    else:
        # The environment as the script started: MPI_Init of this process (a singleton) added
        # variables to the C environment that would make mpirun's ranks join it.
        status = subprocess.run(_mpirun_command(scene, out, int(ranks), restart),
                                env=dict(os.environ), check=False).returncode
    if status == 2:
        raise _csm.InputError(f"csm run refused the inputs (the message is above); {out}")
    if status != 0:
        raise _csm.RunError(f"csm run stopped with status {status}; see {out}/log.txt")
    return Run(out)


class Run:
    """A run's folder: curve (structured array of curve.csv), fields(step) (per-gp arrays and
    the mesh from fields.h5), checkpoints ({step: path}), ve(step, gp) (a checkpoint's VE),
    scene (as the latest checkpoint stored it) and status (how the run ended)."""

    def __init__(self, out):
        self.out = os.path.abspath(out)
        if not os.path.isfile(os.path.join(self.out, "curve.csv")):
            raise _csm.InputError(f"{self.out}: no curve.csv, not the folder of a csm run")

    @property
    def curve(self):
        """curve.csv as a structured array, one field per column (float64; step and the counts
        as int64), in row order."""
        path = os.path.join(self.out, "curve.csv")
        table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
        return np.atleast_1d(table)

    def fields(self, step=None):
        """The per-gp arrays of a stored step (the last without `step`) of fields.h5: F,
        cauchy, void_ratio, coordination, ... (tools/csmtools/fields.py), plus the mesh (nodes,
        elements, gauss_points) and the step's step, axial_strain, q, p."""
        with FieldsFile(os.path.join(self.out, "fields.h5")) as fields:
            data = fields.read_step(fields.resolve_step(step=step))
            data.update(nodes=fields.nodes, elements=fields.elements,
                        gauss_points=fields.gauss_points)
        return data

    @property
    def checkpoints(self):
        """{step: path} of the checkpoint_NNNN.h5 files, in step order."""
        found = glob.glob(os.path.join(self.out, "checkpoint_*.h5"))
        steps = {int(os.path.basename(p)[len("checkpoint_"):-len(".h5")]): p for p in found}
        return dict(sorted(steps.items()))

    @property
    def scene(self):
        """The resolved scene of the latest checkpoint."""
        latest = list(self.checkpoints.values())[-1]
        return _csm.Scene.from_yaml(_csm._checkpoint_scene(latest))

    def ve(self, step, gp):
        """Gauss point gp's committed VE at checkpoint `step`, driven with the run's settings."""
        path = self.checkpoints[step]
        return _csm.VolumeElement.load(path, gp, _csm.Scene.from_yaml(_csm._checkpoint_scene(path)))

    @property
    def status(self):
        """How the run ended (tools/csmtools/outcome.py): status, reached_strain,
        final_axial_strain, complete, message (the last line of log.txt), ..."""
        strain = self.curve["axial_strain"]
        return run_outcome(self.out, float(np.max(np.abs(strain))) if strain.size else 0.0)

    def __repr__(self):
        return f"<csm.Run {self.out}>"
