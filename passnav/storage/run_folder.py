"""The run folder: the one module that names the files of a run directory and reads and
writes their formats. Training writes a run folder, evaluation and the studies read it; both
take every path from here (:class:`RunFolder`)::

    RUN/
      config.yaml            the fully resolved TrainConfig (every field): recorded_config()
      metrics.csv            one row per update
      training_curves.png    the curves of metrics.csv (the paper's Fig. 7)
      train_time.json        CPU and wall seconds spent training, summed over resumes (sweeps)
      result.json            a sweep run's summary (its evaluations)
      eval_NAME.{json,csv}   a sweep condition's evaluation: eval_report(NAME)
      teacher_check.json     a DAgger run's verdicts of its training corridors
      curriculum_state.json  the scheduler state at the last checkpoint (curriculum runs)
      levels/                a DAgger run's corridors
      level_cache/           generated training levels (curriculum runs)
      tensorboard/           only when tensorboard is installed
      checkpoints/
        {last,best,final}SUFFIX   the runner's checkpoint format (.pt; .zip for SB3)
        update_NNNN{SUFFIX}       run.snapshots' copies: snapshot_name(N)
        last.json                 the resume record (RunState)
        replay_buffer.pkl         an SB3 run's replay buffer, beside last.zip
        dataset/                  a DAgger run's per-round samples

Layer: ``storage`` (training, evaluation, the studies and ``rl`` import it; it imports only
``core``: a run folder of an older format is read through the dated reader its caller gives,
:func:`passnav.rl.migrations.legacy_run_state`).
"""

from __future__ import annotations

import json
import re
import resource
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import yaml

from passnav.core.errors import CheckpointError, notice
from passnav.core.files import atomic_write_bytes, read_yaml

CONFIG = "config.yaml"
METRICS = "metrics.csv"
CURVES = "training_curves.png"
TRAIN_TIME = "train_time.json"
RESULT = "result.json"
TEACHER_CHECK = "teacher_check.json"
CURRICULUM_STATE = "curriculum_state.json"
LEVELS = "levels"
LEVEL_CACHE = "level_cache"
TENSORBOARD = "tensorboard"
CHECKPOINTS = "checkpoints"
#: The resume record, in ``checkpoints/``, and its format tag.
RUN_STATE = "last.json"
RUN_STATE_FORMAT = "passnav-run-state-v1"
REPLAY_BUFFER = "replay_buffer.pkl"
#: A DAgger run's per-round sample files (in ``checkpoints/``).
ROUNDS_DIR = "dataset"
#: A DAgger run's single-file aggregate of before 2026-12-17 (rewritten whole every round; in
#: ``checkpoints/``): still read on resume, never written.
LEGACY_DATASET = "dataset.npz"
#: SB3 runs before 2026-12-17: the update count and the best evaluation, in ``checkpoints/``.
LEGACY_SB3_UPDATE = "last_update.txt"
LEGACY_SB3_BEST = "best_eval.json"
#: The checkpoints every runner writes (``checkpoints/{name}{suffix}``).
LAST, BEST, FINAL = "last", "best", "final"
#: A sweep condition's evaluation report stem: ``eval_NAME`` (``.json``, ``.csv``).
EVAL_PREFIX = "eval_"
#: The files of a finished run that a study publishes (never checkpoints: a pilot is shipped
#: by hand, with its evaluation), besides its ``eval_*`` reports.
PUBLISHED = (CONFIG, METRICS, CURVES, TRAIN_TIME, RESULT, TEACHER_CHECK, CURRICULUM_STATE)
#: What a run folder may hold of a study's evaluations (``shutil.ignore_patterns`` globs).
EVALUATION_FILES = (f"{EVAL_PREFIX}*", RESULT)


def snapshot_name(update: int) -> str:
    """The checkpoint name (in ``checkpoints/``, without suffix) of ``run.snapshots``'s copy
    after update ``update``."""
    return f"update_{update:04d}"


def snapshot_update(name: str) -> int | None:
    """The update of a snapshot's checkpoint name (``update_0100`` -> 100), else None."""
    m = re.fullmatch(r"update_(\d+)", name)
    return int(m.group(1)) if m else None


@dataclass(frozen=True)
class RecordedConfig:
    """A run's recorded config (``config.yaml``, or the one inside a checkpoint) as read,
    with the figures evaluation needs from it. ``data``: the YAML as a dict."""

    data: dict[str, Any]

    @property
    def algo(self) -> str | None:
        return self.data.get("algo")

    @property
    def env(self) -> dict[str, Any]:
        """The recorded env config (empty if none)."""
        return dict(self.data.get("env") or {})

    @property
    def frame_stack(self) -> int:
        return int(self.env.get("frame_stack", 3))


