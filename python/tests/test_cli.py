"""python3 -m openpost plot|report|export: files printed, one-line errors, exit statuses 2 and 1.

One test runs the module as a program; the others call its main() (the same code, no start-up).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from openpost.__main__ import main

PACKAGE_DIR = Path(__file__).resolve().parents[1]


def test_python_m_openpost_plot(entry_dir: Path, tmp_path: Path) -> None:
    env = {**os.environ, "PYTHONPATH": str(PACKAGE_DIR)}
    done = subprocess.run([sys.executable, "-m", "openpost", "plot", str(entry_dir), "-o", str(tmp_path / "figures")],
                          capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    printed = [Path(line) for line in done.stdout.splitlines()]
    assert len(printed) == 16 and printed[0] == tmp_path / "figures" / "altitude.png"
    assert all(p.is_file() for p in printed)


def test_report_and_exports_by_default_in_the_folder(entry_dir: Path, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    folder = shutil.copytree(entry_dir, tmp_path / "run")
    for arguments, name in ((["report"], "report.html"), (["export", "--kml"], "trajectory.kml"),
                            (["export", "--czml"], "trajectory.czml")):
        assert main([arguments[0], str(folder), *arguments[1:]]) == 0
        assert capsys.readouterr().out == f"{folder / name}\n" and (folder / name).is_file()


def test_bad_folders_exit_2_with_one_line(tmp_path: Path, monte_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plot", str(tmp_path / "nowhere")]) == 2
    out, err = capsys.readouterr()
    assert out == "" and err == f"openpost plot: {tmp_path / 'nowhere'}: no such folder\n"
    (tmp_path / "summary.json").write_text('{"status": "aborted", "events": []}')
    assert main(["plot", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "nothing to plot" in err and err.count("\n") == 1
    assert main(["export", str(monte_dir), "--kml"]) == 2
    err = capsys.readouterr().err
    assert "no trajectory.csv" in err and err.count("\n") == 1


@pytest.mark.parametrize("arguments", [["export", "OUT"], ["export", "OUT", "--kml", "--czml"], ["draw", "OUT"], []],
                         ids=["no format", "two formats", "unknown command", "nothing"])
def test_usage_errors_exit_1(arguments: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_:
        main(arguments)
    assert exit_.value.code == 1
    assert "usage: openpost" in capsys.readouterr().err
