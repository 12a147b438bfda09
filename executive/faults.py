"""Faults a mission file injects into a live session, and the record of what they did.

Usage::

    injector = FaultInjector(session, faults, seed=0)
    observers = injector.begin_step(1)      # moves objects, wraps services, returns tick observers
    run = run_mission(request, session, observers=observers)
    events = injector.end_step()            # services restored; what was injected, what it caused

Two kinds of fault. The world changes (``BlockDoor``: a box moved into a doorway at a mission
time; ``MoveObject``: an object put on another surface before a step, so the map's memory of it
is wrong — the 2018 paper's misplaced objects); these go through ``sim.faults`` and are the only
place ground truth is touched. Sensors and actuators misbehave (``LabelNoise`` on the detector,
``NavFailureRate`` on the base, ``CameraDropout`` on the camera); these wrap the session's
services for the steps they are active in and are removed afterwards. The executive learns of
any of them only through what it senses, as it would on a robot.

Times are mission times: sim seconds since the session started (the first step began).
"""

from __future__ import annotations

import dataclasses
import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from executive.messages import CameraFrame, Detection, GoalStatus, NavFailure, Path2D, Pose2D
from executive.protocols import BaseController, Camera, Clock, Detector, GoalHandle

log = logging.getLogger(__name__)

TickObserver = Callable[[int, float], None]


# ---------------------------------------------------------------- what a mission file asks for


@dataclass(frozen=True, slots=True)
class BlockDoor:
    """From mission time ``at_s`` on, a box stands in the door between ``door``'s two rooms."""

    door: tuple[str, str]
    at_s: float = 0.0
    kind = "block_door"

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "door": list(self.door), "at_s": self.at_s}


@dataclass(frozen=True, slots=True)
class MoveObject:
    """Just before step ``before_step``, the world object ``object_id`` is put on furniture ``to``
    (at ``at_m`` in its frame, else in a free spot): after the map was made, so memory is wrong."""

    object_id: str
    to: str
    at_m: tuple[float, float] | None = None
    before_step: int = 1
    kind = "move_object"

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "object": self.object_id, "to": self.to,
                "at": list(self.at_m) if self.at_m else None, "before_step": self.before_step}


@dataclass(frozen=True, slots=True)
class LabelNoise:
    """Each detection of a kind in ``kinds`` gets, with probability ``prob``, another label of that
    kind, with the detector's confidence unchanged (a confident mistake)."""

    prob: float
    kinds: tuple[str, ...] = ("object",)
    steps: tuple[int, ...] | None = None  # 1-based; None: every step
    kind = "label_noise"

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "prob": self.prob, "kinds": list(self.kinds), "steps": _steps(self.steps)}


@dataclass(frozen=True, slots=True)
class NavFailureRate:
    """Each base goal fails with probability ``rate``, ``after_s`` (a uniform range) after it began,
    reporting ``failure`` (the controller gave up, or it thinks it is stuck) and stopping the base."""

    rate: float
    failure: str = "timeout"  # "timeout" | "stuck"
    after_s: tuple[float, float] = (0.5, 3.0)
    steps: tuple[int, ...] | None = None
    kind = "nav_failure"

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "rate": self.rate, "failure": self.failure, "after_s": list(self.after_s),
                "steps": _steps(self.steps)}


@dataclass(frozen=True, slots=True)
class CameraDropout:
    """Between mission times ``from_s`` and ``until_s`` each capture is dropped with probability
    ``prob``: "stale" hands over the last good frame again (a frozen driver), "blank" a frame with
    no image and no depth."""

    prob: float = 1.0
    from_s: float = 0.0
    until_s: float = math.inf
    mode: str = "stale"  # "stale" | "blank"
    steps: tuple[int, ...] | None = None
    kind = "camera_dropout"

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "prob": self.prob, "from_s": self.from_s,
                "until_s": None if math.isinf(self.until_s) else self.until_s, "mode": self.mode,
                "steps": _steps(self.steps)}


