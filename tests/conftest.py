from __future__ import annotations

import os

import py_trees
import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(autouse=True)
def clean_blackboard():
    """No global mutable state but the blackboard, and tests clear it."""
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()
