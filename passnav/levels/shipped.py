"""The shipped level sets (main, gen1, gen2): a spec in the package, the levels on first use.

The sets are byte-identical by seed, so the package ships their exact ``passnav generate``
options (``passnav/data/level_sets.yaml``, read with :mod:`importlib.resources`; a checkout's
``levels.yaml`` links to it) instead of ~6 MB of meshes. A checkout also keeps them in
``levels/NAME``, and those directories are used as they are.

When a level path such as ``levels/main`` (or just ``main``) does not exist relative to the
working directory but names a shipped set, :func:`resolve_level_path` generates that set once
into the user cache and returns it: ``<cache>/levels/<name>-<key>``, where ``<cache>`` is
``$PASSNAV_CACHE`` (else ``$XDG_CACHE_HOME/passnav``, else ``~/.cache/passnav``) and ``<key>``
is a short hash of the set's options, the level format and the passnav version, so a changed
spec or a new release never reuses a stale set. :func:`passnav.levels.model.discover_levels`
calls it for a missing path (the root package calls :func:`install`, which sets it as that
module's ``missing_path_resolver``), so every consumer (env, eval, demo, train) benefits.

A set is generated in a private temporary directory next to its final place and renamed into
place, so nobody ever sees a partial set; when two processes generate the same set at once,
the first rename wins and the other discards its (identical) copy. Nothing is printed here; the
CLI shows a status line (see :func:`missing_shipped_set`).
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from functools import lru_cache
from importlib import metadata, resources
from pathlib import Path
from typing import Any

from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.files import read_yaml
from passnav.core.models import StrictModel
from passnav.levels import model

SPEC_FILE = "level_sets.yaml"
#: Environment variable naming the cache directory (default ``~/.cache/passnav``).
CACHE_ENV = "PASSNAV_CACHE"
#: The folder that holds the shipped sets in a checkout (``levels/main`` ...).
CHECKOUT_FOLDER = "levels"

# `passnav generate` options a spec may use: flag -> (GeneratorConfig field, number of values)
_VALUE_OPTIONS = {"--shape": ("shape", 1), "--seed": ("seed", 1), "--walls": ("walls", 1),
                  "--passage-size": ("passage_size", 2), "--lateral-offset": ("lateral_offset", 2),
                  "--vertical-offset": ("vertical_offset", 2), "--spacing": ("spacing", 2),
                  "--first-shade": ("first_shade", 1), "--dark-band": ("dark_band", 2),
                  "--light-band": ("light_band", 2), "--corridor-shade": ("corridor_shade", 2),
                  "--max-lateral-shift": ("max_lateral_shift", 1),
                  "--max-vertical-shift": ("max_vertical_shift", 1)}


def spec_path() -> Path:
    """The shipped spec file (``passnav/data/level_sets.yaml``), inside the installed package."""
    return Path(str(resources.files("passnav") / "data" / SPEC_FILE))


@lru_cache(maxsize=1)
def shipped_sets() -> dict[str, tuple[str, ...]]:
    """{set name: its ``passnav generate`` options}, read from the spec file."""
    path = spec_path()
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise PassnavError(f"{path}: expected a mapping of level set names to {{args: [...]}}")
    out = {}
    for name, entry in data.items():
        args = entry.get("args") if isinstance(entry, dict) else None
        if not isinstance(args, list) or not all(isinstance(a, str) for a in args):
            raise PassnavError(f"{path}: {name}.args: expected a list of strings")
        out[str(name)] = tuple(args)
    return out


def shift_bound(text: str) -> float | None:
    """``--max-lateral-shift`` / ``--max-vertical-shift``'s value: metres, or ``none``
    (unbounded)."""
    if text.strip().lower() == "none":
        return None
    try:
        return float(text)
    except ValueError:
        raise PassnavError(f"expected metres or none, got {text!r}") from None


def generator_options(args: tuple[str, ...] | list[str]) -> tuple[Any, int, bool]:
    """``(GeneratorConfig, count, with_map)`` of ``passnav generate`` options ``args``."""
    from passnav.levels.generator import GeneratorConfig

    fields: dict[str, Any] = {}
    count, with_map = 1, True
    rest = list(args)
    while rest:
        flag = rest.pop(0)
        if flag == "--no-map":
            with_map = False
        elif flag == "--count":
            if not rest:
                raise PassnavError("level set spec: --count needs a value")
            count = int(rest.pop(0))
        elif flag in _VALUE_OPTIONS:
            field, n = _VALUE_OPTIONS[flag]
            if len(rest) < n:
                raise PassnavError(f"level set spec: {flag} needs {n} value(s)")
            values, rest = rest[:n], rest[n:]
            fields[field] = (shift_bound(values[0]) if field.startswith("max_")
                             else values[0] if n == 1 else tuple(float(v) for v in values))
        else:
            raise PassnavError(f"level set spec: unsupported option {flag!r}")
    return GeneratorConfig(**fields), count, with_map


def cache_root() -> Path:
    """The user cache: ``$PASSNAV_CACHE``, else ``$XDG_CACHE_HOME/passnav``, else ``~/.cache/passnav``."""
    if os.environ.get(CACHE_ENV):
        return Path(os.environ[CACHE_ENV]).expanduser()
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]).expanduser() / "passnav"
    return Path.home() / ".cache" / "passnav"


#: How wall meshes are written (``writers.canonical_order``): a cache made before canonical
#: order holds other bytes, so it gets a key of its own and is generated again.
MESH_ORDER = "canonical"


def _version() -> str:
    try:
        return metadata.version("passnav")
    except metadata.PackageNotFoundError:  # pragma: no cover - running from a bare source tree
        return "unknown"


def set_key(name: str) -> str:
    """A short hash of set ``name``'s options, the level format, the mesh order and the passnav
    version."""
    blob = json.dumps({"name": name, "args": list(shipped_sets()[name]),
                       "format": model.FORMAT_VERSION, "passnav": _version(),
                       "mesh_order": MESH_ORDER}, sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def cached_set_path(name: str) -> Path:
    """Where shipped set ``name`` lives in the cache (whether or not it is generated yet)."""
    return cache_root() / "levels" / f"{name}-{set_key(name)}"


def shipped_name(path: str | Path) -> str | None:
    """The shipped set that ``path`` names (``levels/NAME`` or ``NAME``, relative), else None."""
    parts = Path(path).parts
    if Path(path).is_absolute() or not parts:
        return None
    if len(parts) == 2 and parts[0] == CHECKOUT_FOLDER:
        name = parts[1]
    elif len(parts) == 1:
        name = parts[0]
    else:
        return None
    return name if name in shipped_sets() else None


def missing_shipped_set(path: str | Path) -> str | None:
    """The shipped set's name if resolving ``path`` would generate it now (not cached yet)."""
    path = Path(path)
    if path.exists():
        return None
    name = shipped_name(path)
    return name if name is not None and not cached_set_path(name).is_dir() else None


