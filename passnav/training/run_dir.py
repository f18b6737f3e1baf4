"""The run directory's training side: metrics.csv, config.yaml, the progress bar, TensorBoard,
the result. The folder's layout and file names are :mod:`passnav.storage.run_folder`'s.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from passnav.core.errors import PassnavError
from passnav.curriculum.vec_feed import CURRICULUM_KEYS
from passnav.storage.run_folder import RunFolder
from passnav.training.config import TrainConfig
from passnav.training.periodic_eval import EVAL_KEYS

#: The training columns of metrics.csv: the keys of the row PPO's learner hands its callback
#: after each update (:meth:`passnav.algorithms.ppo.learner.PPO.learn`); the off-policy
#: runners write the same.
LOG_KEYS = (
    "update",
    "global_step",
    "episodes",
    "ep_reward_mean",
    "ep_length_mean",
    "success_rate",
    "collision_rate",
    "policy_loss",
    "value_loss",
    "entropy",
    "approx_kl",
    "clip_fraction",
    "explained_variance",
    "clip_range",
    "learning_rate",
    "steps_per_s",
    "rollout_s",
    "optimize_s",
    "anchor_weight",
    "anchor_loss",
)
METRICS_COLUMNS = (*LOG_KEYS, *EVAL_KEYS, *CURRICULUM_KEYS)


class RunExistsError(PassnavError, FileExistsError):
    """The output directory already holds a run and ``resume`` was not asked for."""


class MetricsCSV:
    """Append-only metrics.csv, flushed per row; on resume rows after the checkpoint go.

    ``columns``: the header (default the PPO / off-policy columns; a DAgger run has its own).
    """

    def __init__(self, path: Path, keep_up_to_update: int | None = None,
                 columns: tuple[str, ...] = METRICS_COLUMNS) -> None:
        self.path, self.columns = path, columns
        if keep_up_to_update is not None and path.exists():
            self._truncate(keep_up_to_update)
        new = not path.exists() or path.stat().st_size == 0
        self._file = path.open("a", newline="")
        self._writer = csv.DictWriter(
            self._file, columns, restval="", extrasaction="ignore"
        )
        if new:
            self._writer.writeheader()
            self._file.flush()

    def _truncate(self, last_update: int) -> None:
        """Keep complete rows with update <= last_update (a killed run may leave more); renamed
        columns (``passnav.rl.migrations.RENAMED_COLUMNS``) move to their new names."""
        from passnav.rl.migrations import renamed_columns

        with self.path.open(newline="") as f:
            rows = [
                renamed_columns(row)
                for row in csv.DictReader(f)
                if None not in row.values()
                and row["update"].isdigit()
                and int(row["update"]) <= last_update
            ]
        tmp = self.path.with_suffix(".csv.tmp")
        with tmp.open("w", newline="") as f:
            writer = csv.DictWriter(f, self.columns, restval="", extrasaction="ignore")
            writer.writeheader()
            writer.writerows(rows)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def append(self, row: Mapping[str, Any]) -> None:
        self._writer.writerow(row)
        self._file.flush()

    def close(self) -> None:
        self._file.close()


def tensorboard_writer(log_dir: Path):
    """A SummaryWriter when tensorboard is installed, else None."""
    try:
        import tensorboard  # noqa: F401
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(log_dir))


def progress_bar(enabled: bool):
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        TextColumn,
        TimeRemainingColumn,
    )

    return Progress(
        TextColumn("[bold]train"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[sps]} steps/s"),
        TextColumn("success {task.fields[success]}"),
        TextColumn("reward {task.fields[reward]}"),
        TextColumn("{task.fields[cur]}"),
        TimeRemainingColumn(),
        disable=not enabled,
    )


@dataclass
class TrainResult:
    """What ``train`` returns."""

    out_dir: Path
    global_step: int
    updates: int
    final_checkpoint: Path
    best_eval: dict[str, float] | None


def fmt(value: float) -> str:
    return "-" if math.isnan(value) else f"{value:.2f}"


def write_config(cfg: TrainConfig, out_dir: Path) -> None:
    """The fully resolved config.yaml of a run (every field), written atomically."""
    RunFolder(out_dir).write_config(cfg.model_dump(mode="json"))


def prepare_new_run(out_dir: Path) -> None:
    if out_dir.exists() and any(out_dir.iterdir()):
        raise RunExistsError(
            f"{out_dir} already holds a run; resume it (--resume) or choose another output dir"
        )
    RunFolder(out_dir).checkpoints.mkdir(parents=True, exist_ok=True)
