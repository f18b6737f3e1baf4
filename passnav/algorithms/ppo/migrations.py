"""The PPO section's dated conversions of what an older passnav wrote (the dates and what
each converts: the table of :mod:`passnav.rl.migrations`, which lists every one;
``tests/test_migrations.py`` tests each). :func:`moved_to_run` is the PPO runner's config
migration (:attr:`passnav.training.registry.Runner.migrations`); :func:`from_ppo` builds the
migration of a runner that read ``ppo:`` keys before it had its own section (DAgger's, SAC's,
TD3's and DDPG's)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from passnav.algorithms.ppo.settings import PPOHyperparameters
from passnav.core.errors import notice
from passnav.rl.migrations import RUN_KEYS, into_run

# ---------------------------------------------------------------------- 2026-12-17


def moved_to_run(data: Any, source: str = "config") -> Any:
    """``ppo.seed``, ``ppo.total_timesteps``, ``ppo.torch_threads`` and ``ppo.device``
    (configs written before 2026-12-17) move to ``run:``, with a notice; a key given in both
    places must agree."""
    if not isinstance(data, dict) or not isinstance(data.get("ppo"), dict):
        return data
    moved = {k: data["ppo"][k] for k in RUN_KEYS if k in data["ppo"]}
    if not moved:
        return data
    return into_run({**data, "ppo": {k: v for k, v in data["ppo"].items()
                                     if k not in RUN_KEYS}}, moved, "ppo.", source)


# ---------------------------------------------------------------------- 2026-12-24


def from_ppo(algo: str, section: str, **keys: str) -> Callable[[Any, str], Any]:
    """A dated conversion for the runner ``algo``, which read ``ppo.KEY`` before 2026-12-24
    and reads ``section.keys[KEY]`` now: a config of ``algo`` that gives the old key and not
    the new one takes the old key's value (with a notice unless it is PPO's default, which
    is the new key's default too), so it trains as it did."""

    def migrate(data: Any, source: str = "config") -> Any:
        if not isinstance(data, dict) or data.get("algo") != algo \
                or not isinstance(data.get("ppo"), dict) \
                or not isinstance(data.get(section) or {}, dict):
            return data
        own = dict(data.get(section) or {})
        for old, new in keys.items():
            value = data["ppo"].get(old, PPOHyperparameters.model_fields[old].default)
            if new not in own and value != PPOHyperparameters.model_fields[old].default:
                own[new] = value
                notice(f"{source}: {algo} read ppo.{old} before 2026-12-24; it is "
                       f"{section}.{new} now ({value!r})")
        return {**data, section: own} if own != (data.get(section) or {}) else data

    return migrate
