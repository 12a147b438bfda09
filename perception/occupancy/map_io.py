"""Occupancy grids to and from the Nav2 map_server format (``NAME.yaml`` + ``NAME.pgm``).

Usage: ``save_nav2_map(grid, "maps/house.yaml")``; ``grid = load_nav2_map("maps/house.yaml")``.

Saved maps are trinary PGM (P5): 254 free, 0 occupied, 205 unknown; image row 0 is the top
(highest y), whereas ``OccupancyGrid`` row 0 is the lowest y. Loading follows map_server: a
pixel's occupancy is ``(255 - v) / 255`` (``v / 255`` when ``negate`` is 1); above
``occupied_thresh`` it is occupied, below ``free_thresh`` free, otherwise unknown. PGM (P5, P2)
is parsed here; other image formats (PNG, ...) go through Pillow or imageio when installed.
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path

import numpy as np
import yaml

from executive.messages import OccupancyGrid

FREE_PIXEL = 254
OCCUPIED_PIXEL = 0
UNKNOWN_PIXEL = 205
OCCUPIED_THRESH = 0.65
# Nav2 map_saver writes 0.196 in trinary mode (navigation2 PR #5278, as ROS 1 did): with 0.25 the
# unknown grey 205, whose occupancy is (255 - 205) / 255 = 0.196, would load back as free.
FREE_THRESH = 0.196
_MODES = ("trinary", "scale", "raw")


class MapFileError(ValueError):
    """A map YAML or image that cannot be read; the message names the file and the problem."""


# ---------------------------------------------------------------------------------- saving


def save_nav2_map(grid: OccupancyGrid, yaml_path: str | os.PathLike[str]) -> Path:
    """Write ``yaml_path`` and the PGM beside it (same stem), each atomically. Returns the YAML path."""
    yaml_path = Path(yaml_path)
    if yaml_path.suffix.lower() not in (".yaml", ".yml"):
        raise ValueError(f"map path {str(yaml_path)!r} should end in .yaml")
    folder = yaml_path.parent
    folder.mkdir(parents=True, exist_ok=True)
    pgm_path = yaml_path.with_suffix(".pgm")

    occupied = np.asarray(grid.occupied, dtype=bool)
    pixels = np.full(occupied.shape, FREE_PIXEL, dtype=np.uint8)
    if grid.unknown is not None:
        pixels[np.asarray(grid.unknown, dtype=bool)] = UNKNOWN_PIXEL
    pixels[occupied] = OCCUPIED_PIXEL
    image = np.ascontiguousarray(pixels[::-1])  # image row 0 is the top: highest y
    rows, cols = image.shape
    pgm_bytes = f"P5\n{cols} {rows}\n255\n".encode("ascii") + image.tobytes()

    x0, y0 = (float(v) for v in grid.origin_m)
    yaml_text = (
        f"image: {pgm_path.name}\n"
        "mode: trinary\n"
        f"resolution: {float(grid.resolution_m)!r}\n"
        f"origin: [{x0!r}, {y0!r}, 0.0]\n"
        "negate: 0\n"
        f"occupied_thresh: {OCCUPIED_THRESH}\n"
        f"free_thresh: {FREE_THRESH}\n"
    )
    # The image first, so a reader never finds a new YAML pointing at an old image.
    _write_atomically(pgm_path, pgm_bytes)
    _write_atomically(yaml_path, yaml_text.encode("utf-8"))
    return yaml_path


def _write_atomically(path: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


# ---------------------------------------------------------------------------------- loading


def load_nav2_map(yaml_path: str | os.PathLike[str]) -> OccupancyGrid:
    """Read a map_server YAML and its image; raises ``MapFileError`` for anything malformed."""
    yaml_path = Path(yaml_path)
    where = str(yaml_path)
    try:
        text = yaml_path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise MapFileError(f"{where}: map file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise MapFileError(f"{where}: cannot read the map file ({exc})") from None
    try:
        meta = yaml.safe_load(text)
    except (yaml.YAMLError, ValueError, TypeError, OverflowError, RecursionError) as exc:
        # PyYAML raises plain ValueError for impossible dates and the like.
        raise MapFileError(f"{where}: not valid YAML ({_one_line(exc)})") from None
    if not isinstance(meta, dict):
        raise MapFileError(
            f"{where}: expected a mapping with keys image, resolution, origin; got {type(meta).__name__}"
        )

    for key in ("image", "resolution", "origin"):
        if key not in meta:
            raise MapFileError(
                f"{where}: missing key {key!r} (a Nav2 map needs image, resolution, origin)"
            )
    image_name = meta["image"]
    if not isinstance(image_name, str) or not image_name.strip():
        raise MapFileError(f"{where}: 'image' should be a file name, got {image_name!r}")
    resolution = _number(meta["resolution"], "resolution", where)
    if not resolution > 0.0 or not math.isfinite(resolution):
        raise MapFileError(
            f"{where}: bad resolution {meta['resolution']!r}; "
            "expected a positive number of metres per cell"
        )
    origin = meta["origin"]
    if not isinstance(origin, (list, tuple)) or len(origin) not in (2, 3):
        raise MapFileError(f"{where}: 'origin' should be [x, y, yaw], got {origin!r}")
    ox, oy = (_number(v, "origin", where) for v in origin[:2])
    yaw = _number(origin[2], "origin", where) if len(origin) == 3 else 0.0
    if not all(math.isfinite(v) for v in (ox, oy, yaw)):
        raise MapFileError(f"{where}: 'origin' should hold finite numbers, got {origin!r}")
    if abs(yaw) > 1e-9:
        raise MapFileError(
            f"{where}: origin yaw {yaw!r} is not supported; only axis-aligned maps (yaw 0.0)"
        )
    mode = meta.get("mode", "trinary")
    if mode not in _MODES:
        raise MapFileError(f"{where}: unknown mode {mode!r}; expected one of {', '.join(_MODES)}")
    negate = meta.get("negate", 0)
    if isinstance(negate, bool):
        negate = int(negate)
    if negate not in (0, 1):
        raise MapFileError(f"{where}: 'negate' should be 0 or 1, got {negate!r}")
    occupied_thresh = _number(meta.get("occupied_thresh", OCCUPIED_THRESH), "occupied_thresh", where)
    free_thresh = _number(meta.get("free_thresh", FREE_THRESH), "free_thresh", where)
    if not (0.0 <= free_thresh <= occupied_thresh <= 1.0):
        raise MapFileError(
            f"{where}: thresholds should satisfy 0 <= free_thresh ({free_thresh!r}) "
            f"<= occupied_thresh ({occupied_thresh!r}) <= 1"
        )

    image_path = Path(image_name)
    if not image_path.is_absolute():
        image_path = yaml_path.parent / image_path
    if not image_path.is_file():
        raise MapFileError(f"{where}: image {image_name!r} not found (looked for {image_path})")
    shade, alpha, maxval = _read_image(image_path)

    if mode == "raw":
        value = shade  # occupancy in percent, as written by map_saver in raw mode
        unknown = (value > 100) | (alpha < 1.0)
        occupied = ~unknown & (value >= occupied_thresh * 100.0)
        free = ~unknown & (value <= free_thresh * 100.0)
        unknown |= ~(occupied | free)
    else:
        norm = shade / maxval
        occ = norm if negate else 1.0 - norm
        occupied = occ > occupied_thresh
        free = occ < free_thresh
        unknown = ~(occupied | free) | (alpha < 1.0)
        occupied &= ~unknown
    return OccupancyGrid(
        occupied=np.ascontiguousarray(occupied[::-1]),
        resolution_m=resolution,
        origin_m=(ox, oy),
        unknown=np.ascontiguousarray(unknown[::-1]),
    )


def _number(value: object, key: str, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MapFileError(f"{where}: {key!r} should be a number, got {value!r}")
    return float(value)


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split())


def _read_image(path: Path) -> tuple[np.ndarray, np.ndarray, float]:
    """(shade, alpha in [0, 1], maximum value) with image row 0 the top."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise MapFileError(f"{path}: cannot read the map image ({exc})") from None
    if data[:2] in (b"P5", b"P2"):
        shade = _parse_pgm(data, path)
        maxval = float(_pgm_header(data, path)[3])
        return shade, np.ones(shade.shape), maxval
    return _read_other_image(path)


