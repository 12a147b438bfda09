"""World files: the catalog, the embedded worlds, and every validation error."""

from __future__ import annotations

import copy
import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.messages import Pose2D, Rect
from sim.catalog_loader import load_catalog
from sim.world_file import (
    ROBOT_RADIUS_M,
    ObjectSpec,
    World,
    WorldFileError,
    embedded_world_names,
    furniture_corners,
    load_world,
    object_rest_position_m,
    parse_world,
    point_to_polygon_m,
    rects_overlap,
    support_surface,
    wall_segments,
)

ROOM_TYPES = "kitchen office bedroom living_room dining_room bathroom hallway workshop playroom"
FURNITURE_TYPES = (
    "table dining_table coffee_table side_table bedside_table desk counter workbench shelf "
    "bookshelf cabinet tv_stand bed sofa armchair chair fridge sink stove dishwasher wardrobe"
)
OBJECT_TYPES = (
    "glass cup mug bowl plate fork knife spoon pan kettle cutting_board water_bottle soda_can "
    "juice_box milk_carton apple banana orange cereal_box chips_bag cracker_box soup_can hammer "
    "screwdriver wrench pliers tape_measure drill saw laptop keyboard computer_mouse monitor "
    "phone headphones remote_control speaker tablet pen pencil stapler scissors notebook book "
    "paper_stack tape_roll marker teddy_bear ball toy_car rubiks_cube dice toy_blocks pillow lamp "
    "alarm_clock soap sponge towel toothbrush cleaning_spray plant candle basket tray"
)


def small_world() -> dict[str, Any]:
    return {
        "schema": "errand/world/v1",
        "name": "small",
        "rooms": [
            {"id": "kitchen", "type": "kitchen", "rect": [0.0, 0.0, 5.0, 4.0]},
            {"id": "hall", "type": "hallway", "rect": [5.0, 0.0, 7.0, 8.0]},
            {"id": "office", "type": "office", "rect": [0.0, 4.0, 5.0, 8.0]},
        ],
        "doors": [
            {"rooms": ["kitchen", "hall"], "center": [5.0, 2.0], "width": 0.9},
            {"rooms": ["office", "hall"], "center": [5.0, 6.0], "width": 0.9},
        ],
        "furniture": [
            {"id": "table_d", "type": "table", "room": "kitchen", "pose": [2.0, 2.0, 0.0],
             "size": [1.2, 0.8, 0.75]},
            {"id": "desk_1", "type": "desk", "room": "office", "pose": [2.0, 7.5, 0.0]},
        ],
        "objects": [
            {"id": "glass_1", "type": "glass", "support": "table_d", "at": [0.1, -0.2]},
            {"id": "mug_1", "type": "mug", "support": "table_d"},
            {"id": "laptop_1", "type": "laptop", "support": "desk_1"},
        ],
        "robot": {"start": [6.0, 1.0, 1.5708]},
        "user": {"pose": [6.0, 0.5, 1.5708]},
    }


