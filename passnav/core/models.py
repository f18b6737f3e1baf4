"""Strict pydantic models and one-line validation errors.

Every config and data model in passnav derives from :class:`StrictModel`, so an unknown key
(a typo in a YAML file) fails loudly instead of being ignored.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ConfigDict, ValidationError

from passnav.core.errors import PassnavError
from passnav.core.files import read_yaml

M = TypeVar("M", bound=BaseModel)


class StrictModel(BaseModel):
    """Base model: unknown keys are errors, values are validated on assignment too."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)


def unique_names(names: list[str], field: str) -> None:
    """A validator's check that ``names`` (of the list ``field``) holds no name twice."""
    if len(set(names)) != len(names):
        raise ValueError(f"{field}: duplicate names in {names}")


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


def merge_nested(base: Mapping[str, Any], top: Mapping[str, Any]) -> dict[str, Any]:
    """``base`` updated by ``top``, mapping by mapping: ``{"a": {"x": 1, "y": 2}}`` with
    ``{"a": {"y": 3}}`` gives ``{"a": {"x": 1, "y": 3}}``. Neither input is changed."""
    merged = dict(base)
    for key, value in top.items():
        if isinstance(value, Mapping) and isinstance(merged.get(key), Mapping):
            merged[key] = merge_nested(merged[key], value)
        else:
            merged[key] = value
    return merged
