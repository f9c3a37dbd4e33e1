"""check_equilibrium on hand-made runs whose force balance is known in closed form."""
import csv
import json
import math
import os
import tempfile
import unittest

import numpy as np

from toolsupport import assert_refused, h5py, run_tool

SIGMA3 = 7e6
WIDTH, HEIGHT = 0.01, 0.02


def structured_q8(nx, ny):
    """Reference nodes and Q8 elements (VTK_QUADRATIC_QUAD order) of a WIDTH x HEIGHT mesh."""
    ids, nodes = {}, []
    for j in range(2 * ny + 1):
        for i in range(2 * nx + 1):
            if i % 2 == 1 and j % 2 == 1:
                continue  # element centres carry no node in Q8
            ids[i, j] = len(nodes)
            nodes.append((WIDTH * i / (2 * nx), HEIGHT * j / (2 * ny)))
    elements = []
    for ey in range(ny):
        for ex in range(nx):
            i, j = 2 * ex, 2 * ey
            elements.append([ids[i, j], ids[i + 2, j], ids[i + 2, j + 2], ids[i, j + 2],
                             ids[i + 1, j], ids[i + 2, j + 1], ids[i + 1, j + 2], ids[i, j + 1]])
    return np.array(nodes), np.array(elements, dtype=np.int64)


def write_run(folder, nx, ny, displacement, F, cauchy, stored_ratio, equilibrium=1,
              platen="smooth", loading=True):
    """fields.h5 with one step (step 1) and its curve.csv row."""
    nodes, elements = structured_q8(nx, ny)
    n_gp = 4 * len(elements)
    with h5py.File(os.path.join(folder, "fields.h5"), "w") as h5:
        h5.attrs["format"], h5.attrs["version"] = "csm-fields", 1
        mesh = h5.create_group("mesh")
        mesh.attrs["nx"], mesh.attrs["ny"] = nx, ny
        mesh["nodes"], mesh["elements"] = nodes, elements
        mesh["gauss_points"] = np.zeros((n_gp, 2))
        if loading:
            group = h5.create_group("loading")
            group.attrs["test"], group.attrs["platen"] = "compression", platen
            group.attrs["confining_pressure"] = SIGMA3
        step = h5.create_group("steps/000001")
        for name, value in (("step", 1), ("axial_strain", 0.001), ("q", 0.0), ("p", 0.0)):
            step.attrs[name] = value
        step["displacement"] = displacement(nodes)
        step["F"] = np.tile(F.ravel(), (n_gp, 1))
        step["cauchy"] = np.tile(cauchy.ravel(), (n_gp, 1))
        step["gp_coordinates"] = np.zeros((n_gp, 2))
        step["green_lagrange"] = np.zeros((n_gp, 3))
        for name in ("von_mises_strain", "void_ratio", "coordination", "cohesive_coordination",
                     "ve_cost"):
            step[name] = np.zeros(n_gp)
        step["broken_bonds"] = np.zeros(n_gp, dtype=np.int64)
    with open(os.path.join(folder, "curve.csv"), "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["step", "axial_strain", "q", "p", "sigma1", "sigma3",
                         "volumetric_strain", "newton_iterations", "wall_s", "residual_ratio",
                         "equilibrium"])
        writer.writerow([1, 0.001, 0, SIGMA3, SIGMA3, SIGMA3, 0, 3, 1.0, repr(stored_ratio),
                         equilibrium])


def summary_of(folder):
    with open(os.path.join(folder, "post", "check_equilibrium.json"), encoding="utf-8") as f:
        return json.load(f)


# At u = 0 with sigma = -sigma3/2 I the gps carry half the confinement: R_free is half the
# pressure's nodal forces, |R_free| = sigma3 h / 2 on a 1 x 1 mesh (edge forces h (1, 4, 1)/6),
# and f_boundary adds the platen reactions sigma3 w / 2 (1, 4, 1)/6 on the Dirichlet u_y dofs.
HALF = np.diag([-SIGMA3 / 2, -SIGMA3 / 2])
SMOOTH_RATIO = (HEIGHT / 2) / math.sqrt(HEIGHT ** 2 + WIDTH ** 2 / 4)
# Rough: the corners' u_x are Dirichlet dofs too, so only the mid-side nodes' pressure (2/3 of
# each face) stays in R_free, and the corners' f_int (h/6 each, at half the pressure) moves to
# f_boundary.
ROUGH_RATIO = (math.sqrt(2) / 3 * HEIGHT) / math.sqrt((8 / 9 + 1 / 36) * HEIGHT ** 2 +
                                                     WIDTH ** 2 / 4)


