"""The tick runner: advance physics by one period, then tick the tree, until it finishes.

One clock (simulation time); wall time is only measured and reported.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import py_trees
from py_trees.common import Status

from executive.events import EventRecorder
from executive.protocols import Simulation


@dataclass(frozen=True, slots=True)
class RunOutcome:
    status: Status
    ticks: int
    sim_time_s: float  # since the run started
    wall_time_s: float
    timed_out: bool = False
    cancelled: bool = False


class TickRunner:
    def __init__(
        self,
        *,
        root: py_trees.behaviour.Behaviour,
        sim: Simulation,
        period_s: float = 0.1,
        max_sim_time_s: float = 900.0,
        recorder: EventRecorder | None = None,
        on_tick: Callable[[int, float], None] | None = None,
        should_stop: Callable[[], bool] | None = None,
    ) -> None:
        if period_s <= 0:
            raise ValueError(f"period_s must be positive, got {period_s}")
        self.root = root
        self.sim = sim
        self.period_s = period_s
        self.max_sim_time_s = max_sim_time_s
        self.recorder = recorder
        self.on_tick = on_tick
        self.should_stop = should_stop

    def run(self) -> RunOutcome:
        start_sim = self.sim.now_s
        start_wall = time.perf_counter()
        ticks = 0
        timed_out = cancelled = False
        status = self.root.status
        try:
            while True:
                if self.should_stop is not None and self.should_stop():
                    cancelled = True
                    break
                elapsed = self.sim.now_s - start_sim
                if elapsed >= self.max_sim_time_s:
                    timed_out = True
                    break
                self.sim.advance(self.period_s)
                self.root.tick_once()
                ticks += 1
                now = self.sim.now_s - start_sim
                if self.recorder is not None:
                    self.recorder.record(ticks, now)
                if self.on_tick is not None:
                    self.on_tick(ticks, now)
                status = self.root.status
                if status in (Status.SUCCESS, Status.FAILURE):
                    break
        except KeyboardInterrupt:
            cancelled = True
        except BaseException:
            # a bug in a behaviour: still stop every running one, so the base and arm halt
            self.root.stop(Status.INVALID)
            raise
        if timed_out or cancelled:
            # Pre-empt: every running behaviour's terminate(INVALID) cancels its goal, so motion stops.
            self.root.stop(Status.INVALID)
            status = Status.FAILURE
            if self.recorder is not None:
                self.recorder.record(ticks, self.sim.now_s - start_sim)
        return RunOutcome(
            status=status,
            ticks=ticks,
            sim_time_s=self.sim.now_s - start_sim,
            wall_time_s=time.perf_counter() - start_wall,
            timed_out=timed_out,
            cancelled=cancelled,
        )
