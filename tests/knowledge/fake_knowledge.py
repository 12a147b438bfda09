"""A small in-memory ``Knowledge`` for parser tests: a few labels, needs and a character-trigram
stand-in for sentence embeddings (deterministic, no model files)."""

from __future__ import annotations

import difflib
import zlib
from collections.abc import Iterable

import numpy as np

from executive.messages import Grounding, RoomLabel

_ROOMS = {
    "kitchen": ["kitchen", "kitchenette"],
    "office": ["office", "study", "home office"],
    "bedroom": ["bedroom", "master bedroom"],
    "living_room": ["living room", "lounge", "sitting room", "family room"],
    "dining_room": ["dining room"],
    "bathroom": ["bathroom", "washroom", "toilet"],
    "hallway": ["hallway", "hall", "corridor", "entrance"],
    "workshop": ["workshop", "garage"],
    "playroom": ["playroom", "nursery", "kids room"],
}
_FURNITURE = {
    "table": ["table"],
    "bedside_table": ["bedside table", "nightstand"],
    "desk": ["desk", "office desk"],
    "counter": ["counter", "kitchen counter"],
    "shelf": ["shelf", "shelves"],
    "bookshelf": ["bookshelf"],
    "cabinet": ["cabinet", "cupboard"],
    "sofa": ["sofa", "couch"],
    "bed": ["bed"],
    "fridge": ["fridge", "refrigerator"],
    "sink": ["sink"],
    "workbench": ["workbench"],
    "wardrobe": ["wardrobe"],
    "tv_stand": ["tv stand"],
}
_OBJECTS = {
    "glass": ["glass", "glasses", "glass of water"],
    "cup": ["cup", "cups", "cup of tea"],
    "mug": ["mug", "mugs", "coffee mug"],
    "knife": ["knife", "knives", "kitchen knife"],
    "fork": ["fork"],
    "spoon": ["spoon"],
    "water_bottle": ["water bottle", "bottle", "water"],
    "soda_can": ["soda can", "soda", "coke", "cola", "pop"],
    "juice_box": ["juice box", "juice", "orange juice"],
    "milk_carton": ["milk"],
    "apple": ["apple"],
    "banana": ["banana"],
    "cracker_box": ["crackers", "cookies"],
    "chips_bag": ["chips"],
    "soup_can": ["soup"],
    "hammer": ["hammer"],
    "screwdriver": ["screwdriver"],
    "tape_measure": ["tape measure"],
    "scissors": ["scissors", "pair of scissors"],
    "pliers": ["pliers"],
    "pen": ["pen"],
    "pencil": ["pencil"],
    "stapler": ["stapler"],
    "book": ["book", "books"],
    "laptop": ["laptop", "computer"],
    "phone": ["phone"],
    "remote_control": ["remote control", "remote", "tv remote"],
    "lamp": ["lamp", "light"],
    "towel": ["towel"],
    "soap": ["soap"],
    "toothbrush": ["toothbrush"],
    "sponge": ["sponge"],
    "teddy_bear": ["teddy bear"],
    "ball": ["ball"],
    "toy_car": ["toy car", "car"],
    "pillow": ["pillow", "cushion"],
    "speaker": ["speaker"],
}
_NEEDS = {
    "thirst": (["thirsty", "thirst", "something to drink", "a drink", "parched"], ["water_bottle", "glass", "soda_can"]),
    "hunger": (["hungry", "hunger", "starving", "something to eat", "peckish"], ["apple", "banana", "cracker_box"]),
    "cutting": (["cut", "something to cut with", "cut a piece of paper"], ["scissors", "knife"]),
    "writing": (["write", "something to write with", "take notes"], ["pen", "pencil"]),
    "reading": (["read", "something to read"], ["book"]),
    "cleaning_spill": (["spilled", "spilt", "made a mess", "spill"], ["sponge", "towel"]),
    "washing_hands": (["my hands are dirty", "wash my hands", "dirty hands"], ["soap"]),
    "keeping_warm": (["cold", "freezing", "chilly"], ["pillow"]),
    "light": (["dark", "some light"], ["lamp"]),
    "playing": (["bored", "play", "play a game"], ["ball", "teddy_bear"]),
    "music": (["music", "some music", "listen to music"], ["speaker"]),
}

