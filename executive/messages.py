"""Messages exchanged between the executive and its backends.

Frozen slotted dataclasses with units in the field names; world frame per REP-103
(x east, y north, z up), angles in radians.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, slots=True)
class Pose2D:
    x_m: float
    y_m: float
    yaw_rad: float = 0.0

    def distance_to(self, other: Pose2D) -> float:
        return math.hypot(other.x_m - self.x_m, other.y_m - self.y_m)

    def as_list(self) -> list[float]:
        return [self.x_m, self.y_m, self.yaw_rad]


@dataclass(frozen=True, slots=True)
class Rect:
    """Axis-aligned rectangle in the world frame."""

    x_min_m: float
    y_min_m: float
    x_max_m: float
    y_max_m: float

    @property
    def center(self) -> tuple[float, float]:
        return ((self.x_min_m + self.x_max_m) / 2.0, (self.y_min_m + self.y_max_m) / 2.0)

    @property
    def width_m(self) -> float:
        return self.x_max_m - self.x_min_m

    @property
    def height_m(self) -> float:
        return self.y_max_m - self.y_min_m

    def contains(self, x_m: float, y_m: float, margin_m: float = 0.0) -> bool:
        return (
            self.x_min_m + margin_m <= x_m <= self.x_max_m - margin_m
            and self.y_min_m + margin_m <= y_m <= self.y_max_m - margin_m
        )


@dataclass(frozen=True, slots=True)
class Path2D:
    """A planned base path: waypoints (x, y) in metres, start first."""

    waypoints: tuple[tuple[float, float], ...]

    @property
    def length_m(self) -> float:
        pts = np.asarray(self.waypoints, dtype=float)
        if len(pts) < 2:
            return 0.0
        return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum())


class GoalStatus(enum.Enum):
    """Lifecycle of a long-running goal (a base path, an arm trajectory, a head scan)."""

    ACTIVE = "active"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"

    @property
    def done(self) -> bool:
        return self is not GoalStatus.ACTIVE


class NavFailure(str, enum.Enum):
    """Why navigation failed; written to the blackboard so recovery branches can choose."""

    NONE = "none"
    UNKNOWN_TARGET = "unknown_target"
    NO_GOAL_POSE = "no_goal_pose"
    START_OCCUPIED = "start_occupied"
    GOAL_OCCUPIED = "goal_occupied"
    OUT_OF_MAP = "out_of_map"
    NO_PATH = "no_path"
    STUCK = "stuck"
    TIMEOUT = "timeout"
    CANCELLED = "cancelled"


@dataclass(frozen=True, slots=True)
class PlanResult:
    path: Path2D | None
    failure: NavFailure = NavFailure.NONE
    message: str = ""
    cost: float = math.inf
    planning_time_s: float = 0.0

    @property
    def ok(self) -> bool:
        return self.path is not None


@dataclass(frozen=True, slots=True)
class Place:
    """A named place a command can refer to: a room or a piece of furniture."""

    kind: str  # "room" | "furniture"
    id: str
    type: str
    rect: Rect  # rooms: the room; furniture: its axis-aligned footprint
    pose: Pose2D | None = None  # furniture only: centre and yaw
    size_m: tuple[float, float, float] | None = None  # furniture only: length, width, height
    room_id: str | None = None


@dataclass(frozen=True, slots=True, eq=False)
class OccupancyGrid:
    """A 2-D occupancy grid.

    ``occupied[row, col]`` with row 0 at the *lowest* y (unlike the Nav2 image, whose first row
    is the top); ``origin_m`` is the world position of the lower-left corner of cell (0, 0).
    """

    occupied: np.ndarray  # bool, shape (rows, cols)
    resolution_m: float
    origin_m: tuple[float, float] = (0.0, 0.0)
    unknown: np.ndarray | None = field(default=None)  # bool mask of unknown cells, optional

    @property
    def shape(self) -> tuple[int, int]:
        return self.occupied.shape  # type: ignore[return-value]

    def world_to_cell(self, x_m: float, y_m: float) -> tuple[int, int]:
        """(row, col) of the cell containing the point; may lie outside the grid."""
        col = int(math.floor((x_m - self.origin_m[0]) / self.resolution_m))
        row = int(math.floor((y_m - self.origin_m[1]) / self.resolution_m))
        return row, col

    def cell_to_world(self, row: int, col: int) -> tuple[float, float]:
        """Centre of a cell."""
        return (
            self.origin_m[0] + (col + 0.5) * self.resolution_m,
            self.origin_m[1] + (row + 0.5) * self.resolution_m,
        )

    def in_bounds(self, row: int, col: int) -> bool:
        rows, cols = self.occupied.shape
        return 0 <= row < rows and 0 <= col < cols


GROUNDING_KINDS = ("object", "furniture", "room", "need", "category", "unknown")


@dataclass(frozen=True, slots=True)
class Grounding:
    """A word or phrase tied to an ontology class, or marked unknown with its nearest classes.

    Class names are the catalog type names for rooms, furniture and objects ("living_room",
    "bedside_table", "soda_can"), CamelCase for categories ("Drink") and snake_case for needs
    ("thirst", "cleaning_spill").
    """

    term: str  # as said, normalised: lower-case, singular
    kind: str  # one of GROUNDING_KINDS
    ontology_class: str | None  # None when unknown
    score: float  # 1.0 for a label match, cosine similarity for an embedding match
    nearest: tuple[tuple[str, float], ...] = ()  # the best classes by similarity, best first

    @property
    def known(self) -> bool:
        return self.ontology_class is not None


@dataclass(frozen=True, slots=True)
class RoomLabel:
    """The room type inferred from what was seen in a room, with a confidence."""

    label: str  # a room type, or "unknown"
    confidence: float
    distribution: tuple[tuple[str, float], ...] = ()  # room type -> probability, best first


@dataclass(frozen=True, slots=True, eq=False)
class CameraFrame:
    """One RGB-D frame from the head camera, with what is needed to put pixels in the world.

    ``camera_to_world`` is a 4x4 transform in the optical convention (x right, y down,
    z forward). ``instances`` holds class-agnostic instance ids per pixel (0 for the house's
    structure — floor and walls — and for nothing; never a label), standing in for panoptic
    segmentation.
    """

    rgb: np.ndarray  # (H, W, 3) uint8
    depth_m: np.ndarray  # (H, W) float32, metres along the optical axis; 0 where nothing
    instances: np.ndarray | None  # (H, W) int32
    fx: float
    fy: float
    cx: float
    cy: float
    camera_to_world: np.ndarray  # (4, 4) float64
    stamp_s: float

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return int(self.rgb.shape[1]), int(self.rgb.shape[0])


@dataclass(frozen=True, slots=True)
class Detection:
    """Something the detector found in one frame, in the world frame."""

    label: str  # a catalog type name (or "unknown")
    confidence: float  # the classifier's probability for ``label``
    kind: str  # "object" | "furniture"
    position_m: tuple[float, float, float]  # centroid of its points, world frame
    size_m: tuple[float, float, float]  # extent of its points along world x, y, z
    pixel_box: tuple[int, int, int, int]  # u_min, v_min, u_max, v_max
    stamp_s: float
    scores: tuple[tuple[str, float], ...] = ()  # the classifier's top labels, best first
    # middle of its points' bounding box (``position_m`` +- ``size_m``/2 is not the box: the
    # centroid of a table's points sits near its top, where most of them are); None: unknown
    box_center_m: tuple[float, float, float] | None = None
