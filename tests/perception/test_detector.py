"""ProposalDetector: both proposal routes, an injected classifier, world-frame detections, and the
robot's own body left out."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import CameraFrame
from executive.protocols import Detector
from perception.detector import ProposalDetector
from perception.surface_segmentation import SurfaceHypothesis
from sim.camera import HeadCamera
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face, place_robot


class RecordingClassifier:
    """A test double: labels every crop '<kind>_thing' and records what it was shown."""

    def __init__(self) -> None:
        self.calls: list[tuple[str, list[tuple[int, ...]]]] = []

    def __call__(self, crops: list[np.ndarray], kind: str) -> list[list[tuple[str, float]]]:
        self.calls.append((kind, [c.shape for c in crops]))
        return [[("other", 0.2), (f"{kind}_thing", 0.7), ("third", 0.1)] for _ in crops]


@pytest.fixture(scope="module")
def scene():
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    face(session, (8.3, 10.3, 0.75), distance_m=1.1, bearing_rad=-math.pi / 2)
    return session, camera.capture()


def table_objects(session: MujocoSession) -> np.ndarray:
    return np.array([session.data.body(o.id).xpos for o in session.world.objects
                     if o.support == "table_a"])


@pytest.mark.parametrize("with_map", [False, True])
def test_objects_and_furniture_detected_where_they_are(scene, with_map: bool) -> None:
    session, frame = scene
    classifier = RecordingClassifier()
    surfaces = [SurfaceHypothesis.from_box((8.3, 10.3), (1.2, 0.8), height_m=0.75, id="furn_0"),
                SurfaceHypothesis.from_box((2.3, 3.0), (1.2, 0.8), height_m=0.75, id="furn_1")]
    detector = ProposalDetector(classifier, rng=np.random.default_rng(0),
                                surfaces=(lambda: surfaces) if with_map else None)
    assert isinstance(detector, Detector)
    detections = detector.detect(frame)
    objects = [d for d in detections if d.kind == "object"]
    furniture = [d for d in detections if d.kind == "furniture"]
    assert {kind for kind, _ in classifier.calls} == {"object", "furniture"}
    assert all(d.label == f"{d.kind}_thing" and d.confidence == pytest.approx(0.7) for d in detections)
    assert detections[0].scores[0][0].endswith("_thing") and len(detections[0].scores) == 3
    truth = table_objects(session)
    assert len(objects) == len(truth)
    for position in truth:
        nearest = min(np.linalg.norm(np.asarray(d.position_m)[:2] - position[:2]) for d in objects)
        assert nearest < 0.05
    assert all(0.75 < d.position_m[2] < 1.0 for d in objects)
    assert any(abs(d.position_m[0] - 8.3) < 0.15 and abs(d.position_m[1] - 10.3) < 0.3 for d in furniture)
    assert all(d.stamp_s == frame.stamp_s for d in detections)


def test_frame_without_depth_is_skipped_and_counted(scene) -> None:
    _, frame = scene
    detector = ProposalDetector(RecordingClassifier(), rng=np.random.default_rng(0))
    blind = CameraFrame(frame.rgb, np.zeros_like(frame.depth_m), frame.instances, frame.fx,
                        frame.fy, frame.cx, frame.cy, frame.camera_to_world, frame.stamp_s)
    assert detector.detect(blind) == []
    assert detector.stats.skipped == {"no_depth": 1} and detector.stats.frames == 1


def test_classifier_must_answer_every_crop(scene) -> None:
    _, frame = scene
    detector = ProposalDetector(lambda crops, kind: [], rng=np.random.default_rng(0))
    with pytest.raises(ValueError, match="results for"):
        detector.detect(frame)


def test_the_robots_own_base_and_arm_are_not_objects() -> None:
    # Looking steeply down and to the side, the table's top is out of view, so the frame's
    # dominant plane is the base's top with its front marker standing on it.
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    place_robot(session, 2.0, 1.5, 0.0, pan_rad=2.0, tilt_rad=1.3)
    frame = camera.capture()
    blind_to_self = ProposalDetector(RecordingClassifier(), rng=np.random.default_rng(0), self_radius_m=0.0)
    on_base = [p for p in blind_to_self.propose(frame) if p.kind == "object"]
    assert on_base and all(math.dist(p.centroid_m[:2], (2.0, 1.5)) < 0.3 for p in on_base)  # the scene shows it
    detector = ProposalDetector(RecordingClassifier(), rng=np.random.default_rng(0))
    assert all(detector.on_robot(frame, p) for p in on_base)
    assert [p for p in detector.propose(frame) if p.kind == "object"] == []
    assert detector.stats.rejected == {"on_robot": len(on_base)}
    with pytest.raises(ValueError, match="self_radius_m"):
        ProposalDetector(RecordingClassifier(), rng=np.random.default_rng(0), self_radius_m=-0.1)
