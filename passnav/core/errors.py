"""The one exception type for bad user input, and one-line notices."""

from __future__ import annotations

import sys

_SAID: set[str] = set()


class PassnavError(Exception):
    """An error caused by the user's input. The CLI prints it as one line and exits non-zero."""


def notice(message: str) -> None:
    """Tell the user, once per process, one line on stderr (a config key that moved, ...)."""
    if message not in _SAID:
        _SAID.add(message)
        print(f"passnav: notice: {message}", file=sys.stderr)


class ConfigError(PassnavError, ValueError):
    """An invalid configuration; the message is one line naming source, field and value."""


class CheckpointError(PassnavError):
    """A checkpoint is missing, unreadable, or not a passnav checkpoint."""
