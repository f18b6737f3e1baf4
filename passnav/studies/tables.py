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
as ``eval_CONDITION.json``, read through its record (:class:`passnav.rl.run_record.RunRecord`).

A table may also hold rows from outside the study (``sources:``: other studies' published
runs, shipped policies, a teacher's evaluation), each from the evaluation files it names,
joined in order; a test may take the first N episodes of them (``episodes:``) or one noise
level of a robustness file (``noise:``); ``references:`` are fixed figures (the paper's)
printed and drawn beside. A report of sources alone is a YAML of ``publish:`` and
``report:`` (e.g. ``experiments/ablation/report.yaml``).
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.files import write_table
from passnav.core.models import StrictModel
from passnav.rl.run_folder import FINAL, RunFolder, snapshot_update
from passnav.rl.run_record import Figures, RunRecord, join, name_seed, read_results, same_levels


class ReportTest(StrictModel):
    """One column of the table: a study evaluation and its bar."""

    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$", description="The column (and key) name.")
    eval: str = Field(pattern=r"^[A-Za-z0-9_.-]+:.+$",
                      description="CONDITION:LEVELS, an evaluation of the study's eval section.")
    bar: float | None = Field(None, ge=0, le=1,
                              description="The bar the minimum over seeds must meet (optional).")
    label: str | None = Field(None, description="The figure's tick label (default: name).")
    episodes: int | None = Field(
        None, ge=1, description="Only the first N episodes of the evaluation (whole sets or "
        "files; a row with fewer has no figure here). Default: all of them.")
    noise: float | None = Field(None, ge=0, le=1, description="The result at this image "
                                "noise, of a source's file that holds several (robustness).")


class ReportSource(StrictModel):
    """Rows from run folders outside the study's own: other studies' published runs, a
    shipped policy's folder, a folder of evaluation files."""

    row: str = Field("{name}", description="The row's name; {name} is the folder's name "
                     "without its _sSEED.")
    runs: list[str] = Field(min_length=1, description="Run folders: paths or glob patterns, "
                            "relative to the working directory.")
    files: dict[str, list[str]] = Field(
        default_factory=dict, description="Per CONDITION of a test: the files of the folder "
        "that hold it (passnav eval JSON, a robustness.json, a sweep's result.json), joined "
        "in order. A condition not named is found as in the study's own folders.")
    seed: int | None = Field(None, description="The seed of a folder whose name has none.")


class ReportReference(StrictModel):
    """A row of fixed figures (e.g. the paper's), printed and drawn beside the runs."""

    row: str = Field(description="The row's name, e.g. 'paper (Table 3)'.")
    values: dict[str, float] = Field(min_length=1, description="Per test name (or "
                                     "final_rollout_success): the figure.")


class ReportSpec(StrictModel):
    """A study's table and figures (``report:`` in its YAML)."""

    title: str = Field(description="Names the study in the figure's title.")
    tests: list[ReportTest] = Field(min_length=1, description="The columns, in order.")
    weak_corridors: list[str] = Field(
        default_factory=list, description="Tests whose corridors below 0.8 success are listed.")
    breakdown: str | None = Field(None, description="A test broken down by walls, shade "
                                  "pattern and narrowest passage (its evaluation's corridors).")
    over_training: str | None = Field(
        None, description="A test drawn over training: the study's conditions on its levels "
        "with a checkpoint update_NNNN (run.snapshots), and the final evaluation.")
    eval_title: str = Field("periodic evaluation", description="The curves' middle panel.")
    over_training_title: str = Field("during training", description="The curves' last panel.")
    baseline: str | None = Field(None, description="A study row (e.g. control): every other "
                                 "run gets TEST_vs_BASELINE, its success minus the baseline's "
                                 "at the same seed.")
    sources: list[ReportSource] = Field(
        default_factory=list, description="Rows from outside the study's own run folders, "
        "after them, in order.")
    references: list[ReportReference] = Field(
        default_factory=list, description="Rows of fixed figures (the paper's), last.")
    training: bool = Field(False, description="Add each run's final rollout success and its "
                           "logged training minutes (the sum of its metrics' phase columns).")
    rollout_window: tuple[int, int] | None = Field(
        None, description="With training: the rollout success and length pooled over the "
        "metrics rows with START < global_step <= END (each row weighted by its episodes), "
        "and that episode count, in place of the final rollout (the last row's few "
        "episodes); a run folder with a metrics.csv and no test is a row too (a screen's).")
    update_work: bool = Field(
        False, description="A column of each run's update work from its config.yaml: samples "
        "updated per env step (SAC/TD3/DDPG: batch_size x gradient_steps / train_freq; PPO: "
        "n_epochs, each sample once per epoch).")
    metrics: list[Literal["collision", "timeout", "length", "reward"]] = Field(
        default_factory=list, description="A table per figure besides success.")
    compare: bool = Field(False, description="Also write passnav compare's table "
                          "(compare.{json,csv,md}, compare_curves.png) of the rows' result.json.")
    file: str = Field("summary", pattern=r"^[A-Za-z0-9_.-]+$", description="The stem of the "
                      "files written: FILE.{csv,json,md,png} (and FILE_curves.png; "
                      "summary: curves.png).")

    @model_validator(mode="after")
    def _tests_named(self) -> ReportSpec:
        names = [t.name for t in self.tests]
        for key in (*self.weak_corridors, self.breakdown, self.over_training):
            if key is not None and key not in names:
                raise ValueError(f"{key!r} is not a test (tests: {', '.join(names)})")
        for ref in self.references:
            for key in ref.values:
                if key not in (*names, *(k for k, _ in _extra_columns(self))):
                    raise ValueError(f"references {ref.row}: {key!r} is not a test (tests: "
                                     f"{', '.join(names)})")
        return self

    def source_conditions(self) -> set[str]:
        """The conditions the sources name files for."""
        return {c for src in self.sources for c in src.files}


def _run_folders(data: Path, names: set[str] | None = None) -> list[RunRecord]:
    """The record of each run folder of ``data`` (``NAME_sSEED`` or ``sSEED``), in name
    order; ``names``: only these folders (a study's own runs in a shared directory)."""
    runs = sorted(p for p in data.glob("*s[0-9]*") if p.is_dir()
                  and (names is None or p.name in names))
    return [RunRecord.read(run) for run in runs if name_seed(run.name)[1] is not None]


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
    the source's ``files`` of the test's condition joined in order (at the test's
    ``noise``); then the first ``test.episodes`` episodes (:func:`join`)."""
    name, levels = test.eval.split(":", 1)
    if files and name in files:
        found = []
        for f in files[name]:
            path = record.root / f
            if not path.is_file():
                return None
            found += [r for r in read_results(path) if same_levels(r.get("levels", ""), levels)
                      and (r.get("noise") or 0.0) == (test.noise or 0.0)]
    else:
        one = record.evaluation(name, levels)
        found = [] if one is None else [one]
    return join(found, levels, test.episodes)


def weak_corridors(per_level: dict, below: float = 0.8) -> dict:
    """How many corridors the seed flies below ``below``, of how many flown, and the worst
    three: name, success, and the wall most failures ended at (1-based)."""
    weak = sorted((v["success"], k) for k, v in per_level.items() if v["success"] < below)
    worst = []
    for rate, name in weak[:3]:
        fails = per_level[name]["failed_after_passages"]
        wall = int(max(fails, key=fails.get)) + 1 if fails else None
        worst.append({"level": name, "success": round(rate, 3), "fails_at_wall": wall})
    return {"flown": len(per_level), "below": below, "weak": len(weak), "worst": worst}


def rows(spec: ReportSpec, data: Path | None, conditions: dict[str, dict],
         names: set[str] | None = None) -> list[dict[str, Any]]:
    """One dict per run folder with a test (``names``: only these folders of ``data``; then
    the sources' folders): success mean/std and sets per test, steps, the breakdowns, the
    training cost and the success over training."""
    snapshots = _snapshot_conditions(spec, conditions)
    records = [(r, None) for r in (_run_folders(data, names) if data is not None else [])]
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
    from passnav.evaluation.breakdown import (
        success_by_narrowest_passage,
        success_by_shade_pattern,
        success_by_walls,
    )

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
            for by, breakdown in (("walls", success_by_walls),
                                  ("shade_pattern", success_by_shade_pattern),
                                  ("narrowest_passage", success_by_narrowest_passage)):
                row[f"{key}_success_by_{by}"] = breakdown(r.per_level, Path(r.levels))
    if not found and not (spec.training and spec.rollout_window is not None and metrics):
        return None  # (a run's rollouts alone make a row of a report with a rollout window)
    cost = record.train_time
    if cost:
        row["train_cpu_min"] = round((cost["train_cpu_s"] + cost["train_sys_s"]) / 60, 1)
        row["train_wall_min"] = round(cost["train_wall_s"] / 60, 1)
    if spec.update_work and record.config is not None:
        work = update_work(record.config.data)
        if work is not None:
            row["update_work"] = work
    if spec.training and metrics and spec.rollout_window is not None:
        success, episodes = record.pooled_rollout(*spec.rollout_window)
        row["window_rollout_success"], row["window_episodes"] = success, episodes
        for key, column in (("ep_length_mean", "window_ep_length"),
                            ("ep_reward_mean", "window_ep_reward")):
            row[column] = record.pooled_rollout(*spec.rollout_window, key)[0]
    elif spec.training and metrics:
        last = metrics[-1].get("success_rate") or "nan"
        row["final_rollout_success"] = float(last)
        phases = [k for k in ("rollout_s", "optimize_s", "collect_s", "fit_s") if k in metrics[0]]
        minutes = sum(float(m[k] or 0) for m in metrics for k in phases) / 60
        if minutes > 0:  # SB3's runs log no phases (their cost: train_cpu_min)
            row["train_min"] = round(minutes, 1)
    points = []
    for update, name, levels in snapshots:
        r = record.evaluation(name, levels)
        if r is not None and update in steps_at:
            points.append([steps_at[update], r["success"]["mean"]])
    if points and f"{spec.over_training}_success" in row:
        row[f"{spec.over_training}_over_training"] = sorted(points) + [
            [row.get("steps", 0), row[f"{spec.over_training}_success"]]]
    return row


def update_work(config: dict[str, Any]) -> float | None:
    """Samples updated per env step of a run's config.yaml (as :class:`ReportSpec`'s
    ``update_work`` says), as its runner counts it (:attr:`Runner.update_work`); None for a
    runner that does not (DAgger)."""
    from passnav.training.config import TrainConfig
    from passnav.training.registry import RUNNERS

    runner = RUNNERS.get(config.get("algo", TrainConfig.model_fields["algo"].default))
    work = runner.update_work if runner is not None else None
    return work(config) if work is not None else None


def _snapshot_conditions(spec: ReportSpec, conditions: dict[str, dict]
                         ) -> list[tuple[int, str, str]]:
    """``(update, CONDITION, LEVELS)`` of the conditions that evaluate a snapshot on the
    ``over_training`` test's levels."""
    if spec.over_training is None:
        return []
    levels = next(t for t in spec.tests if t.name == spec.over_training).eval.split(":", 1)[1]
    out = []
    for name, cond in conditions.items():
        update = snapshot_update(cond.get("checkpoint", FINAL))
        if update is not None and levels in cond.get("levels", []):
            out.append((update, name, levels))
    return out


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


def _multi(table: list[dict]) -> bool:
    return len({r.get("name", "") for r in table}) > 1


def _who(r: dict, multi: bool) -> str:
    if r["seed"] is None:
        return r["name"]
    return f"{r['name']} s{r['seed']}" if multi else f"seed {r['seed']}"


def _extra_columns(spec: ReportSpec) -> list[tuple[str, str]]:
    """``(key, header)`` of the columns after the tests."""
    work = [("update_work", "samples updated / env step")] if spec.update_work else []
    if not spec.training:
        return work
    if spec.rollout_window is None:
        return [*work, ("final_rollout_success", "final rollout"), ("train_min", "train min")]
    start, end = (f"{x / 1000:g}k" for x in spec.rollout_window)
    return [*work, ("window_rollout_success", f"rollout success {start}–{end}"),
            ("window_ep_length", f"rollout length {start}–{end}"),
            ("window_ep_reward", f"rollout reward {start}–{end}"),
            ("window_episodes", "its episodes"), ("train_cpu_min", "train CPU-min")]


#: Decimals of the columns after the tests (default 3).
DIGITS = {"train_min": 1, "train_cpu_min": 1, "update_work": 1, "window_episodes": 0,
          "window_ep_length": 1, "window_ep_reward": 1}


def _number(v: Any, digits: int = 3) -> str:
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def markdown(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> str:
    """The table (seeds, mean, min, bar, met; a study of several rows: a line per run, with
    the difference to the baseline), then the weak corridors and the breakdowns."""
    multi = _multi(table)
    tests = [t.name for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    extra = _extra_columns(spec)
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
            lines += [f"| {_who(r, multi)} | " + " | ".join(
                _number(r.get(f"{t}_{m}"), digits) for t in cols) + " |" for r in table]
    if spec.weak_corridors:
        lines += ["", "| seed | test | corridors below 0.8 | worst (success, wall most failures "
                  "end at) |", "|---|---|---|---|"]
        for r in table:
            for t in spec.weak_corridors:
                c = r.get(f"{t}_corridors")
                if c:
                    worst = ", ".join(f"{w['level']} ({w['success']:.2f}, wall "
                                      f"{w['fails_at_wall']})" for w in c["worst"])
                    lines.append(f"| {r['seed']} | {t} | {c['weak']} of {c['flown']} | "
                                 f"{worst or '–'} |")
    b = spec.breakdown
    walled = [r for r in table if f"{b}_success_by_walls" in r]
    if walled:
        counts = sorted({int(k) for r in walled for k in r[f"{b}_success_by_walls"]})
        lines += ["", f"| {b} by walls | " + " | ".join(map(str, counts))
                  + " | first & last wall same band | different |",
                  "|---" * (len(counts) + 3) + "|"]
        for r in walled:
            w, p = r[f"{b}_success_by_walls"], r[f"{b}_success_by_shade_pattern"]
            lines.append(f"| {_who(r, multi)} | " + " | ".join(
                f"{w.get(str(c), math.nan):.2f}" for c in counts)
                + f" | {p.get('same', math.nan):.2f} | {p.get('different', math.nan):.2f} |")
        bins = list(dict.fromkeys(k for r in walled for k in r[f"{b}_success_by_narrowest_passage"]))
        lines += ["", f"| {b} by narrowest passage (m) | " + " | ".join(bins) + " |",
                  "|---" * (len(bins) + 1) + "|"]
        for r in walled:
            n = r[f"{b}_success_by_narrowest_passage"]
            lines.append(f"| {_who(r, multi)} | "
                         + " | ".join(f"{n.get(x, math.nan):.2f}" for x in bins) + " |")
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


def _row_colour(k: int, rows: int) -> Any:
    """The colour of row ``k`` of ``rows`` (a report of many rows: tab20's twenty)."""
    import matplotlib.pyplot as plt

    return plt.get_cmap("tab20")(k % 20) if rows > 10 else f"C{k}"


def figure(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> bytes:
    """Every run's success per test (one dot per run) and each test's bar."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    multi = _multi(table)
    tests = [t for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    by_row = bool(spec.sources)  # many runs: a colour per row, its seeds side by side
    names = list(dict.fromkeys(r["name"] for r in table))
    fig, ax = plt.subplots(figsize=(11, 4.2) if by_row else (8, 3.6))
    labelled: set[str] = set()
    for j, t in enumerate(tests):
        for i, r in enumerate(table):
            if f"{t.name}_success" not in r:
                continue
            if by_row:
                k = names.index(r["name"])
                x = j + (k - (len(names) - 1) / 2) * 0.7 / max(len(names), 1)
                label = None if r["name"] in labelled else r["name"]
                labelled.add(r["name"])
                ax.plot(x, r[f"{t.name}_success"], "o", ms=4, alpha=0.8, label=label,
                        color=_row_colour(k, len(names)))
            else:
                ax.plot(j + (i - (len(table) - 1) / 2) * 0.12, r[f"{t.name}_success"], "o",
                        color=f"C{i}", label=_who(r, multi) if j == 0 else None)
        if t.bar is not None:
            ax.hlines(t.bar, j - 0.35, j + 0.35, color="k", ls="--", lw=1,
                      label="bar (min over seeds)" if j == 0 else None)
        for m, ref in zip("D^vs", spec.references, strict=False):
            if t.name in ref.values:
                ax.plot(j + 0.42, ref.values[t.name], m, color="k", ms=5,
                        label=ref.row if ref.row not in labelled else None)
                labelled.add(ref.row)
    ax.set_xticks(range(len(tests)))
    ax.set_xticklabels([t.label or t.name for t in tests], fontsize=8)
    ax.set_ylabel("deterministic success")
    low = min((r[f"{t.name}_success"] for t in tests for r in table if f"{t.name}_success" in r),
              default=1.0)
    ax.set_ylim(min(0.5, low - 0.05), 1.01)
    against = "against the issue's bars" if any(t.bar is not None for t in tests) else "per test"
    ax.set_title(f"{spec.title}, every {'run' if multi else 'seed'} {against}")
    if by_row:
        ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    else:
        ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


def curves(spec: ReportSpec, data: Path, table: list[dict]) -> bytes:
    """Per run: rollout success, the periodic evaluation, and the ``over_training`` test."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    over_training = spec.over_training is not None
    panels = 2 + over_training + spec.training
    fig, axes = plt.subplots(1, panels, figsize=(4 * panels, 3.4), sharex=not spec.training)
    axes = list(axes)
    by_minutes = axes.pop() if spec.training else None
    names = list(dict.fromkeys(r["name"] for r in table))
    labelled: set[str] = set()
    for i, r in enumerate(table):
        folder = f"{r['name']}_s{r['seed']}" if r["name"] else f"s{r['seed']}"
        m = RunRecord.read(Path(r["folder"]) if "folder" in r else data / folder).metrics
        if not m:
            continue
        steps = [float(x["global_step"]) for x in m]
        roll = [float(x["success_rate"] or "nan") for x in m]
        who = _who(r, _multi(table))
        c = f"C{i}"
        if spec.sources:  # many runs: a colour per row, one legend entry
            k, who = names.index(r["name"]), (None if r["name"] in labelled else r["name"])
            c = _row_colour(k, len(names))
            labelled.add(r["name"])
        axes[0].plot(steps, roll, color=c, lw=1, label=who)
        if by_minutes is not None and "steps_per_s" in m[0]:
            # the logged throughput's integral: sum(steps between rows / steps_per_s), so the
            # periodic evaluations are left out
            minutes = list(itertools.accumulate(
                (b - a) / float(x["steps_per_s"]) / 60
                for a, b, x in zip([0.0, *steps], steps, m, strict=False)))
            by_minutes.plot(minutes, roll, color=c, lw=1)
        key = "val_success_rate" if "val_success_rate" in m[0] else "eval_success_rate"
        ev = [(float(x["global_step"]), float(x[key])) for x in m
              if x.get(key) and x[key] != "nan"]
        if ev:
            axes[1].plot(*zip(*ev), "o-", color=c, lw=1, ms=3, label=who)
        over = r.get(f"{spec.over_training}_over_training")
        if over:
            axes[2].plot(*zip(*over), "s-", color=c, lw=1, ms=4, label=who)
    axes[0].set_title("rollout success (training levels)", fontsize=9)
    if over_training:
        axes[2].set_title(spec.over_training_title, fontsize=9)
    axes[1].set_title(spec.eval_title, fontsize=9)
    for ax in axes:
        ax.set_xlabel("env steps")
        ax.set_ylim(0, 1.02)
        if ax.get_legend_handles_labels()[0] and not spec.sources:
            ax.legend(fontsize=8)
    if by_minutes is not None:
        by_minutes.set_title("rollout success against training minutes", fontsize=9)
        by_minutes.set_xlabel("minutes (logged throughput)")
        by_minutes.set_ylim(0, 1.02)
    if spec.sources:  # one legend of the rows, beside the panels
        fig.legend(*axes[0].get_legend_handles_labels(), fontsize=7, loc="center right")
        fig.tight_layout(rect=(0, 0, 0.8, 1))
    else:
        fig.tight_layout()
    return figure_png(fig)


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
    if spec.compare:
        written += _write_compare(table, data)
    return md, written


def _write_compare(table: list[dict], data: Path) -> list[Path]:
    """``passnav compare``'s table (mean ± std over seeds per row and level set) and curves
    of the rows whose folder holds a ``result.json``, named by their report row."""
    from passnav.studies.compare import aggregate, plot_curves, write_compare

    results = compare_results(table)
    if not results:
        raise PassnavError(f"{data}: report.compare: no row's folder holds a result.json")
    paths = write_compare(aggregate(results), data / "compare")
    return paths + [plot_curves(results, data / "compare_curves.png")]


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
