"""Mohr-Coulomb fit: known c and phi recovered from synthetic peaks, the paper's consistency."""
import json
import math
import os
import tempfile
import unittest

import toolsupport
from csmtools.mohr import MohrError, fit_envelope


def peak_sigma1(sigma3, c, phi_deg):
    kp = math.tan(math.radians(45 + phi_deg / 2)) ** 2
    return kp * sigma3 + 2 * c * math.sqrt(kp)


class MohrCoulombTest(unittest.TestCase):
    def test_known_cohesion_and_friction_are_recovered(self):
        sigma3 = [2e6, 7e6, 12e6]
        sigma1 = [peak_sigma1(s, 3e6, 40.0) for s in sigma3]
        fit = fit_envelope(sigma3, sigma1)
        self.assertAlmostEqual(fit["c"] / 1e6, 3.0, delta=1e-6)
        self.assertAlmostEqual(fit["phi_deg"], 40.0, delta=1e-6)

    def test_paper_parameters_give_the_paper_peak(self):
        # c = 3 MPa, phi = 40 deg: q = sigma1 - sigma3 = 38.1 MPa at sigma3 = 7 MPa (notes.md).
        self.assertAlmostEqual((peak_sigma1(7e6, 3e6, 40.0) - 7e6) / 1e6, 38.1, delta=0.05)

    def test_one_confinement_is_refused(self):
        with self.assertRaisesRegex(MohrError, "two confining pressures"):
            fit_envelope([7e6, 7e6], [45e6, 46e6])

    def test_script_from_curves_and_points(self):
        with tempfile.TemporaryDirectory() as folder:
            runs = []
            for sigma3 in (2e6, 7e6):
                run = os.path.join(folder, f"s{sigma3 / 1e6:g}")
                os.makedirs(run)
                q_peak = peak_sigma1(sigma3, 2.5e6, 35.0) - sigma3
                eps, q = toolsupport.peak_plateau_curve(modulus=q_peak / 0.02, peak=0.02,
                                                        plateau=0.5 * q_peak)
                toolsupport.write_curve(os.path.join(run, "curve.csv"), eps, q, sigma3=sigma3)
                runs.append(run)
            q12 = (peak_sigma1(12e6, 2.5e6, 35.0) - 12e6) / 1e6
            out = os.path.join(folder, "post")
            done = toolsupport.run_tool("mohr_coulomb", *runs, "--points", f"12:{q12!r}",
                                        "--out", out)
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(os.path.join(out, "mohr_coulomb.json"), encoding="utf-8") as stream:
                summary = json.load(stream)
            self.assertAlmostEqual(summary["c_mpa"], 2.5, delta=1e-6)
            self.assertAlmostEqual(summary["phi_deg"], 35.0, delta=1e-6)
            self.assertEqual(len(summary["points"]), 3)
            self.assertTrue(os.path.isfile(os.path.join(out, "mohr_coulomb.png")))

    def test_script_rejects_a_malformed_point(self):
        toolsupport.assert_refused(self, "SIGMA3:Q", "mohr_coulomb", "--points", "7-38", "2:20")


if __name__ == "__main__":
    unittest.main()
