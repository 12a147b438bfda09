"""The prompt_toolkit pieces of ``errand repl``: completion of known names, and the history file.

    completer = PhraseCompleter(repl.vocabulary)    # "go to the liv<Tab>" -> "living room"
    history = open_history(history_path())          # in memory when the file cannot be kept

Phrases have several words ("coffee table", "orange juice"), so the completer matches the last
one, two or three words typed against each phrase's start. Meta-commands complete after a ``:``
at the start of the line, and the file arguments of ``:map``, ``:save`` and ``:dump`` as paths.
Only the interactive front end imports this module (prompt_toolkit is not needed otherwise).
"""

from __future__ import annotations

import logging
import os
import re
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

from prompt_toolkit.completion import CompleteEvent, Completer, Completion, PathCompleter
from prompt_toolkit.document import Document
from prompt_toolkit.history import FileHistory, History, InMemoryHistory

from executive.repl import META_COMMANDS

log = logging.getLogger(__name__)

MAX_PHRASE_WORDS = 3
FILE_META_COMMANDS = (":map", ":save", ":dump")


class PhraseCompleter(Completer):
    """Completes meta-commands, their file arguments, and the phrases ``words()`` returns."""

    def __init__(self, words: Callable[[], Sequence[str]]) -> None:
        self._words = words  # called per completion: ``:reset`` brings a new session's words
        self._paths = PathCompleter(expanduser=True)

    def get_completions(self, document: Document, complete_event: CompleteEvent) -> Iterable[Completion]:
        line = document.text_before_cursor
        stripped = line.lstrip()
        if stripped.startswith(":"):
            head, space, rest = stripped.partition(" ")
            if not space:
                for name in META_COMMANDS:
                    if name.startswith(head.lower()):
                        yield Completion(name, start_position=-len(head))
            elif head.lower() in FILE_META_COMMANDS:
                yield from self._paths.get_completions(Document(rest.lstrip()), complete_event)
            return
        words = line.lower().split()
        if not words or line[-1:].isspace():
            return  # nothing being typed: listing hundreds of phrases helps no one
        seen: set[str] = set()
        for count in range(min(MAX_PHRASE_WORDS, len(words)), 0, -1):
            fragment = " ".join(words[-count:])
            for phrase in self._words():
                if phrase.startswith(fragment) and phrase != fragment and phrase not in seen:
                    seen.add(phrase)
                    yield Completion(phrase, start_position=-_typed_length(line, count))


def _typed_length(line: str, count: int) -> int:
    """How many characters the last ``count`` words of ``line`` take, the spaces between them too."""
    match = re.search(r"\S+(?:\s+\S+){%d}$" % (count - 1), line)
    return len(match.group(0)) if match else 0


def history_path() -> Path | None:
    """``$XDG_STATE_HOME/errand/repl_history``, else ``~/.local/state/errand/repl_history``."""
    state = os.environ.get("XDG_STATE_HOME")
    if not state:
        try:
            state = str(Path.home() / ".local" / "state")
        except RuntimeError:  # no home directory to be found
            return None
    return Path(state) / "errand" / "repl_history"


class _TolerantFileHistory(FileHistory):
    """A FileHistory that stops writing, rather than ending the session, when the disk refuses."""

    def store_string(self, string: str) -> None:
        try:
            super().store_string(string)
        except OSError as error:
            log.warning("the REPL history is no longer kept (%s)", error)
            self.store_string = lambda string: None  # type: ignore[method-assign]

    def load_history_strings(self) -> Iterable[str]:
        try:
            yield from super().load_history_strings()
        except (OSError, UnicodeDecodeError) as error:
            log.warning("the REPL history could not be read (%s)", error)


def open_history(path: Path | None) -> History:
    """The history file at ``path``, created owner-only if absent; in memory if it cannot be."""
    if path is None:
        return InMemoryHistory()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # O_APPEND without O_TRUNC: creating it never clobbers a file another REPL just made, and
        # each entry is one append, so two sessions at once interleave whole entries.
        os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o600))
    except OSError as error:
        log.warning("no REPL history kept: %s: %s", path, error.strerror or error)
        return InMemoryHistory()
    return _TolerantFileHistory(str(path))
