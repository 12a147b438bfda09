"""A goal handle that a controller finishes and a behaviour polls.

Usage::

    goal = MotionGoal(on_cancel=controller.halt)
    ...                       # controller: goal.set_feedback("..."); goal.succeed() / goal.fail(...)
    goal.status, goal.failure, goal.feedback; goal.cancel()
"""

from __future__ import annotations

import logging
from collections.abc import Callable

from executive.messages import GoalStatus, NavFailure

logger = logging.getLogger(__name__)


class MotionGoal:
    """Implements ``executive.protocols.GoalHandle``; ends once, later ends are ignored."""

    __slots__ = ("_status", "_failure", "_feedback", "_on_cancel", "_label")

    def __init__(self, *, label: str = "goal", on_cancel: Callable[[], None] | None = None) -> None:
        self._status = GoalStatus.ACTIVE
        self._failure = NavFailure.NONE
        self._feedback = ""
        self._on_cancel = on_cancel
        self._label = label

    @property
    def status(self) -> GoalStatus:
        return self._status

    @property
    def failure(self) -> NavFailure:
        return self._failure

    @property
    def feedback(self) -> str:
        return self._feedback

    def set_feedback(self, message: str) -> None:
        if self._status is GoalStatus.ACTIVE:
            self._feedback = message

    def succeed(self, message: str = "succeeded") -> None:
        self._end(GoalStatus.SUCCEEDED, NavFailure.NONE, message)

    def fail(self, failure: NavFailure, message: str) -> None:
        self._end(GoalStatus.FAILED, failure, message)

    def cancel(self) -> None:
        """Cancel the goal; the controller's cancel hook brings the motion to rest."""
        if self._end(GoalStatus.CANCELLED, NavFailure.CANCELLED, "cancelled") and self._on_cancel:
            self._on_cancel()

    def _end(self, status: GoalStatus, failure: NavFailure, message: str) -> bool:
        if self._status is not GoalStatus.ACTIVE:
            return False
        self._status, self._failure, self._feedback = status, failure, message
        logger.debug("%s %s: %s", self._label, status.value, message)
        return True

    def __repr__(self) -> str:
        return f"MotionGoal({self._label!r}, {self._status.value}, {self._feedback!r})"