def _pgm_header(data: bytes, path: Path) -> tuple[bytes, int, int, int, int]:
    """(magic, width, height, maxval, offset of the raster)."""
    tokens: list[bytes] = []
    i, n = 0, len(data)
    while len(tokens) < 4:
        while i < n and data[i : i + 1].isspace():
            i += 1
        if i < n and data[i : i + 1] == b"#":
            while i < n and data[i : i + 1] not in (b"\n", b"\r"):
                i += 1
            continue
        if i >= n:
            raise MapFileError(f"{path}: truncated PGM header")
        j = i
        while j < n and not data[j : j + 1].isspace() and data[j : j + 1] != b"#":
            j += 1
        tokens.append(data[i:j])
        i = j
    magic = tokens[0]
    try:
        width, height, maxval = (int(t) for t in tokens[1:])
    except ValueError:
        raise MapFileError(f"{path}: bad PGM header {b' '.join(tokens)!r}; expected width height maxval") from None
    if width <= 0 or height <= 0 or width * height > 100_000_000:
        raise MapFileError(f"{path}: bad PGM size {width}x{height}")
    if not 0 < maxval < 65536:
        raise MapFileError(f"{path}: bad PGM maxval {maxval}; expected 1..65535")
    return magic, width, height, maxval, i + 1  # one whitespace byte ends the header


