"""`errand repl`: its arguments (stdlib imports only: the CLI builds every parser at start) and
its two front ends over ``executive.repl.ReplSession``.

- At a terminal (stdin and stdout both ttys): a prompt_toolkit prompt with a history file and
  completion of known names; a mission shows a live status line on stderr (active leaf, sim
  time, distance driven). Ctrl-C cancels the running mission (or clears the line at the prompt);
  Ctrl-D or ``:quit`` leaves with exit 0.
- Otherwise (piped or redirected): one command a line from stdin, plain results on stdout, each
  error as one ``errand: ...`` line on stderr, and exit 0 at the end of the input, like Ctrl-D.
  Blank lines and lines starting with ``#`` are skipped, so scripts may carry comments.

Ctrl-C during a mission only raises a flag the runner polls each tick, so the tree is pre-empted
cleanly; a second Ctrl-C before it has stopped interrupts at once.
"""

from __future__ import annotations

import argparse
import logging
import shutil
import signal
import sys
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TextIO

from executive.errors import UserInputError

if TYPE_CHECKING:
    from executive.repl import Reply, ReplSession

log = logging.getLogger("errand")

PROMPT = "errand> "
STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")


def configure(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--world", default=None, help="world file or embedded world name (default seed_apartment)")
    parser.add_argument("--map", default=None,
                        help="a semantic map JSON to start from (default: the world's cached map, built if absent)")
    parser.add_argument("--detector", default=None, choices=["cnn", "oracle"],
                        help="perception while missions run (default $ERRAND_DETECTOR, else cnn)")
    parser.add_argument("--strategy", default="errand", choices=STRATEGIES, help="search order of every mission")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--max-sim-time", type=float, default=900.0,
                        help="give a mission up after this many sim seconds")
    parser.add_argument("--history", default=None,
                        help="history file (default $XDG_STATE_HOME/errand/repl_history or "
                        "~/.local/state/errand/repl_history); '' keeps none")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from executive.progress import ProgressLine
    from executive.repl import ReplOptions, ReplSession

    if args.max_sim_time <= 0:
        raise UserInputError(f"--max-sim-time must be positive, got {args.max_sim_time}")
    interactive = _isatty(sys.stdin) and _isatty(sys.stdout)
    if interactive:
        print("errand: opening the simulation (the first time in a world, it explores to build a map)...",
              file=sys.stderr, flush=True)
    options = ReplOptions(world=args.world, map_ref=args.map, seed=args.seed, detector=args.detector,
                          strategy=args.strategy, max_sim_time_s=args.max_sim_time)
    progress = ProgressLine() if _isatty(sys.stderr) else None  # shown only if exploring takes a while
    try:
        repl = ReplSession(options, progress=progress)
    finally:
        if progress is not None:
            progress.close()
    if interactive:
        return _interactive(repl, history=args.history)
    return _piped(repl, sys.stdin)


def _isatty(stream: Any) -> bool:
    try:
        return bool(stream is not None and stream.isatty())
    except (AttributeError, ValueError):  # no stream, or a closed one
        return False


# -------------------------------------------------------------------- front ends


def _interactive(repl: ReplSession, *, history: str | None) -> int:
    from pathlib import Path

    from prompt_toolkit import PromptSession
    from prompt_toolkit.auto_suggest import AutoSuggestFromHistory

    from executive.repl_completion import PhraseCompleter, history_path, open_history

    path = history_path() if history is None else (Path(history).expanduser() if history else None)
    prompt = PromptSession(history=open_history(path), completer=PhraseCompleter(repl.vocabulary),
                           complete_while_typing=False, auto_suggest=AutoSuggestFromHistory())
    world = repl.session.world.name
    print(f"errand repl: {world}. Type a command (\"bring me a glass\") or :help. "
          "Ctrl-C cancels a mission, Ctrl-D leaves.")
    while True:
        try:
            line = prompt.prompt(PROMPT)
        except KeyboardInterrupt:  # at the prompt, Ctrl-C drops the line, as in a shell
            continue
        except EOFError:
            return 0
        if _execute(repl, line, status_stream=sys.stderr).quit:
            return 0


def _piped(repl: ReplSession, stream: TextIO) -> int:
    status_stream = sys.stderr if _isatty(sys.stderr) else None
    typing = _isatty(stream)  # a person at a terminal whose output goes elsewhere: show a prompt
    while True:
        if typing:
            sys.stderr.write(PROMPT)
            sys.stderr.flush()
        line = stream.readline()
        if not line or _execute(repl, line, status_stream=status_stream).quit:
            return 0


def _execute(repl: ReplSession, line: str, *, status_stream: TextIO | None) -> Reply:
    """One line, with Ctrl-C as a cancel request and the live status line; prints the reply.

    A bug in a command is reported (with its traceback, as it is not the person's doing) and the
    session carries on: one broken command should not cost the robot's whole session."""
    from executive.repl import Reply

    status = StatusLine(status_stream, odometer=lambda: repl.session.services.base.odometer_m) \
        if status_stream is not None else None
    with CancelOnInterrupt() as cancel:
        try:
            reply = repl.execute(line, should_stop=cancel, progress=status)
        except KeyboardInterrupt:  # the second Ctrl-C, outside the tick loop
            reply = Reply(text="errand: interrupted", kind="error", code="interrupted")
        except Exception as error:  # noqa: BLE001 - see the docstring
            log.error("internal error in %r", line.strip(), exc_info=True)
            reply = Reply(text=f"errand: internal error: {type(error).__name__}: {error}", kind="error",
                          code="internal")
        finally:
            if status is not None:
                status.close()
    if reply.text:
        print(reply.text, file=sys.stderr if reply.error else sys.stdout, flush=True)
    return reply


# -------------------------------------------------------------------- Ctrl-C and the status line


class CancelOnInterrupt:
    """A context in which SIGINT raises a flag (``cancel()`` is then True) instead of
    KeyboardInterrupt; a second SIGINT while the flag is up raises KeyboardInterrupt."""

    def __init__(self) -> None:
        self.requested = False
        self._previous: Any = None

    def __enter__(self) -> CancelOnInterrupt:
        self._previous = signal.signal(signal.SIGINT, self._on_interrupt)
        return self

    def __exit__(self, *exc: object) -> None:
        signal.signal(signal.SIGINT, self._previous)

    def _on_interrupt(self, signum: int, frame: Any) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True

    def __call__(self) -> bool:
        return self.requested


class StatusLine:
    """The running mission on one terminal line: sim time, distance driven, the active leaf.

    Shown from the first tick (a person wants to see that Ctrl-C has something to cancel),
    redrawn at most every ``every_s`` wall seconds, erased when the mission ends so the result
    takes its place."""

    def __init__(self, stream: TextIO, *, odometer: Callable[[], float], every_s: float = 0.2) -> None:
        self.stream = stream
        self.odometer = odometer
        self.start_m = odometer()
        self.every_s = every_s
        self.last = -float("inf")
        self.shown = False

    def __call__(self, tick: int, sim_time_s: float, active: str) -> None:
        now = time.perf_counter()
        if now - self.last < self.every_s:
            return
        self.last = now
        driven = self.odometer() - self.start_m
        line = f"[sim {sim_time_s:6.1f} s | driven {driven:5.1f} m] {active}  (Ctrl-C cancels)"
        width = shutil.get_terminal_size((100, 24)).columns - 1
        self.stream.write("\r\033[K" + line[:width])
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        if self.shown:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self.shown = False
