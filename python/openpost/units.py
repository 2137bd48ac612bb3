"""Conversions of the deck's lengths and times to metres and seconds (the exports need SI)."""

from __future__ import annotations

import numpy as np

METRES_PER = {"m": 1.0, "km": 1000.0, "ft": 0.3048, "kft": 304.8, "mi": 1609.344, "nmi": 1852.0}
SECONDS_PER = {"s": 1.0, "min": 60.0, "h": 3600.0}


def _factor(table: dict[str, float], unit: str, what: str) -> float:
    """table[unit], or a ValueError naming the known units."""
    try:
        return table[unit]
    except KeyError:
        raise ValueError(f"unknown {what} unit '{unit}' (known: {', '.join(table)})") from None


def to_metres(values: np.ndarray | float, unit: str) -> np.ndarray | float:
    """`values` in the length unit `unit` (m, km, ft, kft, mi, nmi) as metres."""
    return values * _factor(METRES_PER, unit, "length")


def to_seconds(values: np.ndarray | float, unit: str) -> np.ndarray | float:
    """`values` in the time unit `unit` (s, min, h) as seconds."""
    return values * _factor(SECONDS_PER, unit, "time")
