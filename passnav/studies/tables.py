"""A study's table: every seed against the study's bars, with the mean and the minimum over
seeds (the minimum is the claim), from the files a study published.

The ``report:`` section of a study YAML (:class:`ReportSpec`) names the tests, each one
evaluation of the study (``CONDITION:LEVELS``) with its bar; ``passnav report STUDY.yaml``
reads every run folder of the study's ``publish`` directory and writes there::

    summary.csv   one row per run: success, its std over sets and the sets, per test
    summary.json  {"seeds": the rows, "tests": per test the seeds, mean, min, bar, met}
    summary.md    the tables as Markdown (also printed)
    summary.png   every seed per test, with the bars
    curves.png    the runs' training curves (rollout success, periodic evaluation, and a
                  test's success over training from the study's snapshot conditions); not
                  for an evaluation study (rows of policy: or teacher:)

Each figure is a deterministic evaluation, the mean over its sets. A run folder holds a test
as ``eval_CONDITION.json``, read through its record (:class:`passnav.storage.run_record.RunRecord`).

A table may also hold rows from outside the study (``sources:``: other studies' published
runs, shipped policies, a teacher's evaluation), each from the evaluation files it names,
joined in order; a test may take the first N episodes of them (``episodes:``) or one noise
level of a robustness file (``noise:``); ``references:`` are fixed figures (the paper's)
printed and drawn beside. A report of sources alone is a YAML of ``publish:`` and
``report:`` (e.g. ``experiments/ablation/report.yaml``).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.core.files import write_table
from passnav.core.models import load_model
from passnav.evaluation.breakdown import (
    BREAKDOWNS,
    breakdowns,
    breakdowns_markdown,
    weak_corridors,
    weak_corridors_markdown,
)
from passnav.evaluation.conditions import snapshot_conditions
from passnav.storage.run_folder import RunFolder
from passnav.storage.run_record import Figures, RunRecord, name_seed
from passnav.studies.figures import curves, figure, row_label, several_rows
from passnav.studies.grid import expand
from passnav.studies.schema import ReportFile, ReportSource, ReportSpec, ReportTest, SweepConfig


def _source_folders(source: ReportSource) -> list[RunRecord]:
    """The records of a source's folders, pattern by pattern, each in name order: the row
    named by ``source.row``, the seed from ``NAME_sSEED`` or ``sSEED``, else the source's."""
    out = []
    for pattern in source.runs:
        folders = (sorted(p for p in Path().glob(pattern) if p.is_dir())
                   if any(c in pattern for c in "*?[") else [Path(pattern)])
        for run in folders:
            if not run.is_dir():
                raise PassnavError(f"report.sources {source.row}: {run}: no such directory")
            name, seed = name_seed(run.name)
            out.append(RunRecord.read(run, source.row.format(name=name),
                                      source.seed if seed is None else seed))
    return out


def select(record: RunRecord, test: ReportTest,
           files: dict[str, list[str]] | None = None) -> Figures | None:
    """A test's figures in a run's record, or None: its evaluation ``CONDITION:LEVELS``, or
    the source's ``files`` of the test's condition (:meth:`RunRecord.figures`)."""
    name, levels = test.eval.split(":", 1)
    return record.figures(name, levels, (files or {}).get(name), test.noise, test.episodes)


def rows(spec: ReportSpec, data: Path | None, conditions: dict[str, dict],
         names: set[str] | None = None) -> list[dict[str, Any]]:
    """One dict per run folder with a test (``names``: only these folders of ``data``; then
    the sources' folders): success mean/std and sets per test, steps, the breakdowns, the
    training cost and the success over training."""
    snapshots = [] if spec.over_training is None else snapshot_conditions(conditions, next(
        t for t in spec.tests if t.name == spec.over_training).eval.split(":", 1)[1])
    records = [(r, None) for r in (RunRecord.read_all(data, names) if data else [])]
    records += [(r, src) for src in spec.sources for r in _source_folders(src)]
    out = [row for record, src in records
           if (row := _row(spec, record, src, snapshots)) is not None]
    if spec.baseline is not None:
        base = {r["seed"]: r for r in out if r["name"] == spec.baseline}
        for r in out:
            for test in spec.tests:
                b = base.get(r["seed"], {}).get(f"{test.name}_success")
                if r["name"] != spec.baseline and b is not None and f"{test.name}_success" in r:
                    r[f"{test.name}_vs_{spec.baseline}"] = r[f"{test.name}_success"] - b
    return out


