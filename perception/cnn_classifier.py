"""Labels for object and furniture crops from the CNNs trained by ``errand train-detector``.

    classifier = CnnClassifier.load()                      # the shipped weights, cached
    classifier.classify([crop_a, crop_b], "object")
    # [[("mug", 0.91), ("cup", 0.04), ...], [("book", 0.77), ...]]   top-5, best first

A crop is an (H, W, 3) uint8 RGB array of any size, for example a proposal's pixel box with some
background around it; it is letterboxed to the network's square input (aspect ratio kept,
mid-grey bars), exactly as the training crops were. The probabilities are the softmax over all
catalog types of the kind, so the five returned sum to at most 1.
"""

from __future__ import annotations

import functools
import importlib.resources
import io
import logging
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import torch

from perception.cnn_model import CropNet, normalise

log = logging.getLogger(__name__)

KINDS = ("object", "furniture")
WEIGHT_FILES = {"object": "objects.pt", "furniture": "furniture.pt"}
WEIGHTS_FORMAT = "errand/crop-cnn/v1"
PAD_VALUE = 128
TOP_K = 5
_BATCH = 256


class WeightsError(ValueError):
    """A weights file is missing, foreign or inconsistent."""


@dataclass(frozen=True, slots=True)
class ClassifierHead:
    """One trained network and what its outputs mean."""

    kind: str
    net: CropNet
    class_names: tuple[str, ...]
    input_px: int


def prepare_crop(crop: np.ndarray, size_px: int) -> np.ndarray:
    """Letterbox ``crop`` into a ``size_px`` square: the rule the training crops follow."""
    h, w = crop.shape[:2]
    scale = size_px / max(h, w)
    new_w = min(size_px, max(1, round(w * scale)))
    new_h = min(size_px, max(1, round(h * scale)))
    interpolation = cv2.INTER_AREA if scale < 1.0 else cv2.INTER_LINEAR
    resized = cv2.resize(np.ascontiguousarray(crop), (new_w, new_h), interpolation=interpolation)
    out = np.full((size_px, size_px, 3), PAD_VALUE, dtype=np.uint8)
    top, left = (size_px - new_h) // 2, (size_px - new_w) // 2
    out[top : top + new_h, left : left + new_w] = resized
    return out


def head_to_bytes(head: ClassifierHead) -> bytes:
    """The weights file for ``head``: float16 tensors plus the label set and input size."""
    state = {
        name: (t.to(torch.float16) if t.is_floating_point() else t).clone()
        for name, t in head.net.state_dict().items()
    }
    payload = {
        "format": WEIGHTS_FORMAT,
        "kind": head.kind,
        "class_names": list(head.class_names),
        "input_px": head.input_px,
        "widths": [
            int(m.out_channels) for m in head.net.features if isinstance(m, torch.nn.Conv2d)
        ],
        "state_dict": state,
    }
    buffer = io.BytesIO()
    torch.save(payload, buffer)
    return buffer.getvalue()


def head_from_bytes(blob: bytes, *, source: str) -> ClassifierHead:
    try:
        payload = torch.load(io.BytesIO(blob), map_location="cpu", weights_only=True)
    except Exception as error:  # torch raises several types for a corrupt file
        raise WeightsError(f"{source}: not a readable weights file ({error})") from error
    if not isinstance(payload, dict) or payload.get("format") != WEIGHTS_FORMAT:
        raise WeightsError(f"{source}: expected format {WEIGHTS_FORMAT!r}")
    kind = payload["kind"]
    if kind not in KINDS:
        raise WeightsError(f"{source}: kind {kind!r} is not one of {', '.join(KINDS)}")
    names = tuple(str(n) for n in payload["class_names"])
    net = CropNet(num_classes=len(names), widths=tuple(int(w) for w in payload["widths"]))
    state = {
        name: (t.to(torch.float32) if t.is_floating_point() else t)
        for name, t in payload["state_dict"].items()
    }
    try:
        net.load_state_dict(state)
    except RuntimeError as error:
        raise WeightsError(f"{source}: weights do not fit the network ({error})") from error
    net.eval()
    return ClassifierHead(kind, net, names, int(payload["input_px"]))


