"""docs/python.md run as written: its python blocks, in order, in one namespace, in a fresh
folder where config/ is the repository's (as a reader runs them from the top of the clone); then
what they computed is checked against what the page says."""
import contextlib
import io
import os
import re

import pytest

from conftest import SOURCE

PAGE = SOURCE / "docs" / "python.md"


def blocks():
    return re.findall(r"^```python\n(.*?)^```$", PAGE.read_text(encoding="utf-8"), re.S | re.M)


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    folder = tmp_path_factory.mktemp("docs")
    (folder / "config").symlink_to(SOURCE / "config")
    namespace, printed = {}, io.StringIO()
    here = os.getcwd()
    os.chdir(folder)
    try:
        with contextlib.redirect_stdout(printed):
            for number, code in enumerate(blocks(), 1):
                exec(compile(code, f"{PAGE}, python block {number}", "exec"), namespace)
    finally:
        os.chdir(here)
    print(printed.getvalue())
    return namespace, printed.getvalue(), folder


def test_the_page_has_its_three_examples():
    assert len(blocks()) >= 3


def test_the_envelope(page):
    namespace, printed, _ = page
    assert len(namespace["sigma1"]) == 3
    # The peak strengthens with confinement, and the fit reads a friction angle of a rock.
    assert namespace["sigma1"][0] < namespace["sigma1"][1] < namespace["sigma1"][2]
    assert 10 < namespace["fit"]["phi_deg"] < 70 and namespace["fit"]["c"] > 0
    assert "phi =" in printed


def test_the_bisection_reaches_its_target(page):
    namespace, _, _ = page
    found = namespace["peak_q"](namespace["strength"])
    assert abs(found - namespace["target"]) <= 0.02 * namespace["target"]


def test_the_run_and_its_figure(page):
    namespace, _, folder = page
    assert namespace["run"].status["complete"]
    assert (folder / "out" / "python-smoke" / "curve.png").stat().st_size > 1000
