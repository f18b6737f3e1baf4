"""The schemas of a study YAML (unknown keys fail, in one line): a sweep of runs
(:class:`SweepConfig`: its base, grid, rows, seeds, evaluations, backend, publishing) and its
table (:class:`ReportSpec`, the ``report:`` section), or a table of other studies' runs alone
(:class:`ReportFile`); and the sweep's loader."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import Field, model_validator

from passnav.core.models import StrictModel, load_yaml_model, unique_names
from passnav.evaluation.conditions import EvalPlan
from passnav.levels.shipped import LevelSetSpec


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
        "updated per env step, as its runner counts it (Runner.update_work).")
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
                if key not in (*names, *(k for k, _ in self.extra_columns())):
                    raise ValueError(f"references {ref.row}: {key!r} is not a test (tests: "
                                     f"{', '.join(names)})")
        return self

    def source_conditions(self) -> set[str]:
        """The conditions the sources name files for."""
        return {c for src in self.sources for c in src.files}

    def extra_columns(self) -> list[tuple[str, str]]:
        """``(key, header)`` of the columns after the tests."""
        work = [("update_work", "samples updated / env step")] if self.update_work else []
        if not self.training:
            return work
        if self.rollout_window is None:
            return [*work, ("final_rollout_success", "final rollout"), ("train_min", "train min")]
        start, end = (f"{x / 1000:g}k" for x in self.rollout_window)
        return [*work, ("window_rollout_success", f"rollout success {start}–{end}"),
                ("window_ep_length", f"rollout length {start}–{end}"),
                ("window_ep_reward", f"rollout reward {start}–{end}"),
                ("window_episodes", "its episodes"), ("train_cpu_min", "train CPU-min")]


class SweepRow(StrictModel):
    """One row of an explicit run list: a name, its dotted TrainConfig overrides, and
    optionally its own preset and run YAML (a study of arms, each one YAML)."""

    name: str = Field(min_length=1)
    overrides: dict[str, Any] = Field(default_factory=dict)
    preset: str | None = Field(None, description="This row's preset instead of the sweep's.")
    config: str | None = Field(None, description="This row's run YAML instead of the sweep's.")
    continues: str | None = Field(
        None, description="A run directory this row continues to the sweep's steps ({seed}: "
        "the seed): copied, without its evaluations, into the row's run folder on the first "
        "start, then resumed with its own config.yaml (e.g. runs/curriculum/runs/plr_s{seed}).")

    policy: str | list[str] | None = Field(
        None, description="A policy file this row evaluates instead of training one ({seed}: "
        "the seed; e.g. policies/paper_s2024/policy.pt), or several: an ensemble flying the "
        "mean of their actions. An evaluation study.")
    teacher: dict[str, Any] | None = Field(
        None, description="Evaluate the privileged scripted teacher with these settings "
        "(TeacherConfig fields, e.g. {closing_time: 1.5, lookahead: blend}) in the default "
        "env instead of training a policy.")

    @model_validator(mode="after")
    def _continues_alone(self) -> SweepRow:
        given = [k for k in ("continues", "policy", "teacher") if getattr(self, k) is not None]
        if given and (self.preset or self.config or self.overrides):
            raise ValueError(f"rows {self.name}: {given[0]} takes the run's own config; give "
                             "no preset, config or overrides")
        if len(given) > 1:
            raise ValueError(f"rows {self.name}: one of continues, policy, teacher")
        if self.teacher is not None:
            from passnav.teachers.config import TeacherConfig

            TeacherConfig(**self.teacher)  # a typo fails here, in one line
        return self


class SweepConfig(StrictModel):
    """A grid of training runs (see the module docstring)."""

    preset: str = Field("paper", description="Base preset: paper | fast | dagger_pilot | ... "
                        "(passnav.training.config.TRAIN_PRESETS).")
    config: str | None = Field(None, description="Run YAML applied over the preset.")
    base: dict[str, Any] = Field(default_factory=dict,
                                 description="Dotted overrides for every run.")
    grid: dict[str, list[Any]] = Field(default_factory=dict,
                                       description="Dotted key -> values; the cartesian product.")
    rows: list[SweepRow] = Field(default_factory=list,
                                 description="Explicit runs (combined with the grid).")
    seeds: list[int] = Field(default_factory=lambda: [2024, 2025], min_length=1)
    steps: int | None = Field(None, ge=1, description="Env steps per run (run.total_timesteps).")
    eval: EvalPlan = Field(default_factory=EvalPlan)
    backend: Literal["local", "ray"] = Field("local")
    workers: int | None = Field(None, ge=1, description="Runs at a time (default: CPU count).")
    address: str | None = Field(None, description="Ray cluster address (backend ray).")
    retries: int = Field(1, ge=0, description="Retries of a failed run.")
    run_name: str = Field(
        "{row}_s{seed}", description="Each run's directory name under OUT/runs (and PUBLISH): "
        "{row} is the row and grid label, {seed} the seed; a study of one row may drop {row}.")
    level_sets: dict[str, LevelSetSpec] = Field(
        default_factory=dict, description="Level sets the study generates once, before its "
        "runs, into OUT/levels/NAME; evaluations name them ``{sweep}/levels/NAME``.")
    report: ReportSpec | None = Field(
        None, description="The study's table: tests (CONDITION:LEVELS) and bars; `passnav "
        "report STUDY.yaml` writes it from the publish directory.")
    publish: str | None = Field(
        None, description="A directory (relative to the working directory, e.g. docs/data/X) "
        "that gets each finished run's small files (config, metrics, curves, evaluations, "
        "result.json; never checkpoints) in PUBLISH/NAME_sSEED/, and the sweep's seeds.*.")
    publish_summary: bool = Field(
        True, description="Copy the sweep's sweep.* and seeds.* to PUBLISH too; false where "
        "several sweeps publish their runs to one directory (they would overwrite each other's).")

    @model_validator(mode="after")
    def _names_unique(self) -> SweepConfig:
        unique_names([r.name for r in self.rows], "rows")
        for key, values in self.grid.items():
            if not values:
                raise ValueError(f"grid.{key}: no values")
        try:
            named = self.run_name.format(row="r", seed=1) != self.run_name.format(row="r", seed=2)
        except (KeyError, IndexError, ValueError):
            named = False
        if not named:
            raise ValueError(f"run_name: {self.run_name!r} must name {{seed}} (and may name "
                             "{row}), nothing else")
        if self.report is not None:
            conditions = {c.name: c.levels for c in self.eval.conditions}
            for test in self.report.tests:
                name, levels = test.eval.split(":", 1)
                if levels not in conditions.get(name, ()) \
                        and name not in self.report.source_conditions():
                    raise ValueError(f"report.tests {test.name}: {test.eval!r} is not an "
                                     "evaluation of eval.conditions (CONDITION:LEVELS)")
            if self.publish is None:
                raise ValueError("report: needs publish (the directory it reads)")
        return self


def load_sweep_config(path: str | Path) -> SweepConfig:
    """A SweepConfig from YAML (unknown keys and bad values fail with one line)."""
    return load_yaml_model(SweepConfig, path)


class ReportFile(StrictModel):
    """A table of other studies' runs alone (no training, no evaluation of its own): the
    directory its files go to and its ``report:`` (whose rows are ``sources``)."""

    publish: str = Field(description="Where FILE.{csv,json,md,png} go.")
    report: ReportSpec
