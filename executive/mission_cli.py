"""`errand mission`: its arguments (stdlib imports only: the CLI builds every parser at start)."""

from __future__ import annotations

import argparse

from executive.errors import UserInputError


def configure(parser: argparse.ArgumentParser) -> None:
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    raise UserInputError("errand mission is not built yet")
