#!/bin/bash
# Asserts that a run of the band scene went through a peak into softening and localised:
# the curve has its peak before the last row and q at the end is at least DROP (a fraction)
# below the peak; tools/shear_band on the last stored step reports "localised" with the band's
# inclination to the horizontal inside [LOW, HIGH] degrees.
# Usage: check_band.sh TOOLS RUN DROP LOW HIGH
set -euo pipefail
tools=$1 run=$2 drop=$3 low=$4 high=$5
"$tools/shear_band" "$run" --out "$run/post-check" > /dev/null
/usr/bin/python3 - "$run/curve.csv" "$run/post-check/shear_band.json" "$drop" "$low" "$high" <<'PY'
import csv
import json
import sys

curve, band, drop, low, high = sys.argv[1], sys.argv[2], *map(float, sys.argv[3:])
rows = list(csv.DictReader(open(curve)))
q = [float(r["q"]) for r in rows]
strain = [float(r["axial_strain"]) for r in rows]
peak = max(range(len(q)), key=q.__getitem__)
print(f"peak q {q[peak] / 1e6:.3f} MPa at {100 * strain[peak]:.3f} %, "
      f"end q {q[-1] / 1e6:.3f} MPa at {100 * strain[-1]:.3f} %")
failures = []
if peak == len(q) - 1:
    failures.append("q is largest at the last row: no peak")
elif q[-1] > (1.0 - drop) * q[peak]:
    failures.append(f"q dropped by {1 - q[-1] / q[peak]:.3f} of the peak, less than {drop}")
summary = json.load(open(band))
print(f"band at step {summary['step']}: inclination {summary['inclination_deg']:.1f} deg, "
      f"localised {summary['localised']} (band/far von Mises "
      f"{summary['band_von_mises']:.4g}/{summary['far_field_von_mises']:.4g})")
if not summary["localised"]:
    failures.append("tools/shear_band finds no localised band")
if not low <= summary["inclination_deg"] <= high:
    failures.append(f"band inclination {summary['inclination_deg']:.1f} deg outside [{low}, {high}]")
for failure in failures:
    print("FAILED:", failure, file=sys.stderr)
sys.exit(1 if failures else 0)
PY
