"""A study report (two runs, the paper's reference) opened in headless Chromium: every image of
the page decodes to a picture, every figure has its caption, the comparison table is rendered.
Skips, saying why, only when chromium is not installed."""
import os
import shutil
import tempfile
import unittest

import browser
import toolsupport

IMAGES = """return Array.from(document.images).map(
    i => ({alt: i.alt, complete: i.complete, width: i.naturalWidth, height: i.naturalHeight}));"""
CAPTIONS = """return Array.from(document.querySelectorAll('figure')).map(
    f => f.querySelector('figcaption').textContent);"""
TABLE = """return Array.from(document.querySelectorAll('table.comparison tr')).map(
    r => r.cells[0].textContent);"""


@unittest.skipIf(browser.missing(), browser.missing())
class ReportInBrowserTest(unittest.TestCase):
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

    def test_every_image_of_a_study_report_loads(self):
        second = os.path.join(self.folder.name, "run2")
        shutil.copytree(self.run_dir, second)
        eps, q = toolsupport.peak_plateau_curve(modulus=20e6 / 0.015, peak=0.015, plateau=12e6)
        toolsupport.write_curve(os.path.join(second, "curve.csv"), eps, q, sigma3=2e6)
        out = os.path.join(self.folder.name, "study")
        done = toolsupport.run_tool("report", self.run_dir, second, "--out", out,
                                    "--paper", "compression")
        self.assertEqual(done.returncode, 0, done.stderr)
        page = os.path.join(out, "report.html")
        with open(page, encoding="utf-8") as stream:
            embedded = stream.read().count("data:image/png;base64,")
        with browser.Browser() as chromium:
            chromium.open(page)
            images = chromium.script(IMAGES)
            captions = chromium.script(CAPTIONS)
            rows = chromium.script(TABLE)
        # two runs of six figures each, then the study's curves and Mohr circles
        self.assertEqual(len(images), embedded)
        self.assertEqual(len(images), 14)
        for image in images:
            self.assertTrue(image["complete"] and image["width"] > 0 and image["height"] > 0,
                            f"image {image['alt']} did not load: {image}")
        self.assertEqual(len(captions), len(images))
        self.assertTrue(all(c.startswith("Paper Fig") for c in captions), captions)
        self.assertEqual(rows[0], "quantity")
        self.assertIn("peak q", rows)
        self.assertIn("Mohr–Coulomb c, φ", rows)


if __name__ == "__main__":
    unittest.main()
