"""Runs of the off-policy baselines (``passnav train --algo sac|td3|ddpg``).

The run directory mirrors a PPO run (see :mod:`passnav.training.run_dir`): ``config.yaml``,
``metrics.csv`` (one row per ``ppo.n_steps`` env steps, the same columns; ``policy_loss``
is SB3's actor loss and ``value_loss`` its critic loss, plus :data:`OFFPOLICY_KEYS`: SAC's
temperature, the mean Q of a replay batch, the share of actions at +-1 and TD3/DDPG's noise
std), ``training_curves.png`` (those columns too) and
``checkpoints/{last,best,final}.zip`` plus ``checkpoints/replay_buffer.pkl``,
``last_update.txt`` and ``best_eval.json`` (the best evaluation so far, written with
``last.zip``). Checkpoints are written to a temp file and renamed. ``resume`` reloads
``last.zip``, the replay buffer and the best evaluation and continues with the same step
count; metrics rows after that checkpoint are dropped.
"""

from __future__ import annotations

import json
import math
import os
import time
from functools import partial
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.rl.checkpoint import CheckpointError
from passnav.rl.episodes import Episode, episode_stats
from passnav.training.config import TrainConfig
from passnav.training.curves import plot_training_curves
from passnav.training.env_factory import EnvFactory
from passnav.training.periodic_eval import BestEvaluation, eval_seed, evaluate_during_training
from passnav.training.run_dir import METRICS_COLUMNS, MetricsCSV, TrainResult, fmt, progress_bar

#: The off-policy columns of metrics.csv, after the shared ones: ``ent_coef`` SAC's temperature
#: (mean over the row's gradient steps), ``q_mean`` the critic's mean Q(s, a) (first Q head) on
#: :data:`Q_PROBE` replay transitions at the row's end, ``action_saturation`` the share of the
#: row's executed action components at +-1, ``noise_std`` TD3/DDPG's exploration std.
#: The best periodic evaluation so far, beside ``last.zip`` (SB3's zip has no room for it).
BEST_EVAL = "best_eval.json"
OFFPOLICY_KEYS = ("ent_coef", "q_mean", "action_saturation", "noise_std")
#: What SB3's train() logs that the rows report (actor and critic loss, SAC's temperature).
TRAIN_KEYS = ("train/actor_loss", "train/critic_loss", "train/ent_coef")
#: Replay transitions the ``q_mean`` column averages over (drawn by a generator of its own, so
#: the training's random streams are untouched).
Q_PROBE = 256
#: |action| at or above this counts as saturated (the actor's tanh output, clipped to [-1, 1]).
SATURATED = 0.999


def _atomic_save(save, path: Path) -> Path:
    """``save(tmp)`` then rename onto ``path`` (SB3 writes .zip / .pkl itself)."""
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    save(tmp)
    os.replace(tmp, path)
    return path


def _vec_env(cfg, make_env):
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    fns = [partial(make_env, rank, cfg.run.seed + rank) for rank in range(cfg.n_envs)]
    if cfg.n_envs == 1:
        return DummyVecEnv(fns)
    return SubprocVecEnv(fns, start_method="spawn")


