"""PlanSearch: where the target could be, and the order to look, from the map and the memory.

Usage: ``PlanSearch(target="glass", strategy="errand")``. Writes the target's ontology class,
the belief (``executive.search_belief``: one probability per mapped surface, with each term, and
the mass for "elsewhere"), the visiting order (``executive.search_order``) and the search's start
time. Fails with ``no_candidates`` when the map holds no surface to look on.
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees
from py_trees.common import Access, Status

from behaviours import search_context as context
from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.services import Services, require, services_from_setup

SEARCH_KEYS = (keys.SEARCH_OUTCOMES, keys.SEARCH_BROADENED, keys.SEARCH_TRAVEL, keys.SEARCH_TARGET, keys.SEARCH_TARGETS, keys.SEARCH_STARTED_S, keys.SEARCH_BASELINE, keys.SEARCH_VIEWS_BASELINE, keys.SEARCH_BELIEF, keys.SEARCH_ORDER,
               keys.SEARCH_VISITED, keys.SEARCH_CURRENT, keys.SEARCH_EXHAUSTED, keys.SEARCH_FOUND)


def register_search_keys(client: py_trees.blackboard.Client, *, read: tuple[str, ...] = (),
                         write: tuple[str, ...] = ()) -> None:
    """The search keys a behaviour reads and those it writes (writing includes reading), and no
    more: the tree's data flow stays readable, in py_trees' blackboard views and Groot2's ports."""
    for key in read:
        client.register_key(key=key, access=Access.READ)
    for key in write:
        client.register_key(key=key, access=Access.WRITE)


class PlanSearch(py_trees.behaviour.Behaviour):
    def __init__(self, *, target: str, strategy: str = "errand", seed: int = 0,
                 oracle: Callable[[str], str | None] | None = None,
                 alternatives: tuple[tuple[str, float], ...] = (), name: str | None = None) -> None:
        super().__init__(name=name or f"Plan search for '{target}'")
        self.target, self.strategy, self.seed, self.oracle = target, strategy, seed, oracle
        # for a need: every object class that fulfils it, with its score (the target among them)
        self.alternatives = alternatives
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb, write=SEARCH_KEYS)  # it starts every search afresh
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "semantic_map")

    def update(self) -> Status:
        assert self.services is not None
        target = context.target_class(self.services, self.target)
        targets = list(self.alternatives) or [(target, 1.0)]
        memory = self.services.memory
        # Views without the target count as evidence only from now on: what an earlier tour saw
        # missing may have been put there since (the 2018 paper's objects added after mapping).
        views_baseline = {fid: memory.views(fid) for fid in memory.surfaces()} if memory is not None else {}
        self.bb.set(keys.SEARCH_VIEWS_BASELINE, views_baseline)
        per_target = context.evidence_for_any(self.services, targets, views_baseline=views_baseline)
        evidence = context.merge_evidence(per_target)
        if not evidence:
            message = f"the map holds no surface to look for {self.target!r} on"
            record_failure(self.bb, code="no_candidates", message=message, behaviour=self.name)
            self.feedback_message = message
            return Status.FAILURE
        belief = context.belief_for_any(self.services, targets, per_target)
        travel = context.TravelModel(self.services, evidence)
        order = context.visiting_order(self.services, belief, evidence, strategy=self.strategy, seed=self.seed,
                                       travel=travel, oracle_support=self.oracle(target) if self.oracle else None)
        self.bb.set(keys.SEARCH_TRAVEL, travel)
        self.bb.set(keys.SEARCH_TARGET, belief.target)
        self.bb.set(keys.SEARCH_TARGETS, targets)
        self.bb.set(keys.SEARCH_STARTED_S, self.services.clock.now_s)
        # what the map already held is memory, not sight: only sightings from now on find it
        self.bb.set(keys.SEARCH_BASELINE, {o.id: o.seen for o in self.services.semantic_map.objects})
        self.bb.set(keys.SEARCH_BELIEF, belief)
        self.bb.set(keys.SEARCH_ORDER, order)
        self.bb.set(keys.SEARCH_VISITED, [])
        self.bb.set(keys.SEARCH_OUTCOMES, {})
        self.bb.set(keys.SEARCH_BROADENED, False)
        self.bb.set(keys.SEARCH_CURRENT, None)
        self.bb.set(keys.SEARCH_EXHAUSTED, False)
        self.bb.set(keys.SEARCH_FOUND, None)
        best = belief.candidates[0]
        self.feedback_message = (f"{len(order)} surfaces; first {order[0] if order else '-'}; "
                                 f"best {best.furniture_id} p={best.probability:.2f}")
        return Status.SUCCESS
