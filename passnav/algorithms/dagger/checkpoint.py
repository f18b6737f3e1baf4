"""The DAgger runner's checkpoint format: what a run writes to resume, and how it resumes.

``checkpoints/{last,best,final}.pt`` are ordinary passnav ``ActorCritic`` checkpoints
(:func:`passnav.rl.checkpoint.training_checkpoint`: the policy, the optimizer, the update
(rounds done), the env steps, the run config and the RNG states), so ``passnav eval``,
noise-test, export and demo read them; their ``extra`` holds the fit's generator state, the
aggregate's size and the best validation so far. ``checkpoints/dataset/round_NNNN.npz`` holds
each round's samples, written once (:func:`save_round`, before that round's ``last.pt``); on
resume the aggregate is the replay of the rounds ``last.pt`` counts (:func:`reload_aggregate`,
which reads a run's older single-file aggregate through
:func:`passnav.algorithms.dagger.migrations.legacy_dataset`).
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from passnav.algorithms.dagger.migrations import legacy_dataset
from passnav.core.errors import notice
from passnav.core.files import atomic_write_bytes
from passnav.rl.checkpoint import (
    load_checkpoint,
    set_rng_state,
    training_checkpoint,
    write_checkpoint,
)
from passnav.rl.formats import PASSNAV_CHECKPOINT
from passnav.storage.run_folder import LAST, RunFolder

if TYPE_CHECKING:  # not the learner: it imports this module (its round files)
    from passnav.training.registry import RunRequest

#: A :class:`passnav.algorithms.dagger.learner.Student` (its policy, optimizer, aggregate,
#: fit generator and config); an ``AggregateDataset`` of that module.
Student = AggregateDataset = Any

ROUND_FILE = "round_{:04d}.npz"


def save_round(folder: str | Path, round_number: int, obs: np.ndarray,
               labels: np.ndarray, bearings: np.ndarray | None = None) -> Path:
    """Write one round's samples, obs (B, C, H, W) uint8 and labels (B, 2) (and, with
    ``dagger.focus_updates``, each state's bearing (B,), deg), as ``folder/round_NNNN.npz``
    (1-based), atomically."""
    buf = io.BytesIO()
    extra = {} if bearings is None else {"bearings": np.asarray(bearings, np.float32)}
    np.savez(buf, obs=obs, labels=np.asarray(labels, np.float32), **extra)
    path = Path(folder) / ROUND_FILE.format(round_number)
    atomic_write_bytes(path, buf.getbuffer())
    return path


def round_files(folder: str | Path) -> dict[int, Path]:
    """{round number: file} of the round files in ``folder`` (none if it does not exist)."""
    folder = Path(folder)
    if not folder.is_dir():
        return {}
    return {int(p.stem.split("_")[1]): p for p in folder.glob("round_*.npz")}


def load_rounds(dataset: AggregateDataset, folder: str | Path, rounds: int,
                first: int = 1) -> list[Path]:
    """Replay rounds ``first``..``rounds`` of ``folder`` into ``dataset`` (in order, so the
    FIFO holds what it held after round ``rounds``); returns the files of later rounds (a run
    killed after writing a round's samples but before its checkpoint), for the caller to
    discard."""
    files = round_files(folder)
    missing = [k for k in range(first, rounds + 1) if k not in files]
    if missing:
        raise FileNotFoundError(f"{folder}: the samples of round(s) {missing} are missing")
    for k in range(first, rounds + 1):
        with np.load(files[k]) as data:
            dataset.add(data["obs"], data["labels"],
                        data["bearings"] if "bearings" in data.files else None)
    return [p for k, p in sorted(files.items()) if k > rounds]


def reload_aggregate(dataset: AggregateDataset, folder: RunFolder, rounds: int,
                     steps_per_round: int) -> None:
    """The aggregate after ``rounds`` rounds of the run ``folder``: a legacy ``dataset.npz``
    (:data:`passnav.storage.run_folder.LEGACY_DATASET`) if the run has one, then the replay of the
    later rounds' files (``checkpoints/dataset/``). A round file past ``rounds`` (a kill before
    its last.pt) is removed, so the round is collected again, once."""
    first = 1
    if folder.legacy_dataset.exists():
        first = legacy_dataset(dataset, folder.legacy_dataset, rounds, steps_per_round)
    for stale in load_rounds(dataset, folder.rounds, rounds, first):
        notice(f"{stale}: samples of a round after the last checkpoint (a kill before "
               "last.pt was written); discarded, the round is collected again")
        stale.unlink()


def restore(student: Student, request: RunRequest) -> tuple[int, Any]:
    """Resume ``student`` from the run's ``last.pt`` when ``request`` resumes
    (``request.state``): the weights, the optimizer, the fit's generator, the aggregate of the
    rounds it counts and the RNG states. Returns (rounds done, the loop's run state at them);
    (0, None) for a new run."""
    if request.state is None:
        return 0, None
    folder, spr = request.folder, student.cfg.dagger.steps_per_round
    last_pt = folder.checkpoint(LAST, PASSNAV_CHECKPOINT.suffix)
    checkpoint = load_checkpoint(last_pt)  # on the cpu (rng states); load_state_dict moves it
    student.policy.load_state_dict(checkpoint["model"])
    student.optimizer.load_state_dict(checkpoint["optimizer"])
    done = int(checkpoint["update"])
    student.fit_gen.set_state(checkpoint["extra"]["fit_generator"])
    reload_aggregate(student.dataset, folder, done, spr)
    set_rng_state(checkpoint["rng"])
    return done, request.state.at(done, done * spr, last_pt)


def save(student: Student, path: Path, update: int, best_eval: Any) -> None:
    """Write ``student``'s checkpoint after ``update`` rounds at ``path``, atomically."""
    extra = {"best_eval": best_eval, "fit_generator": student.fit_gen.get_state(),
             "dataset_size": student.dataset.size}
    cfg = student.cfg
    write_checkpoint(training_checkpoint(student.policy, student.optimizer,
                                         update * cfg.dagger.steps_per_round, update,
                                         cfg.model_dump(mode="json"), extra), path)
