"""PPO's presets: its hyperparameters' (:data:`HYPERPARAMETERS`: ``paper``, Table 1 exactly,
and ``fast``) and the whole-run presets it registers with its runner (:data:`PRESETS`). Every
one pins the sphere (:data:`passnav.training.config.SPHERE`): their figures were made on it;
``--drone quadrotor`` trains any of them on the quadrotor.

* ``paper`` and ``fast``: the hyperparameter presets on fixed levels;
* ``ppo_plr`` (was ``pilot_ppo``): the earlier recipe, PPO from pixels and reward alone: PLR
  over generated 5-wall corridors, the ``fast`` PPO settings, initial action std e^-1,
  reward x 1 and 200k steps on 2 envs (docs/results.md, "A pilot for any corridor";
  experiments/plr_reward1/config.yaml). ``passnav train --curriculum plr|ladder`` uses it.
* ``finetune``: PPO from a student (``--init``; :data:`FINETUNE_PPO`).

:func:`ppo_preset` gives a preset's ``ppo:`` and ``run:`` sections; the DAgger recipes and the
off-policy ``offpolicy_shared_cnn`` pin the paper's that way, so their configs are what they
were.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from passnav.algorithms.ppo.settings import RUN_FIELDS, PPOConfig
from passnav.curriculum.config import whole_space
from passnav.training.config import SPHERE

PAPER_PRESET: dict = PPOConfig().model_dump()
#: PPO's hyperparameter presets (a :class:`PPOConfig` dump each: the ``ppo:`` section and
#: the ``run:`` fields of :data:`RUN_FIELDS`).
HYPERPARAMETERS: dict[str, dict] = {
    # Table 1 of the paper, exactly.
    "paper": PAPER_PRESET,
    # NOT the paper: a larger step and 3x fewer epochs, so an update costs a third.
    "fast": {**PAPER_PRESET, "learning_rate": 3e-4, "n_epochs": 10},
}


def ppo_preset(name: str, ppo: Mapping[str, Any] | None = None, **run: Any) -> dict[str, Any]:
    """A run preset's ``ppo:`` and ``run:`` sections from :data:`HYPERPARAMETERS`."""
    merged = {**HYPERPARAMETERS[name], **(ppo or {})}
    hyper = {k: v for k, v in merged.items() if k not in RUN_FIELDS}
    return {"ppo": hyper, "run": {**{k: merged[k] for k in RUN_FIELDS if k in merged}, **run}}


#: What ``--init`` changes in PPO by default (the ``finetune`` preset, after
#: experiments/dagger/finetune.yaml): a small action std around the student's mean, two
#: updates of critic warm-up (a DAgger student's critic never learned), and an anchor to the
#: student's mean that decays to 0 over 8 updates; 20k env steps.
FINETUNE_PPO: dict[str, Any] = {
    "log_std_init": -1.5, "critic_warmup_updates": 2, "anchor_coef": 1.0,
    "anchor_decay_updates": 8}

PRESETS: dict[str, dict[str, Any]] = {
    "paper": {**ppo_preset("paper"), "env": SPHERE},
    "fast": {**ppo_preset("fast"), "env": SPHERE},
    "ppo_plr": {**ppo_preset("fast", {"log_std_init": -1.0}, total_timesteps=200_000, n_envs=2),
                "env": {"reward": {"scale": 1.0}, **SPHERE}, "curriculum": {"kind": "plr"}},
    "finetune": {**ppo_preset("fast", FINETUNE_PPO, total_timesteps=20_000, torch_threads=1,
                              n_envs=1),
                 "eval_every_updates": 0,
                 "env": {"obs_dtype": "uint8", "reward": {"scale": 1.0}, **SPHERE},
                 "curriculum": {"kind": "random", "random": whole_space().model_dump(mode="json")}},
}
