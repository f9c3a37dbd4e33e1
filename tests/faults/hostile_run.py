"""One hostile variant's run and its verdict, for hostile_inputs.py.

A variant runs as one process under an address-space limit (prlimit --as, so an allocation
beyond it fails instead of swapping; none when the limit is 0) and a wall-clock limit, in its own session so that a
hang is killed with all it started. Its resident peak comes from wait4. The verdict:
  refused   exit 2 and one message (one line, warnings aside) naming the file
  valid     exit 0, the variant being in fact valid, and the run's output complete
  failed    exit 1 with one message that is not an internal error: the variant was read as
            valid and the computation could not finish (csm's documented exit 1, e.g. a path
            row whose ramp needs more DEM steps than dem.max_steps); counted apart from crashes
  crashed   a signal, an exit other than 0 and 2, exit 0 for a variant that must be refused,
            exit 2 without the one message naming the file, or exit 0 with missing output
  hung      still running at the time limit (killed)
  memory    over the address-space limit (an allocation failed: bad_alloc, MemoryError)
  wrote     a refused variant left something in the output folder
"""
import os
import signal
import time
from dataclasses import dataclass, field

OUTCOMES = ("refused", "valid", "failed", "crashed", "hung", "memory", "wrote")
MEMORY_SIGNS = ("bad_alloc", "MemoryError", "Cannot allocate memory", "out of memory")


@dataclass
class Variant:
    """A hostile input: its label, the file to name in a refusal and the command that reads it.
    `must_refuse`: the variant is invalid, so exit 0 is a failure; otherwise either verdict
    (refused, or valid and run correctly) passes. `outputs`: files a valid run writes."""
    label: str
    path: str
    command: list
    out: str
    must_refuse: bool = True
    outputs: tuple = ()


@dataclass
class Result:
    variant: Variant
    outcome: str
    status: int
    seconds: float
    peak_mb: float
    message: str = ""
    detail: str = field(default="")


def run_limited(command, stdout, stderr, seconds, memory_bytes):
    """(status, wall seconds, peak resident MB, hung): negative status for a signal (GNU time
    reports a signalled child as exit 128 + signal). In a session of its own, so that a hang is
    killed with all it started."""
    # GNU time measures its child from a fresh fork of its own small image: wait4 here would
    # report this runner's resident size, which a spawned child starts from.
    peak_file = stdout + ".peak"
    limit = ["prlimit", f"--as={memory_bytes}", "--"] if memory_bytes > 0 else []
    limited = ["/usr/bin/time", "-f", "%M", "-o", peak_file] + limit + command
    actions = [(os.POSIX_SPAWN_OPEN, 0, os.devnull, os.O_RDONLY, 0),
               (os.POSIX_SPAWN_OPEN, 1, stdout, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644),
               (os.POSIX_SPAWN_OPEN, 2, stderr, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)]
    start = time.monotonic()
    pid = os.posix_spawnp(limited[0], limited, os.environ, file_actions=actions, setsid=True)
    hung = False
    while True:
        done, status, _ = os.wait4(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() - start > seconds:
            hung = True
            os.killpg(pid, signal.SIGKILL)
            done, status, _ = os.wait4(pid, 0)
            break
        time.sleep(0.02)
    elapsed = time.monotonic() - start
    code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
    peak = 0.0
    if os.path.isfile(peak_file):
        lines = open(peak_file, encoding="utf-8").read().split()
        if lines and lines[-1].isdigit():
            peak = int(lines[-1]) / 1024.0
        if any("signal" in word for word in lines) or (code > 128 and "terminated" in lines):
            code = -(code - 128)
    return code, elapsed, peak, hung


def folder_left(path):
    """What a refused variant left in its output folder (none: absent or empty)."""
    if not os.path.exists(path):
        return []
    if not os.path.isdir(path):
        return [path]
    return sorted(os.listdir(path))


def one_message(stderr, path):
    """The refusal's message if stderr holds exactly one line that is not a warning and that
    names the file (its path or its file name), else ''."""
    lines = [line for line in stderr.splitlines() if line.strip() and "warning:" not in line]
    if len(lines) != 1:
        return ""
    named = path in lines[0] or os.path.basename(path) in lines[0]
    return lines[0] if named else ""


def judge(variant, seconds, memory_bytes, scratch):
    """Runs `variant` and returns its Result."""
    stdout, stderr = os.path.join(scratch, "stdout"), os.path.join(scratch, "stderr")
    status, elapsed, peak, hung = run_limited(variant.command, stdout, stderr, seconds,
                                              memory_bytes)
    with open(stderr, "rb") as stream:
        text = stream.read(1 << 20).decode("utf-8", "replace")
    result = Result(variant, "crashed", status, elapsed, peak, detail=text.strip()[-400:])
    if hung:
        result.outcome = "hung"
    elif any(sign in text for sign in MEMORY_SIGNS):
        result.outcome = "memory"
    elif status == 2:
        result.message = one_message(text, variant.path)
        left = folder_left(variant.out)
        if left:
            result.outcome, result.detail = "wrote", f"left {left[:5]} in {variant.out}"
        elif result.message:
            result.outcome = "refused"
        else:
            result.detail = "exit 2 without one message naming the file: " + result.detail
    elif status == 0 and not variant.must_refuse:
        missing = [f for f in variant.outputs if not os.path.isfile(os.path.join(variant.out, f))]
        if missing:
            result.detail = f"exit 0 but no {missing} in {variant.out}"
        else:
            result.outcome = "valid"
    elif status == 0:
        result.detail = "accepted although the variant is invalid"
    elif status == 1 and not variant.must_refuse and _clean_failure(text):
        result.outcome = "failed"
    return result


def _clean_failure(stderr):
    """One message line, not an internal error, not a per-rank report of an unexpected error."""
    lines = [line for line in stderr.splitlines() if line.strip() and "warning:" not in line]
    return len(lines) == 1 and "internal error" not in lines[0] and "(rank " not in lines[0]