def no_displacement(nodes):
    return np.zeros_like(nodes)


class CheckEquilibrium(unittest.TestCase):
    def setUp(self):
        self.scratch = tempfile.TemporaryDirectory()
        self.run_dir = self.scratch.name

    def tearDown(self):
        self.scratch.cleanup()

    def test_a_homogeneous_state_under_the_confinement_is_in_equilibrium(self):
        # u = (a (x - w/2), b y) with sigma_xx = -sigma3 in the current configuration balances
        # the follower pressure on the stretched faces exactly; sigma_yy is the platens' load.
        a, b = 0.003, -0.01
        write_run(self.run_dir, 2, 2,
                  lambda n: np.column_stack([a * (n[:, 0] - WIDTH / 2), b * n[:, 1]]),
                  np.diag([1 + a, 1 + b]), np.diag([-SIGMA3, -3 * SIGMA3]), 0.0)
        done = run_tool("check_equilibrium", self.run_dir, "--rtol", "1e-12")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        step = summary_of(self.run_dir)["steps"][0]
        self.assertLess(step["recomputed"], 1e-13)
        self.assertGreater(step["boundary_norm"], 0.9 * SIGMA3 * HEIGHT)
        self.assertLess(step["F_difference"], 1e-15)

    def test_half_the_confinement_gives_the_closed_form_ratio(self):
        for platen, expected in (("smooth", SMOOTH_RATIO), ("rough", ROUGH_RATIO)):
            with self.subTest(platen=platen), tempfile.TemporaryDirectory() as folder:
                write_run(folder, 1, 1, no_displacement, np.eye(2), HALF, expected,
                          platen=platen)
                done = run_tool("check_equilibrium", folder)
                self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
                step = summary_of(folder)["steps"][0]
                self.assertAlmostEqual(step["recomputed"], expected, delta=1e-12)
                self.assertAlmostEqual(step["free_norm"],
                                       SIGMA3 * HEIGHT / 2 if platen == "smooth" else
                                       math.sqrt(2) / 3 * SIGMA3 * HEIGHT, delta=1e-6)

    def test_a_stored_ratio_that_differs_fails_the_check(self):
        write_run(self.run_dir, 1, 1, no_displacement, np.eye(2), HALF, SMOOTH_RATIO + 1e-7)
        done = run_tool("check_equilibrium", self.run_dir)
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertEqual(summary_of(self.run_dir)["mismatched_steps"], [1])

    def test_a_row_marked_in_equilibrium_above_the_tolerance_fails_the_check(self):
        write_run(self.run_dir, 1, 1, no_displacement, np.eye(2), HALF, SMOOTH_RATIO)
        done = run_tool("check_equilibrium", self.run_dir, "--rtol", "1e-3", "--atol", "25")
        self.assertEqual(done.returncode, 1, done.stdout + done.stderr)
        self.assertEqual(summary_of(self.run_dir)["steps_failing_the_test"], [1])

    def test_a_row_accepted_on_its_correction_is_not_held_to_the_tolerance(self):
        write_run(self.run_dir, 1, 1, no_displacement, np.eye(2), HALF, SMOOTH_RATIO,
                  equilibrium=0)
        done = run_tool("check_equilibrium", self.run_dir, "--rtol", "1e-3")
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)

    def test_a_row_without_a_stored_ratio_is_unmeasured_not_mismatched(self):
        write_run(self.run_dir, 1, 1, no_displacement, np.eye(2), HALF, float("nan"),
                  equilibrium=0)
        done = run_tool("check_equilibrium", self.run_dir)
        self.assertEqual(done.returncode, 0, done.stdout + done.stderr)
        summary = summary_of(self.run_dir)
        self.assertEqual(summary["unmeasured_steps"], [1])
        self.assertEqual(summary["mismatched_steps"], [])

    def test_fields_without_the_loading_are_refused(self):
        write_run(self.run_dir, 1, 1, no_displacement, np.eye(2), HALF, SMOOTH_RATIO,
                  loading=False)
        assert_refused(self, "no /loading group", "check_equilibrium", self.run_dir)


if __name__ == "__main__":
    unittest.main()
