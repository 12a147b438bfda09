"""The place index over a semantic map that keeps learning."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from executive.messages import Place

if TYPE_CHECKING:
    from perception.map_places import MapPlaceIndex


class LiveMapPlaceIndex:
    """A PlaceIndex over the semantic map as it is now, remade when its rooms or furniture change.

    The map keeps learning while missions run (and across a REPL session's commands), and a
    search plans over the map as it is, mid-mission too: an index made once would be asked for
    furniture it never heard of. ``version`` changes with each remake, for those who cache names
    drawn from it."""

    def __init__(self, world: Any, smap: Any) -> None:
        self._world = world
        self._smap = smap
        self._key = self._map_key()
        self._index = map_place_index(world, smap)
        self.version = 0

    def _map_key(self) -> tuple[frozenset[str], frozenset[str]]:
        return frozenset(f.id for f in self._smap.furniture), frozenset(r.id for r in self._smap.rooms)

    def _current(self) -> MapPlaceIndex:
        key = self._map_key()
        if key != self._key:
            self._index = map_place_index(self._world, self._smap)
            self._key = key
            self.version += 1
        return self._index

    def find(self, name: str) -> Place:
        return self._current().find(name)

    def places(self) -> list[Place]:
        return self._current().places()

    def names(self) -> list[str]:
        return self._current().names()

    def room_containing(self, x_m: float, y_m: float) -> Place | None:
        return self._current().room_containing(x_m, y_m)


def map_place_index(world: Any, smap: Any) -> MapPlaceIndex:
    """The place index over ``smap``, with the world's ids as aliases, as ``open_session`` makes it."""
    from executive.compose import catalog_words, world_aliases  # the composition root's own recipe
    from perception.map_places import MapPlaceIndex

    room_words, furniture_words = catalog_words()
    plain = MapPlaceIndex(smap, room_words=room_words, furniture_words=furniture_words)
    return MapPlaceIndex(smap, room_words=room_words, furniture_words=furniture_words,
                         aliases=world_aliases(world, plain))
