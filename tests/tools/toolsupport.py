"""Shared by the tools' tests: import path, the C++-written synthetic run, small file makers."""
import csv
import os
import shutil
import subprocess
import sys

import numpy as np

TOOLS = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
sys.path.insert(0, TOOLS)

import h5py  # noqa: E402


def synthetic_run(name):
    """Folder of a run written by csm_synthetic_run (ctest fixture): 'fine' or 'paper'."""
    root = os.environ.get("CSM_SYNTHETIC_DIR")
    if not root:
        raise RuntimeError("CSM_SYNTHETIC_DIR is not set: run these tests through ctest")
    return os.path.join(root, name)


def run_tool(name, *args):
    """Runs tools/<name> as a user would; returns the CompletedProcess."""
    return subprocess.run([os.path.join(TOOLS, name), *map(str, args)], capture_output=True,
                          text=True, timeout=120, check=False)


def assert_refused(test, message, name, *args):
    """Runs tools/<name> and asserts that it refuses the input: exit 2 with `message` on stderr.
    Returns the CompletedProcess for further checks."""
    done = run_tool(name, *args)
    test.assertEqual(done.returncode, 2, f"{name} {args}: {done.stdout}")
    test.assertIn(message, done.stderr)
    return done


def write_curve(path, eps, q, sigma3=7e6, dem_steps=None, equilibrium=None):
    """A curve.csv with the header of DESIGN.md from axial strain and q arrays; with
    `dem_steps` (per row) also the work columns, each row's DEM evaluations dem_steps // 100;
    with `equilibrium` (0 or 1 per row) also the equilibrium columns, the residual ratio 1e-4
    where 1 and 1e-2 where 0."""
    work = ["dem_steps", "dem_evaluations"] if dem_steps is not None else []
    balance = ["residual_ratio", "equilibrium"] if equilibrium is not None else []
    with open(path, "w", newline="", encoding="utf-8") as stream:
        writer = csv.writer(stream)
        writer.writerow(["step", "axial_strain", "q", "p", "sigma1", "sigma3",
                         "volumetric_strain", "newton_iterations", "wall_s"] + work + balance)
        for step, (e, v) in enumerate(zip(eps, q)):
            row = [step, e, v, sigma3 + v / 2, sigma3 + v, sigma3, -0.3 * e, 3, 1.0]
            if work:
                row += [dem_steps[step], dem_steps[step] // 100]
            if balance:
                row += [1e-4 if equilibrium[step] else 1e-2, equilibrium[step]]
            writer.writerow(row)


def peak_plateau_curve(modulus=38e6 / 0.022, peak=0.022, plateau=20e6, softening_end=0.04):
    """Linear to the peak, linear softening to the plateau, then flat, on a 0.1 % grid to 8 %."""
    eps = np.round(np.arange(0.0, 0.0801, 0.001), 6)
    top = modulus * peak
    soft = top - (top - plateau) * (eps - peak) / (softening_end - peak)
    q = np.where(eps <= peak, modulus * eps, np.maximum(plateau, soft))
    return eps, q


def report_run(folder, name="run"):
    """A run folder for the report's tests, FOLDER/NAME: the synthetic run on the paper's mesh,
    the peak-plateau curve at 7 MPa (38 MPa at 2.2 %, 20 MPa from 4 % to 8 %) and a VE
    checkpoint. Returns its path."""
    run = os.path.join(folder, name)
    shutil.copytree(synthetic_run("paper"), run)
    shutil.rmtree(os.path.join(run, "post"), ignore_errors=True)
    write_curve(os.path.join(run, "curve.csv"), *peak_plateau_curve())
    write_ve_file(os.path.join(run, "checkpoint_0003.h5"))
    return run


def write_low_confinement_curve(run):
    """RUN/curve.csv at sigma3 = 2 MPa: 20 MPa at 1.5 %, then 12 MPa (a sweep's second point)."""
    os.makedirs(run, exist_ok=True)
    eps, q = peak_plateau_curve(modulus=20e6 / 0.015, peak=0.015, plateau=12e6)
    write_curve(os.path.join(run, "curve.csv"), eps, q, sigma3=2e6)


def write_ve_file(path, spacing=1e-3, rows=4, columns=4):
    """A one-VE file in the layout of csmtools/ve.py: a square lattice of touching disks in a
    periodic cell (reduced coordinates), right and upper neighbours in contact; the horizontal
    contacts bonded, the vertical ones broken; fn grows with the contact index."""
    n = rows * columns
    ij = [(r, c) for r in range(rows) for c in range(columns)]
    s = np.array([[(c + 0.5) / columns, (r + 0.5) / rows] for r, c in ij])
    pairs, bonded, broken = [], [], []
    for k, (r, c) in enumerate(ij):
        pairs.append((k, r * columns + (c + 1) % columns))
        bonded.append(1)
        broken.append(0)
        pairs.append((k, ((r + 1) % rows) * columns + c))
        bonded.append(0)
        broken.append(1)
    pairs = np.array(pairs)
    with h5py.File(path, "w") as h5:
        group = h5.create_group("ve_states")
        for name, value in (("H11", columns * spacing), ("H12", 0.0), ("H21", 0.0),
                            ("H22", rows * spacing)):
            group.create_dataset(f"ve/{name}", data=[value])
        group.create_dataset("grain/s1", data=s[:, 0])
        group.create_dataset("grain/s2", data=s[:, 1])
        group.create_dataset("grain/radius", data=np.full(n, spacing / 2))
        group.create_dataset("contact/i", data=pairs[:, 0])
        group.create_dataset("contact/j", data=pairs[:, 1])
        group.create_dataset("contact/fn", data=np.arange(1.0, len(pairs) + 1))
        group.create_dataset("contact/bonded", data=bonded)
        group.create_dataset("contact/broken", data=broken)
        group.create_dataset("grain_offset", data=[0, n])
        group.create_dataset("contact_offset", data=[0, len(pairs)])
    return path
