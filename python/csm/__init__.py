"""csm from Python: scenes, volume elements and runs (docs/python.md).

    import csm
    scene = csm.Scene.load("config/scenes/smoke.yaml", overrides={"grains.count": 40})
    ve = scene.prepare_ve(seed=1)
    result = ve.evaluate([[1.0, 0.0], [0.0, 0.999]])   # result.sigma, .P, .A, .void_ratio ...
    rows = ve.drive({"s11": -7e6, "F12": 0, "F21": 0, "F22": [0.999, 0.998]})
    run = csm.run(scene, out="out/smoke")              # csm run on this process
    run.curve["q"]

The extension _csm calls csm's own config/, micro/, macro/ and comm/ code, as the command line
does; this package adds the path tables, the mpirun launcher and the readers of a run's folder.
"""
from ._csm import (Evaluation, InputError, RunError, Scene, SceneError,  # noqa: F401
                   VolumeElement)
from .run import Run, run  # noqa: F401
from .volume import VE_COLUMNS, path_text  # noqa: F401

__all__ = ["Evaluation", "InputError", "Run", "RunError", "Scene", "SceneError",
           "VolumeElement", "VE_COLUMNS", "path_text", "run"]
