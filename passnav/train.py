"""Training runs: config resolution, the run directory, checkpoints, resume.

A run directory holds::

    config.yaml            the fully resolved TrainConfig
    metrics.csv            one row per PPO update (passnav.rl.ppo.LOG_KEYS + eval columns)
    checkpoints/last.pt    every ``checkpoint_every_updates`` updates (and the last one)
    checkpoints/best.pt    best periodic deterministic evaluation (success, then reward)
    checkpoints/final.pt   when the budget is done
    training_curves.png    reward, length, success and collision rate vs steps (Fig. 7)
    curriculum_state.json  the scheduler state at the last checkpoint (curriculum runs)
    level_cache/           generated training levels (curriculum runs; at most cache_size)
    tensorboard/           only when tensorboard is installed

``train(..., resume=True)`` continues from ``last.pt``: same weights, optimizer state,
global step, update index and RNG states; metrics rows written after that checkpoint are
dropped so none is duplicated. The envs restart their episodes (a simulator's mid-episode
state is not checkpointed) with fresh seeds, ``seed + update * n_envs + rank``. A curriculum
run also restores its scheduler (stage, window, PLR buffer, RNG) from the checkpoint.
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import numpy as np
import torch
import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from passnav.config import PassnavError, read_yaml
from passnav.curriculum import Scheduler
from passnav.level_feed import (
    CURRICULUM_KEYS,
    CurriculumSettings,
    CurriculumVecEnv,
    LevelCache,
    describe,
    make_scheduler,
)
from passnav.plots import plot_training_curves, read_metrics  # noqa: F401  (re-exported)
from passnav.rl.baselines import OffPolicyConfig
from passnav.rl.checkpoint import (
    CheckpointError,
    load_checkpoint,
    make_checkpoint,
    remove_stale_temp_files,
    restore,
    write_checkpoint,
)
from passnav.rl.networks import ActorCritic
from passnav.rl.ppo import (
    LOG_KEYS,
    PPO,
    PRESETS,
    Callback,
    PPOConfig,
    episode_stats,
    make_vector_env,
    seed_everything,
)

EnvFactory = Callable[[int, int], gym.Env]
"""``make_env(rank, seed) -> gymnasium.Env``; the trainer seeds envs at reset itself."""

ENV_ID = "passnav/PassageNav-v0"
EVAL_KEYS = ("eval_success_rate", "eval_collision_rate", "eval_reward_mean", "eval_length_mean")
METRICS_COLUMNS = (*LOG_KEYS, *EVAL_KEYS, *CURRICULUM_KEYS)
EVAL_SEED_OFFSET = 1_000_000  # eval episodes never share seeds with training envs


class ConfigError(PassnavError, ValueError):
    """An invalid configuration; the message is one line naming source, field and value."""


class RunExistsError(PassnavError, FileExistsError):
    """The output directory already holds a run and ``resume`` was not asked for."""


class TrainConfig(BaseModel):
    """Everything ``passnav train`` needs besides the output directory."""

    model_config = ConfigDict(extra="forbid")

    ppo: PPOConfig = Field(default_factory=PPOConfig, description="PPO hyperparameters.")
    levels: list[str] = Field(
        default_factory=lambda: ["levels/main"], description="Level dirs to train on."
    )
    n_envs: int = Field(1, ge=1, description="Parallel envs (subprocesses when > 1).")
    # Placeholder for passnav.config.EnvConfig: keyword arguments of the env.
    env: dict[str, Any] = Field(default_factory=dict, description="Env keyword arguments.")
    eval_every_updates: int = Field(
        5, ge=0, description="Deterministic evaluation every k updates (0: never)."
    )
    eval_episodes: int = Field(10, ge=1, description="Episodes per evaluation.")
    checkpoint_every_updates: int = Field(1, ge=1, description="Write last.pt every k updates.")
    algo: Literal["ppo", "sac", "td3", "ddpg"] = Field(
        "ppo", description="ppo (ours, the paper's) or an SB3 off-policy baseline; every algo "
        "uses ppo.total_timesteps as its budget and ppo.seed as its seed.")
    offpolicy: OffPolicyConfig = Field(
        default_factory=OffPolicyConfig, description="SAC/TD3/DDPG settings (algo != ppo).")
    curriculum: CurriculumSettings = Field(
        default_factory=CurriculumSettings,
        description="Training levels from a scheduler (ladder | plr | random); `levels` is then "
        "the evaluation set only.",
    )

    @field_validator("env")
    @classmethod
    def _env_is_valid(cls, value: dict[str, Any]) -> dict[str, Any]:
        from passnav.env import EnvConfig

        EnvConfig.model_validate(value)  # a typo in env: fails here, before any training
        return value

    @model_validator(mode="after")
    def _check_envs(self) -> TrainConfig:
        if self.ppo.n_steps % self.n_envs:
            raise ValueError(
                f"ppo.n_steps ({self.ppo.n_steps}) must be divisible by n_envs ({self.n_envs})"
            )
        return self


# ------------------------------------------------------------------ configuration


def _read_yaml(path: Path) -> dict[str, Any]:
    try:
        data = read_yaml(path)  # safe_load; one-line errors naming the file
    except PassnavError as exc:
        raise ConfigError(str(exc)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of settings, got {type(data).__name__}")
    return data


def _nest(overrides: Mapping[str, Any]) -> dict[str, Any]:
    """{"ppo.learning_rate": 1e-4} -> {"ppo": {"learning_rate": 1e-4}}."""
    nested: dict[str, Any] = {}
    for dotted, value in overrides.items():
        *parents, leaf = dotted.split(".")
        node = nested
        for key in parents:
            node = node.setdefault(key, {})
        node[leaf] = value
    return nested


def _merge(base: dict[str, Any], top: Mapping[str, Any]) -> dict[str, Any]:
    merged = dict(base)
    for key, value in top.items():
        if isinstance(value, Mapping) and isinstance(merged.get(key), dict):
            merged[key] = _merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def _lookup(tree: Any, loc: tuple) -> tuple[bool, Any]:
    for key in loc:
        if not isinstance(tree, Mapping) or key not in tree:
            return False, None
        tree = tree[key]
    return True, tree


def _describe(exc: ValidationError, layers: list[tuple[str, dict]]) -> str:
    """One line per pydantic error, joined: '<source>: <field> = <value>: <message>'."""
    parts = []
    for error in exc.errors():
        loc = tuple(error["loc"])
        field = ".".join(str(p) for p in loc) or "config"
        source = next(
            (name for name, layer in reversed(layers) if _lookup(layer, loc)[0]), layers[-1][0]
        )
        found, value = _lookup(_merged(layers), loc)
        shown = f" = {value!r}" if found and not isinstance(value, Mapping) else ""
        parts.append(f"{source}: {field}{shown}: {error['msg']}")
    return "; ".join(parts)


def _merged(layers: list[tuple[str, dict]]) -> dict[str, Any]:
    merged: dict[str, Any] = {}
    for _, layer in layers:
        merged = _merge(merged, layer)
    return merged


def resolve_config(
    preset: str = "paper",
    yaml_path: str | Path | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> TrainConfig:
    """Preset < YAML file < overrides (dotted keys such as ``"ppo.learning_rate"``).

    The YAML mirrors TrainConfig: ``{ppo: {...}, levels: [...], n_envs: 4, env: {...}}``.

    Raises:
        ConfigError: unknown preset, unreadable YAML, or invalid values; one line naming
            where the bad value came from, the field and the value.
    """
    if preset not in PRESETS:
        raise ConfigError(f"unknown preset {preset!r} (choose from {', '.join(PRESETS)})")
    return _resolve([(f"preset {preset!r}", {"ppo": dict(PRESETS[preset])})], yaml_path, overrides)


def resolve_resume_config(
    out_dir: str | Path,
    yaml_path: str | Path | None = None,
    overrides: Mapping[str, Any] | None = None,
) -> TrainConfig:
    """The config of ``--resume`` with options: the run's own config.yaml < YAML < overrides.

    So ``passnav train --out RUN --resume --steps 300000`` extends RUN with its own settings
    (the preset is not applied again); ``train`` then refuses any change but the step budget.
    """
    path = Path(out_dir) / "config.yaml"
    if not path.exists():
        raise CheckpointError(f"{path}: nothing to resume (no run config in {out_dir})")
    return _resolve([(str(path), _read_yaml(path))], yaml_path, overrides)


def _resolve(layers: list[tuple[str, dict]], yaml_path, overrides) -> TrainConfig:
    if yaml_path is not None:
        layers.append((str(yaml_path), _read_yaml(Path(yaml_path))))
    if overrides:
        layers.append(("command line", _nest(overrides)))
    try:
        return TrainConfig.model_validate(_merged(layers))
    except ValidationError as exc:
        raise ConfigError(_describe(exc, layers)) from None


def _resume_config(saved: TrainConfig, requested: TrainConfig | None) -> TrainConfig:
    """The run's own config; a requested one may only change ppo.total_timesteps."""
    if requested is None:
        return saved
    a, b = saved.model_dump(mode="json"), requested.model_dump(mode="json")
    a["ppo"]["total_timesteps"] = b["ppo"]["total_timesteps"]
    if a != b:
        changed = sorted(_diff(a, b))
        raise ConfigError(
            f"resume: the config differs from the run's ({', '.join(changed)}); only "
            "ppo.total_timesteps may change on resume"
        )
    return requested


