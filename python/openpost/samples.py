"""The Monte Carlo samples: those that count, the outputs, the footprint's coordinate pairs."""

from __future__ import annotations

import pandas as pd

from .columns import LATITUDE, LONGITUDE, MissingVariables, present
from .result import Result, split_header


def done_samples(result: Result) -> pd.DataFrame:
    """The samples that ended `done` (the ones statistics.json counts)."""
    if result.samples is None:
        raise MissingVariables("no samples.csv (not a Monte Carlo run)")
    samples = result.samples
    return samples[samples["STATUS"] == "done"] if "STATUS" in samples.columns else samples


def output_names(result: Result) -> list[str]:
    """The sample columns that are Monte Carlo outputs (NAME@EVENT), in statistics.json's order."""
    samples = done_samples(result)
    if result.statistics and "outputs" in result.statistics:
        names = [split_header(h)[0] for h in result.statistics["outputs"]]
    else:
        names = [c for c in samples.columns if "@" in c]
    return present(samples, names)


def same_event_pair(samples: pd.DataFrame, xs: tuple[str, ...], ys: tuple[str, ...]) -> tuple[str, str] | None:
    """The columns (X@E, Y@E), X in `xs` and Y in `ys`, recorded at the same event E (the latest)."""
    pairs = []
    for column in present(samples, list(samples.columns)):
        name, _, event = column.partition("@")
        if name not in ys:
            continue
        for x in present(samples, [f"{x}@{event}" for x in xs]):
            pairs.append((float(event), x, column))
    return max(pairs)[1:] if pairs else None


def geographic_pair(samples: pd.DataFrame) -> tuple[str, str] | None:
    """(LONG@E, latitude@E) of the samples, or None."""
    return same_event_pair(samples, LONGITUDE, LATITUDE)


def range_pair(samples: pd.DataFrame) -> tuple[str, str] | None:
    """(DWNRNG@E, CRSRNG@E) of the samples, or None."""
    return same_event_pair(samples, ("DWNRNG",), ("CRSRNG",))
