"""The job scripts and SLURM templates against a stand-in csm (fake_csm.py): the command lines
they issue (DESIGN.md: csm run SCENE --out DIR --set k=v --restart CKPT), resumption from the
latest checkpoint when a SLURM job is requeued, and the reports they end with."""
import json
import os
import subprocess
import tempfile
import unittest

import toolsupport

TOP = os.path.dirname(toolsupport.TOOLS)
HERE = os.path.dirname(os.path.abspath(__file__))


class JobScriptsTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        root = self.folder.name
        build = os.path.join(root, "build", "comm", "app")
        os.makedirs(build)
        os.symlink(os.path.join(HERE, "fake_csm.py"), os.path.join(build, "csm"))
        self.bin = os.path.join(root, "bin")
        os.makedirs(self.bin)
        for name, body in (("srun", 'exec "$@"'), ("scontrol", "exit 0")):
            path = os.path.join(self.bin, name)
            with open(path, "w", encoding="utf-8") as stream:
                stream.write(f"#!/bin/bash\n{body}\n")
            os.chmod(path, 0o755)
        self.log = os.path.join(root, "calls.log")
        self.env = dict(os.environ, CSM_BUILD_DIR=os.path.join(root, "build"), NP="1",
                        CSM_FAKE_LOG=self.log, PYTHONPATH=HERE,
                        PATH=self.bin + os.pathsep + os.environ["PATH"])
        self.out = os.path.join(root, "out")

    def tearDown(self):
        self.folder.cleanup()

    def job(self, script, *args, **env):
        done = subprocess.run(["bash", os.path.join(TOP, "jobs", script), *args],
                              env=dict(self.env, **env), capture_output=True, text=True,
                              timeout=300, check=False)
        return done

    def calls(self):
        with open(self.log, encoding="utf-8") as stream:
            return [line.split() for line in stream]

    def test_compression_runs_the_scene_and_reports(self):
        done = self.job("fbs02-compression.sh", self.out)
        self.assertEqual(done.returncode, 0, done.stderr)
        (call,) = self.calls()
        self.assertEqual(call[:4], ["run", os.path.join(TOP, "config/scenes/fbs02-compression.yaml"),
                                    "--out", self.out])
        self.assertTrue(os.path.isfile(os.path.join(self.out, "post", "report.html")))
        again = self.job("fbs02-compression.sh", self.out)
        self.assertEqual(again.returncode, 2)
        self.assertIn("already holds a run", again.stderr)

    def test_demo_prepares_once_runs_the_paper_scene_and_ends_with_the_report(self):
        cache = os.path.join(self.folder.name, "cache", "ve.h5")
        done = self.job("demo.sh", self.out, CSM_VE_CACHE=cache)
        self.assertEqual(done.returncode, 0, done.stderr)
        prepare, run = self.calls()
        scene = os.path.join(TOP, "config/scenes/fbs02-compression.yaml")
        self.assertEqual(prepare, ["prepare", scene, "--out", cache])
        self.assertEqual(run, ["run", scene, "--out", self.out,
                               "--set", f"preparation.cache={cache}"])
        report = os.path.join(self.out, "post", "report.html")
        self.assertEqual(done.stdout.splitlines()[-1], report)
        self.assertIn("demo: completed to 8 % axial strain", done.stdout)
        with open(os.path.join(self.out, "status.txt"), encoding="utf-8") as stream:
            self.assertEqual(stream.readline(), "exit_status=0\n")
        # a second demo reuses the prepared VEs
        again = self.job("demo.sh", self.out + "-2", CSM_VE_CACHE=cache)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual([c[0] for c in self.calls()], ["prepare", "run", "run"])
        self.assertIn(f"demo: the prepared VEs of {cache}", again.stdout)

    def test_demo_of_a_run_that_stops_reports_it_and_exits_non_zero(self):
        done = self.job("demo.sh", self.out, CSM_VE_CACHE=os.path.join(self.out + "-ve.h5"),
                        CSM_FAKE_STOP_AT="0.0115")
        self.assertEqual(done.returncode, 1, done.stderr)
        report = os.path.join(self.out, "post", "report.html")
        self.assertEqual(done.stdout.splitlines()[-1], report)
        self.assertIn("demo: THE RUN STOPPED EARLY (csm exit 1) at 1.1 % axial strain",
                      done.stdout)
        self.assertIn("csm: stopped at axial strain 0.011000", done.stdout)
        with open(report, encoding="utf-8") as stream:
            page = stream.read()
        self.assertIn("This run is not complete: stopped at 1.1 % axial strain (exit 1)", page)
        self.assertIn("not reached (the run ended at 1.1 %)", page)
        self.assertNotIn("Completed", page)

    def test_sweep_changes_only_the_confinement_and_fits_mohr_coulomb(self):
        done = self.job("confinement-sweep.sh", self.out, SIGMA3_MPA="2 12")
        self.assertEqual(done.returncode, 0, done.stderr)
        calls = self.calls()
        self.assertEqual(len(calls), 2)
        for call, pa in zip(calls, ("2e6", "12e6")):
            self.assertIn(f"loading.confining_pressure={pa}", call)
            self.assertNotIn("preparation.pressure", call)  # one material, sigma0 = 7 MPa
        with open(os.path.join(self.out, "post", "mohr_coulomb.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        self.assertAlmostEqual(summary["c_mpa"], 3.0, delta=1e-6)
        self.assertAlmostEqual(summary["phi_deg"], 40.0, delta=1e-6)

    def test_restart_after_band_restarts_from_the_first_run_with_changes(self):
        done = self.job("restart-after-band.sh", self.out)
        self.assertEqual(done.returncode, 0, done.stderr)
        first, second = self.calls()
        self.assertIn("loading.final_axial_strain=0.03", first)
        restart = second[second.index("--restart") + 1]
        self.assertEqual(restart, os.path.join(self.out, "to-3-percent", "checkpoint_0005.h5"))
        self.assertIn("tangent.kind=contact", second)
        self.assertEqual(second[second.index("--out") + 1], os.path.join(self.out, "restarted"))

    def test_tradeoffs_runs_one_change_per_variant_resumes_and_tabulates(self):
        done = self.job("tradeoffs.sh", self.out, GRAINS="50 200")
        self.assertEqual(done.returncode, 0, done.stderr)
        expected = {
            "base": {}, "grains-50": {"grains.count": "50"}, "grains-200": {"grains.count": "200"},
            "hold-tight": {"dem.stress_tolerance": "1e-4", "dem.force_tolerance": "1e-3"},
            "hold-looser": {"dem.stress_tolerance": "3e-3", "dem.force_tolerance": "3e-2"},
            "fire": {"dem.integrator": "fire"}, "committed-trial": {"dem.trial_start": "committed"},
            "numerical-tangent": {"tangent.kind": "numerical"},
            "modified-newton": {"solver.tangent_every": "0"},
            "axial-predictor": {"solver.predictor": "axial"},
            "step-1e-3": {"solver.max_increment": "1e-3"},
            "step-5e-3": {"solver.max_increment": "5e-3"},
            "mesh-4x8": {"specimen.nx": "4", "specimen.ny": "8", "localisation.element": "[0,3]"},
            "finest": {"grains.count": "200", "dem.stress_tolerance": "1e-4",
                       "dem.force_tolerance": "1e-3", "solver.max_increment": "1e-3"}}
        calls = self.calls()
        self.assertEqual(len(calls), len(expected))
        for call, (name, sets) in zip(calls, expected.items()):
            self.assertEqual(call[:4], ["run", os.path.join(TOP, "config/scenes/tradeoffs.yaml"),
                                        "--out", os.path.join(self.out, name)])
            given = [call[i + 1] for i, a in enumerate(call) if a == "--set"]
            self.assertEqual(dict(s.split("=", 1) for s in given), sets, name)
            self.assertEqual(len(given), len(sets), name)  # no key set twice
        with open(os.path.join(self.out, "post", "tradeoffs.json"), encoding="utf-8") as stream:
            summary = json.load(stream)
        self.assertEqual(summary["reference"], "finest")
        self.assertEqual(len(summary["variants"]), len(expected))
        self.assertTrue(all(v["status"] == "completed" for v in summary["variants"]))
        # finished variants are skipped; an interrupted one is moved aside and run again
        os.remove(os.path.join(self.out, "fire", "status.txt"))
        again = self.job("tradeoffs.sh", self.out, GRAINS="50 200")
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertEqual([c[3] for c in self.calls()[len(expected):]],
                         [os.path.join(self.out, "fire")])
        (aside,) = os.listdir(os.path.join(self.out, "interrupted"))
        self.assertTrue(aside.startswith("fire-"))
        # a finished folder run with other settings is refused, not overwritten
        other = self.job("tradeoffs.sh", self.out, GRAINS="50", VARIANTS="finest")
        self.assertEqual(other.returncode, 2)
        self.assertIn("run with other settings", other.stderr)
        self.assertEqual(len(self.calls()), len(expected) + 1)
        # another series: BASE_SETS on every variant, but for the keys the variant sets itself
        series = self.job("tradeoffs.sh", os.path.join(self.out, "series"), GRAINS="50 200",
                          VARIANTS="base finest", BASE_SETS="grains.count=400 dem.integrator=fire")
        self.assertEqual(series.returncode, 0, series.stderr)
        base, finest = ([call[i + 1] for i, a in enumerate(call) if a == "--set"]
                        for call in self.calls()[len(expected) + 1:])
        self.assertEqual(base, ["grains.count=400", "dem.integrator=fire"])
        self.assertEqual(finest, ["grains.count=400", "dem.stress_tolerance=1e-4",
                                  "dem.force_tolerance=1e-3", "solver.max_increment=1e-3",
                                  "dem.integrator=fire"])

    @staticmethod
    def sets(call):
        return [call[i + 1] for i, a in enumerate(call) if a == "--set"]

    def test_increment_convergence_halves_every_bound_and_prints_the_table(self):
        cache = os.path.join(self.folder.name, "ve.h5")
        scene = os.path.join(TOP, "config/scenes/fbs02-compression.yaml")
        done = self.job("increment-convergence.sh", self.out, CSM_VE_CACHE=cache,
                        EXTRA="--set solver.max_increment=1e-3 grains.count=50",
                        HALVE_KEYS="dem.stress_tolerance solver.max_increment")
        # the fake curve has no residual_ratio: check_equilibrium cannot check it, exit 1
        self.assertEqual(done.returncode, 1, done.stderr)
        check_base, check_halved, prepare, base, halved = self.calls()
        self.assertEqual(check_base, ["check", scene, "--set", "solver.max_increment=1e-3",
                                      "--set", "grains.count=50"])
        self.assertEqual(prepare, ["prepare", scene, "--set", "solver.max_increment=1e-3",
                                   "--set", "grains.count=50", "--out", cache])
        self.assertEqual(base[:4], ["run", scene, "--out", os.path.join(self.out, "base")])
        self.assertEqual(self.sets(base), ["solver.max_increment=1e-3", "grains.count=50",
                                           f"preparation.cache={cache}"])
        # fake_csm.RESOLVED's values halved, EXTRA's for the key EXTRA sets; each key once
        self.assertEqual(self.sets(halved), [
            "grains.count=50", "solver.initial_increment=0.0005", "solver.max_increment=0.0005",
            "path.max_increment=0.0005", "dem.stress_tolerance=5e-05",
            f"preparation.cache={cache}"])
        self.assertEqual(self.sets(check_halved), self.sets(halved)[:-1])
        self.assertIn("check_equilibrium: error: ", done.stdout)
        with open(os.path.join(self.out, "post", "increment_convergence.md"),
                  encoding="utf-8") as stream:
            self.assertIn(stream.read(), done.stdout)
        again = self.job("increment-convergence.sh", self.out, CSM_VE_CACHE=cache)
        self.assertEqual(again.returncode, 2)
        self.assertIn("already exists", again.stderr)
        self.assertEqual(len(self.calls()), 5)

    def test_increment_convergence_refuses_a_key_it_cannot_halve(self):
        for keys, message in (("solver.no_such_bound", "has no key solver.no_such_bound"),
                              ("path.control", "path.control is 'lateral' in the resolved "
                                               "scene, not a number")):
            done = self.job("increment-convergence.sh", self.out, HALVE_KEYS=keys)
            self.assertEqual(done.returncode, 2, done.stdout)
            self.assertIn(message, done.stderr)
            self.assertFalse(os.path.exists(self.out))
        self.assertEqual([c[0] for c in self.calls()], ["check", "check"])

    def test_increment_convergence_resumes_the_interrupted_run_only(self):
        cache = os.path.join(self.folder.name, "ve.h5")
        self.job("increment-convergence.sh", self.out, CSM_VE_CACHE=cache)
        os.remove(os.path.join(self.out, "halved", "status.txt"))  # killed before it ended
        done = self.job("increment-convergence.sh", self.out, CSM_VE_CACHE=cache, RESUME="1")
        self.assertEqual(done.returncode, 1, done.stderr)
        resumed = self.calls()[5:]
        self.assertEqual([c[0] for c in resumed], ["check", "check", "run"])
        self.assertEqual(resumed[2][3], os.path.join(self.out, "halved"))
        self.assertEqual(resumed[2][resumed[2].index("--restart") + 1],
                         os.path.join(self.out, "halved", "checkpoint_0005.h5"))
        self.assertIn("job: base ended before (exit 0), kept", done.stdout)
        other = self.job("increment-convergence.sh", self.out, CSM_VE_CACHE=cache, RESUME="1",
                         EXTRA="grains.count=50")
        self.assertEqual(other.returncode, 2)
        self.assertIn("differs from the scene, NP and EXTRA now", other.stderr)
        self.assertEqual(len(self.calls()), 10)  # two checks, no run

    def test_requeued_slurm_job_resumes_from_its_latest_checkpoint(self):
        env = {"SLURM_SUBMIT_DIR": TOP, "SLURM_JOB_ID": "1"}
        for attempt in range(2):
            done = self.job("slurm/fbs02-compression.sbatch", self.out, **env)
            self.assertEqual(done.returncode, 0, f"attempt {attempt}: {done.stderr}")
        fresh, resumed = self.calls()
        self.assertNotIn("--restart", fresh)
        self.assertEqual(resumed[resumed.index("--restart") + 1],
                         os.path.join(self.out, "checkpoint_0005.h5"))


if __name__ == "__main__":
    unittest.main()
