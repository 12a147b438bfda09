"""Unseen houses: "go to the ROOM" reaches every room of randomly generated worlds (slow).

One session per world, the robot staying where the previous mission left it, as a user's
session would. Seeds are a fixed handful so the run stays within about a minute and a half on
two cores; bench/bench_unseen_houses.py runs many more.
"""

from __future__ import annotations

import pytest
import yaml

from executive.compose import open_session, parse_command
from executive.execute import execute_request
from sim.world_generator import generate_world

pytestmark = pytest.mark.slow

# (seed, rooms, generator options): small to large houses with more furniture than the default,
# and one "tight" house (0.76-0.9 m doors, passages down to about 0.7 m, a squeezed start).
BUSY = {"furniture_per_room": (2, 5)}
TIGHT = {"furniture_per_room": (3, 8), "door_width_m": (0.76, 0.9), "min_passage_m": 0.72,
         "tight_start": True}
CASES = [(101, 4, BUSY), (102, 6, BUSY), (103, 8, BUSY), (104, 10, BUSY), (105, 12, BUSY),
         (106, 7, TIGHT)]


@pytest.mark.slow
@pytest.mark.parametrize(("seed", "rooms", "options"), CASES, ids=[f"seed{c[0]}-{c[1]}rooms" for c in CASES])
def test_reaches_every_room_of_an_unseen_house(seed: int, rooms: int, options: dict, tmp_path) -> None:
    data = generate_world(seed, rooms=rooms, **options)
    path = tmp_path / f"generated_{seed}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    session = open_session(path, places="world")
    failures = []
    for room in session.world.rooms:
        result = execute_request(parse_command(f"go to the {room.id}", session.world), session)
        x, y, _ = result["final_pose"]
        problems = []
        if result["status"] != "success":
            problems.append(f"status {result['status']} ({result.get('reason_code')}: {result.get('reason')})")
        if not room.rect.contains(x, y, margin_m=0.2):
            problems.append(f"ended at ({x:.2f}, {y:.2f}), not inside {room.rect}")
        if result["room"] != room.id:
            problems.append(f"ended in room {result['room']!r}")
        if result["collision_steps"] != 0:
            problems.append(f"{result['collision_steps']} collision steps")
        if problems:
            failures.append((room.id, problems))
    assert not failures, f"seed {seed} ({path}): {failures}"
