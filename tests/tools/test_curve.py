"""plot_curve and the curve summary on a synthetic peak-plateau curve with known numbers."""
import json
import os
import tempfile
import unittest

import numpy as np

import toolsupport
from csmtools.curve import CurveError, equilibrium_summary, read_curve, summarize_curve


class CurveSummaryTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.folder.name, "curve.csv")

    def tearDown(self):
        self.folder.cleanup()

    def test_peak_residual_and_modulus_of_a_compression_curve(self):
        toolsupport.write_curve(self.path, *toolsupport.peak_plateau_curve())
        summary = summarize_curve(read_curve(self.path))
        self.assertAlmostEqual(summary["peak_q_mpa"], 38.0, places=9)
        self.assertAlmostEqual(summary["axial_strain_at_peak"], 0.022, places=12)
        self.assertAlmostEqual(summary["residual_q_mpa"], 20.0, places=9)
        self.assertAlmostEqual(summary["initial_modulus_pa"] / (38e6 / 0.022), 1.0, places=9)
        self.assertAlmostEqual(summary["sigma1_at_peak_pa"], 45e6, places=3)

    def test_extension_curve_keeps_its_sign(self):
        eps, q = toolsupport.peak_plateau_curve(modulus=12e6 / 0.01, peak=0.01, plateau=8e6)
        toolsupport.write_curve(self.path, -eps, -q)
        summary = summarize_curve(read_curve(self.path))
        self.assertAlmostEqual(summary["peak_q_mpa"], -12.0, places=9)
        self.assertAlmostEqual(summary["axial_strain_at_peak"], -0.01, places=12)
        self.assertAlmostEqual(summary["residual_q_mpa"], -8.0, places=9)

    def test_missing_column_is_named(self):
        with open(self.path, "w", encoding="utf-8") as stream:
            stream.write("step,axial_strain,q\n0,0,0\n")
        with self.assertRaisesRegex(CurveError, "sigma1"):
            read_curve(self.path)

    def test_script_writes_figure_and_summary(self):
        toolsupport.write_curve(self.path, *toolsupport.peak_plateau_curve())
        out = os.path.join(self.folder.name, "post")
        done = toolsupport.run_tool("plot_curve", self.folder.name, "--paper", "compression",
                                    "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertGreater(os.path.getsize(os.path.join(out, "curve.png")), 10000)
        with open(os.path.join(out, "curve_summary.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        self.assertAlmostEqual(summary["runs"][0]["peak_q_mpa"], 38.0, places=9)
        self.assertEqual(summary["paper"]["peak_q_pa"], 38e6)

    def test_rows_not_in_equilibrium_are_counted_and_drawn_hollow(self):
        eps, q = toolsupport.peak_plateau_curve()
        equilibrium = np.where(eps > 0.05, 0, 1)  # the last rows accepted on their correction
        toolsupport.write_curve(self.path, eps, q, equilibrium=equilibrium)
        out = os.path.join(self.folder.name, "post")
        done = toolsupport.run_tool("plot_curve", self.folder.name, "--out", out)
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(out, "curve_summary.json"), encoding="utf-8") as stream:
            run = json.load(stream)["runs"][0]
        self.assertEqual(run["rows_not_in_equilibrium"], int(np.sum(eps > 0.05)))
        self.assertEqual(run["steps_not_in_equilibrium"][0], int(np.argmax(eps > 0.05)))
        self.assertEqual(run["largest_residual_ratio"], 1e-2)

    def test_a_curve_without_the_equilibrium_columns_has_no_count(self):
        toolsupport.write_curve(self.path, *toolsupport.peak_plateau_curve())
        self.assertIsNone(equilibrium_summary(read_curve(self.path)))

    def test_script_rejects_a_folder_without_curve(self):
        toolsupport.assert_refused(self, "no curve.csv", "plot_curve", self.folder.name)


if __name__ == "__main__":
    unittest.main()
