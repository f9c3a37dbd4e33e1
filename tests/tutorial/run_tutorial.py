#!/usr/bin/python3
"""Runs every command of docs/tutorial.md, in order, in one bash, and checks that each prints
what the tutorial says it prints, so that the tutorial cannot go stale.

The tutorial's ```console blocks hold the commands: a line starting with "$ " is a command (a
trailing backslash continues it on the next line), the lines after it up to the next command
are what it prints (stdout and stderr together). A printed line is matched with:
  - "…" alone on a line: any number of lines, none included;
  - "…" inside a line: any text;
  - any number: any number (results and timings change with the machine and the code; what is
    printed, and in what order, must not);
  - runs of spaces: any run of spaces.
Every command must exit 0. The commands run in a fresh folder in which build/ (the build under
test), config/, jobs/ and tools/ are links to the repository's, so that out/ is the test's own.
One command is not run here: the install, `bash tools/setup.sh test`, is .ci/run itself (CI
runs it, and so this test); run from a test it would rebuild the build under test while other
tests use it.
  usage: run_tutorial.py TUTORIAL.md SOURCE_DIR BUILD_DIR WORK_DIR
"""
import os
import re
import shutil
import subprocess
import sys

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
CI_COMMAND = "bash tools/setup.sh test"
MARK = "\x1e"  # separates the commands' outputs in the one bash's output


def commands(tutorial):
    """(command, expected lines) in the order of the tutorial."""
    found, block, pending = [], None, None
    with open(tutorial, encoding="utf-8") as stream:
        for line in stream.read().splitlines():
            if block is None:
                block = [] if line.strip() == "```console" else None
                continue
            if line.strip() == "```":
                block = None
                continue
            if pending is not None:
                found[-1][0] += "\n" + line
                pending = None if not line.endswith("\\") else True
            elif line.startswith("$ "):
                found.append([line[2:], []])
                pending = True if line.endswith("\\") else None
            elif found:
                found[-1][1].append(line)
    return found


def pattern(line):
    """The regex of one expected line (module docstring)."""
    parts = []
    for piece in re.split(f"(…|{NUMBER}| +)", line):
        if piece == "…":
            parts.append(".*")
        elif piece and re.fullmatch(NUMBER, piece):
            parts.append(NUMBER)
        elif piece and piece.strip() == "":
            parts.append(" +")
        else:
            parts.append(re.escape(piece))
    return re.compile("".join(parts))


def matches(expected, actual):
    """Whether the actual lines are the expected ones ("…" lines: any number of lines)."""
    if not expected:
        return not actual
    if expected[0] == "…":
        return any(matches(expected[1:], actual[k:]) for k in range(len(actual) + 1))
    return bool(actual) and pattern(expected[0]).fullmatch(actual[0]) is not None and \
        matches(expected[1:], actual[1:])


def main(tutorial, source, build, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for name in ("config", "jobs", "tools"):
        os.symlink(os.path.join(source, name), os.path.join(work, name))
    os.symlink(build, os.path.join(work, "build"))
    steps = [step for step in commands(tutorial) if step[0] != CI_COMMAND]
    print(f"skip $ {CI_COMMAND}  (it is .ci/run, which runs this test)")
    script = "exec 2>&1\n" + "".join(
        f"{command}\nprintf '{MARK}%d{MARK}\\n' $?\n" for command, _ in steps)
    env = dict(os.environ, CSM_BUILD_DIR=build, MPLBACKEND="Agg")
    done = subprocess.run(["bash", "-c", script], cwd=work, env=env, capture_output=True,
                          text=True, check=False)
    outputs = done.stdout.split(MARK)
    failures = 0
    for k, (command, expected) in enumerate(steps):
        text, status = (outputs[2 * k], outputs[2 * k + 1]) if 2 * k + 1 < len(outputs) else \
            ("".join(outputs[2 * k:]), "not run")
        actual = (text[1:] if k and text.startswith("\n") else text).splitlines()
        ok = status == "0" and matches(expected, actual)
        print(f"{'ok  ' if ok else 'FAIL'} $ {command}")
        if not ok:
            failures += 1
            print(f"  exit status {status}; printed:\n" + "\n".join("    " + a for a in actual) +
                  "\n  the tutorial says:\n" + "\n".join("    " + e for e in expected))
    print(f"{len(steps) - failures} passed, {failures} failed")
    return 1 if failures or not steps else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
