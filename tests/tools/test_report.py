"""fields and report on a run folder made of the synthetic run, a curve and a VE checkpoint."""
import json
import os
import shutil
import tempfile
import unittest

import toolsupport


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.run_dir = os.path.join(self.folder.name, "run")
        shutil.copytree(toolsupport.synthetic_run("paper"), self.run_dir)
        shutil.rmtree(os.path.join(self.run_dir, "post"), ignore_errors=True)
        toolsupport.write_curve(os.path.join(self.run_dir, "curve.csv"),
                                *toolsupport.peak_plateau_curve())
        toolsupport.write_ve_file(os.path.join(self.run_dir, "checkpoint_0003.h5"))

    def tearDown(self):
        self.folder.cleanup()

    def test_fields_picks_the_nearest_steps(self):
        done = toolsupport.run_tool("fields", self.run_dir, "--strains", "1", "2.4", "9")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.run_dir, "post", "fields.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        # csm_synthetic_run stores steps 1..3 at 1 %, 2 %, 3 % axial strain.
        self.assertEqual([m["step"] for m in summary["maps"]], [1, 2, 3])

    def test_report_holds_every_part(self):
        done = toolsupport.run_tool("report", self.run_dir, "--paper", "compression")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.run_dir, "post", "report.html"), encoding="utf-8") as stream:
            page = stream.read()
        self.assertNotIn("not available", page)
        # curve, strain maps, band map, band profiles, band sections, VE snapshot
        self.assertEqual(page.count("data:image/png;base64,"), 6)
        for text in ("peak_q_mpa", "inclination_deg", "zone_criterion", "cohesive_coordination",
                     "core_max_void_ratio", "core_width_m"):
            self.assertIn(text, page)

    def test_report_counts_the_rows_not_in_equilibrium(self):
        eps, q = toolsupport.peak_plateau_curve()
        equilibrium = [0 if e > 0.077 else 1 for e in eps]  # the last three rows
        toolsupport.write_curve(os.path.join(self.run_dir, "curve.csv"), eps, q,
                                equilibrium=equilibrium)
        done = toolsupport.run_tool("report", self.run_dir)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.run_dir, "post", "report.html"), encoding="utf-8") as stream:
            page = stream.read()
        self.assertIn(f"3 of {len(eps)} rows are not in equilibrium", page)
        self.assertIn("steps 78, 79, 80", page)
        self.assertIn("largest residual ratio |R_free|/|f_boundary| is 0.01", page)

    def test_study_report_fits_mohr_coulomb(self):
        second = os.path.join(self.folder.name, "run2")
        os.makedirs(second)
        eps, q = toolsupport.peak_plateau_curve(modulus=20e6 / 0.015, peak=0.015, plateau=12e6)
        toolsupport.write_curve(os.path.join(second, "curve.csv"), eps, q, sigma3=2e6)
        out = os.path.join(self.folder.name, "study")
        done = toolsupport.run_tool("report", self.run_dir, second, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "report.html"), encoding="utf-8") as stream:
            page = stream.read()
        self.assertIn("phi_deg", page)
        # The second run has no fields.h5: the page says so instead of failing.
        self.assertIn("not available: no fields.h5", page)


if __name__ == "__main__":
    unittest.main()
