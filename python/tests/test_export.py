"""KML and CZML: coordinates equal to the trajectory's, altitudes in metres, a mark per event."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from openpost.columns import MissingVariables
from openpost.export import write_czml, write_kml
from openpost.result import Result, frame_from_columns, load
from openpost.units import to_metres

KML = "{http://www.opengis.net/kml/2.2}"
FT = 0.3048


def kml_points(text: str) -> np.ndarray:
    """The (lon, lat, h) triples of a KML coordinates text."""
    return np.array([[float(v) for v in point.split(",")] for point in text.split()])


def test_kml_of_an_english_trajectory(entry_dir: Path, tmp_path: Path) -> None:
    result = load(entry_dir)
    path = write_kml(result, tmp_path / "entry.kml")
    root = ET.parse(path).getroot()
    line = root.find(f"{KML}Document/{KML}Placemark/{KML}LineString")
    assert line.find(f"{KML}altitudeMode").text == "absolute"
    points = kml_points(line.find(f"{KML}coordinates").text)
    trajectory = result.trajectory
    assert len(points) == len(trajectory) == 46
    expected = trajectory[["LONG", "GCLAT", "ALTITO"]].to_numpy() * [1.0, 1.0, FT]
    # written with 10 decimals of a degree and 4 of a metre
    for k in (0, -1):
        assert points[k][:2] == pytest.approx(expected[k][:2], abs=0.6e-10)
        assert points[k][2] == pytest.approx(expected[k][2], abs=0.6e-4)
    assert points[0][2] == pytest.approx(260000.0 * FT, abs=1e-4)  # 79248 m
    marks = root.findall(f"{KML}Document/{KML}Placemark")[1:]
    assert [m.find(f"{KML}name").text for m in marks] == ["event 1", "event 2"]
    final = result.events.iloc[-1]
    mark = kml_points(marks[-1].find(f"{KML}Point/{KML}coordinates").text)[0]
    assert mark == pytest.approx([final["LONG"], final["GCLAT"], final["ALTITO"] * FT], abs=1e-4)
    data = {d.get("name"): d.find(f"{KML}value").text for d in marks[-1].iter(f"{KML}Data")}
    assert float(data["ALTITO [ft]"]) == pytest.approx(final["ALTITO"], rel=1e-9)
    assert float(data["TIME [s]"]) == pytest.approx(final["TIME"], rel=1e-9)


def test_kml_of_a_metric_trajectory_keeps_metres(tracking_dir: Path) -> None:
    result = load(tracking_dir)
    root = ET.parse(write_kml(result)).getroot()  # the default <OUTDIR>/trajectory.kml
    assert (tracking_dir / "trajectory.kml").is_file()
    points = kml_points(root.find(f".//{KML}LineString/{KML}coordinates").text)
    trajectory = result.trajectory
    assert trajectory.attrs["units"]["ALTITO"] == "m"
    assert points[:, 2] == pytest.approx(trajectory["ALTITO"].to_numpy(), abs=0.6e-4)
    assert points[:, 1] == pytest.approx(trajectory["GDLAT"].to_numpy(), abs=0.6e-10)  # geodetic preferred
    assert len(root.findall(f".//{KML}Point")) == len(result.events) == 3


def test_czml(entry_dir: Path, tmp_path: Path) -> None:
    result = load(entry_dir)
    packets = json.loads(write_czml(result, tmp_path / "entry.czml").read_text())
    document, path, *events = packets
    assert document["id"] == "document" and document["version"] == "1.0"
    assert document["clock"]["interval"] == "2000-01-01T12:00:00.000000Z/2000-01-01T12:37:27.543109Z"
    position = path["position"]
    assert position["epoch"] == "2000-01-01T12:00:00.000000Z"
    samples = np.array(position["cartographicDegrees"]).reshape(-1, 4)
    trajectory = result.trajectory
    assert len(samples) == len(trajectory)
    expected = trajectory[["TIME", "LONG", "GCLAT", "ALTITO"]].to_numpy() * [1.0, 1.0, 1.0, FT]
    assert samples == pytest.approx(expected, rel=1e-15, abs=1e-12)
    assert [e["name"] for e in events] == ["event 1", "event 2"]
    assert events[-1]["position"]["cartographicDegrees"] == pytest.approx(expected[-1][1:], rel=1e-15)
    assert "ALTITO [ft]" in events[-1]["description"]


def test_a_trajectory_without_latitude_names_what_to_print() -> None:
    trajectory = frame_from_columns(["TIME[s]", "ALTITO[ft]", "LONG[deg]"], np.zeros((2, 3)), "ENGLISH")
    result = Result.from_parts({"status": "done", "units": "ENGLISH"}, trajectory=trajectory)
    with pytest.raises(MissingVariables, match=r"^no latitude \(GDLAT or GCLAT\): add it to the deck's PRNT list$"):
        write_kml(result, "unused.kml")
    trajectory = frame_from_columns(["TIME[s]", "MACH"], np.zeros((2, 2)), "ENGLISH")
    result = Result.from_parts({"status": "done", "units": "ENGLISH"}, trajectory=trajectory)
    with pytest.raises(MissingVariables, match=r"no latitude \(GDLAT or GCLAT\), no longitude \(LONG\), no altitude \(ALTITO\): add them"):
        write_czml(result, "unused.czml")


def test_a_monte_carlo_has_no_trajectory(monte_dir: Path) -> None:
    with pytest.raises(MissingVariables, match="no trajectory.csv"):
        write_czml(monte_dir)


@pytest.mark.parametrize("unit, metres", [("m", 1.0), ("ft", 0.3048), ("km", 1000.0), ("nmi", 1852.0), ("mi", 1609.344)])
def test_lengths_to_metres(unit: str, metres: float) -> None:
    assert to_metres(np.array([2.0]), unit)[0] == 2.0 * metres


def test_unknown_length_unit() -> None:
    with pytest.raises(ValueError, match="unknown length unit 'furlong'"):
        to_metres(pd.Series([1.0]), "furlong")
