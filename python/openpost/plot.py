"""The standard figures of a run, drawn with matplotlib (Agg canvas, no pyplot state).

Each figure function takes a Result or an output folder and returns a matplotlib Figure; it raises
MissingVariables when the run printed none of the variables it shows. `write_all` writes every
figure the run can give as PNG and SVG. Values stay in the deck's units; every axis says its unit.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .columns import (ALTITUDE, LATITUDE, LONGITUDE, SPEED, MissingVariables, cost_column, event_rows, label, pick, present,
                      require, unit_of, unwrapped_longitude)
from .ellipse import CONTAINED_FRACTION, SIGMA_SCALE, error_ellipse
from .result import Result, as_result
from .samples import done_samples, geographic_pair, output_names, range_pair

Source = Result | Path | str
EVENT_STYLE = {"color": "0.45", "linestyle": ":", "linewidth": 0.9}


def new_figure(width: float = 7.0, height: float = 4.2) -> Figure:
    """A figure with its own Agg canvas (so that it can be saved without pyplot)."""
    figure = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def _trajectory(result: Result) -> pd.DataFrame:
    """The trajectory table; MissingVariables when the run wrote none."""
    if result.trajectory is None:
        raise MissingVariables("no trajectory.csv (a Monte Carlo run writes samples instead)")
    return result.trajectory


def _title(result: Result, what: str) -> str:
    """"<deck>: <what>", the figure's title."""
    deck = Path(result.summary.get("deck", "")).stem
    return f"{deck}: {what}" if deck else what


def mark_events(ax: Axes, trajectory: pd.DataFrame) -> None:
    """A dotted vertical line at each event's time, labelled with the event number at the top."""
    for _, row in event_rows(trajectory).iterrows():
        ax.axvline(row["TIME"], **EVENT_STYLE)
        ax.annotate(f"{row['EVENT']:g}", (row["TIME"], 1.0), xycoords=("data", "axes fraction"),
                    xytext=(2, -2), textcoords="offset points", va="top", fontsize=7, color="0.35")


def time_history(source: Source, names: tuple[str, ...], what: str) -> Figure:
    """The variables `names` the run printed (those with the first one's unit) against TIME, events marked."""
    result = as_result(source)
    trajectory = _trajectory(result)
    pick(trajectory, ("TIME",), "time")
    first = pick(trajectory, names, what)
    shown = [n for n in present(trajectory, names) if unit_of(trajectory, n) == unit_of(trajectory, first)]
    figure = new_figure()
    ax = figure.add_subplot()
    for name in shown:
        ax.plot(trajectory["TIME"], trajectory[name], label=name)
    mark_events(ax, trajectory)
    ax.set_xlabel(label(trajectory, "TIME"))
    ax.set_ylabel(f"{', '.join(shown)} [{unit_of(trajectory, first) or '-'}]")
    if len(shown) > 1:
        ax.legend()
    ax.grid(True, alpha=0.3)
    ax.set_title(_title(result, what))
    return figure


def altitude(source: Source) -> Figure:
    """Altitude against time."""
    return time_history(source, ALTITUDE, "altitude")


def speed(source: Source) -> Figure:
    """Earth-relative, inertial and air speed (those printed) against time."""
    return time_history(source, SPEED, "speed")


def flight_path_angle(source: Source) -> Figure:
    """Relative, inertial and air-relative flight-path angles against time."""
    return time_history(source, ("GAMMAR", "GAMMAI", "GAMMAA"), "flight-path angle")


def dynamic_pressure(source: Source) -> Figure:
    """Dynamic pressure against time."""
    return time_history(source, ("DYNP",), "dynamic pressure")


def mach(source: Source) -> Figure:
    """Mach number against time."""
    return time_history(source, ("MACH",), "Mach number")


def acceleration(source: Source) -> Figure:
    """The sensed acceleration (magnitude ASM, body components AXB, AYB, AZB) against time."""
    return time_history(source, ("ASM", "AXB", "AYB", "AZB"), "sensed acceleration")


def heat_rate(source: Source) -> Figure:
    """Heat rate against time."""
    return time_history(source, ("HEATRT", "HTURB"), "heat rate")