def _diff(a: dict, b: dict, prefix: str = "") -> list[str]:
    keys = []
    for key in a.keys() | b.keys():
        if isinstance(a.get(key), dict) and isinstance(b.get(key), dict):
            keys += _diff(a[key], b[key], f"{prefix}{key}.")
        elif a.get(key) != b.get(key):
            keys.append(f"{prefix}{key}")
    return keys


# ---------------------------------------------------------------- envs and eval


def default_env_factory(cfg: TrainConfig) -> EnvFactory:
    """``make_env`` for the passnav env: ``gymnasium.make(ENV_ID, level=cfg.levels, **cfg.env)``."""
    return partial(_make_passnav_env, levels=list(cfg.levels), env_kwargs=dict(cfg.env))


def _make_passnav_env(rank: int, seed: int, levels: list[str], env_kwargs: dict) -> gym.Env:
    import passnav.env  # noqa: F401  (registers ENV_ID)

    return gym.make(ENV_ID, level=levels, **env_kwargs)


def evaluate(
    policy: ActorCritic | Callable[[np.ndarray], np.ndarray], env: gym.Env, episodes: int,
    seed: int, device: str = "cpu"
) -> dict[str, float]:
    """Deterministic episodes on one env, seeded ``seed`` at the first reset.

    ``policy`` is an ActorCritic (its mean action) or ``act(obs) -> action`` (e.g. an SB3
    model's deterministic ``predict``). Returns eval_success_rate, eval_collision_rate,
    eval_reward_mean, eval_length_mean.
    """
    if isinstance(policy, ActorCritic):
        net = policy

        def policy(obs: np.ndarray) -> np.ndarray:
            obs_t = torch.as_tensor(np.asarray(obs), dtype=torch.float32, device=device)[None]
            return net.act(obs_t, deterministic=True)[0].cpu().numpy()

    space = env.action_space
    results = []
    obs, _ = env.reset(seed=seed)
    for _ in range(episodes):
        total, length, done, info = 0.0, 0, False, {}
        while not done:
            action = policy(obs)
            obs, reward, terminated, truncated, info = env.step(
                np.clip(action, space.low, space.high)
            )
            total, length, done = total + float(reward), length + 1, terminated or truncated
        results.append(
            {
                "reward": total,
                "length": length,
                "success": bool(info.get("is_success", False)),
                "collision": bool(info.get("collision", False)),
            }
        )
        obs, _ = env.reset()
    stats = episode_stats(results)
    return {
        "eval_success_rate": stats["success_rate"],
        "eval_collision_rate": stats["collision_rate"],
        "eval_reward_mean": stats["ep_reward_mean"],
        "eval_length_mean": stats["ep_length_mean"],
    }


