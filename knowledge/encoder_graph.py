"""The MiniLM encoder layers as an ONNX model, written directly as protobuf bytes.

onnxruntime runs the six encoder layers about twice as fast as numpy on the project's machine
(one sentence: 7 against 14-16 ms; measured, not explained). In float32 the vectors agree with
the numpy forward pass to a cosine of 1 - 1e-7.

With ``input_ranges`` (``knowledge.encoder_ranges``) every dense layer runs in int8 instead,
about a third faster again on the project's AVX2 machine (3 texts of 35 tokens: 7.0 against
10.5 ms; one word: 1.2 against 2.7 ms). Each token's activations get their own scale, so a
text's vector does not depend on the texts it is batched with (onnxruntime's own dynamic
quantisation scales the whole batch at once, which moved a word's vector by a cosine of 0.002
with its batch-mates); the weights get 7 bits per output channel, so that AVX2's saturating
u8 x s8 pair sums (VPMADDUBSW) cannot overflow and every CPU sums the same integers; and the
activation outliers a few channels carry are moved into the weights first (SmoothQuant:
``x W^T = (x / s)(W s)^T``, ``s_j = range_j^a / max|W_:j|^(1-a)`` rounded to a power of
two). Over 1 500 phrases of the benchmark the int8 vectors stay within a cosine of 0.986 of
the float32 ones (median 0.997); the label vectors are built with the same int8 layers, so a
label and a phrase are compared in one arithmetic.

The model is built in memory from the safetensors weights at load. Writing the few protobuf
messages here keeps the ``onnx`` package (a second import of over a second) out of the process
and ships no second copy of the weights.

The graph takes the embedded tokens of several texts packed end to end, ``x`` (tokens, 384),
and an additive ``mask`` (tokens, tokens) that keeps each token's attention within its own
text, and returns the last hidden state, ``hidden`` (tokens, 384).
"""

from __future__ import annotations

import struct
from collections.abc import Iterator, Mapping

import numpy as np

OPSET = 20  # the first with Gelu(approximate="tanh")
IR_VERSION = 9

# ONNX enum values used below (onnx.proto3).
_FLOAT, _UINT8, _INT8, _INT64 = 1, 2, 3, 7  # TensorProto.DataType
_ATTR_FLOAT, _ATTR_INT, _ATTR_STRING, _ATTR_INTS = 1, 2, 3, 7  # AttributeProto.AttributeType


def _varint(value: int) -> bytes:
    value &= (1 << 64) - 1  # negative int64 as two's complement, ten bytes
    out = bytearray()
    while True:
        low = value & 0x7F
        value >>= 7
        if value:
            out.append(low | 0x80)
        else:
            out.append(low)
            return bytes(out)


def _key(field: int, wire_type: int) -> bytes:
    return _varint(field << 3 | wire_type)


def _int_field(field: int, value: int) -> bytes:
    return _key(field, 0) + _varint(value)


def _bytes_field(field: int, payload: bytes | str) -> bytes:
    data = payload.encode() if isinstance(payload, str) else payload
    return _key(field, 2) + _varint(len(data)) + data


def _attribute(name: str, value: int | float | str | tuple[int, ...]) -> bytes:
    """AttributeProto: name 1, f 2, i 3, s 4, ints 8, type 20."""
    body = _bytes_field(1, name)
    if isinstance(value, tuple):
        body += b"".join(_int_field(8, v) for v in value) + _int_field(20, _ATTR_INTS)
    elif isinstance(value, str):
        body += _bytes_field(4, value) + _int_field(20, _ATTR_STRING)
    elif isinstance(value, float):
        body += _key(2, 5) + struct.pack("<f", value) + _int_field(20, _ATTR_FLOAT)
    else:
        body += _int_field(3, value) + _int_field(20, _ATTR_INT)
    return body


def _node(op_type: str, inputs: list[str], output: str, **attributes: int | float | str | tuple[int, ...]) -> bytes:
    """NodeProto: input 1, output 2, op_type 4, attribute 5."""
    body = b"".join(_bytes_field(1, name) for name in inputs) + _bytes_field(2, output) + _bytes_field(4, op_type)
    body += b"".join(_bytes_field(5, _attribute(k, v)) for k, v in attributes.items())
    return body


def _tensor_field(field: int, name: str, array: np.ndarray) -> list[bytes | memoryview]:
    """A TensorProto (dims 1, data_type 2, name 8, raw_data 9, little-endian) as field ``field``
    of its parent, in pieces: the 42 MB of weights are copied once, when the pieces are joined."""
    kinds = {np.dtype(np.float32): _FLOAT, np.dtype(np.uint8): _UINT8, np.dtype(np.int8): _INT8,
             np.dtype(np.int64): _INT64}
    data = memoryview(np.ascontiguousarray(array, dtype=array.dtype.newbyteorder("<"))).cast("B")
    head = b"".join(_int_field(1, d) for d in array.shape) + _int_field(2, kinds[array.dtype]) + _bytes_field(8, name)
    head += _key(9, 2) + _varint(data.nbytes)
    return [_key(field, 2) + _varint(len(head) + data.nbytes), head, data]


