"""The executive's one clock: simulation time."""

from __future__ import annotations

from executive.protocols import Simulation


class SimClock:
    """Reads time from the simulation; py_trees' own timers use wall time and are not used."""

    def __init__(self, sim: Simulation) -> None:
        self._sim = sim

    @property
    def now_s(self) -> float:
        return self._sim.now_s


class ManualClock:
    """A clock advanced by hand: for tests and for trees ticked without a simulator."""

    def __init__(self, start_s: float = 0.0) -> None:
        self._now_s = start_s

    @property
    def now_s(self) -> float:
        return self._now_s

    def advance(self, duration_s: float) -> None:
        self._now_s += duration_s
