"""The report pages in headless Chromium: no console message, every plot drew its traces, a screenshot.

Each page (a trajectory, a search, a Monte Carlo) is opened from file:// by one Chromium run that
logs the page's console to stderr (--enable-logging=stderr: every console message appears as a
`:CONSOLE` line, whatever its level; the report logs nothing, so any such line fails the test),
dumps the DOM after the scripts ran (--virtual-time-budget) and takes a screenshot, kept in
$OPENPOST_TEST_ARTIFACTS (default: a pytest temporary folder).
"""

from __future__ import annotations

import os
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from html.parser import HTMLParser
from pathlib import Path

import numpy as np
import pytest
from matplotlib.image import imread

from conftest import missing
from openpost.report import write_report

VOID_ELEMENTS = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}
# plot divs and the traces drawn in them: a line per variable; the ground track and a footprint
# have 2 traces (the points and the track or ellipse)
EXPECTED = {"trajectory": (15, 16), "search": (18, 19), "monte_carlo": (7, 9)}


@dataclass
class Rendered:
    """What Chromium made of a page: its DOM after the scripts, its log, its screenshot."""

    dom: str
    log: str
    screenshot: Path


class DrawnTraces(HTMLParser):
    """Per plot div (id plot-N), the plotly traces (g.trace) holding at least one drawn SVG path."""

    def __init__(self) -> None:
        super().__init__()
        self.stack: list[tuple[str, str | None, int | None]] = []  # (tag, plot div, trace number)
        self.traces: dict[str, set[int]] = {}
        self.trace_count = 0

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        attributes = dict(attrs)
        _, plot, trace = self.stack[-1] if self.stack else ("", None, None)
        if tag == "div" and (attributes.get("id") or "").startswith("plot-"):
            plot = attributes["id"]
            self.traces[plot] = set()
        if plot and "trace" in (attributes.get("class") or "").split():
            self.trace_count += 1
            trace = self.trace_count
        if plot and trace and tag == "path" and (attributes.get("d") or "").startswith("M"):
            self.traces[plot].add(trace)
        if tag not in VOID_ELEMENTS:
            self.stack.append((tag, plot, trace))

    def handle_endtag(self, tag: str) -> None:
        while self.stack:
            if self.stack.pop()[0] == tag:
                break


@pytest.fixture(scope="module")
def chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        missing("chromium is not installed: the report pages were not opened in a browser")
    return found


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = Path(os.environ.get("OPENPOST_TEST_ARTIFACTS") or tmp_path_factory.mktemp("artifacts"))
    folder.mkdir(parents=True, exist_ok=True)
    return folder


def render(chromium: str, page: Path, screenshot: Path, profile: Path) -> Rendered:
    """One headless Chromium run on `page` (its own profile, so that runs can go side by side)."""
    command = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
               "--disable-extensions", "--disable-background-networking", "--disable-component-update", "--mute-audio",
               f"--user-data-dir={profile}", "--window-size=1280,2400", "--enable-logging=stderr", "--v=0",
               "--virtual-time-budget=20000", "--dump-dom", f"--screenshot={screenshot}", page.as_uri()]
    done = subprocess.run(command, capture_output=True, text=True, timeout=180)
    assert done.returncode == 0, done.stderr[-2000:]
    return Rendered(dom=done.stdout, log=done.stderr, screenshot=screenshot)


@pytest.fixture(scope="module")
def rendered(chromium: str, artifacts: Path, tmp_path_factory: pytest.TempPathFactory,
             entry_dir: Path, search_dir: Path, monte_dir: Path) -> dict[str, Rendered]:
    work = tmp_path_factory.mktemp("browser")
    folders = {"trajectory": entry_dir, "search": search_dir, "monte_carlo": monte_dir}
    pages = {kind: write_report(folder, work / f"{kind}.html") for kind, folder in folders.items()}
    with ThreadPoolExecutor(max_workers=len(pages)) as pool:
        runs = {kind: pool.submit(render, chromium, page, artifacts / f"report_{kind}.png", work / f"profile_{kind}")
                for kind, page in pages.items()}
        return {kind: run.result() for kind, run in runs.items()}


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_no_console_message(rendered: dict[str, Rendered], kind: str) -> None:
    console = [line for line in rendered[kind].log.splitlines() if ":CONSOLE" in line]
    assert console == []


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_every_plot_drew_its_traces(rendered: dict[str, Rendered], kind: str) -> None:
    parser = DrawnTraces()
    parser.feed(rendered[kind].dom)
    plots, traces = EXPECTED[kind]
    assert len(parser.traces) == plots
    assert [plot for plot, drawn in parser.traces.items() if not drawn] == []
    assert sum(len(drawn) for drawn in parser.traces.values()) == traces


@pytest.mark.parametrize("kind", list(EXPECTED))
def test_screenshot_is_not_blank(rendered: dict[str, Rendered], kind: str) -> None:
    path = rendered[kind].screenshot
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    pixels = imread(path)[:, :, :3]
    assert pixels.shape[:2] == (2400, 1280)
    not_white = np.mean(pixels.min(axis=2) < 0.9)
    assert not_white > 0.02, f"{path}: {100 * not_white:.2f} % of the pixels drawn"
    assert pixels.std() > 0.05
