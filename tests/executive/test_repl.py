"""The REPL: its machinery driven line by line, its completion and history, and the real
command in a pseudo-terminal (Ctrl-C, :tree, :explain, Ctrl-D) and with piped stdin."""

from __future__ import annotations

import fcntl
import io
import math
import os
import pty
import re
import select
import signal
import struct
import subprocess
import sys
import termios
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.history import InMemoryHistory

from executive.repl import META_COMMANDS, ReplOptions, ReplSession
from executive.repl_cli import StatusLine
from executive.repl_completion import PhraseCompleter, open_history

REPO = Path(__file__).resolve().parents[2]


# -------------------------------------------------------------------- the machinery


@pytest.fixture(scope="module")
def repl() -> Iterator[ReplSession]:
    """One live session for the module's tests, as a person's REPL keeps one across commands."""
    yield ReplSession(ReplOptions(detector="oracle"))


def stop_after(ticks: int):
    polls = 0

    def should_stop() -> bool:
        nonlocal polls
        polls += 1
        return polls > ticks

    return should_stop


@pytest.mark.slow
def test_the_robot_stays_where_the_last_command_left_it(repl: ReplSession) -> None:
    first = repl.execute("go to the kitchen")
    assert first.kind == "mission" and first.code == "success", first.text
    pose = repl.session.services.base.pose()
    assert "(kitchen)" in repl.execute(":where").text
    again = repl.execute("go to the kitchen")
    assert again.code == "success", again.text
    # A fresh robot would drive from the hall again; this one is already there.
    assert repl.last.run is not None and repl.last.run.result["path_length_m"] < 1.0
    assert repl.session.services.base.pose().distance_to(pose) < 1.0


@pytest.mark.slow
def test_a_bad_command_gives_one_message_and_the_repl_carries_on(repl: ReplSession) -> None:
    before = repl.session.services.base.pose()
    for line in ("sing a song", "don't go to the kitchen", "go to the moon", ":trea", ":save", ":where now"):
        reply = repl.execute(line)
        assert reply.error, line
        assert reply.text.startswith("errand: ") and "\n" not in reply.text, reply.text
    assert repl.execute(":tre").text.endswith("did you mean :tree? :help lists them")
    assert repl.execute("go to the moon").code == "unknown_place"
    assert repl.session.services.base.pose() == before  # nothing moved for a rejected command
    assert repl.execute(":where").kind == "meta"


@pytest.mark.slow
def test_blank_lines_comments_and_quit(repl: ReplSession) -> None:
    assert repl.execute("   ").kind == "empty"
    assert repl.execute("# a script's comment").kind == "empty"
    assert repl.execute(":quit").quit and repl.execute("exit").quit
    assert repl.execute("help").text == repl.execute(":help").text
    assert all(name in repl.execute(":help").text for name in META_COMMANDS)


@pytest.mark.slow
def test_a_cancelled_mission_stops_the_robot_and_keeps_its_tree_and_search(repl: ReplSession) -> None:
    reply = repl.execute("bring me a glass", should_stop=stop_after(40))
    assert reply.code == "cancelled" and reply.text.startswith("cancelled: bring me a glass"), reply.text
    services = repl.session.services
    pose = services.base.pose()
    repl.session.sim.advance(1.0)
    assert services.base.pose().distance_to(pose) < 0.01  # the base does not drive on
    tree = repl.execute(":tree").text
    assert tree.startswith("'bring me a glass': cancelled")
    assert "[*]" in tree  # the leaf that was running, not the pre-empted all-INVALID tree
    assert "Plan search for 'glass' [✓]" in tree
    assert "where could 'glass' be" in repl.execute(":explain").text


@pytest.mark.slow
def test_save_writes_a_map_that_loads(repl: ReplSession, tmp_path: Path) -> None:
    from perception.semantic_map_io import load_semantic_map

    reply = repl.execute(f":save {tmp_path / 'maps' / 'house.json'}")
    assert reply.kind == "meta", reply.text
    smap, grid = load_semantic_map(tmp_path / "maps" / "house.json")
    live = repl.session.services.semantic_map
    assert {f.id for f in smap.furniture} <= {f.id for f in live.furniture}
    assert len(smap.confirmed_objects) == len(live.confirmed_objects)
    assert grid.shape == repl.session.grid.shape
    assert repl.execute(f":save {tmp_path / 'house.txt'}").error