def altitude_speed(source: Source) -> Figure:
    """Altitude against speed (the entry corridor view), events marked."""
    result = as_result(source)
    trajectory = _trajectory(result)
    alt, vel = require(trajectory, {"altitude": ALTITUDE, "speed": SPEED}).values()
    figure = new_figure()
    ax = figure.add_subplot()
    ax.plot(trajectory[vel], trajectory[alt])
    events = event_rows(trajectory)
    ax.plot(events[vel], events[alt], "o", color="C3", markersize=4, label="events")
    for _, row in events.iterrows():
        ax.annotate(f"{row['EVENT']:g}", (row[vel], row[alt]), xytext=(3, 3), textcoords="offset points", fontsize=7)
    ax.set_xlabel(label(trajectory, vel))
    ax.set_ylabel(label(trajectory, alt))
    ax.grid(True, alpha=0.3)
    ax.set_title(_title(result, "altitude against speed"))
    return figure


def ground_track(source: Source) -> Figure:
    """The ground track on a longitude-latitude map, events marked and labelled."""
    result = as_result(source)
    trajectory = _trajectory(result)
    lat, lon = require(trajectory, {"latitude": LATITUDE, "longitude": LONGITUDE}).values()
    track = trajectory.dropna(subset=[lat, lon])
    longitude = unwrapped_longitude(track[lon])
    at_event = track["EVENT"].notna().to_numpy() if "EVENT" in track.columns else np.zeros(len(track), bool)
    events = track[at_event]
    figure = new_figure(7.0, 5.0)
    ax = figure.add_subplot()
    ax.plot(longitude, track[lat], label="track")
    ax.plot(longitude[at_event], events[lat], "o", color="C3", markersize=5, label="events")
    for x, y, event in zip(longitude[at_event], events[lat], events.get("EVENT", [])):
        ax.annotate(f"event {event:g}", (x, y), xytext=(4, 4), textcoords="offset points", fontsize=8)
    mean_lat = float(np.clip(track[lat].mean(), -80.0, 80.0))
    ax.set_aspect(1.0 / math.cos(math.radians(mean_lat)), adjustable="datalim")  # locally true shape
    ax.set_xlabel(label(trajectory, lon))
    ax.set_ylabel(label(trajectory, lat))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title(_title(result, "ground track"))
    return figure


def search_convergence(source: Source) -> Figure:
    """A search's cost (its variable in deck units, else the weighted COST) and constraint error (log scale)."""
    result = as_result(source)
    iterations = result.iterations
    if iterations is None or "COST" not in iterations.columns:
        raise MissingVariables("no iterations.csv (not a search)")
    errors = iterations["CONSTRAINT_ERROR"] if "CONSTRAINT_ERROR" in iterations.columns else pd.Series(dtype=float)
    with_errors = bool((errors > 0).any())
    figure = new_figure(7.0, 5.6 if with_errors else 3.6)
    axes = figure.subplots(2 if with_errors else 1, 1, sharex=True, squeeze=False)[:, 0]
    cost = cost_column(iterations, result.summary)
    axes[0].plot(iterations["ITERATION"], iterations[cost], "o-", markersize=3)
    axes[0].set_ylabel(label(iterations, cost))
    if with_errors:
        axes[1].semilogy(iterations["ITERATION"], errors.where(errors > 0), "o-", markersize=3, color="C1")
        axes[1].set_ylabel(label(iterations, "CONSTRAINT_ERROR"))
    axes[-1].set_xlabel(label(iterations, "ITERATION"))
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_title(_title(result, f"{result.summary.get('search', {}).get('method', 'search')} convergence"))
    return figure


def histograms(source: Source) -> Figure:
    """A histogram of each Monte Carlo output over the samples done, with the mean and +-3 sigma."""
    result = as_result(source)
    samples = done_samples(result)
    outputs = output_names(result)
    if not outputs:
        raise MissingVariables("no Monte Carlo outputs in samples.csv")
    columns = min(3, len(outputs))
    rows = math.ceil(len(outputs) / columns)
    figure = new_figure(3.3 * columns, 2.7 * rows)
    axes = figure.subplots(rows, columns, squeeze=False).ravel()
    for ax, name in zip(axes, outputs):
        values = samples[name].dropna()
        ax.hist(values, bins="auto", color="C0", alpha=0.8)
        mean, sigma = values.mean(), values.std(ddof=1)
        ax.axvline(mean, color="k", linewidth=1.0)
        for k in (-SIGMA_SCALE, SIGMA_SCALE):
            ax.axvline(mean + k * sigma, color="C3", linestyle="--", linewidth=0.9)
        ax.set_xlabel(label(samples, name))
        ax.set_ylabel("samples")
        ax.tick_params(axis="x", labelsize=7)
    for ax in axes[len(outputs):]:
        ax.set_visible(False)
    figure.suptitle(_title(result, f"{len(samples)} samples: mean (black) and ±3σ (red)"))
    return figure


