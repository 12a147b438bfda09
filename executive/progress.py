"""A one-line live status on stderr: sim time, active leaf, and speed against real time."""

from __future__ import annotations

import sys
import time
from typing import TextIO


class ProgressLine:
    """Shown only once a run has lasted ``delay_s`` of wall time, refreshed every ``every_s``."""

    def __init__(self, *, stream: TextIO | None = None, delay_s: float = 2.0, every_s: float = 0.5) -> None:
        self.stream = stream if stream is not None else sys.stderr  # looked up now: it may be replaced
        self.delay_s = delay_s
        self.every_s = every_s
        self.started = time.perf_counter()
        self.last = 0.0
        self.shown = False
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError):  # no stderr at all, or a closed one
            self.tty = False

    def __call__(self, tick: int, sim_time_s: float, active: str) -> None:
        if self.stream is None:
            return
        now = time.perf_counter()
        wall = now - self.started
        if wall < self.delay_s or now - self.last < (self.every_s if self.tty else 5.0):
            return
        self.last = now
        line = f"[sim {sim_time_s:6.1f} s | wall {wall:5.1f} s | tick {tick}] {active}"
        if self.tty:
            self.stream.write("\r\033[K" + line[:110])
        else:
            self.stream.write(line + "\n")
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.stream is not None and self.shown and self.tty:
            self.stream.write("\n")
            self.stream.flush()