def head_probabilities(head: ClassifierHead, batch: np.ndarray) -> np.ndarray:
    """(N, classes) probabilities for letterboxed (N, S, S, 3) uint8 crops.

    Averages the crop and its mirror image (training mirrors too): steadier for a few
    microseconds a crop.
    """
    out = []
    with torch.inference_mode():
        for start in range(0, len(batch), _BATCH):
            x = normalise(torch.from_numpy(batch[start : start + _BATCH]))
            logits = torch.cat([head.net(x), head.net(x.flip(3))])
            p = torch.softmax(logits, dim=1)
            out.append(((p[: len(x)] + p[len(x) :]) / 2).numpy())
    if not out:
        return np.zeros((0, len(head.class_names)), dtype=np.float32)
    return np.concatenate(out)


class CnnClassifier:
    """Top-k labels with probabilities for object and furniture crops."""

    def __init__(self, *, heads: dict[str, ClassifierHead]) -> None:
        missing = [k for k in KINDS if k not in heads]
        if missing:
            raise ValueError(f"CnnClassifier needs a head for every kind; missing {missing}")
        self._heads = dict(heads)

    @classmethod
    def load(cls) -> CnnClassifier:
        """The classifier with the weights shipped in ``perception/weights`` (loaded once)."""
        return _shipped()

    @classmethod
    def from_dir(cls, directory: str | Path) -> CnnClassifier:
        """A classifier from weights written by ``errand train-detector --out DIR``."""
        folder = Path(directory)
        heads = {}
        for kind, filename in WEIGHT_FILES.items():
            path = folder / filename
            if not path.is_file():
                raise WeightsError(f"{path}: no such weights file (run errand train-detector)")
            heads[kind] = head_from_bytes(path.read_bytes(), source=str(path))
        return cls(heads=heads)

    def labels(self, kind: str) -> tuple[str, ...]:
        return self._head(kind).class_names

    def input_px(self, kind: str) -> int:
        return self._head(kind).input_px

    def classify(
        self, rgb_crops: Sequence[np.ndarray], kind: str, *, top_k: int = TOP_K
    ) -> list[list[tuple[str, float]]]:
        """For each crop, the ``top_k`` (label, probability) pairs, most probable first."""
        probabilities = self.probabilities(rgb_crops, kind)
        names = self._head(kind).class_names
        k = min(top_k, len(names))
        order = np.argsort(-probabilities, axis=1, kind="stable")[:, :k]
        return [
            [(names[j], float(row[j])) for j in best] for row, best in zip(probabilities, order)
        ]

    def probabilities(self, rgb_crops: Sequence[np.ndarray], kind: str) -> np.ndarray:
        """(N, classes) softmax probabilities, columns in ``labels(kind)`` order."""
        head = self._head(kind)
        if len(rgb_crops) == 0:
            return np.zeros((0, len(head.class_names)), dtype=np.float32)
        batch = np.stack(
            [prepare_crop(_checked(crop, i), head.input_px) for i, crop in enumerate(rgb_crops)]
        )
        return head_probabilities(head, batch)

    def _head(self, kind: str) -> ClassifierHead:
        if kind not in self._heads:
            raise ValueError(f"unknown crop kind {kind!r}; expected one of {', '.join(KINDS)}")
        return self._heads[kind]


def _checked(crop: np.ndarray, index: int) -> np.ndarray:
    if not isinstance(crop, np.ndarray) or crop.ndim != 3 or crop.shape[2] not in (3, 4):
        shape = getattr(crop, "shape", None)
        raise ValueError(f"crop {index}: expected an (H, W, 3) RGB array, got shape {shape}")
    if crop.shape[0] == 0 or crop.shape[1] == 0:
        raise ValueError(f"crop {index} is empty (shape {crop.shape}); skip it before classifying")
    if crop.dtype != np.uint8:
        raise ValueError(f"crop {index}: expected dtype uint8, got {crop.dtype}")
    return crop[..., :3]


@functools.cache
def _shipped() -> CnnClassifier:
    folder = importlib.resources.files("perception.weights")
    heads = {}
    for kind, filename in WEIGHT_FILES.items():
        resource = folder.joinpath(filename)
        if not resource.is_file():
            raise WeightsError(
                f"perception/weights/{filename} is missing from the package; "
                "run errand train-detector"
            )
        source = f"perception/weights/{filename}"
        heads[kind] = head_from_bytes(resource.read_bytes(), source=source)
    log.debug("loaded CNN weights for %s", ", ".join(KINDS))
    return CnnClassifier(heads=heads)
