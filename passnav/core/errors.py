"""The one exception type for bad user input."""

from __future__ import annotations


class PassnavError(Exception):
    """An error caused by the user's input. The CLI prints it as one line and exits non-zero."""