Fault = BlockDoor | MoveObject | LabelNoise | NavFailureRate | CameraDropout
FAULT_TYPES: dict[str, type] = {cls.kind: cls for cls in (BlockDoor, MoveObject, LabelNoise, NavFailureRate, CameraDropout)}
NAV_FAILURES = {"timeout": NavFailure.TIMEOUT, "stuck": NavFailure.STUCK}
DROPOUT_MODES = ("stale", "blank")
LABEL_KINDS = ("object", "furniture")


def _steps(steps: tuple[int, ...] | None) -> list[int] | None:
    return None if steps is None else list(steps)


@dataclass(frozen=True, slots=True)
class FaultEvent:
    """Something a fault did (``source`` "fault"), or what the robot did about it ("robot")."""

    step: int
    sim_time_s: float  # mission time
    fault: str
    source: str
    message: str

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step, "sim_time_s": round(self.sim_time_s, 3), "fault": self.fault,
                "source": self.source, "message": self.message}


EventSink = Callable[[str, str, str], None]  # (fault kind, source, message)


# ---------------------------------------------------------------- service wrappers


class NoisyDetector:
    """Implements ``Detector`` over another one, flipping labels (``LabelNoise``)."""

    def __init__(self, inner: Detector, fault: LabelNoise, *, labels: dict[str, Sequence[str]],
                 rng: np.random.Generator, sink: EventSink) -> None:
        self.inner, self.fault, self.labels, self.rng, self.sink = inner, fault, labels, rng, sink
        self.flipped = 0
        self.seen = 0

    def detect(self, frame: CameraFrame) -> list[Detection]:
        out = []
        for det in self.inner.detect(frame):
            if det.kind in self.fault.kinds:
                self.seen += 1
                others = [label for label in self.labels.get(det.kind, ()) if label != det.label]
                if others and self.rng.random() < self.fault.prob:
                    label = others[int(self.rng.integers(len(others)))]
                    rest = tuple(s for s in det.scores[1:] if s[0] != label)
                    det = dataclasses.replace(det, label=label, scores=((label, det.confidence), *rest))
                    self.flipped += 1
            out.append(det)
        return out


class DroppingCamera:
    """Implements ``Camera`` over the head camera, dropping frames (``CameraDropout``)."""

    def __init__(self, inner: Camera, fault: CameraDropout, *, clock: Clock, rng: np.random.Generator,
                 sink: EventSink) -> None:
        self.inner, self.fault, self.clock, self.rng, self.sink = inner, fault, clock, rng, sink
        self.last: CameraFrame | None = None
        self.dropped = 0
        self.captured = 0
        self._in_window = False

    def capture(self) -> CameraFrame:
        now = self.clock.now_s
        window = self.fault.from_s <= now < self.fault.until_s
        if window != self._in_window:
            self._in_window = window
            what = f"dropping {self.fault.prob:.0%} of the frames ({self.fault.mode})" if window else "frames flow again"
            self.sink(self.fault.kind, "fault", f"camera: {what}")
        drop = window and self.rng.random() < self.fault.prob
        self.captured += 1
        if not drop:
            self.last = self.inner.capture()
            return self.last
        self.dropped += 1
        if self.fault.mode == "stale" and self.last is not None:
            return self.last
        frame = self.inner.capture() if self.last is None else self.last
        return dataclasses.replace(frame, rgb=np.zeros_like(frame.rgb), depth_m=np.zeros_like(frame.depth_m),
                                   instances=None if frame.instances is None else np.zeros_like(frame.instances),
                                   stamp_s=now)


class _AbortingGoal:
    """A base goal that gives up at ``fail_at_s`` if it is still going (``GoalHandle``)."""

    def __init__(self, inner: GoalHandle, *, fail_at_s: float, failure: NavFailure, clock: Clock,
                 on_abort: Callable[[], None]) -> None:
        self.inner, self.fail_at_s, self._failure, self.clock = inner, fail_at_s, failure, clock
        self.on_abort = on_abort
        self.aborted = False

    def _check(self) -> None:
        if not self.aborted and self.inner.status is GoalStatus.ACTIVE and self.clock.now_s >= self.fail_at_s:
            self.inner.cancel()  # the base stops where it is
            self.aborted = True
            self.on_abort()

    @property
    def status(self) -> GoalStatus:
        self._check()
        return GoalStatus.FAILED if self.aborted else self.inner.status

    @property
    def failure(self) -> NavFailure:
        self._check()
        return self._failure if self.aborted else self.inner.failure

    @property
    def feedback(self) -> str:
        return f"the base controller aborted the goal ({self._failure.value})" if self.aborted else self.inner.feedback

    def cancel(self) -> None:
        self.inner.cancel()


