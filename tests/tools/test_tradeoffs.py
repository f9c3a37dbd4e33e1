"""tradeoffs on a synthetic study folder: piecewise-linear curves whose peaks, strains at peak
and plateaus are known by construction (so the relative errors are hand-computed), the
synthetic band runs' fields.h5 for the band angle, the Pareto front, and the error exits."""
import json
import os
import shutil
import tempfile
import unittest

import h5py
import numpy as np

import toolsupport

FINAL = 0.03


def piecewise_curve(rows, peak_strain, peak_mpa, plateau_mpa, soft_end=0.02, reach=FINAL):
    """rows strains evenly from 0 to `reach`, q linear to the peak, linear down to the plateau
    at `soft_end`, flat after it; every corner on the grid of the study's curves."""
    eps = np.round(np.linspace(0.0, reach, rows), 9)
    q = np.interp(eps, [0.0, peak_strain, soft_end, 1.0],
                  [0.0, peak_mpa * 1e6, plateau_mpa * 1e6, plateau_mpa * 1e6])
    return eps, q


def make_variant(study, name, curve, exit_status=0, changes=(), fields=None, dem_per_row=None):
    """A run folder as jobs/tradeoffs.sh leaves it; toolsupport.write_curve books 1 s and
    3 Newton iterations per row, and with dem_per_row that many DEM steps per row.
    fields: a fields.h5 to copy in, or None."""
    folder = os.path.join(study, name)
    os.makedirs(folder)
    dem = None if dem_per_row is None else [dem_per_row] * len(curve[0])
    toolsupport.write_curve(os.path.join(folder, "curve.csv"), *curve, dem_steps=dem)
    with open(os.path.join(folder, "variant.txt"), "w", encoding="utf-8") as stream:
        stream.write("scene=tradeoffs.yaml\nnp=2\n" + "".join(f"set={c}\n" for c in changes))
    with open(os.path.join(folder, "status.txt"), "w", encoding="utf-8") as stream:
        stream.write(f"exit_status={exit_status}\nelapsed_s=100.5\nload_start=2.5\nload_end=3.3\n")
    if fields:
        shutil.copy(fields, os.path.join(folder, "fields.h5"))
    return folder


def band_inclination(run):
    """The band inclination shear_band itself reports for a run folder (its last step)."""
    with tempfile.TemporaryDirectory() as out:
        done = toolsupport.run_tool("shear_band", run, "--out", out)
        assert done.returncode == 0, done.stderr
        with open(os.path.join(out, "shear_band.json"), encoding="utf-8") as stream:
            return json.load(stream)["inclination_deg"]


class TradeoffsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        root = cls.folder.name
        cls.study = os.path.join(root, "study")
        fine = os.path.join(toolsupport.synthetic_run("fine"), "fields.h5")
        paper = os.path.join(toolsupport.synthetic_run("paper"), "fields.h5")
        # Only the first step of the synthetic run: no slip yet, a uniform strain, no band.
        uniform = os.path.join(root, "uniform.h5")
        shutil.copy(paper, uniform)
        with h5py.File(uniform, "a") as h5:
            for name in sorted(h5["steps"])[1:]:
                del h5["steps"][name]
        # reference: 61 rows (61 s, 183 iterations), peak 30 MPa at 1 %, plateau 20 MPa
        make_variant(cls.study, "finest", piecewise_curve(61, 0.010, 30.0, 20.0),
                     changes=["grains.count=400"], fields=fine)
        # +5 % peak, same strain, +5 % plateau, 31 s
        make_variant(cls.study, "medium", piecewise_curve(31, 0.010, 31.5, 21.0),
                     changes=["solver.max_increment=1e-3"], fields=paper)
        # +10 % peak at 1.2 % (+20 %), -10 % plateau, 16 s, no band
        make_variant(cls.study, "coarse", piecewise_curve(16, 0.012, 33.0, 18.0), fields=uniform)
        # as slow as medium and wronger (+8 %): dominated
        make_variant(cls.study, "dominated", piecewise_curve(31, 0.010, 32.4, 20.0))
        # slower than the reference and wrong: dominated
        make_variant(cls.study, "slow", piecewise_curve(121, 0.010, 36.0, 20.0))
        # stopped at 1.5 %, in the softening: -3 %, 11 s to its peak; no plateau
        make_variant(cls.study, "stopped", piecewise_curve(16, 0.010, 29.1, 20.0, reach=0.015),
                     exit_status=1)
        # stopped at 0.5 % while q still rose: the fastest, but its peak is a lower bound
        make_variant(cls.study, "rising", piecewise_curve(6, 0.010, 30.0, 20.0, reach=0.005),
                     exit_status=1)
        cls.out = os.path.join(root, "post")
        cls.done = toolsupport.run_tool("tradeoffs", cls.study, "--out", cls.out)
        with open(os.path.join(cls.out, "tradeoffs.json"), encoding="utf-8") as stream:
            cls.summary = json.load(stream)
        cls.rows = {r["variant"]: r for r in cls.summary["variants"]}
        cls.fine_angle = band_inclination(os.path.dirname(fine))
        cls.paper_angle = band_inclination(os.path.dirname(paper))

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_costs_are_sums_over_the_load_steps(self):
        self.assertEqual(self.done.returncode, 0, self.done.stderr)
        finest = self.rows["finest"]
        self.assertEqual((finest["steps"], finest["newton"]), (61, 183))
        self.assertAlmostEqual(finest["wall_s"], 61.0)
        self.assertAlmostEqual(finest["wall_to_peak_s"], 21.0)  # rows 0 to 1 % by 0.05 %
        self.assertAlmostEqual(self.rows["coarse"]["wall_to_peak_s"], 7.0)  # 0 to 1.2 % by 0.2 %
        self.assertAlmostEqual(finest["job_wall_s"], 100.5)
        self.assertEqual(finest["load"], [2.5, 3.3])
        self.assertEqual(finest["changes"], ["grains.count=400"])
        self.assertEqual(finest["np"], 2)

    def test_relative_errors_against_the_reference(self):
        expected = {"medium": (0.05, 0.0, 0.05), "coarse": (0.10, 0.20, -0.10),
                    "dominated": (0.08, 0.0, 0.0), "slow": (0.20, 0.0, 0.0)}
        for name, (peak, strain, plateau) in expected.items():
            error = self.rows[name]["error"]
            self.assertAlmostEqual(error["peak_q_pa"], peak, places=9, msg=name)
            self.assertAlmostEqual(error["axial_strain_at_peak"], strain, places=6, msg=name)
            self.assertAlmostEqual(error["plateau_q_pa"], plateau, places=9, msg=name)
        self.assertAlmostEqual(self.rows["coarse"]["peak_q_pa"], 33e6, delta=1.0)
        self.assertAlmostEqual(self.rows["coarse"]["axial_strain_at_peak"], 0.012, places=9)
        self.assertAlmostEqual(self.rows["finest"]["plateau_q_pa"], 20e6, delta=1e-6)

    def test_stopped_run_has_its_peak_but_no_plateau(self):
        stopped = self.rows["stopped"]
        self.assertEqual(stopped["status"], "stopped")
        self.assertTrue(stopped["peak_passed"])
        self.assertFalse(self.rows["rising"]["peak_passed"])
        self.assertAlmostEqual(self.rows["rising"]["error"]["peak_q_pa"], -0.5, places=9)
        self.assertAlmostEqual(stopped["reached_strain"], 0.015, places=9)
        self.assertAlmostEqual(stopped["error"]["peak_q_pa"], -0.03, places=9)
        self.assertIsNone(stopped["plateau_q_pa"])
        self.assertIsNone(stopped["error"]["plateau_q_pa"])

    def test_band_angle_and_its_error(self):
        self.assertAlmostEqual(self.fine_angle, 51.0, delta=2.0)
        self.assertAlmostEqual(self.rows["finest"]["band_angle_deg"], self.fine_angle, places=9)
        self.assertAlmostEqual(self.rows["medium"]["band_angle_deg"], self.paper_angle, places=9)
        self.assertAlmostEqual(self.rows["medium"]["error"]["band_angle_deg"],
                               (self.paper_angle - self.fine_angle) / self.fine_angle, places=9)
        self.assertEqual(self.rows["medium"]["band"], "localised")
        self.assertEqual(self.rows["coarse"]["band"], "none")  # uniform strain
        self.assertIsNone(self.rows["coarse"]["band_angle_deg"])
        self.assertIsNone(self.rows["coarse"]["error"]["band_angle_deg"])
        self.assertEqual(self.rows["slow"]["band"], "no fields.h5")

    def test_pareto_front_of_the_runs_past_their_peak(self):
        # (wall to peak, |error|): coarse (7, 10 %), stopped (11, 3 %) and finest (21, 0) are
        # not dominated; medium (11, 5 %) and dominated (11, 8 %) are by stopped, slow (41,
        # 20 %) by finest; rising (6, 50 %) has not passed its peak and does not compete.
        self.assertEqual(sorted(self.summary["pareto_front"]), ["coarse", "finest", "stopped"])

    def test_markdown_table_and_plot(self):
        with open(os.path.join(self.out, "tradeoffs.md"), encoding="utf-8") as stream:
            lines = stream.read().splitlines()
        self.assertEqual(len(lines), 2 + len(self.rows))
        coarse = next(line for line in lines if line.startswith("| coarse |"))
        cells = [c.strip() for c in coarse.strip("|").split("|")]
        self.assertEqual(cells[2:7], ["completed", "16", "48", "16", "7"])
        self.assertEqual(cells[8], "2.5–3.3")
        self.assertEqual(cells[9:12], ["—", "—", "—"])  # no work columns in these curves
        self.assertEqual(cells[12:20], ["33", "+10.0 %", "1.2", "+20.0 %", "18", "-10.0 %",
                                        "none", "—"])
        self.assertEqual(cells[20], "yes")
        self.assertEqual(self.summary["pareto_cost"], "wall_to_peak_s")
        stopped = next(line for line in lines if line.startswith("| stopped |"))
        self.assertIn("| stopped at 1.50 % |", stopped)
        rising = next(line for line in lines if line.startswith("| rising |"))
        self.assertIn("| stopped at 0.50 %, peak not passed |", rising)
        self.assertTrue(os.path.getsize(os.path.join(self.out, "pareto.png")) > 1000)

    def test_bad_input_exits_2_with_the_reason(self):
        with tempfile.TemporaryDirectory() as root:
            cases = [((os.path.join(root, "missing"),), "no study folder"),
                     ((root,), "no variant folder"),
                     ((self.study, "--reference", "nothere", "--out", root),
                      "no reference variant 'nothere'"),
                     ((self.study, "--reference", "rising", "--out", root),
                      "did not pass its peak")]
            for args, message in cases:
                toolsupport.assert_refused(self, message, "tradeoffs", *args)
            broken = os.path.join(root, "broken")
            make_variant(broken, "finest", piecewise_curve(5, 0.01, 1.0, 1.0))
            with open(os.path.join(broken, "finest", "status.txt"), "w", encoding="utf-8") as f:
                f.write("exit_status=zero\n")
            toolsupport.assert_refused(self, "needs exit_status=<integer>", "tradeoffs", broken)


