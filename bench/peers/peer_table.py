"""Reads the outputs of run_peers.sh in OUT_DIR and prints the side-by-side table (Markdown).

Kernel: ns per particle-step of the fastest run by CPU time, wall and CPU, csm over LAMMPS.
Whole run: seconds per Newton iteration per Gauss point, wall (2 processes) and CPU (both
processes summed), where a Newton iteration is one solve of the macro linear system: YADE's
lines "Not converged after k" and "Convergence reached" (N + 1 solves for a step that reports
N, as peer-yade.sh counts), csm's newton_iterations of curve.csv.
Usage: /usr/bin/python3 peer_table.py OUT_DIR
"""
import csv
import re
import sys
from pathlib import Path

GAUSS_POINTS = 512
CONFINING = 1.0e5  # Pa, σ3 of biaxialSmooth.py and of config/scenes/yade-biaxial.yaml


def fail(message):
    sys.exit("peer_table.py: " + message)


def read_time(path):
    """(wall, cpu) seconds from a tree_cpu.py file."""
    try:
        wall, cpu = (float(x) for x in path.read_text().split())
    except (OSError, ValueError) as e:
        fail(f"cannot read the timing {path}: {e}")
    return wall, cpu


def lammps_runs(dem):
    """Per log: (loop wall s, loop CPU s, steps, atoms, mean contacts per atom at the end)."""
    runs = []
    for log in sorted((dem / "lammps").glob("log.*.lammps")):
        text = log.read_text()
        loop = re.search(r"Loop time of (\S+) on 1 procs for (\d+) steps with (\d+) atoms", text)
        cpu = re.search(r"(\S+)% CPU use", text)
        thermo = re.findall(r"^\s*(\d+)\s+(\d+)\s+(\S+)\s+\S+\s+\S+\s*$", text, re.M)
        if not (loop and cpu and thermo):
            fail(f"{log} holds no complete LAMMPS run")
        wall = float(loop.group(1))
        runs.append((wall, wall * float(cpu.group(1)) / 100.0, int(loop.group(2)),
                     int(loop.group(3)), float(thermo[-1][2])))
    if not runs:
        fail(f"no LAMMPS log in {dem}")
    return runs


def kernel_rows(out):
    dem = out / "dem"
    csm = {}  # variant -> its fastest row (by CPU time) over the rounds
    for path in sorted(dem.glob("round.*/csm.csv")):
        with open(path) as f:
            for row in csv.DictReader(f):
                best = csm.get(row["variant"])
                if best is None or float(row["cpu_s"]) < float(best["cpu_s"]):
                    csm[row["variant"]] = row
    if not csm:
        fail(f"no csm kernel timing in {dem}/round.*")
    lammps = min(lammps_runs(dem), key=lambda run: run[1])
    wall, cpu, steps, atoms, contacts = lammps
    per = 1e9 / (steps * atoms)
    lines = ["| DEM kernel, one core | ns/particle-step, wall | ns/particle-step, CPU | "
             "Z at the end | LAMMPS/csm, wall | LAMMPS/csm, CPU |",
             "|---|---|---|---|---|---|",
             f"| LAMMPS gran/hooke/history | {wall * per:.1f} | {cpu * per:.1f} | {contacts:.2f} "
             "| 1 | 1 |"]
    for variant, row in csm.items():
        n = int(row["steps"]) * int(row["grains"])
        w, c = 1e9 * float(row["wall_s"]) / n, 1e9 * float(row["cpu_s"]) / n
        lines.append(f"| csm Gear, {variant} | {w:.1f} | {c:.1f} | {float(row['coordination']):.2f}"
                     f" | {wall * per / w:.2f} | {cpu * per / c:.2f} |")
    return lines


def yade_figures(out):
    log = (out / "yade" / "bx.log").read_text(errors="replace")
    solves = len(re.findall(r"onverge", log))
    steps = len(re.findall(r"Convergence reached", log))
    if not solves:
        fail("the YADE run reported no converged step")
    wall, cpu = read_time(out / "yade.time")
    return steps, solves, wall, cpu


def csm_figures(out):
    with open(out / "csm" / "curve.csv") as f:
        rows = [r for r in csv.DictReader(f) if int(r["step"]) > 0]
    if not rows:
        fail("csm's curve.csv holds no converged step")
    solves = sum(int(r["newton_iterations"]) for r in rows)
    step_wall = sum(float(r["wall_s"]) for r in rows)
    wall, cpu = read_time(out / "csm.time")
    rounds = sum(int(n) for n in re.findall(r"total number of function evaluations=(\d+)",
                                            (out / "csm.txt").read_text()))
    return len(rows), solves, wall, cpu, step_wall, rounds


