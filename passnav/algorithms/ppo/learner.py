"""PPO as in the paper's Algorithm 1, written CleanRL-style: read it top to bottom.

One update = collect a rollout of ``n_steps`` transitions (in total, across all envs),
compute GAE advantages (eq. 6), then ``n_epochs`` passes of shuffled minibatches over the
clipped surrogate (eq. 11) plus an unclipped value MSE (the paper dropped value clipping),
total loss eq. 17: ``pg_loss - ent_coef * entropy + vf_coef * v_loss``.

Episodes end in two different ways and they are kept apart:

* ``terminated`` (collision, exit reached): the return stops, no bootstrap;
* ``truncated`` (time limit): the return is bootstrapped with V(final observation).

The vector env must use ``AutoresetMode.SAME_STEP``: the env that finished is reset inside
the same ``step`` call, and its last observation and info come back in
``infos["final_obs"]`` / ``infos["final_info"]`` (masked by ``infos["_final_obs"]``).
``make_vector_env`` builds such an env.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import gymnasium as gym
import numpy as np
import torch
from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv, VectorEnv
from torch import nn

from passnav.algorithms.ppo.settings import PPOConfig
from passnav.rl.augment import photometric
from passnav.rl.episodes import Episode, episode_stats, final_flag
from passnav.rl.networks import ActorCritic, actor_critic_for
from passnav.rl.precision import autocast, check_precision


class TrainingDiverged(RuntimeError):
    """The loss or the gradient became NaN/inf; the weights of this update are unusable."""


class Callback:
    """Called after every update; return False from ``on_update`` to stop training."""

    def on_update(self, ppo: PPO, logs: dict[str, float]) -> bool:
        return True




def clip_range_at(progress: float, start: float, end: float) -> float:
    """Eq. 16: linear decay from ``start`` (progress 0) to ``end`` (progress 1).

    ``progress`` = t / T, the fraction of the training budget already collected before
    this update. Eq. 16 as printed, ``start + (end - start) * (1 - t/T)``, would go from
    ``end`` to ``start``, contradicting the text ("decaying"); we implement the decay.
    """
    progress = min(max(progress, 0.0), 1.0)
    return start + (end - start) * progress


def compute_gae(
    rewards: torch.Tensor,
    values: torch.Tensor,
    next_values: torch.Tensor,
    terminated: torch.Tensor,
    truncated: torch.Tensor,
    gamma: float,
    gae_lambda: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Generalised advantage estimation (eq. 6) with termination and truncation apart.

    All inputs have shape (T, N) (time, env).

    Args:
        rewards: r_t.
        values: V(s_t).
        next_values: V(s_{t+1}) of the SAME episode: the value of the next observation, or,
            where the episode ended at t, of its final observation (only used if truncated).
        terminated: bool; true end of the episode, no bootstrap.
        truncated: bool; time limit, bootstrap from ``next_values``.

    Returns:
        advantages (T, N) and returns (T, N) = advantages + values.

    delta_t = r_t + gamma * (1 - terminated_t) * next_values_t - values_t
    A_t     = delta_t + gamma * lambda * (1 - (terminated_t or truncated_t)) * A_{t+1}
    """
    not_terminated = 1.0 - terminated.float()
    not_done = 1.0 - (terminated | truncated).float()
    advantages = torch.zeros_like(rewards)
    running = torch.zeros_like(rewards[0])
    for t in reversed(range(rewards.shape[0])):
        delta = rewards[t] + gamma * not_terminated[t] * next_values[t] - values[t]
        running = delta + gamma * gae_lambda * not_done[t] * running
        advantages[t] = running
    return advantages, advantages + values


def explained_variance(predicted: torch.Tensor, target: torch.Tensor) -> float:
    """1 - Var(target - predicted) / Var(target); NaN when the target is constant."""
    var = target.var()
    return float("nan") if var == 0 else float(1 - (target - predicted).var() / var)


def make_vector_env(env_fns: Sequence[Callable[[], gym.Env]]) -> VectorEnv:
    """SyncVectorEnv for one env, AsyncVectorEnv (subprocesses) for more; SAME_STEP autoreset."""
    cls = SyncVectorEnv if len(env_fns) == 1 else AsyncVectorEnv
    return cls(list(env_fns), autoreset_mode=AutoresetMode.SAME_STEP)


