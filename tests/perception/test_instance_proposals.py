"""Furniture proposals from instance masks; small things on surfaces are left out."""

from __future__ import annotations

import math

import numpy as np
import pytest

from perception.instance_proposals import InstanceProposer, principal_extents_xy
from sim.camera import HeadCamera
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face


@pytest.fixture(scope="module")
def scene():
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    face(session, (8.3, 10.3, 0.75), distance_m=1.1, bearing_rad=-math.pi / 2)
    return session, camera.capture()


def test_table_is_a_proposal_and_its_objects_are_not(scene) -> None:
    session, frame = scene
    proposals = InstanceProposer().propose(frame)
    by_body = {p.instance_id: p for p in proposals}
    table = session.model.body("table_a").id
    assert table in by_body
    proposal = by_body[table]
    assert proposal.kind == "furniture"
    assert proposal.centroid_m[0] == pytest.approx(8.3, abs=0.15)
    assert proposal.points_m[:, 2].max() == pytest.approx(0.75, abs=0.01)
    assert proposal.mask.sum() > 1000 and proposal.mask[proposal.crop_box[1]:].any()
    objects = {session.model.body(o.id).id for o in session.world.objects}
    assert not objects & set(by_body)
    assert all(p.kind == "furniture" for p in proposals)


def test_size_rule() -> None:
    proposer = InstanceProposer()
    rng = np.random.default_rng(0)
    tray = rng.uniform([-0.2, -0.14, 0.75], [0.2, 0.14, 0.78], (200, 3))
    yaw = math.radians(35)
    rot = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    tray[:, :2] = tray[:, :2] @ rot.T  # yawed: its world-axis extents exceed 0.42 m
    assert np.ptp(tray[:, 0]) > 0.4 and not proposer.is_furniture(tray)
    chair_back = rng.uniform([0, 0, 0.5], [0.45, 0.05, 0.9], (200, 3))
    assert proposer.is_furniture(chair_back)
    stool_leg = rng.uniform([0, 0, 0.0], [0.05, 0.05, 0.3], (200, 3))
    assert proposer.is_furniture(stool_leg)  # touches the floor
    major, minor = principal_extents_xy(tray[:, :2])
    assert major == pytest.approx(0.4, abs=0.02) and minor == pytest.approx(0.28, abs=0.02)


def test_frames_without_instances_or_depth_are_skipped(scene) -> None:
    session, frame = scene
    from executive.messages import CameraFrame
    proposer = InstanceProposer()
    none = CameraFrame(frame.rgb, frame.depth_m, None, frame.fx, frame.fy, frame.cx, frame.cy,
                       frame.camera_to_world, frame.stamp_s)
    blind = CameraFrame(frame.rgb, np.zeros_like(frame.depth_m), frame.instances, frame.fx,
                        frame.fy, frame.cx, frame.cy, frame.camera_to_world, frame.stamp_s)
    assert proposer.propose(none) == [] and proposer.propose(blind) == []
    assert proposer.skipped == {"no_instances": 1, "no_depth": 1}
