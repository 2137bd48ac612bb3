"""One self-contained HTML page of a run: summary, events, interactive plotly plots, search, Monte Carlo.

The page embeds plotly.js once (in the head) and needs no server: open it from file://. Every text
that comes from the output files is HTML-escaped; the figures' JSON has no '<', '>' or '&' (\\u escapes).
"""

from __future__ import annotations

import html
import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import plotly.graph_objects as go
import plotly.io
import plotly.offline

from .columns import LATITUDE, LONGITUDE, cost_column, event_rows, label, present, unwrapped_longitude
from .ellipse import CONTAINED_FRACTION, SIGMA_SCALE, error_ellipse
from .result import Result, as_result
from .samples import done_samples, geographic_pair, output_names, range_pair

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; font-size: 0.85em; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }
th { background: #f2f2f2; } td.text, th.text { text-align: left; }
.plots { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 0.5em; }
.plot { height: 360px; }
.scroll { overflow-x: auto; }
"""
SCRIPT_SAFE = str.maketrans({"<": "\\u003c", ">": "\\u003e", "&": "\\u0026"})  # JSON inside <script>: no tags
FIGURE_LAYOUT = {"template": "plotly_white", "margin": {"l": 60, "r": 20, "t": 40, "b": 50}}


class Page:
    """The HTML of the report, section by section; each plot is a div drawn by its own script."""

    def __init__(self) -> None:
        """An empty page."""
        self.parts: list[str] = []
        self.plot_count = 0

    def heading(self, text: str) -> None:
        """A section heading."""
        self.parts.append(f"<h2>{html.escape(text)}</h2>")

    def paragraph(self, text: str) -> None:
        """A paragraph of text."""
        self.parts.append(f"<p>{html.escape(text)}</p>")

    def table(self, header: list[str], rows: list[list[object]]) -> None:
        """A table; numbers to 8 significant digits, texts escaped and left-aligned."""

        def cell(tag: str, value: object) -> str:
            """A table cell: a number right-aligned, a text escaped."""
            if isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool):
                return f"<{tag}>{'' if pd.isna(value) else format(value, '.8g')}</{tag}>"
            return f'<{tag} class="text">{html.escape(str(value))}</{tag}>'

        head = "".join(cell("th", h) for h in header)
        body = "".join("<tr>" + "".join(cell("td", v) for v in row) + "</tr>" for row in rows)
        self.parts.append(f'<div class="scroll"><table><tr>{head}</tr>{body}</table></div>')

    def fields(self, rows: list[tuple[str, object]]) -> None:
        """A two-column table of named values."""
        body = "".join(f'<tr><th class="text">{html.escape(name)}</th><td class="text">{html.escape(str(value))}</td></tr>'
                       for name, value in rows)
        self.parts.append(f"<table>{body}</table>")

    def plots(self, figures: list[go.Figure]) -> None:
        """A grid of plotly figures."""
        divs = []
        for figure in figures:
            self.plot_count += 1
            div_id = f"plot-{self.plot_count}"
            figure.update_layout(**FIGURE_LAYOUT)
            spec = plotly.io.to_json(figure).translate(SCRIPT_SAFE)
            divs.append(f'<div id="{div_id}" class="plot"></div>'
                        f'<script>(function(f){{Plotly.newPlot("{div_id}", f.data, f.layout, {{responsive: true}});}})({spec});</script>')
        self.parts.append(f'<div class="plots">{"".join(divs)}</div>')

    def document(self, title: str) -> str:
        """The whole HTML document, plotly.js in its head."""
        return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
                f"<style>{STYLE}</style><script>{plotly.offline.get_plotlyjs()}</script></head>"
                f"<body><h1>{html.escape(title)}</h1>{''.join(self.parts)}</body></html>\n")


def time_figure(trajectory: pd.DataFrame, name: str) -> go.Figure:
    """`name` against TIME with a dotted line at each event."""
    figure = go.Figure(go.Scatter(x=trajectory["TIME"], y=trajectory[name], mode="lines", name=name))
    for _, row in event_rows(trajectory).iterrows():
        figure.add_vline(x=row["TIME"], line={"dash": "dot", "width": 1, "color": "gray"},
                         annotation_text=f"{row['EVENT']:g}", annotation_font_size=9)
    figure.update_layout(title=name, xaxis_title=label(trajectory, "TIME"), yaxis_title=label(trajectory, name),
                         showlegend=False)
    return figure


def ground_track_figure(trajectory: pd.DataFrame, lat: str, lon: str) -> go.Figure:
    """Latitude against (unwrapped) longitude, events marked, shape locally true."""
    track = trajectory.dropna(subset=[lat, lon])
    longitude = unwrapped_longitude(track[lon])
    at_event = track["EVENT"].notna().to_numpy() if "EVENT" in track.columns else np.zeros(len(track), bool)
    events = track[at_event]
    figure = go.Figure([
        go.Scatter(x=longitude, y=track[lat], mode="lines", name="track"),
        go.Scatter(x=longitude[at_event], y=events[lat], mode="markers+text", name="events",
                   text=[f"event {e:g}" for e in events.get("EVENT", [])], textposition="top right"),
    ])
    ratio = 1.0 / math.cos(math.radians(float(np.clip(track[lat].mean(), -80.0, 80.0))))
    figure.update_layout(title="ground track", xaxis_title=label(trajectory, lon), yaxis_title=label(trajectory, lat),
                         yaxis={"scaleanchor": "x", "scaleratio": ratio})
    return figure


def add_trajectory(page: Page, result: Result) -> None:
    """A plot of each printed variable against time, and the ground track."""
    trajectory = result.trajectory
    if trajectory is None or "TIME" not in trajectory.columns:
        return
    page.heading("Trajectory")
    names = [n for n in present(trajectory, list(trajectory.columns)) if n not in ("TIME", "EVENT")]
    page.paragraph(f"{len(trajectory)} printed rows, {len(names)} variables against time; events as dotted lines.")
    figures = [time_figure(trajectory, n) for n in names]
    lat, lon = present(trajectory, LATITUDE), present(trajectory, LONGITUDE)
    if lat and lon:
        figures.append(ground_track_figure(trajectory, lat[0], lon[0]))
    page.plots(figures)


def add_summary(page: Page, result: Result) -> None:
    """Status, reason, deck, units (overrides, clamped lookups)."""
    summary = result.summary
    rows = [("status", result.status), ("reason", summary.get("reason", "")), ("deck", summary.get("deck", "")),
            ("units", summary.get("units", ""))]
    if summary.get("overrides"):
        rows.append(("overrides", ", ".join(summary["overrides"])))
    if summary.get("clamped_lookups"):
        rows.append(("clamped table lookups", json.dumps(summary["clamped_lookups"])))
    page.heading("Summary")
    page.fields(rows)


def add_events(page: Page, result: Result) -> None:
    """The values at each event, as summary.json gives them."""
    events = result.events
    if events.empty:
        return
    page.heading("Events")
    units = events.attrs.get("units", {})
    header = [f"{n} [{units[n]}]" if units.get(n) else n for n in events.columns]
    page.table(header, events.to_numpy(dtype=object).tolist())


def add_search(page: Page, result: Result) -> None:
    """The search's outcome, constraints, and its iterations plotted."""
    search, iterations = result.summary.get("search"), result.iterations
    if search is None and iterations is None:
        return
    page.heading("Search")
    if search:
        cost = search.get("cost", {})
        page.fields([("method", search.get("method", "")), ("converged", search.get("converged", "")),
                     ("iterations", search.get("iterations", "")), ("trajectories flown", search.get("trajectories_flown", "")),
                     ("cost", f"{cost.get('variable', '')} = {cost.get('value', '')}")])
        constraints = search.get("constraints", [])
        if constraints:
            page.table(["constraint", "event", "type", "value", "target", "error"],
                       [[c.get("variable", ""), c.get("event", ""), c.get("type", ""), c.get("value", ""),
                         c.get("target", ""), c.get("error", "")] for c in constraints])
    if iterations is None or "ITERATION" not in iterations.columns:
        return
    figures = []
    cost = cost_column(iterations, result.summary)
    for name, log in dict.fromkeys([(cost, False), ("COST", False), ("CONSTRAINT_ERROR", True)]):
        values = iterations[name] if name in iterations.columns else pd.Series(dtype=float)
        if log:
            values = values.where(values > 0)
        if values.notna().any():
            figure = go.Figure(go.Scatter(x=iterations["ITERATION"], y=values, mode="lines+markers", name=name))
            figure.update_layout(title=name, xaxis_title=label(iterations, "ITERATION"),
                                 yaxis_title=label(iterations, name), yaxis_type="log" if log else "linear",
                                 showlegend=False)
            figures.append(figure)
    page.plots(figures)


def histogram_figure(samples: pd.DataFrame, name: str) -> go.Figure:
    """The histogram of one Monte Carlo output, its mean and +-3 sigma marked."""
    values = samples[name].dropna()
    figure = go.Figure(go.Histogram(x=values, name=name))
    mean, sigma = values.mean(), values.std(ddof=1)
    for x, dash in ((mean, "solid"), (mean - SIGMA_SCALE * sigma, "dash"), (mean + SIGMA_SCALE * sigma, "dash")):
        figure.add_vline(x=x, line={"dash": dash, "width": 1, "color": "firebrick"})
    figure.update_layout(title=name, xaxis_title=label(samples, name), yaxis_title="samples", showlegend=False)
    return figure


def footprint_figure(samples: pd.DataFrame, x: str, y: str, geographic: bool) -> go.Figure:
    """The samples' (x, y) points with their 3-sigma ellipse."""
    ellipse = error_ellipse(samples[x], samples[y])
    ex, ey = ellipse.outline()
    figure = go.Figure([
        go.Scatter(x=samples[x], y=samples[y], mode="markers", marker={"size": 4}, name=f"{len(samples)} samples"),
        go.Scatter(x=ex, y=ey, mode="lines", name=f"{SIGMA_SCALE:g}σ ellipse ({100 * CONTAINED_FRACTION:.1f} %)"),
    ])
    ratio = 1.0 / math.cos(math.radians(ellipse.center[1])) if geographic else 1.0
    figure.update_layout(title=f"footprint {x}, {y}", xaxis_title=label(samples, x), yaxis_title=label(samples, y),
                         yaxis={"scaleanchor": "x", "scaleratio": ratio})
    return figure


def add_monte_carlo(page: Page, result: Result) -> None:
    """Sample counts, statistics and ellipse tables, histograms and footprints."""
    if result.samples is None:
        return
    statistics = result.statistics or {}
    samples = done_samples(result)
    page.heading("Monte Carlo")
    counts = statistics.get("status", {})
    page.paragraph(f"{statistics.get('samples', len(result.samples))} samples: "
                   + ", ".join(f"{n} {status}" for status, n in counts.items()))
    outputs = statistics.get("outputs", {})
    if outputs:
        percentiles = list(next(iter(outputs.values())).get("percentiles", {}))
        page.table(["output", "n", "mean", "sigma", "min", "(sample)", "max", "(sample)"] + [f"P{p}" for p in percentiles],
                   [[name, s["n"], s["mean"], s["sigma"], s["min"]["value"], s["min"]["sample"], s["max"]["value"],
                     s["max"]["sample"]] + [s["percentiles"].get(p, math.nan) for p in percentiles]
                    for name, s in outputs.items()])
    ellipses = statistics.get("ellipses_3sigma", [])
    if ellipses:
        keys = [k for k in ellipses[0] if k not in ("latitude", "longitude", "center[deg]")]
        page.table(["latitude", "longitude", "centre [deg]"] + keys,
                   [[e["latitude"], e["longitude"], ", ".join(f"{c:.8g}" for c in e["center[deg]"])] + [e[k] for k in keys]
                    for e in ellipses])
    figures = [histogram_figure(samples, n) for n in output_names(result)]
    for pair, geographic in ((geographic_pair(samples), True), (range_pair(samples), False)):
        if pair is not None and samples[list(pair)].dropna().shape[0] >= 3:
            figures.append(footprint_figure(samples, *pair, geographic))
    page.plots(figures)


def report_html(source: Result | Path | str) -> str:
    """The report page of a run as one HTML string."""
    result = as_result(source)
    page = Page()
    add_summary(page, result)
    add_events(page, result)
    add_trajectory(page, result)
    add_search(page, result)
    add_monte_carlo(page, result)
    deck = Path(result.summary.get("deck", "")).stem or (result.outdir.name if result.outdir else "run")
    return page.document(f"OpenPOST: {deck}")


def write_report(source: Result | Path | str, path: Path | str | None = None) -> Path:
    """Write the report page (default <OUTDIR>/report.html); returns the file."""
    result = as_result(source)
    if path is None:
        if result.outdir is None:
            raise ValueError("write_report: give the file to write (the Result has no output folder)")
        path = result.outdir / "report.html"
    target = Path(path)
    target.write_text(report_html(result), encoding="utf-8")
    return target
