"""band_sections: void ratio and Zc profiles across a band of known shape.

The synthetic run (csm_synthetic_run, 'fine': 20 x 40 Q8 on 0.05 x 0.1 m, band at 51 deg,
w = 3 mm) writes e = 0.24 + 0.06 sech^2(d/w) and Zc = 3 - 2 sech^2(d/w) at every gp of a
slipping step, d being the reference distance to the band axis: the core maximum is 0.30, and
the r = 0.5 and r = 0.15 crossings of the dilation follow from the profile in closed form.
"""
import json
import math
import os
import shutil
import tempfile
import unittest

import numpy as np

import toolsupport
from csmtools import sections

HALF_WIDTH = 0.003  # csm_synthetic_run --half-width of the 'fine' run
ELEMENT = 0.0025    # 0.05 m / 20 elements
E_OUT, E_RISE = 0.24, 0.06
# The fitted axis turns about 0.5 deg from the written 51 deg, which moves x_SB by up to 0.2 mm
# at sections 1 and 3 (0.02 m from the centre): zones nest in |x_SB| up to this slack.
AXIS_SLACK = 0.1 * ELEMENT


def sech2_crossing(level, far, e_max):
    """|d| where the synthetic profile's r = (e - far) / (e_max - far) equals `level`."""
    damage = (far + level * (e_max - far) - E_OUT) / E_RISE
    return HALF_WIDTH * math.acosh(1.0 / math.sqrt(damage))


class ProfileZonesTest(unittest.TestCase):
    """The zone and width rules on a finely sampled Gaussian profile across the band."""

    def test_gaussian_profile(self):
        w = 0.002
        d = np.linspace(-0.01, 0.01, 2001)
        e = 0.2 + 0.1 * np.exp(-(d / w) ** 2)
        zc = 3.0 - 2.0 * np.exp(-(d / w) ** 2)
        out = sections.profile_zones(d, e, zc, far_void_ratio=0.2)
        self.assertAlmostEqual(out["core_max_void_ratio"], 0.3, places=12)
        self.assertAlmostEqual(out["core_max_distance_m"], 0.0, places=12)
        # r = exp(-(d/w)^2): r = 1/2 at |d| = w sqrt(ln 2), r = 0.15 at w sqrt(ln(1/0.15)).
        self.assertAlmostEqual(out["core_width_m"], 2 * w * math.sqrt(math.log(2)), delta=1e-6)
        self.assertAlmostEqual(out["band_width_m"], 2 * w * math.sqrt(math.log(1 / 0.15)),
                               delta=1e-6)
        r = np.exp(-(d / w) ** 2)
        expected = np.where(r >= 0.5, 1, np.where(r >= 0.15, 2, 3))
        clear = (np.abs(r - 0.5) > 1e-9) & (np.abs(r - 0.15) > 1e-9)
        self.assertEqual(out["zone"][clear].tolist(), expected[clear].tolist())
        self.assertEqual(sorted(set(expected.tolist())), [1, 2, 3])
        self.assertAlmostEqual(out["core_min_cohesive_coordination"], 1.0, places=12)

    def test_crossing_interpolates_between_bracketing_gps(self):
        d = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
        r = np.array([0.0, 0.4, 1.0, 0.8, 0.6])
        self.assertAlmostEqual(sections.crossing(d, r, 2, 0.5, -1), -1.0 + 1.0 / 6.0)
        self.assertIsNone(sections.crossing(d, r, 2, 0.5, +1))

    def test_open_side_leaves_the_width_open(self):
        d = np.linspace(0.0, 0.01, 11)
        e = 0.3 - 5.0 * d
        out = sections.profile_zones(d, e, np.full(11, 2.0), far_void_ratio=0.25)
        self.assertIsNone(out["zone_bounds_m"]["core"][0])
        self.assertAlmostEqual(out["zone_bounds_m"]["core"][1], 0.005, places=12)
        self.assertIsNone(out["core_width_m"])

    def test_compacting_section_has_no_zones(self):
        out = sections.profile_zones([-1.0, 0.0, 1.0], [0.2, 0.19, 0.2], [3, 3, 3],
                                     far_void_ratio=0.2)
        self.assertFalse(out["dilating"])
        self.assertIsNone(out["zone"])

    def test_section_positions(self):
        self.assertEqual(sections.section_fractions(3), [0.25, 0.5, 0.75])