def _row(spec: ReportSpec, record: RunRecord, src: ReportSource | None,
         snapshots: list[tuple[int, str, str]]) -> dict[str, Any] | None:
    """One run's row, or None when it holds no test."""
    row: dict[str, Any] = {"name": record.name, "seed": record.seed}
    if src is not None:
        row["folder"] = record.root.as_posix()
    metrics, steps_at = record.metrics, record.steps_at
    if steps_at:
        row["steps"] = steps_at[max(steps_at)]
    found = False
    for test in spec.tests:
        r = select(record, test, src.files if src is not None else None)
        if r is None:
            continue
        found = True
        key = test.name
        row[f"{key}_success"], row[f"{key}_std"] = r.success, r.std
        row[f"{key}_sets"] = r.sets
        for m in spec.metrics:
            if m in r.metrics:
                row[f"{key}_{m}"] = r.metrics[m]
        if key in spec.weak_corridors and r.per_level:
            row[f"{key}_corridors"] = weak_corridors(r.per_level)
        if key == spec.breakdown and r.per_level:
            for by, rates in breakdowns(r.per_level, Path(r.levels)).items():
                row[f"{key}_success_by_{by}"] = rates
    if not found and not (spec.training and spec.rollout_window is not None and metrics):
        return None  # (a run's rollouts alone make a row of a report with a rollout window)
    if record.cost_minutes() is not None:
        row["train_cpu_min"], row["train_wall_min"] = record.cost_minutes()
    if spec.update_work and record.config is not None:
        from passnav.training.config import update_work

        work = update_work(record.config.data)
        if work is not None:
            row["update_work"] = work
    if spec.training and metrics and spec.rollout_window is not None:
        for key, column in (("success_rate", "window_rollout_success"),
                            ("ep_length_mean", "window_ep_length"),
                            ("ep_reward_mean", "window_ep_reward")):  # the same episodes
            row[column], row["window_episodes"] = record.pooled_rollout(*spec.rollout_window, key)
    elif spec.training and metrics:
        last = metrics[-1].get("success_rate") or "nan"
        row["final_rollout_success"] = float(last)
        if record.phase_minutes() > 0:  # SB3's runs log no phases (their cost: train_cpu_min)
            row["train_min"] = round(record.phase_minutes(), 1)
    points = []
    for update, name, levels in snapshots:
        r = record.evaluation(name, levels)
        if r is not None and update in steps_at:
            points.append([steps_at[update], r["success"]["mean"]])
    if points and f"{spec.over_training}_success" in row:
        row[f"{spec.over_training}_over_training"] = sorted(points) + [
            [row.get("steps", 0), row[f"{spec.over_training}_success"]]]
    return row


def verdict(spec: ReportSpec, table: list[dict]) -> dict[str, dict]:
    """Per test: every seed's success, the mean, the minimum, and, with a bar, the bar and
    min >= bar. A study of several rows gets this per row: ``{row: {test: ...}}``."""
    names = list(dict.fromkeys(r.get("name", "") for r in table))
    if len(names) > 1:
        return {name: _verdict(spec, [r for r in table if r.get("name", "") == name])
                for name in names}
    return _verdict(spec, table)