def _footprint(result: Result, x: str, y: str, what: str, geographic: bool) -> Figure:
    """The samples' points (x, y) with their 3-sigma ellipse and mean."""
    samples = done_samples(result)
    ellipse = error_ellipse(samples[x], samples[y])
    figure = new_figure(6.4, 5.4)
    ax = figure.add_subplot()
    ax.plot(samples[x], samples[y], ".", markersize=3, alpha=0.6, label=f"{len(samples)} samples")
    ax.plot(*ellipse.outline(), color="C3",
            label=f"{SIGMA_SCALE:g}σ ellipse ({100 * CONTAINED_FRACTION:.1f} % of a 2-D Gaussian)")
    ax.plot(*ellipse.center, "+", color="C3", markersize=10, label="mean")
    if geographic:
        ax.set_aspect(1.0 / math.cos(math.radians(ellipse.center[1])), adjustable="datalim")
    else:
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(label(samples, x))
    ax.set_ylabel(label(samples, y))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(_title(result, what))
    return figure


def footprint(source: Source) -> Figure:
    """The Monte Carlo impact points in longitude and latitude, with their 3-sigma ellipse."""
    result = as_result(source)
    pair = geographic_pair(done_samples(result))
    if pair is None:
        raise MissingVariables("no footprint: add a latitude (GDLAT or GCLAT) and LONG at the same event to MCVR")
    return _footprint(result, *pair, "impact footprint", geographic=True)


def footprint_range(source: Source) -> Figure:
    """The Monte Carlo impact points in downrange and crossrange, with their 3-sigma ellipse."""
    result = as_result(source)
    pair = range_pair(done_samples(result))
    if pair is None:
        raise MissingVariables("no range footprint: add DWNRNG and CRSRNG at the same event to MCVR")
    return _footprint(result, *pair, "impact footprint, downrange and crossrange", geographic=False)


FIGURES: dict[str, Callable[[Source], Figure]] = {
    "altitude": altitude,
    "speed": speed,
    "flight_path_angle": flight_path_angle,
    "dynamic_pressure": dynamic_pressure,
    "mach": mach,
    "acceleration": acceleration,
    "heat_rate": heat_rate,
    "altitude_speed": altitude_speed,
    "ground_track": ground_track,
    "search_convergence": search_convergence,
    "histograms": histograms,
    "footprint": footprint,
    "footprint_range": footprint_range,
}


def figures(source: Source, names: list[str] | None = None) -> dict[str, Figure]:
    """Each figure of FIGURES (or of `names`) that the run's printed variables allow."""
    result = as_result(source)
    drawn: dict[str, Figure] = {}
    for name in names or list(FIGURES):
        try:
            drawn[name] = FIGURES[name](result)
        except MissingVariables:
            continue  # the run did not print what this figure shows
    return drawn


TRAJECTORY_FIGURES = ("altitude", "speed", "flight_path_angle", "dynamic_pressure", "mach", "acceleration", "heat_rate",
                      "altitude_speed", "ground_track")


def trajectory(source: Source) -> dict[str, Figure]:
    """The trajectory's figures (time histories, altitude against speed, ground track) its prints allow."""
    return figures(source, list(TRAJECTORY_FIGURES))


def write_all(source: Source, outdir: Path | str | None = None, names: list[str] | None = None,
              formats: tuple[str, ...] = ("png", "svg"), dpi: int = 100) -> list[Path]:
    """Write every figure the run allows as NAME.png and NAME.svg into `outdir` (default <OUTDIR>/plots)."""
    result = as_result(source)
    if outdir is None:
        if result.outdir is None:
            raise ValueError("write_all: give outdir (the Result has no output folder)")
        outdir = result.outdir / "plots"
    drawn = figures(result, names)
    if not drawn:
        where = result.outdir or "the result"
        raise MissingVariables(f"{where}: nothing to plot (no trajectory, search iterations or Monte Carlo samples)")
    folder = Path(outdir)
    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, figure in drawn.items():
        for extension in formats:
            path = folder / f"{name}.{extension}"
            figure.savefig(path, dpi=dpi)
            written.append(path)
    return written
