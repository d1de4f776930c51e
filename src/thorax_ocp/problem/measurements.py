"""Measured frequency responses: the data file of study `fit` (docs/problem-files.md).

A CSV file with a header line: `frequency_hz`, then any of the measured
columns of `COLUMNS` (the metrics of docs/model.md §6 in file units), each
optionally followed by its standard deviation `<name>_sd`, and an optional
`direction` (`up` | `down`: the bench sweep a row was measured on, inside a
hysteresis band). Empty cells are missing values; lines starting with `#` are
comments. `read_measurements` returns a `Measurements` or raises one
`ProblemError` naming the line and column of every bad cell.
"""
from __future__ import annotations

import csv
import hashlib
import io
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.problem.fields import MISSING, ProblemError

MAX_BYTES = 10_000_000


@dataclass(frozen=True)
class Column:
    """A measurable quantity: its metric (docs/model.md §6, SI/rad) and the factor to file units."""

    name: str
    metric: str
    factor: float
    label: str


#: the measurable columns: name -> Column (the order of results and figures)
COLUMNS: dict[str, Column] = {c.name: c for c in (
    Column("stroke_amplitude_deg", "stroke_amplitude", 180 / math.pi, r"$\Theta_f$ (deg)"),
    Column("mean_lift_gf", "mean_lift", 1 / GRAM_FORCE, r"$\bar L$ (gf)"),
    Column("aero_power_W", "aero_power", 1.0, r"$\bar P_a$ (W)"),
    Column("lift_to_drag", "lift_to_drag", 1.0, r"$\bar L / \bar D$"),
)}
DIRECTIONS = ("up", "down")


@dataclass(frozen=True)
class Measurements:
    """The rows of a data file: frequencies, bench-sweep directions, and per measured column the
    values and standard deviations (NaN: missing; sd NaN also where the file gives none)."""

    source: str                         # the file name, for messages
    frequency_hz: np.ndarray
    direction: tuple[str, ...]
    values: dict[str, np.ndarray]       # column name -> values, in COLUMNS order
    sd: dict[str, np.ndarray]
    lines: tuple[int, ...]              # line number of each row in the file
    sha256: str = field(default="", repr=False)

    @property
    def count(self) -> int:
        """Measured values (cells that are not missing)."""
        return int(sum(np.isfinite(v).sum() for v in self.values.values()))


def read_measurements(path: str | Path, key: str = "study.data") -> Measurements:
    """The measurements of a data file; `key`: the problem key that names it (in messages)."""
    path = Path(path)
    try:
        data = path.read_bytes()[:MAX_BYTES + 1]
    except OSError as err:
        raise ProblemError([(key, str(path), f"a readable CSV data file ({err.strerror or err})")]) from None
    if len(data) > MAX_BYTES:
        raise ProblemError([(key, str(path), f"a data file of at most {MAX_BYTES} bytes")])
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise ProblemError([(key, str(path), "a UTF-8 text (CSV) file")]) from None
    return parse_measurements(text, path.name, key, hashlib.sha256(data).hexdigest())


def parse_measurements(text: str, source: str = "<data>", key: str = "study.data",
                       sha256: str = "") -> Measurements:
    """Parse the CSV text of a data file (module docstring)."""
    lines = [(n, line) for n, line in enumerate(text.splitlines(), start=1)
             if line.strip() and not line.lstrip().startswith("#")]
    if not lines:
        raise ProblemError([(f"{key} ({source})", MISSING, "a header line: frequency_hz, then measured columns")])
    rows = [(n, [cell.strip() for cell in cells])
            for (n, _), cells in zip(lines, csv.reader(io.StringIO("\n".join(line for _, line in lines))))]
    (header_line, header), body = rows[0], rows[1:]
    where = lambda n, column: f"{key} ({source} line {n}, column {column})"     # noqa: E731
    issues = []
    known = ("frequency_hz", "direction", *COLUMNS, *(f"{c}_sd" for c in COLUMNS))
    for i, name in enumerate(header):
        if name not in known:
            issues.append((where(header_line, i + 1), name, "a column name: " + ", ".join(known)))
        elif header.index(name) != i:
            issues.append((where(header_line, i + 1), name, "each column once (a duplicate column)"))
        elif name.endswith("_sd") and name[:-3] not in header:
            issues.append((where(header_line, i + 1), name, f"the column {name[:-3]} beside its standard deviation"))
    if "frequency_hz" not in header:
        issues.append((where(header_line, "frequency_hz"), MISSING, "a frequency_hz column (Hz)"))
    measured = [c for c in COLUMNS if c in header]
    if not measured and "frequency_hz" in header:
        issues.append((where(header_line, "(measured)"), MISSING, "at least one of " + ", ".join(COLUMNS)))
    if not body:
        issues.append((f"{key} ({source})", MISSING, "at least one data row below the header"))
    if issues:
        raise ProblemError(issues)
    index = {name: i for i, name in enumerate(header)}
    frequency, direction = np.empty(len(body)), []
    values = {c: np.full(len(body), np.nan) for c in measured}
    sd = {c: np.full(len(body), np.nan) for c in measured}

    def number(n: int, cells: list, name: str, positive: bool, required: bool) -> float:
        text = cells[index[name]]
        if not text:
            if required:
                issues.append((where(n, name), MISSING, "a number (this cell may not be empty)"))
            return math.nan
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not math.isfinite(value):
            issues.append((where(n, name), text, "a finite number"))
        elif positive and value <= 0:
            issues.append((where(n, name), value, "a number > 0"))
        return value

    for r, (n, cells) in enumerate(body):
        if len(cells) != len(header):
            issues.append((f"{key} ({source} line {n})", ",".join(cells), f"{len(header)} cells, as in the header"))
            continue
        frequency[r] = number(n, cells, "frequency_hz", True, True)
        given = cells[index["direction"]] if "direction" in index else ""
        if given and given not in DIRECTIONS:
            issues.append((where(n, "direction"), given, "up, down or empty (up)"))
        direction.append(given or "up")
        for c in measured:
            values[c][r] = number(n, cells, c, False, False)
            if f"{c}_sd" in index:
                sd[c][r] = number(n, cells, f"{c}_sd", True, False)
                if math.isfinite(sd[c][r]) and not cells[index[c]]:
                    issues.append((where(n, f"{c}_sd"), cells[index[f"{c}_sd"]], f"a value of {c} beside its sd"))
        if not any(cells[index[c]] for c in measured):
            issues.append((f"{key} ({source} line {n})", ",".join(cells), "at least one measured value in the row"))
    if issues:
        raise ProblemError(issues)
    return Measurements(source, frequency, tuple(direction), values, sd,
                        tuple(n for n, _ in body), sha256)


__all__ = ["COLUMNS", "DIRECTIONS", "Column", "Measurements", "read_measurements", "parse_measurements"]
