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
as ``eval_CONDITION.json`` (``passnav sweep``); runs made by the shell scripts the studies
replaced hold it as ``CONDITION.json``, ``snapshots/CONDITION_SET.json`` or, for a
noise condition, ``noise_SETSx100/robustness.json`` (``passnav noise-test``), and are read
too, so the committed tables regenerate from the committed files.
"""

from __future__ import annotations

import csv
import json
import math
import re
from pathlib import Path
from typing import Any

from pydantic import Field, model_validator

from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel


class ReportTest(StrictModel):
    """One column of the table: a study evaluation and its bar."""

    name: str = Field(pattern=r"^[A-Za-z0-9_.-]+$", description="The column (and key) name.")
    eval: str = Field(pattern=r"^[A-Za-z0-9_.-]+:.+$",
                      description="CONDITION:LEVELS, an evaluation of the study's eval section.")
    bar: float | None = Field(None, ge=0, le=1,
                              description="The bar the minimum over seeds must meet (optional).")
    label: str | None = Field(None, description="The figure's tick label (default: name).")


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

    @model_validator(mode="after")
    def _tests_named(self) -> ReportSpec:
        names = [t.name for t in self.tests]
        for key in (*self.weak_corridors, self.breakdown, self.over_training):
            if key is not None and key not in names:
                raise ValueError(f"{key!r} is not a test (tests: {', '.join(names)})")
        return self


def _run_folders(data: Path, names: set[str] | None = None) -> list[tuple[Path, str, int]]:
    """``(folder, row name, seed)`` of each run folder (``NAME_sSEED`` or ``sSEED``), in name
    order; ``names``: only these folders (a study's own runs in a shared directory)."""
    out = []
    for run in sorted(p for p in data.glob("*s[0-9]*") if p.is_dir()
                      and (names is None or p.name in names)):
        m = re.fullmatch(r"(.*?)_?s(\d+)", run.name)
        if m:
            out.append((run, m.group(1), int(m.group(2))))
    return out


def find_result(run: Path, evaluation: str, conditions: dict[str, dict]) -> dict | None:
    """The evaluation ``CONDITION:LEVELS`` of a run folder (a result of its report JSON), or
    None; see the module docstring for the files read."""
    name, levels = evaluation.split(":", 1)
    cond = conditions.get(name, {})
    candidates = [run / f"eval_{name}.json", run / f"{name}.json",
                  run / "snapshots" / f"{name}_{Path(levels).name}.json"]
    if cond.get("noise"):
        candidates.append(run / f"noise_{cond.get('sets', 1)}x100" / "robustness.json")
    for path in candidates:
        if not path.is_file():
            continue
        for result in json.loads(path.read_text())["results"]:
            if result.get("levels") != levels:
                continue
            if path.name == "robustness.json" and result.get("noise") != cond.get("noise"):
                continue
            return result
    return None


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


def rows(spec: ReportSpec, data: Path, conditions: dict[str, dict],
         names: set[str] | None = None) -> list[dict[str, Any]]:
    """One dict per run folder with a test (``names``: only these folders): success
    mean/std and sets per test, steps, the breakdowns, the training cost and the success
    over training."""
    from passnav.evaluation.breakdown import (
        success_by_narrowest_passage,
        success_by_shade_pattern,
        success_by_walls,
    )

    snapshots = _snapshot_conditions(spec, conditions)
    out = []
    for run, name, seed in _run_folders(data, names):
        row: dict[str, Any] = {"name": name, "seed": seed}
        steps_at: dict[int, int] = {}  # update -> env steps after it
        if (run / "metrics.csv").is_file():
            with (run / "metrics.csv").open(newline="") as f:
                steps_at = {int(m["update"]): int(float(m["global_step"]))
                            for m in csv.DictReader(f)}
            row["steps"] = steps_at[max(steps_at)]
        found = False
        for test in spec.tests:
            r = find_result(run, test.eval, conditions)
            if r is None:
                continue
            found = True
            key = test.name
            row[f"{key}_success"], row[f"{key}_std"] = r["success"]["mean"], r["success"]["std"]
            row[f"{key}_sets"] = r["sets"]
            per_level = r.get("per_level") or _legacy_per_level(run, r["levels"])
            if key in spec.weak_corridors and per_level:
                row[f"{key}_corridors"] = weak_corridors(per_level)
            if key == spec.breakdown and per_level:
                for by, breakdown in (("walls", success_by_walls),
                                      ("shade_pattern", success_by_shade_pattern),
                                      ("narrowest_passage", success_by_narrowest_passage)):
                    row[f"{key}_success_by_{by}"] = breakdown(per_level, Path(r["levels"]))
        if not found:
            continue
        if (run / "train_time.json").is_file():
            cost = json.loads((run / "train_time.json").read_text())
            row["train_cpu_min"] = round((cost["train_cpu_s"] + cost["train_sys_s"]) / 60, 1)
            row["train_wall_min"] = round(cost["train_wall_s"] / 60, 1)
        points = []
        for update, evaluation in snapshots:
            r = find_result(run, evaluation, conditions)
            if r is not None and update in steps_at:
                points.append([steps_at[update], r["success"]["mean"]])
        if points and f"{spec.over_training}_success" in row:
            row[f"{spec.over_training}_over_training"] = sorted(points) + [
                [row.get("steps", 0), row[f"{spec.over_training}_success"]]]
        out.append(row)
    if spec.baseline is not None:
        base = {r["seed"]: r for r in out if r["name"] == spec.baseline}
        for r in out:
            for test in spec.tests:
                b = base.get(r["seed"], {}).get(f"{test.name}_success")
                if r["name"] != spec.baseline and b is not None and f"{test.name}_success" in r:
                    r[f"{test.name}_vs_{spec.baseline}"] = r[f"{test.name}_success"] - b
    return out


def _legacy_per_level(run: Path, levels: str) -> dict | None:
    """Per-corridor figures a run's evaluation lacks, from ``SET_per_level.json``
    (scripts/per_level_failures.py: the same episodes), keyed by corridor; or None."""
    path = run / f"{Path(levels).name}_per_level.json"
    if not path.is_file():
        return None
    return {lv["level"]: lv for lv in json.loads(path.read_text())["levels"]}


def _snapshot_conditions(spec: ReportSpec, conditions: dict[str, dict]) -> list[tuple[int, str]]:
    """``(update, CONDITION:LEVELS)`` of the conditions that evaluate a snapshot on the
    ``over_training`` test's levels."""
    if spec.over_training is None:
        return []
    levels = next(t for t in spec.tests if t.name == spec.over_training).eval.split(":", 1)[1]
    out = []
    for name, cond in conditions.items():
        m = re.fullmatch(r"update_(\d+)", cond.get("checkpoint", "final"))
        if m and levels in cond.get("levels", []):
            out.append((int(m.group(1)), f"{name}:{levels}"))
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
    return f"{r['name']} s{r['seed']}" if multi else f"seed {r['seed']}"


def markdown(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> str:
    """The table (seeds, mean, min, bar, met; a study of several rows: a line per run, with
    the difference to the baseline), then the weak corridors and the breakdowns."""
    multi = _multi(table)
    tests = [t.name for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    lines = (["| row | seed | steps | " + " | ".join(tests) + " |", "|---" * (len(tests) + 3) + "|"]
             if multi else
             ["| seed | steps | " + " | ".join(tests) + " |", "|---" * (len(tests) + 2) + "|"])

    def cell(r: dict, t: str) -> str:
        if t + "_success" not in r:
            return "–"
        text = f"{r[t + '_success']:.3f} ± {r[t + '_std']:.3f}"
        vs = r.get(f"{t}_vs_{spec.baseline}")
        return text if vs is None else f"{text} ({vs:+.3f})"

    for r in table:
        steps = f"{r['steps']:,}" if "steps" in r else "–"  # an evaluation row trains nothing
        lines.append(("| " + r["name"] + " " if multi else "") + f"| {r['seed']} | {steps} | "
                     + " | ".join(cell(r, t) for t in tests) + " |")
    if not multi:
        lines += _verdict_lines(summary, tests)
    elif any(len(v["seeds"]) > 1 for row in summary.values() for v in row.values()):
        for name, row in summary.items():
            lines += ["", f"| {name} | | " + " | ".join(row) + " |",
                      "|---" * (len(row) + 2) + "|", *_verdict_lines(row, list(row))]
    if spec.baseline is not None and multi:
        lines += ["", f"(In brackets: the difference to {spec.baseline} at the same seed.)"]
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


def figure(spec: ReportSpec, table: list[dict], summary: dict[str, dict]) -> bytes:
    """Every run's success per test (one dot per run) and each test's bar."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    multi = _multi(table)
    tests = [t for t in spec.tests if any(f"{t.name}_success" in r for r in table)]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for j, t in enumerate(tests):
        for i, r in enumerate(table):
            if f"{t.name}_success" in r:
                ax.plot(j + (i - (len(table) - 1) / 2) * 0.12, r[f"{t.name}_success"], "o",
                        color=f"C{i}", label=_who(r, multi) if j == 0 else None)
        if t.bar is not None:
            ax.hlines(t.bar, j - 0.35, j + 0.35, color="k", ls="--", lw=1,
                      label="bar (min over seeds)" if j == 0 else None)
    ax.set_xticks(range(len(tests)))
    ax.set_xticklabels([t.label or t.name for t in tests], fontsize=8)
    ax.set_ylabel("deterministic success")
    low = min(r[f"{t.name}_success"] for t in tests for r in table if f"{t.name}_success" in r)
    ax.set_ylim(min(0.5, low - 0.05), 1.01)
    against = "against the issue's bars" if any(t.bar is not None for t in tests) else "per test"
    ax.set_title(f"{spec.title}, every {'run' if multi else 'seed'} {against}")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return figure_png(fig)


def curves(spec: ReportSpec, data: Path, table: list[dict]) -> bytes:
    """Per run: rollout success, the periodic evaluation, and the ``over_training`` test."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    over_training = spec.over_training is not None
    fig, axes = plt.subplots(1, 3 if over_training else 2,
                             figsize=(12 if over_training else 8, 3.4), sharex=True)
    for i, r in enumerate(table):
        folder = f"{r['name']}_s{r['seed']}" if r["name"] else f"s{r['seed']}"
        path = data / folder / "metrics.csv"
        if not path.is_file():
            continue
        with path.open(newline="") as f:
            m = list(csv.DictReader(f))
        steps = [float(x["global_step"]) for x in m]
        roll = [float(x["success_rate"] or "nan") for x in m]
        who = _who(r, _multi(table))
        axes[0].plot(steps, roll, color=f"C{i}", lw=1, label=who)
        key = "val_success_rate" if "val_success_rate" in m[0] else "eval_success_rate"
        ev = [(float(x["global_step"]), float(x[key])) for x in m
              if x.get(key) and x[key] != "nan"]
        if ev:
            axes[1].plot(*zip(*ev), "o-", color=f"C{i}", lw=1, ms=3, label=who)
        over = r.get(f"{spec.over_training}_over_training")
        if over:
            axes[2].plot(*zip(*over), "s-", color=f"C{i}", lw=1, ms=4, label=who)
    axes[0].set_title("rollout success (training levels)", fontsize=9)
    if over_training:
        axes[2].set_title(spec.over_training_title, fontsize=9)
    axes[1].set_title(spec.eval_title, fontsize=9)
    for ax in axes:
        ax.set_xlabel("env steps")
        ax.set_ylim(0, 1.02)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    return figure_png(fig)


def write_report(spec: ReportSpec, data: Path, conditions: dict[str, dict],
                 names: set[str] | None = None) -> tuple[str, list[Path]]:
    """Write ``data/summary.{csv,json,md,png}`` and ``curves.png`` from the run folders
    ``names`` (None: every one); the Markdown and the paths. Raises PassnavError when no
    run folder holds a test."""
    from passnav.core.files import atomic_write_bytes, write_summary

    table = rows(spec, data, conditions, names)
    if not table:
        raise PassnavError(f"{data}: no run folder holds any of the report's tests "
                           f"({', '.join(t.eval for t in spec.tests)})")
    summary = verdict(spec, table)
    figures = {"summary.png": figure(spec, table, summary)}
    if any("steps" in r for r in table):  # curves of trained runs (an evaluation study has none)
        figures["curves.png"] = curves(spec, data, table)
    write_summary(data, table, {"seeds": table, "tests": summary}, figures)
    md = markdown(spec, table, summary)
    atomic_write_bytes(data / "summary.md", (md + "\n").encode())
    return md, [data / f"summary.{s}" for s in ("csv", "json", "md")] + [data / f for f in figures]
