"""The matplotlib figures: the lines drawn equal the data, axes carry units, absent variables skip."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from openpost import plot
from openpost.columns import MissingVariables
from openpost.result import Result, frame_from_columns, load

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def data_lines(ax):
    """The axes' lines that are not event markers (vertical dotted lines)."""
    return [line for line in ax.get_lines() if line.get_linestyle() != ":"]


def test_altitude_of_an_english_run(entry_dir: Path) -> None:
    result = load(entry_dir)
    figure = plot.altitude(result)
    assert isinstance(figure, Figure)
    (ax,) = figure.axes
    assert ax.get_xlabel() == "TIME [s]" and ax.get_ylabel() == "ALTITO [ft]"
    (line,) = data_lines(ax)
    assert np.array_equal(line.get_ydata(), result.trajectory["ALTITO"].to_numpy())
    events = [line for line in ax.get_lines() if line.get_linestyle() == ":"]
    assert [line.get_xdata()[0] for line in events] == pytest.approx(result.events["TIME"].tolist())
    assert len(ax.get_lines()) == 1 + 2


def test_speed_draws_each_printed_speed(ascent_dir: Path) -> None:
    figure = plot.speed(ascent_dir)  # a folder path is enough
    (ax,) = figure.axes
    assert [line.get_label() for line in data_lines(ax)] == ["VELR", "VELI"]
    assert ax.get_ylabel() == "VELR, VELI [m/s]"
    assert len(ax.get_lines()) == 2 + 7  # 7 events


@pytest.mark.parametrize("function, label", [
    (plot.flight_path_angle, "GAMMAR [deg]"), (plot.dynamic_pressure, "DYNP [lbf/ft^2]"),
    (plot.mach, "MACH [-]"), (plot.heat_rate, "HEATRT [BTU/ft^2/s]"),
])
def test_time_histories(entry_dir: Path, function, label: str) -> None:
    (ax,) = function(entry_dir).axes
    assert ax.get_ylabel() == label and len(data_lines(ax)) == 1


def test_acceleration_not_printed(entry_dir: Path) -> None:
    with pytest.raises(MissingVariables, match=r"no sensed acceleration \(ASM or AXB or AYB or AZB\): add it to the deck's PRNT list"):
        plot.acceleration(entry_dir)


def test_altitude_against_speed(entry_dir: Path) -> None:
    result = load(entry_dir)
    (ax,) = plot.altitude_speed(result).axes
    track, events = ax.get_lines()
    assert np.array_equal(track.get_xdata(), result.trajectory["VELR"].to_numpy())
    assert len(events.get_xdata()) == 2
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("VELR [ft/s]", "ALTITO [ft]")


def test_ground_track(search_dir: Path) -> None:
    result = load(search_dir)
    (ax,) = plot.ground_track(result).axes
    track, events = ax.get_lines()
    assert np.array_equal(track.get_ydata(), result.trajectory["GCLAT"].to_numpy())
    assert np.asarray(events.get_xdata()) == pytest.approx(result.events["LONG"].to_numpy(), rel=1e-12)
    assert [t.get_text() for t in ax.texts] == [f"event {n}" for n in range(1, 10)]
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("LONG [deg]", "GCLAT [deg]")


def test_ground_track_needs_latitude(ascent_dir: Path) -> None:
    with pytest.raises(MissingVariables, match="no latitude"):
        plot.ground_track(ascent_dir)


def test_search_convergence(search_dir: Path) -> None:
    result = load(search_dir)
    cost_ax, error_ax = plot.search_convergence(result).axes
    (cost,) = cost_ax.get_lines()  # the cost variable, GCLAT at event 9, in deg
    assert np.array_equal(cost.get_ydata(), result.iterations["GCLAT@9"].to_numpy())
    assert cost_ax.get_ylabel() == "GCLAT@9 [deg]"
    assert error_ax.get_yscale() == "log" and cost_ax.get_yscale() == "linear"
    assert len(error_ax.get_lines()[0].get_xdata()) == len(result.iterations) == 141
    assert error_ax.get_xlabel() == "ITERATION [-]"