@pytest.mark.slow
def test_map_png_dump_and_summary(repl: ReplSession, tmp_path: Path) -> None:
    summary = repl.execute(":map").text
    assert re.match(r"\d+ rooms, \d+ furniture, \d+ objects", summary)
    assert repl.execute(f":map {tmp_path / 'map.png'}").kind == "meta"
    assert (tmp_path / "map.png").read_bytes().startswith(b"\x89PNG")
    if repl.last.run is None:
        repl.execute("go to the kitchen")
    assert repl.execute(f":dump {tmp_path / 'dump'}").kind == "meta"
    assert {"tree.svg", "events.jsonl", "result.json"} <= {p.name for p in (tmp_path / "dump").iterdir()}
    unwritable = tmp_path / "ro"
    unwritable.mkdir(mode=0o500)
    if os.geteuid() != 0:  # root writes anywhere
        assert repl.execute(f":save {unwritable / 'x' / 'house.json'}").code == "cannot_write"


@pytest.mark.slow
def test_reset_brings_a_fresh_session(repl: ReplSession) -> None:
    start = repl.session.world.robot_start
    repl.execute("go to the kitchen")
    reply = repl.execute(":reset")
    assert reply.kind == "meta" and "fresh" in reply.text
    pose = repl.session.services.base.pose()
    assert math.hypot(pose.x_m - start.x_m, pose.y_m - start.y_m) < 0.05
    assert repl.execute(":tree").text == "no mission yet"
    assert repl.execute(":explain").text.startswith("no search yet")


def test_the_place_index_follows_a_map_that_learns() -> None:
    from types import SimpleNamespace

    from executive.live_places import LiveMapPlaceIndex
    from perception.bounding_rect import BoundingRect
    from sim.world_file import load_world

    def piece(fid: str, x: float) -> SimpleNamespace:
        return SimpleNamespace(id=fid, label="table", seen=5, room="area_0", footprint=(x - 0.5, 1.0, x + 0.5, 2.0),
                               pose=(x, 1.5, 0.0), size=(1.0, 1.0, 0.75))

    kitchen = SimpleNamespace(id="area_0", label="kitchen", confidence=0.9, candidates=(),
                              polygon=((0.0, 0.0), (4.0, 0.0), (4.0, 6.0), (0.0, 6.0)),
                              mbr=BoundingRect((2.0, 3.0), (4.0, 6.0), 0.0))
    smap = SimpleNamespace(rooms=[kitchen], furniture=[piece("furn_1", 1.0)])
    places = LiveMapPlaceIndex(load_world("seed_apartment"), smap)
    assert places.find("furn_1").type == "table" and places.version == 0
    smap.furniture.append(piece("furn_9", 3.0))  # mapped by a later mission, or mid-mission
    assert places.find("furn_9").pose is not None and places.version == 1
    assert places.room_containing(1.0, 1.0).id == "area_0"
    assert places.version == 1  # nothing new: not made again


# -------------------------------------------------------------------- completion, history, status


def completions(words: list[str], text: str) -> list[tuple[str, int]]:
    completer = PhraseCompleter(lambda: words)
    found = completer.get_completions(Document(text), CompleteEvent(completion_requested=True))
    return [(c.text, c.start_position) for c in found]


def test_completion_of_phrases_and_meta_commands() -> None:
    words = ["living room", "glass", "kitchen", "coffee table", "coffee mug"]
    assert completions(words, "go to the liv") == [("living room", -3)]
    assert completions(words, "go to the Living r") == [("living room", -8)]
    assert completions(words, "bring me a coffee") == [("coffee table", -6), ("coffee mug", -6)]
    assert completions(words, "go to the ") == []
    assert completions(words, ":tr") == [(":tree", -3)]
    assert (":save", -2) in completions(words, ":s")


@pytest.mark.slow
def test_completion_words_come_from_the_map_and_the_ontology(repl: ReplSession) -> None:
    words = repl.vocabulary()
    assert {"kitchen", "living room", "coffee table", "glass", "orange juice"} <= set(words)


def test_history_file_is_created_owner_only_or_kept_in_memory(tmp_path: Path) -> None:
    path = tmp_path / "state" / "errand" / "repl_history"
    history = open_history(path)
    history.append_string("go to the kitchen")
    assert path.read_text().strip().endswith("+go to the kitchen")
    assert path.stat().st_mode & 0o777 == 0o600
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert isinstance(open_history(blocked / "errand" / "repl_history"), InMemoryHistory)


def test_status_line_shows_leaf_sim_time_and_distance_then_clears() -> None:
    stream = io.StringIO()
    odometer = iter([10.0, 12.5])
    line = StatusLine(stream, odometer=lambda: next(odometer))
    line(3, 0.3, "Drive to kitchen")
    assert "sim    0.3 s" in stream.getvalue() and "driven   2.5 m" in stream.getvalue()
    assert "Drive to kitchen" in stream.getvalue()
    line.close()
    assert stream.getvalue().endswith("\r\033[K")


# -------------------------------------------------------------------- the real command