def _verdict(spec: ReportSpec, table: list[dict]) -> dict[str, dict]:
    out = {}
    for test in spec.tests:
        vals = [r[f"{test.name}_success"] for r in table if f"{test.name}_success" in r]
        if vals:
            out[test.name] = {"seeds": vals, "mean": sum(vals) / len(vals), "min": min(vals)}
            if test.bar is not None:
                out[test.name].update(bar=test.bar, met=min(vals) >= test.bar)
    return out


#: Decimals of the columns after the tests (default 3).
DIGITS = {"train_min": 1, "train_cpu_min": 1, "update_work": 1, "window_episodes": 0,
          "window_ep_length": 1, "window_ep_reward": 1}


def _number(v: Any, digits: int = 3) -> str:
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def markdown(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> str:
    """The table (seeds, mean, min, bar, met; a study of several rows: a line per run, with
    the difference to the baseline), then the weak corridors and the breakdowns."""
    multi = several_rows(table)
    tests = [t.name for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    extra = spec.extra_columns()
    heads = tests + [h for _, h in extra]
    lines = (["| row | seed | steps | " + " | ".join(heads) + " |", "|---" * (len(heads) + 3) + "|"]
             if multi else
             ["| seed | steps | " + " | ".join(heads) + " |", "|---" * (len(heads) + 2) + "|"])

    def cell(r: dict, t: str) -> str:
        if t + "_success" not in r:
            return "–"
        std = r[t + "_std"]
        text = f"{r[t + '_success']:.3f}" + ("" if math.isnan(std) else f" ± {std:.3f}")
        vs = r.get(f"{t}_vs_{spec.baseline}")
        return text if vs is None else f"{text} ({vs:+.3f})"

    def extras(r: dict) -> list[str]:
        return [_number(r.get(k), DIGITS.get(k, 3)) for k, _ in extra]

    for r in table:
        steps = f"{r['steps']:,}" if "steps" in r else "–"  # an evaluation row trains nothing
        seed = "–" if r["seed"] is None else r["seed"]
        lines.append(("| " + r["name"] + " " if multi else "") + f"| {seed} | {steps} | "
                     + " | ".join([cell(r, t) for t in tests] + extras(r)) + " |")
    for ref in spec.references:
        cells = [_number(ref.values.get(k)) for k in tests + [k for k, _ in extra]]
        lines.append(f"| {ref.row} | – | " + ("– | " if multi else "") + " | ".join(cells) + " |")
    if not multi:
        lines += _verdict_lines(summary, tests)
    elif any(len(v["seeds"]) > 1 for row in summary.values() for v in row.values()):
        for name, row in summary.items():
            if spec.sources and all(len(v["seeds"]) == 1 for v in row.values()):
                continue  # a row of one run: its line is the table's
            lines += ["", f"| {name} | | " + " | ".join(row) + " |",
                      "|---" * (len(row) + 2) + "|", *_verdict_lines(row, list(row))]
    if spec.baseline is not None and multi:
        lines += ["", f"(In brackets: the difference to {spec.baseline} at the same seed.)"]
    for m in spec.metrics:  # a table per figure besides success, mean over the episodes
        cols = [t for t in tests if any(f"{t}_{m}" in r for r in table)]
        digits = 3 if m in ("collision", "timeout") else 1
        if cols:
            lines += ["", f"| {m} | " + " | ".join(cols) + " |", "|---" * (len(cols) + 1) + "|"]
            lines += [f"| {row_label(r, multi)} | " + " | ".join(
                _number(r.get(f"{t}_{m}"), digits) for t in cols) + " |" for r in table]
    if spec.weak_corridors:
        lines += ["", *weak_corridors_markdown([(r["seed"], t, r[f"{t}_corridors"]) for r in table
                                                for t in spec.weak_corridors
                                                if r.get(f"{t}_corridors")])]
    b = spec.breakdown
    walled = [(row_label(r, multi), {by: r[f"{b}_success_by_{by}"] for by in BREAKDOWNS})
              for r in table if f"{b}_success_by_walls" in r]
    if walled:
        lines += breakdowns_markdown(b, walled)
    return "\n".join(lines)


def _verdict_lines(summary: dict[str, dict], tests: list[str]) -> list[str]:
    """The mean, min (and bar, met) lines of a table whose columns are ``tests``."""
    lines = ["| **mean** | | " + " | ".join(f"{summary[t]['mean']:.3f}" for t in tests) + " |",
             "| **min** | | " + " | ".join(f"**{summary[t]['min']:.3f}**" for t in tests) + " |"]
    if any("bar" in summary[t] for t in tests):
        lines.append("| bar | | " + " | ".join(f"≥ {summary[t]['bar']:.2f}" if "bar" in summary[t]
                                                else "–" for t in tests) + " |")
        lines.append("| met | | " + " | ".join(("yes" if summary[t]["met"] else "**no**")
                                                if "bar" in summary[t] else "–" for t in tests)
                     + " |")
    return lines


def write_report(spec: ReportSpec, data: Path, conditions: dict[str, dict],
                 names: set[str] | None = None) -> tuple[str, list[Path]]:
    """Write ``data/FILE.{csv,json,md,png}`` and the curves (``spec.file``: summary, and
    ``curves.png``) from the run folders ``names`` of ``data`` (None: every one) and the
    sources' (with ``compare``: passnav compare's table too); the Markdown and the paths.
    Raises PassnavError when no run folder holds a test."""
    table = rows(spec, data, conditions, names)
    if not table:
        where = ", ".join([str(data)] + [p for src in spec.sources for p in src.runs])
        raise PassnavError(f"{where}: no run folder holds any of the report's tests "
                           f"({', '.join(t.eval for t in spec.tests)})")
    summary = verdict(spec, table)
    stem = spec.file
    figures = {f"{stem}.png": figure(spec, table, summary)}
    if any("steps" in r for r in table):  # curves of trained runs (an evaluation study has none)
        figures["curves.png" if stem == "summary" else f"{stem}_curves.png"] = \
            curves(spec, data, table)
    payload: dict[str, Any] = {"seeds": table, "tests": summary}
    if spec.references:
        payload["references"] = [ref.model_dump() for ref in spec.references]
    md = markdown(spec, table, summary)
    written = write_table(data / stem, payload, table, md, figures)
    if spec.compare:  # passnav compare's table and curves of the rows with a result.json
        from passnav.studies.compare import write_comparison

        if not (results := compare_results(table)):
            raise PassnavError(f"{data}: report.compare: no row's folder holds a result.json")
        written += write_comparison(results, data)
    return md, written


def compare_results(table: list[dict]) -> list[dict]:
    """The ``result.json`` of each row's folder, with the report's row name as ``row`` and the
    folder as ``out``."""
    out = []
    for r in table:
        folder = Path(r.get("folder", ""))
        result = RunFolder(folder).read_result() if "folder" in r else None
        if result is not None:
            out.append({**result, "row": r["name"], "out": str(folder)})
    return out


def load_report(path: str | Path) -> tuple[ReportSpec, Path, dict[str, dict], set[str]]:
    """``(spec, publish directory, the study's conditions, its own run folders' names)`` of
    a study YAML with ``report:``, or of a :class:`ReportFile` (no conditions, no runs of its
    own). Raises PassnavError (one line) on a bad file or a YAML without ``report:``."""
    from passnav.core.files import read_yaml

    raw = read_yaml(path)  # read once: a ReportFile, else a study
    if isinstance(raw, dict) and raw and set(raw) <= {"publish", "report"}:
        rep = load_model(ReportFile, raw, str(path))
        return rep.report, Path(rep.publish), {}, set()
    cfg = load_model(SweepConfig, raw, str(path))
    if cfg.report is None:
        raise PassnavError(f"{path}: no report: section (a study's table spec)")
    return (cfg.report, Path(cfg.publish), {c.name: c.model_dump() for c in cfg.eval.conditions},
            {spec.name for spec in expand(cfg, "runs")})
