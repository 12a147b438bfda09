from __future__ import annotations

import os

import py_trees
import pytest

os.environ.setdefault("MUJOCO_GL", "egl")
# Missions without --map use the world's cached map (built by exploration once per world content
# and detector). Tests share one cache across runs; its keys hash the world text, so it is safe.
# The oracle detector keeps navigation tests about navigation (and fast); perception has its own.
os.environ.setdefault(
    "ERRAND_CACHE", os.path.join(os.path.dirname(os.path.dirname(__file__)), ".pytest_cache", "errand-maps"))
os.environ.setdefault("ERRAND_DETECTOR", "oracle")


@pytest.fixture(autouse=True)
def clean_blackboard():
    """No global mutable state but the blackboard, and tests clear it."""
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()
