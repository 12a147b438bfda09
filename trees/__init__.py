"""Subtree factories for each task type, and the mission tree that composes them (cf. py_trees.idioms)."""
