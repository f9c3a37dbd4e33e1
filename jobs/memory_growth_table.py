"""The table of jobs/memory-growth.sh: per csm process (rank), its resident memory after the
warm-up, its largest and its last, and the growth per hour of a least-squares line through the
samples after the warm-up and through the last half of them, relative to the RSS after the
warm-up (an allocator that settles grows in the first and not in the second; a leak grows in
both); then the checkpoints' sizes.
    usage: memory_growth_table.py SAMPLES.tsv WARMUP_S [CHECKPOINT_DIR]"""
import pathlib
import sys

import numpy as np


def growth_rows(samples, warmup):
    """(pid, first RSS after the warm-up, largest, last, growth in % per hour after the warm-up
    and over the last half of the samples, samples, span s)."""
    rows = []
    for pid in sorted(set(samples[:, 1].astype(int))):
        mine = samples[(samples[:, 1] == pid) & (samples[:, 0] >= warmup)]
        if len(mine) < 6:
            continue
        t, rss = mine[:, 0], mine[:, 2]
        half = len(t) // 2

        def per_hour(tt, rr):
            return 100.0 * np.polyfit(tt, rr, 1)[0] * 3600.0 / rss[0]  # slope in KiB per s

        rows.append((pid, rss[0], rss.max(), rss[-1], per_hour(t, rss),
                     per_hour(t[half:], rss[half:]), len(mine), t[-1] - t[0]))
    return rows


def main(argv):
    if len(argv) not in (3, 4):
        sys.exit(__doc__)
    samples = np.loadtxt(argv[1], skiprows=1, ndmin=2)
    warmup = float(argv[2])
    print("| rank (pid) | RSS after warm-up | largest | last | growth per hour after the warm-up "
          "| over the last half | samples | span |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for pid, first, top, last, after, late, n, span in growth_rows(samples, warmup):
        print(f"| {pid} | {first / 1024:.1f} MiB | {top / 1024:.1f} MiB | {last / 1024:.1f} MiB "
              f"| {after:+.2f} % | {late:+.2f} % | {n} | {span:.0f} s |")
    if len(argv) == 4:
        sizes = [(p.name, p.stat().st_size) for p in
                 sorted(pathlib.Path(argv[3]).glob("checkpoint_*.h5"))]
        if sizes:
            print("\ncheckpoints: " + ", ".join(f"{n} {s} B" for n, s in sizes))
            print(f"largest/smallest: {max(s for _, s in sizes) / min(s for _, s in sizes):.4f}")


if __name__ == "__main__":
    main(sys.argv)
