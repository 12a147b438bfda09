"""MapWhileMoving: every ``every_ticks`` ticks, one camera frame into the semantic map; never ends.

Usage: ``Parallel(policy=SuccessOnSelected([task]), children=[task, MapWhileMoving()])``.

Each capture renders a frame (``services.camera``), detects (``services.detector``) and fuses the
detections into ``services.semantic_map``. The surfaces in view are passed as negative evidence
to the passive-learning memory only when the head has not moved since the previous capture: a
frame taken mid-pan is still good for detections, not for "nothing is on that table". Writes
``path_key`` (where the robot was at each capture, for the map picture) and ``frames_key``.
Every ``merge_every_frames`` frames, pieces of furniture mapped apart from partial views are
fused (``SemanticMap.merge_furniture``) and minor object duplicates folded
(``SemanticMap.merge_objects``). Each update costs at most one render and one
detection; it returns RUNNING and never blocks.
"""

from __future__ import annotations

import time

import numpy as np
import py_trees
from py_trees.common import Access, Status

from executive import blackboard_keys as keys
from executive.services import Services, require, services_from_setup


class MapWhileMoving(py_trees.behaviour.Behaviour):
    def __init__(
        self,
        *,
        every_ticks: int = 3,
        merge_every_frames: int = 20,
        still_tolerance_rad: float = 0.01,
        negative_range_m: float = 2.2,
        path_key: str = keys.PERCEPTION_PATH,
        frames_key: str = keys.PERCEPTION_FRAMES,
        name: str = "Map while moving",
    ) -> None:
        super().__init__(name=name)
        if every_ticks < 1:
            raise ValueError(f"{name}: every_ticks must be >= 1, got {every_ticks}")
        self.every_ticks = every_ticks
        self.merge_every_frames = merge_every_frames
        self.still_tolerance_rad = still_tolerance_rad
        self.negative_range_m = negative_range_m
        self.path_key, self.frames_key = path_key, frames_key
        self.services: Services | None = None
        self.ticks = 0
        self.frames = 0
        self.skipped_frames = 0  # repeated (a frozen driver) or without depth: counted, not used
        self._last_stamp_s: float | None = None
        self.detect_wall_s = 0.0  # render + detection + integration, for the benchmarks
        self._last_angles: tuple[float, float] | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=path_key, access=Access.WRITE)
        self.bb.register_key(key=frames_key, access=Access.WRITE)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "camera", "detector", "semantic_map")

    def initialise(self) -> None:
        self.ticks = 0
        if not self.bb.exists(self.path_key):
            self.bb.set(self.path_key, [])

    def update(self) -> Status:
        assert self.services is not None, f"{self.name}: setup() was not called"
        services = self.services
        self.ticks += 1
        if (self.ticks - 1) % self.every_ticks:
            return Status.RUNNING
        started = time.perf_counter()
        frame = services.camera.capture()  # type: ignore[union-attr]
        stale = self._last_stamp_s is not None and frame.stamp_s <= self._last_stamp_s
        if stale or not np.any(frame.depth_m > 0.0):
            # A frame seen before says nothing new, and one without depth cannot place anything
            # (nor show that a surface is empty): skipped, so they count as no look at all.
            self.skipped_frames += 1
            self.feedback_message = f"frame skipped ({'repeated' if stale else 'no depth'}); {self.skipped_frames} so far"
            return Status.RUNNING
        self._last_stamp_s = frame.stamp_s
        detections = services.detector.detect(frame)  # type: ignore[union-attr]
        smap = services.semantic_map
        # Negative evidence only from near enough to see small things: a pencil missed from
        # across the room is not evidence that it has gone.
        in_view = smap.surfaces_in_view(frame, max_range_m=self.negative_range_m) if self._head_still() else None
        result = smap.integrate(detections, now_s=frame.stamp_s, surfaces_in_view=in_view)
        self.detect_wall_s += time.perf_counter() - started
        self.frames += 1
        if self.merge_every_frames and self.frames % self.merge_every_frames == 0:
            smap.merge_furniture()  # partial views of one piece, mapped apart, become one
            smap.merge_objects()  # fragments and misreadings beside a real object fold into it
        pose = services.base.pose()
        self.bb.get(self.path_key).append((pose.x_m, pose.y_m))
        self.bb.set(self.frames_key, self.frames)
        self.feedback_message = (
            f"frame {self.frames}: {len(detections)} detections, {len(result.created)} new; "
            f"map {len(smap.furniture)} furniture, {len(smap.objects)} objects"
        )
        return Status.RUNNING

    def _head_still(self) -> bool:
        head = self.services.head if self.services is not None else None
        if head is None:
            return True  # a fixed camera is always still
        angles = head.angles()
        last, self._last_angles = self._last_angles, angles
        return last is not None and max(abs(a - b) for a, b in zip(angles, last)) <= self.still_tolerance_rad
