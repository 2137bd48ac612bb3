"""python3 -m openpost plot|report|export: files printed, one-line errors, exit statuses 2 and 1."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def openpost(*arguments: str | Path) -> subprocess.CompletedProcess:
    """`python3 -m openpost ARGUMENTS` with this source's package."""
    env = {**os.environ, "PYTHONPATH": str(PACKAGE_DIR)}
    return subprocess.run([sys.executable, "-m", "openpost", *map(str, arguments)], capture_output=True, text=True, env=env,
                          timeout=120)


def test_plot_into_a_folder(entry_dir: Path, tmp_path: Path) -> None:
    done = openpost("plot", entry_dir, "-o", tmp_path / "figures")
    assert done.returncode == 0, done.stderr
    printed = [Path(line) for line in done.stdout.splitlines()]
    assert len(printed) == 16 and printed[0] == tmp_path / "figures" / "altitude.png"
    assert all(p.is_file() for p in printed)


def test_report_and_exports_by_default_in_the_folder(entry_dir: Path, tmp_path: Path) -> None:
    folder = shutil.copytree(entry_dir, tmp_path / "run")
    for arguments, name in ((["report"], "report.html"), (["export", "--kml"], "trajectory.kml"),
                            (["export", "--czml"], "trajectory.czml")):
        done = openpost(arguments[0], folder, *arguments[1:])
        assert done.returncode == 0, done.stderr
        assert done.stdout == f"{folder / name}\n" and (folder / name).is_file()


def test_bad_folders_exit_2_with_one_line(tmp_path: Path, monte_dir: Path) -> None:
    done = openpost("plot", tmp_path / "nowhere")
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == f"openpost plot: {tmp_path / 'nowhere'}: no such folder\n"
    (tmp_path / "summary.json").write_text('{"status": "aborted", "events": []}')
    done = openpost("plot", tmp_path)
    assert done.returncode == 2 and "nothing to plot" in done.stderr and done.stderr.count("\n") == 1
    done = openpost("export", monte_dir, "--kml")
    assert done.returncode == 2 and "no trajectory.csv" in done.stderr and done.stderr.count("\n") == 1


def test_usage_errors_exit_1(entry_dir: Path) -> None:
    assert openpost("export", entry_dir).returncode == 1  # neither --kml nor --czml
    assert openpost("export", entry_dir, "--kml", "--czml").returncode == 1
    assert openpost("draw", entry_dir).returncode == 1
    assert openpost().returncode == 1
