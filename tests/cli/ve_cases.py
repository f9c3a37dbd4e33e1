#!/usr/bin/python3
"""Runs `csm prepare` and `csm ve` and checks what they write against independent numbers.

Usage: ve_cases.py CASE --csm CSM --scene SCENE [--mpiexec "mpirun ..."]
One ctest test per CASE; each works in a fresh temporary folder, so reruns never meet old output.
"""
import argparse
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

COLUMNS = ("step,F11,F12,F21,F22,s11,s12,s21,s22,void_ratio,coordination,"
           "cohesive_coordination,broken_bonds,dem_steps,converged")


def run(command, expect=0):
    """Runs a command, fails the case unless it exits with `expect`; returns its stdout."""
    done = subprocess.run([str(c) for c in command], capture_output=True, text=True, check=False)
    if done.returncode != expect:
        sys.exit(f"{' '.join(map(str, command))}: exit {done.returncode}, expected {expect}\n"
                 f"stdout:\n{done.stdout}\nstderr:\n{done.stderr}")
    return done


def check(condition, message):
    if not condition:
        sys.exit("FAILED: " + message)


def scene_number(resolved, key):
    """A number of the resolved scene text (`csm check` output), e.g. 'target_coordination'."""
    return float(re.search(rf"^\s*{key}:\s*(\S+)$", resolved, re.M).group(1))


def read_ve_csv(path):
    lines = Path(path).read_text().splitlines()
    check(lines[0] == COLUMNS, f"{path}: header '{lines[0]}'")
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2), lines


def write_path(path, header, rows):
    Path(path).write_text(header + "\n" + "".join(",".join(map(repr, r)) + "\n" for r in rows))


def prepare(args, out, *extra):
    return run([args.csm, "prepare", args.scene, "--out", out, *extra]).stdout


def case_prepare_layout(args, work):
    """The file h5py reads: 60 grains, the scene, and Z = 2·contacts/N near the target."""
    out = work / "ve.h5"
    printed = prepare(args, out)
    with h5py.File(out, "r") as f:
        check(f.attrs["format_version"] == 3 and f.attrs["gp_count"] == 1, "attributes")
        check(f["/points/grain/radius"].shape == (60,), "60 grain radii")
        contacts = f["/points/contact/i"].shape[0]
        check(int(f["/points/contact/row_count"][0]) == contacts, "contact row_count")
        check(int(np.sum(f["/points/contact/bonded"][()])) == contacts, "every contact bonded")
        scene_text = bytes(f["/scene"][()]).decode()
    resolved = run([args.csm, "check", args.scene]).stdout
    check(scene_text == resolved, "/scene is the resolved scene")
    z = 2.0 * contacts / 60
    target = scene_number(resolved, "target_coordination")
    tolerance = scene_number(resolved, "coordination_tolerance")
    check(abs(z - target) <= tolerance, f"Z = {z} not within {tolerance} of {target}")
    line = re.search(r"packing 0: seed 1, Z = (\S+), e = \S+, sigma0 = (\S+) Pa, (\d+) bonds",
                     printed)
    check(line is not None, "printed line:\n" + printed)
    check(abs(float(line.group(1)) - z) < 1e-4 and int(line.group(3)) == contacts,
          "printed Z and bonds agree with the file")
    sigma0 = scene_number(resolved, "pressure")
    check(abs(float(line.group(2)) / sigma0 - 1.0) < 0.01, "sigma0 reached within 1 %")
    print(f"Z = {z:.4f} ({contacts} bonds), printed sigma0 = {line.group(2)} Pa")
    empty = work / "empty.h5"
    without_states(out, empty)
    write_path(work / "path.csv", "F11,F12,F21,F22", [(1, 0, 0, 0.999)])
    done = run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out",
                "--ve", empty], expect=2)
    check(re.search(r"^csm ve: --ve '\S*empty.h5': it holds no VE state$", done.stderr, re.M),
          "a file without states is refused: " + done.stderr)


def without_states(source, target):
    """A copy of a prepared file with the same layout but no VE state (gp_count 0)."""
    with h5py.File(source, "r") as src, h5py.File(target, "w") as dst:
        for key, value in src.attrs.items():
            dst.attrs[key] = value
        dst.attrs["gp_count"] = np.int64(0)
        src.copy("scene", dst)
        src.copy("macro", dst)
        points = dst.create_group("points")
        points.attrs["columns"] = src["points"].attrs["columns"]
        for table, columns in src["points"].items():
            group = points.create_group(table)
            for name, data in columns.items():
                group.create_dataset(name, shape=(0,), dtype=data.dtype)


