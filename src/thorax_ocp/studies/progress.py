"""Progress of a running study: tqdm bars on a terminal, Python `logging` otherwise.

A study reports `progress(phase, done, total)` (phases: continuation, verification, codesign, fit,
profiles, ensemble). On a terminal each phase gets a bar on stderr; elsewhere (a script's output
piped to a file, a notebook's log, CI) the logger `thorax_ocp.progress` notes at INFO when a phase
starts, each quarter of it and its end.
"""
from __future__ import annotations

import logging
import sys

LOG = logging.getLogger("thorax_ocp.progress")
#: units of each phase's count, for the bars and the log
UNITS = {"continuation": "of range", "verification": "points", "codesign": "passes", "fit": "iterations",
         "profiles": "parameters", "ensemble": "samples"}
#: study kinds that report progress (an orbit takes seconds)
REPORTING_KINDS = ("sweep", "codesign", "fit", "ensemble")
LOG_STEPS = 4


class ProgressReport:
    """`progress(phase, done, total)` for one study, used as a context manager (bars close on exit)."""

    def __init__(self, name: str = "", stream=None, terminal: bool | None = None):
        self.name = name
        self.stream = sys.stderr if stream is None else stream
        self.terminal = _is_terminal(self.stream) if terminal is None else terminal
        self.bars: dict = {}
        self.logged: dict[str, int] = {}
        self.phase = None

    def __enter__(self) -> "ProgressReport":
        return self

    def __call__(self, phase: str, done: float, total: float) -> None:
        if self.terminal:
            self._bar(phase, done, total)
        else:
            self._log(phase, done, total)

    def _bar(self, phase: str, done: float, total: float) -> None:
        from tqdm import tqdm
        if phase not in self.bars:
            self._close_bars()
            self.bars[phase] = tqdm(total=total, desc=phase, unit=UNITS.get(phase, ""), file=self.stream,
                                    leave=False, bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.4g}/{total:.4g} "
                                                            "[{elapsed}]")
        bar = self.bars[phase]
        bar.n = done
        bar.refresh()

    def _log(self, phase: str, done: float, total: float) -> None:
        step = int(LOG_STEPS * done / total) if total > 0 else LOG_STEPS
        prefix = f"{self.name}: " if self.name else ""
        if phase != self.phase:
            self.phase = phase
            self.logged[phase] = 0
            LOG.info("%s%s started (%.4g %s)", prefix, phase, total, UNITS.get(phase, ""))
        if step > self.logged[phase]:
            self.logged[phase] = step
            LOG.info("%s%s %d %% (%.4g of %.4g %s)", prefix, phase, round(100 * min(done / total, 1.0))
                     if total > 0 else 100, done, total, UNITS.get(phase, ""))

    def _close_bars(self) -> None:
        for bar in self.bars.values():
            bar.close()
        self.bars.clear()

    def __exit__(self, *exc) -> bool:
        self._close_bars()
        return False


def _is_terminal(stream) -> bool:
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False
