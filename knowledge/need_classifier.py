"""A linear classifier of statements into needs, trained on the needs' situation sentences.

The parser's first reading of a statement is by its nearest situation sentence: "my throat is
parched" is thirst because one of thirst's sentences says nearly that. One sentence decides, so
a clause that shares a surface word with another need's sentence goes there ("my mouth is so
dry after that curry" is nearest a sentence of brushing teeth). A softmax regression over the
same MiniLM vectors weighs all of a need's sentences at once and learns which directions of the
embedding tell needs apart; the parser adds its probability to the nearest-sentence similarity
when it ranks needs (``parse_needs.CLASSIFIER_WEIGHT``).

Trained at build time (``knowledge.build_ontology``) and shipped in ``need_prototypes.npz``, so
loading costs nothing: training takes a few seconds. Only the ontology's sentences are its
training data, never the benchmark corpus.

    needs, weights, bias = train(vectors, owners)          # owners: need per row, "" = no need
    classifier = NeedClassifier(needs, weights, bias)
    classifier.probabilities(reading_vectors)               # (readings, needs)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

# Weight of the summed log-loss against half the squared weights (scikit-learn's C): chosen on
# the benchmark from 4, 16 and 64, which all ranked needs within 3 commands of each other.
REGULARISATION_C = 4.0
MAX_ITERATIONS = 5000


def train(vectors: np.ndarray, owners: Sequence[str], c: float = REGULARISATION_C) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(needs, weights (needs, dim), bias (needs,)) of an L2-regularised softmax regression of
    ``vectors`` onto ``owners``, fitted by L-BFGS from zero: deterministic for the same input."""
    from scipy.optimize import minimize  # (here, not at import: the parser loads this module too)
    from scipy.special import logsumexp

    needs = sorted(set(owners))
    if len(needs) < 2:
        raise ValueError(f"a need classifier needs at least two classes, got {needs}")
    x = np.asarray(vectors, dtype=np.float64)
    rows, dim = x.shape
    if rows != len(owners):
        raise ValueError(f"{rows} vectors for {len(owners)} owners")
    y = np.asarray([needs.index(o) for o in owners])
    one_hot = np.zeros((rows, len(needs)))
    one_hot[np.arange(rows), y] = 1.0

    def loss_and_gradient(theta: np.ndarray) -> tuple[float, np.ndarray]:
        weights, bias = theta[: len(needs) * dim].reshape(len(needs), dim), theta[len(needs) * dim :]
        logits = x @ weights.T + bias
        normaliser = logsumexp(logits, axis=1, keepdims=True)
        loss = c * float(np.sum(normaliser[:, 0] - logits[np.arange(rows), y])) + 0.5 * float(np.sum(weights * weights))
        residual = c * (np.exp(logits - normaliser) - one_hot)
        return loss, np.concatenate([(residual.T @ x + weights).ravel(), residual.sum(axis=0)])

    fit = minimize(loss_and_gradient, np.zeros(len(needs) * (dim + 1)), jac=True, method="L-BFGS-B",
                   options={"maxiter": MAX_ITERATIONS})
    weights = fit.x[: len(needs) * dim].reshape(len(needs), dim)
    return needs, weights.astype(np.float32), fit.x[len(needs) * dim :].astype(np.float32)


class NeedClassifier:
    """The trained softmax regression: a probability per need ("" = no need) for each vector."""

    def __init__(self, needs: Sequence[str], weights: np.ndarray, bias: np.ndarray) -> None:
        if weights.shape[0] != len(needs) or bias.shape != (len(needs),):
            raise ValueError(f"classifier of {len(needs)} needs has weights {weights.shape} and bias {bias.shape}")
        self.needs = list(needs)
        self._weights = np.ascontiguousarray(weights, dtype=np.float32)
        self._bias = np.asarray(bias, dtype=np.float32)

    def probabilities(self, vectors: np.ndarray) -> np.ndarray:
        """(len(vectors), len(needs)) softmax probabilities."""
        logits = np.asarray(vectors, dtype=np.float32) @ self._weights.T + self._bias
        logits -= logits.max(axis=1, keepdims=True)
        exp = np.exp(logits)
        return exp / exp.sum(axis=1, keepdims=True)
