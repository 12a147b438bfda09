"""The catalog of room, furniture and object types that world files refer to.

Loaded once from the package data in ``sim/catalog/*.yaml`` and validated on load; see the
comments at the top of each YAML file for the meaning of the part fields.

    catalog = load_catalog()
    catalog.furniture_types["table"].support_height
"""

from __future__ import annotations

import functools
import importlib.resources
import math
from dataclasses import dataclass
from typing import Any

import yaml

SHAPES = ("box", "cylinder", "sphere", "capsule")
AXES = ("x", "y", "z")
_SIZE_LENGTHS = {"box": 3, "cylinder": 2, "sphere": 1, "capsule": 2}
_FURNITURE_SIZE_LENGTH = 3


class CatalogError(ValueError):
    """The package catalog itself is malformed (a bug in errand, not in a world file)."""


@dataclass(frozen=True, slots=True)
class Primitive:
    """One geom of a compound. Units depend on the owner: fractions (furniture) or metres."""

    name: str
    shape: str  # box | cylinder | sphere | capsule
    pos: tuple[float, float, float]
    size: tuple[float, ...]
    rgba: tuple[float, float, float, float]
    axis: str = "z"


@dataclass(frozen=True, slots=True)
class RoomType:
    name: str
    floor_rgba: tuple[float, float, float, float]
    labels: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class FurnitureType:
    """Parts are fractions of the instance size [length, width, height]."""

    name: str
    parts: tuple[Primitive, ...]
    default_size_m: tuple[float, float, float]
    support_height: float  # fraction of the height where objects rest
    support_rect: tuple[float, float, float, float]  # fractions of the footprint
    labels: tuple[str, ...]


@dataclass(frozen=True, slots=True)
class ObjectType:
    """Parts are in metres, origin at the centre of the footprint on the resting surface."""

    name: str
    parts: tuple[Primitive, ...]
    mass_kg: float
    labels: tuple[str, ...]
    footprint_m: tuple[float, float, float, float]  # x_min, y_min, x_max, y_max of the parts
    height_m: float


@dataclass(frozen=True, slots=True)
class Catalog:
    room_types: dict[str, RoomType]
    furniture_types: dict[str, FurnitureType]
    object_types: dict[str, ObjectType]


def primitive_half_extents(part: Primitive) -> tuple[float, float, float]:
    """Half extents along x, y, z of a metric primitive's bounding box."""
    if part.shape == "box":
        return (part.size[0] / 2, part.size[1] / 2, part.size[2] / 2)
    if part.shape == "sphere":
        r = part.size[0]
        return (r, r, r)
    radius, length = part.size
    along = length / 2 + (radius if part.shape == "capsule" else 0.0)
    half = [radius, radius, radius]
    half[AXES.index(part.axis)] = along
    return (half[0], half[1], half[2])


def primitive_volume_m3(part: Primitive) -> float:
    if part.shape == "box":
        return part.size[0] * part.size[1] * part.size[2]
    if part.shape == "sphere":
        return 4.0 / 3.0 * math.pi * part.size[0] ** 3
    radius, length = part.size
    volume = math.pi * radius**2 * length
    if part.shape == "capsule":
        volume += 4.0 / 3.0 * math.pi * radius**3
    return volume


def _floats(value: Any, length: int | None, where: str) -> tuple[float, ...]:
    if not isinstance(value, list) or (length is not None and len(value) != length):
        raise CatalogError(f"{where}: expected a list of {length} numbers, got {value!r}")
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
        raise CatalogError(f"{where}: expected numbers, got {value!r}")
    return tuple(float(v) for v in value)


def _rgba(entry: dict[str, Any], where: str) -> tuple[float, float, float, float]:
    if "rgba" in entry:
        r, g, b, a = _floats(entry["rgba"], 4, f"{where}.rgba")
    else:
        r, g, b = _floats(entry.get("rgb"), 3, f"{where}.rgb")
        a = 1.0
    return (r, g, b, a)


def _labels(entry: dict[str, Any], name: str, where: str) -> tuple[str, ...]:
    labels = entry.get("labels", [])
    if not isinstance(labels, list) or not all(isinstance(s, str) for s in labels):
        raise CatalogError(f"{where}.labels: expected a list of strings")
    spoken = name.replace("_", " ")
    return tuple(dict.fromkeys([spoken, *labels]))


