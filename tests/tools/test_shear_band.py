"""Band geometry and zones: a straight band of known angle (written by the C++ FieldsWriter
through csm_synthetic_run at 51 deg) is recovered; zones follow their written criterion."""
import json
import math
import os
import tempfile
import unittest

import numpy as np

import toolsupport
from csmtools import band

ANGLE = 51.0
HALF_WIDTH = 0.003  # csm_synthetic_run --half-width of the 'fine' run
# Zone I of a sech^2 profile with far field 0: sech^2(d/w) >= 1/2, |d| <= w acosh(sqrt 2).
CORE_WIDTH = 2 * HALF_WIDTH * math.acosh(math.sqrt(2))


def sheared_cloud(angle_deg, count=4000, seed=3):
    """Points in a 0.05 x 0.1 rectangle with a sech^2 strain band through its centre."""
    rng = np.random.default_rng(seed)
    points = rng.uniform([0, 0], [0.05, 0.1], size=(count, 2))
    a = math.radians(angle_deg)
    distance = (points - [0.025, 0.05]) @ [-math.sin(a), math.cos(a)]
    return points, 0.01 + 0.3 / np.cosh(distance / 0.003) ** 2


RECTANGLE = np.array([[[0, 0], [0.05, 0]], [[0.05, 0], [0.05, 0.1]], [[0.05, 0.1], [0, 0.1]],
                      [[0, 0.1], [0, 0]]], float)


class BandGeometryTest(unittest.TestCase):
    def test_axis_of_bands_rising_right_and_left(self):
        for angle in (51.0, 129.0, 65.0):
            points, strain = sheared_cloud(angle)
            found = band.detect_band(points, strain, RECTANGLE)
            self.assertAlmostEqual(found.angle_deg, angle, delta=1.0)
            self.assertAlmostEqual(found.inclination_deg, min(angle, 180 - angle), delta=1.0)

    def test_angular_resolution_of_a_grid(self):
        # A 0.005-spaced grid in the rectangle, the band along its diagonal (chord 0.1118).
        x, y = np.meshgrid(np.arange(0.0025, 0.05, 0.005), np.arange(0.0025, 0.1, 0.005))
        points = np.column_stack([x.ravel(), y.ravel()])
        diagonal = math.degrees(math.atan2(0.1, 0.05))
        found = band.Band(np.array([0.025, 0.05]), np.array([0.05, 0.1]) / math.hypot(0.05, 0.1),
                          np.array([-0.1, 0.05]) / math.hypot(0.05, 0.1), diagonal,
                          (-math.hypot(0.05, 0.1) / 2, math.hypot(0.05, 0.1) / 2), 0.8)
        self.assertAlmostEqual(band.angular_resolution_deg(found, points),
                               math.degrees(math.atan2(0.005, math.hypot(0.05, 0.1))), places=10)

    def test_chord_of_a_diagonal_line_in_the_rectangle(self):
        centre, direction = np.array([0.025, 0.05]), np.array([0.05, 0.1]) / math.hypot(0.05, 0.1)
        low, high = band.chord_in_outline(centre, direction, RECTANGLE)
        self.assertAlmostEqual(high - low, math.hypot(0.05, 0.1), places=12)

    def test_zones_of_a_synthetic_profile(self):
        # r = sech^2(d/w): zone I for |d| <= w acosh(sqrt 2) = 0.8814 w,
        # zone II up to w acosh(1/sqrt 0.15) = 1.5956 w, zone III beyond.
        w = 1.0
        distance = np.array([0.0, 0.5, 0.87, 0.90, 1.2, 1.59, 1.61, 3.0, -0.87, -1.2, -2.0])
        profile = 0.02 + 0.4 / np.cosh(distance / w) ** 2
        zones = band.classify_zones(profile, far=0.02, peak=0.42)
        self.assertEqual(zones.tolist(), [1, 1, 1, 2, 2, 2, 3, 3, 1, 2, 3])

    def test_localisation_needs_a_band_above_the_far_field(self):
        self.assertTrue(band.is_localised(far=0.01, peak=0.02))
        self.assertFalse(band.is_localised(far=0.01, peak=0.012))
        self.assertFalse(band.is_localised(far=0.0, peak=0.0))

    def test_uniform_field_has_no_band(self):
        with self.assertRaises(band.BandError):
            band.classify_zones(np.full(10, 0.01), far=0.01, peak=0.01)
        with self.assertRaises(band.BandError):
            band.fit_axis(np.random.default_rng(1).uniform(size=(50, 2)), np.full(50, 0.01))


class ShearBandToolTest(unittest.TestCase):
    summaries = {}

    def run_tool(self, run, *options):
        """The summary of shear_band on a synthetic run, run once per set of arguments."""
        key = (run, *options)
        if key not in self.summaries:
            self.summaries[key] = self._run_tool(run, *options)
        return self.summaries[key]

    def _run_tool(self, run, *options):
        with tempfile.TemporaryDirectory() as out:
            done = toolsupport.run_tool("shear_band", toolsupport.synthetic_run(run), "--out", out,
                                        *options)
            self.assertEqual(done.returncode, 0, done.stderr)
            for name in ("band_map.png", "band_profiles.png"):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 10000)
            with open(os.path.join(out, "shear_band.json"), encoding="utf-8") as stream:
                return json.load(stream)

    def test_known_angle_and_thickness_in_the_reference_configuration(self):
        summary = self.run_tool("fine", "--configuration", "reference")
        self.assertAlmostEqual(summary["inclination_deg"], ANGLE, delta=2.0)
        self.assertGreater(summary["resolution_deg"], 0.0)
        self.assertLess(summary["resolution_deg"], 10.0)
        self.assertEqual(summary["rises_to_the"], "right")
        self.assertTrue(summary["localised"])
        self.assertAlmostEqual(summary["thickness_m"] / CORE_WIDTH, 1.0, delta=0.15)
        self.assertIn("quantile", summary["detection_criterion"])
        self.assertIn("zone I", summary["zone_criterion"])

    def test_known_angle_on_the_deformed_mesh(self):
        # The last step is compressed 3 % vertically: tan(angle) shrinks by 0.97.
        summary = self.run_tool("fine")
        expected = math.degrees(math.atan(0.97 * math.tan(math.radians(ANGLE))))
        self.assertAlmostEqual(summary["inclination_deg"], expected, delta=2.0)

    def test_sections_see_the_damaged_core(self):
        summary = self.run_tool("fine")  # the last step, 3
        self.assertEqual(len(summary["sections"]), 3)
        for section in summary["sections"]:
            zone = np.array(section["zone"])
            e = np.array(section["void_ratio"])
            zc = np.array(section["cohesive_coordination"])
            self.assertGreater(e[zone == 1].mean(), e[zone == 2].mean())
            self.assertGreater(e[zone == 2].mean(), e[zone == 3].mean())
            self.assertLess(zc[zone == 1].mean(), zc[zone == 3].mean())
            distance = np.abs(section["distance"])
            self.assertLess(distance[zone == 1].max(), distance[zone == 3].min())

    def test_paper_mesh_band_within_two_degrees(self):
        summary = self.run_tool("paper", "--configuration", "reference")
        self.assertAlmostEqual(summary["inclination_deg"], ANGLE, delta=2.0)

    def test_unknown_step_is_named(self):
        run = toolsupport.synthetic_run("paper")
        toolsupport.assert_refused(self, "no step 99", "shear_band", run, "--step", "99",
                                   "--out", tempfile.gettempdir())


if __name__ == "__main__":
    unittest.main()
