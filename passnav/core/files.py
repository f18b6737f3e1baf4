"""Files: YAML in and out (safe_load, deterministic dump) and atomic writes."""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any

import yaml

from passnav.core.errors import PassnavError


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


REPORT_SUFFIXES = (".json", ".csv", ".md")


def report_path(out: str | Path, suffix: str) -> Path:
    """``OUT`` + ``suffix`` for a report named by ``--out OUT``: ``runs/eval_v1.5`` gives
    ``runs/eval_v1.5.json`` (a dot in the name is kept), ``runs/eval.json`` stays itself."""
    out = Path(out)
    if out.suffix in REPORT_SUFFIXES:
        out = out.with_suffix("")
    return out.with_name(out.name + suffix)


def shown_path(path: str | Path) -> str:
    """How a report written to a file names ``path``: a file of the installed package as
    ``passnav/...`` (a shipped pilot: ``passnav/data/policies/NAME/policy.pt``, wherever the
    package is), an absolute path under the current directory relative to it
    (``runs/x/checkpoints/final.pt``), anything else as given. A committed report then holds
    no path of the machine that made it."""
    if not os.path.isabs(path):
        return str(path)
    absolute = Path(os.path.abspath(path))
    for base, prefix in ((Path(__file__).resolve().parents[1], "passnav"), (Path.cwd(), "")):
        try:
            return (Path(prefix) / absolute.relative_to(base)).as_posix()
        except ValueError:
            continue
    return str(path)


def dump_yaml(data: Any) -> str:
    """Deterministic YAML text: keys in model order, block style."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


_UMASK = os.umask(0)
os.umask(_UMASK)


def atomic_write_bytes(path: str | Path, data: bytes | memoryview) -> None:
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


def table_csv(rows: list[dict[str, Any]]) -> bytes:
    """CSV of a list of dicts: the union of their keys as the header (in first-seen order),
    missing cells empty, dict and list cells as JSON."""
    import csv
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, list(dict.fromkeys(k for r in rows for k in r)), restval="")
    w.writeheader()
    w.writerows({k: json.dumps(v) if isinstance(v, (dict, list)) else v for k, v in r.items()}
                for r in rows)
    return buf.getvalue().encode()


def write_table(out: str | Path, payload: Any, rows: list[dict[str, Any]], markdown: str,
                figures: dict[str, bytes] | None = None) -> list[Path]:
    """A table's files, each atomically: ``OUT.json`` (``payload``, indented), ``OUT.csv``
    (:func:`table_csv` of ``rows``: one dict per line), ``OUT.md`` (``markdown``, then a
    newline) and each of ``figures`` (``{file name: PNG bytes}``) beside them. ``OUT`` as
    :func:`report_path` reads it. The one writer of every table (``passnav report``,
    ``compare``, ``sweep``); returns the paths, in that order."""
    paths = [report_path(out, s) for s in (".json", ".csv", ".md")]
    atomic_write_bytes(paths[0], json.dumps(payload, indent=1).encode())
    atomic_write_bytes(paths[1], table_csv(rows))
    atomic_write_bytes(paths[2], (markdown + "\n").encode())
    for name, png in (figures or {}).items():
        paths.append(paths[0].with_name(name))
        atomic_write_bytes(paths[-1], png)
    return paths