# ---------------------------------------------------------------- run directory


class MetricsCSV:
    """Append-only metrics.csv, flushed per row; on resume rows after the checkpoint go."""

    def __init__(self, path: Path, keep_up_to_update: int | None = None) -> None:
        self.path = path
        if keep_up_to_update is not None and path.exists():
            self._truncate(keep_up_to_update)
        new = not path.exists() or path.stat().st_size == 0
        self._file = path.open("a", newline="")
        self._writer = csv.DictWriter(
            self._file, METRICS_COLUMNS, restval="", extrasaction="ignore"
        )
        if new:
            self._writer.writeheader()
            self._file.flush()

    def _truncate(self, last_update: int) -> None:
        """Keep complete rows with update <= last_update (a killed run may leave more)."""
        with self.path.open(newline="") as f:
            rows = [
                row
                for row in csv.DictReader(f)
                if None not in row.values()
                and row["update"].isdigit()
                and int(row["update"]) <= last_update
            ]
        tmp = self.path.with_suffix(".csv.tmp")
        with tmp.open("w", newline="") as f:
            writer = csv.DictWriter(f, METRICS_COLUMNS, restval="", extrasaction="ignore")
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


def _tensorboard_writer(log_dir: Path):
    """A SummaryWriter when tensorboard is installed, else None."""
    try:
        import tensorboard  # noqa: F401
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        return None
    return SummaryWriter(str(log_dir))


def _progress_bar(enabled: bool):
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


def _fmt(value: float) -> str:
    return "-" if math.isnan(value) else f"{value:.2f}"


