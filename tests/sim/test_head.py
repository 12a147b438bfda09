"""The pan-tilt head reaches its targets under its actuators and can be pre-empted."""

from __future__ import annotations

import pytest

from executive.messages import GoalStatus, NavFailure
from executive.protocols import Head
from sim.head import HeadController
from sim.session import MujocoSession
from sim.world_file import load_world


def run(session: MujocoSession, head: HeadController, goal, limit_s: float = 5.0) -> float:
    start = session.now_s
    while not goal.status.done and session.now_s - start < limit_s:
        head.control(session.now_s)
        session.advance(0.02)
    return session.now_s - start


@pytest.fixture(scope="module")
def session() -> MujocoSession:
    return MujocoSession(load_world("seed_apartment"))


def test_look_reaches_the_target_and_settles(session: MujocoSession) -> None:
    head = HeadController(session.model, session.data, session.names)
    assert isinstance(head, Head)
    goal = head.look(1.0, 0.6)
    took = run(session, head, goal)
    assert goal.status is GoalStatus.SUCCEEDED, goal.feedback
    assert took < 3.0
    pan, tilt = head.angles()
    assert abs(pan - 1.0) <= 0.02 and abs(tilt - 0.6) <= 0.02


def test_new_goal_preempts_and_cancel_holds(session: MujocoSession) -> None:
    head = HeadController(session.model, session.data, session.names)
    first = head.look(-1.5, 0.0)
    for _ in range(10):
        head.control(session.now_s)
        session.advance(0.02)
    second = head.look(0.5, 0.3)
    assert first.status is GoalStatus.CANCELLED
    second.cancel()
    held = head.angles()
    session.advance(1.0)
    assert head.angles() == pytest.approx(held, abs=0.05)


def test_out_of_range_target_fails_at_once(session: MujocoSession) -> None:
    head = HeadController(session.model, session.data, session.names)
    goal = head.look(0.0, 2.0)
    assert goal.status is GoalStatus.FAILED and goal.failure is NavFailure.NO_GOAL_POSE
    assert "tilt" in goal.feedback
