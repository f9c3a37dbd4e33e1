"""A VolumeElement from Python against csm ve (the same bits on the same path) and against the
contract of a Gauss point: P = J sigma F^-T, commit/rollback, determinism, threads."""
import threading

import numpy as np
import pytest

import csm
from conftest import SMALL, SMOKE, drained_path, run_csm, set_arguments, small_scene


@pytest.fixture(scope="module")
def prepared():
    """The small scene's VE at sigma3 = 7 MPa (seed 1) and another one (seed 2)."""
    scene = small_scene()
    return scene.prepare_ve(), scene.prepare_ve(seed=2)


def test_drive_equals_csm_ve_bit_for_bit(tmp_path, prepared):
    path = drained_path(7e6, 8)
    (tmp_path / "path.csv").write_text(csm.path_text(path))
    run_csm("ve", SMOKE, *set_arguments(SMALL), "--path", tmp_path / "path.csv",
            "--out", tmp_path / "cli", "--tangent")
    cli = np.genfromtxt(tmp_path / "cli" / "ve.csv", delimiter=",", names=True)
    rows = prepared[0].copy().drive(path, tangent=True)
    assert len(rows) == len(cli) == 8
    for name in cli.dtype.names:
        assert np.array_equal(rows[name], cli[name]), name
    tangent = np.loadtxt(tmp_path / "cli" / "tangent.csv", delimiter=",", skiprows=1)
    assert np.array_equal(rows["A"].reshape(len(rows), 16), tangent[:, 1:])
    # The servo held s11 at -7 MPa while F22 shortened: the axial stress grew past it.
    assert np.allclose(rows["s11"], -7e6, rtol=2e-2)
    assert np.all(rows["s22"][1:] < rows["s11"][1:])


def test_drive_from_a_file_commits_the_path_end(tmp_path, prepared):
    path = drained_path(7e6, 3, strain=0.003)
    (tmp_path / "path.csv").write_text(csm.path_text(path))
    ve = prepared[0].copy()
    rows = ve.drive(tmp_path / "path.csv")
    assert np.array_equal(ve.F, [[rows["F11"][-1], rows["F12"][-1]],
                                 [rows["F21"][-1], rows["F22"][-1]]])
    assert np.array_equal(prepared[0].F, np.eye(2))  # the copy moved, not the original


def test_evaluate_stresses_and_shapes(prepared):
    ve = prepared[0].copy()
    at_rest = ve.evaluate(np.eye(2), tangent=True)
    assert at_rest.converged and at_rest.sigma.shape == (2, 2) and at_rest.A.shape == (2, 2, 2, 2)
    # Prepared and consolidated to 7 MPa: an isotropic compression of 7 MPa.
    assert np.allclose(np.diag(at_rest.sigma), -7e6, rtol=2e-2)
    F = np.array([[1.0005, 0.0002], [0.0, 0.999]])
    r = ve.evaluate(F, tangent=False)
    assert r.A is None and r.converged
    expected_P = np.linalg.det(F) * r.sigma @ np.linalg.inv(F).T
    assert np.allclose(r.P, expected_P, rtol=1e-12, atol=1e-6)
    assert 0 < r.void_ratio < 1 and r.coordination >= r.cohesive_coordination > 0


