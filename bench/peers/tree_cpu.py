"""Runs a command; writes its wall time and the CPU time (user + system) of its whole process
tree, in seconds, as "WALL CPU" to OUT_FILE; exits with the command's status.

The CPU time is sampled from /proc every 0.1 s for every descendant, so it counts processes
nobody waits for (YADE's multiprocessing workers, which /usr/bin/time misses); each process
loses at most its last 0.1 s. On a machine shared with other jobs the CPU time is the figure
that stays comparable between runs; the wall time is not.
Usage: /usr/bin/python3 tree_cpu.py OUT_FILE -- COMMAND [ARG...]
"""
import os
import subprocess
import sys
import time

TICK = os.sysconf("SC_CLK_TCK")


def processes():
    """{pid: (ppid, starttime, utime + stime ticks)} of every readable process."""
    table = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue  # the process ended meanwhile
        # fields[0] is field 3 of proc(5): ppid 4, utime 14, stime 15, starttime 22.
        table[int(entry)] = (int(fields[1]), int(fields[19]), int(fields[11]) + int(fields[12]))
    return table


def descendants(root, table):
    children = {}
    for pid, (ppid, _, _) in table.items():
        children.setdefault(ppid, []).append(pid)
    found, todo = [], [root]
    while todo:
        pid = todo.pop()
        found.append(pid)
        todo.extend(children.get(pid, []))
    return found


def main():
    if len(sys.argv) < 4 or sys.argv[2] != "--":
        sys.exit("tree_cpu.py: usage: tree_cpu.py OUT_FILE -- COMMAND [ARG...]")
    out_file, command = sys.argv[1], sys.argv[3:]
    if os.path.exists(out_file):
        sys.exit(f"tree_cpu.py: {out_file} exists; nothing is overwritten")
    start = time.monotonic()
    child = subprocess.Popen(command)
    ticks = {}  # (pid, starttime) -> the largest CPU ticks seen
    while child.poll() is None:
        table = processes()
        for pid in descendants(child.pid, table):
            if pid in table:
                key = (pid, table[pid][1])
                ticks[key] = max(ticks.get(key, 0), table[pid][2])
        time.sleep(0.1)
    wall = time.monotonic() - start
    with open(out_file, "w") as f:
        f.write(f"{wall:.3f} {sum(ticks.values()) / TICK:.3f}\n")
    sys.exit(child.returncode)


if __name__ == "__main__":
    main()
