"""The MiniLM encoder layers as an ONNX model, written directly as protobuf bytes.

onnxruntime runs the six encoder layers about twice as fast as numpy on the project's machine
(one sentence: 7 against 14-16 ms; measured, not explained), with the same float32 arithmetic:
vectors agree with the numpy forward pass to a cosine of 1 - 1e-7, so the shipped label vectors
and every similarity threshold stay valid. (Dynamic int8 quantisation was 2-3 times faster
again but moved vectors by a cosine of up to 0.03-0.19: too far for the thresholds.)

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
_FLOAT, _INT64 = 1, 7  # TensorProto.DataType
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
    kinds = {np.dtype(np.float32): _FLOAT, np.dtype(np.int64): _INT64}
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


def encoder_model(weights: Mapping[str, np.ndarray], *, num_heads: int = 12) -> bytes:
    """A serialized ModelProto of the encoder layers in ``weights`` (a BERT state dict)."""
    dim = weights["embeddings.word_embeddings.weight"].shape[1]
    head_dim = dim // num_heads
    g = _GraphWriter()
    constants = {
        "heads_shape": np.asarray([0, num_heads, head_dim], dtype=np.int64),
        "flat_shape": np.asarray([0, dim], dtype=np.int64),
        "scale": np.asarray(1.0 / np.sqrt(head_dim), dtype=np.float32),
    }
    used: list[str] = []

    def weight(name: str) -> str:
        used.append(name)
        return name

    def dense(x: str, name: str) -> str:  # torch's (out, in) layout: x @ W.T + b
        return g("Gemm", x, weight(name + ".weight"), weight(name + ".bias"), transB=1)

    def layer_norm(x: str, name: str) -> str:
        return g("LayerNormalization", x, weight(name + ".weight"), weight(name + ".bias"), axis=-1, epsilon=1e-12)

    x = "x"
    for p in layer_prefixes(weights):
        attn = p + "attention.self."
        q, k, v = (g("Reshape", dense(x, attn + n), "heads_shape") for n in ("query", "key", "value"))
        scores = g("MatMul", g("Transpose", q, perm=(1, 0, 2)), g("Transpose", k, perm=(1, 2, 0)))
        scores = g("Add", g("Mul", scores, "scale"), "mask")
        context = g("MatMul", g("Softmax", scores, axis=-1), g("Transpose", v, perm=(1, 0, 2)))
        context = g("Reshape", g("Transpose", context, perm=(1, 0, 2)), "flat_shape")
        x = layer_norm(g("Add", dense(context, p + "attention.output.dense"), x), p + "attention.output.LayerNorm")
        inner = g("Gelu", dense(x, p + "intermediate.dense"), approximate="tanh")
        x = layer_norm(g("Add", dense(inner, p + "output.dense"), x), p + "output.LayerNorm")
    if x == "x":
        raise ValueError("no encoder layers found in the weights (expected 'encoder.layer.0....')")
    g.nodes.append(_node("Identity", [x], "hidden"))

    graph: list[bytes | memoryview] = [_bytes_field(1, n) for n in g.nodes] + [_bytes_field(2, "minilm_encoder")]
    for name, value in [*constants.items(), *((name, weights[name]) for name in used)]:
        graph += _tensor_field(5, name, value)
    graph += [_bytes_field(11, _value_info("x", ("tokens", dim))), _bytes_field(11, _value_info("mask", ("tokens", "tokens"))),
              _bytes_field(12, _value_info("hidden", ("tokens", dim)))]
    opset = _bytes_field(1, "") + _int_field(2, OPSET)
    graph_size = sum(len(part) if isinstance(part, bytes) else part.nbytes for part in graph)
    return b"".join([_int_field(1, IR_VERSION), _bytes_field(8, opset), _key(7, 2), _varint(graph_size), *graph])


class OnnxEncoderLayers:
    """The encoder layers run by onnxruntime on one thread.

    One thread, because a second gained nothing measurable on the two-core machine (corpus p95
    parse 17.6 ms on one thread, 17.8 on two when the other core was idle, measured interleaved),
    a second session cost 0.12 s of load, and a spinning worker slowed the rest of the parse
    (p95 32 ms).

    Raises ImportError when onnxruntime is not installed.
    """

    def __init__(self, weights: Mapping[str, np.ndarray], *, num_heads: int = 12) -> None:
        import onnxruntime

        options = onnxruntime.SessionOptions()
        options.intra_op_num_threads = 1
        options.inter_op_num_threads = 1
        options.log_severity_level = 3  # errors only: no optimiser notices on stderr
        self._session = onnxruntime.InferenceSession(
            encoder_model(weights, num_heads=num_heads), options, providers=["CPUExecutionProvider"]
        )

    def __call__(self, x: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """The last hidden state of the packed tokens ``x`` (tokens, dim), float32."""
        return self._session.run(["hidden"], {"x": x, "mask": mask})[0]
