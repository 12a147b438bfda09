"""A PlaceIndex over a World: resolves the words of a command to rooms and furniture.

    places = WorldPlaceIndex(world)
    places.find("the living room")   # a room, by type label
    places.find("table a")           # furniture, by id
    places.find("fridge")            # the first furniture of that type

Names are compared after normalising case, underscores, hyphens, spaces and a leading article.
Precedence: room ids, then furniture ids, then room types and their labels (the first room of
that type in the world file), then furniture types and their labels (the first piece of that
type in the world file). So with two bedrooms "bedroom" is the first one; name the others by id.
"""

from __future__ import annotations


from executive.messages import Place
from executive.place_lookup import find_place, normalise_place_name
from sim.catalog_loader import Catalog, load_catalog
from sim.world_file import World, furniture_rect



class WorldPlaceIndex:
    """Rooms and furniture of one world, found by id, type or spoken label."""

    def __init__(self, world: World, *, catalog: Catalog | None = None) -> None:
        catalog = catalog or load_catalog()
        self._places: list[Place] = []
        ids: dict[str, Place] = {}
        room_words: dict[str, Place] = {}
        furniture_words: dict[str, Place] = {}
        for room in world.rooms:
            place = Place(kind="room", id=room.id, type=room.type, rect=room.rect)
            self._places.append(place)
            ids.setdefault(normalise_place_name(room.id), place)
            for word in (room.type, *catalog.room_types[room.type].labels):
                room_words.setdefault(normalise_place_name(word), place)
        for item in world.furniture:
            place = Place(
                kind="furniture",
                id=item.id,
                type=item.type,
                rect=furniture_rect(item),
                pose=item.pose,
                size_m=item.size_m,
                room_id=item.room,
            )
            self._places.append(place)
            ids.setdefault(normalise_place_name(item.id), place)
            for word in (item.type, *catalog.furniture_types[item.type].labels):
                furniture_words.setdefault(normalise_place_name(word), place)
        # Earlier tables win: ids over room words over furniture words.
        self._lookup: dict[str, Place] = {**furniture_words, **room_words, **ids}

    def find(self, name: str) -> Place:
        """The place called ``name``; raises UnknownPlaceError with the closest known names."""
        return find_place(self._lookup, normalise_place_name(name), name)

    def places(self) -> list[Place]:
        """Every room, then every piece of furniture, in world-file order."""
        return list(self._places)

    def names(self) -> list[str]:
        """Every normalised name ``find`` accepts."""
        return sorted(self._lookup)

    def spoken_ids(self) -> dict[str, tuple[str, str]]:
        """Each place's id as spoken ("table a" for table_a) -> (kind, type): the parser's extra vocabulary."""
        return {normalise_place_name(p.id): (p.kind, p.type) for p in self._places}