class _RunCallback(Callback):
    """After each update: evaluate (if due), log a row, write checkpoints, show progress."""

    def __init__(self, cfg, out_dir, n_updates, metrics, tb, bar, task, eval_env_fn, best,
                 feed: CurriculumVecEnv | None = None):
        self.cfg, self.ckpt_dir, self.n_updates = cfg, out_dir / "checkpoints", n_updates
        self.out_dir, self.feed = out_dir, feed
        self.metrics, self.tb, self.bar, self.task = metrics, tb, bar, task
        self.eval_env_fn, self.eval_env, self.best = eval_env_fn, None, best

    def _evaluate(self, ppo: PPO) -> dict[str, float]:
        if self.eval_env is None:
            self.eval_env = self.eval_env_fn()
        seed = self.cfg.ppo.seed + EVAL_SEED_OFFSET
        return evaluate(ppo.policy, self.eval_env, self.cfg.eval_episodes, seed, str(ppo.device))

    def on_update(self, ppo: PPO, logs: dict[str, float]) -> bool:
        last = ppo.update >= self.n_updates
        every = self.cfg.eval_every_updates
        evaluation = self._evaluate(ppo) if every and (ppo.update % every == 0 or last) else {}
        curriculum = self.feed.flush(ppo.last_advantages) if self.feed is not None else {}
        row = {**logs, **evaluation, **curriculum}
        self.metrics.append(row)
        if self.tb is not None:
            for key, value in row.items():
                self.tb.add_scalar(key, value, ppo.global_step)
        improved = bool(evaluation) and (
            self.best is None
            or (evaluation["eval_success_rate"], evaluation["eval_reward_mean"])
            > (self.best["eval_success_rate"], self.best["eval_reward_mean"])
        )
        if improved:
            self.best = {**evaluation, "update": ppo.update}
        due = ppo.update % self.cfg.checkpoint_every_updates == 0 or last
        if due or improved:
            config = self.cfg.model_dump(mode="json")
            checkpoint = make_checkpoint(ppo, config, self.extra())
            if due:
                write_checkpoint(checkpoint, self.ckpt_dir / "last.pt")
                if self.feed is not None:
                    self.feed.scheduler.save(self.out_dir / "curriculum_state.json")
            if improved:
                write_checkpoint(checkpoint, self.ckpt_dir / "best.pt")
        self.bar.update(
            self.task,
            completed=ppo.global_step,
            sps=f"{logs['steps_per_s']:.0f}",
            success=_fmt(logs["success_rate"]),
            reward=_fmt(logs["ep_reward_mean"]),
            cur=describe(self.feed.scheduler) if self.feed is not None else "",
        )
        return True

    def extra(self) -> dict[str, Any]:
        """Checkpoint extras: the best evaluation and the scheduler state."""
        extra: dict[str, Any] = {"best_eval": self.best}
        if self.feed is not None:
            extra["curriculum"] = self.feed.scheduler.state()
        return extra

    def close(self) -> None:
        if self.eval_env is not None:
            self.eval_env.close()


def _write_config(cfg: TrainConfig, out_dir: Path) -> None:
    """The fully resolved config.yaml of a run (PPO and off-policy alike)."""
    (out_dir / "config.yaml").write_text(
        yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False)
    )


def _train_offpolicy(cfg: TrainConfig, out_dir: Path, resume: bool,
                     make_env: EnvFactory | None, progress: bool) -> TrainResult:
    from passnav.train_offpolicy import train_offpolicy

    if cfg.curriculum.kind != "none":
        raise ConfigError(f"curriculum.kind = {cfg.curriculum.kind!r}: curricula drive PPO only "
                          f"(algo = {cfg.algo!r})")
    _write_config(cfg, out_dir)
    seed_everything(cfg.ppo.seed)
    return train_offpolicy(cfg, out_dir, resume, make_env or default_env_factory(cfg), progress)


def _prepare_new_run(out_dir: Path) -> None:
    if out_dir.exists() and any(out_dir.iterdir()):
        raise RunExistsError(
            f"{out_dir} already holds a run; resume it (--resume) or choose another output dir"
        )
    (out_dir / "checkpoints").mkdir(parents=True, exist_ok=True)


