"""A run's metrics.csv and its training curves (the paper's Fig. 7)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from passnav.rl.migrations import renamed_columns  # noqa: E402


def read_metrics(path: str | Path) -> list[dict[str, float]]:
    """metrics.csv rows as floats (empty cells -> NaN); columns renamed since
    (:func:`passnav.rl.migrations.renamed_columns`) under both names."""
    with Path(path).open(newline="") as f:
        return [
            renamed_columns({
                key: float(value) if value not in ("", None) else math.nan
                for key, value in row.items()
            })
            for row in csv.DictReader(f)
        ]


#: The panels of an off-policy run (its metrics.csv has these columns; a PPO run does not).
OFFPOLICY_PANELS = (
    (("q_mean",), "mean Q (replay batch)"),
    (("ent_coef", "noise_std"), "SAC temperature / TD3-DDPG noise std"),
    (("entropy",), "SAC policy entropy (replay states)"),
    (("action_saturation",), "share of actions at ±1"),
    (("policy_loss",), "actor loss"),
    (("value_loss",), "critic loss"),
)


def _has(rows: list[dict[str, float]], key: str) -> bool:
    return any(not math.isnan(row.get(key, math.nan)) for row in rows)


def plot_training_curves(metrics_csv: str | Path, out_png: str | Path) -> Path:
    """Episode reward, length, success and collision rate vs steps (the paper's Fig. 7); an
    off-policy run adds its learning signals (:data:`OFFPOLICY_PANELS`); a DAgger run (its
    metrics have ``student_share``) gets its own panels (loss, success, who flies)."""
    from matplotlib.figure import Figure

    rows = read_metrics(metrics_csv)
    if _has(rows, "student_share"):
        return _plot_dagger(rows, out_png)
    steps = [row["global_step"] for row in rows]
    offpolicy = _has(rows, "q_mean")
    fig = Figure(figsize=(18, 10) if offpolicy else (10, 7), layout="constrained")
    axes = iter(fig.subplots(3, 4).flat if offpolicy else fig.subplots(2, 2).flat)
    panels = (
        ("ep_reward_mean", "episode reward"),
        ("ep_length_mean", "episode length"),
        ("success_rate", "success rate"),
        ("collision_rate", "collision rate"),
    )
    for (key, title), ax in zip(panels, axes):
        ax.plot(steps, [row.get(key, math.nan) for row in rows], label="rollout")
        eval_key = {
            "success_rate": "eval_success_rate",
            "collision_rate": "eval_collision_rate",
        }.get(key)
        if eval_key and _has(rows, eval_key):
            points = [
                (s, row[eval_key])
                for s, row in zip(steps, rows, strict=True)
                if not math.isnan(row.get(eval_key, math.nan))
            ]
            ax.plot(*zip(*points, strict=True), "o--", label="eval (deterministic)")
            ax.legend()
        ax.set(title=title, xlabel="steps")
        ax.grid(alpha=0.3)
    if offpolicy:
        for (keys, title), ax in zip(OFFPOLICY_PANELS, axes):
            for key in keys:
                if _has(rows, key):
                    ax.plot(steps, [row.get(key, math.nan) for row in rows], label=key)
            ax.set(title=title, xlabel="steps")
            ax.grid(alpha=0.3)
        for ax in axes:  # the grid's unused panels
            ax.set_axis_off()
    fig.savefig(out_png, dpi=100)
    return Path(out_png)


def _plot_dagger(rows: list[dict[str, float]], out_png: str | Path) -> Path:
    """Loss, validation and rollout success, and the student's share vs env steps."""
    from matplotlib.figure import Figure

    steps = [r["global_step"] for r in rows]
    fig = Figure(figsize=(10, 7), layout="constrained")
    panels = ((("loss", "last epoch"), ("loss_first_epoch", "first epoch")),
              (("eval_success_rate", "validation (student)"), ("success_rate", "rollouts (mixed)")),
              (("eval_collision_rate", "validation collisions"),),
              (("student_share", "student's share of steps"), ("beta", "beta")))
    titles = ("imitation loss", "success rate", "collision rate", "who flies")
    for ax, lines, title in zip(fig.subplots(2, 2).flat, panels, titles, strict=True):
        for key, label in lines:
            ax.plot(steps, [r.get(key, math.nan) for r in rows], "o-", ms=3, label=label)
        ax.set(title=title, xlabel="env steps")
        ax.grid(alpha=0.3)
        ax.legend()
    fig.savefig(out_png, dpi=100)
    return Path(out_png)
