"""The report pages in headless Chromium: no console error, every plot drew its traces, a screenshot.

One Chromium (driven over its DevTools pipe, devtools.py) opens from file:// the reports of a
trajectory, a search and a Monte Carlo, and the checks' own trial page. The screenshots are kept in
$OPENPOST_TEST_ARTIFACTS (default: a pytest temporary folder).
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from conftest import missing
from devtools import Chromium, PageVisit
from openpost.report import write_report

# per plot div (id plot-N), how many of its plotly traces (g.trace) hold a drawn SVG path
DRAWN_TRACES = """[...document.querySelectorAll('div.plot')].map(div => [div.id,
    [...div.querySelectorAll('g.trace')].filter(g => [...g.querySelectorAll('path')]
        .some(path => (path.getAttribute('d') || '').startsWith('M'))).length])"""
# plot divs and drawn traces: a line per variable; the ground track and a footprint have 2 traces
EXPECTED = {"trajectory": (15, 16), "search": (18, 19), "monte_carlo": (7, 9)}
FAULTY_PAGE = """<!DOCTYPE html><html><body><p>faulty</p><script>
console.log("a log line is no fault"); console.error("deliberate error"); undefinedFunction();
</script></body></html>"""


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The folder that keeps the screenshots."""
    folder = Path(os.environ.get("OPENPOST_TEST_ARTIFACTS") or tmp_path_factory.mktemp("artifacts"))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


@pytest.fixture(scope="session")  # session: set up before the session's output folders
def chromium() -> str:
    """The Chromium program (before the runs the reports need: a skip costs nothing)."""
    executable = shutil.which("chromium") or shutil.which("chromium-browser")
    if executable is None:
        missing("chromium is not installed: the report pages were not opened in a browser")
    return executable


@pytest.fixture(scope="module")
def visits(chromium: str, artifacts: Path, tmp_path_factory: pytest.TempPathFactory,
           entry_dir: Path, search_dir: Path, monte_dir: Path) -> dict[str, PageVisit]:
    """The three reports and a faulty page, each visited once."""
    work = tmp_path_factory.mktemp("browser")
    pages = {kind: write_report(folder, work / f"{kind}.html")
             for kind, folder in (("trajectory", entry_dir), ("search", search_dir), ("monte_carlo", monte_dir))}
    pages["faulty"] = work / "faulty.html"
    pages["faulty"].write_text(FAULTY_PAGE)
    with Chromium(chromium, work / "profile", work / "chromium.log") as browser:
        return {kind: browser.visit(page.as_uri(), DRAWN_TRACES, artifacts / f"report_{kind}.png")
                for kind, page in pages.items()}


def test_the_checks_see_console_errors_and_exceptions(visits: dict[str, PageVisit]) -> None:
    problems = visits["faulty"].problems
    assert problems[0] == "console.error: deliberate error"
    assert problems[1].startswith("exception: ReferenceError: undefinedFunction is not defined")
    assert len(problems) == 2  # console.log is no problem


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_no_console_error(visits: dict[str, PageVisit], kind: str) -> None:
    assert visits[kind].problems == []


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_every_plot_drew_its_traces(visits: dict[str, PageVisit], kind: str) -> None:
    drawn = dict(visits[kind].value)
    plots, traces = EXPECTED[kind]
    assert list(drawn) == [f"plot-{n}" for n in range(1, plots + 1)]
    assert [plot for plot, count in drawn.items() if count == 0] == []
    assert sum(drawn.values()) == traces


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_screenshot_is_not_blank(artifacts: Path, visits: dict[str, PageVisit], kind: str) -> None:
    path = artifacts / f"report_{kind}.png"
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pixels = imread(path)[:, :, :3]
    assert pixels.shape[:2] == (2400, 1280)
    drawn = np.mean(pixels.min(axis=2) < 0.9)  # not white
    assert drawn > 0.02, f"{path}: only {100 * drawn:.2f} % of the pixels drawn"
    assert pixels.std() > 0.05
