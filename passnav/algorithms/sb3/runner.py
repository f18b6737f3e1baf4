"""Runs of the off-policy baselines (``passnav train --algo sac|td3|ddpg``).

The run directory mirrors a PPO run (see :mod:`passnav.storage.run_folder`): ``config.yaml``,
``metrics.csv`` (one row per ``offpolicy.steps_per_row`` env steps, the same columns;
``policy_loss`` is SB3's actor loss and ``value_loss`` its critic loss, ``entropy`` SAC's
policy entropy on replay states (:func:`policy_entropy`; empty for TD3/DDPG, whose actors
are deterministic), plus :data:`OFFPOLICY_KEYS`: SAC's temperature, the mean Q of a replay
batch, the share of actions at +-1 and TD3/DDPG's noise std), ``training_curves.png`` (those
columns too) and
``checkpoints/{last,best,final}.zip`` plus ``checkpoints/replay_buffer.pkl`` and the shared
loop's ``last.json`` (:mod:`passnav.training.loop`). Checkpoints are written to a temp file
and renamed. ``resume`` reloads ``last.zip``, the replay buffer and the run state and
continues with the same step count; metrics rows after that checkpoint are dropped.
"""

from __future__ import annotations

import math
import os
import time
from functools import partial
from pathlib import Path

import numpy as np

from passnav.rl.episodes import Episode, episode_stats
from passnav.rl.formats import SB3_CHECKPOINT, load_sb3_model
from passnav.storage.run_folder import LAST
from passnav.training.env_factory import default_env_factory
from passnav.training.loop import TrainingLoop
from passnav.training.periodic_eval import eval_seed
from passnav.training.registry import RunRequest
from passnav.training.run_dir import METRICS_COLUMNS, TrainResult

#: The off-policy columns of metrics.csv, after the shared ones: ``ent_coef`` SAC's temperature
#: (mean over the row's gradient steps), ``q_mean`` the critic's mean Q(s, a) (first Q head) on
#: :data:`Q_PROBE` replay transitions at the row's end, ``action_saturation`` the share of the
#: row's executed action components at +-1, ``noise_std`` TD3/DDPG's exploration std.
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

    fns = [partial(make_env, rank, cfg.run.seed + rank) for rank in range(cfg.run.n_envs)]
    if cfg.run.n_envs == 1:
        return DummyVecEnv(fns)
    return SubprocVecEnv(fns, start_method="spawn")


def _callback(loop: TrainingLoop, first_update: int):
    from stable_baselines3.common.callbacks import BaseCallback

    cfg = loop.cfg
    off = cfg.offpolicy

    class RunCallback(BaseCallback):
        """Episode stats and the rows, evaluations and checkpoints of the shared loop."""

        def _on_training_start(self) -> None:
            n = self.training_env.num_envs
            self.ret, self.len = np.zeros(n), np.zeros(n, dtype=int)
            self.episodes: list[Episode] = []
            self.losses: dict[str, list[float]] = {}
            self.update = first_update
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
            loop.show(self.num_timesteps)
            if self.num_timesteps - self.last_ckpt >= off.checkpoint_every:
                loop.save_last(self.update, self.num_timesteps)
                self.last_ckpt = self.num_timesteps
            if self.num_timesteps // off.steps_per_row > self.update:
                self.log_row()
            return True

        def train_mean(self, key: str) -> float:
            """The mean of SB3's per-train() means of ``key`` over this row (NaN: no update)."""
            values = self.losses.get(key)
            return float(np.mean(values)) if values else math.nan

        def act(self, obs, generator=None):
            return self.model.predict(obs, deterministic=True)[0]

        def log_row(self, final: bool = False) -> None:
            # a row every steps_per_row env steps; the end of training logs the steps since
            # the last row too (100k = 48 rows of 2,048 + 1,696 steps), as update 49
            n = off.steps_per_row
            self.update = math.ceil(self.num_timesteps / n) if final else self.num_timesteps // n
            elapsed = time.perf_counter() - self.t0
            row = {"update": self.update, "global_step": self.num_timesteps,
                   **episode_stats(self.episodes),
                   "policy_loss": self.train_mean("train/actor_loss"),
                   "value_loss": self.train_mean("train/critic_loss"),
                   "learning_rate": off.learning_rate,
                   "entropy": policy_entropy(self.model, self.update),
                   "ent_coef": self.train_mean("train/ent_coef"),
                   "q_mean": q_mean(self.model, self.update),
                   "action_saturation": self.saturated / max(self.action_parts, 1),
                   "noise_std": getattr(self.model.action_noise, "std", math.nan),
                   "steps_per_s": (self.num_timesteps - self.step0) / max(elapsed, 1e-9)}
            evaluation = loop.evaluate(self.act) if loop.eval_due(self.update, final) else {}
            loop.end_update(row, evaluation)
            loop.show(sps=f"{row['steps_per_s']:.0f}", success=row["success_rate"],
                      reward=row["ep_reward_mean"])
            self.episodes, self.t0, self.step0 = [], time.perf_counter(), self.num_timesteps
            self.saturated, self.action_parts, self.losses = 0, 0, {}

        def _on_training_end(self) -> None:
            if self.num_timesteps > self.update * off.steps_per_row:
                self.log_row(final=True)

    return RunCallback()


