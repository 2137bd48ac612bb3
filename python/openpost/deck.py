"""Decks from Python: load, check, change inputs, fly, search and disperse (docs/python.md).

A Deck holds its text and the inputs changed from Python. Each change is an override exactly as
``openpost run DECK --set NAME(i)@EVENT=VALUE`` would make it (in the deck's units), so the deck
is read and checked again at once and a bad value raises DeckError with the diagnostics.
"""

from __future__ import annotations

import io
import json
import math
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Sequence

from . import _openpost
from .result import Result, frame_from_columns, load, read_table

__all__ = ["Deck", "DeckError", "Diagnostic", "variables", "inputs"]

Value = float | int | bool | str


@dataclass(frozen=True)
class Diagnostic:
    """One problem the deck check found, as `openpost check` prints it."""

    severity: str  #: "error" or "warning"
    id: str  #: the message's stable identifier (docs/messages.md), e.g. "DECK_UNKNOWN_INPUT"
    file: str  #: the deck's path, or "--set '...'" for an input changed from Python
    line: int
    column: int
    where: str  #: the group and input, e.g. "$GENDAT (event 1) / DT"
    message: str
    expected: str  #: what would have been accepted
    hint: str  #: e.g. "did you mean 'ALTITO'?"
    text: str  #: the whole line as `openpost check` prints it

    def __str__(self) -> str:
        return self.text


class DeckError(ValueError):
    """A deck (or an input changed from Python) that does not pass the check."""

    def __init__(self, diagnostics: Sequence[Diagnostic]):
        self.diagnostics = list(diagnostics)
        errors = [d for d in self.diagnostics if d.severity == "error"]
        shown = "\n".join(str(d) for d in errors[:10])
        more = f"\n... and {len(errors) - 10} more" if len(errors) > 10 else ""
        super().__init__(f"{len(errors)} error(s):\n{shown}{more}")


def _diagnostics(rows: Iterable[dict]) -> list[Diagnostic]:
    return [Diagnostic(**row) for row in rows]


def _deck_text(value: Value | Sequence[Value]) -> str:
    """A Python value as a deck writes it: 1.5, 3, .TRUE., 'RK8', or a list of them."""
    if isinstance(value, (list, tuple)):
        return ", ".join(_deck_text(v) for v in value)
    if isinstance(value, bool):
        return ".TRUE." if value else ".FALSE."
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(f"{value} is not a deck value")
    return repr(value)


