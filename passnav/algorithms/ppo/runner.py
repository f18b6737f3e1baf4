"""The PPO runner: ours, the paper's Algorithm 1, on fixed levels or a curriculum.

``train_ppo`` builds the vector env (wrapped in a
:class:`~passnav.curriculum.vec_feed.CurriculumVecEnv` when a scheduler drives the levels),
restores a checkpoint on resume and runs :meth:`passnav.algorithms.ppo.learner.PPO.learn` with a callback
that hands every update to the shared :class:`~passnav.training.loop.TrainingLoop`
(evaluation, metrics, best / last / final, curves).

Resume continues from ``last.pt``: same weights, optimizer state, global step, update index
and RNG states; metrics rows written after that checkpoint are dropped so none is
duplicated. The envs restart their episodes (a simulator's mid-episode state is not
checkpointed). A curriculum run also restores its scheduler (stage, window, PLR buffer, RNG).
"""

from __future__ import annotations

from functools import partial
from pathlib import Path
from typing import Any

from passnav.algorithms.ppo.checkpoint import init_from_policy, make_checkpoint, restore
from passnav.algorithms.ppo.learner import PPO, Callback, make_vector_env
from passnav.algorithms.ppo.settings import PPOConfig
from passnav.curriculum.level_cache import LevelCache
from passnav.curriculum.schedulers import describe, make_scheduler
from passnav.curriculum.vec_feed import CurriculumVecEnv
from passnav.rl.checkpoint import load_checkpoint, write_checkpoint
from passnav.rl.formats import PASSNAV_CHECKPOINT
from passnav.rl.networks import policy_actor
from passnav.storage.run_folder import LAST
from passnav.training.env_factory import default_env_factory
from passnav.training.loop import TrainingLoop
from passnav.training.periodic_eval import eval_seed
from passnav.training.registry import RunRequest
from passnav.training.run_dir import TrainResult


class PPORunCallback(Callback):
    """After each update: evaluate (if due), hand the row to the loop, show progress."""

    def __init__(self, loop: TrainingLoop, n_updates: int, feed: CurriculumVecEnv | None):
        self.loop, self.n_updates, self.feed = loop, n_updates, feed

    def on_update(self, ppo: PPO, logs: dict[str, float]) -> bool:
        loop, last = self.loop, ppo.update >= self.n_updates
        evaluation = (loop.evaluate(policy_actor(ppo.policy, ppo.device))
                      if loop.eval_due(ppo.update, last) else {})
        curriculum = self.feed.flush(ppo.last_advantages) if self.feed is not None else {}
        due = ppo.update % loop.cfg.checkpoint_every_updates == 0 or last
        loop.end_update({**logs, **curriculum}, evaluation, last_due=due)
        loop.show(ppo.global_step, sps=f"{logs['steps_per_s']:.0f}",
                  success=logs["success_rate"], reward=logs["ep_reward_mean"],
                  cur=describe(self.feed.scheduler) if self.feed is not None else "")
        return True


def train_ppo(request: RunRequest) -> TrainResult:
    """Train PPO into ``request.out_dir`` (prepared by :func:`passnav.training.train.train`):
    ``request.make_env`` (default :func:`default_env_factory`), ``request.scheduler`` (a
    user scheduler instead of ``cfg.curriculum``'s), ``request.state`` (resume from
    ``last.pt``)."""
    cfg, folder = request.cfg, request.folder
    make_env = request.make_env or default_env_factory(cfg)
    last_pt = folder.checkpoint(LAST, PASSNAV_CHECKPOINT.suffix)
    checkpoint = load_checkpoint(last_pt) if request.state is not None else None
    seed = cfg.run.seed
    vec_env = make_vector_env([partial(make_env, rank, seed + rank)
                               for rank in range(cfg.run.n_envs)])
    feed, scheduler = None, request.scheduler
    if cfg.curriculum.kind != "none" or scheduler is not None:
        scheduler = scheduler or make_scheduler(cfg.curriculum, seed)
        state = (checkpoint or {}).get("extra", {}).get("curriculum")
        if state is not None:
            scheduler.load_state(state)
        plr = cfg.curriculum.plr
        feed = vec_env = CurriculumVecEnv(
            vec_env, scheduler, LevelCache(folder.level_cache, cfg.curriculum.cache_size),
            score=plr.score if plr is not None else "abs_gae",
        )
    try:
        ppo = PPO(vec_env, PPOConfig.from_run(cfg), device=request.device)
        if cfg.run.init is not None:
            ppo.anchor = init_from_policy(ppo, cfg.run.init, fresh=checkpoint is None)
        if checkpoint is not None:
            restore(ppo, checkpoint, last_pt)
        n_updates = ppo.n_updates(cfg.run.total_timesteps)
        config = cfg.model_dump(mode="json")

        def save(name: str, path: Path) -> None:
            extra: dict[str, Any] = {"best_eval": loop.best.best}
            if feed is not None:
                extra["curriculum"] = feed.scheduler.state()
            write_checkpoint(make_checkpoint(ppo, config, extra), path)
            if name == LAST and feed is not None:
                feed.scheduler.save(folder.curriculum_state)

        loop = TrainingLoop(
            request, save, total=n_updates * cfg.ppo.n_steps,
            eval_env=partial(make_env, cfg.run.n_envs, eval_seed(cfg)),
            label=describe(feed.scheduler) if feed is not None else "",
            state=request.state and request.state.at(ppo.update, ppo.global_step, last_pt))
        with loop:
            ppo.learn(cfg.run.total_timesteps, callback=PPORunCallback(loop, n_updates, feed),
                      progress=lambda step: loop.show(step))
            return loop.finish(ppo.update, ppo.global_step)
    finally:
        vec_env.close()