def test_histograms(monte_dir: Path) -> None:
    figure = plot.histograms(monte_dir)
    shown = [ax for ax in figure.axes if ax.get_visible()]
    assert [ax.get_xlabel() for ax in shown] == ["GDLAT@2 [deg]", "LONG@2 [deg]", "DWNRNG@2 [m]", "CRSRNG@2 [m]", "TIME@2 [s]"]
    for ax in shown:
        assert sum(patch.get_height() for patch in ax.patches) == 50  # every sample in a bin
        assert len(ax.get_lines()) == 3  # mean and +-3 sigma


def test_footprints(monte_dir: Path) -> None:
    result = load(monte_dir)
    (ax,) = plot.footprint(result).axes
    points, ellipse, mean = ax.get_lines()
    assert len(points.get_xdata()) == 50
    assert np.array_equal(points.get_ydata(), result.samples["GDLAT@2"].to_numpy())
    assert mean.get_ydata()[0] == pytest.approx(result.statistics["outputs"]["GDLAT@2[deg]"]["mean"], rel=1e-12)
    assert "98.9 %" in ellipse.get_label()
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("LONG@2 [deg]", "GDLAT@2 [deg]")
    (ax,) = plot.footprint_range(result).axes
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("DWNRNG@2 [m]", "CRSRNG@2 [m]")


def test_write_all_skips_what_was_not_printed(entry_dir: Path, tmp_path: Path) -> None:
    written = plot.write_all(entry_dir, tmp_path)
    names = ["altitude", "speed", "flight_path_angle", "dynamic_pressure", "mach", "heat_rate", "altitude_speed", "ground_track"]
    assert written == [tmp_path / f"{n}.{ext}" for n in names for ext in ("png", "svg")]
    for path in written:
        head = path.read_bytes()[:200]
        assert head.startswith(PNG_SIGNATURE) if path.suffix == ".png" else b"<svg" in head


def test_write_all_defaults_to_the_plots_folder(monte_dir: Path) -> None:
    written = plot.write_all(monte_dir, formats=("png",))
    assert [p.name for p in written] == ["histograms.png", "footprint.png", "footprint_range.png"]
    assert all(p.parent == monte_dir / "plots" for p in written)


def test_nothing_to_plot(tmp_path: Path) -> None:
    (tmp_path / "summary.json").write_text('{"status": "aborted", "events": []}')
    with pytest.raises(MissingVariables, match="nothing to plot"):
        plot.write_all(tmp_path)


def test_ground_track_across_the_date_line() -> None:
    """A track from 170 E to 170 W stays one line, from 170 to 190 deg; frames as the compiled API makes them."""
    headers = ["TIME[s]", "GDLAT[deg]", "LONG[deg]", "EVENT"]
    data = np.array([[0.0, 10.0, 170.0, 1.0], [1.0, 11.0, 179.0, np.nan], [2.0, 12.0, -179.0, np.nan],
                     [3.0, 13.0, -170.0, 2.0]])
    result = Result.from_parts({"status": "done", "units": "METRIC", "deck": "x.deck"},
                               trajectory=frame_from_columns(headers, data, "METRIC"))
    (ax,) = plot.ground_track(result).axes
    track, events = ax.get_lines()
    assert np.asarray(track.get_xdata()) == pytest.approx([170.0, 179.0, 181.0, 190.0])
    assert np.asarray(events.get_xdata()) == pytest.approx([170.0, 190.0])
    assert [t.get_text() for t in ax.texts] == ["event 1", "event 2"]


def test_trajectory_gives_the_figures_its_prints_allow(entry_dir: Path) -> None:
    drawn = plot.trajectory(load(entry_dir))
    # shuttle_entry prints altitude, speeds, GAMMAR, DYNP, MACH, HEATRT, latitude and longitude,
    # but no acceleration
    assert set(drawn) == {"altitude", "speed", "flight_path_angle", "dynamic_pressure", "mach", "heat_rate",
                          "altitude_speed", "ground_track"}
    assert all(isinstance(f, Figure) for f in drawn.values())