@dataclass
class Rollout:
    """One rollout; every tensor is (T, N, ...) with T = steps per env, N = envs."""

    obs: torch.Tensor  # (T, N, C, H, W*stack), in the env's dtype (float32, or uint8: 4x smaller)
    actions: torch.Tensor  # (T, N, 2), as sampled (before clipping to the action space)
    log_probs: torch.Tensor  # (T, N)
    values: torch.Tensor  # (T, N)
    rewards: torch.Tensor  # (T, N)
    next_values: torch.Tensor  # (T, N), see compute_gae
    terminated: torch.Tensor  # (T, N) bool
    truncated: torch.Tensor  # (T, N) bool


class RunningMeanStd:
    """Running mean and variance of a stream of batches (Chan et al.'s parallel update)."""

    def __init__(self) -> None:
        self.mean, self.var, self.count = 0.0, 1.0, 1e-4

    def update(self, x: np.ndarray) -> None:
        """Add a batch ``x`` (N,) of values."""
        b_mean, b_var, b_count = float(np.mean(x)), float(np.var(x)), x.size
        delta, total = b_mean - self.mean, self.count + b_count
        m2 = self.var * self.count + b_var * b_count + delta**2 * self.count * b_count / total
        self.mean, self.var, self.count = self.mean + delta * b_count / total, m2 / total, total

    def state(self) -> dict[str, float]:
        return {"mean": self.mean, "var": self.var, "count": self.count}

    def load_state(self, state: dict[str, float]) -> None:
        self.mean, self.var, self.count = (float(state[k]) for k in ("mean", "var", "count"))