def case_prepare_mpi2(args, work):
    """Under 2 ranks rank 0 prepares alone: one report line, a file the scene can read back."""
    out = work / "ve.h5"
    printed = run([*shlex.split(args.mpiexec), "-np", "2", args.csm, "prepare", args.scene,
                   "--out", out]).stdout
    check(printed.count("packing 0:") == 1, "one line per packing:\n" + printed)
    with h5py.File(out, "r") as f:
        check(f.attrs["rank_count"] == 1 and f["/points/grain/radius"].shape == (60,), "layout")


def case_prepare_distinct_seeds(args, work):
    """distinct_seeds: one packing per element (seeds 1 and 2), a cache csm ve accepts."""
    trigger = ["--set", "localisation.trigger=distinct_seeds"]
    printed = prepare(args, work / "ve.h5", *trigger)
    seeds = re.findall(r"^packing (\d+): seed (\d+),", printed, re.M)
    check(seeds == [("0", "1"), ("1", "2")], "one line per packing:\n" + printed)
    with h5py.File(work / "ve.h5", "r") as f:
        check(f.attrs["gp_count"] == 2, "two states")
        check(list(f["/points/grain/row_count"][()]) == [60, 60], "60 grains each")
        radius = f["/points/grain/radius"][()]
        check(not np.array_equal(radius[:60], radius[60:]), "the two seeds differ")
    write_path(work / "path.csv", "F11,F12,F21,F22", [(1, 0, 0, 0.9995)])
    run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out",
         *trigger, "--set", f"preparation.cache={work / 've.h5'}"])
    done = run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "bad",
                "--set", f"preparation.cache={work / 've.h5'}"], expect=2)
    check(re.search(r"^csm ve: preparation.cache: .*ve.h5 holds 2 ", done.stderr),
          "a cache of two packings is refused for one: " + done.stderr)


def case_drained_biaxial(args, work):
    """F22 from 1 to 0.97 in 1e-3 steps at s11 = -7 MPa: q rises to a peak, then softens."""
    write_path(work / "path.csv", "s11,F12,F21,F22",
               [(-7e6, 0, 0, round(1 - k * 1e-3, 3)) for k in range(1, 31)])
    run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out"])
    rows, _ = read_ve_csv(work / "out/ve.csv")
    check(rows.shape[0] == 30 and np.all(rows[:, 14] == 1), "30 converged rows")
    check(np.allclose(rows[:, 4], 1 - 1e-3 * np.arange(1, 31), atol=1e-12), "F22 imposed")
    s11, s22, broken = rows[:, 5], rows[:, 8], rows[:, 12]
    check(np.all(np.abs(s11 + 7e6) < 2e-3 * np.abs(s22)), "s11 held at -7 MPa by the servo")
    q = s11 - s22
    peak = int(np.argmax(q))
    check(-s22[peak] > -s22[0] and q[peak] > q[0] + 2e6, f"peak q {q[peak]} over first {q[0]}")
    check(peak < 29 and q[peak + 1:].min() < 0.8 * q[peak], "q drops after the peak")
    check(np.all(np.diff(broken) >= 0) and broken[-1] > broken[0], "broken bonds increase")
    print(f"q first {q[0]:.4g}, peak {q[peak]:.4g} at row {peak + 1}, last {q[-1]:.4g} Pa; "
          f"broken bonds {int(broken[-1])}")


def drained_rows(args, work, name, rows):
    """The drained biaxial path to 3 % in `rows` rows; returns (strain, q, broken) of ve.csv."""
    write_path(work / f"{name}.csv", "s11,F12,F21,F22",
               [(-7e6, 0, 0, 1 - 0.03 * k / rows) for k in range(1, rows + 1)])
    run([args.csm, "ve", args.scene, "--path", work / f"{name}.csv", "--out", work / name])
    table, _ = read_ve_csv(work / name / "ve.csv")
    check(table.shape[0] == rows and np.all(table[:, 14] == 1), f"{rows} converged rows")
    return 1 - table[:, 4], table[:, 5] - table[:, 8], table[:, 12]


