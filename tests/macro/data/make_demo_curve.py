#!/usr/bin/python3
"""Writes fbs02-demo-reconstructed.csv: the demo's curve (config/scenes/fbs02-compression.yaml
on 2 ranks, 95 rows to 7.06 %, 3031 s) rebuilt from the figures docs/VALIDATION.md and
docs/PERFORMANCE.md record, since its curve.csv is not kept: the rows and the wall time to
each mark (13 rows and 117 s to the peak at 1.52 %, 24 rows and 380 s to 2.2 %, 48 rows and
1142 s to 4.00 %, 95 rows and 3031 s to 7.06 %), each segment's rows equally spaced in strain
and equally costly, and q linear between the strains at which it is recorded (MPa).
  usage: make_demo_curve.py > fbs02-demo-reconstructed.csv
"""
MARKS = [(0, 0.0, 0.0), (13, 1.52, 117.0), (24, 2.2, 380.0), (48, 4.00, 1142.0), (95, 7.06, 3031.0)]
Q = [(0.0, 0.0), (0.4, 16.75), (0.6, 19.33), (0.8, 26.09), (1.0, 27.10), (1.2, 29.95),
     (1.4, 30.51), (1.52, 30.60), (1.6, 29.91), (2.2, 25.0), (3.0, 25.0), (4.0, 26.0),
     (5.0, 20.8), (6.0, 21.3), (7.06, 18.7)]


def q_at(strain):
    for (a, qa), (b, qb) in zip(Q, Q[1:]):
        if a <= strain <= b + 1e-12:
            return qa + (qb - qa) * (strain - a) / (b - a)
    raise ValueError(strain)


print("step,axial_strain,q,wall_s")
for (r0, e0, t0), (r1, e1, t1) in zip(MARKS, MARKS[1:]):
    for k in range(1, r1 - r0 + 1):
        strain = e0 + (e1 - e0) * k / (r1 - r0)
        print(f"{r0 + k},{strain / 100:.6g},{q_at(strain) * 1e6:.6g},{(t1 - t0) / (r1 - r0):.6g}")