def test_advance_moves_the_committed_cell_by_the_cayley_map(prepared):
    # The explicit scheme's step: n equal DEM steps h = dt/n, each H <- (I - hL/2)^-1 (I + hL/2) H,
    # so a platen's rate of 5 /s takes F22 by ((1 - 2.5 h)/(1 + 2.5 h))^n; the VE is committed.
    ve, twin = prepared[0].copy(), prepared[0].copy()
    L, dt = np.diag([0.0, -5.0]), 1e-6
    r = ve.advance(L, dt)
    assert r.converged and r.dem_steps >= 1
    h = dt / r.dem_steps
    # To the rounding of n products (8e-15 measured over 76) and of F = H H0^-1.
    expected = ((1 - 2.5 * h) / (1 + 2.5 * h)) ** r.dem_steps
    assert np.isclose(ve.F[1, 1], expected, rtol=1e-13, atol=0)
    assert np.allclose(ve.F, np.diag([1.0, expected]), rtol=0, atol=1e-13)
    assert abs(1 - ve.F[1, 1]) > 4e-6  # moved: 5e-6 of strain
    assert np.array_equal(twin.advance(L, dt).sigma, r.sigma)  # deterministic
    with pytest.raises(ValueError, match="no evaluation"):
        ve.commit()  # an advance leaves no trial
    F_before = ve.F
    too_long = ve.advance(L, 1.0)  # millions of DEM steps, beyond dem.max_steps: nothing moves
    assert not too_long.converged and "max_steps" in too_long.failure
    assert np.array_equal(ve.F, F_before)
    with pytest.raises(ValueError, match="dt: must be"):
        ve.advance(L, 0.0)
    with pytest.raises(ValueError, match="L: expected a 2 x 2"):
        ve.advance(np.zeros(3), dt)


def test_commit_and_rollback_follow_the_run_contract(prepared):
    ve = prepared[0].copy()
    F1, F2 = np.diag([1.0, 0.999]), np.diag([1.0, 0.998])
    with pytest.raises(ValueError, match="no evaluation"):
        ve.commit()
    first = ve.evaluate(F2, tangent=False).sigma
    ve.rollback()
    assert np.array_equal(ve.evaluate(F2, tangent=False).sigma, first)  # deterministic
    ve.rollback()
    ve.evaluate(F1, tangent=False)
    ve.commit()
    assert np.allclose(ve.F, F1, rtol=0, atol=1e-15)  # H H0^-1, to rounding
    from_committed = ve.evaluate(F2, tangent=False).sigma
    assert not np.array_equal(from_committed, first)  # another history, another state


def test_two_threads_give_the_answers_of_one(prepared):
    strains = [np.diag([1.0, 1.0 - e]) for e in (5e-4, 1e-3, 2e-3)]

    def sweep(ve, out):
        for F in strains:
            out.append(ve.evaluate(F, tangent=True))
            ve.commit()

    alone = [[], []]
    for ve, out in zip(prepared, alone):
        sweep(ve.copy(), out)
    together = [[], []]
    threads = [threading.Thread(target=sweep, args=(ve.copy(), out))
               for ve, out in zip(prepared, together)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for one, two in zip(alone, together):
        assert len(one) == len(two) == len(strains)
        for a, b in zip(one, two):
            assert np.array_equal(a.sigma, b.sigma) and np.array_equal(a.A, b.A)
            assert a.dem_steps == b.dem_steps
    assert not np.array_equal(alone[0][-1].sigma, alone[1][-1].sigma)  # two different VEs


def test_a_prepared_file_gives_the_scene_ve(tmp_path, prepared):
    run_csm("prepare", SMOKE, *set_arguments(SMALL), "--out", tmp_path / "ve.h5")
    scene = small_scene()
    loaded = csm.VolumeElement.load(tmp_path / "ve.h5", scene=scene)
    assert loaded.grains == prepared[0].grains == 30
    # smoke prepares at 7 MPa and tests at 7 MPa: the file's VE is the scene's.
    F = np.diag([1.0, 0.999])
    assert np.array_equal(loaded.evaluate(F).sigma, prepared[0].copy().evaluate(F).sigma)


def test_an_array_of_F_is_the_path_of_its_columns(prepared):
    F = np.array([[[1.0, 0.0], [0.0, 1.0 - e]] for e in (5e-4, 1e-3)])
    by_array = prepared[0].copy().drive(F)
    by_columns = prepared[0].copy().drive({"F11": 1.0, "F12": 0.0, "F21": 0.0,
                                           "F22": F[:, 1, 1]})
    assert np.array_equal(by_array, by_columns)
    assert np.array_equal(by_array["F22"], F[:, 1, 1]) and np.all(by_array["converged"] == 1)
