"""The trajectory for Google Earth (KML 2.2) and Cesium (CZML), altitudes converted to metres.

Both need a latitude (GDLAT, else GCLAT), LONG and ALTITO in trajectory.csv. The viewers take
geodetic latitude: a geocentric GCLAT is written as it is (off by up to 0.19 deg at mid-latitudes).
The altitude is the geodetic height ALTITO, written as KML's `absolute` altitude and CZML's height:
each viewer takes it above its own reference (mean sea level in Google Earth, the WGS-84 ellipsoid
in Cesium).
"""

from __future__ import annotations

import html
import json
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone
from pathlib import Path

import numpy as np
import pandas as pd

from .columns import ALTITUDE, LATITUDE, LONGITUDE, MissingVariables, require, unit_of
from .result import Result, as_result
from .units import to_metres, to_seconds

KML_NAMESPACE = "http://www.opengis.net/kml/2.2"
DEFAULT_EPOCH = "2000-01-01T12:00:00Z"  # the output has no calendar date: J2000 unless told


@dataclass(frozen=True)
class Track:
    """The trajectory's points in SI: time (s), longitude and latitude (deg), height (m), event number."""

    time_s: np.ndarray
    longitude_deg: np.ndarray
    latitude_deg: np.ndarray
    height_m: np.ndarray
    event: np.ndarray  # NaN between events


def track(result: Result) -> Track:
    """The trajectory's time, longitude, latitude and altitude (in metres), rows without them dropped."""
    trajectory = result.trajectory
    if trajectory is None:
        raise MissingVariables("no trajectory.csv to export (a Monte Carlo run writes none)")
    names = require(trajectory, {"time": ("TIME",), "latitude": LATITUDE, "longitude": LONGITUDE,
                                  "altitude": ALTITUDE})
    for name in ("latitude", "longitude"):
        if unit_of(trajectory, names[name]) != "deg":
            raise ValueError(f"{names[name]} is in '{unit_of(trajectory, names[name])}', not deg")
    rows = trajectory.dropna(subset=list(names.values()))
    events = rows["EVENT"] if "EVENT" in rows.columns else pd.Series(np.nan, index=rows.index)
    return Track(
        time_s=to_seconds(rows[names["time"]].to_numpy(dtype=float), unit_of(trajectory, names["time"])),
        longitude_deg=rows[names["longitude"]].to_numpy(dtype=float),
        latitude_deg=rows[names["latitude"]].to_numpy(dtype=float),
        height_m=to_metres(rows[names["altitude"]].to_numpy(dtype=float), unit_of(trajectory, names["altitude"])),
        event=events.to_numpy(dtype=float),
    )


def _deck_name(result: Result) -> str:
    """The deck's file name without .deck (the documents' name)."""
    return Path(result.summary.get("deck", "trajectory")).stem


def _event_values(result: Result, event: float) -> dict[str, str]:
    """'NAME [unit]' -> value at the summary's event `event` (its first occurrence), TIME left out."""
    events = result.events
    rows = events[events["EVENT"] == event]
    if rows.empty:
        return {}
    row = rows.iloc[0]
    units = events.attrs.get("units", {})
    return {f"{n} [{units.get(n) or '-'}]": f"{row[n]:.10g}"
            for n in events.columns if n not in ("EVENT", "TIME") and pd.notna(row[n])}


def _default_path(result: Result, path: Path | str | None, suffix: str) -> Path:
    """`path`, else <OUTDIR>/trajectory<suffix>."""
    if path is not None:
        return Path(path)
    if result.outdir is None:
        raise ValueError("give the file to write (the Result has no output folder)")
    return result.outdir / f"trajectory{suffix}"