def write(tmp_path: Path, data: Any, name: str = "house.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return path


def load_error(tmp_path: Path, data: Any) -> WorldFileError:
    with pytest.raises(WorldFileError) as caught:
        load_world(write(tmp_path, data))
    return caught.value


# --- the catalog --------------------------------------------------------------------------


def test_catalog_lists_every_required_type() -> None:
    catalog = load_catalog()
    assert set(ROOM_TYPES.split()) <= set(catalog.room_types)
    assert set(FURNITURE_TYPES.split()) <= set(catalog.furniture_types)
    assert set(OBJECT_TYPES.split()) <= set(catalog.object_types)
    assert "living room" in catalog.room_types["living_room"].labels
    assert "lounge" in catalog.room_types["living_room"].labels
    assert "refrigerator" in catalog.furniture_types["fridge"].labels
    assert "couch" in catalog.furniture_types["sofa"].labels


def test_object_types_have_realistic_sizes_and_masses() -> None:
    for kind in load_catalog().object_types.values():
        x0, y0, x1, y1 = kind.footprint_m
        assert 0.01 <= max(x1 - x0, y1 - y0, kind.height_m) <= 0.40, kind.name
        assert 0.005 <= kind.mass_kg <= 5.0, kind.name


def test_furniture_support_surface_is_the_top_of_a_part() -> None:
    """Objects rest on a part whose top is at support_height and covers the support rect,
    and no part sticks up through that surface."""
    for kind in load_catalog().furniture_types.values():
        rx0, ry0, rx1, ry1 = kind.support_rect
        covered = False
        for part in kind.parts:
            x0, x1 = part.pos[0] - part.size[0] / 2, part.pos[0] + part.size[0] / 2
            y0, y1 = part.pos[1] - part.size[1] / 2, part.pos[1] + part.size[1] / 2
            top = part.pos[2] + part.size[2] / 2
            inside_rect = min(x1, rx1) - max(x0, rx0) > 1e-6 and min(y1, ry1) - max(y0, ry0) > 1e-6
            if inside_rect:
                assert top <= kind.support_height + 1e-3, (kind.name, part.name)
            spans = x0 <= rx0 + 1e-6 and x1 >= rx1 - 1e-6 and y0 <= ry0 + 1e-6 and y1 >= ry1 - 1e-6
            if abs(top - kind.support_height) < 1e-3 and spans:
                covered = True
        assert covered, kind.name


def test_furniture_types_look_different() -> None:
    kinds = load_catalog().furniture_types.values()
    signatures = {tuple((p.shape, p.pos, p.size, p.rgba) for p in k.parts) for k in kinds}
    assert len(signatures) == len(kinds)


# --- embedded worlds ------------------------------------------------------------------------


def test_embedded_worlds_load() -> None:
    assert embedded_world_names()[0] == "seed_apartment"
    assert {"seed_apartment", "large_house"} <= set(embedded_world_names())
    for name in embedded_world_names():
        world = load_world(name)
        assert isinstance(world, World)
        assert world.name == name
        assert all(obj.at_m is not None for obj in world.objects)


def test_seed_apartment_has_the_papers_tables() -> None:
    world = load_world("seed_apartment")
    assert len(world.objects) >= 30
    assert len({r.type for r in world.rooms if r.type != "hallway"}) >= 3
    assert sum(r.type != "hallway" for r in world.rooms) >= 5
    expected = {
        "table_a": {"hammer", "screwdriver", "wrench", "pliers"},
        "table_b": {"laptop", "phone", "tablet"},
        "table_c": {"pen", "stapler", "scissors"},
        "table_d": {"glass", "mug", "plate"},
        "table_e": {"teddy_bear", "ball", "toy_car"},
    }
    for table, types in expected.items():
        assert world.furniture_by_id(table).type == "table"
        held = {o.type for o in world.objects if o.support == table}
        assert types <= held, table
    for door in world.doors:
        assert 0.9 <= door.width_m <= 1.0
    start_room = world.room_at(world.robot_start.x_m, world.robot_start.y_m)
    assert start_room is not None and start_room.type == "hallway"


def test_large_house_is_large() -> None:
    world = load_world("large_house")
    assert len(world.rooms) >= 10
    assert {"workshop", "playroom", "bathroom", "dining_room"} <= {r.type for r in world.rooms}
    bounds = world.bounds()
    assert bounds.width_m >= 15 and bounds.height_m >= 12
    assert len(world.objects) >= 10


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_every_room_is_reachable_by_a_door_chain(name: str) -> None:
    world = load_world(name)
    start = world.room_at(world.robot_start.x_m, world.robot_start.y_m)
    assert start is not None
    reached, frontier = {start.id}, [start.id]
    while frontier:
        room = frontier.pop()
        for door in world.doors:
            if room in door.rooms:
                other = door.rooms[1] if door.rooms[0] == room else door.rooms[0]
                if other not in reached:
                    reached.add(other)
                    frontier.append(other)
    assert reached == {r.id for r in world.rooms}


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_every_furniture_has_a_free_robot_pose_beside_it(name: str) -> None:
    """Some pose 0.45 m from a footprint side: inside its room, clear of walls and furniture."""
    world = load_world(name)
    clearance = ROBOT_RADIUS_M + 0.05
    quads = {f.id: furniture_corners(f) for f in world.furniture}
    for item in world.furniture:
        room = world.room(item.room).rect
        found = False
        c, s = math.cos(item.pose.yaw_rad), math.sin(item.pose.yaw_rad)
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            reach = item.size_m[0] / 2 if dx else item.size_m[1] / 2
            for along in (-0.3, 0.0, 0.3):
                ax, ay = (dx * (reach + 0.45), along) if dx else (along, dy * (reach + 0.45))
                x = item.pose.x_m + c * ax - s * ay
                y = item.pose.y_m + s * ax + c * ay
                if not room.contains(x, y, margin_m=0.05 + ROBOT_RADIUS_M):
                    continue
                if all(point_to_polygon_m((x, y), q) > clearance for q in quads.values()):
                    found = True
        assert found, item.id


def test_walls_are_merged_and_cut_at_doors() -> None:
    world = parse_world(small_world())
    walls = wall_segments(world)
    on_x5 = sorted((w.start_m[1], w.end_m[1]) for w in walls if w.start_m[0] == 5.0 == w.end_m[0])
    # one wall on the shared border x = 5, cut at y 1.55..2.45 and 5.55..6.45
    assert on_x5 == [(-0.05, 1.55), (2.45, 5.55), (6.45, 8.05)]


def test_objects_are_auto_arranged_without_overlap() -> None:
    data = small_world()
    data["objects"] = [
        {"id": f"obj_{i}", "type": kind, "support": "table_d"}
        for i, kind in enumerate(["plate", "bowl", "mug", "glass", "fork", "apple", "cup"])
    ]
    world = parse_world(data)
    again = parse_world(copy.deepcopy(data))
    assert world == again  # deterministic
    catalog = load_catalog()
    surface = support_surface(world.furniture_by_id("table_d"))
    boxes = []
    for obj in world.objects:
        x0, y0, x1, y1 = catalog.object_types[obj.type].footprint_m
        box = Rect(x0 + obj.at_m[0], y0 + obj.at_m[1], x1 + obj.at_m[0], y1 + obj.at_m[1])
        assert surface.contains(box.x_min_m, box.y_min_m)
        assert surface.contains(box.x_max_m, box.y_max_m)
        boxes.append([(box.x_min_m, box.y_min_m), (box.x_max_m, box.y_min_m),
                      (box.x_max_m, box.y_max_m), (box.x_min_m, box.y_max_m)])
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            assert not rects_overlap(a, b)


def test_object_rest_position_follows_the_support() -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [2.0, 2.0, math.pi / 2]
    world = parse_world(data)
    x, y, z = object_rest_position_m(world, world.object_by_id("glass_1"))
    assert (x, y, z) == pytest.approx((2.2, 2.1, 0.75))


def test_json_world_files_load(tmp_path: Path) -> None:
    import json

    path = tmp_path / "house.json"
    path.write_text(json.dumps(small_world()))
    assert load_world(path).name == "small"


def test_helpers_and_defaults() -> None:
    data = small_world()
    del data["user"]
    world = parse_world(data)
    assert world.user_pose == world.robot_start == Pose2D(6.0, 1.0, 1.5708)
    assert world.bounds() == Rect(0.0, 0.0, 7.0, 8.0)
    assert world.room("hall").type == "hallway"
    default_desk = load_catalog().furniture_types["desk"].default_size_m
    assert world.furniture_by_id("desk_1").size_m == default_desk
    assert world.object_by_id("glass_1") == ObjectSpec("glass_1", "glass", "table_d", (0.1, -0.2))
    with pytest.raises(KeyError, match="did you mean 'table_d'"):
        world.furniture_by_id("table_e")


# --- validation errors ------------------------------------------------------------------------


def test_example_message_format(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][1]["room"] = "kichen"
    error = load_error(tmp_path, data)
    assert error.file == "house.yaml"
    assert error.field == "furniture[1].room"
    assert str(error) == (
        "house.yaml: furniture[1].room: unknown room 'kichen'; expected one of: hall, kitchen, "
        "office; did you mean 'kitchen'?"
    )


def test_yaml_syntax_error_names_the_line(tmp_path: Path) -> None:
    error = load_error(tmp_path, "schema: errand/world/v1\nrooms: [\n  {id: a,, }\n  - x\n")
    assert "YAML syntax error at line" in str(error)
    assert error.file == "house.yaml"


def test_json_syntax_error_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "house.json"
    path.write_text('{"schema": "errand/world/v1",\n "rooms": [}\n')
    with pytest.raises(WorldFileError, match="JSON syntax error at line 2"):
        load_world(path)


def test_missing_file_suggests_an_embedded_world() -> None:
    with pytest.raises(WorldFileError, match="did you mean 'seed_apartment'"):
        load_world("seed_apartmnt")


def test_not_a_mapping(tmp_path: Path) -> None:
    error = load_error(tmp_path, "- just\n- a list\n")
    assert "expected a mapping" in str(error)


def test_wrong_schema(tmp_path: Path) -> None:
    data = small_world()
    data["schema"] = "errand/world/v2"
    error = load_error(tmp_path, data)
    assert error.field == "schema" and "'errand/world/v1'" in error.message


def test_unknown_top_level_key_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["furnitur"] = data.pop("furniture")
    error = load_error(tmp_path, data)
    assert error.field == "furnitur" and "did you mean 'furniture'" in error.message


def test_unknown_entry_key_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][0]["on"] = data["objects"][0].pop("support")
    error = load_error(tmp_path, data)
    assert error.field == "objects[0].on"
    assert "expected one of: at, id, support, type" in error.message


