"""A PlaceIndex over the semantic map: "the kitchen" is the mapped kitchen area, not the world file's.

Usage::

    places = MapPlaceIndex(smap, room_words=..., furniture_words=..., aliases={"table a": "furn_7"})
    places.find("the kitchen")      # Place(kind="room", id="area_2", type="kitchen", rect=its MBR...)
    places.find("fridge")           # the mapped fridge seen most often

``room_words`` / ``furniture_words`` map each type to its spoken labels (the catalog's, given by
the composition root: perception does not read the simulator's catalog). Names are compared
lower-case with ``_``/``-`` as spaces and a leading article dropped.

Precedence: map ids ("area_2", "furn_7"), then ``aliases`` (names a person gave to places, e.g.
the world file's ids translated to mapped places), then room labels, then furniture labels.
Among rooms of one label the most confident wins; a type no room is labelled with resolves to
the room whose candidates rank it highest (``min_candidate_p`` or more), so an "unknown" area
that is probably the kitchen is still found. Among furniture of one label the most seen wins.
A room's ``rect`` is the axis-aligned box of its polygon.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from executive.messages import Place, Pose2D, Rect
from executive.place_lookup import find_place
from executive.place_lookup import normalise_place_name as normalise
from perception.semantic_map import SemanticMap



def point_in_polygon(x: float, y: float, polygon: Iterable[tuple[float, float]]) -> bool:
    pts = list(polygon)
    inside = False
    for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            inside = not inside
    return inside


class MapPlaceIndex:
    """Implements ``executive.protocols.PlaceIndex`` over a ``SemanticMap`` (see module docstring)."""

    def __init__(
        self,
        smap: SemanticMap,
        *,
        room_words: Mapping[str, Iterable[str]] | None = None,
        furniture_words: Mapping[str, Iterable[str]] | None = None,
        aliases: Mapping[str, str] | None = None,
        min_candidate_p: float = 0.2,
    ) -> None:
        self._places: list[Place] = []
        by_id: dict[str, Place] = {}
        rooms = sorted(smap.rooms, key=lambda r: (-r.confidence, r.id))
        for room in rooms:
            xs = [p[0] for p in room.polygon] or [room.mbr.center[0]]
            ys = [p[1] for p in room.polygon] or [room.mbr.center[1]]
            place = Place(kind="room", id=room.id, type=room.label, rect=Rect(min(xs), min(ys), max(xs), max(ys)))
            self._places.append(place)
            by_id[normalise(room.id)] = place
        for item in sorted(smap.furniture, key=lambda f: (-f.seen, f.id)):
            x0, y0, x1, y1 = item.footprint
            x, y, yaw = item.pose
            place = Place(kind="furniture", id=item.id, type=item.label, rect=Rect(x0, y0, x1, y1),
                          pose=Pose2D(x, y, yaw), size_m=item.size, room_id=item.room)
            self._places.append(place)
            by_id[normalise(item.id)] = place
        self._polygons = {room.id: room.polygon for room in smap.rooms}

        def words(type_name: str, table: Mapping[str, Iterable[str]] | None) -> list[str]:
            return [type_name, *((table or {}).get(type_name, ()))]

        room_lookup: dict[str, Place] = {}
        for place in (p for p in self._places if p.kind == "room" and p.type != "unknown"):
            for word in words(place.type, room_words):
                room_lookup.setdefault(normalise(word), place)
        # Types no room is labelled with: the room whose candidates rank that type highest.
        best_guess: dict[str, tuple[float, Place]] = {}
        for room in rooms:
            place = by_id[normalise(room.id)]
            for label, p in room.candidates:
                if p >= min_candidate_p and p > best_guess.get(label, (0.0, place))[0]:
                    best_guess[label] = (p, place)
        for label, (_, place) in best_guess.items():
            for word in words(label, room_words):
                room_lookup.setdefault(normalise(word), place)
        furniture_lookup: dict[str, Place] = {}
        for place in (p for p in self._places if p.kind == "furniture" and p.type != "unknown"):
            for word in words(place.type, furniture_words):
                furniture_lookup.setdefault(normalise(word), place)
        alias_lookup = {normalise(name): by_id[normalise(target)] for name, target in (aliases or {}).items()
                        if normalise(target) in by_id}
        self._lookup: dict[str, Place] = {**furniture_lookup, **room_lookup, **alias_lookup, **by_id}

    def find(self, name: str) -> Place:
        return find_place(self._lookup, normalise(name), name)

    def places(self) -> list[Place]:
        return list(self._places)

    def names(self) -> list[str]:
        return sorted(self._lookup)

    def room_containing(self, x_m: float, y_m: float) -> Place | None:
        """The mapped room whose polygon holds the point."""
        for place in self._places:
            if place.kind == "room" and point_in_polygon(x_m, y_m, self._polygons.get(place.id, ())):
                return place
        return None
