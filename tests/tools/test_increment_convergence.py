"""jobs/increment-convergence.sh and tools/increment_convergence on two real runs: the band
scene (config/scenes/band.yaml, 32 gps, through its peak into a band by 0.9 %) at its own and
at halved increments, 1 rank, about 10 s each. The job's resolved scenes, the increments the
halved run took, its resumption from a checkpoint (the same curve), then the tool's figures
against values computed here from curve.csv and fields.h5 (the band through tools/shear_band
and tools/band_sections at the step the tool names), its verdicts against the bounds, a run
against itself, a run against its curve with q scaled by 1.05, and its refusals."""
import csv
import glob
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import h5py
import numpy as np
import yaml

import toolsupport
from halving_support import (REACHED, chord_course, column, first_step_at, read_rows,
                             scene_value, tool_json)

TOP = os.path.dirname(toolsupport.TOOLS)
SCENE = os.path.join(TOP, "config", "scenes", "band.yaml")
HALVED = ("solver.initial_increment", "solver.max_increment", "path.max_increment")
# Strains (%) inside the band scene's 0.9 %: bonds break from about 0.45 %, q peaks at 0.7 %.
OPTIONS = ["--bond-strains", "0.6", "0.75", "--band-strains", "0.8", "0.9", "--q-strains",
           "0.45", "0.8", "--core-strain", "0.9", "--plateau", "0.8", "0.9"]


class IncrementConvergenceTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        build = os.environ.get("CSM_BUILD_DIR")
        if not build:
            raise RuntimeError("CSM_BUILD_DIR is not set: run these tests through ctest")
        cls.folder = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.folder.name, "halving")
        cls.env = dict(os.environ, SCENE=SCENE, NP="1", CSM_BUILD_DIR=build,
                       CSM_VE_CACHE=os.path.join(cls.folder.name, "ve.h5"))
        cls.job = cls.run_job()
        cls.base, cls.halved = (os.path.join(cls.out, n) for n in ("base", "halved"))
        cls.summary = cls.compare(cls.base, cls.halved)

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    @classmethod
    def run_job(cls, out=None, **env):
        return subprocess.run(["bash", os.path.join(TOP, "jobs", "increment-convergence.sh"),
                               out or cls.out], env=dict(cls.env, **env), capture_output=True,
                              text=True, timeout=600, check=False)

    @classmethod
    def compare(cls, run_a, run_b, *extra, expect=None):
        out = tempfile.mkdtemp(dir=cls.folder.name)
        done = toolsupport.run_tool("increment_convergence", run_a, run_b, "--out", out,
                                    *OPTIONS, *extra)
        assert done.returncode in (0, 1), done.stderr
        with open(os.path.join(out, "increment_convergence.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        assert done.returncode == int(summary["failed"]), (done.returncode, summary["failed"])
        return summary

    def checked(self, summary, prefix):
        (row,) = [r for r in summary["checked"] if r["figure"].startswith(prefix)]
        return row

    def test_the_job_halves_the_bounds_of_the_resolved_scene_and_prints_the_table(self):
        scenes = {}
        for name in ("base", "halved"):
            with open(os.path.join(self.out, f"{name}.yaml"), encoding="utf-8") as stream:
                scenes[name] = yaml.safe_load(stream)
        bound = scene_value(scenes["halved"], "solver.max_increment")
        for key in HALVED:
            self.assertEqual(scene_value(scenes["halved"], key),
                             scene_value(scenes["base"], key) / 2, key)
            section, leaf = key.split(".")
            scenes["halved"][section][leaf] = scenes["base"][section][leaf]
        self.assertEqual(scenes["halved"], scenes["base"])  # nothing else changed
        steps = [np.diff(column(read_rows(r), "axial_strain")).max()
                 for r in (self.base, self.halved)]
        self.assertLessEqual(steps[1], bound * (1 + 1e-9))
        self.assertGreater(steps[0], bound * 1.5)
        with open(os.path.join(self.out, "post", "increment_convergence.md"),
                  encoding="utf-8") as stream:
            self.assertIn(stream.read(), self.job.stdout)
        with open(os.path.join(self.out, "post", "increment_convergence.json"),
                  encoding="utf-8") as stream:
            table = json.load(stream)
        checks = [table["runs"][n]["check_equilibrium"] for n in ("base", "halved")]
        self.assertTrue(all(c is not None and not c["failed"] for c in checks))
        self.assertEqual([c["steps"] for c in checks],
                         [len(read_rows(r)) for r in (self.base, self.halved)])
        complete = all(table["runs"][n]["outcome"]["exit_status"] == 0 for n in table["names"])
        self.assertEqual(self.job.returncode, 0 if complete and not table["failed"] else 1,
                         self.job.stderr)
        again = self.run_job()
        self.assertEqual(again.returncode, 2)
        self.assertIn("already exists", again.stderr)

    def test_resume_restarts_an_interrupted_run_from_its_newest_checkpoint(self):
        copy = os.path.join(self.folder.name, "resumed")
        shutil.copytree(self.out, copy, symlinks=True)
        halved = os.path.join(copy, "halved")
        rows = read_rows(halved)
        checkpoints = sorted(glob.glob(os.path.join(halved, "checkpoint_*.h5")))
        os.remove(os.path.join(halved, "status.txt"))  # as if killed after the last checkpoint
        os.remove(checkpoints[-1])
        done = self.run_job(copy, RESUME="1")
        self.assertIn("job: base ended before (exit 0), kept", done.stdout)
        self.assertIn(f"--restart {checkpoints[-2]}", done.stdout)
        again = read_rows(halved)
        self.assertEqual(len(again), len(rows))
        for before, after in zip(rows, again):  # exact restarts: all but the wall times
            self.assertEqual({k: v for k, v in before.items() if k != "wall_s"},
                             {k: v for k, v in after.items() if k != "wall_s"})

    def test_the_figures_are_those_of_curve_csv_and_fields_h5(self):
        for name, run in zip(self.summary["names"], (self.base, self.halved)):
            got = self.summary["runs"][name]
            rows = read_rows(run)
            eps, q = np.abs(column(rows, "axial_strain")), column(rows, "q")
            top = int(np.argmax(np.abs(q)))
            self.assertTrue(np.any(np.abs(q[top:]) <= 0.98 * abs(q[top])))  # a peak, passed
            self.assertEqual(got["peak_q"]["value"], q[top])
            self.assertEqual(got["peak_strain"]["value"], column(rows, "axial_strain")[top])
            inside = (eps >= 0.008) & (eps <= 0.009 * (1 + 1e-9))
            self.assertAlmostEqual(got["plateau"]["value"], np.mean(q[inside]), delta=1e-6)
            for strain, figure in zip((0.0045, 0.008), got["q_at"]):
                i = int(np.flatnonzero(eps >= strain * REACHED)[0])
                t = (strain - eps[i - 1]) / (eps[i] - eps[i - 1])
                self.assertAlmostEqual(figure["value"], q[i - 1] + t * (q[i] - q[i - 1]),
                                       delta=1e-6)
            for strain, figure in zip((0.006, 0.0075), got["bonds"]):
                step, mean = first_step_at(run, strain)
                self.assertEqual((figure["step"], figure["value"]), (step, mean))
                self.assertGreater(mean, 0)
            costs = got["costs"]
            self.assertEqual(costs["rows"], len(rows))
            for key in ("newton_iterations", "rupture_passes", "dem_steps", "dem_evaluations"):
                self.assertEqual(costs["counts"][key], int(column(rows, key).sum()), key)
            self.assertAlmostEqual(costs["wall_s"], column(rows, "wall_s").sum(), delta=1e-9)
            self.assertEqual(costs["largest_residual_ratio"], column(rows, "residual_ratio").max())
            self.assertEqual(costs["all_in_equilibrium"], bool(np.all(column(rows,
                                                                             "equilibrium") == 1)))

    def test_the_band_and_its_core_are_those_of_shear_band_and_band_sections(self):
        out = tempfile.mkdtemp(dir=self.folder.name)
        with h5py.File(os.path.join(self.base, "fields.h5"), "r") as h5:
            nodes, elements = h5["mesh/nodes"][()], h5["mesh/elements"][()]
        weak = nodes[elements[1 * 2 + 0, :4]].mean(axis=0)  # band.yaml: element [0, 1] of 2 x 4
        for name, run in zip(self.summary["names"], (self.base, self.halved)):
            got = self.summary["runs"][name]
            for strain, figure in zip((0.008, 0.009), got["band"]):
                step, _ = first_step_at(run, strain)
                band = tool_json("shear_band", run, step, out)
                self.assertEqual(figure["step"], step)
                if band is None or not band["localised"]:
                    self.assertEqual(figure["note"], "no band")
                    continue
                self.assertAlmostEqual(figure["value"], band["inclination_deg"], delta=1e-9)
                self.assertAlmostEqual(figure["resolution_deg"], band["resolution_deg"],
                                       delta=1e-9)
                self.assertEqual(figure["diagonal"], "bottom-left/top-right"
                                 if band["rises_to_the"] == "right" else "top-left/bottom-right")
                self.assertEqual(figure["heads_for"], chord_course(band, nodes, weak))
            step, _ = first_step_at(run, 0.009)
            sections = tool_json("band_sections", run, step, out)
            self.assertIsNotNone(sections, f"{name}: no band at step {step}")
            core = [s for s in sections["sections"] if s["dilating"]]
            e = [v for s in core for v, z in zip(s["void_ratio"], s["zone"]) if z == 1]
            zc = [v for s in core for v, z in zip(s["cohesive_coordination"], s["zone"]) if z == 1]
            self.assertAlmostEqual(got["core"]["value"], np.mean(e), delta=1e-12)
            self.assertAlmostEqual(got["core"]["cohesive_coordination"], np.mean(zc), delta=1e-12)
            self.assertEqual(got["core"]["largest_void_ratio"], sections["core_max_void_ratio"])

    def test_each_verdict_is_its_figure_against_its_bound(self):
        a, b = (self.summary["runs"][n] for n in self.summary["names"])
        for prefix, key, bound, relative in (("peak q", "peak_q", 0.02, True),
                                             ("axial strain at", "peak_strain", 0.001, False),
                                             ("plateau", "plateau", 0.03, True)):
            row = self.checked(self.summary, prefix)
            difference = b[key]["value"] - a[key]["value"]
            difference /= abs(a[key]["value"]) if relative else 1.0
            self.assertAlmostEqual(row["difference"], difference, delta=1e-12)
            self.assertEqual(row["verdict"], "pass" if abs(difference) <= bound else "fail")
        for strain, fa, fb in zip(("0.6", "0.75"), a["bonds"], b["bonds"]):
            row = self.checked(self.summary, f"mean broken bonds per gp at {strain} %")
            difference = (fb["value"] - fa["value"]) / fa["value"]
            self.assertAlmostEqual(row["difference"], difference, delta=1e-12)
            self.assertEqual(row["verdict"], "pass" if abs(difference) <= 0.05 else "fail")
        for strain, fa, fb in zip(("0.8", "0.9"), a["band"], b["band"]):
            row = self.checked(self.summary, f"band inclination at {strain} %")
            if fa["value"] is None or fb["value"] is None:
                both = fa["value"] is None and fb["value"] is None
                self.assertEqual(row["verdict"], "not compared" if both else "fail")
                continue
            bound = max(2.0, fa["resolution_deg"], fb["resolution_deg"])
            self.assertEqual(row["bound"], bound)
            self.assertEqual(row["verdict"],
                             "pass" if abs(fb["value"] - fa["value"]) <= bound else "fail")
        self.assertEqual(self.summary["failed"], any(r["verdict"] == "fail"
                                                     for r in self.summary["checked"]))

    def test_a_run_against_itself_passes_every_figure_with_no_difference(self):
        summary = self.compare(self.base, self.base, "--names", "a", "b")
        self.assertFalse(summary["failed"])
        for row in summary["checked"]:
            self.assertEqual((row["verdict"], row["difference"]), ("pass", 0.0), row["figure"])
        self.assertTrue(all(r["reason"] in (None, "same") for r in summary["information"]))

    def test_q_scaled_by_five_percent_fails_the_peak_and_the_plateau_only(self):
        """The scaled curve also has two columns a newer csm could write: a count (summed with
        the costs) and a number per row that is not one (listed as not summed)."""
        scaled = os.path.join(self.folder.name, "scaled")
        os.makedirs(scaled)
        for name in ["fields.h5"] + [os.path.basename(c) for c in
                                     glob.glob(os.path.join(self.base, "checkpoint_*.h5"))]:
            os.symlink(os.path.join(self.base, name), os.path.join(scaled, name))
        rows = read_rows(self.base)
        with open(os.path.join(scaled, "curve.csv"), "w", newline="", encoding="utf-8") as stream:
            writer = csv.DictWriter(stream, fieldnames=list(rows[0]) + ["cheap_evaluations",
                                                                        "largest_zeta"])
            writer.writeheader()
            writer.writerows({**r, "q": 1.05 * r["q"], "cheap_evaluations": 3 * int(r["step"]),
                              "largest_zeta": 0.5 + 0.01 * r["step"]} for r in rows)
        summary = self.compare(self.base, scaled, "--bond-strains", "0.75", "1.5")
        costs = summary["runs"]["scaled"]["costs"]
        self.assertEqual(costs["counts"]["cheap_evaluations"],
                         3 * sum(int(r["step"]) for r in rows))
        self.assertEqual(costs["not_summed"], ["largest_zeta"])
        self.assertNotIn("cheap_evaluations", summary["runs"]["base"]["costs"]["counts"])
        verdicts = {r["figure"]: r["verdict"] for r in summary["checked"]}
        self.assertEqual(verdicts, {
            "peak q": "fail", "axial strain at the peak": "pass",
            "plateau (mean q over 0.8–0.9 %)": "fail",
            "mean broken bonds per gp at 0.75 %": "pass",
            "mean broken bonds per gp at 1.5 %": "not compared",
            "band inclination at 0.8 %": verdicts["band inclination at 0.8 %"],
            "band inclination at 0.9 %": "pass"})
        self.assertNotEqual(verdicts["band inclination at 0.8 %"], "fail")
        self.assertAlmostEqual(self.checked(summary, "peak q")["difference"], 0.05, delta=1e-12)
        self.assertEqual(self.checked(summary, "mean broken bonds per gp at 1.5")["reason"],
                         "not reached (base); not reached (scaled)")
        self.assertTrue(summary["failed"])

    def test_bad_input_is_refused_with_one_message(self):
        empty = tempfile.mkdtemp(dir=self.folder.name)
        toolsupport.assert_refused(self, f"no curve.csv at {empty}", "increment_convergence",
                                   self.base, empty)
        toolsupport.assert_refused(self, "give --names A B", "increment_convergence",
                                   self.base, self.base)
        toolsupport.assert_refused(self, "strain 120.0 % is not inside (0, 100)",
                                   "increment_convergence", self.base, self.halved,
                                   "--band-strains", "4", "120")


if __name__ == "__main__":
    unittest.main()
