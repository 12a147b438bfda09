"""The dense-input ranges the int8 encoder is calibrated with (package data).

The int8 layers (``knowledge.encoder_graph``) move the outliers of each dense layer's input
channels into its weights, by how far each channel reaches over representative text. The build
step (``knowledge.build_ontology``) measures that with the float32 numpy layers over every
label and situation sentence of the ontology (about 4 000 phrases, none from the benchmark
corpus; ``MiniLMEncoder.dense_input_ranges``) and ships it as ``encoder_ranges.npz``: for each
of the six layers, the largest magnitude per channel of its four dense inputs (24 small arrays).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

RANGES_FILE = "encoder_ranges.npz"


def load(path: Path | None = None) -> dict[str, np.ndarray] | None:
    """The shipped ranges (or those at ``path``), None when the file is missing."""
    source = path if path is not None else Path(__file__).resolve().parent / RANGES_FILE
    if not source.is_file():
        return None
    with np.load(source, allow_pickle=False) as data:
        return {key: np.asarray(data[key], dtype=np.float32) for key in data.files}