def train(
    cfg: TrainConfig | None,
    out_dir: str | Path,
    resume: bool = False,
    make_env: EnvFactory | None = None,
    progress: bool = True,
    device: str = "cpu",
    scheduler: Scheduler | None = None,
) -> TrainResult:
    """Train PPO into ``out_dir``; see the module docstring for the directory layout.

    Args:
        cfg: the resolved config. With ``resume`` it may be None (use the run's own
            config); if given it must equal the run's except ``ppo.total_timesteps``.
        out_dir: run directory; must be absent or empty unless ``resume``.
        resume: continue from ``out_dir/checkpoints/last.pt``.
        make_env: ``make_env(rank, seed) -> Env``; default ``default_env_factory(cfg)``.
            Rank ``n_envs`` builds the evaluation env.
        progress: show a rich progress bar.
        device: torch device.
        scheduler: your own :class:`passnav.curriculum.Scheduler` (see
            examples/custom_curriculum.py) instead of ``cfg.curriculum``'s; its ``state()``
            is checkpointed and restored on resume like a built-in one's.

    Raises:
        RunExistsError, CheckpointError, ConfigError, passnav.rl.ppo.TrainingDiverged
        (the last good checkpoint stays as it was).
    """
    out_dir = Path(out_dir)
    ckpt_dir = out_dir / "checkpoints"
    checkpoint = None
    if resume and (ckpt_dir / "last.zip").exists() and not (ckpt_dir / "last.pt").exists():
        saved = TrainConfig.model_validate(read_yaml(out_dir / "config.yaml"))
        return _train_offpolicy(_resume_config(saved, cfg), out_dir, True, make_env, progress)
    if not resume and cfg is not None and cfg.algo != "ppo":
        _prepare_new_run(out_dir)
        return _train_offpolicy(cfg, out_dir, False, make_env, progress)
    if resume:
        last = ckpt_dir / "last.pt"
        if not last.exists():
            raise CheckpointError(
                f"{last}: nothing to resume (the run stopped before its first checkpoint; "
                "delete the directory and start again)"
            )
        checkpoint = load_checkpoint(last)
        cfg = _resume_config(TrainConfig.model_validate(checkpoint["config"]), cfg)
        remove_stale_temp_files(ckpt_dir)
    elif cfg is None:
        raise ValueError("train() needs a TrainConfig unless resuming")
    else:
        _prepare_new_run(out_dir)
    _write_config(cfg, out_dir)

    make_env = make_env or default_env_factory(cfg)
    seed = cfg.ppo.seed
    seed_everything(seed)
    vec_env = make_vector_env([partial(make_env, rank, seed + rank) for rank in range(cfg.n_envs)])
    feed = None
    if cfg.curriculum.kind != "none" or scheduler is not None:
        scheduler = scheduler or make_scheduler(cfg.curriculum, seed)
        state = (checkpoint or {}).get("extra", {}).get("curriculum")
        if state is not None:
            scheduler.load_state(state)
        plr = cfg.curriculum.plr
        feed = vec_env = CurriculumVecEnv(
            vec_env, scheduler, LevelCache(out_dir / "level_cache", cfg.curriculum.cache_size),
            score=plr.score if plr is not None else "abs_gae",
        )
    metrics = tb = run_cb = None
    try:
        ppo = PPO(vec_env, cfg.ppo, device=device)
        best = None
        if checkpoint is not None:
            restore(ppo, checkpoint, ckpt_dir / "last.pt")
            best = checkpoint.get("extra", {}).get("best_eval")
        n_updates = ppo.n_updates(cfg.ppo.total_timesteps)
        metrics = MetricsCSV(
            out_dir / "metrics.csv", keep_up_to_update=ppo.update if resume else None
        )
        tb = _tensorboard_writer(out_dir / "tensorboard")
        with _progress_bar(progress) as bar:
            task = bar.add_task(
                "train",
                total=n_updates * cfg.ppo.n_steps,
                completed=ppo.global_step,
                sps="-",
                success="-",
                reward="-",
                cur=describe(feed.scheduler) if feed is not None else "",
            )
            run_cb = _RunCallback(
                cfg,
                out_dir,
                n_updates,
                metrics,
                tb,
                bar,
                task,
                partial(make_env, cfg.n_envs, seed + EVAL_SEED_OFFSET),
                best,
                feed,
            )
            ppo.learn(
                cfg.ppo.total_timesteps,
                callback=run_cb,
                progress=lambda step: bar.update(task, completed=step),
            )
        final = write_checkpoint(
            make_checkpoint(ppo, cfg.model_dump(mode="json"), run_cb.extra()),
            ckpt_dir / "final.pt",
        )
    finally:
        vec_env.close()
        for closable in (run_cb, metrics, tb):
            if closable is not None:
                closable.close()
    plot_training_curves(out_dir / "metrics.csv", out_dir / "training_curves.png")
    return TrainResult(out_dir, ppo.global_step, ppo.update, final, run_cb.best)