class BandSectionsToolTest(unittest.TestCase):
    summaries = {}

    def summary(self, *options):
        """The summary of band_sections on the 'fine' synthetic run, once per option set."""
        if options not in self.summaries:
            with tempfile.TemporaryDirectory() as out:
                done = toolsupport.run_tool("band_sections", toolsupport.synthetic_run("fine"),
                                            "--out", out, *options)
                self.assertEqual(done.returncode, 0, done.stderr)
                self.assertGreater(os.path.getsize(os.path.join(out, "band_sections.png")), 10000)
                with open(os.path.join(out, "band_sections.json"), encoding="utf-8") as stream:
                    self.summaries[options] = json.load(stream)
        return self.summaries[options]

    def test_core_maximum_width_and_zones_in_the_reference_configuration(self):
        summary = self.summary("--configuration", "reference")
        self.assertEqual(summary["step"], 3)
        self.assertAlmostEqual(summary["inclination_deg"], 51.0, delta=2.0)
        self.assertAlmostEqual(summary["strip_width_m"], ELEMENT, places=12)
        self.assertFalse(summary["strips_overlap"])  # sections 20 mm apart, strips 2.5 mm wide
        self.assertAlmostEqual(summary["far_void_ratio"], E_OUT, delta=1e-3)
        self.assertAlmostEqual(summary["initial_void_ratio_mean"], E_OUT, places=12)
        self.assertEqual([s["fraction"] for s in summary["sections"]], [0.25, 0.5, 0.75])
        far = summary["far_void_ratio"]
        for s in summary["sections"]:
            e_max = s["core_max_void_ratio"]
            self.assertAlmostEqual(e_max, E_OUT + E_RISE, delta=1e-2)
            self.assertLessEqual(e_max, E_OUT + E_RISE + 1e-12)
            # Widths against the closed-form crossings for this section's far and max levels,
            # and against the ideal ones (e_max = 0.30, far = 0.24): 2w acosh(sqrt 2), ...
            self.assertAlmostEqual(s["core_width_m"] / (2 * sech2_crossing(0.5, far, e_max)),
                                   1.0, delta=0.05)
            self.assertAlmostEqual(s["band_width_m"] / (2 * sech2_crossing(0.15, far, e_max)),
                                   1.0, delta=0.05)
            self.assertAlmostEqual(s["core_width_m"] / (2 * HALF_WIDTH * math.acosh(math.sqrt(2))),
                                   1.0, delta=0.1)
            distance = np.abs(s["distance_m"])
            zone = np.array(s["zone"])
            self.assertLess(distance[zone == 1].max(), distance[zone == 2].min() + AXIS_SLACK)
            self.assertLess(distance[zone == 2].max(), distance[zone == 3].min() + AXIS_SLACK)
            means = s["zone_means"]
            self.assertGreater(means["core"]["void_ratio"], means["transition"]["void_ratio"])
            self.assertGreater(means["transition"]["void_ratio"], means["outside"]["void_ratio"])
            self.assertLess(means["core"]["cohesive_coordination"],
                            means["outside"]["cohesive_coordination"])
            # Zc = 3 - 2 (e - 0.24) / 0.06 at the gp of largest e.
            self.assertAlmostEqual(s["core_min_cohesive_coordination"],
                                   3 - 2 * (e_max - E_OUT) / E_RISE, places=9)
        self.assertIn("strip", summary["sampling_rule"])
        self.assertIn("zone I (core) r >= 0.5", summary["zone_criterion"])

    def test_deformed_configuration(self):
        summary = self.summary()
        for s in summary["sections"]:
            self.assertAlmostEqual(s["core_max_void_ratio"], E_OUT + E_RISE, delta=1e-2)
            self.assertAlmostEqual(s["core_width_m"] / (2 * HALF_WIDTH * math.acosh(math.sqrt(2))),
                                   1.0, delta=0.15)

    def test_section_count(self):
        summary = self.summary("--sections", "5")
        self.assertEqual([s["fraction"] for s in summary["sections"]],
                         [k / 6 for k in range(1, 6)])


class BandSectionsErrorTest(unittest.TestCase):
    def expect_error(self, run, *options, message):
        with tempfile.TemporaryDirectory() as out:
            toolsupport.assert_refused(self, message, "band_sections", run, "--out", out, *options)
            self.assertEqual(os.listdir(out), [])

    def test_step_without_a_band(self):
        # Step 1 of the synthetic run compresses without slip: a uniform strain field.
        self.expect_error(toolsupport.synthetic_run("fine"), "--step", "1",
                          message="no shear band at step 1")

    def test_missing_step(self):
        self.expect_error(toolsupport.synthetic_run("fine"), "--step", "99", message="no step 99")

    def test_missing_dataset(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "fields.h5")
            shutil.copy(os.path.join(toolsupport.synthetic_run("paper"), "fields.h5"), path)
            with toolsupport.h5py.File(path, "a") as h5:
                del h5["steps/000003/cohesive_coordination"]
            self.expect_error(path, message="lacks cohesive_coordination")

    def test_no_fields_file(self):
        with tempfile.TemporaryDirectory() as folder:
            self.expect_error(folder, message="no fields.h5")

    def test_bad_section_count(self):
        self.expect_error(toolsupport.synthetic_run("fine"), "--sections", "0",
                          message="at least one")

    def test_strip_too_narrow(self):
        self.expect_error(toolsupport.synthetic_run("paper"), "--strip-width", "1e-6",
                          message="widen the strip")


if __name__ == "__main__":
    unittest.main()