def ensure_shipped(name: str) -> Path:
    """Shipped set ``name`` in the cache, generated first if it is not there yet. Prints nothing."""
    from passnav.levels.writers import generate_set

    if name not in shipped_sets():
        raise PassnavError(f"{name}: not a shipped level set (known: {', '.join(shipped_sets())})")
    final = cached_set_path(name)
    if final.is_dir():
        return final
    cfg, count, with_map = generator_options(shipped_sets()[name])
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
        work = Path(tempfile.mkdtemp(prefix=f".{final.name}.tmp-", dir=final.parent))
    except OSError as exc:
        raise PassnavError(f"{final.parent}: cannot create the level cache ({exc.strerror}); "
                           f"set {CACHE_ENV} to a writable directory") from None
    try:
        generate_set(cfg, work / name, count, with_map=with_map)
        try:
            os.rename(work / name, final)
        except OSError:
            # another process renamed its copy first: the sets are identical, keep that one
            if not final.is_dir():
                raise
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return final


def resolve_level_path(path: str | Path) -> Path:
    """``path`` itself if it exists or names no shipped set; else the cached shipped set."""
    path = Path(path)
    if path.exists():
        return path
    name = shipped_name(path)
    return ensure_shipped(name) if name is not None else path


class LevelSetSpec(StrictModel):
    """A level set a study generates for itself: ``passnav generate`` options, in the format
    of ``levels.yaml`` (e.g. ``{args: [--shape, mixed, --count, "100", --seed, "9000"]}``)."""

    args: list[str] = Field(min_length=1)

    @model_validator(mode="after")
    def _options_parse(self) -> LevelSetSpec:
        try:
            generator_options(self.args)
        except (PassnavError, ValueError) as exc:
            raise ValueError(str(exc).split("\n")[0]) from None
        return self


def install() -> None:
    """Make :func:`passnav.levels.model.discover_levels` resolve missing shipped sets."""
    model.missing_path_resolver = resolve_level_path


def generate_sets(sets: dict[str, list[str]], out: Path) -> None:
    """Generate each of ``sets`` (``{NAME: passnav generate options}``) into ``out/NAME``
    unless it is there (a set is written whole or not at all, so a kill never leaves half of
    one)."""
    from passnav.levels.writers import generate_set

    for name, args in sets.items():
        if not (out / name).is_dir():
            gen, count, with_map = generator_options(args)
            generate_set(gen, out / name, count, with_map=with_map)
