"""DAgger's learner: the student, its aggregate dataset and the supervised fit of its actor.

:class:`Student` is what a run trains: the camera actor-critic, its optimizer, the aggregate
and the fit's generator; :meth:`Student.learn` is one round's fit (the round's samples into
the aggregate and onto disk, then the fit). :class:`AggregateDataset` holds uint8
observations and float32 teacher labels in preallocated arrays under a memory cap; once
full, each new sample replaces the oldest (FIFO), so the states of the latest students are
always kept. :func:`fit_actor` runs minibatch epochs of MSE (or Gaussian NLL) of the actor's
mean to the labels. Both are deterministic given their torch generator. A run keeps its
aggregate on disk as one ``.npz`` per round (:mod:`passnav.algorithms.dagger.checkpoint`):
each sample is written once, and the aggregate of round k is the replay of rounds 1..k
through the same FIFO.
"""

from __future__ import annotations

import io
import math
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch.distributions import Normal

from passnav.algorithms.dagger.checkpoint import save_round
from passnav.core.files import atomic_write_bytes
from passnav.rl.networks import ActorCritic, actor_critic_for, policy_actor
from passnav.rl.precision import autocast, check_precision
from passnav.storage.run_folder import RunFolder

LABEL_DIM = 2


class AggregateDataset:
    """The DAgger aggregate: observations (N, C, H, W) uint8 and labels (N, 2) float32.

    Args:
        obs_shape: one observation's shape (C, H, W).
        max_mb: memory cap in MiB of observations and labels together; the capacity is
            ``floor(max_mb * 2**20 / (prod(obs_shape) + 8))`` samples (``+ 12`` with
            ``with_bearings``).
        with_bearings: also hold each sample's transition bearing (deg, float32; NaN where
            unknown), what ``dagger.focus_updates`` selects by.
    """

    def __init__(self, obs_shape: tuple[int, ...], max_mb: float,
                 with_bearings: bool = False) -> None:
        self.obs_shape = tuple(int(x) for x in obs_shape)
        self.with_bearings = with_bearings
        per_sample = int(np.prod(self.obs_shape)) + 4 * LABEL_DIM + 4 * with_bearings
        self.capacity = int(max_mb * 2**20 // per_sample)
        if self.capacity < 1:
            raise ValueError(f"max_mb={max_mb} holds no sample of {per_sample} bytes")
        self._obs: np.ndarray | None = None  # allocated on first add, up to capacity rows
        self._labels = np.zeros((0, LABEL_DIM), np.float32)
        self._bearings = np.zeros(0, np.float32)
        self.size = 0  # samples held
        self.head = 0  # next row to write
        self.seen = 0  # samples ever added

    @property
    def nbytes(self) -> int:
        """Bytes held by the arrays (what the cap bounds)."""
        return ((0 if self._obs is None else self._obs.nbytes) + self._labels.nbytes
                + self._bearings.nbytes)

    def _grow(self, needed: int) -> None:
        rows = 0 if self._obs is None else len(self._obs)
        if needed <= rows:
            return
        new = min(self.capacity, max(needed, 2 * rows, 1024))
        obs = np.zeros((new, *self.obs_shape), np.uint8)
        labels = np.zeros((new, LABEL_DIM), np.float32)
        bearings = np.full(new if self.with_bearings else 0, np.nan, np.float32)
        if rows:
            obs[:rows], labels[:rows] = self._obs, self._labels
            bearings[:len(self._bearings)] = self._bearings
        self._obs, self._labels, self._bearings = obs, labels, bearings

    def add(self, obs: np.ndarray, labels: np.ndarray,
            bearings: np.ndarray | None = None) -> None:
        """Append a batch: obs (B, C, H, W) uint8, labels (B, 2) and (kept only
        ``with_bearings``; None: unknown, NaN) bearings (B,)."""
        obs = np.asarray(obs)
        if obs.dtype != np.uint8 or obs.shape[1:] != self.obs_shape:
            raise ValueError(f"obs must be uint8 of shape (B, {self.obs_shape}), got "
                             f"{obs.dtype} {obs.shape}")
        labels = np.asarray(labels, np.float32).reshape(len(obs), LABEL_DIM)
        angles = (np.full(len(obs), np.nan, np.float32) if bearings is None
                  else np.asarray(bearings, np.float32).reshape(len(obs)))
        for o, y, b in zip(obs, labels, angles, strict=True):
            self._grow(min(self.capacity, self.size + 1))
            self._obs[self.head], self._labels[self.head] = o, y
            if self.with_bearings:
                self._bearings[self.head] = b
            self.head = (self.head + 1) % self.capacity
            self.size = min(self.size + 1, self.capacity)
            self.seen += 1

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """Views (size, C, H, W) and (size, 2) of the samples held (row order, not age)."""
        if self._obs is None:
            return np.zeros((0, *self.obs_shape), np.uint8), self._labels[:0]
        return self._obs[:self.size], self._labels[:self.size]

    def bearings(self) -> np.ndarray:
        """A view (size,) of the samples' bearings, deg (NaN: unknown), in the row order of
        :meth:`arrays`; empty without ``with_bearings``."""
        return self._bearings[:self.size] if self.with_bearings else self._bearings[:0]

    def save(self, path: str | Path) -> Path:
        """Write the samples and counters as one ``.npz``, atomically."""
        obs, labels = self.arrays()
        buf = io.BytesIO()
        np.savez(buf, obs=obs, labels=labels,
                 counters=np.array([self.size, self.head, self.seen, self.capacity], np.int64))
        atomic_write_bytes(path, buf.getvalue())
        return Path(path)

    def load(self, path: str | Path) -> None:
        """Replace the contents by a file written by :meth:`save` (same shape and cap)."""
        with np.load(path) as data:
            size, head, seen, capacity = (int(x) for x in data["counters"])
            if capacity != self.capacity or tuple(data["obs"].shape[1:]) != self.obs_shape:
                raise ValueError(f"{path}: dataset of capacity {capacity} and obs "
                                 f"{data['obs'].shape[1:]}, expected {self.capacity} and "
                                 f"{self.obs_shape}")
            self._obs, self._labels = None, np.zeros((0, LABEL_DIM), np.float32)
            self._grow(max(size, 1))
            self._obs[:size], self._labels[:size] = data["obs"], data["labels"]
        self.size, self.head, self.seen = size, head, seen


def actor_loss(policy: ActorCritic, obs: torch.Tensor, labels: torch.Tensor,
               kind: str = "mse") -> torch.Tensor:
    """Supervised loss of the actor on obs (B, C, H, W) and labels (B, 2): ``mse`` (mean
    squared error of the Normal's mean, summed over the 2 action dims, averaged over B) or
    ``nll`` (Gaussian negative log-likelihood, which also fits ``log_std``)."""
    mean = policy.actor_mean(policy.features(obs))
    if kind == "mse":
        return ((mean - labels) ** 2).sum(-1).mean()
    if kind == "nll":
        std = policy.log_std.exp().expand_as(mean)
        return -Normal(mean, std).log_prob(labels).sum(-1).mean()
    raise ValueError(f"unknown loss {kind!r} (mse | nll)")


def actor_parameters(policy: ActorCritic, with_log_std: bool) -> list[torch.nn.Parameter]:
    """The parameters the imitation fit moves: the shared CNN and the actor head (and
    ``log_std`` for the NLL loss); never the critic."""
    params = [*policy.features.parameters(), *policy.actor_mean.parameters()]
    return params + [policy.log_std] if with_log_std else params


AUGMENTS = ("flip", "photometric")
"""The fit's augmentations (``dagger.augment``): ``flip``, the left-right mirror of half the
samples with the lateral label negated (:func:`passnav.rl.augment.mirror`); ``photometric``,
brightness, contrast, gamma and a cutout (:func:`passnav.rl.augment.photometric`)."""


def augment_batch(x: torch.Tensor, y: torch.Tensor, augment: tuple[str, ...],
                  frame_width: int, generator: torch.Generator
                  ) -> tuple[torch.Tensor, torch.Tensor]:
    """Apply ``augment`` (names of :data:`AUGMENTS`, in that order) to a minibatch x (B, C, H,
    W) and its labels y (B, 2); ``flip`` draws from ``generator``, ``photometric`` from
    torch's global RNG (both checkpointed with the run)."""
    from passnav.rl.augment import mirror, photometric

    unknown = [a for a in augment if a not in AUGMENTS]
    if unknown:
        raise ValueError(f"unknown augmentation {unknown[0]!r} ({' | '.join(AUGMENTS)})")
    if "flip" in augment:
        x, y = mirror(x, y, frame_width, generator)
    if "photometric" in augment:
        x = photometric(x, frame_width)
    return x, y


def fit_actor(policy: ActorCritic, optimizer: torch.optim.Optimizer, dataset: AggregateDataset,
              epochs: int, batch_size: int, generator: torch.Generator, kind: str = "mse",
              max_updates: int | None = None, device: str | torch.device = "cpu",
              augment: tuple[str, ...] = (), precision: str = "fp32",
              indices: np.ndarray | None = None) -> dict[str, float]:
    """Minibatch epochs over the dataset (shuffled with ``generator``, a CPU generator); the
    policy must already be on ``device``, where each minibatch is sent. ``augment``: see
    :func:`augment_batch` (each minibatch augmented afresh). ``precision``: the forward and
    loss in ``fp32`` or under bfloat16 autocast (``bf16``, :mod:`passnav.rl.precision`).
    ``indices``: the epochs run over these rows of the dataset only (None: all).
    Returns the mean loss of the first and last epoch and the number of gradient steps."""
    obs, labels = dataset.arrays()
    n = len(obs) if indices is None else len(indices)
    per_epoch = math.ceil(n / batch_size)
    budget = epochs * per_epoch if max_updates is None else min(epochs * per_epoch, max_updates)
    policy.train()
    done, first, last = 0, math.nan, math.nan
    while done < budget:
        order = torch.randperm(n, generator=generator).numpy()
        if indices is not None:
            order = np.asarray(indices)[order]
        losses = []
        for start in range(0, n, batch_size):
            if done >= budget:
                break
            idx = np.sort(order[start:start + batch_size])
            x = torch.as_tensor(obs[idx], device=device)
            y = torch.as_tensor(labels[idx], device=device)
            if augment:
                x, y = augment_batch(x, y, augment, policy.width_per_frame, generator)
            with autocast(precision, device):
                loss = actor_loss(policy, x, y, kind)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            optimizer.step()
            losses.append(loss.detach())
            done += 1
        epoch_loss = float(np.mean([v.item() for v in losses]))  # synced once an epoch
        first = epoch_loss if math.isnan(first) else first
        last = epoch_loss
    policy.eval()
    return {"loss_first_epoch": first, "loss": last, "gradient_steps": done}


class Student:
    """The camera actor a DAgger run teaches, and everything its fit carries from round to
    round: the :class:`~passnav.rl.networks.ActorCritic` (on ``run.device``), the Adam
    optimizer of the parameters the fit moves, the aggregate and the fit's generator (seeded
    ``run.seed``). Its checkpoint is :mod:`passnav.algorithms.dagger.checkpoint`'s.

    Args:
        cfg: the run config (its ``dagger:`` section and ``run:``).
        obs_shape: the env's observation shape (C, H, W).
        folder: the run directory (each round's samples go to its ``checkpoints/dataset/``).

    Attributes:
        act: the deterministic actor of the policy, ``act(obs, generator) -> action``
            (:func:`passnav.rl.networks.policy_actor`), for collection and validation.
    """

    def __init__(self, cfg: Any, obs_shape: tuple[int, ...], folder: RunFolder) -> None:
        d = cfg.dagger
        self.cfg, self.folder = cfg, folder
        self.device = torch.device(cfg.run.device)
        check_precision(cfg.run.precision, self.device)
        self.policy = actor_critic_for(obs_shape, d.log_std_init).to(self.device)
        self.optimizer = torch.optim.Adam(actor_parameters(self.policy, d.loss == "nll"),
                                          lr=d.learning_rate)
        self.dataset = AggregateDataset(obs_shape, d.max_dataset_mb,
                                        with_bearings=d.focus_updates > 0)
        self.fit_gen = torch.Generator().manual_seed(cfg.run.seed)
        self.act = policy_actor(self.policy, self.device)

    def learn(self, round_number: int, obs: np.ndarray, labels: np.ndarray,
              bearings: np.ndarray | None = None) -> dict[str, Any]:
        """Round ``round_number`` (1-based)'s fit: its samples join the aggregate and are
        written (``round_NNNN.npz``, before the round's last.pt), then the actor is fitted on
        the aggregate, and with ``dagger.focus_updates`` fitted on longer at the aggregate's
        large-bearing states (``bearings`` (B,): each sample's, deg): up to focus_updates
        steps, at most ``epochs`` passes over those states. The metrics columns of the fit:
        ``dataset_size``, the losses, ``gradient_steps``, ``fit_s`` (and ``focus_steps``);
        the samples' bookkeeping counts as collection."""
        d = self.cfg.dagger
        self.dataset.add(obs, labels, bearings)
        save_round(self.folder.rounds, round_number, obs, labels, bearings)
        t0 = time.perf_counter()
        fit = fit_actor(self.policy, self.optimizer, self.dataset, d.epochs, d.batch_size,
                        self.fit_gen, d.loss, d.max_updates_per_round, self.device,
                        tuple(d.augment), self.cfg.run.precision)
        if d.focus_updates:
            with np.errstate(invalid="ignore"):  # NaN: no transition (past the last wall)
                focus = np.nonzero(self.dataset.bearings() >= d.focus_bearing)[0]
            steps = min(d.focus_updates, d.epochs * math.ceil(len(focus) / d.batch_size))
            extra = (fit_actor(self.policy, self.optimizer, self.dataset, d.epochs,
                               d.batch_size, self.fit_gen, d.loss, steps, self.device,
                               tuple(d.augment), self.cfg.run.precision, indices=focus)
                     if steps else {"gradient_steps": 0})
            fit["focus_steps"] = extra["gradient_steps"]
        return {"dataset_size": self.dataset.size, **fit, "fit_s": time.perf_counter() - t0}
