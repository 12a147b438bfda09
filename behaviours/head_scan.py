"""HeadScan: sweep the head through pan/tilt targets, one polled goal handle at a time.

Usage: ``HeadScan(tilts_rad=(0.15, 0.55, 0.95), pan_limit_rad=2.4)``: a serpentine sweep,
pan -2.4 -> +2.4 at the first tilt, back at the second, ..., then the head returns to
``rest``. The head keeps moving while a ``MapWhileMoving`` beside it takes frames. A failed look
(out of range, timeout) is skipped, not fatal: a scan is best effort. Pre-emption cancels the
current look, holding the head where it is.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from executive.messages import GoalStatus
from executive.protocols import GoalHandle
from executive.services import Services, require, services_from_setup


def serpentine(tilts_rad: tuple[float, ...], pan_limit_rad: float) -> list[tuple[float, float]]:
    """(pan, tilt) targets: each tilt swept end to end, alternating direction."""
    targets: list[tuple[float, float]] = []
    for i, tilt in enumerate(tilts_rad):
        start, end = (-pan_limit_rad, pan_limit_rad) if i % 2 == 0 else (pan_limit_rad, -pan_limit_rad)
        targets += [(start, tilt), (end, tilt)]
    return targets


class HeadScan(py_trees.behaviour.Behaviour):
    def __init__(
        self,
        *,
        tilts_rad: tuple[float, ...] = (0.15, 0.55, 0.95),
        pan_limit_rad: float = 2.4,
        rest: tuple[float, float] = (0.0, 0.45),
        name: str = "Head scan",
    ) -> None:
        super().__init__(name=name)
        if not tilts_rad or pan_limit_rad <= 0:
            raise ValueError(f"{name}: needs at least one tilt and pan_limit_rad > 0")
        self.targets = serpentine(tuple(tilts_rad), pan_limit_rad) + [rest]
        self.services: Services | None = None
        self.handle: GoalHandle | None = None
        self.index = 0
        self.failed_looks = 0

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "head")

    def initialise(self) -> None:
        self.index = 0
        self.failed_looks = 0
        self._send()

    def _send(self) -> None:
        assert self.services is not None and self.services.head is not None
        pan, tilt = self.targets[self.index]
        self.handle = self.services.head.look(pan, tilt)
        self.feedback_message = f"look {self.index + 1}/{len(self.targets)}: pan {pan:.2f}, tilt {tilt:.2f}"

    def update(self) -> Status:
        if self.handle is None:
            return Status.FAILURE
        status = self.handle.status
        if status is GoalStatus.ACTIVE:
            return Status.RUNNING
        if status is not GoalStatus.SUCCEEDED:
            self.failed_looks += 1
            self.logger.debug(f"{self.name}: look {self.index} {status.value}: {self.handle.feedback}")
        self.index += 1
        if self.index >= len(self.targets):
            self.handle = None
            self.feedback_message = f"scan done ({self.failed_looks} looks failed)"
            return Status.SUCCESS
        self._send()
        return Status.RUNNING

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.handle is not None:
            self.handle.cancel()
        self.handle = None