_CATEGORIES = {
    **dict.fromkeys(["water_bottle", "soda_can", "juice_box", "milk_carton"], ("Drink", "Consumable")),
    **dict.fromkeys(["apple", "banana"], ("Fruit", "Food", "Consumable")),
    **dict.fromkeys(["cracker_box", "chips_bag"], ("Snack", "Food", "Consumable")),
    "soup_can": ("CannedFood", "Food", "Consumable"),
    **dict.fromkeys(["glass", "cup", "mug"], ("Drinkware", "Tableware", "Kitchenware")),
}


def _trigram_vector(text: str, dim: int = 256) -> np.ndarray:
    padded = f"  {text.lower()} "
    vector = np.zeros(dim, dtype=np.float32)
    for i in range(len(padded) - 2):
        vector[zlib.crc32(padded[i : i + 3].encode()) % dim] += 1.0
    norm = float(np.linalg.norm(vector))
    return vector / norm if norm else vector


class FakeKnowledge:
    """Satisfies ``executive.protocols.Knowledge`` from the small tables above."""

    def __init__(self) -> None:
        self._labels: dict[str, tuple[str, str]] = {}
        for kind, table in (("room", _ROOMS), ("furniture", _FURNITURE), ("object", _OBJECTS)):
            for cls, words in table.items():
                for word in words:
                    self._labels.setdefault(word, (kind, cls))
        for need, (words, _) in _NEEDS.items():
            for word in words:
                self._labels.setdefault(word, ("need", need))
                self._labels[need] = ("need", need)
        self._kind_of = {cls: kind for kind, cls in self._labels.values()}

    def labels(self) -> dict[str, tuple[str, str]]:
        return dict(self._labels)

    def resolve(self, term: str, *, kinds: Iterable[str] | None = None) -> Grounding:
        wanted = set(kinds) if kinds is not None else None
        key = term.lower().strip()
        hit = self._labels.get(key)
        if hit is not None and (wanted is None or hit[0] in wanted):
            return Grounding(term=key, kind=hit[0], ontology_class=hit[1], score=1.0)
        scored: dict[str, float] = {}
        for label, (kind, cls) in self._labels.items():
            if wanted is not None and kind not in wanted:
                continue
            score = difflib.SequenceMatcher(None, key, label).ratio()
            scored[cls] = max(scored.get(cls, 0.0), score)
        nearest = tuple(sorted(scored.items(), key=lambda kv: -kv[1])[:3])
        return Grounding(term=key, kind="unknown", ontology_class=None, score=0.0, nearest=nearest)

    def room_distribution(self, object_class: str) -> dict[str, float]:
        return {"kitchen": 1.0}

    def furniture_distribution(self, object_class: str) -> dict[str, float]:
        return {"table": 1.0}

    def objects_for_need(self, need: str) -> list[tuple[str, float]]:
        objects = _NEEDS.get(need, ([], []))[1]
        return [(cls, 1.0 / (rank + 1)) for rank, cls in enumerate(objects)]

    def categories(self, object_class: str) -> tuple[str, ...]:
        return _CATEGORIES.get(object_class, ())

    def room_label(self, object_labels: Iterable[str]) -> RoomLabel:
        return RoomLabel(label="unknown", confidence=0.0)

    def embed(self, texts: list[str]) -> np.ndarray:
        return np.stack([_trigram_vector(t) for t in texts]) if texts else np.zeros((0, 256), np.float32)

    def similarity(self, a: str, b: str) -> float:
        return float(_trigram_vector(a) @ _trigram_vector(b))

    def kind_of(self, ontology_class: str) -> str | None:
        return self._kind_of.get(ontology_class)
