"""Convert the committed run folders of older layouts to the one layout the studies read.

    .venv/bin/python scripts/convert_run_folders.py [STUDY.yaml ...]   # default: experiments/

Runs made before 2026-12-17 by the shell scripts the studies replaced hold an evaluation
CONDITION of a study in one of these places, all read here and nowhere else::

    RUN/CONDITION.json (.csv)                 passnav eval --out RUN/CONDITION
    RUN/snapshots/CONDITION_SET.json (.csv)   one per level set SET of the condition
    RUN/noise_SETSx100/robustness.json        passnav noise-test: a result per noise level
    RUN/SET_per_level.json                    scripts/per_level_failures.py (since retired for
                                              passnav analyze corridors): the per-corridor
                                              figures an evaluation of SET lacks

For every study YAML with a ``report:`` (its conditions, its run folders in its publish
directory, the folders and files its ``report.sources`` name) this writes each condition as
``RUN/eval_CONDITION.json`` (a file that holds all of it is renamed, with its ``.csv``; the
results of several are joined in the condition's level order; a noise-test's result at the
condition's noise gets ``{"meta": its meta with that noise, "results": [it]}``), adds a
``SET_per_level.json``'s corridors to the results of SET that lack them, and deletes what it
converted. Idempotent: a folder with nothing of the old layouts is left as it is. The
numbers are unchanged: ``passnav report`` rewrites every committed table byte for byte.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from passnav.core.files import atomic_write_bytes, read_yaml
from passnav.storage.run_folder import RunFolder
from passnav.storage.run_record import same_levels
from passnav.studies.tables import load_report

ROOT = Path(__file__).resolve().parent.parent


def _legacy_places(run: Path, name: str, levels: str, cond: dict) -> list[Path]:
    """Where a run of an older layout may hold evaluation ``name`` of ``levels``, in the
    order the report read them."""
    places = [run / f"{name}.json", run / "snapshots" / f"{name}_{Path(levels).name}.json"]
    if cond.get("noise"):
        places.append(run / f"noise_{cond.get('sets', 1)}x100" / "robustness.json")
    return places


def _pick(path: Path, levels: str, cond: dict) -> dict | None:
    for r in json.loads(path.read_text())["results"]:
        if same_levels(r.get("levels", ""), levels) and (
                path.name != "robustness.json" or r.get("noise") == cond.get("noise")):
            return r
    return None


def convert_condition(run: Path, name: str, cond: dict) -> list[Path]:
    """Write ``run``'s evaluation ``name`` (a study condition: its ``levels``, ``noise``,
    ``sets``) as ``eval_NAME.json`` from an older layout; the files it read (to delete)."""
    target = RunFolder(run).eval_file(name)
    if target.exists():
        return []
    found: list[tuple[Path, dict]] = []
    for levels in cond["levels"]:
        for path in _legacy_places(run, name, levels, cond):
            r = _pick(path, levels, cond) if path.is_file() else None
            if r is not None:
                found.append((path, r))
                break
    if not found:
        return []
    paths = list(dict.fromkeys(p for p, _ in found))
    whole = json.loads(paths[0].read_text())
    if len(paths) == 1 and paths[0].name != "robustness.json" \
            and [r for _, r in found] == whole["results"]:  # the file as it is: renamed
        for suffix in (".json", ".csv"):
            if paths[0].with_suffix(suffix).is_file():
                paths[0].with_suffix(suffix).rename(target.with_suffix(suffix))
                print(f"renamed {paths[0].with_suffix(suffix)} to {target.with_suffix(suffix)}")
        if paths[0].parent.name == "snapshots" and not any(paths[0].parent.iterdir()):
            paths[0].parent.rmdir()
        return []
    meta = dict(whole.get("meta", {}))
    if paths[0].name == "robustness.json":
        meta["noise"] = cond["noise"]
    atomic_write_bytes(target, json.dumps({"meta": meta, "results": [r for _, r in found]},
                                          indent=2).encode())
    return paths


def merge_per_level(folder: Path, files: list[Path]) -> list[Path]:
    """Add each ``SET_per_level.json`` of ``folder`` to the results of SET in ``files`` that
    have no corridors; the per-level files merged (to delete)."""
    used = []
    for path in files:
        data = json.loads(path.read_text())
        changed = False
        for r in data.get("results", []):
            legacy = folder / f"{Path(r.get('levels', '')).name}_per_level.json"
            if not r.get("per_level") and legacy.is_file():
                r["per_level"] = {lv["level"]: lv for lv in json.loads(legacy.read_text())["levels"]}
                used.append(legacy)
                changed = True
        if changed:
            atomic_write_bytes(path, json.dumps(data, indent=2).encode())
    return used


def _folders(pattern: str) -> list[Path]:
    if any(c in pattern for c in "*?["):
        return sorted(p for p in Path().glob(pattern) if p.is_dir())
    return [Path(pattern)] if Path(pattern).is_dir() else []


def convert_study(path: Path) -> list[Path]:
    """Convert the run folders of one study YAML; the files converted (deleted after)."""
    spec, publish, conditions, names = load_report(path)
    done: list[Path] = []
    for name in sorted(names):
        run = publish / name
        if run.is_dir():
            for cond_name, cond in conditions.items():
                done += convert_condition(run, cond_name, cond)
            done += merge_per_level(run, list(RunFolder(run).eval_files().values()))
    for src in spec.sources:
        for pattern in src.runs:
            for run in _folders(pattern):
                named = [run / f for fs in src.files.values() for f in fs]
                files = [p for p in dict.fromkeys(named) if p.is_file()]
                done += merge_per_level(run, files + list(RunFolder(run).eval_files().values()))
    return done


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("studies", nargs="*", type=Path, help="Study YAMLs (default: every one "
                   "under experiments/ with a report: section).")
    args = p.parse_args(argv)
    studies = args.studies or sorted(
        y for y in (ROOT / "experiments").rglob("*.yaml")
        if isinstance(read_yaml(y), dict) and "report" in read_yaml(y))
    converted: list[Path] = []
    for study in studies:
        converted += convert_study(study)
    for path in dict.fromkeys(converted):
        for old in (path, path.with_suffix(".csv")):
            if old.is_file():
                old.unlink()
                print(f"converted {old}")
        if path.parent.name == "snapshots" and not any(path.parent.iterdir()):
            path.parent.rmdir()
    return 0


if __name__ == "__main__":
    sys.exit(main())