def _value_info(name: str, dims: tuple[str | int, ...]) -> bytes:
    """ValueInfoProto of a float tensor: name 1, type 2 -> TypeProto.tensor_type 1 ->
    (elem_type 1, shape 2 -> dim 1 -> dim_value 1 | dim_param 2)."""
    shape = b"".join(
        _bytes_field(1, _bytes_field(2, d) if isinstance(d, str) else _int_field(1, d)) for d in dims
    )
    tensor_type = _int_field(1, _FLOAT) + _bytes_field(2, shape)
    return _bytes_field(1, name) + _bytes_field(2, _bytes_field(1, tensor_type))


class _GraphWriter:
    """Nodes with fresh output names; each call adds one and returns the name of its output."""

    def __init__(self) -> None:
        self.nodes: list[bytes] = []
        self._count = 0

    def __call__(self, op_type: str, *inputs: str, **attributes: int | float | str | tuple[int, ...]) -> str:
        self._count += 1
        output = f"n{self._count}"
        self.nodes.append(_node(op_type, list(inputs), output, **attributes))
        return output


def layer_prefixes(weights: Mapping[str, np.ndarray]) -> Iterator[str]:
    """"encoder.layer.0.", "encoder.layer.1.", ...: the prefixes of the BERT layers in ``weights``."""
    index = 0
    while f"encoder.layer.{index}.attention.self.query.weight" in weights:
        yield f"encoder.layer.{index}."
        index += 1


# The inputs of a layer's dense layers, by the name ``input_ranges`` keys them with (after the
# layer's prefix): query, key and value share one input.
DENSE_INPUTS = {"attention.self.query": "attention.self", "attention.self.key": "attention.self",
                "attention.self.value": "attention.self", "attention.output.dense": "attention.output.dense",
                "intermediate.dense": "intermediate.dense", "output.dense": "output.dense"}
SMOOTHING = 0.5  # SmoothQuant's a: half of an input channel's range moves into its weights
WEIGHT_LEVELS = 63  # 7-bit weights: 2 x 255 x 63 fits VPMADDUBSW's int16 pair sums


