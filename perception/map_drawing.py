"""The semantic map as a picture: grid, rooms with labels, furniture, objects, the robot's path.

Usage: ``png = draw_semantic_map(grid, smap.to_json(), path_xy=[(5, 1.5), ...])`` -> PNG bytes;
``inspected=["furn_3", "furn_7"]`` also numbers those surfaces 1, 2, ... in the order inspected
(``inspection_markers`` says where the numbers go).

Drawn with matplotlib's Agg backend (no display needed), world axes in metres, north up.
"""

from __future__ import annotations

import io
from collections.abc import Mapping, Sequence
from typing import Any, NamedTuple

import numpy as np

from executive.messages import OccupancyGrid

_ROOM_COLOURS = ["#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
                 "#b3de69", "#fccde5", "#bc80bd", "#ccebc5", "#ffed6f", "#d9d9d9"]


def _short(label: str, limit: int = 12) -> str:
    text = label.replace("_", " ")
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _label_spot(room: Mapping[str, Any], doc: Mapping[str, Any]) -> tuple[float, float]:
    """A point inside the room, away from its furniture and objects, for the room's label."""
    from matplotlib.path import Path as MplPath

    cx, cy = room["mbr"]["center"]
    poly = room.get("polygon") or []
    if len(poly) < 3:
        return cx, cy
    sx, sy = room["mbr"]["size"]
    gx, gy = np.meshgrid(np.linspace(-0.35, 0.35, 15) * sx + cx, np.linspace(-0.35, 0.35, 15) * sy + cy)
    candidates = np.stack([gx.ravel(), gy.ravel()], axis=1)
    candidates = candidates[MplPath(np.asarray(poly, dtype=float)).contains_points(candidates)]
    if len(candidates) == 0:
        return cx, cy
    clutter = [(*f["pose"][:2], 0.5 * float(np.hypot(*f["size"][:2]))) for f in doc.get("furniture", [])]
    clutter += [(*o["position"][:2], 0.1) for o in doc.get("objects", [])]
    if not clutter:
        return cx, cy
    c = np.asarray(clutter, dtype=float)
    gap = np.linalg.norm(candidates[:, None, :] - c[None, :, :2], axis=2) - c[None, :, 2]
    # Clear of clutter first (capped, so a huge room does not push the label to a wall), then central.
    score = np.minimum(gap.min(axis=1), 0.9) - 0.05 * np.hypot(candidates[:, 0] - cx, candidates[:, 1] - cy)
    best = candidates[int(np.argmax(score))]
    return float(best[0]), float(best[1])


class InspectionMarker(NamedTuple):
    """Where the number(s) of one inspected surface are drawn: its corner nearest the top right."""

    furniture_id: str
    numbers: tuple[int, ...]  # 1-based places in the inspection order (a surface seen twice has two)
    x_m: float
    y_m: float

    @property
    def text(self) -> str:
        return ",".join(str(n) for n in self.numbers)


def inspection_markers(doc: Mapping[str, Any], inspected: Sequence[str]) -> list[InspectionMarker]:
    """One marker per inspected surface found in ``doc``'s furniture, in the order first inspected."""
    pieces = {item["id"]: item for item in doc.get("furniture", [])}
    numbers: dict[str, list[int]] = {}
    for place, furniture_id in enumerate(inspected, start=1):
        if furniture_id in pieces:
            numbers.setdefault(furniture_id, []).append(place)
    markers = []
    for furniture_id, places in numbers.items():
        x, y, yaw = (float(v) for v in pieces[furniture_id]["pose"][:3])
        sx, sy = (float(v) for v in pieces[furniture_id]["size"][:2])
        c, s = np.cos(yaw), np.sin(yaw)
        corners = [(x + c * dx - s * dy, y + s * dx + c * dy)
                   for dx in (-sx / 2, sx / 2) for dy in (-sy / 2, sy / 2)]
        cx, cy = max(corners, key=lambda p: p[0] + p[1])
        markers.append(InspectionMarker(furniture_id, tuple(places), float(cx), float(cy)))
    return markers