def _callback(cfg, out_dir, metrics, bar, task, eval_env_fn, best, first_update):
    from stable_baselines3.common.callbacks import BaseCallback

    ckpt = out_dir / "checkpoints"
    off = cfg.offpolicy

    class RunCallback(BaseCallback):
        """Episode stats, metrics rows, evaluation, checkpoints and the progress bar."""

        def _on_training_start(self) -> None:
            n = self.training_env.num_envs
            self.ret, self.len = np.zeros(n), np.zeros(n, dtype=int)
            self.episodes: list[Episode] = []
            self.losses: dict[str, list[float]] = {}
            self.update, self.best, self.eval_env = first_update, BestEvaluation(best), None
            self.t0, self.step0 = time.perf_counter(), self.num_timesteps
            self.last_ckpt = self.num_timesteps
            self.saturated, self.action_parts = 0, 0

        def _on_rollout_start(self) -> None:
            # SB3 records a train() call's means in its logger, and clears them when it dumps
            # (at an episode's end): read them here, right after the train() call
            logged = self.model.logger.name_to_value
            for key in TRAIN_KEYS:
                if key in logged:
                    self.losses.setdefault(key, []).append(float(logged[key]))
                    del logged[key]

        def _on_step(self) -> bool:
            actions = np.asarray(self.locals["actions"])
            self.saturated += int((np.abs(actions) >= SATURATED).sum())
            self.action_parts += actions.size
            self.ret += self.locals["rewards"]
            self.len += 1
            for i in np.flatnonzero(self.locals["dones"]):
                info = self.locals["infos"][i]
                self.episodes.append(Episode(
                    len(self.episodes), str(info.get("level", "")), float(self.ret[i]),
                    int(self.len[i]), bool(info.get("is_success", False)),
                    bool(info.get("collision", False)),
                    bool(info.get("TimeLimit.truncated", False))))
                self.ret[i], self.len[i] = 0.0, 0
            bar.update(task, completed=self.num_timesteps)
            if self.num_timesteps - self.last_ckpt >= off.checkpoint_every:
                self.save("last")
            if self.num_timesteps // cfg.ppo.n_steps > self.update:
                self.log_row()
            return True

        def train_mean(self, key: str) -> float:
            """The mean of SB3's per-train() means of ``key`` over this row (NaN: no update)."""
            values = self.losses.get(key)
            return float(np.mean(values)) if values else math.nan

        def act(self, obs, generator=None):
            return self.model.predict(obs, deterministic=True)[0]

        def save(self, name: str) -> None:
            _atomic_save(self.model.save, ckpt / f"{name}.zip")
            if name == "last":
                _atomic_save(self.model.save_replay_buffer, ckpt / "replay_buffer.pkl")
                atomic_write_bytes(ckpt / "last_update.txt", str(self.update).encode())
                atomic_write_bytes(ckpt / BEST_EVAL, json.dumps(self.best.best).encode())
                self.last_ckpt = self.num_timesteps

        def log_row(self, final: bool = False) -> None:
            # a row every ppo.n_steps env steps; the end of training logs the steps since
            # the last row too (100k = 48 rows of 2,048 + 1,696 steps), as update 49
            n = cfg.ppo.n_steps
            self.update = math.ceil(self.num_timesteps / n) if final else self.num_timesteps // n
            elapsed = time.perf_counter() - self.t0
            row = {"update": self.update, "global_step": self.num_timesteps,
                   **episode_stats(self.episodes),
                   "policy_loss": self.train_mean("train/actor_loss"),
                   "value_loss": self.train_mean("train/critic_loss"),
                   "learning_rate": off.learning_rate,
                   "ent_coef": self.train_mean("train/ent_coef"),
                   "q_mean": q_mean(self.model, self.update),
                   "action_saturation": self.saturated / max(self.action_parts, 1),
                   "noise_std": getattr(self.model.action_noise, "std", math.nan),
                   "steps_per_s": (self.num_timesteps - self.step0) / max(elapsed, 1e-9)}
            every = cfg.eval_every_updates
            if every and self.update % every == 0:
                if self.eval_env is None:
                    self.eval_env = eval_env_fn()
                ev = evaluate_during_training(self.act, self.eval_env, cfg)
                row.update(ev)
                if self.best.offer(ev, self.update):
                    self.save("best")
            metrics.append(row)
            bar.update(task, sps=f"{row['steps_per_s']:.0f}", success=fmt(row["success_rate"]),
                       reward=fmt(row["ep_reward_mean"]))
            self.episodes, self.t0, self.step0 = [], time.perf_counter(), self.num_timesteps
            self.saturated, self.action_parts, self.losses = 0, 0, {}

        def _on_training_end(self) -> None:
            if self.num_timesteps > self.update * cfg.ppo.n_steps:
                self.log_row(final=True)
            if self.eval_env is not None:
                self.eval_env.close()

    return RunCallback()


def q_mean(model, seed: int) -> float:
    """The critic's mean Q(s, a) (first head) over :data:`Q_PROBE` stored transitions, read from
    the replay arrays directly (no augmentation; numpy's and torch's global streams untouched).
    NaN while the buffer is empty."""
    import torch

    buf = model.replay_buffer
    size = buf.buffer_size if buf.full else buf.pos
    if size == 0:
        return math.nan
    idx = np.random.default_rng(seed).integers(0, size, Q_PROBE)
    obs = torch.as_tensor(buf.observations[idx, 0])
    act = torch.as_tensor(buf.actions[idx, 0])
    with torch.no_grad():
        return float(model.critic.q1_forward(obs, act).mean())


def train_offpolicy(cfg: TrainConfig, out_dir: Path, resume: bool, make_env: EnvFactory,
                    progress: bool = True) -> TrainResult:
    """Train ``cfg.algo`` (sac | td3 | ddpg) into ``out_dir``; returns a TrainResult."""
    from passnav.rl.baselines import build_model, load_model, set_preact_penalty

    ckpt = out_dir / "checkpoints"
    env = _vec_env(cfg, make_env)
    metrics = None
    try:
        first_update, best = 0, None
        if resume:
            last = ckpt / "last.zip"
            if not last.exists():
                raise CheckpointError(f"{last}: nothing to resume (no checkpoint yet; delete the "
                                      "directory and start again)")
            model = load_model(cfg.algo, last, env=env, device=cfg.run.device)
            model.load_replay_buffer(ckpt / "replay_buffer.pkl")
            first_update = int((ckpt / "last_update.txt").read_text())
            if (ckpt / BEST_EVAL).exists():  # runs before 2026-12-17 kept no best on resume
                best = json.loads((ckpt / BEST_EVAL).read_text())
        else:
            frame_width = env.observation_space.shape[-1] // cfg.env.frame_stack
            model = build_model(cfg.algo, env, cfg.offpolicy, cfg.run.seed, frame_width,
                                device=cfg.run.device)
        set_preact_penalty(model, cfg.offpolicy)
        metrics = MetricsCSV(out_dir / "metrics.csv",
                             keep_up_to_update=first_update if resume else None,
                             columns=(*METRICS_COLUMNS, *OFFPOLICY_KEYS))
        total = cfg.run.total_timesteps
        with progress_bar(progress) as bar:
            task = bar.add_task("train", total=total, completed=model.num_timesteps, sps="-",
                                success="-", reward="-", cur=cfg.algo)
            cb = _callback(cfg, out_dir, metrics, bar, task,
                           partial(make_env, cfg.n_envs, eval_seed(cfg)),
                           best, first_update)
            model.learn(total - model.num_timesteps, callback=cb, reset_num_timesteps=not resume)
        cb.save("last")
        final = _atomic_save(model.save, ckpt / "final.zip")
    finally:
        env.close()
        if metrics is not None:
            metrics.close()
    plot_training_curves(out_dir / "metrics.csv", out_dir / "training_curves.png")
    return TrainResult(out_dir, model.num_timesteps, cb.update, final, cb.best.best)
