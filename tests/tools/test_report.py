"""fields and report on a run folder made of the synthetic run, a curve and a VE checkpoint:
every part, the paper-against-csm table, the captions, a stopped run, the page as HTML5."""
import json
import os
import re
import tempfile
import unittest

import h5py
import html5lib
import numpy as np

import toolsupport


def comparison_row(page, quantity):
    """The cells after the quantity and the paper's value in the paper-against-csm table."""
    table = page[page.index('<table class="comparison">'):]
    table = table[:table.index("</table>")]
    row = re.search(f"<tr><th>{re.escape(quantity)}</th><td>[^<]*</td>(.*?)</tr>", table)
    return row.group(1)


def make_report(*args):
    """Runs tools/report with args; returns the page (report.html of --out, else RUN/post)."""
    done = toolsupport.run_tool("report", *args)
    if done.returncode != 0:
        raise AssertionError(done.stderr)
    out = args[args.index("--out") + 1] if "--out" in args else os.path.join(args[0], "post")
    with open(os.path.join(out, "report.html"), encoding="utf-8") as stream:
        return stream.read()


class ReportPageTest(unittest.TestCase):
    """One report of the synthetic run with the paper's reference, read by every test."""

    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        cls.run_dir = toolsupport.report_run(cls.folder.name)
        cls.page = make_report(cls.run_dir, "--paper", "compression")

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_report_holds_every_part(self):
        page = self.page
        self.assertNotIn("not available", page)
        # curve, strain maps, band map, band profiles, band sections, VE snapshot
        self.assertEqual(page.count("data:image/png;base64,"), 6)
        for text in ("peak_q_mpa", "inclination_deg", "zone_criterion", "cohesive_coordination",
                     "core_max_void_ratio", "core_width_m"):
            self.assertIn(text, page)

    def test_page_is_valid_html5_and_every_figure_names_the_papers(self):
        page = self.page
        html5lib.HTMLParser(strict=True).parse(page)  # raises at the first parse error
        captions = re.findall(r"<figcaption>([^<]*)</figcaption>", page)
        self.assertEqual(len(captions), page.count("<img "))
        self.assertEqual(len(captions), 6)
        for caption in captions:
            self.assertRegex(caption, r"^Paper Figs?\. \d")
        self.assertIn("Paper Fig. 7: von Mises strain", page)
        self.assertIn("Paper Fig. 3(a)", page)

    def test_table_compares_the_paper_with_the_run(self):
        page = self.page
        self.assertLess(page.index('<table class="comparison">'), page.index("<h2>Run "))
        # the synthetic curve: 38 MPa at 2.2 %, down to 20 MPa by 4 %, to 8 %
        self.assertIn(">38.0 MPa</td>", comparison_row(page, "peak q"))
        self.assertIn(">2.2 %</td>", comparison_row(page, "axial strain at the peak"))
        self.assertIn(">20.0 MPa (21 rows)</td>", comparison_row(page, "plateau q, mean over 5–7 %"))
        with open(os.path.join(self.run_dir, "post", "shear_band.json"), encoding="utf-8") as f:
            band = json.load(f)
        self.assertIn(f">{band['inclination_deg']:.1f}° ± {band['resolution_deg']:.0f}° (one gp "
                      "spacing over the band) at 3 % (step 3)</td>",
                      comparison_row(page, "band inclination to the horizontal"))
        with open(os.path.join(self.run_dir, "post", "band_sections.json"), encoding="utf-8") as f:
            core = json.load(f)["core_max_void_ratio"]
        self.assertIn(f">{core:.3f} at 3 %",
                      comparison_row(page, "largest void ratio in the band core"))
        self.assertIn('class="short" colspan="1">no sweep',
                      comparison_row(page, "Mohr–Coulomb c, φ"))


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.run_dir = toolsupport.report_run(self.folder.name)

    def tearDown(self):
        self.folder.cleanup()

    def test_fields_picks_the_nearest_steps(self):
        done = toolsupport.run_tool("fields", self.run_dir, "--strains", "1", "2.4", "9")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(os.path.join(self.run_dir, "post", "fields.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        # csm_synthetic_run stores steps 1..3 at 1 %, 2 %, 3 % axial strain.
        self.assertEqual([m["step"] for m in summary["maps"]], [1, 2, 3])

    def test_stopped_run_is_not_presented_as_complete(self):
        eps, q = toolsupport.peak_plateau_curve()
        rising = eps <= 0.0114
        toolsupport.write_curve(os.path.join(self.run_dir, "curve.csv"), eps[rising], q[rising])
        with h5py.File(os.path.join(self.run_dir, "checkpoint_0003.h5"), "a") as h5:
            h5["scene"] = np.frombuffer(b"loading:\n  final_axial_strain: 0.07\n", np.uint8)
        with open(os.path.join(self.run_dir, "log.txt"), "w", encoding="utf-8") as log:
            log.write("step 11 ...\nload step 12 failed: stopped at axial strain 0.011000\n")
        page = make_report(self.run_dir, "--paper", "compression")
        self.assertIn('<p class="stopped">This run is not complete: stopped at 1.1 % axial '
                      "strain, before the scene&#x27;s final 7 %. Everything below", page)
        self.assertIn("csm: load step 12 failed: stopped at axial strain 0.011000", page)
        self.assertIn('class="short">stopped at 1.1 % of the scene&#x27;s 7 %',
                      comparison_row(page, "how the run ended"))
        self.assertIn('class="short">not reached (the run ended at 1.1 %)',
                      comparison_row(page, "plateau q, mean over 5–7 %"))
        self.assertIn("q did not fall after it, so not a peak", comparison_row(page, "peak q"))
        # with the job's record of exit status 0 the same folder is complete
        with open(os.path.join(self.run_dir, "status.txt"), "w", encoding="utf-8") as status:
            status.write("exit_status=0\nelapsed_s=10\n")
        self.assertIn('<p class="completed">Completed', make_report(self.run_dir))

    def test_rows_not_in_equilibrium_are_marked_in_the_table(self):
        eps, q = toolsupport.peak_plateau_curve()
        equilibrium = [0 if 0.0215 < e < 0.0225 or e > 0.0685 else 1 for e in eps]
        toolsupport.write_curve(os.path.join(self.run_dir, "curve.csv"), eps, q,
                                equilibrium=equilibrium)
        page = make_report(self.run_dir)
        self.assertIn('class="off">38.0 MPa (that row is not in equilibrium)',
                      comparison_row(page, "peak q"))
        self.assertIn('class="off">20.0 MPa (21 rows), 2 of them not in equilibrium',
                      comparison_row(page, "plateau q, mean over 5–7 %"))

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

    def test_study_report_fits_mohr_coulomb_and_overlays_the_paper(self):
        second = os.path.join(self.folder.name, "run2")
        toolsupport.write_low_confinement_curve(second)
        out = os.path.join(self.folder.name, "study")
        page = make_report(self.run_dir, second, "--out", out, "--paper", "compression")
        self.assertIn("phi_deg", page)
        # The second run has no fields.h5: the page says so instead of failing.
        self.assertIn("not available: no fields.h5", page)
        with open(os.path.join(out, "mohr_coulomb.json"), encoding="utf-8") as stream:
            fit = json.load(stream)
        self.assertIn(f">{fit['c_mpa']:.2f} MPa, {fit['phi_deg']:.1f}° (2 peaks)</td>",
                      comparison_row(page, "Mohr–Coulomb c, φ"))
        # only the run at the paper's 7 MPa has a column
        self.assertEqual(page.count("<th>csm: "), 1)
        # the study's curves with the paper's reference
        with open(os.path.join(out, "curve_summary.json"), encoding="utf-8") as stream:
            study = json.load(stream)
        self.assertEqual(len(study["runs"]), 2)
        self.assertEqual(study["paper"]["peak_q_pa"], 38e6)


if __name__ == "__main__":
    unittest.main()
