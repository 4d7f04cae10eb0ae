"""The one exception type the CLI turns into a one-line message and a non-zero exit."""

from __future__ import annotations


class TpsimError(Exception):
    """A user-facing error: the message alone says what is wrong (no traceback is shown)."""


class FormatError(TpsimError):
    """A trajectory file breaks the format; ``str()`` gives ``FILE:LINE: what is wrong``."""

    def __init__(self, path: str, line: int, message: str) -> None:
        self.path = str(path)
        self.line = line
        self.message = message
        super().__init__(f"{self.path}:{line}: {message}" if line else f"{self.path}: {message}")
