"""The loader: tables equal to the files, units from the headers, events from the summary."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

import openpost
from openpost.result import NotAnOutputFolder, Result, frame_from_columns, load, split_header


def read_csv(path: Path) -> tuple[list[str], list[list[str]]]:
    """The header and rows of a CSV file, as texts."""
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


@pytest.mark.parametrize("text, expected", [
    ("ALTITO[ft]", ("ALTITO", "ft")),
    ("MACH", ("MACH", "")),
    ("HEATRT[BTU/ft^2/s]", ("HEATRT", "BTU/ft^2/s")),
    ("GCLAT@9[deg]", ("GCLAT@9", "deg")),
    ("ALPPC(2)@1[deg/s]", ("ALPPC(2)@1", "deg/s")),
    ("MAX(HEATRT)[BTU/ft^2/s]", ("MAX(HEATRT)", "BTU/ft^2/s")),
    ("ITERATION", ("ITERATION", "")),
])
def test_split_header(text: str, expected: tuple[str, str]) -> None:
    assert split_header(text) == expected


def test_frame_from_columns_views_the_array() -> None:
    data = np.arange(12.0).reshape(4, 3)
    frame = frame_from_columns(["TIME[s]", "ALTITO[m]", "MACH"], data, "METRIC")
    assert list(frame.columns) == ["TIME", "ALTITO", "MACH"]
    assert frame.attrs["units"] == {"TIME": "s", "ALTITO": "m", "MACH": ""}
    assert frame.attrs["unit_system"] == "METRIC"
    assert np.shares_memory(frame.to_numpy(), data)
    data[2, 1] = -5.0  # a view: the frame sees the change
    assert frame["ALTITO"].iloc[2] == -5.0


def test_trajectory_equals_the_csv(entry_dir: Path) -> None:
    result = openpost.load_result(entry_dir)
    header, rows = read_csv(entry_dir / "trajectory.csv")
    trajectory = result.trajectory
    assert trajectory.shape == (len(rows), len(header)) == (46, 16)
    assert list(trajectory.columns) == [split_header(h)[0] for h in header]
    assert trajectory.attrs["units"]["ALTITO"] == "ft" and trajectory.attrs["units"]["MACH"] == ""
    assert trajectory.attrs["unit_system"] == result.unit_system == "ENGLISH"
    for i, row in enumerate(rows):
        for j, text in enumerate(row):
            value = trajectory.iat[i, j]
            assert (math.isnan(value) if text == "" else value == float(text)), (i, header[j])


def test_events_equal_the_summary(entry_dir: Path) -> None:
    result = load(entry_dir)
    summary = json.loads((entry_dir / "summary.json").read_text())
    assert result.status == summary["status"] == "done"
    events = result.events
    assert list(events.columns[:2]) == ["EVENT", "TIME"]
    assert "TIME" not in list(events.columns[2:])
    assert len(events) == len(summary["events"]) == 2
    for (_, row), event in zip(events.iterrows(), summary["events"]):
        assert row["EVENT"] == event["event"] and row["TIME"] == event["time[s]"]
        for header, value in event["values"].items():
            name, unit = split_header(header)
            assert row[name] == value
            assert events.attrs["units"][name] == unit
    # the final event of the summary is the trajectory's last row (event 2 at its end)
    last = result.trajectory.iloc[-1]
    assert last["EVENT"] == 2.0 and last["ALTITO"] == pytest.approx(events.iloc[-1]["ALTITO"], rel=1e-12)


def test_search_iterations(search_dir: Path) -> None:
    result = load(search_dir)
    header, rows = read_csv(search_dir / "iterations.csv")
    iterations = result.iterations
    assert len(iterations) == len(rows) == result.summary["search"]["iterations"] + 1
    assert iterations.attrs["units"]["GCLAT@9"] == "deg"
    assert iterations["COST"].tolist() == [float(r[header.index("COST")]) for r in rows]
    assert iterations["CONSTRAINT_ERROR"].iloc[-1] == float(rows[-1][header.index("CONSTRAINT_ERROR")])
    assert len(result.events) == 9


def test_monte_carlo(monte_dir: Path) -> None:
    result = load(monte_dir)
    assert result.trajectory is None and result.iterations is None
    assert len(result.samples) == result.statistics["samples"] == 50
    assert result.samples.attrs["units"]["DWNRNG@2"] == "m"
    assert result.samples["DWNRNG@2"].mean() == pytest.approx(result.statistics["outputs"]["DWNRNG@2[m]"]["mean"], rel=1e-12)
    assert list(result.events.columns) == ["EVENT", "TIME"] and result.events.empty


def test_load_names_the_folder(tmp_path: Path) -> None:
    with pytest.raises(NotAnOutputFolder, match="nowhere: no such folder"):
        load(tmp_path / "nowhere")
    with pytest.raises(NotAnOutputFolder, match=f"{tmp_path}: not an output folder"):
        load(tmp_path)


def test_from_parts_derives_status_and_events() -> None:
    summary = {"status": "aborted", "units": "METRIC",
               "events": [{"event": 1.0, "time[s]": 0.0, "values": {"TIME[s]": 0.0, "ALTITO[m]": 10.0}}]}
    result = Result.from_parts(summary, outdir="somewhere")
    assert result.status == "aborted" and result.outdir == Path("somewhere")
    assert result.events.to_dict("records") == [{"EVENT": 1.0, "TIME": 0.0, "ALTITO": 10.0}]
    assert result.events.attrs["units"] == {"EVENT": "", "TIME": "s", "ALTITO": "m"}