class Deck:
    """An input deck (DECK.md), with the inputs changed from Python."""

    def __init__(self, text: str | bytes, name: str):
        self._handle = _openpost.DeckHandle(text.encode() if isinstance(text, str) else text, name)
        self._changes: dict[tuple[str, int | None, float | None], str] = {}

    @classmethod
    def load(cls, path: str | Path) -> "Deck":
        """Reads the deck file at `path` (its errors are in check(); run() raises them)."""
        path = Path(path)
        return cls(path.read_bytes(), str(path))  # bytes: the check reports what is not UTF-8

    @classmethod
    def loads(cls, text: str, name: str = "<string>") -> "Deck":
        """The deck in `text`; `name` stands for its path in messages."""
        return cls(text, name)

    @property
    def name(self) -> str:
        """The deck's path, or the name given to loads()."""
        return self._handle.name

    @property
    def text(self) -> str:
        """The deck's text as read (without the changes)."""
        return bytes(self._handle.text).decode("utf-8", errors="surrogateescape")

    @property
    def overrides(self) -> list[str]:
        """The changes as `--set` arguments of `openpost run`: ['ALTITO=25000.0', ...]."""
        return list(self._handle.overrides)

    def check(self) -> list[Diagnostic]:
        """Every error and warning of the deck with its changes (empty: it is good)."""
        return _diagnostics(self._handle.diagnostics())

    @property
    def ok(self) -> bool:
        """Whether the deck passes the check (no error)."""
        return bool(self._handle.ok)

    def set(self, name: str, value: Value | Sequence[Value], event: float | None = None,
            index: int | None = None) -> "Deck":
        """Sets input `name` as the deck would, in the deck's units, and checks the deck again.

        `event`: the $GENDAT of that event (default: event 1; $SEARCH and $MONTE inputs are in
        their group). `index`: element i (1-based) of an array; a list sets elements from it
        (or from 1). Raises DeckError, and keeps the deck as it was, when the value is refused.
        Returns the deck, so calls chain.
        """
        key = (name.upper(), index, event)
        target = name + (f"({index})" if index is not None else "")
        if event is not None and float(event) != 1.0:
            target += f"@{float(event):g}"
        changes = dict(self._changes)
        changes[key] = f"{target}={_deck_text(value)}"
        problems = _diagnostics(self._handle.set_overrides(list(changes.values())))
        if any(d.severity == "error" for d in problems):
            raise DeckError(problems)
        self._changes = changes
        return self

    def get(self, name: str, event: float = 1.0, index: int | None = None) -> Any:
        """Input `name` in force in the phase of `event`, in the deck's units (its default when
        the deck does not set it; None when it has none). An array gives a list (None for
        elements not set) unless `index` picks one element (1-based)."""
        elements = self._handle.get(name, float(event))
        if index is not None:
            if not 1 <= index <= max(len(elements), 1):
                raise IndexError(f"{name}({index}): the deck sets {len(elements)} element(s)")
            return elements[index - 1] if elements else None
        if not self._handle.is_array(name):
            return elements[0] if elements else None
        return elements

    def _require_ok(self) -> None:
        if not self.ok:
            raise DeckError(self.check())

    def run(self, out_dir: str | Path | None = None) -> Result:
        """Flies the deck's trajectory: a $SEARCH deck's first guess (not searched), a $MONTE
        deck's nominal (not dispersed), as `openpost run --nominal`.

        Without `out_dir` the trajectory stays in memory (result.trajectory's values are the
        flight's own array, not a copy); with it, the outputs are written there as `openpost run
        -o out_dir` writes them (the folder is replaced) and read back.
        """
        self._require_ok()
        if out_dir is not None:
            self._handle.run_into(str(out_dir), False, 1)
            return load(out_dir)
        flown = self._handle.fly()
        summary = json.loads(flown["summary_json"])
        trajectory = frame_from_columns(list(flown["headers"]), flown["rows"], summary.get("units"))
        return Result.from_parts(summary, trajectory=trajectory)

    def search(self, out_dir: str | Path | None = None, threads: int = 0) -> Result:
        """Runs the deck's $SEARCH as `openpost run` does (its iteration summary on standard
        output): result.iterations holds iterations.csv, result.summary["search"] the outcome,
        result.trajectory the final trajectory. `threads`: for the perturbed trajectories (0: one
        per core). The outputs go to `out_dir` when given (replaced), else to a temporary folder.
        """
        self._require_ok()
        if out_dir is not None:
            self._handle.run_into(str(out_dir), True, threads)
            return load(out_dir)
        with tempfile.TemporaryDirectory(prefix="openpost-search-") as scratch:
            folder = Path(scratch) / "out"
            self._handle.run_into(str(folder), True, threads)
            result = load(folder)
        result.outdir = None
        return result

    def monte_carlo(self, out_dir: str | Path | None = None, threads: int = 0, client: Any = None,
                    tasks: int | None = None) -> Result:
        """Flies the deck's $MONTE samples: result.samples (samples.csv as a DataFrame) and
        result.statistics (statistics.json). The samples are the same however they are shared out.

        `threads`: threads of this process (0: one per core). `client`: a dask.distributed
        Client; the samples are then shared among `tasks` tasks (default: the cluster's threads),
        task r flying the samples i with i mod tasks == r, one thread each. `out_dir`: written
        there as `openpost run` writes them (replaced).
        """
        self._require_ok()
        if client is None:
            lines = self._handle.monte_share(0, 1, threads)
        else:
            count = tasks or max(1, sum(client.nthreads().values()))
            futures = [client.submit(_fly_share, bytes(self._handle.text), self.name, self.overrides, rank, count, pure=False)
                       for rank in range(count)]
            lines = [line for share in client.gather(futures) for line in share]
        texts = self._handle.monte_finish(lines, None if out_dir is None else str(out_dir))
        summary = json.loads(texts["summary_json"])
        return Result.from_parts(summary,
                                 samples=read_table(io.StringIO(texts["samples_csv"]), summary.get("units")),
                                 statistics=json.loads(texts["statistics_json"]),
                                 outdir=None if out_dir is None else Path(out_dir))


def _fly_share(text: bytes, name: str, overrides: list[str], rank: int, ranks: int) -> list[str]:
    """One task's share of a Monte Carlo run (on a dask worker): samples.csv lines."""
    handle = _openpost.DeckHandle(text, name)
    problems = _diagnostics(handle.set_overrides(overrides))
    if any(d.severity == "error" for d in problems):
        raise DeckError(problems)
    return list(handle.monte_share(rank, ranks, 1))


def variables() -> list[dict]:
    """The variable dictionary (`openpost vars`): name, unit_metric, unit_english, dimension,
    category, meaning of each."""
    return list(_openpost.variables())


def inputs() -> list[dict]:
    """The input catalog (docs/deck-reference.md): name, group, type, units, elements, default,
    choices, category, meaning of each."""
    return list(_openpost.inputs())
