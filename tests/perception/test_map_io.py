"""Nav2 map_server files: exact format on save, faithful load, clear errors for bad files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from executive.messages import OccupancyGrid
from perception.occupancy.map_io import MapFileError, load_nav2_map, save_nav2_map

NAV2_KEYS = {"image", "mode", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}


def sample_grid() -> OccupancyGrid:
    rng = np.random.default_rng(7)
    occupied = rng.random((30, 40)) < 0.2
    unknown = (rng.random((30, 40)) < 0.1) & ~occupied
    occupied[29, 0] = True  # top-left in the image: highest y, lowest x
    unknown[29, 0] = False
    occupied[0, 0] = False
    unknown[0, 0] = False
    return OccupancyGrid(occupied=occupied, resolution_m=0.05, origin_m=(-1.25, 2.5), unknown=unknown)


def write_map(folder: Path, pixels: np.ndarray, *, magic: str = "P5", **meta: object) -> Path:
    rows, cols = pixels.shape
    if magic == "P5":
        data = f"P5\n# a comment\n{cols} {rows}\n255\n".encode() + pixels.astype(np.uint8).tobytes()
    else:
        body = "\n".join(" ".join(str(int(v)) for v in row) for row in pixels)
        data = f"P2\n{cols} {rows}\n255\n{body}\n".encode()
    (folder / "m.pgm").write_bytes(data)
    fields = {"image": "m.pgm", "resolution": 0.1, "origin": [0.0, 0.0, 0.0], "negate": 0,
              "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    fields.update(meta)
    path = folder / "m.yaml"
    path.write_text(yaml.safe_dump(fields))
    return path


def test_save_writes_exactly_the_nav2_yaml_and_a_p5_pgm(tmp_path: Path) -> None:
    grid = sample_grid()
    yaml_path = save_nav2_map(grid, tmp_path / "house.yaml")
    meta = yaml.safe_load(yaml_path.read_text())
    assert set(meta) == NAV2_KEYS
    assert meta == {
        "image": "house.pgm", "mode": "trinary", "resolution": 0.05, "origin": [-1.25, 2.5, 0.0],
        "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196,
    }
    data = (tmp_path / "house.pgm").read_bytes()
    header = b"P5\n40 30\n255\n"
    assert data.startswith(header)
    image = np.frombuffer(data[len(header):], dtype=np.uint8).reshape(30, 40)
    assert set(np.unique(image)) <= {0, 205, 254}
    assert image[0, 0] == 0  # grid row 29 (highest y) is image row 0
    assert image[29, 0] == 254
    assert np.array_equal(image[::-1] == 0, grid.occupied)
    assert np.array_equal(image[::-1] == 205, grid.unknown)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["house.pgm", "house.yaml"]  # no temp files


def test_unknown_grey_loads_as_free_under_the_old_0_25_free_threshold(tmp_path: Path) -> None:
    # Why save_nav2_map writes free_thresh 0.196: 205 has occupancy 0.196 < 0.25.
    pixels = np.array([[205]])
    assert not load_nav2_map(write_map(tmp_path, pixels, free_thresh=0.25)).unknown.any()
    assert load_nav2_map(write_map(tmp_path, pixels)).unknown.all()


def test_round_trip_preserves_the_grid(tmp_path: Path) -> None:
    grid = sample_grid()
    loaded = load_nav2_map(save_nav2_map(grid, tmp_path / "sub" / "map.yaml"))
    assert np.array_equal(loaded.occupied, grid.occupied)
    assert np.array_equal(loaded.unknown, grid.unknown)
    assert loaded.resolution_m == grid.resolution_m
    assert loaded.origin_m == grid.origin_m


def test_saving_again_replaces_the_files(tmp_path: Path) -> None:
    save_nav2_map(sample_grid(), tmp_path / "map.yaml")
    empty = OccupancyGrid(occupied=np.zeros((3, 4), dtype=bool), resolution_m=0.1)
    loaded = load_nav2_map(save_nav2_map(empty, tmp_path / "map.yaml"))
    assert loaded.shape == (3, 4) and not loaded.occupied.any() and not loaded.unknown.any()


def test_thresholds_and_negate_are_honoured(tmp_path: Path) -> None:
    # Shades 0, 100, 200, 255: occupancy (255 - v) / 255 = 1.0, 0.61, 0.22, 0.0.
    pixels = np.array([[0, 100, 200, 255]])
    plain = load_nav2_map(write_map(tmp_path, pixels, free_thresh=0.25))
    assert plain.occupied[0].tolist() == [True, False, False, False]
    assert plain.unknown[0].tolist() == [False, True, False, False]
    loose = load_nav2_map(write_map(tmp_path, pixels, occupied_thresh=0.5))
    assert loose.occupied[0].tolist() == [True, True, False, False]
    negated = load_nav2_map(write_map(tmp_path, pixels, negate=1))  # occupancy v / 255
    assert negated.occupied[0].tolist() == [False, False, True, True]
    assert negated.unknown[0].tolist() == [False, True, False, False]


def test_p2_pgm_and_relative_image_paths_and_origin(tmp_path: Path) -> None:
    (tmp_path / "img").mkdir()
    pixels = np.array([[0, 254], [254, 205]])
    path = write_map(tmp_path, pixels, magic="P2", origin=[1.0, -2.0, 0.0])
    (tmp_path / "m.pgm").rename(tmp_path / "img" / "m.pgm")
    meta = yaml.safe_load(path.read_text())
    meta["image"] = "img/m.pgm"
    path.write_text(yaml.safe_dump(meta))
    grid = load_nav2_map(path)
    assert grid.origin_m == (1.0, -2.0)
    assert grid.occupied.tolist() == [[False, False], [True, False]]  # row 0 is the bottom
    assert grid.unknown.tolist() == [[False, True], [False, False]]


def test_png_images_load_through_pillow(tmp_path: Path) -> None:
    Image = pytest.importorskip("PIL.Image")
    pixels = np.array([[0, 254, 205]], dtype=np.uint8)
    Image.fromarray(pixels, mode="L").save(tmp_path / "m.png")
    path = tmp_path / "m.yaml"
    path.write_text(yaml.safe_dump({"image": "m.png", "resolution": 0.05, "origin": [0, 0, 0],
                                    "negate": 0, "occupied_thresh": 0.65, "free_thresh": 0.196}))
    grid = load_nav2_map(path)
    assert grid.occupied.tolist() == [[True, False, False]]
    assert grid.unknown.tolist() == [[False, False, True]]


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        ({"image": None}, "missing key 'image'"),
        ({"resolution": None}, "missing key 'resolution'"),
        ({"resolution": -0.05}, "bad resolution"),
        ({"resolution": "fine"}, "'resolution' should be a number"),
        ({"origin": [0.0]}, "'origin' should be"),
        ({"origin": [0.0, 0.0, 0.5]}, "yaw"),
        ({"image": "nowhere.pgm"}, "image 'nowhere.pgm' not found"),
        ({"mode": "fancy"}, "unknown mode 'fancy'"),
        ({"negate": 3}, "'negate' should be 0 or 1"),
        ({"free_thresh": 0.9}, "thresholds"),
    ],
)
def test_bad_yaml_fields_raise_map_file_error_naming_file_and_problem(
    tmp_path: Path, change: dict[str, object], expected: str
) -> None:
    path = write_map(tmp_path, np.array([[0, 254]]))
    meta = yaml.safe_load(path.read_text())
    for key, value in change.items():
        if value is None:
            del meta[key]
        else:
            meta[key] = value
    path.write_text(yaml.safe_dump(meta))
    with pytest.raises(MapFileError, match=expected) as info:
        load_nav2_map(path)
    assert str(path) in str(info.value)
    assert isinstance(info.value, ValueError)


def test_missing_yaml_and_truncated_image_raise_map_file_error(tmp_path: Path) -> None:
    with pytest.raises(MapFileError, match="not found"):
        load_nav2_map(tmp_path / "absent.yaml")
    path = write_map(tmp_path, np.array([[0, 254]]))
    (tmp_path / "m.pgm").write_bytes(b"P5\n10 10\n255\n\x00\x01")
    with pytest.raises(MapFileError, match="truncated"):
        load_nav2_map(path)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=300))
def test_garbage_yaml_raises_only_map_file_error(tmp_path: Path, text: str) -> None:
    path = tmp_path / "g.yaml"
    path.write_text(text, encoding="utf-8")
    try:
        load_nav2_map(path)
    except MapFileError:
        pass


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    data=st.one_of(
        st.binary(max_size=400),
        st.builds(lambda body: b"P5\n4 3\n255\n" + body, st.binary(max_size=20)),
        st.builds(lambda body: b"P2\n2 2\n" + body.encode("utf-8", "replace"), st.text(max_size=40)),
    ),
    suffix=st.sampled_from([".pgm", ".png"]),
)
def test_garbage_images_raise_only_map_file_error(tmp_path: Path, data: bytes, suffix: str) -> None:
    (tmp_path / f"g{suffix}").write_bytes(data)
    path = tmp_path / "g.yaml"
    path.write_text(yaml.safe_dump({"image": f"g{suffix}", "resolution": 0.05, "origin": [0, 0, 0]}))
    try:
        grid = load_nav2_map(path)
    except MapFileError:
        return
    assert grid.occupied.shape == grid.unknown.shape
