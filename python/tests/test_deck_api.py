"""The Python API of decks (python/openpost/deck.py) against closed forms and the command line.

Run by ctest (python.*) with PYTHONPATH at the build tree's package and OPENPOST_EXE the program
(conftest.py's openpost_exe);
by hand: PYTHONPATH=build/release/python /usr/bin/python3 -m pytest python/tests.
"""

from __future__ import annotations

import math
import subprocess
import threading
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import openpost

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
BAD_DECKS = ROOT / "tests" / "decks" / "bad"

MU = 3.986004418e14  # m^3/s^2, as the decks below give it
RE = 6378137.0  # m

# A circular 300 km orbit about a spherical, non-rotating point mass, flown one period.
CIRCLE = f"""
$GENDAT
  PLANET = 'SPHERE', RE = {RE!r}, RP = {RE!r}, MU = {MU!r}, OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'NONE',
  ALTP = 300000.0, ALTA = 300000.0, INC = 28.5, TRUAN = 0.0, WGTSG = 1000.0,
  INTEG = 'RK8', DT = 10.0, FESN = 2,
  PRNT = 'TIME', 'ALTITO', 'VELI', 'GAMMAI', 'TRUAN', PRNC = 60.0,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 5000.0 $END
"""


def circle_period_s(altitude_m: float = 300000.0) -> float:
    return 2.0 * math.pi * math.sqrt((RE + altitude_m) ** 3 / MU)


def test_a_circular_orbit_keeps_its_radius_and_speed():
    deck = openpost.Deck.loads(CIRCLE, "circle.deck")
    assert deck.check() == []
    result = deck.run()
    t = result.trajectory
    assert result.status == "done"
    assert t.attrs["units"]["ALTITO"] == "m"
    # Circular speed sqrt(mu / r); RK8 at 10 s holds the radius to far below a millimetre over
    # 5000 s (truncation ~ (n dt)^9 per step with n dt = 0.011 rad), so 1e-3 m and 1e-6 m/s.
    r = RE + 300000.0
    assert np.max(np.abs(t["ALTITO"] - 300000.0)) < 1e-3
    assert np.max(np.abs(t["VELI"] - math.sqrt(MU / r))) < 1e-6
    # The true anomaly advances at the mean motion: 360 deg per period.
    last = t.iloc[-1]
    assert last["TIME"] == pytest.approx(5000.0, abs=1e-9)
    expected = (360.0 * 5000.0 / circle_period_s()) % 360.0
    assert last["TRUAN"] % 360.0 == pytest.approx(expected, abs=1e-6)
    # The events table of summary.json: the final event at 5000 s.
    assert list(result.events["EVENT"]) == [1.0, 2.0]
    assert result.events["TIME"].iloc[-1] == pytest.approx(5000.0, abs=1e-9)


def test_the_rows_are_the_flights_array_not_a_copy():
    from openpost import _openpost
    from openpost.result import frame_from_columns

    flown = _openpost.DeckHandle(CIRCLE.encode(), "circle.deck").fly()
    rows = flown["rows"]
    assert not rows.flags.owndata  # held by the C++ vector's capsule
    assert rows.shape == (len(openpost.Deck.loads(CIRCLE).run().trajectory), 6)
    frame = frame_from_columns(list(flown["headers"]), rows)
    assert np.shares_memory(frame.to_numpy(copy=False), rows)


def test_set_changes_an_input_as_the_deck_would_and_get_reads_it_back():
    deck = openpost.Deck.loads(CIRCLE, "circle.deck")
    assert deck.get("DT") == 10.0
    assert deck.get("INTEG") == "RK8"
    assert deck.get("PRNT")[:2] == ["TIME", "ALTITO"]
    # Each change is checked at once: raising the apogee first keeps the orbit an ellipse.
    deck.set("ALTA", 500000.0).set("ALTP", 500000.0).set("VALUE", 2000.0, event=2)
    assert deck.overrides == ["ALTA=500000.0", "ALTP=500000.0", "VALUE@2=2000.0"]
    assert deck.get("ALTA") == 500000.0
    assert deck.get("VALUE", event=2) == 2000.0
    t = deck.run().trajectory
    assert t["TIME"].iloc[-1] == pytest.approx(2000.0, abs=1e-9)
    assert t["VELI"].iloc[0] == pytest.approx(math.sqrt(MU / (RE + 500000.0)), rel=1e-12)
    # A second set of the same input replaces the first, as a later --set would.
    deck.set("VALUE", 1000.0, event=2)
    assert deck.overrides[-1] == "VALUE@2=1000.0" and len(deck.overrides) == 3
    assert deck.run().trajectory["TIME"].iloc[-1] == pytest.approx(1000.0, abs=1e-9)


def test_english_units_are_the_decks():
    deck = openpost.Deck.load(EXAMPLES / "nesc_case6_sphere_drop.deck")
    assert deck.get("ALTITO") == 30000.0  # ft, as written
    deck.set("ALTITO", 25000.0)
    t = deck.run().trajectory
    assert t.attrs["units"]["ALTITO"] == "ft"
    assert t["ALTITO"].iloc[0] == 25000.0


def test_a_refused_value_raises_with_the_diagnostic_and_keeps_the_deck():
    deck = openpost.Deck.loads(CIRCLE, "circle.deck")
    with pytest.raises(openpost.DeckError) as refused:
        deck.set("DT", -1.0)
    (error,) = [d for d in refused.value.diagnostics if d.severity == "error"]
    assert error.file.startswith("--set") and error.line == 1 and error.column > 0
    assert "DT" in error.text
    assert deck.overrides == [] and deck.ok
    with pytest.raises(openpost.DeckError) as misspelt:
        deck.set("ALTTIO", 1.0)
    assert any("did you mean 'ALTITO'" in d.text for d in misspelt.value.diagnostics)
    with pytest.raises(ValueError, match="did you mean 'ALTITO'"):
        deck.get("ALTTIO")