def case_paper_ve_rupture_rule(args, work):
    """The paper's scene holds its VEs' bonds for the rupture passes: `csm ve` ends each row by
    the same rule (every bond with zeta > 1 breaks and the row is solved again), so its VE
    breaks its bonds and softens, and the bonds broken by 0.75 and 1 % move by at most 5 % (or
    one bond, a count's resolution) when the rows are halved. The peak is not compared: one
    VE's is a tooth of a sawtooth (38.3 / 42.7 / 44.5 MPa at 60 / 120 / 240 rows)."""
    runs = [drained_rows(args, work, f"rows{n}", n) for n in (60, 120)]
    for strain, q, broken in runs:
        peak = int(np.argmax(q))
        check(broken[-1] > 300, f"{int(broken[-1])} bonds broken by 3 %: the bonds break")
        check(q[peak:].min() < 0.9 * q[peak], f"q {q[peak]:.4g} Pa at its peak, then softens")
    for level in (0.0075, 0.01):
        coarse, fine = (int(b[np.argmax(e >= level - 1e-12)]) for e, _, b in runs)
        check(abs(fine - coarse) <= max(0.05 * coarse, 1),
              f"bonds broken by {level:.2%}: {coarse} with 60 rows, {fine} with 120")
        print(f"broken by {level:.2%}: {coarse} (60 rows), {fine} (120 rows)")


def case_ve_from_prepared(args, work):
    """The VE of `csm prepare` (--ve, or as preparation.cache) is the scene's VE, bit for bit."""
    prepare(args, work / "ve.h5")
    write_path(work / "path.csv", "s11,F12,F21,F22", [(-7e6, 0, 0, 0.999), (-7e6, 0, 0, 0.998)])
    base = [args.csm, "ve", args.scene, "--path", work / "path.csv", "--out"]
    run([*base, work / "scene"])
    run([*base, work / "file", "--ve", work / "ve.h5"])
    run([*base, work / "cache", "--set", f"preparation.cache={work / 've.h5'}"])
    _, scene = read_ve_csv(work / "scene/ve.csv")
    for source in ("file", "cache"):
        _, other = read_ve_csv(work / source / "ve.csv")
        check(other[1:] == scene[1:], f"{source} rows differ:\n{other[1:]}\n{scene[1:]}")


def case_ve_at_confinement(args, work):
    """From the scene, csm ve starts where csm run does: at loading.confining_pressure, the VE
    prepared at σ0 = 7 MPa consolidated to 2 MPa (a held row keeps both stresses at -2 MPa)."""
    write_path(work / "path.csv", "s11,F12,F21,F22", [(-2e6, 0, 0, 1.0)])
    run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out",
         "--set", "loading.confining_pressure=2e6"])
    rows, _ = read_ve_csv(work / "out/ve.csv")
    s11, s22 = rows[0, 5], rows[0, 8]
    check(abs(s11 + 2e6) < 2e4 and abs(s22 + 2e6) < 1e5,
          f"held at 2 MPa after consolidation: s11 {s11}, s22 {s22}")


def square_lattice(path, n=4, r=1.0e-4):
    """n x n equal disks of radius r on a square lattice of spacing d = 2r: every disk touches
    its four neighbours, the cell is L = n d wide."""
    d = 2.0 * r
    disks = "".join(f"{(i + 0.5) * d!r},{(j + 0.5) * d!r},{r!r}\n" for i in range(n)
                    for j in range(n))
    Path(path).write_text(f"# cell {n * d!r},0,0,{n * d!r}\nx,y,r\n" + disks)