class FlakyBase:
    """Implements ``BaseController`` over the real base; goals fail at a rate (``NavFailureRate``)."""

    def __init__(self, inner: BaseController, fault: NavFailureRate, *, clock: Clock, rng: np.random.Generator,
                 sink: EventSink) -> None:
        self.inner, self.fault, self.clock, self.rng, self.sink = inner, fault, clock, rng, sink
        self.goals = 0
        self.aborted = 0
        self._last_aborted = False

    def pose(self) -> Pose2D:
        return self.inner.pose()

    @property
    def odometer_m(self) -> float:
        return self.inner.odometer_m

    def follow(self, path: Path2D, final_yaw_rad: float) -> GoalHandle:
        handle = self.inner.follow(path, final_yaw_rad)
        self.goals += 1
        if self._last_aborted:
            self._last_aborted = False
            pose = self.inner.pose()
            self.sink(self.fault.kind, "robot", f"base goal {self.goals} sent from ({pose.x_m:.2f}, {pose.y_m:.2f}) "
                      f"after the abort ({path.length_m:.1f} m)")
        if self.rng.random() >= self.fault.rate:
            return handle
        delay = float(self.rng.uniform(*self.fault.after_s))

        def aborted() -> None:
            self.aborted += 1
            self._last_aborted = True
            pose = self.inner.pose()
            self.sink(self.fault.kind, "fault", f"base goal {self.goals} aborted ({self.fault.failure}) "
                      f"{delay:.1f} s in, at ({pose.x_m:.2f}, {pose.y_m:.2f})")

        return _AbortingGoal(handle, fail_at_s=self.clock.now_s + delay, failure=NAV_FAILURES[self.fault.failure],
                             clock=self.clock, on_abort=aborted)

    def stop(self) -> None:
        self.inner.stop()

    def __getattr__(self, name: str) -> Any:  # e.g. the follower's replan counter, for benchmarks
        return getattr(self.inner, name)


# ---------------------------------------------------------------- the injector


