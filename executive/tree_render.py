"""Rendering a behaviour tree as text or graphviz, coloured by status."""

from __future__ import annotations

import shutil

import py_trees
import pydot
from py_trees.common import Status

from executive.errors import MissingDependencyError, UserInputError
from executive.events import preorder

TEXT_FORMATS = ("unicode", "ascii", "dot", "xml")
GRAPHVIZ_FORMATS = ("svg", "png")
FORMATS = TEXT_FORMATS + GRAPHVIZ_FORMATS

_STATUS_FILL = {
    Status.SUCCESS: "#9be59b",
    Status.FAILURE: "#f29b9b",
    Status.RUNNING: "#9bc3f2",
    Status.INVALID: "#e6e6e6",
}


def _shape_and_symbol(node: py_trees.behaviour.Behaviour) -> tuple[str, str]:
    if isinstance(node, py_trees.composites.Sequence):
        return "box", "→ "
    if isinstance(node, py_trees.composites.Selector):
        return "octagon", "? "
    if isinstance(node, py_trees.composites.Parallel):
        return "parallelogram", "⇉ "
    if isinstance(node, py_trees.decorators.Decorator):
        return "hexagon", "◇ "
    return "ellipse", ""


def dot_graph(root: py_trees.behaviour.Behaviour, *, with_status: bool = True) -> pydot.Dot:
    """A pydot graph of the tree; nodes filled by status when ``with_status``."""
    graph = pydot.Dot("errand", graph_type="digraph", rankdir="TB", ordering="out")
    graph.set_node_defaults(fontname="Helvetica", fontsize="11", style="filled")
    ids: dict[int, str] = {}
    for index, node in enumerate(preorder(root)):
        ids[id(node)] = f"n{index}"
        shape, symbol = _shape_and_symbol(node)
        label = symbol + node.name
        if with_status and node.feedback_message:
            label += "\n" + node.feedback_message[:60]
        fill = _STATUS_FILL[node.status] if with_status else "#ffffff"
        graph.add_node(pydot.Node(ids[id(node)], label=label, shape=shape, fillcolor=fill))
    for node in preorder(root):
        for child in node.children:
            graph.add_edge(pydot.Edge(ids[id(node)], ids[id(child)]))
    return graph


def render_tree(root: py_trees.behaviour.Behaviour, fmt: str, *, with_status: bool = False) -> bytes:
    """The tree in ``fmt`` (one of FORMATS) as bytes; graphviz formats need Debian's graphviz."""
    if fmt == "unicode":
        return (py_trees.display.unicode_tree(root, show_status=with_status) + "\n").encode()
    if fmt == "ascii":
        return (py_trees.display.ascii_tree(root, show_status=with_status) + "\n").encode()
    if fmt == "xml":  # BehaviorTree.CPP v4, for Groot2
        from executive.tree_xml import behaviortree_xml

        return behaviortree_xml(root).encode()
    graph = dot_graph(root, with_status=with_status)
    if fmt == "dot":
        return graph.to_string().encode()
    if fmt in GRAPHVIZ_FORMATS:
        if shutil.which("dot") is None:
            raise MissingDependencyError(
                f"rendering {fmt} needs graphviz's 'dot' program; install the Debian package "
                "graphviz (apt-get install graphviz; 'make demo' does this when run as root)"
            )
        return graph.create(format=fmt)
    raise UserInputError(f"unknown tree format {fmt!r}; expected one of: {', '.join(FORMATS)}")