def draw_semantic_map(
    grid: OccupancyGrid,
    doc: Mapping[str, Any],
    *,
    path_xy: Sequence[Sequence[float]] | None = None,
    inspected: Sequence[str] | None = None,
    title: str | None = None,
    dpi: int = 110,
) -> bytes:
    """PNG bytes of the map ``doc`` (the ``errand/semantic-map/v1`` body) over ``grid``, with the
    path driven (``path_xy``) and the surfaces ``inspected`` numbered in order, when given."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Polygon, Rectangle

    rows, cols = grid.shape
    res = grid.resolution_m
    x0, y0 = grid.origin_m
    extent = (x0, x0 + cols * res, y0, y0 + rows * res)
    width_m, height_m = extent[1] - extent[0], extent[3] - extent[2]
    scale = 11.0 / max(width_m, height_m)
    fig = Figure(figsize=(max(4.0, width_m * scale) + 2.6, max(4.0, height_m * scale) + 0.6), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((0.04, 0.06, 0.72, 0.88))

    shade = np.where(grid.occupied, 0.35, 1.0)
    if grid.unknown is not None:
        shade = np.where(grid.unknown & ~grid.occupied, 0.8, shade)
    ax.imshow(shade, origin="lower", extent=extent, cmap="gray", vmin=0, vmax=1, interpolation="nearest", zorder=0)

    legend: list[Any] = []
    for i, room in enumerate(doc.get("rooms", [])):
        colour = _ROOM_COLOURS[i % len(_ROOM_COLOURS)]
        poly = room.get("polygon") or []
        if len(poly) >= 3:
            ax.add_patch(Polygon(poly, closed=True, facecolor=colour, alpha=0.35, edgecolor=colour, lw=1.5, zorder=1))
        cx, cy = _label_spot(room, doc)
        label = room["label"]
        text = f"{_short(label, 16)} ({room['confidence']:.2f})"
        if label == "unknown" and room.get("candidates"):
            text = f"unknown: {_short(room['candidates'][0][0], 14)}? ({room['candidates'][0][1]:.2f})"
        ax.text(cx, cy, f"{room['id']}\n{text}", ha="center", va="center", fontsize=9, weight="bold",
                color="#202020", zorder=6, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec=colour, alpha=0.85))

    for item in doc.get("furniture", []):
        x, y, yaw = item["pose"]
        sx, sy, _ = item["size"]
        rect = Rectangle((x - sx / 2, y - sy / 2), sx, sy, angle=float(np.degrees(yaw)), rotation_point="center",
                         facecolor="#a0522d", alpha=0.55, edgecolor="#5a2d0c", lw=1.0, zorder=3)
        ax.add_patch(rect)
        ax.text(x, y, _short(item["label"]), ha="center", va="center", fontsize=6.5, color="white", zorder=4,
                bbox=dict(boxstyle="round,pad=0.1", fc="#5a2d0c", ec="none", alpha=0.8))

    objects = doc.get("objects", [])
    if objects:
        xy = np.array([o["position"][:2] for o in objects], dtype=float)
        conf = np.array([o["confidence"] for o in objects], dtype=float)
        ax.scatter(xy[:, 0], xy[:, 1], s=14 + 20 * conf, c="#1f4fd1", edgecolors="white", linewidths=0.5, zorder=7)
        for o, (ox, oy) in zip(objects, xy):
            ax.text(ox + 0.06, oy + 0.05, _short(o["label"], 10), fontsize=5.5, color="#0b2a80", zorder=8)

    if path_xy is not None and len(path_xy) >= 2:
        path = np.asarray(path_xy, dtype=float)[:, :2]
        ax.plot(path[:, 0], path[:, 1], color="#e4007c", lw=1.4, alpha=0.85, zorder=5)
        ax.plot(*path[0], marker="o", color="#e4007c", ms=6, zorder=9)
        ax.plot(*path[-1], marker="s", color="#e4007c", ms=6, zorder=9)

    markers = inspection_markers(doc, inspected or [])
    for marker in markers:
        ax.text(marker.x_m, marker.y_m, marker.text, ha="center", va="center", fontsize=8, weight="bold",
                color="white", zorder=11, bbox=dict(boxstyle="circle,pad=0.25", fc="#e4007c", ec="white", lw=1.0))

    # Scale bar: 1 m (or 2 m on large maps), bottom left inside the map.
    bar = 1.0 if width_m < 15 else 2.0
    bx, by = extent[0] + 0.3, extent[2] + 0.25
    ax.plot([bx, bx + bar], [by, by], color="black", lw=3, zorder=10, solid_capstyle="butt")
    ax.text(bx + bar / 2, by + 0.12, f"{bar:g} m", ha="center", va="bottom", fontsize=8, zorder=10)

    legend += [
        Patch(facecolor="#cccccc", edgecolor="#999999", label="room area (label, confidence)"),
        Patch(facecolor="#a0522d", alpha=0.55, edgecolor="#5a2d0c", label=f"furniture ({len(doc.get('furniture', []))})"),
        Line2D([], [], marker="o", ls="", color="#1f4fd1", label=f"object ({len(objects)})"),
        Line2D([], [], color="#e4007c", lw=1.4, label="robot path (o start, \u25a0 end)"),
        *([Line2D([], [], marker="o", ls="", color="#e4007c", markeredgecolor="white", ms=9,
                  label=f"surface inspected, in order ({len(markers)})")] if markers else []),
        Patch(facecolor="#595959", label="occupied (walls, furniture)"),
    ]
    ax.legend(handles=legend, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, frameon=False)
    ax.set_xlim(extent[0], extent[1])
    ax.set_ylim(extent[2], extent[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)", fontsize=8)
    ax.set_ylabel("y (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(title or "semantic map", fontsize=11)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()
