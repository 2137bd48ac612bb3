"""The outputs of one `openpost run` as pandas tables: `load(outdir)` reads an output folder.

A CSV header cell is `NAME[unit]` (`MACH`, `ITERATION`: no unit). The tables' columns are the names
alone; `df.attrs['units']` maps each name to its unit ('' when it has none) and
`df.attrs['unit_system']` is the deck's ENGLISH or METRIC, so the values stay in the deck's units.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

TRAJECTORY_FILE = "trajectory.csv"
SUMMARY_FILE = "summary.json"
ITERATIONS_FILE = "iterations.csv"
SAMPLES_FILE = "samples.csv"
STATISTICS_FILE = "statistics.json"


class NotAnOutputFolder(FileNotFoundError):
    """The folder does not exist or holds none of the files `openpost run` writes."""


def split_header(text: str) -> tuple[str, str]:
    """`'ALTITO[ft]'` -> `('ALTITO', 'ft')`, `'MACH'` -> `('MACH', '')`, `'GCLAT@9[deg]'` -> `('GCLAT@9', 'deg')`."""
    text = text.strip()
    if text.endswith("]") and "[" in text:
        name, _, unit = text[:-1].rpartition("[")
        return name, unit
    return text, ""


def _with_units(frame: pd.DataFrame, units: dict[str, str], unit_system: str | None) -> pd.DataFrame:
    """`frame` with its units and unit system in attrs."""
    frame.attrs["units"] = units
    frame.attrs["unit_system"] = unit_system
    return frame


def frame_from_columns(headers: list[str], data: np.ndarray, unit_system: str | None = None) -> pd.DataFrame:
    """A table of the float rows `data` (one column per header `NAME[unit]`), viewing `data` without a copy."""
    names, units = zip(*(split_header(h) for h in headers)) if headers else ((), ())
    frame = pd.DataFrame(data, columns=list(names), copy=False)
    return _with_units(frame, dict(zip(names, units)), unit_system)


def read_table(path: Path, unit_system: str | None = None) -> pd.DataFrame:
    """A CSV file of `openpost run` with the unit stripped from each column name (into attrs)."""
    frame = pd.read_csv(path, float_precision="round_trip")  # the default parser can be 1 ulp off
    names, units = zip(*(split_header(h) for h in frame.columns))
    frame.columns = list(names)
    return _with_units(frame, dict(zip(names, units)), unit_system)


def events_frame(summary: dict) -> pd.DataFrame:
    """The summary's events as a table: columns EVENT, TIME, then the values printed at each event."""
    units: dict[str, str] = {"EVENT": "", "TIME": "s"}
    rows: list[dict[str, float]] = []
    for event in summary.get("events", []):
        row = {"EVENT": event["event"], "TIME": event["time[s]"]}
        for header, value in event.get("values", {}).items():
            name, unit = split_header(header)
            if name == "TIME" and unit == "s":
                continue  # the same as time[s]
            row[name] = value
            units.setdefault(name, unit)
        rows.append(row)
    frame = pd.DataFrame(rows, columns=list(units))
    return _with_units(frame, units, summary.get("units"))


@dataclass
class Result:
    """What one run wrote: its summary and whichever tables it produced (None when absent)."""

    status: str
    summary: dict
    trajectory: pd.DataFrame | None
    events: pd.DataFrame
    iterations: pd.DataFrame | None = None
    samples: pd.DataFrame | None = None
    statistics: dict | None = None
    outdir: Path | None = None

    @classmethod
    def from_parts(
        cls,
        summary: dict,
        trajectory: pd.DataFrame | None = None,
        iterations: pd.DataFrame | None = None,
        samples: pd.DataFrame | None = None,
        statistics: dict | None = None,
        outdir: Path | str | None = None,
    ) -> Result:
        """A Result whose status and events come from `summary` (as summary.json holds them)."""
        return cls(
            status=summary.get("status", "unknown"),
            summary=summary,
            trajectory=trajectory,
            events=events_frame(summary),
            iterations=iterations,
            samples=samples,
            statistics=statistics,
            outdir=Path(outdir) if outdir is not None else None,
        )

    @property
    def unit_system(self) -> str | None:
        """ENGLISH or METRIC, as the deck chose."""
        return self.summary.get("units")


def load(outdir: Path | str) -> Result:
    """Read the output folder of `openpost run` (trajectory, summary, search iterations, Monte Carlo samples)."""
    folder = Path(outdir)
    if not folder.is_dir():
        raise NotAnOutputFolder(f"{folder}: no such folder")
    known = (TRAJECTORY_FILE, SUMMARY_FILE, ITERATIONS_FILE, SAMPLES_FILE, STATISTICS_FILE)
    if not any((folder / name).is_file() for name in known):
        raise NotAnOutputFolder(f"{folder}: not an output folder of `openpost run` (none of {', '.join(known)})")

    def json_file(name: str) -> dict | None:
        """The JSON file `name` of the folder, None when absent."""
        path = folder / name
        return json.loads(path.read_text()) if path.is_file() else None

    def table(name: str, unit_system: str | None) -> pd.DataFrame | None:
        """The CSV file `name` of the folder as a table, None when absent."""
        path = folder / name
        return read_table(path, unit_system) if path.is_file() else None

    summary = json_file(SUMMARY_FILE) or {}
    unit_system = summary.get("units")
    return Result.from_parts(
        summary,
        trajectory=table(TRAJECTORY_FILE, unit_system),
        iterations=table(ITERATIONS_FILE, unit_system),
        samples=table(SAMPLES_FILE, unit_system),
        statistics=json_file(STATISTICS_FILE),
        outdir=folder,
    )


def as_result(source: Result | Path | str) -> Result:
    """`source` itself when it is a Result, else the output folder it names, loaded."""
    return source if isinstance(source, Result) else load(source)
