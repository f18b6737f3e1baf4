"""Shared configuration plumbing: strict pydantic models, YAML in and out, one-line errors.

Every config and data model in passnav derives from :class:`StrictModel`, so an unknown key
(a typo in a YAML file) fails loudly instead of being ignored.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError

M = TypeVar("M", bound=BaseModel)


class PassnavError(Exception):
    """An error caused by the user's input. The CLI prints it as one line and exits non-zero."""


class StrictModel(BaseModel):
    """Base model: unknown keys are errors, values are validated on assignment too."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)


def _loc(loc: tuple[Any, ...]) -> str:
    return ".".join(str(part) for part in loc)


def format_validation_error(err: ValidationError, source: str) -> str:
    """Render a pydantic error as one line: ``SOURCE: field.path: message (got VALUE)``."""
    parts = []
    for e in err.errors():
        msg = e["msg"].removeprefix("Value error, ")
        loc = _loc(e["loc"])
        got = ""
        if e["type"] not in ("missing",) and loc and "input" in e:
            value = e["input"]
            if not isinstance(value, dict | list):
                got = f" (got {value!r})"
        parts.append(f"{loc}: {msg}{got}" if loc else msg)
    return f"{source}: " + "; ".join(parts)


def read_yaml(path: str | Path) -> Any:
    """Read a YAML file with ``yaml.safe_load``; errors name the file."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise PassnavError(f"{path}: file not found") from None
    except OSError as exc:
        raise PassnavError(f"{path}: cannot read ({exc.strerror})") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        raise PassnavError(f"{path}: invalid YAML{where}") from None


def load_model(model: type[M], data: Any, source: str) -> M:
    """Validate ``data`` as ``model``; a failure becomes a one-line :class:`PassnavError`."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise PassnavError(f"{source}: expected a mapping at the top level, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise PassnavError(format_validation_error(err, source)) from None


def load_yaml_model(model: type[M], path: str | Path) -> M:
    """Read ``path`` (YAML, safe_load) and validate it as ``model``."""
    return load_model(model, read_yaml(path), str(path))


def dump_yaml(data: Any) -> str:
    """Deterministic YAML text: keys in model order, block style."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


_UMASK = os.umask(0)
os.umask(_UMASK)


def atomic_write_bytes(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder, then rename.

    The temp file is named ``.NAME.*.tmp``; a killed writer leaves at most such a file.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; give the usual file mode
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    dir_fd = os.open(path.parent, os.O_RDONLY)  # make the rename itself durable
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)
