"""`python3 -m openpost plot|report|export OUTDIR`: figures, report page and KML/CZML of a run's output folder.

Prints each file written. Errors are one line on stderr: exit status 2 for a folder that is missing,
is not an output folder, holds unreadable files or lacks what the command needs (nothing to plot,
no latitude...), 1 for a usage error.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .columns import MissingVariables
from .result import NotAnOutputFolder, load

EXIT_USAGE = 1
EXIT_BAD_FOLDER = 2
FOLDER_HELP = "an output folder of `openpost run`"


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors exit with status 1."""

    def error(self, message: str) -> None:
        """Print the usage and the error; exit with status 1."""
        self.print_usage(sys.stderr)
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def parser() -> Parser:
    """The command line: plot, report and export, each on an output folder of `openpost run`."""
    main = Parser(prog="openpost", description="Figures, report page and ground-track files of an `openpost run` output folder.")
    commands = main.add_subparsers(dest="command", required=True, parser_class=Parser)
    plot = commands.add_parser("plot", help="the standard figures as PNG and SVG (default OUTDIR/plots/)")
    plot.add_argument("outdir", type=Path, metavar="OUTDIR", help=FOLDER_HELP)
    plot.add_argument("-o", "--output", type=Path, metavar="DIR", help="the folder to write the figures into")
    report = commands.add_parser("report", help="one self-contained HTML page (default OUTDIR/report.html)")
    report.add_argument("outdir", type=Path, metavar="OUTDIR", help=FOLDER_HELP)
    report.add_argument("-o", "--output", type=Path, metavar="FILE", help="the HTML file to write")
    export = commands.add_parser("export", help="the trajectory as KML or CZML (default OUTDIR/trajectory.kml|.czml)")
    export.add_argument("outdir", type=Path, metavar="OUTDIR", help=FOLDER_HELP)
    form = export.add_mutually_exclusive_group(required=True)
    form.add_argument("--kml", action="store_true", help="KML 2.2 (Google Earth)")
    form.add_argument("--czml", action="store_true", help="CZML (Cesium)")
    export.add_argument("-o", "--output", type=Path, metavar="FILE", help="the file to write")
    return main


def run(arguments: argparse.Namespace) -> list[Path]:
    """Carry out the command; the files written."""
    result = load(arguments.outdir)
    if arguments.command == "plot":
        from .plot import write_all

        return write_all(result, arguments.output)
    if arguments.command == "report":
        from .report import write_report

        return [write_report(result, arguments.output)]
    from .export import write_czml, write_kml

    return [(write_kml if arguments.kml else write_czml)(result, arguments.output)]


def main(argv: list[str] | None = None) -> int:
    """The program: parse, run, print the files written; the exit status."""
    arguments = parser().parse_args(argv)
    try:
        written = run(arguments)
    except (NotAnOutputFolder, MissingVariables, ValueError, OSError) as error:  # ValueError: an unreadable file
        print(f"openpost {arguments.command}: {error}", file=sys.stderr)
        return EXIT_BAD_FOLDER
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
