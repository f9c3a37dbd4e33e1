"""A study report (two runs, the paper's reference) opened in headless Chromium: every image of
the page decodes to a picture, every figure has its caption, the comparison table is rendered.
Skips, saying why, only when chromium is not installed."""
import os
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

    def tearDown(self):
        self.folder.cleanup()

    def test_every_image_of_a_study_report_loads(self):
        first = toolsupport.report_run(self.folder.name)
        second = toolsupport.report_run(self.folder.name, "run2")
        toolsupport.write_low_confinement_curve(second)
        out = os.path.join(self.folder.name, "study")
        done = toolsupport.run_tool("report", first, second, "--out", out,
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
