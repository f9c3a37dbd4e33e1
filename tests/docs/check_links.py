#!/usr/bin/python3
"""Checks that every relative link of the given Markdown files resolves to a file or folder.

A link is [text](target) or ![alt](target) outside code; targets with a scheme (http:, https:,
mailto:) and pure anchors (#...) are not checked, and an anchor after a path is dropped. Prints
one line per broken link (file:line: target) and exits 1 if there is any, 0 otherwise.
  usage: check_links.py ROOT FILE_OR_FOLDER...   (folders: every *.md below them)
"""
import pathlib
import re
import sys

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^\s*(```|~~~)")
CODE_SPAN = re.compile(r"`[^`]*`")


def markdown_files(root, names):
    for name in names:
        path = root / name
        if path.is_dir():
            yield from sorted(path.rglob("*.md"))
        else:
            yield path


def links(text):
    """(line number, target) of every link outside fenced blocks and code spans."""
    in_fence = False
    for number, line in enumerate(text.splitlines(), start=1):
        if FENCE.match(line):
            in_fence = not in_fence
            continue
        if in_fence:
            continue
        for match in LINK.finditer(CODE_SPAN.sub("", line)):
            yield number, match.group(1)


def broken_links(path):
    for number, target in links(path.read_text(encoding="utf-8")):
        if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue
        relative = target.split("#", 1)[0]
        if not (path.parent / relative).exists():
            yield number, target


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    found = 0
    for path in markdown_files(root, argv[2:]):
        if not path.exists():
            print(f"{path}: missing", file=sys.stderr)
            found += 1
            continue
        for number, target in broken_links(path):
            print(f"{path.relative_to(root)}:{number}: {target}")
            found += 1
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