class FaultInjector:
    """Applies a mission's faults step by step to one live session (``executive.compose.Session``)."""

    def __init__(self, session: Any, faults: Sequence[Fault], *, seed: int = 0) -> None:
        self.session = session
        self.faults = tuple(faults)
        self.rngs = [np.random.default_rng([seed, 7919, n]) for n in range(len(self.faults))]
        self.pending_doors = [n for n, f in enumerate(self.faults) if isinstance(f, BlockDoor)]
        self.events: list[FaultEvent] = []
        self.step = 0
        self._saved: dict[str, Any] = {}
        self._marks_seen = 0
        self._wrappers: list[tuple[Fault, Any]] = []

    # -- per step

    def begin_step(self, step: int) -> list[TickObserver]:
        """Stage this step's faults; the observers to pass to ``run_mission``."""
        from sim.faults import FaultError, move_object

        self.step = step
        services = self.session.services
        for fault in self.faults:
            if isinstance(fault, MoveObject) and fault.before_step == step:
                before = self._true_xy(fault.object_id)
                try:
                    placed = move_object(self.session.sim, fault.object_id, fault.to, at_m=fault.at_m)
                except FaultError as error:
                    self._emit(fault.kind, "fault", f"could not move {fault.object_id}: {error}")
                    continue
                x, y, _ = placed.position_m
                self._emit(fault.kind, "fault", f"{fault.object_id} moved from ({before[0]:.2f}, {before[1]:.2f}) "
                           f"to {fault.to} at ({x:.2f}, {y:.2f}); the map still has it where it was")
        self._saved = {"detector": services.detector, "camera": services.camera, "base": services.base}
        self._wrappers = []
        for n, fault in enumerate(self.faults):
            if not isinstance(fault, (LabelNoise, NavFailureRate, CameraDropout)):
                continue
            if fault.steps is not None and step not in fault.steps:
                continue
            self._wrap(fault, self.rngs[n])
        self._marks_seen = len(self._marks())
        self._check_doors()
        return [self._observe]

    def end_step(self) -> list[FaultEvent]:
        """Remove this step's wrappers (the world faults stay); the step's events."""
        services = self.session.services
        for fault, wrapper in self._wrappers:
            self._emit(fault.kind, "fault", _summary(wrapper))
        for name, value in self._saved.items():
            setattr(services, name, value)
        self._saved, self._wrappers = {}, []
        return [e for e in self.events if e.step == self.step]

    # -- internals

    def _wrap(self, fault: Fault, rng: np.random.Generator) -> None:
        services = self.session.services
        sink = self._emit
        if isinstance(fault, LabelNoise):
            if services.detector is None:
                self._emit(fault.kind, "fault", "no detector in this session: nothing to add noise to")
                return
            wrapper: Any = NoisyDetector(services.detector, fault, labels=_catalog_labels(), rng=rng, sink=sink)
            services.detector = wrapper
        elif isinstance(fault, CameraDropout):
            if services.camera is None:
                self._emit(fault.kind, "fault", "no camera in this session: nothing to drop")
                return
            wrapper = DroppingCamera(services.camera, fault, clock=services.clock, rng=rng, sink=sink)
            services.camera = wrapper
        else:
            wrapper = FlakyBase(services.base, fault, clock=services.clock, rng=rng, sink=sink)
            services.base = wrapper
        self._wrappers.append((fault, wrapper))

    def _observe(self, tick: int, sim_time_s: float) -> None:
        if self.pending_doors:
            self._check_doors()
        marks = self._marks()
        for mark in marks[self._marks_seen:]:
            self._emit("navigation", "robot",
                       f"stuck: obstacle marked at ({mark.x_m:.2f}, {mark.y_m:.2f}); replanning around it")
        self._marks_seen = len(marks)

    def _check_doors(self) -> None:
        from sim.faults import FaultError, block_door, find_door

        now = self.session.sim.now_s
        for n in list(self.pending_doors):
            fault = self.faults[n]
            assert isinstance(fault, BlockDoor)
            if now + 1e-9 < fault.at_s:
                continue
            try:
                name = block_door(self.session.sim, find_door(self.session.world, fault.door))
            except FaultError as error:
                self.pending_doors.remove(n)
                self._emit(fault.kind, "fault", f"could not block {list(fault.door)}: {error}")
                continue
            if name is None:
                continue  # the robot is in the doorway: block it once the robot is through
            self.pending_doors.remove(n)
            self._emit(fault.kind, "fault", f"door {fault.door[0]}-{fault.door[1]} blocked ({name})")

    def _marks(self) -> list[Any]:
        return list(getattr(self.session.services.planner, "marked", ()))

    def _true_xy(self, object_id: str) -> tuple[float, float]:
        sim = self.session.sim
        x, y, _ = sim.data.xpos[sim.model.body(object_id).id]
        return float(x), float(y)

    def _emit(self, fault: str, source: str, message: str) -> None:
        event = FaultEvent(self.step, float(self.session.sim.now_s), fault, source, message)
        log.info("step %d, %.1f s: %s (%s) %s", event.step, event.sim_time_s, fault, source, message)
        self.events.append(event)


def _summary(wrapper: Any) -> str:
    if isinstance(wrapper, NoisyDetector):
        return f"{wrapper.flipped} of {wrapper.seen} detections relabelled"
    if isinstance(wrapper, DroppingCamera):
        return f"{wrapper.dropped} of {wrapper.captured} frames dropped ({wrapper.fault.mode})"
    return f"{wrapper.aborted} of {wrapper.goals} base goals aborted"


def _catalog_labels() -> dict[str, list[str]]:
    from sim.catalog_loader import load_catalog

    catalog = load_catalog()
    return {"object": sorted(catalog.object_types), "furniture": sorted(catalog.furniture_types)}