def test_boolean_key_from_yaml_on(tmp_path: Path) -> None:
    text = yaml.safe_dump(small_world()).replace("support: table_d", "on: table_d", 1)
    error = load_error(tmp_path, text)
    assert error.field.startswith("objects[") and "unknown key" in error.message


def test_missing_field(tmp_path: Path) -> None:
    data = small_world()
    del data["furniture"][0]["pose"]
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].pose" and "missing" in error.message


def test_wrongly_typed_field(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"][0]["rect"] = [0.0, 0.0, "five", 4.0]
    error = load_error(tmp_path, data)
    assert error.field == "rooms[0].rect[2]" and "expected a number" in error.message


def test_wrong_length_field(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["size"] = [1.2, 0.8]
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].size" and "[length, width, height]" in error.message


def test_bad_id(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"][0]["id"] = "my kitchen"
    error = load_error(tmp_path, data)
    assert error.field == "rooms[0].id" and "expected an id" in error.message


def test_duplicate_id(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][1]["id"] = "table_d"
    error = load_error(tmp_path, data)
    assert error.field == "objects[1].id"
    assert "duplicate id 'table_d' (already used by furniture[0])" in error.message


def test_unknown_room_type_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"][0]["type"] = "kitchn"
    error = load_error(tmp_path, data)
    assert error.field == "rooms[0].type" and "did you mean 'kitchen'" in error.message
    assert "living_room" in error.message  # lists the known types


def test_unknown_furniture_type_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["type"] = "tabel"
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].type" and "did you mean 'table'" in error.message


def test_unknown_object_type_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][0]["type"] = "glas"
    error = load_error(tmp_path, data)
    assert error.field == "objects[0].type" and "did you mean 'glass'" in error.message