def errand_env(tmp_path: Path) -> dict[str, str]:
    return {**os.environ, "ERRAND_DETECTOR": "oracle", "MUJOCO_GL": "egl", "XDG_STATE_HOME": str(tmp_path),
            "PROMPT_TOOLKIT_NO_CPR": "1", "TERM": "xterm", "PYTHONUNBUFFERED": "1"}


ANSI = re.compile(r"\x1b\[[0-9;?]*[ -/]*[@-~]|\x1b[()][0-9A-Za-z]|\x1b[=>78]|\r")


class Terminal:
    """``errand repl`` in a pseudo-terminal: its controlling tty, so Ctrl-C is a real SIGINT."""

    def __init__(self, argv: list[str], env: dict[str, str]) -> None:
        self.pid, self.fd = pty.fork()
        if self.pid == 0:  # the child: become errand
            os.chdir(REPO)
            os.execve(argv[0], argv, env)
        fcntl.ioctl(self.fd, termios.TIOCSWINSZ, struct.pack("HHHH", 40, 160, 0, 0))
        self.output = ""  # escape sequences removed
        self.seen = 0  # what expect() has consumed
        self.exit_code: int | None = None

    def _read(self, timeout_s: float) -> bool:
        ready, _, _ = select.select([self.fd], [], [], timeout_s)
        if not ready:
            return True
        try:
            data = os.read(self.fd, 65536)
        except OSError:  # EIO: the child has closed the terminal
            return False
        if not data:
            return False
        self.output += ANSI.sub("", data.decode("utf-8", "replace"))
        return True

    def expect(self, pattern: str, timeout_s: float = 30.0) -> re.Match[str]:
        regex = re.compile(pattern)
        deadline = time.monotonic() + timeout_s
        alive = True
        while True:
            match = regex.search(self.output, self.seen)
            if match:
                self.seen = match.end()
                return match
            left = deadline - time.monotonic()
            if left <= 0 or not alive:
                raise AssertionError(f"never saw {pattern!r}; the terminal showed:\n{self.output[-3000:]}")
            alive = self._read(min(left, 0.2))

    def send(self, text: str) -> None:
        os.write(self.fd, text.encode())

    def wait(self, timeout_s: float = 20.0) -> int:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            self._read(0.1)
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                self.exit_code = os.waitstatus_to_exitcode(status)
                return self.exit_code
        raise AssertionError(f"errand repl did not exit; it showed:\n{self.output[-3000:]}")

    def close(self) -> None:
        if self.exit_code is None:  # a failed test: do not leave errand running
            os.kill(self.pid, signal.SIGKILL)
            os.waitpid(self.pid, 0)
        os.close(self.fd)


@pytest.mark.slow
def test_repl_in_a_terminal_cancels_with_ctrl_c_and_leaves_with_ctrl_d(tmp_path: Path) -> None:
    term = Terminal([sys.executable, "-m", "executive.cli", "repl"], errand_env(tmp_path))
    try:
        term.expect(r"errand>", timeout_s=60)
        term.send("bring me a glass\r")
        term.expect(r"\[sim\s+[1-9]\d*\.\d s \| driven")  # running, past planning its search
        term.send("\x03")
        term.expect(r"cancelled: bring me a glass")
        term.expect(r"base and arm stopped")
        term.expect(r"errand>")
        term.send("go to the kitchen\r")
        term.expect(r"success: go to the kitchen")
        term.expect(r"errand>")
        term.send(":tree\r")
        term.expect(r"'go to the kitchen': success")
        term.expect(r"Drive to kitchen \[✓\]")
        term.expect(r"errand>")
        term.send(":explain\r")
        term.expect(r"last search, for 'bring me a glass'")
        term.expect(r"where could 'glass' be")
        term.expect(r"errand>")
        term.send("\x04")
        assert term.wait() == 0
    finally:
        term.close()
    assert "Traceback" not in term.output
    assert (tmp_path / "errand" / "repl_history").read_text().count("+go to the kitchen") == 1


@pytest.mark.slow
def test_repl_with_piped_stdin_prints_plain_results(tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "executive.cli", "repl"], cwd=REPO, env=errand_env(tmp_path),
                          input="go to the kitchen\nsing a song\n:where\n", capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("success: go to the kitchen\n")
    assert "\x1b" not in done.stdout  # no status line or colours for a script
    assert re.search(r"^at \([\d.]+, [\d.]+\) m facing \d+ deg, in area_\d+ \(kitchen\)", done.stdout, re.M)
    errors = [line for line in done.stderr.splitlines() if line.startswith("errand: ")]
    assert len(errors) == 1 and "cannot sing" in errors[0]
    assert "Traceback" not in done.stderr