@dataclass
class RunState:
    """The resume record: where a run stands at its last checkpoint (``checkpoints/last.json``).

    ``update``: updates done (PPO updates, off-policy rows of ``offpolicy.steps_per_row``
    steps, DAgger rounds); ``global_step``: env steps done; ``best_eval``: the best periodic
    evaluation so far (the ``eval_*`` figures and its ``update``), or None.
    """

    update: int = 0
    global_step: int = 0
    best_eval: dict[str, float] | None = None

    def at(self, update: int, global_step: int, checkpoint: Path) -> RunState:
        """This state with the counters of the checkpoint a runner restored (they win: a
        kill between writing ``last.*`` and ``last.json`` leaves the state one behind)."""
        if update != self.update or (self.global_step and global_step != self.global_step):
            notice(f"{checkpoint}: at update {update}, {RUN_STATE} at {self.update} (a kill "
                   "between the two); resuming from the checkpoint")
        return RunState(update, global_step, self.best_eval)


@dataclass(frozen=True)
class RunFolder:
    """The paths and files of one run directory ``root`` (see the module docstring)."""

    root: Path

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", Path(self.root))

    @classmethod
    def of_checkpoint(cls, checkpoint: str | Path) -> RunFolder:
        """The run folder a checkpoint file sits in (``RUN/checkpoints/X``)."""
        return cls(Path(checkpoint).resolve().parent.parent)

    # -- paths -------------------------------------------------------------------------
    @property
    def config(self) -> Path:
        return self.root / CONFIG

    @property
    def metrics(self) -> Path:
        return self.root / METRICS

    @property
    def curves(self) -> Path:
        return self.root / CURVES

    @property
    def train_time(self) -> Path:
        return self.root / TRAIN_TIME

    @property
    def result(self) -> Path:
        return self.root / RESULT

    @property
    def teacher_check(self) -> Path:
        return self.root / TEACHER_CHECK

    @property
    def curriculum_state(self) -> Path:
        return self.root / CURRICULUM_STATE

    @property
    def levels(self) -> Path:
        return self.root / LEVELS

    @property
    def level_cache(self) -> Path:
        return self.root / LEVEL_CACHE

    @property
    def tensorboard(self) -> Path:
        return self.root / TENSORBOARD

    @property
    def checkpoints(self) -> Path:
        return self.root / CHECKPOINTS

    @property
    def run_state(self) -> Path:
        return self.checkpoints / RUN_STATE

    @property
    def replay_buffer(self) -> Path:
        return self.checkpoints / REPLAY_BUFFER

    @property
    def rounds(self) -> Path:
        return self.checkpoints / ROUNDS_DIR

    @property
    def legacy_dataset(self) -> Path:
        return self.checkpoints / LEGACY_DATASET

    @property
    def legacy_sb3_update(self) -> Path:
        return self.checkpoints / LEGACY_SB3_UPDATE

    @property
    def legacy_sb3_best(self) -> Path:
        return self.checkpoints / LEGACY_SB3_BEST

    def checkpoint(self, name: str, suffix: str) -> Path:
        """``checkpoints/{name}{suffix}`` (``suffix``: the runner's checkpoint format)."""
        return self.checkpoints / f"{name}{suffix}"

    def final_policy(self, suffix: str) -> Path:
        """The final policy of the run: ``checkpoints/final{suffix}``."""
        return self.checkpoint(FINAL, suffix)

    def eval_report(self, name: str) -> Path:
        """The stem of a sweep condition's report (``RUN/eval_NAME``; ``.json`` and ``.csv``)."""
        return self.root / f"{EVAL_PREFIX}{name}"

    def eval_file(self, name: str) -> Path:
        """A sweep condition's report as JSON: ``RUN/eval_NAME.json``."""
        return self.root / f"{EVAL_PREFIX}{name}.json"

    def eval_files(self) -> dict[str, Path]:
        """Every evaluation report of the run as JSON, in name order: ``{NAME:
        RUN/eval_NAME.json}``."""
        return {p.name[len(EVAL_PREFIX):-len(".json")]: p
                for p in sorted(self.root.glob(f"{EVAL_PREFIX}*.json"))}

    def published_files(self) -> list[Path]:
        """The files a study publishes of this run: :data:`PUBLISHED` and its ``eval_*``
        reports (``.json``, ``.csv``, ``.png``), those that exist."""
        files = [self.root / f for f in PUBLISHED if (self.root / f).exists()]
        return files + sorted(f for f in self.root.glob(f"{EVAL_PREFIX}*")
                              if f.suffix in (".json", ".csv", ".png"))

    def publish(self, to: Path) -> None:
        """Copy :meth:`published_files` (never the checkpoints) to ``TO/NAME/``, each
        atomically: what a study commits of a run."""
        dest = Path(to) / self.root.name
        dest.mkdir(parents=True, exist_ok=True)
        for f in self.published_files():
            atomic_write_bytes(dest / f.name, f.read_bytes())

    def copy_run(self, dest: Path) -> None:
        """Copy the run (checkpoints included) into ``dest``, its evaluations
        (:data:`EVALUATION_FILES`) left behind: a run to continue elsewhere."""
        import shutil

        shutil.copytree(self.root, dest, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns(*EVALUATION_FILES))

    # -- the recorded config -----------------------------------------------------------
    def recorded_config(self) -> RecordedConfig:
        """``config.yaml`` as read (a missing file is a :class:`PassnavError`)."""
        return RecordedConfig(read_yaml(self.config) or {})

    def write_config(self, data: dict[str, Any]) -> None:
        """``config.yaml`` (block style, keys in model order), atomically."""
        atomic_write_bytes(self.config, yaml.safe_dump(data, sort_keys=False).encode())

    # -- train_time.json, result.json --------------------------------------------------
    def read_train_time(self) -> dict[str, Any]:
        """``train_time.json`` (empty if there is none)."""
        return json.loads(self.train_time.read_text()) if self.train_time.exists() else {}

    def add_train_time(self, cpu_s: tuple[float, float], sys_s: tuple[float, float],
                       wall_s: tuple[float, float], finished: bool) -> None:
        """Add one training session to ``train_time.json`` (if the folder exists): each figure
        a ``(start, end)`` clock reading, added as ``total + end - start``."""
        old = self.read_train_time()
        new = {"train_cpu_s": old.get("train_cpu_s", 0.0) + cpu_s[1] - cpu_s[0],
               "train_sys_s": old.get("train_sys_s", 0.0) + sys_s[1] - sys_s[0],
               "train_wall_s": old.get("train_wall_s", 0.0) + wall_s[1] - wall_s[0],
               "sessions": old.get("sessions", 0) + 1, "finished": finished}
        if self.root.exists():
            atomic_write_bytes(self.train_time, json.dumps(new, indent=1).encode())

    @contextmanager
    def timing(self) -> Iterator[None]:
        """Add this process's CPU seconds (user, system) and wall seconds spent in the block
        to ``train_time.json`` (:meth:`add_train_time`; ``finished`` unless it raised): the
        training cost of a run, summed over resumes."""
        t0, r0 = time.monotonic(), resource.getrusage(resource.RUSAGE_SELF)
        finished = False
        try:
            yield
            finished = True
        finally:
            r1 = resource.getrusage(resource.RUSAGE_SELF)
            self.add_train_time((r0.ru_utime, r1.ru_utime), (r0.ru_stime, r1.ru_stime),
                                (t0, time.monotonic()), finished)

    def read_result(self) -> dict[str, Any] | None:
        """``result.json``, or None."""
        return json.loads(self.result.read_text()) if self.result.is_file() else None

    def write_result(self, result: dict[str, Any]) -> None:
        atomic_write_bytes(self.result, json.dumps(result, indent=1).encode())

    # -- the resume record -------------------------------------------------------------
    def write_run_state(self, state: RunState, algo: str, checkpoint: Path) -> None:
        """``checkpoints/last.json``: ``state``, after ``checkpoint`` (the last one)."""
        atomic_write_bytes(self.run_state, json.dumps(
            {"format": RUN_STATE_FORMAT, "algo": algo, "checkpoint": checkpoint.name,
             **asdict(state)}, indent=1).encode())

    def read_run_state(self, suffix: str, legacy: Callable[..., tuple[int, int, Any]] | None
                       = None) -> RunState:
        """The resume record of a run whose checkpoints have ``suffix``: ``last.json``, or for
        a run of an older format (no ``last.json``) what ``legacy(last checkpoint,
        last_update.txt, best_eval.json, suffix)`` finds (the trainer passes
        :func:`passnav.rl.migrations.legacy_run_state`, which reads a ``.pt`` checkpoint).

        Raises:
            CheckpointError: an unreadable ``last.json``, or none and no ``legacy`` reader.
        """
        path = self.run_state
        if not path.exists():
            if legacy is None:
                raise CheckpointError(f"{path}: no run state (a run of before 2026-12-17 is "
                                      "read by passnav.rl.migrations.legacy_run_state)")
            return RunState(*legacy(self.checkpoint(LAST, suffix), self.legacy_sb3_update,
                                    self.legacy_sb3_best, suffix))
        try:
            data = json.loads(path.read_text())
            if data.get("format") != RUN_STATE_FORMAT:
                raise ValueError(f"format {data.get('format')!r}, expected {RUN_STATE_FORMAT!r}")
            return RunState(int(data["update"]), int(data["global_step"]), data["best_eval"])
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise CheckpointError(f"{path}: not a run state ({exc})") from None
