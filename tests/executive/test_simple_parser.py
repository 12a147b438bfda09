from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from executive.errors import CommandError
from executive.simple_parser import parse_go_to


@pytest.mark.parametrize(
    ("command", "targets"),
    [
        ("go to the kitchen", ["kitchen"]),
        ("Go to the Living Room.", ["living room"]),
        ("Robot, could you please go to the office?", ["office"]),
        ("hey, navigate to the bedside table", ["bedside table"]),
        ("please move to table_a", ["table_a"]),
        ("head into the bedroom", ["bedroom"]),
        ("enter the bathroom", ["bathroom"]),
        ("go to the kitchen and then the office", ["kitchen", "office"]),
        ("go to the kitchen, then go to the hallway", ["kitchen", "hallway"]),
    ],
)
def test_level_one_commands(command: str, targets: list[str]) -> None:
    request = parse_go_to(command)
    assert request.level == 1
    assert [s.target for s in request.steps] == targets
    assert all(s.action == "navigate" for s in request.steps)
    assert request.location == targets[-1]


@pytest.mark.parametrize("command", ["", "   ", "make me a sandwich", "go to", "kitchen"])
def test_not_understood(command: str) -> None:
    with pytest.raises(CommandError):
        parse_go_to(command)


@settings(max_examples=200, deadline=None)
@given(st.text())
def test_never_raises_anything_but_command_error(text: str) -> None:
    try:
        parse_go_to(text)
    except CommandError:
        pass
