"""Which printed variable stands for latitude, longitude, altitude, speed..., and how to label it."""

from __future__ import annotations

import numpy as np
import pandas as pd

LATITUDE = ("GDLAT", "GCLAT")
LONGITUDE = ("LONG",)
ALTITUDE = ("ALTITO",)
SPEED = ("VELR", "VELI", "VELA")


class MissingVariables(LookupError):
    """The run did not print the variables a figure or an export needs."""


def present(frame: pd.DataFrame | None, names: tuple[str, ...] | list[str]) -> list[str]:
    """The names among `names` that are columns of `frame` and hold at least one number, in that order."""
    if frame is None:
        return []
    return [n for n in names if n in frame.columns and frame[n].notna().any()]


def require(frame: pd.DataFrame | None, wanted: dict[str, tuple[str, ...]]) -> dict[str, str]:
    """For each role ('latitude': ('GDLAT', 'GCLAT'), ...) the first of its names that `frame` holds;
    MissingVariables naming every role not printed and what to add to PRNT otherwise."""
    found = {role: present(frame, names) for role, names in wanted.items()}
    absent = [f"{role} ({' or '.join(wanted[role])})" for role, names in found.items() if not names]
    if absent:
        raise MissingVariables(f"no {', no '.join(absent)}: add {'it' if len(absent) == 1 else 'them'} to the deck's PRNT list")
    return {role: names[0] for role, names in found.items()}


def pick(frame: pd.DataFrame | None, names: tuple[str, ...], what: str) -> str:
    """The first of `names` that `frame` holds; MissingVariables saying which to print otherwise."""
    return require(frame, {what: names})[what]


def unit_of(frame: pd.DataFrame, name: str) -> str:
    """The unit of column `name` ('' when dimensionless)."""
    return frame.attrs.get("units", {}).get(name, "")


def label(frame: pd.DataFrame, name: str) -> str:
    """An axis label with its unit: 'ALTITO [ft]', 'MACH [-]'."""
    return f"{name} [{unit_of(frame, name) or '-'}]"


def event_rows(trajectory: pd.DataFrame) -> pd.DataFrame:
    """The trajectory's rows at events (where the EVENT column holds the event number)."""
    return trajectory[trajectory["EVENT"].notna()] if "EVENT" in trajectory.columns else trajectory.iloc[0:0]


def unwrapped_longitude(longitude: pd.Series) -> np.ndarray:
    """Longitudes in degrees made continuous across +-180 (a track that goes round stays one line)."""
    return np.degrees(np.unwrap(np.radians(longitude.to_numpy(dtype=float))))


def cost_column(iterations: pd.DataFrame, summary: dict) -> str:
    """The column of iterations.csv to show as the cost: the cost variable in deck units (`GCLAT@9`)
    when the search has one, else COST (the weighted, scaled P the method minimizes)."""
    variable = summary.get("search", {}).get("cost", {}).get("variable")
    if variable:
        name = variable.partition("[")[0]
        for column in iterations.columns:
            if column.partition("@")[0] == name:
                return column
    return "COST"