def _quantised_weight(weight: np.ndarray, smoothing: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``weight`` (out, in) times the input channels' smoothing, as int8 (in, out) with one
    float32 scale per output channel."""
    smoothed = weight * smoothing[None, :]
    scale = np.maximum(np.abs(smoothed).max(axis=1), 1e-12) / WEIGHT_LEVELS
    levels = np.clip(np.round(smoothed / scale[:, None]), -WEIGHT_LEVELS, WEIGHT_LEVELS)
    return np.ascontiguousarray(levels.T.astype(np.int8)), scale.astype(np.float32)


def encoder_model(weights: Mapping[str, np.ndarray], *, num_heads: int = 12,
                  input_ranges: Mapping[str, np.ndarray] | None = None) -> bytes:
    """A serialized ModelProto of the encoder layers in ``weights`` (a BERT state dict): float32,
    or int8 dense layers when ``input_ranges`` gives each dense input's largest magnitude per
    channel (keyed prefix + DENSE_INPUTS value)."""
    dim = weights["embeddings.word_embeddings.weight"].shape[1]
    head_dim = dim // num_heads
    g = _GraphWriter()
    constants: dict[str, np.ndarray] = {
        "heads_shape": np.asarray([0, num_heads, head_dim], dtype=np.int64),
        "flat_shape": np.asarray([0, dim], dtype=np.int64),
        "scale": np.asarray(1.0 / np.sqrt(head_dim), dtype=np.float32),
    }
    if input_ranges is not None:
        constants |= {"last_axis": np.asarray([-1], dtype=np.int64), "tiny": np.asarray(1e-12, dtype=np.float32),
                      "levels": np.asarray(127.0, dtype=np.float32), "offset": np.asarray(128.0, dtype=np.float32),
                      "zero_point": np.asarray(128, dtype=np.uint8)}
    used: list[str] = []
    made: dict[str, np.ndarray] = {}  # the int8 layers' initialisers
    quantised_inputs: dict[str, tuple[str, str, np.ndarray]] = {}

    def weight(name: str) -> str:
        used.append(name)
        return name

    def quantised_input(x: str, key: str, sharers: list[str]) -> tuple[str, str, np.ndarray]:
        """``x``, the input of the dense layers ``sharers``, smoothed and as uint8 levels around
        128 with one scale per token: (levels, scale, the smoothing the weights take on)."""
        if key not in quantised_inputs:
            weight_range = np.max([np.abs(weights[n + ".weight"]).max(axis=0) for n in sharers], axis=0)
            smoothing = (np.maximum(input_ranges[key], 1e-5) ** SMOOTHING
                         / np.maximum(weight_range, 1e-5) ** (1.0 - SMOOTHING))
            # Powers of two: exact to multiply by, and a range measured a last bit differently
            # (another BLAS thread count) gives the same weights instead of other rounding.
            smoothing = np.exp2(np.round(np.log2(smoothing))).astype(np.float32)
            made[key + ".unsmoothing"] = (1.0 / smoothing).astype(np.float32)
            smoothed = g("Mul", x, key + ".unsmoothing")
            token_scale = g("Div", g("Max", g("ReduceMax", g("Abs", smoothed), "last_axis", keepdims=1), "tiny"), "levels")
            levels = g("Cast", g("Add", g("Round", g("Div", smoothed, token_scale)), "offset"), to=_UINT8)
            quantised_inputs[key] = (levels, token_scale, smoothing)
        return quantised_inputs[key]

    def dense(x: str, prefix: str, name: str) -> str:  # torch's (out, in) layout: x @ W.T + b
        full = prefix + name
        if input_ranges is None:
            return g("Gemm", x, weight(full + ".weight"), weight(full + ".bias"), transB=1)
        shared = DENSE_INPUTS[name]
        levels, token_scale, smoothing = quantised_input(x, prefix + shared,
                                                         [prefix + n for n, k in DENSE_INPUTS.items() if k == shared])
        made[full + ".levels"], made[full + ".scale"] = _quantised_weight(weights[full + ".weight"], smoothing)
        sums = g("Cast", g("MatMulInteger", levels, full + ".levels", "zero_point"), to=_FLOAT)
        return g("Add", g("Mul", g("Mul", sums, token_scale), full + ".scale"), weight(full + ".bias"))

    def layer_norm(x: str, name: str) -> str:
        return g("LayerNormalization", x, weight(name + ".weight"), weight(name + ".bias"), axis=-1, epsilon=1e-12)

    x = "x"
    for p in layer_prefixes(weights):
        q, k, v = (g("Reshape", dense(x, p, "attention.self." + n), "heads_shape") for n in ("query", "key", "value"))
        scores = g("MatMul", g("Transpose", q, perm=(1, 0, 2)), g("Transpose", k, perm=(1, 2, 0)))
        scores = g("Add", g("Mul", scores, "scale"), "mask")
        context = g("MatMul", g("Softmax", scores, axis=-1), g("Transpose", v, perm=(1, 0, 2)))
        context = g("Reshape", g("Transpose", context, perm=(1, 0, 2)), "flat_shape")
        x = layer_norm(g("Add", dense(context, p, "attention.output.dense"), x), p + "attention.output.LayerNorm")
        inner = g("Gelu", dense(x, p, "intermediate.dense"), approximate="tanh")
        x = layer_norm(g("Add", dense(inner, p, "output.dense"), x), p + "output.LayerNorm")
    if x == "x":
        raise ValueError("no encoder layers found in the weights (expected 'encoder.layer.0....')")
    g.nodes.append(_node("Identity", [x], "hidden"))

    graph: list[bytes | memoryview] = [_bytes_field(1, n) for n in g.nodes] + [_bytes_field(2, "minilm_encoder")]
    initialisers = {**constants, **{name: weights[name] for name in used}, **made}
    for name, value in initialisers.items():
        graph += _tensor_field(5, name, value)
    graph += [_bytes_field(11, _value_info("x", ("tokens", dim))), _bytes_field(11, _value_info("mask", ("tokens", "tokens"))),
              _bytes_field(12, _value_info("hidden", ("tokens", dim)))]
    opset = _bytes_field(1, "") + _int_field(2, OPSET)
    graph_size = sum(len(part) if isinstance(part, bytes) else part.nbytes for part in graph)
    return b"".join([_int_field(1, IR_VERSION), _bytes_field(8, opset), _key(7, 2), _varint(graph_size), *graph])


class OnnxEncoderLayers:
    """The encoder layers run by onnxruntime on one thread (int8 with ``input_ranges``).

    One thread, because a second gained nothing measurable on the two-core machine (corpus p95
    parse 17.6 ms on one thread, 17.8 on two when the other core was idle, measured interleaved),
    a second session cost 0.12 s of load, and a spinning worker slowed the rest of the parse
    (p95 32 ms).

    Raises ImportError when onnxruntime is not installed.
    """

    def __init__(self, weights: Mapping[str, np.ndarray], *, num_heads: int = 12,
                 input_ranges: Mapping[str, np.ndarray] | None = None) -> None:
        import onnxruntime

        options = onnxruntime.SessionOptions()
        options.intra_op_num_threads = 1
        options.inter_op_num_threads = 1
        options.log_severity_level = 3  # errors only: no optimiser notices on stderr
        self._session = onnxruntime.InferenceSession(
            encoder_model(weights, num_heads=num_heads, input_ranges=input_ranges), options,
            providers=["CPUExecutionProvider"]
        )

    def __call__(self, x: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """The last hidden state of the packed tokens ``x`` (tokens, dim), float32."""
        return self._session.run(["hidden"], {"x": x, "mask": mask})[0]
