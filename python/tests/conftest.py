"""Output folders made by the built program (OPENPOST_EXE) once per test session.

Without the program the tests that need it are skipped, loudly; under CI (env CI set) they fail.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
DEFAULT_EXE = Path("/work/main/build/release/src/app/openpost")


def missing(what: str) -> None:
    """Fail under CI, else skip with a message that stands out."""
    message = f"*** NOT TESTED: {what} ***"
    if os.environ.get("CI"):
        pytest.fail(message)
    pytest.skip(message)


@pytest.fixture(scope="session")
def openpost_exe() -> Path:
    """The built program (OPENPOST_EXE, or the default build)."""
    exe = Path(os.environ.get("OPENPOST_EXE", DEFAULT_EXE))
    if not os.access(exe, os.X_OK):
        missing(f"the openpost program is not at {exe} (set OPENPOST_EXE)")
    return exe


def run_deck(exe: Path, deck: str, outdir: Path, *settings: str) -> Path:
    """`openpost run examples/DECK.deck -o OUTDIR -j 1 [--set S...]`; the output folder."""
    command = [str(exe), "run", str(EXAMPLES / f"{deck}.deck"), "-o", str(outdir), "-j", "1"]
    for setting in settings:
        command += ["--set", setting]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"{' '.join(command)} failed:\n{done.stderr}"
    return outdir


@pytest.fixture(scope="session")
def entry_dir(openpost_exe: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A plain trajectory in ENGLISH units (ft, GCLAT), 2 events."""
    return run_deck(openpost_exe, "shuttle_entry", tmp_path_factory.mktemp("run") / "shuttle_entry")


@pytest.fixture(scope="session")
def ascent_dir(openpost_exe: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A METRIC ascent that prints VELR and VELI, 7 events, no latitude."""
    return run_deck(openpost_exe, "delta3_ascent", tmp_path_factory.mktemp("run") / "delta3_ascent")


@pytest.fixture(scope="session")
def tracking_dir(openpost_exe: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A METRIC suborbital flight that prints GDLAT, LONG, ALTITO in m, 3 events."""
    return run_deck(openpost_exe, "ballistic_tracking", tmp_path_factory.mktemp("run") / "ballistic_tracking")


@pytest.fixture(scope="session")
def search_dir(openpost_exe: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """An SLSQP search (about 6 s): iterations.csv and the final trajectory."""
    return run_deck(openpost_exe, "shuttle_crossrange_search", tmp_path_factory.mktemp("run") / "search")


@pytest.fixture(scope="session")
def monte_dir(openpost_exe: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A Monte Carlo of 50 samples: samples.csv and statistics.json, no trajectory."""
    return run_deck(openpost_exe, "ballistic_dispersion", tmp_path_factory.mktemp("run") / "monte", "NSAMP=50")