def test_inverted_rect(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"][1]["rect"] = [7.0, 0.0, 5.0, 8.0]
    error = load_error(tmp_path, data)
    assert error.field == "rooms[1].rect" and "x_min < x_max" in error.message


def test_overlapping_rooms(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"][1]["rect"] = [4.5, 0.0, 7.0, 8.0]
    error = load_error(tmp_path, data)
    assert error.field == "rooms[1].rect" and "overlaps room 'kitchen'" in error.message


def test_door_unknown_room_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["doors"][0]["rooms"] = ["kitchen", "hal"]
    error = load_error(tmp_path, data)
    assert error.field == "doors[0].rooms[1]" and "did you mean 'hall'" in error.message


def test_door_between_rooms_without_shared_wall(tmp_path: Path) -> None:
    data = small_world()
    data["rooms"].append({"id": "shed", "type": "workshop", "rect": [8.0, 0.0, 10.0, 2.0]})
    data["doors"].append({"rooms": ["hall", "shed"], "center": [7.5, 1.0], "width": 0.9})
    error = load_error(tmp_path, data)
    assert error.field == "doors[2].rooms" and "share no wall" in error.message


def test_door_not_on_the_shared_wall(tmp_path: Path) -> None:
    data = small_world()
    data["doors"][0]["center"] = [5.0, 5.0]  # on x = 5 but beside the office, not the kitchen
    error = load_error(tmp_path, data)
    assert error.field == "doors[0].center"
    assert "not on the wall shared by 'kitchen' and 'hall' (x = 5, y from 0 to 4)" in error.message


def test_door_off_the_wall_line(tmp_path: Path) -> None:
    data = small_world()
    data["doors"][0]["center"] = [4.8, 2.0]
    error = load_error(tmp_path, data)
    assert error.field == "doors[0].center"


def test_door_too_wide_for_the_wall(tmp_path: Path) -> None:
    data = small_world()
    data["doors"][0]["center"] = [5.0, 3.8]
    error = load_error(tmp_path, data)
    assert error.field == "doors[0].width" and "does not fit" in error.message


def test_door_too_narrow(tmp_path: Path) -> None:
    data = small_world()
    data["doors"][0]["width"] = 0.6
    error = load_error(tmp_path, data)
    assert error.field == "doors[0].width" and "at least 0.7" in error.message


def test_furniture_unknown_room_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["room"] = "offise"
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].room" and "did you mean 'office'" in error.message


def test_furniture_outside_its_room(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [4.5, 2.0, 0.0]  # crosses x = 5
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].pose" and "not inside room 'kitchen'" in error.message


def test_furniture_in_the_wall_thickness(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [0.62, 2.0, 0.0]  # 0.02 m from the border
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].pose" and "0.05 m inside" in error.message


def test_rotated_furniture_outside_its_room(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [2.0, 0.56, 0.0]  # fits unrotated (y 0.16..0.96)
    load_world(write(tmp_path, data))
    data["furniture"][0]["pose"] = [2.0, 0.56, math.pi / 2]  # y 0.0..1.16 when turned
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].pose" and "not inside" in error.message


def test_overlapping_furniture(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"].append(
        {"id": "chair_1", "type": "chair", "room": "kitchen", "pose": [2.5, 2.2, 0.5]}
    )
    error = load_error(tmp_path, data)
    assert error.field == "furniture[2].pose" and "overlaps furniture 'table_d'" in error.message


def test_furniture_touching_is_fine(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"].append(
        {"id": "table_x", "type": "table", "room": "kitchen", "pose": [3.2, 2.0, 0.0],
         "size": [1.2, 0.8, 0.75]}
    )
    assert len(load_world(write(tmp_path, data)).furniture) == 3


def test_furniture_blocking_a_door(tmp_path: Path) -> None:
    data = small_world()
    data["furniture"][0]["pose"] = [4.2, 2.0, 0.0]
    error = load_error(tmp_path, data)
    assert error.field == "furniture[0].pose" and "blocks doors[0]" in error.message


def test_object_on_unknown_furniture_suggests(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][0]["support"] = "table_e"
    error = load_error(tmp_path, data)
    assert error.field == "objects[0].support" and "did you mean 'table_d'" in error.message


def test_object_outside_the_support_top(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][0]["at"] = [0.59, 0.0]
    error = load_error(tmp_path, data)
    assert error.field == "objects[0].at"
    assert "does not fit on the top of 'table_d'" in error.message


def test_objects_overlapping_on_a_support(tmp_path: Path) -> None:
    data = small_world()
    data["objects"][1]["at"] = [0.12, -0.2]
    error = load_error(tmp_path, data)
    assert error.field == "objects[1].at" and "overlaps objects[0] ('glass_1')" in error.message


def test_no_room_left_for_auto_arranged_objects(tmp_path: Path) -> None:
    data = small_world()
    data["objects"] = [
        {"id": f"plate_{i}", "type": "plate", "support": "table_d"} for i in range(20)
    ]
    error = load_error(tmp_path, data)
    assert error.field.startswith("objects[") and "no free spot left" in error.message


def test_robot_start_outside_every_room(tmp_path: Path) -> None:
    data = small_world()
    data["robot"]["start"] = [9.0, 1.0, 0.0]
    error = load_error(tmp_path, data)
    assert error.field == "robot.start" and "outside every room" in error.message


def test_robot_start_inside_furniture(tmp_path: Path) -> None:
    data = small_world()
    data["robot"]["start"] = [2.0, 2.5, 0.0]  # 0.1 m from the table's edge
    error = load_error(tmp_path, data)
    assert error.field == "robot.start" and "furniture 'table_d'" in error.message


def test_user_pose_inside_furniture(tmp_path: Path) -> None:
    data = small_world()
    data["user"]["pose"] = [2.0, 2.0]
    error = load_error(tmp_path, data)
    assert error.field == "user.pose" and "inside furniture 'table_d'" in error.message


def test_non_finite_number(tmp_path: Path) -> None:
    data = small_world()
    data["robot"]["start"] = [float("nan"), 1.0, 0.0]
    error = load_error(tmp_path, data)
    assert error.field == "robot.start[0]" and "finite" in error.message


# --- robustness ---------------------------------------------------------------------------

_LEAVES = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.sampled_from(["kitchen", "hall", "table_d", "glass", "table", "errand/world/v1"]),
    st.lists(st.floats(min_value=-20, max_value=20), max_size=5),
    st.dictionaries(st.text(max_size=5), st.integers(), max_size=2),
)


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    found = [prefix]
    if isinstance(node, dict):
        for key, value in node.items():
            found += _paths(value, prefix + (key,))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            found += _paths(value, prefix + (index,))
    return found


