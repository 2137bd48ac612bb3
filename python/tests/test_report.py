"""The report page: one file, plotly.js once, a plot per printed variable, texts escaped."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from openpost.report import report_html, write_report
from openpost.result import Result, frame_from_columns, load

PLOTLY_BANNER = "Copyright 2012-2021, Plotly, Inc."


def plot_divs(page: str) -> list[str]:
    """The ids of the page's plot divs."""
    return re.findall(r'<div id="(plot-\d+)" class="plot">', page)


def test_trajectory_report(entry_dir: Path) -> None:
    path = write_report(entry_dir)
    assert path == entry_dir / "report.html"
    page = path.read_text()
    assert page.count(PLOTLY_BANNER) == 1
    assert not re.search(r'<(script|link)[^>]+(src|href)="', page)  # nothing fetched: works from file://
    result = load(entry_dir)
    variables = [c for c in result.trajectory.columns if c not in ("TIME", "EVENT")]
    assert len(plot_divs(page)) == len(variables) + 1 == 15  # and the ground track
    assert page.count('Plotly.newPlot("plot-') == 15
    assert '"title":{"text":"ALTITO [ft]"}' in page and '"title":{"text":"HEATRT [BTU/ft^2/s]"}' in page
    assert '<th class="text">ALTITO [ft]</th>' in page  # the events table
    assert "<td>260000</td>" in page and "<td>2247.5431</td>" in page


def test_search_report(search_dir: Path, tmp_path: Path) -> None:
    page = write_report(search_dir, tmp_path / "search.html").read_text()
    assert "<h2>Search</h2>" in page and '<td class="text">SLSQP</td>' in page
    assert len(plot_divs(page)) == 14 + 1 + 3  # variables, ground track, GCLAT@9, COST and constraint error
    assert '"title":{"text":"GCLAT@9 [deg]"}' in page
    assert '"type":"log"' in page


def test_monte_carlo_report(monte_dir: Path, tmp_path: Path) -> None:
    result = load(monte_dir)
    page = write_report(result, tmp_path / "mc.html").read_text()
    assert "<h2>Monte Carlo</h2>" in page and "<h2>Trajectory</h2>" not in page
    assert len(plot_divs(page)) == 5 + 2  # a histogram per output and two footprints
    mean = result.statistics["outputs"]["DWNRNG@2[m]"]["mean"]
    assert f"<td>{mean:.8g}</td>" in page
    assert "semi_major[m]" in page


def test_texts_from_the_files_are_escaped() -> None:
    hostile = "</script><script>alert(1)</script>"
    trajectory = frame_from_columns(["TIME[s]", "ALTITO[m]"], np.array([[0.0, 1.0], [1.0, 2.0]]), "METRIC")
    result = Result.from_parts({"status": "aborted", "reason": hostile, "deck": "x.deck", "units": "METRIC"},
                               trajectory=trajectory)
    result.trajectory.attrs["units"]["ALTITO"] = hostile
    page = report_html(result)
    assert "alert(1)" in page and "<script>alert(1)" not in page
    assert "&lt;/script&gt;&lt;script&gt;alert(1)" in page  # in the summary table
    assert "\\u003c/script\\u003e\\u003cscript\\u003ealert(1)" in page  # in the figure's JSON
