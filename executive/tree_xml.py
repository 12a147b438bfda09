"""A py_trees mission tree as BehaviorTree.CPP v4 XML, the format Groot2 opens.

    xml_text = behaviortree_xml(mission_tree(request))

One ``<BehaviorTree>`` per subtree of the mission (each task step: "Search for glass", ...) and
one for the mission itself, which refers to them with ``<SubTree ID=...>``. Composites map to
BT.CPP's: py_trees Sequence -> ``Sequence`` (``SequenceWithMemory`` when it remembers), Selector
-> ``Fallback`` (``ReactiveFallback`` without memory), Parallel -> ``Parallel`` with its success
threshold, Retry -> ``RetryUntilSuccessful``. Every other node is an ``Action`` (leaves) or a
``Decorator`` with its class as ID and its blackboard keys as ports — read keys are input ports,
written keys output ports, each bound to the blackboard entry (``{key}``). ``<TreeNodesModel>``
declares every custom node and its ports, so Groot2 shows them without a palette file.
"""

from __future__ import annotations

import re
from xml.etree import ElementTree as ET

import py_trees
from py_trees.common import Access

_ID_UNSAFE = re.compile(r"[^A-Za-z0-9_]+")


def _tree_id(name: str) -> str:
    """A BT.CPP tree ID from a subtree's name: "Search for glass" -> "Search_for_glass"."""
    return _ID_UNSAFE.sub("_", name).strip("_") or "Tree"


def _port_name(key: str) -> str:
    return _ID_UNSAFE.sub("_", key.strip("/")) or "key"


def _ports(node: py_trees.behaviour.Behaviour) -> dict[str, tuple[str, str]]:
    """port name -> (direction "input"|"output"|"inout", blackboard key) of the node's clients."""
    ports: dict[str, tuple[str, str]] = {}
    for client in getattr(node, "blackboards", []):
        reads, writes = set(client.read), set(client.write) | set(client.exclusive)
        for key in sorted(reads | writes):
            direction = "inout" if key in reads and key in writes else "output" if key in writes else "input"
            ports[_port_name(key)] = (direction, key)
    return ports


def _composite_tag(node: py_trees.behaviour.Behaviour) -> tuple[str, dict[str, str]]:
    if isinstance(node, py_trees.composites.Sequence):
        return ("SequenceWithMemory" if node.memory else "Sequence"), {}
    if isinstance(node, py_trees.composites.Selector):
        return ("Fallback" if node.memory else "ReactiveFallback"), {}
    if isinstance(node, py_trees.composites.Parallel):
        policy = node.policy
        if isinstance(policy, py_trees.common.ParallelPolicy.SuccessOnAll):
            threshold = len(node.children)
        else:  # SuccessOnOne, SuccessOnSelected: the first success settles it
            threshold = 1
        return "Parallel", {"success_count": str(threshold), "failure_count": "1"}
    raise TypeError(node)


class _Writer:
    def __init__(self) -> None:
        self.models: dict[str, tuple[str, dict[str, tuple[str, str]]]] = {}  # ID -> (kind, ports)

    def element(self, node: py_trees.behaviour.Behaviour, parent: ET.Element) -> None:
        attrs = {"name": node.name}
        if isinstance(node, py_trees.composites.Composite):
            tag, extra = _composite_tag(node)
            element = ET.SubElement(parent, tag, {**attrs, **extra})
            for child in node.children:
                self.element(child, element)
            return
        ports = _ports(node)
        port_attrs = {name: f"{{{key}}}" for name, (_, key) in ports.items()}
        if isinstance(node, py_trees.decorators.Retry):
            element = ET.SubElement(parent, "RetryUntilSuccessful",
                                    {**attrs, "num_attempts": str(node.num_failures)})
        elif isinstance(node, py_trees.decorators.Decorator):
            cls = type(node).__name__
            self.models[cls] = ("Decorator", ports)
            element = ET.SubElement(parent, "Decorator", {"ID": cls, **attrs, **port_attrs})
        else:
            cls = type(node).__name__
            self.models[cls] = ("Action", ports)
            ET.SubElement(parent, "Action", {"ID": cls, **attrs, **port_attrs})
            return
        self.element(node.decorated, element)


def behaviortree_xml(root: py_trees.behaviour.Behaviour) -> str:
    """The tree as a BT.CPP v4 XML document (a string with an XML declaration)."""
    writer = _Writer()
    document = ET.Element("root", {"BTCPP_format": "4"})
    mission = root
    # the mission's task sequence: inside the mapping Parallel when the mission maps as it goes
    if isinstance(root, py_trees.composites.Parallel) and root.children:
        mission = root.children[0]
    main_id = _tree_id(root.name)
    document.set("main_tree_to_execute", main_id)
    main = ET.SubElement(document, "BehaviorTree", {"ID": main_id})
    used: set[str] = {main_id}
    subtrees: list[tuple[str, py_trees.behaviour.Behaviour]] = []
    children = list(mission.children) if isinstance(mission, py_trees.composites.Composite) else []

    def mission_element(parent: ET.Element, node: py_trees.behaviour.Behaviour) -> None:
        if node is mission and isinstance(mission, py_trees.composites.Composite):
            tag, extra = _composite_tag(mission)
            element = ET.SubElement(parent, tag, {"name": mission.name, **extra})
            for child in children:
                if not child.children:  # a single action ("Arm in") stays in the mission's tree
                    writer.element(child, element)
                    continue
                tree_id = _tree_id(child.name)
                while tree_id in used:
                    tree_id += "_"
                used.add(tree_id)
                subtrees.append((tree_id, child))
                ET.SubElement(element, "SubTree", {"ID": tree_id})
            return
        if isinstance(node, py_trees.composites.Composite):
            tag, extra = _composite_tag(node)
            element = ET.SubElement(parent, tag, {"name": node.name, **extra})
            for child in node.children:
                mission_element(element, child)
            return
        writer.element(node, parent)

    mission_element(main, root)
    for tree_id, child in subtrees:
        writer.element(child, ET.SubElement(document, "BehaviorTree", {"ID": tree_id}))
    model = ET.SubElement(document, "TreeNodesModel")
    for node_id, (kind, ports) in sorted(writer.models.items()):
        entry = ET.SubElement(model, kind, {"ID": node_id})
        for name, (direction, key) in sorted(ports.items()):
            ET.SubElement(entry, f"{direction}_port", {"name": name}).text = f"blackboard {key}"
    ET.indent(document)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(document, encoding="unicode") + "\n"