@settings(max_examples=50, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_mutated_worlds_raise_only_world_file_errors(data: st.DataObject) -> None:
    world = small_world()
    for _ in range(data.draw(st.integers(min_value=1, max_value=3))):
        paths = [p for p in _paths(world) if p]
        path = data.draw(st.sampled_from(paths))
        parent = world
        for key in path[:-1]:
            parent = parent[key]
        action = data.draw(st.sampled_from(["replace", "delete", "jitter"]))
        if action == "delete" and isinstance(parent, dict):
            del parent[path[-1]]
        elif action == "jitter" and isinstance(parent[path[-1]], (int, float)):
            parent[path[-1]] = parent[path[-1]] + data.draw(st.floats(min_value=-3, max_value=3))
        else:
            parent[path[-1]] = data.draw(_LEAVES)
    try:
        parse_world(world)
    except WorldFileError as error:
        assert error.file and str(error).startswith(error.file)


def _free_space(world: World, resolution_m: float = 0.05) -> tuple[Any, Any, Rect]:
    """Cells where the robot's centre may be (clear of walls and furniture by its radius),
    and the cells connected to its start."""
    import numpy as np
    from scipy import ndimage

    from sim.world_file import WALL_THICKNESS_M

    bounds = world.bounds()
    cols = int(math.ceil(bounds.width_m / resolution_m)) + 1
    rows = int(math.ceil(bounds.height_m / resolution_m)) + 1
    xs = bounds.x_min_m + np.arange(cols) * resolution_m
    ys = bounds.y_min_m + np.arange(rows) * resolution_m
    gx, gy = np.meshgrid(xs, ys)
    blocked = np.ones(gx.shape, dtype=bool)
    for room in world.rooms:
        r = room.rect
        blocked &= ~((gx >= r.x_min_m) & (gx <= r.x_max_m) & (gy >= r.y_min_m) & (gy <= r.y_max_m))
    for wall in wall_segments(world):
        (x0, y0), (x1, y1) = wall.start_m, wall.end_m
        half = WALL_THICKNESS_M / 2
        blocked |= (gx >= min(x0, x1) - half) & (gx <= max(x0, x1) + half) & (
            gy >= min(y0, y1) - half) & (gy <= max(y0, y1) + half)
    for item in world.furniture:
        quad = furniture_corners(item)
        inside = np.ones(gx.shape, dtype=bool)
        for i in range(4):
            (ax, ay), (bx, by) = quad[i], quad[(i + 1) % 4]
            inside &= (bx - ax) * (gy - ay) - (by - ay) * (gx - ax) >= 0
        blocked |= inside
    clearance = ndimage.distance_transform_edt(~blocked) * resolution_m
    free = clearance > ROBOT_RADIUS_M + 0.02
    labels, _ = ndimage.label(free)
    row = int(round((world.robot_start.y_m - bounds.y_min_m) / resolution_m))
    col = int(round((world.robot_start.x_m - bounds.x_min_m) / resolution_m))
    assert labels[row, col] > 0, "robot start is not free"
    reachable = labels == labels[row, col]
    return (gx, gy), reachable, bounds


@pytest.mark.parametrize("name", ["seed_apartment", "large_house"])
def test_robot_can_drive_into_every_room_and_beside_every_furniture(name: str) -> None:
    """A 0.55 m disc driving from its start reaches a pose well inside every room and a
    pose within 0.3 m of every piece of furniture."""
    import numpy as np

    world = load_world(name)
    (gx, gy), reachable, _ = _free_space(world)
    for room in world.rooms:
        r = room.rect
        well_inside = (gx > r.x_min_m + 0.6) & (gx < r.x_max_m - 0.6) & (
            gy > r.y_min_m + 0.6) & (gy < r.y_max_m - 0.6)
        assert np.any(reachable & well_inside), room.id
    points = np.stack([gx[reachable], gy[reachable]], axis=1)
    for item in world.furniture:
        quad = furniture_corners(item)
        near = [
            p for p in points[::3]
            if abs(p[0] - item.pose.x_m) < 3 and abs(p[1] - item.pose.y_m) < 3
        ]
        gap = min(point_to_polygon_m((float(x), float(y)), quad) for x, y in near)
        assert gap <= ROBOT_RADIUS_M + 0.3, (item.id, gap)