class PPO:
    """PPO trainer on a gymnasium VectorEnv with SAME_STEP autoreset.

    Args:
        vec_env: N envs, observation (C, H, W*stack) float32 in [-1, 1] or uint8 in [0, 255]
            (kept as uint8 in the rollout; the policy maps it to [-1, 1]), 2-D Box actions.
        config: hyperparameters.
        policy: an ActorCritic; built from the observation space when None (frames are
            assumed square, so stack = W_total // H).
        device: torch device.

    ``vec_env`` is the vector env it steps (a rollout steps all N envs at once).
    State that a checkpoint restores: ``policy``, ``optimizer``, ``global_step``, ``update``.
    """

    def __init__(
        self,
        vec_env: VectorEnv,
        config: PPOConfig,
        policy: ActorCritic | None = None,
        device: str | torch.device = "cpu",
    ) -> None:
        if vec_env.metadata.get("autoreset_mode") != AutoresetMode.SAME_STEP:
            raise ValueError(
                "PPO needs a vector env with autoreset_mode=AutoresetMode.SAME_STEP "
                "(use passnav.algorithms.ppo.learner.make_vector_env)"
            )
        self.n_envs = vec_env.num_envs
        if config.n_steps % self.n_envs:
            raise ValueError(
                f"n_steps ({config.n_steps}) must be divisible by the number of envs "
                f"({self.n_envs})"
            )
        if config.torch_threads is not None:
            torch.set_num_threads(config.torch_threads)
        self.vec_env, self.config, self.device = vec_env, config, torch.device(device)
        check_precision(config.precision, self.device)
        self.steps_per_env = config.n_steps // self.n_envs
        self.obs_shape = tuple(vec_env.single_observation_space.shape)
        #: dtype of the observation tensors and the rollout's obs buffer: the env's.
        uint8 = vec_env.single_observation_space.dtype == np.uint8
        self.obs_dtype = torch.uint8 if uint8 else torch.float32
        if policy is None:
            policy = actor_critic_for(self.obs_shape, config.log_std_init,
                                      config.separate_critic)
        if tuple(policy.obs_shape) != self.obs_shape:
            raise ValueError(f"policy expects obs {policy.obs_shape}, env gives {self.obs_shape}")
        self.policy = policy.to(self.device)
        #: The ONNX Runtime forward of the rollout (``config.rollout_engine``), or None.
        self.rollout_engine = None
        if config.rollout_engine == "onnxruntime":
            if self.device.type != "cpu":
                raise ValueError("rollout_engine onnxruntime runs on the CPU; use torch on "
                                 f"{self.device}")
            from passnav.rl.onnx_rollout import OnnxRollout

            self.rollout_engine = OnnxRollout(self.policy, self.obs_dtype)
        # fused: one kernel for all parameters instead of a Python loop of ~6 ops per
        # tensor (the same update up to float rounding; ~10 ms less per Adam step here)
        self.optimizer = torch.optim.Adam(
            self.policy.parameters(), lr=config.learning_rate, eps=config.adam_eps, fused=True
        )
        space = vec_env.single_action_space
        self.action_low, self.action_high = space.low, space.high
        self.global_step = 0
        self.update = 0
        self._next_obs: torch.Tensor | None = None
        self.last_advantages: np.ndarray | None = None
        self._ep_return = np.zeros(self.n_envs)
        self._ep_length = np.zeros(self.n_envs, dtype=np.int64)
        #: The frozen initial policy of a fine-tuning run (``config.anchor_coef``), or None.
        self.anchor: ActorCritic | None = None
        #: Running statistics of the discounted return (``config.norm_return``).
        self.return_rms = RunningMeanStd()
        self._disc_return = np.zeros(self.n_envs)

    # ----------------------------------------------------------------- rollout

    def _obs_tensor(self, obs: np.ndarray) -> torch.Tensor:
        return torch.as_tensor(np.asarray(obs), dtype=self.obs_dtype, device=self.device)

    def _scale_reward(self, reward: np.ndarray, terminated: np.ndarray,
                      truncated: np.ndarray) -> np.ndarray:
        """The rewards (N,) PPO learns from: raw, or divided by the return's running std."""
        if not self.config.norm_return:
            return reward
        self._disc_return = self._disc_return * self.config.gamma + reward
        self.return_rms.update(self._disc_return)
        self._disc_return[np.logical_or(terminated, truncated)] = 0.0
        return reward / np.sqrt(self.return_rms.var + 1e-8)

    def _reset_envs(self) -> None:
        """Seed env i with seed + update * N + i: fresh starts and resumes never share seeds."""
        obs, _ = self.vec_env.reset(seed=self.config.seed + self.update * self.n_envs)
        self._next_obs = self._obs_tensor(obs)
        self._ep_return[:] = 0
        self._ep_length[:] = 0

    @torch.no_grad()
    def collect_rollout(
        self, on_step: Callable[[int], None] | None = None
    ) -> tuple[Rollout, list[Episode]]:
        """Run the policy for ``steps_per_env`` vector steps.

        Returns the rollout and one :class:`~passnav.rl.episodes.Episode` per finished
        episode.
        """
        T, N = self.steps_per_env, self.n_envs

        def zeros(*shape: int, dtype: torch.dtype = torch.float32) -> torch.Tensor:
            return torch.zeros((T, N, *shape), dtype=dtype, device=self.device)

        ro = Rollout(
            obs=zeros(*self.obs_shape, dtype=self.obs_dtype),
            actions=zeros(self.action_low.shape[0]),
            log_probs=zeros(),
            values=zeros(),
            rewards=zeros(),
            next_values=zeros(),
            terminated=zeros(dtype=torch.bool),
            truncated=zeros(dtype=torch.bool),
        )
        # the per-step scalars go to numpy arrays first, into the tensors once at the end
        rewards = np.zeros((T, N), dtype=np.float32)
        terminated_all, truncated_all = np.zeros((T, N), dtype=bool), np.zeros((T, N), dtype=bool)
        final_values = zeros()  # V(final obs) where truncated, else 0
        episodes: list[Episode] = []
        engine = self.rollout_engine
        if engine is not None:
            engine.refresh()  # the weights of the last update
        for t in range(T):
            ro.obs[t] = self._next_obs
            if engine is None:
                action, log_prob, value = self.policy.sample(self._next_obs)
            else:
                mean, value = engine.forward(self._next_obs.numpy())
                action, log_prob = self.policy.draw(mean)
            ro.actions[t], ro.log_probs[t], ro.values[t] = action, log_prob, value
            env_action = np.clip(action.cpu().numpy(), self.action_low, self.action_high)
            obs, reward, terminated, truncated, infos = self.vec_env.step(env_action)
            self._next_obs = self._obs_tensor(obs)
            rewards[t] = self._scale_reward(reward, terminated, truncated)
            terminated_all[t], truncated_all[t] = terminated, truncated
            self._ep_return += reward
            self._ep_length += 1
            final_info = infos.get("final_info", {})
            for i in np.flatnonzero(np.logical_or(terminated, truncated)):
                if truncated[i] and not terminated[i]:
                    final_obs = self._obs_tensor(infos["final_obs"][i])[None]
                    final_values[t, i] = self.policy.get_value(final_obs)[0]
                episodes.append(Episode(
                    index=len(episodes), level="", reward=float(self._ep_return[i]),
                    length=int(self._ep_length[i]),
                    success=final_flag(final_info, "is_success", i),
                    collision=final_flag(final_info, "collision", i),
                    timeout=bool(truncated[i] and not terminated[i])))
                self._ep_return[i], self._ep_length[i] = 0.0, 0
            self.global_step += N
            if on_step is not None:
                on_step(self.global_step)
        ro.rewards = torch.from_numpy(rewards).to(self.device)
        ro.terminated = torch.from_numpy(terminated_all).to(self.device)
        ro.truncated = torch.from_numpy(truncated_all).to(self.device)
        # V(s_{t+1}) is the next row's value, or the value after the last step; where the
        # episode ended at t, the next row belongs to a new episode: use V(final obs).
        bootstrap = self.policy.get_value(self._next_obs)[None]
        ro.next_values = torch.cat([ro.values[1:], bootstrap])
        ended = ro.terminated | ro.truncated
        ro.next_values = torch.where(ended, final_values, ro.next_values)
        return ro, episodes

    # ------------------------------------------------------------ optimisation

    def optimize(self, ro: Rollout, clip_range: float) -> dict[str, float]:
        """K epochs of minibatch updates on one rollout; returns mean losses and stats."""
        cfg = self.config
        advantages, returns = compute_gae(
            ro.rewards,
            ro.values,
            ro.next_values,
            ro.terminated,
            ro.truncated,
            cfg.gamma,
            cfg.gae_lambda,
        )
        self.last_advantages = advantages.detach().cpu().numpy()  # (T, N), for curricula
        b_obs = ro.obs.reshape(-1, *self.obs_shape)
        b_actions = ro.actions.reshape(-1, ro.actions.shape[-1])
        b_log_probs, b_adv = ro.log_probs.reshape(-1), advantages.reshape(-1)
        b_returns, b_values = returns.reshape(-1), ro.values.reshape(-1)
        size = b_obs.shape[0]
        sums = dict.fromkeys(
            ("policy_loss", "value_loss", "entropy", "approx_kl", "clip_fraction"), 0.0
        )
        n_minibatches = 0
        warmup = self.update < cfg.critic_warmup_updates
        anchor_weight = self._anchor_weight()
        for epoch in range(cfg.n_epochs):
            order = torch.randperm(size, device=self.device)
            for start in range(0, size, cfg.batch_size):
                idx = order[start : start + cfg.batch_size]
                if warmup:  # fine-tuning: only the critic's head learns
                    sums["value_loss"] += self._critic_step(b_obs[idx], b_returns[idx], epoch)
                    n_minibatches += 1
                    continue
                with autocast(cfg.precision, self.device):
                    _, log_prob, entropy, value = self.policy.get_action_and_value(
                        b_obs[idx], b_actions[idx]
                    )
                log_prob, entropy, value = log_prob.float(), entropy.float(), value.float()
                log_ratio = log_prob - b_log_probs[idx]
                ratio = log_ratio.exp()
                mb_adv = b_adv[idx]
                if cfg.norm_adv and len(idx) > 1:
                    mb_adv = (mb_adv - mb_adv.mean()) / (mb_adv.std() + 1e-8)
                # eq. 11, as a loss to minimise
                pg_loss = torch.max(
                    -mb_adv * ratio, -mb_adv * ratio.clamp(1 - clip_range, 1 + clip_range)
                ).mean()
                v_loss = ((value - b_returns[idx]) ** 2).mean()  # no value clipping
                entropy_mean = entropy.mean()
                loss = pg_loss - cfg.ent_coef * entropy_mean + cfg.vf_coef * v_loss  # eq. 17
                if cfg.drac_coef > 0:  # not the paper: DrAC's regulariser
                    with autocast(cfg.precision, self.device):
                        drac = self._drac_loss(b_obs[idx]).float()
                    loss = loss + cfg.drac_coef * drac
                    sums["drac_loss"] = sums.get("drac_loss", 0.0) + drac.item()
                if anchor_weight > 0:  # fine-tuning: stay near the initial policy's mean
                    with autocast(cfg.precision, self.device):
                        anchor = self._anchor_loss(b_obs[idx]).float()
                    loss = loss + anchor_weight * anchor
                    sums["anchor_loss"] = sums.get("anchor_loss", 0.0) + anchor.item()
                self._check_finite("loss", loss, epoch)
                self.optimizer.zero_grad(set_to_none=True)
                loss.backward()
                grad_norm = nn.utils.clip_grad_norm_(self.policy.parameters(), cfg.max_grad_norm)
                self._check_finite("gradient norm", grad_norm, epoch)
                self.optimizer.step()
                with torch.no_grad():
                    sums["approx_kl"] += ((ratio - 1) - log_ratio).mean().item()
                    sums["clip_fraction"] += ((ratio - 1).abs() > clip_range).float().mean().item()
                sums["policy_loss"] += pg_loss.item()
                sums["value_loss"] += v_loss.item()
                sums["entropy"] += entropy_mean.item()
                n_minibatches += 1
        stats = {key: total / n_minibatches for key, total in sums.items()}
        stats["explained_variance"] = explained_variance(b_values, b_returns)
        if self.anchor is not None:
            stats["anchor_weight"] = anchor_weight
            stats.setdefault("anchor_loss", math.nan)
        return stats

    def _anchor_weight(self) -> float:
        """anchor_coef, decayed linearly to 0 over anchor_decay_updates after the warm-up."""
        cfg = self.config
        if self.anchor is None or cfg.anchor_coef <= 0:
            return 0.0
        done = max(0, self.update - cfg.critic_warmup_updates)
        return cfg.anchor_coef * max(0.0, 1.0 - done / cfg.anchor_decay_updates)

    def _anchor_loss(self, obs: torch.Tensor) -> torch.Tensor:
        """sum((mu(s) - mu_init(s))^2) over the action dims, averaged over the minibatch."""
        with torch.no_grad():
            target = self.anchor.actor_mean(self.anchor.features(obs))
        mean = self.policy.actor_mean(self.policy.features(obs))
        return ((mean - target) ** 2).sum(-1).mean()

    def _critic_step(self, obs: torch.Tensor, returns: torch.Tensor, epoch: int) -> float:
        """One value-only step of the critic warm-up: the CNN features are detached, so
        neither the actor nor the shared trunk moves."""
        p = self.policy
        value = p.critic(p.value_features(obs).detach()).squeeze(-1)
        v_loss = ((value - returns) ** 2).mean()
        self._check_finite("value loss", v_loss, epoch)
        self.optimizer.zero_grad(set_to_none=True)
        (self.config.vf_coef * v_loss).backward()
        nn.utils.clip_grad_norm_(self.policy.parameters(), self.config.max_grad_norm)
        self.optimizer.step()
        return v_loss.item()

    def _drac_loss(self, obs: torch.Tensor) -> torch.Tensor:
        """DrAC's G_pi + G_V: KL(pi(.|s) || pi(.|aug(s))) for the shared-std Normal, i.e.
        sum((mu_aug - mu)^2) / (2 sigma^2), plus (V(aug(s)) - V(s))^2; targets detached."""
        p = self.policy
        with torch.no_grad():
            feats = p.features(obs)
            mean, value = p.actor_mean(feats), p.critic(p.value_features(obs, feats)).squeeze(-1)
        aug = photometric(obs, p.width_per_frame)
        feats_aug = p.features(aug)
        mean_aug = p.actor_mean(feats_aug)
        value_aug = p.critic(p.value_features(aug, feats_aug)).squeeze(-1)
        var = p.log_std.detach().exp() ** 2
        g_pi = ((mean_aug - mean) ** 2 / (2 * var)).sum(-1).mean()
        return g_pi + ((value_aug - value) ** 2).mean()

    def _check_finite(self, what: str, value: torch.Tensor, epoch: int) -> None:
        value = value.detach()
        if not torch.isfinite(value):
            raise TrainingDiverged(
                f"{what} became {value.item()} in update {self.update + 1} (epoch {epoch + 1}, "
                f"global step {self.global_step}); the weights of this update were discarded"
            )

    # -------------------------------------------------------------------- loop

    def n_updates(self, total_timesteps: int) -> int:
        """Number of updates a budget needs: ceil(total / n_steps)."""
        return math.ceil(total_timesteps / self.config.n_steps)

    def learn(
        self,
        total_timesteps: int | None = None,
        callback: Callback | None = None,
        progress: Callable[[int], None] | None = None,
    ) -> PPO:
        """Train until ``n_updates(total_timesteps)`` updates are done (counting any restored).

        Args:
            total_timesteps: budget; ``config.total_timesteps`` when None.
            callback: ``on_update(ppo, logs)`` after each update; False stops training.
            progress: called with the global step after every vector-env step.

        Raises:
            TrainingDiverged: the loss or gradient became non-finite.
        """
        total = total_timesteps or self.config.total_timesteps
        n_updates = self.n_updates(total)
        if self._next_obs is None:
            self._reset_envs()
        while self.update < n_updates:
            clip_range = clip_range_at(
                self.global_step / total, self.config.clip_start, self.config.clip_end
            )
            t0 = time.perf_counter()
            rollout, episodes = self.collect_rollout(progress)
            t1 = time.perf_counter()
            stats = self.optimize(rollout, clip_range)
            t2 = time.perf_counter()
            self.update += 1
            logs = {
                "update": self.update,
                "global_step": self.global_step,
                **episode_stats(episodes),
                **stats,
                "clip_range": clip_range,
                "learning_rate": self.config.learning_rate,
                "steps_per_s": self.config.n_steps / (t2 - t0),
                "rollout_s": t1 - t0,
                "optimize_s": t2 - t1,
            }
            if callback is not None and not callback.on_update(self, logs):
                break
        return self