def whole_rows(out):
    y_steps, y_solves, y_wall, y_cpu = yade_figures(out)
    c_steps, c_solves, c_wall, c_cpu, c_step_wall, c_rounds = csm_figures(out)
    per = lambda seconds, solves: 1e3 * seconds / solves / GAUSS_POINTS  # ms
    yw, yc = per(y_wall, y_solves), per(y_cpu, y_solves)
    cw, cc, cs = per(c_wall, c_solves), per(c_cpu, c_solves), per(c_step_wall, c_solves)
    return ["| FEM×DEM, 512 gps × 400 grains, 2 processes | load steps | Newton iterations | "
            "wall s | ms/iteration/gp, wall | ms/iteration/gp, CPU | YADE/csm, wall | "
            "YADE/csm, CPU |",
            "|---|---|---|---|---|---|---|---|",
            f"| YADE FEMxDEM biaxialSmooth.py | {y_steps} | {y_solves} | {y_wall:.1f} | {yw:.2f} "
            f"| {yc:.2f} | 1 | 1 |",
            f"| csm run yade-biaxial.yaml | {c_steps} | {c_solves} | {c_wall:.1f} | {cw:.2f} "
            f"| {cc:.2f} | {yw / cw:.1f} | {yc / cc:.1f} |",
            f"| csm, load steps only (curve.csv wall_s) | | | {c_step_wall:.1f} | {cs:.2f} | | "
            f"{yw / cs:.1f} | |",
            "",
            "| CPU per … | YADE | csm | YADE/csm |",
            "|---|---|---|---|",
            f"| Newton iteration per gp, ms | {yc:.2f} | {cc:.2f} | {yc / cc:.1f} |",
            # YADE evaluates every RVE once after each solve; csm once per function evaluation.
            f"| VE evaluation round per gp, ms ({y_solves} and {c_rounds} rounds) | {yc:.2f} | "
            f"{per(c_cpu, c_rounds):.2f} | {yc / per(c_cpu, c_rounds):.1f} |",
            f"| load step, s | {y_cpu / y_steps:.1f} | {c_cpu / c_steps:.2f} | "
            f"{(y_cpu / y_steps) / (c_cpu / c_steps):.1f} |"]


def q_rows(out):
    """q = σ1 − σ3 per load step: YADE's top force over the top length, and csm's curve.csv."""
    yade = []
    for line in (out / "yade" / "result" / "biaxial_surf.dat").read_text().splitlines():
        fields = line.split()
        if len(fields) == 3 and not line.startswith("#"):
            yade.append(-float(fields[1]) / float(fields[2]))
    with open(out / "csm" / "curve.csv") as f:
        csm = [(float(r["axial_strain"]), float(r["q"])) for r in csv.DictReader(f)
               if int(r["step"]) > 0]
    lines = ["| load step | csm axial strain | q YADE, kPa | q csm, kPa |", "|---|---|---|---|"]
    for k, (strain, q) in enumerate(csm, start=1):
        q_yade = f"{(yade[k] - CONFINING) / 1e3:.2f}" if k < len(yade) else "–"
        lines.append(f"| {k} | {strain:.4f} | {q_yade} | {q / 1e3:.2f} |")
    return lines


def yade_rve_rows(out):
    """YADE's DEM step and scene round trip on one core (yade_rve_cost.py)."""
    words = (out / "yade_rve_cost.txt").read_text().split()
    value = dict(zip(words[1::2], words[2::2]))
    return [f"YADE's RVE on one core (yade_rve_cost.py, {value['bodies']} disks): DEM step "
            f"{value['dem_ns_wall']} ns per particle-step wall, {value['dem_ns_cpu']} CPU; "
            f"scene to string and back {value['trip_ms_wall']} ms wall, "
            f"{value['trip_ms_cpu']} CPU ({value['scene_bytes']} bytes)."]


def main():
    if len(sys.argv) != 2:
        fail("usage: peer_table.py OUT_DIR")
    out = Path(sys.argv[1])
    print("\n".join(kernel_rows(out)))
    print()
    print("\n".join(whole_rows(out)))
    print()
    print("\n".join(yade_rve_rows(out)))
    print()
    print("\n".join(q_rows(out)))
    print()
    print("Load (uptime) at each phase:")
    print((out / "load.txt").read_text().rstrip())


if __name__ == "__main__":
    main()
