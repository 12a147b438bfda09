"""Errors a person sees: each carries the exit code the CLI returns."""

from __future__ import annotations


class ErrandError(Exception):
    """Base for errors reported to the user as one clear message, never a traceback."""

    exit_code = 2
    code = "error"

    def __init__(self, message: str, *, code: str | None = None) -> None:
        super().__init__(message)
        if code is not None:
            self.code = code

    @property
    def message(self) -> str:
        return str(self)


class UserInputError(ErrandError):
    """Bad input: a command, world, map or mission file errand cannot use (exit 2)."""

    exit_code = 2
    code = "bad_input"


REJECTION_CODES = (
    "EMPTY",  # nothing but blanks or punctuation
    "NONSENSE",  # no words errand can make a request of
    "UNKNOWN_ACTION",  # a verb errand cannot do ("sing", "cook")
    "QUESTION",  # "where is the kitchen?" (but "could you bring me a cup?" is a request)
    "NEGATION",  # "don't go to the kitchen"
    "OUT_OF_SCOPE",  # people, counting, guiding, placing
    "MISSING_TARGET",  # "bring me", "go to"
    "TOO_LONG",
)


class CommandError(UserInputError):
    """A command that could not be understood; ``code`` is one of REJECTION_CODES."""

    code = "NONSENSE"


class MissingDependencyError(ErrandError):
    """Something the machine lacks (a Debian package, a GL backend)."""

    exit_code = 2
    code = "missing_dependency"