def case_packing_lattice(args, work):
    """A bonded square lattice against its closed form.

    With F = diag(1, 1 - eps) the lattice stays affine (it is in equilibrium by symmetry): each
    of the n*n vertical contacts has branch length d(1 - eps) and overlap d*eps, so
    fn = kn*d*eps, and the horizontal contacts keep zero overlap. Love-Weber over the cell area
    L^2 (1 - eps):  s22 = -n^2 fn d (1 - eps) / (n^2 d^2 (1 - eps)) = -kn*eps,  s11 = s12 = 0.
    kn = stiffness_level * sigma0 = 500 * 4 MPa = 2 GPa. In tension (eps < 0) the same holds
    until the vertical bonds fail at -fn/fnc = 1 with fnc = normal_strength * sigma0 * <a>,
    <a> = r the packing's own radius: kn*2r*|eps| = 6 sigma0 r, |eps| = 3/500 = 0.006 (with
    the scene's mean radius 1.3e-4 it would be 0.0078). Past it all 16 break and s22 = 0.
    """
    square_lattice(work / "lattice.csv")
    write_path(work / "path.csv", "F11,F12,F21,F22",
               [(1, 0, 0, 0.999), (1, 0, 0, 1.0055), (1, 0, 0, 1.0065)])
    run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out",
         "--packing", work / "lattice.csv", "--bond-touching", "--set",
         "contact.stiffness_level=500", "--set", "preparation.pressure=4e6"])
    rows, _ = read_ve_csv(work / "out/ve.csv")
    kn = 500 * 4e6
    check(np.all(rows[:, 14] == 1), "converged")
    expected_s22 = [-kn * 1e-3, kn * 0.0055, 0.0]
    check(np.allclose(rows[:, 8], expected_s22, rtol=1e-9, atol=1e-6 * kn * 1e-3),
          f"s22 {rows[:, 8]} against {expected_s22}")
    check(np.all(np.abs(rows[:, 5:8]) < 1e-6 * kn * 1e-3), "s11 = s12 = s21 = 0")
    check(list(rows[:, 12]) == [0, 0, 16], f"broken bonds {rows[:, 12]}")
    check(list(rows[:, 11]) == [4, 4, 2], f"Zc {rows[:, 11]}")
    print(f"s22 = {rows[:, 8]} Pa, expected {expected_s22}")


def case_not_converged(args, work):
    """A DEM budget too small for row 1: exit 1 naming the row, that row written unconverged
    (the ramp alone needs more than 20 steps, so the VE fails before its first DEM step)."""
    square_lattice(work / "lattice.csv")
    write_path(work / "path.csv", "F11,F12,F21,F22", [(1, 0, 0, 0.999), (1, 0, 0, 0.998)])
    done = run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / "out",
                "--packing", work / "lattice.csv", "--bond-touching", "--set",
                "dem.max_steps=20"], expect=1)
    check(re.search(r"^csm ve: row 1 of \S*path.csv did not converge: .*beyond max_steps = 20",
                    done.stderr), "message: " + done.stderr)
    rows, _ = read_ve_csv(work / "out/ve.csv")
    check(rows.shape[0] == 1 and rows[0, 14] == 0 and rows[0, 13] == 0, f"rows {rows}")


def case_tangent_csv(args, work):
    """--tangent: tangent.csv has a row per path row, A_ijkl in ij-major order; the condensed
    tangent of each row matches central differences of the same VE under a tight hold."""
    write_path(work / "path.csv", "F11,F12,F21,F22", [(1, 0, 0, 0.999), (1, 0, 0, 0.998)])
    tight = ["--set", "dem.stress_tolerance=1e-9", "--set", "dem.force_tolerance=1e-7",
             "--set", "dem.max_steps=500000"]
    tangents = {}
    for kind in ("condensed", "numerical"):
        run([args.csm, "ve", args.scene, "--path", work / "path.csv", "--out", work / kind,
             "--tangent", "--set", f"tangent.kind={kind}", "--set", "tangent.scheme=central",
             *tight])
        lines = (work / kind / "tangent.csv").read_text().splitlines()
        names = [f"A{i}{j}{k}{l}" for i in (1, 2) for j in (1, 2) for k in (1, 2) for l in (1, 2)]
        check(lines[0] == "step," + ",".join(names), f"{kind}: header '{lines[0]}'")
        tangents[kind] = np.loadtxt(work / kind / "tangent.csv", delimiter=",", skiprows=1)
        check(tangents[kind].shape == (2, 17), f"{kind}: shape {tangents[kind].shape}")
    A, reference = tangents["condensed"][:, 1:], tangents["numerical"][:, 1:]
    misfit = np.abs(A - reference).max(axis=1) / np.linalg.norm(reference, axis=1)
    check(np.all(misfit < 1e-4), f"condensed against central differences: {misfit}")
    check(np.all(A[:, 15] > 1e8), f"A2222 {A[:, 15]}")
    print(f"condensed against central differences per row: {misfit}")


def main():
    cases = {name[5:]: f for name, f in globals().items() if name.startswith("case_")}
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("case", choices=sorted(cases))
    parser.add_argument("--csm", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--mpiexec", default="mpirun")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="csm-ve-") as work:
        cases[args.case](args, Path(work))
    print(f"{args.case}: passed")


if __name__ == "__main__":
    main()
