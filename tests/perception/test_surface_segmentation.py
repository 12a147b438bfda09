"""Cognitive attention and subtraction: RANSAC plane, points above it, Euclidean clusters, and the
shape rules that keep what cannot be an object standing on the surface out of the proposals."""

from __future__ import annotations

import math

import numpy as np
import pytest

from executive.messages import CameraFrame
from perception.surface_segmentation import (
    Plane,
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


LEVEL = Plane(np.array([0.0, 0.0, 1.0]), -0.75, 0.75, 1000)


def _box(lo: tuple[float, float, float], hi: tuple[float, float, float], n: int = 400) -> np.ndarray:
    return np.random.default_rng(0).uniform(lo, hi, (n, 3))


def _tilted(degrees: float) -> Plane:
    """A plane through (0, 0, 0.75) that sinks towards +x, as RANSAC may fit a level top."""
    t = math.radians(degrees)
    normal = np.array([math.sin(t), 0.0, math.cos(t)])
    return Plane(normal, float(-normal @ [0.0, 0.0, 0.75]), 0.75, 1000)


@pytest.mark.parametrize("points, plane, reason", [
    # a patch of the top itself, clearing a slightly tilted plane on its low side
    (_box((0.30, 0.0, 0.75), (0.40, 0.1, 0.75)), _tilted(3.0), "flush"),
    (_box((0.30, 0.0, 0.7545), (0.40, 0.02, 0.756)), _tilted(3.0), None),  # a fork there (6 mm)
    # the upper part of something hidden below, seen over an occluder
    (_box((0.0, 0.0, 0.89), (0.02, 0.03, 0.92)), LEVEL, "floating"),
    (_box((0.0, 0.0, 0.80), (0.08, 0.08, 0.92)), LEVEL, None),  # seen over an occluder, but low
    # cut by the band's ceiling (0.40 m): taller than any catalog object
    (_box((0.0, 0.0, 0.755), (0.2, 0.05, 1.148)), LEVEL, "ceiling"),
    (_box((0.0, 0.0, 0.755), (0.38, 0.18, 1.12)), LEVEL, None),  # a monitor, 0.37 m
    # a vertical plane: the wall behind the surface
    (_box((1.0, 0.0, 0.755), (1.0, 0.3, 0.95)), LEVEL, "sheet"),
    (_box((1.0, 0.0, 0.755), (1.0, 0.3, 0.757)), LEVEL, None),  # a flat strip of a board's top
    (_box((1.0, 0.0, 0.755), (1.04, 0.06, 0.88)), LEVEL, None),  # a juice box, its top seen
])
def test_implausible_clusters_are_named(points: np.ndarray, plane: Plane, reason: str | None) -> None:
    assert SurfaceSegmenter(rng=np.random.default_rng(0)).implausible(points, plane) == reason


def test_the_wall_above_a_desk_is_no_object_but_the_things_on_it_are() -> None:
    session = MujocoSession(load_world("seed_apartment"))
    camera = HeadCamera(session.model, session.data, clock=session)
    desk = session.world.furniture_by_id("desk_1")  # its back is flush with the office's north wall
    face(session, (desk.pose.x_m, desk.pose.y_m, desk.size_m[2]), distance_m=1.3, bearing_rad=-math.pi / 2)
    frame = camera.capture()
    top = SurfaceHypothesis.from_box((desk.pose.x_m, desk.pose.y_m), desk.size_m[:2], height_m=desk.size_m[2])
    wall_y = desk.pose.y_m + desk.size_m[1] / 2

    def at_wall(proposals: list) -> list:
        return [p for p in proposals if abs(p.centroid_m[1] - wall_y) < 0.02 and p.extent_m[1] < 0.005]

    lenient = SurfaceSegmenter(rng=np.random.default_rng(0), ceiling_margin_m=-1.0, sheet_thickness_m=0.0)
    before = lenient.segment(frame, top).proposals
    assert len(at_wall(before)) == 1 and at_wall(before)[0].extent_m[2] > 0.3  # the scene shows it
    segmenter = SurfaceSegmenter(rng=np.random.default_rng(0))
    after = segmenter.segment(frame, top).proposals
    assert at_wall(after) == [] and sum(segmenter.stats.rejected.values()) == 1
    assert len(after) == len(before) - 1 and len(after) >= 3  # the desk's things stay