def q_mean(model, seed: int) -> float:
    """The critic's mean Q(s, a) (first head) over :data:`Q_PROBE` stored transitions, read from
    the replay arrays directly (no augmentation; numpy's and torch's global streams untouched).
    NaN while the buffer is empty."""
    import torch

    probe = _probe(model, seed)
    if probe is None:
        return math.nan
    with torch.no_grad():
        return float(model.critic.q1_forward(*probe).mean())


def _probe(model, seed: int):
    """:data:`Q_PROBE` stored (obs, action) pairs as tensors, drawn by a generator of its own
    from the replay arrays (no augmentation); None while the buffer is empty."""
    import torch

    buf = model.replay_buffer
    size = buf.buffer_size if buf.full else buf.pos
    if size == 0:
        return None
    idx = np.random.default_rng(seed).integers(0, size, Q_PROBE)
    return torch.as_tensor(buf.observations[idx, 0]), torch.as_tensor(buf.actions[idx, 0])


def policy_entropy(model, seed: int) -> float:
    """SAC's policy entropy, estimated as minus the mean log-probability (tanh-squashed, as
    SAC's loss uses it) of one action sampled per state for :data:`Q_PROBE` replay states (the
    ``q_mean`` probe's). Sampled under a forked torch RNG seeded by ``seed``, so the training's
    random streams are untouched. NaN for TD3/DDPG (deterministic actors) and an empty buffer."""
    import torch

    actor = getattr(model, "actor", None)
    probe = _probe(model, seed)
    if probe is None or not hasattr(actor, "action_log_prob"):
        return math.nan
    with torch.no_grad(), torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        _, log_prob = actor.action_log_prob(probe[0].to(model.device))
    return float(-log_prob.mean())


def train_offpolicy(request: RunRequest) -> TrainResult:
    """Train ``cfg.algo`` (sac | td3 | ddpg) into ``request.out_dir``; ``request.state``:
    resume from ``last.zip`` and its replay buffer."""
    from passnav.algorithms.sb3.learner import build_model, set_preact_penalty

    cfg, folder = request.cfg, request.folder
    last = folder.checkpoint(LAST, SB3_CHECKPOINT.suffix)
    make_env = request.make_env or default_env_factory(cfg)
    env = _vec_env(cfg, make_env)
    try:
        state = None
        if request.state is not None:
            model = load_sb3_model(cfg.algo, last, env=env, device=cfg.run.device)
            model.load_replay_buffer(folder.replay_buffer)
            state = request.state.at(request.state.update, model.num_timesteps, last)
        else:
            frame_width = env.observation_space.shape[-1] // cfg.env.frame_stack
            model = build_model(cfg.algo, env, cfg.offpolicy, cfg.run.seed, frame_width,
                                device=cfg.run.device)
        set_preact_penalty(model, cfg.offpolicy)

        def save(name: str, path: Path) -> None:
            _atomic_save(model.save, path)
            if name == LAST:
                _atomic_save(model.save_replay_buffer, folder.replay_buffer)

        loop = TrainingLoop(request, save, columns=(*METRICS_COLUMNS, *OFFPOLICY_KEYS),
                            total=cfg.run.total_timesteps, suffix=SB3_CHECKPOINT.suffix,
                            eval_env=partial(make_env, cfg.run.n_envs, eval_seed(cfg)),
                            label=cfg.algo, state=state)
        with loop:
            cb = _callback(loop, state.update if state is not None else 0)
            model.learn(cfg.run.total_timesteps - model.num_timesteps, callback=cb,
                        reset_num_timesteps=state is None)
            return loop.finish(cb.update, model.num_timesteps)
    finally:
        env.close()
