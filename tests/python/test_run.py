"""csm.run against csm run (the same bits, wall time aside), csm.Run's readers, and
VolumeElement.evaluate against a run's Gauss point (a checkpoint's committed VE driven to the
F that fields.h5 stores for the next step gives the stress stored there)."""
import csv
from pathlib import Path

import numpy as np
import pytest

import csm
from conftest import SMALL, SMOKE, run_csm, set_arguments, small_scene


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    top = tmp_path_factory.mktemp("runs")
    run_csm("run", SMOKE, *set_arguments(SMALL), "--out", top / "cli")
    return csm.run(small_scene(), out=top / "python"), top / "cli"


def curve_rows(folder):
    """curve.csv's rows as text, without the wall-time column."""
    with open(folder / "curve.csv", newline="") as stream:
        rows = list(csv.reader(stream))
    wall = rows[0].index("wall_s")
    return [row[:wall] + row[wall + 1:] for row in rows]


def test_a_python_run_equals_the_command_line_run(runs):
    run, cli = runs
    assert curve_rows(cli) == curve_rows(Path(run.out))
    cli_fields = csm.Run(cli)
    for step in (1, 2, 3, 4):
        mine, theirs = run.fields(step), cli_fields.fields(step)
        for name in ("displacement", "F", "cauchy", "void_ratio", "broken_bonds"):
            assert np.array_equal(mine[name], theirs[name]), (step, name)


def test_the_run_reader(runs):
    run, _ = runs
    curve = run.curve
    assert list(curve["step"]) == [1, 2, 3, 4]
    assert np.allclose(curve["axial_strain"], [5e-4, 1e-3, 1.5e-3, 2e-3], rtol=1e-9)
    assert np.all(curve["equilibrium"] == 1) and np.all(curve["q"] > 0)
    assert list(run.checkpoints) == [2, 4]
    fields = run.fields(3)
    assert fields["cauchy"].shape == (8, 4) and fields["F"].shape == (8, 4)  # 11, 12, 21, 22
    assert fields["nodes"].shape[1] == 2 and fields["step"] == 3
    status = run.status
    assert status["complete"] and status["status"] == "completed"
    assert run.scene["grains.count"] == 30


def test_evaluate_equals_the_runs_gauss_point(runs):
    run, _ = runs
    curve = run.curve
    assert curve["rupture_passes"][2] == 0  # step 3 is one solve: its answers are evaluations
    stored = run.fields(3)
    for gp in range(8):
        ve = run.ve(2, gp)
        r = ve.evaluate(stored["F"][gp].reshape(2, 2), tangent=False)
        assert r.converged
        assert np.array_equal(r.sigma.ravel(), stored["cauchy"][gp]), gp
        assert r.void_ratio == stored["void_ratio"][gp]


def test_a_run_on_two_ranks_equals_the_run_on_one(runs, tmp_path):
    run, _ = runs
    two = csm.run(small_scene(), out=tmp_path / "np2", ranks=2)
    assert curve_rows(tmp_path / "np2") == curve_rows(Path(run.out))
    assert np.array_equal(two.fields(4)["cauchy"], run.fields(4)["cauchy"])


def test_a_second_run_in_the_process_restarts_as_the_command_line(runs, tmp_path):
    run, _ = runs
    restarted = csm.run(small_scene(), out=tmp_path / "restart", restart=run.checkpoints[2])
    assert curve_rows(Path(restarted.out)) == curve_rows(Path(run.out))
