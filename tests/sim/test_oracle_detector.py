"""The oracle: ground-truth labels for what is really visible, with optional noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.protocols import Detector
from sim.camera import HeadCamera
from sim.oracle_detector import OracleDetector, OracleNoise
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face


@pytest.fixture(scope="module")
def scene():
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    face(session, (8.3, 10.3, 0.75), distance_m=1.1, bearing_rad=-math.pi / 2)
    return session, camera.capture()


def test_labels_and_positions_match_ground_truth(scene) -> None:
    session, frame = scene
    oracle = OracleDetector(session.model, session.data, session.world, rng=np.random.default_rng(0))
    assert isinstance(oracle, Detector)
    detections = oracle.detect(frame)
    found = dict(zip(oracle.last_ids, detections))
    for obj in session.world.objects:
        if obj.support == "table_a":
            detection = found[obj.id]
            assert detection.label == obj.type and detection.kind == "object"
            truth = session.data.body(obj.id).xpos
            assert np.linalg.norm(np.asarray(detection.position_m)[:2] - truth[:2]) < 0.05
    assert found["table_a"].label == "table" and found["table_a"].kind == "furniture"
    assert all(world_id in {o.id for o in session.world.objects} | {f.id for f in session.world.furniture}
               for world_id in oracle.last_ids)
    assert "table_d" not in found  # another room: not in view


def test_noise_flips_within_kind_and_drops(scene) -> None:
    session, frame = scene
    clean = OracleDetector(session.model, session.data, session.world, rng=np.random.default_rng(0))
    truth = {d.label for d in clean.detect(frame)}
    noisy = OracleDetector(session.model, session.data, session.world, rng=np.random.default_rng(0),
                           noise=OracleNoise(label_flip_prob=1.0, position_sigma_m=0.1))
    detections = noisy.detect(frame)
    assert len(detections) == len(clean.last_ids)
    for world_id, detection in zip(noisy.last_ids, detections):
        true_type = next(x.type for x in (*session.world.objects, *session.world.furniture) if x.id == world_id)
        assert detection.label != true_type and detection.confidence == 0.0
    dropping = OracleDetector(session.model, session.data, session.world, rng=np.random.default_rng(0),
                              noise=OracleNoise(dropout_prob=1.0))
    assert dropping.detect(frame) == [] and truth
    with pytest.raises(ValueError):
        OracleNoise(label_flip_prob=1.5)


def test_same_seed_same_noise(scene) -> None:
    session, frame = scene
    noise = OracleNoise(label_flip_prob=0.3, position_sigma_m=0.05, dropout_prob=0.2)
    runs = [OracleDetector(session.model, session.data, session.world, noise=noise,
                           rng=np.random.default_rng(5)).detect(frame) for _ in range(2)]
    assert runs[0] == runs[1]