def _parse_pgm(data: bytes, path: Path) -> np.ndarray:
    magic, width, height, maxval, offset = _pgm_header(data, path)
    count = width * height
    if magic == b"P5":
        dtype = np.dtype(">u2") if maxval > 255 else np.dtype(np.uint8)
        need = count * dtype.itemsize
        raster = data[offset : offset + need]
        if len(raster) < need:
            raise MapFileError(f"{path}: PGM raster truncated ({len(raster)} of {need} bytes)")
        values = np.frombuffer(raster, dtype=dtype).astype(float)
    else:
        try:
            values = np.array([int(t) for t in data[offset - 1 :].decode("ascii").split()], dtype=np.int64)
        except (ValueError, OverflowError, UnicodeDecodeError):
            raise MapFileError(f"{path}: P2 raster holds something other than integers") from None
        if values.size < count:
            raise MapFileError(f"{path}: PGM raster truncated ({values.size} of {count} values)")
        values = values[:count].astype(float)
    if values.max(initial=0.0) > maxval or values.min(initial=0.0) < 0:
        raise MapFileError(f"{path}: PGM values outside 0..{maxval}")
    return values.reshape(height, width)


def _read_other_image(path: Path) -> tuple[np.ndarray, np.ndarray, float]:
    pixels = _decode_with_available_library(path)
    pixels = np.asarray(pixels)
    if pixels.dtype == np.uint16:
        maxval = 65535.0
    elif pixels.dtype == np.uint8 or pixels.dtype == np.bool_:
        maxval = 255.0 if pixels.dtype == np.uint8 else 1.0
    else:
        raise MapFileError(f"{path}: unsupported image sample type {pixels.dtype}")
    pixels = pixels.astype(float)
    if pixels.ndim == 2:
        return pixels, np.ones(pixels.shape), maxval
    if pixels.ndim == 3 and pixels.shape[2] in (1, 2, 3, 4):
        channels = pixels.shape[2]
        has_alpha = channels in (2, 4)
        colour = pixels[:, :, : channels - 1] if has_alpha else pixels
        alpha = pixels[:, :, -1] / maxval if has_alpha else np.ones(pixels.shape[:2])
        return colour.mean(axis=2), alpha, maxval
    raise MapFileError(f"{path}: unsupported image shape {pixels.shape}")


def _decode_with_available_library(path: Path) -> np.ndarray:
    """Pillow if installed, else imageio; only one, so a bad file fails with one clear reason."""
    try:
        from PIL import Image
    except ImportError:
        pass
    else:
        try:
            with Image.open(path) as img:
                if img.mode not in ("L", "LA", "RGB", "RGBA", "I;16", "1"):
                    img = img.convert("RGBA" if "A" in img.getbands() else "RGB")
                return np.array(img)
        except Exception as exc:  # noqa: BLE001 - any decoder failure means a bad image
            raise MapFileError(f"{path}: cannot decode the map image ({_one_line(exc)})") from None
    try:
        import imageio.v3 as iio
    except ImportError:
        raise MapFileError(
            f"{path}: not a PGM, and neither Pillow nor imageio is installed to read other formats"
        ) from None
    try:
        return np.asarray(iio.imread(path))
    except Exception as exc:  # noqa: BLE001
        raise MapFileError(f"{path}: cannot decode the map image ({_one_line(exc)})") from None