def _parts(entries: Any, where: str, *, fractional: bool) -> tuple[Primitive, ...]:
    if not isinstance(entries, list) or not entries:
        raise CatalogError(f"{where}.parts: expected a non-empty list")
    parts: list[Primitive] = []
    for i, entry in enumerate(entries):
        at = f"{where}.parts[{i}]"
        shape = entry.get("shape")
        if shape not in SHAPES:
            raise CatalogError(f"{at}.shape: expected one of {', '.join(SHAPES)}, got {shape!r}")
        axis = entry.get("axis", "z")
        if axis not in AXES or (fractional and axis != "z"):
            raise CatalogError(f"{at}.axis: expected {'z' if fractional else 'x, y or z'}")
        length = _FURNITURE_SIZE_LENGTH if fractional else _SIZE_LENGTHS[shape]
        size = _floats(entry.get("size"), length, f"{at}.size")
        if min(size) <= 0:
            raise CatalogError(f"{at}.size: must be positive")
        pos = _floats(entry.get("pos"), 3, f"{at}.pos")
        name = entry.get("name")
        if not isinstance(name, str) or any(p.name == name for p in parts):
            raise CatalogError(f"{at}.name: expected a unique part name, got {name!r}")
        parts.append(Primitive(name, shape, (pos[0], pos[1], pos[2]), size, _rgba(entry, at), axis))
    return tuple(parts)


def _object_type(name: str, entry: dict[str, Any]) -> ObjectType:
    where = f"objects.yaml: {name}"
    parts = _parts(entry.get("parts"), where, fractional=False)
    mass = entry.get("mass")
    if not isinstance(mass, (int, float)) or not 0 < mass < 20:
        raise CatalogError(f"{where}.mass: expected a mass in kg (0, 20), got {mass!r}")
    lows, highs = [], []
    for part in parts:
        half = primitive_half_extents(part)
        lows.append(tuple(p - h for p, h in zip(part.pos, half)))
        highs.append(tuple(p + h for p, h in zip(part.pos, half)))
    bottom = min(low[2] for low in lows)
    if abs(bottom) > 1e-6:
        raise CatalogError(f"{where}: the lowest part must touch z = 0, lowest is {bottom:.4f}")
    flat = [
        p
        for p, low in zip(parts, lows)
        if abs(low[2]) < 1e-6 and (p.shape == "box" or (p.shape == "cylinder" and p.axis == "z"))
    ]
    if not flat:
        raise CatalogError(f"{where}: needs a flat bottom (a box or upright cylinder at z = 0)")
    footprint = (
        min(low[0] for low in lows),
        min(low[1] for low in lows),
        max(high[0] for high in highs),
        max(high[1] for high in highs),
    )
    height = max(high[2] for high in highs)
    extent = max(footprint[2] - footprint[0], footprint[3] - footprint[1], height)
    if not 0.01 <= extent <= 0.40 + 1e-9:
        raise CatalogError(f"{where}: largest extent {extent:.3f} m is outside 1-40 cm")
    return ObjectType(name, parts, float(mass), _labels(entry, name, where), footprint, height)


def _furniture_type(name: str, entry: dict[str, Any]) -> FurnitureType:
    where = f"furniture.yaml: {name}"
    parts = _parts(entry.get("parts"), where, fractional=True)
    size = _floats(entry.get("default_size"), 3, f"{where}.default_size")
    support = entry.get("support_height")
    if not isinstance(support, (int, float)) or not 0 < support <= 1:
        raise CatalogError(f"{where}.support_height: expected a fraction in (0, 1]")
    rect = _floats(entry.get("support_rect", [-0.5, -0.5, 0.5, 0.5]), 4, f"{where}.support_rect")
    if not (-0.5 <= rect[0] < rect[2] <= 0.5 and -0.5 <= rect[1] < rect[3] <= 0.5):
        raise CatalogError(f"{where}.support_rect: expected fractions within the footprint")
    return FurnitureType(
        name,
        parts,
        (size[0], size[1], size[2]),
        float(support),
        (rect[0], rect[1], rect[2], rect[3]),
        _labels(entry, name, where),
    )


def _room_type(name: str, entry: dict[str, Any]) -> RoomType:
    where = f"rooms.yaml: {name}"
    r, g, b = _floats(entry.get("floor_rgb"), 3, f"{where}.floor_rgb")
    return RoomType(name, (r, g, b, 1.0), _labels(entry, name, where))


def _read(filename: str) -> dict[str, Any]:
    text = importlib.resources.files("sim.catalog").joinpath(filename).read_text("utf-8")
    data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    if not isinstance(data, dict):
        raise CatalogError(f"{filename}: expected a mapping of type names")
    return data


@functools.cache
def load_catalog() -> Catalog:
    """The package catalog, validated; cached (the dataclasses are frozen)."""
    return Catalog(
        room_types={k: _room_type(k, v) for k, v in _read("rooms.yaml").items()},
        furniture_types={k: _furniture_type(k, v) for k, v in _read("furniture.yaml").items()},
        object_types={k: _object_type(k, v) for k, v in _read("objects.yaml").items()},
    )
