"""Cognitive attention and subtraction: RANSAC plane, points above it, Euclidean clusters."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import CameraFrame
from perception.surface_segmentation import (
    SurfaceHypothesis,
    SurfaceSegmenter,
    euclidean_clusters,
    points_in_polygon,
    surface_in_view,
)
from sim.camera import HeadCamera
from sim.session import MujocoSession
from sim.world_file import load_world
from tests.rendered_views import face

TABLE = "table_a"


@pytest.fixture(scope="module")
def scene() -> tuple[MujocoSession, CameraFrame]:
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    item = session.world.furniture_by_id(TABLE)
    face(session, (item.pose.x_m, item.pose.y_m, item.size_m[2]), distance_m=1.1, bearing_rad=-math.pi / 2)
    return session, camera.capture()


def table_hypothesis(session: MujocoSession, *, with_height: bool = True) -> SurfaceHypothesis:
    item = session.world.furniture_by_id(TABLE)
    return SurfaceHypothesis.from_box((item.pose.x_m, item.pose.y_m), item.size_m[:2],
                                      yaw_rad=item.pose.yaw_rad,
                                      height_m=item.size_m[2] if with_height else None, id=TABLE)


def assert_one_proposal_per_object(session: MujocoSession, proposals: list) -> None:
    truth = {o.id: session.data.body(o.id).xpos[:2] for o in session.world.objects if o.support == TABLE}
    centres = np.array([p.centroid_m[:2] for p in proposals])
    assert len(proposals) == len(truth)
    for object_id, xy in truth.items():
        distances = np.linalg.norm(centres - xy, axis=1)
        assert distances.min() < 0.05, (object_id, distances.min())
    # and no proposal claims two objects
    nearest = {int(np.argmin(np.linalg.norm(centres - xy, axis=1))) for xy in truth.values()}
    assert len(nearest) == len(truth)


@pytest.mark.parametrize("with_height", [True, False])
def test_plane_and_objects_on_a_known_surface(scene, with_height: bool) -> None:
    session, frame = scene
    hypothesis = table_hypothesis(session, with_height=with_height)
    assert surface_in_view(frame, hypothesis)
    result = SurfaceSegmenter(rng=np.random.default_rng(0)).segment(frame, hypothesis)
    assert result.skipped is None
    assert result.plane.height_m == pytest.approx(0.75, abs=0.01)
    assert_one_proposal_per_object(session, result.proposals)
    for proposal in result.proposals:
        assert proposal.kind == "object" and proposal.support_height_m == pytest.approx(0.75, abs=0.01)
        u0, v0, u1, v1 = proposal.crop_box
        assert 0 <= u0 <= u1 < 320 and 0 <= v0 <= v1 < 240
        assert proposal.mask[v0:v1 + 1, u0:u1 + 1].any() and not proposal.mask[:v0].any()


def test_dominant_plane_without_a_hypothesis(scene) -> None:
    session, frame = scene
    result = SurfaceSegmenter(rng=np.random.default_rng(1)).segment(frame, None)
    assert result.plane.height_m == pytest.approx(0.75, abs=0.01)
    lo, hi = result.footprint_xy.min(axis=0), result.footprint_xy.max(axis=0)
    assert lo == pytest.approx([7.7, 9.9], abs=0.08) and hi == pytest.approx([8.9, 10.7], abs=0.08)
    assert_one_proposal_per_object(session, result.proposals)


def test_same_seed_same_result(scene) -> None:
    session, frame = scene
    runs = [SurfaceSegmenter(rng=np.random.default_rng(7)).segment(frame, None) for _ in range(2)]
    assert runs[0].plane.offset == runs[1].plane.offset
    assert [p.centroid_m for p in runs[0].proposals] == [p.centroid_m for p in runs[1].proposals]


def test_frames_without_depth_or_surface_are_skipped_and_counted(scene) -> None:
    session, frame = scene
    segmenter = SurfaceSegmenter(rng=np.random.default_rng(0))
    blind = CameraFrame(frame.rgb, np.zeros_like(frame.depth_m), frame.instances, frame.fx,
                        frame.fy, frame.cx, frame.cy, frame.camera_to_world, frame.stamp_s)
    assert segmenter.segment(blind, None).skipped == "no_depth"
    elsewhere = SurfaceHypothesis.from_box((2.3, 3.0), (1.2, 0.8), height_m=0.75)  # table_d
    assert not surface_in_view(frame, elsewhere)
    assert segmenter.segment(frame, elsewhere).skipped == "no_surface"
    assert segmenter.stats.skipped == {"no_depth": 1, "no_surface": 1}
    assert segmenter.stats.frames == 2 and segmenter.stats.segmented == 0


def test_ransac_recovers_a_slightly_tilted_noisy_plane() -> None:
    rng = np.random.default_rng(3)
    xy = rng.uniform(-0.5, 0.5, (2000, 2))
    z = 0.8 + 0.05 * xy[:, 0] + rng.normal(0, 0.002, 2000)
    clutter = rng.uniform([-0.5, -0.5, 0.8], [0.5, 0.5, 1.2], (600, 3))
    points = np.vstack([np.column_stack([xy, z]), clutter])
    plane = SurfaceSegmenter(rng=np.random.default_rng(0)).fit_plane(points, centre_xy=np.zeros(2))
    assert plane.height_m == pytest.approx(0.8, abs=0.003)
    assert plane.normal[2] > 0.99 and plane.inliers >= 1900


def test_clusters_and_polygons() -> None:
    a = np.random.default_rng(0).normal([0, 0, 0], 0.005, (50, 3))
    b = a + [0.1, 0, 0]
    labels = euclidean_clusters(np.vstack([a, b]), 0.02)
    assert len(set(labels[:50])) == 1 and len(set(labels[50:])) == 1 and labels[0] != labels[50]
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    inside = points_in_polygon(np.array([[0.5, 0.5], [1.5, 0.5], [0.99, 0.01], [-0.1, 0.5]]), square)
    assert inside.tolist() == [True, False, True, False]