class TradeoffsWorkTest(unittest.TestCase):
    """Curves with the DEM work columns: exact costs, and the front taken in DEM steps."""

    def test_front_in_dem_steps_when_every_run_has_them(self):
        with tempfile.TemporaryDirectory() as root:
            study = os.path.join(root, "study")
            # finest: 61 rows (peak at row 20), 1000 DEM steps a row: 21000 to the peak
            make_variant(study, "finest", piecewise_curve(61, 0.010, 30.0, 20.0), dem_per_row=1000)
            # quick: 11 s of wall to its peak, but 11 x 1000 DEM steps, +5 %
            make_variant(study, "quick", piecewise_curve(31, 0.010, 31.5, 20.0), dem_per_row=1000)
            # lean: 21 s of wall to its peak, 21 x 100 DEM steps, +5 %: it dominates quick in
            # DEM steps, where quick would dominate it in wall time
            make_variant(study, "lean", piecewise_curve(61, 0.010, 31.5, 20.0), dem_per_row=100)
            out = os.path.join(root, "post")
            done = toolsupport.run_tool("tradeoffs", study, "--out", out)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(os.path.join(out, "tradeoffs.json"), encoding="utf-8") as stream:
                summary = json.load(stream)
        rows = {r["variant"]: r for r in summary["variants"]}
        self.assertEqual((rows["quick"]["dem_steps"], rows["quick"]["dem_steps_to_peak"],
                          rows["quick"]["dem_evaluations"]), (31000, 11000, 310))
        self.assertEqual(rows["lean"]["dem_steps_to_peak"], 2100)
        self.assertEqual(summary["pareto_cost"], "dem_steps_to_peak")
        self.assertEqual(sorted(summary["pareto_front"]), ["finest", "lean"])


if __name__ == "__main__":
    unittest.main()