def test_check_finds_what_openpost_check_finds():
    bad = sorted(BAD_DECKS.rglob("*.deck"))
    assert bad, f"no bad decks under {BAD_DECKS}"
    checked = 0
    for path in bad[:40]:
        expects = [line.split("expect:", 1)[1].split() for line in path.read_text(errors="replace").splitlines()
                   if "! expect:" in line]
        if not expects:
            continue
        found = {(d.id, d.line, d.column) for d in openpost.Deck.load(path).check()}
        for words in expects:
            ident, where = words[0], words[2]
            line, column = (int(x) for x in where.split(":"))
            assert (ident, line, column) in found, f"{path.name}: {ident} at {where} not in {found}"
        checked += 1
        with pytest.raises(openpost.DeckError):
            openpost.Deck.load(path).run()
    assert checked > 10


def test_the_api_flies_what_the_command_line_flies(openpost_exe, tmp_path):
    deck_path = EXAMPLES / "shuttle_entry.deck"
    out = tmp_path / "cli"
    subprocess.run([str(openpost_exe), "run", str(deck_path), "-o", str(out)], check=True, capture_output=True)
    cli = pd.read_csv(out / "trajectory.csv", float_precision="round_trip")
    api = openpost.Deck.load(deck_path).run().trajectory
    assert len(api) == len(cli)
    for header in cli.columns:
        name = header.split("[")[0]
        # trajectory.csv holds the shortest text that reads back to the same double; the program
        # is a whole-program (LTO) build and the module is not, and the compiler's folding of a
        # libm call on constants may round the last bit differently: 1e-13 relative, 1e-9 absolute.
        np.testing.assert_allclose(api[name].to_numpy(), cli[header].to_numpy(), rtol=1e-13, atol=1e-9, err_msg=name)
    written = openpost.Deck.load(deck_path).run(out_dir=tmp_path / "api")
    assert (tmp_path / "api" / "summary.json").exists()
    np.testing.assert_allclose(written.trajectory.to_numpy(), api.to_numpy(), rtol=1e-13, atol=1e-9)


def test_the_flight_releases_the_gil():
    # A two-day orbit at 1 s steps flies a few tenths of a second; meanwhile this thread runs.
    deck = openpost.Deck.loads(CIRCLE).set("DT", 1.0).set("VALUE", 172800.0, event=2).set("PRNC", 0.0)
    started = threading.Event()
    result: list[openpost.Result] = []

    def fly():
        started.set()
        result.append(deck.run())

    flight = threading.Thread(target=fly)
    flight.start()
    started.wait()
    turns = 0
    while flight.is_alive():
        turns += 1
    flight.join()
    assert result[0].status == "done"
    assert turns > 1000, "the main thread hardly ran while the trajectory flew: is the GIL held?"


def test_search_finds_hohmanns_transfer():
    result = openpost.Deck.load(EXAMPLES / "hohmann_transfer_search.deck").search(threads=1)
    assert result.status == "done"
    assert result.summary["search"]["converged"]
    # dv1 + dv2 of Hohmann's transfer 300 km -> GEO (the deck's header): 3892.557 m/s; the
    # search's cost tolerance and the constraints' (100 m, 0.01 m/s) allow 0.05 m/s.
    events = result.events.set_index("EVENT")
    assert events.loc[4.0, "VIDEAL"] == pytest.approx(3892.557, abs=0.05)
    history = result.iterations
    assert history["ITERATION"].iloc[0] == 0 and len(history) > 1
    assert history["CONSTRAINT_ERROR"].iloc[-1] < history["CONSTRAINT_ERROR"].iloc[0]


def monte_deck() -> openpost.Deck:
    return openpost.Deck.load(EXAMPLES / "ballistic_dispersion.deck").set("NSAMP", 24)


def test_monte_carlo_matches_the_command_line(openpost_exe, tmp_path):
    out = tmp_path / "cli"
    subprocess.run([str(openpost_exe), "run", str(EXAMPLES / "ballistic_dispersion.deck"), "--set", "NSAMP=24", "-o", str(out),
                    "-j", "1"], check=True, capture_output=True)
    result = monte_deck().monte_carlo(threads=2, out_dir=tmp_path / "api")
    assert len(result.samples) == 24
    assert result.statistics == __import__("json").loads((out / "statistics.json").read_text())
    assert (tmp_path / "api" / "samples.csv").read_text() == (out / "samples.csv").read_text()


def test_monte_carlo_on_a_dask_cluster_flies_the_same_samples():
    distributed = pytest.importorskip("distributed")
    local = monte_deck().monte_carlo(threads=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        shared = monte_deck().monte_carlo(client=client, tasks=3)
    pd.testing.assert_frame_equal(shared.samples, local.samples)
    assert shared.statistics == local.statistics


def test_the_dictionary_and_the_catalog():
    variables = {v["name"]: v for v in openpost.variables()}
    assert variables["ALTITO"]["unit_metric"] == "m" and variables["ALTITO"]["unit_english"] == "ft"
    assert variables["DYNP"]["unit_english"] == "lbf/ft^2"
    inputs = {(i["group"], i["name"]): i for i in openpost.inputs()}
    assert inputs[("$GENDAT", "DT")]["unit_metric"] == "s"
    assert "RK8" in inputs[("$GENDAT", "INTEG")]["choices"]
    assert inputs[("$MONTE", "NSAMP")]["type"] == "integer"