def kml_document(result: Result) -> ET.ElementTree:
    """The KML 2.2 document: a LineString of the trajectory and a Placemark per event."""
    points = track(result)
    ET.register_namespace("", KML_NAMESPACE)

    def element(parent: ET.Element, tag: str, text: str | None = None) -> ET.Element:
        """A KML element `tag` under `parent`, with `text`."""
        child = ET.SubElement(parent, f"{{{KML_NAMESPACE}}}{tag}")
        if text is not None:
            child.text = text
        return child

    kml = ET.Element(f"{{{KML_NAMESPACE}}}kml")
    document = element(kml, "Document")
    element(document, "name", _deck_name(result))
    element(document, "description", f"OpenPOST run: {result.status} ({result.summary.get('reason', '')})")
    line = element(document, "Placemark")
    element(line, "name", "trajectory")
    string = element(line, "LineString")
    element(string, "altitudeMode", "absolute")
    element(string, "coordinates", "\n".join(
        f"{lon:.10f},{lat:.10f},{h:.4f}" for lon, lat, h in zip(points.longitude_deg, points.latitude_deg, points.height_m)))
    for k in np.flatnonzero(~np.isnan(points.event)):
        event = float(points.event[k])
        mark = element(document, "Placemark")
        element(mark, "name", f"event {event:g}")
        values = _event_values(result, event)
        element(mark, "description", "\n".join([f"t = {points.time_s[k]:.6g} s"] + [f"{n} = {v}" for n, v in values.items()]))
        data = element(mark, "ExtendedData")
        for name, value in {"TIME [s]": f"{points.time_s[k]:.10g}", **values}.items():
            field = element(data, "Data")
            field.set("name", name)
            element(field, "value", value)
        point = element(mark, "Point")
        element(point, "altitudeMode", "absolute")
        element(point, "coordinates", f"{points.longitude_deg[k]:.10f},{points.latitude_deg[k]:.10f},{points.height_m[k]:.4f}")
    tree = ET.ElementTree(kml)
    ET.indent(tree)
    return tree


def write_kml(source: Result | Path | str, path: Path | str | None = None) -> Path:
    """Write the trajectory as KML 2.2 (default <OUTDIR>/trajectory.kml); returns the file."""
    result = as_result(source)
    target = _default_path(result, path, ".kml")
    kml_document(result).write(target, encoding="UTF-8", xml_declaration=True)
    return target


def czml_packets(result: Result, epoch: str = DEFAULT_EPOCH) -> list[dict]:
    """The CZML packets: the document (with its clock), the trajectory's path, a point per event.

    `epoch` (ISO 8601) is the calendar time of TIME = 0.
    """
    points = track(result)
    name = _deck_name(result)
    start, stop = float(points.time_s[0]), float(points.time_s[-1])
    samples = np.column_stack([points.time_s, points.longitude_deg, points.latitude_deg, points.height_m])
    interval = f"{_offset(epoch, start)}/{_offset(epoch, stop)}"
    packets: list[dict] = [
        {"id": "document", "name": name, "version": "1.0",
         "clock": {"interval": interval, "currentTime": _offset(epoch, start), "multiplier": 10, "range": "LOOP_STOP"}},
        {"id": "trajectory", "name": f"{name} trajectory", "availability": interval,
         "position": {"epoch": _offset(epoch, 0.0), "cartographicDegrees": samples.ravel().tolist()},
         "path": {"width": 2, "leadTime": 0, "trailTime": stop - start, "resolution": 1,
                  "material": {"solidColor": {"color": {"rgba": [255, 200, 0, 255]}}}},
         "point": {"pixelSize": 6, "color": {"rgba": [255, 255, 255, 255]}}},
    ]
    for count, k in enumerate(np.flatnonzero(~np.isnan(points.event)), start=1):
        event = float(points.event[k])
        values = _event_values(result, event)
        description = "".join(f"<tr><th>{html.escape(n)}</th><td>{html.escape(v)}</td></tr>" for n, v in values.items())
        packets.append({
            "id": f"event-{count}",
            "name": f"event {event:g}",
            "description": f"<p>t = {points.time_s[k]:.6g} s</p><table>{description}</table>",
            "position": {"cartographicDegrees": [float(points.longitude_deg[k]), float(points.latitude_deg[k]), float(points.height_m[k])]},
            "point": {"pixelSize": 8, "color": {"rgba": [220, 40, 40, 255]}},
            "label": {"text": f"event {event:g}", "font": "12px sans-serif", "pixelOffset": {"cartesian2": [8, -8]}},
        })
    return packets


def _offset(epoch: str, seconds: float) -> str:
    """The ISO 8601 UTC time `seconds` after `epoch` (itself ISO 8601)."""
    start = datetime.fromisoformat(epoch.replace("Z", "+00:00"))
    if start.tzinfo is None:
        start = start.replace(tzinfo=timezone.utc)
    return (start + timedelta(seconds=seconds)).astimezone(timezone.utc).strftime("%Y-%m-%dT%H:%M:%S.%fZ")


def write_czml(source: Result | Path | str, path: Path | str | None = None, epoch: str = DEFAULT_EPOCH) -> Path:
    """Write the trajectory as CZML (default <OUTDIR>/trajectory.czml); returns the file."""
    result = as_result(source)
    target = _default_path(result, path, ".czml")
    target.write_text(json.dumps(czml_packets(result, epoch)))
    return target
