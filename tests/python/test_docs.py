"""docs/python.md run as written: its python blocks, in order, in one namespace, in a fresh
folder where config/ is the repository's (as a reader runs them from the top of the clone).
What each block prints must match the text block after it, as tests/tutorial/run_tutorial.py
matches the tutorial (any number for a number, "…" for lines); then what the blocks computed
is checked against numbers recomputed here."""
import contextlib
import io
import os
import re
import sys

import numpy as np
import pytest

from conftest import SOURCE

sys.path.insert(0, str(SOURCE / "tests" / "tutorial"))
from run_tutorial import matches  # noqa: E402

PAGE = SOURCE / "docs" / "python.md"


def examples():
    """(code, expected lines or None) of every python block, in page order."""
    fenced = re.findall(r"^```(\w*)\n(.*?)^```$", PAGE.read_text(encoding="utf-8"), re.S | re.M)
    out = []
    for k, (language, body) in enumerate(fenced):
        if language == "python":
            follows = fenced[k + 1] if k + 1 < len(fenced) else ("", "")
            out.append((body, follows[1].splitlines() if follows[0] == "text" else None))
    return out


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    folder = tmp_path_factory.mktemp("docs")
    (folder / "config").symlink_to(SOURCE / "config")
    namespace, printed = {}, []
    here = os.getcwd()
    os.chdir(folder)
    try:
        for number, (code, _) in enumerate(examples(), 1):
            captured = io.StringIO()
            with contextlib.redirect_stdout(captured):
                exec(compile(code, f"{PAGE}, python block {number}", "exec"), namespace)
            printed.append(captured.getvalue().splitlines())
    finally:
        os.chdir(here)
    return namespace, printed, folder


def test_every_block_prints_what_the_page_shows(page):
    _, printed, _ = page
    blocks = examples()
    assert len(blocks) >= 4
    for number, ((_, expected), actual) in enumerate(zip(blocks, printed), 1):
        if expected is not None:
            assert matches(expected, actual), f"block {number} printed:\n" + "\n".join(actual)


def test_the_envelope_is_the_fit_of_the_peaks(page):
    namespace, _, _ = page
    sigma3, sigma1, fit = (np.array(namespace[k]) if k != "fit" else namespace[k]
                           for k in ("sigma3", "sigma1", "fit"))
    slope, intercept = np.polyfit(sigma3, sigma1, 1)
    phi = np.degrees(np.arcsin((slope - 1) / (slope + 1)))
    assert fit["phi_deg"] == pytest.approx(phi, rel=1e-9)
    assert fit["c"] == pytest.approx(intercept / (2 * np.sqrt(slope)), rel=1e-9)


def test_the_bisection_reaches_its_target(page):
    namespace = page[0]
    assert abs(namespace["peak_q"](namespace["strength"]) - namespace["target"]) < \
        0.01 * namespace["target"]


def test_the_run_and_its_figure(page):
    namespace, _, folder = page
    assert namespace["run"].status["complete"]
    assert namespace["curve"]["axial_strain"][-1] == pytest.approx(0.004, rel=1e-9)
    assert (folder / "out" / "python-smoke" / "curve.png").stat().st_size > 1000
    assert np.array_equal(namespace["again"].sigma.ravel(), namespace["fields"]["cauchy"][0])
