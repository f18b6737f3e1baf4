"""Every dated conversion of what an older passnav wrote, listed in one place, oldest first
(an algorithm's own live in its subpackage, :mod:`passnav.algorithms.dagger.migrations` and
:mod:`passnav.algorithms.ppo.migrations`; the table names them too). Each says its date, what
it converts and who calls it; ``tests/test_migrations.py`` has a test of each. Nothing writes
the old layouts any more: these only read them.

========== ==================================================== ===========================
date       converts                                             applied by
========== ==================================================== ===========================
2026-12-15 ``dagger.generator`` -> ``curriculum.random``          ``moved_generator`` (the
                                                                DAgger runner's migrations,
                                                                :mod:`passnav.algorithms.
                                                                dagger.migrations`)
2026-12-15 a resumed run's ``env`` without ``drone.response``     :func:`recorded_env`
           flies the 240 Hz Euler flight                        (``resolve_resume_config``)
2026-12-17 presets ``pilot``, ``pilot_ppo`` -> ``dagger_pilot``,   :func:`renamed_preset`
           ``ppo_plr``                                          (``resolve_config``)
2026-12-17 ``ppo.seed`` / ``total_timesteps`` / ``torch_threads``   ``moved_to_run`` (a
           / ``device`` -> ``run:``                              config; the PPO runner's,
                                                                :mod:`passnav.algorithms.
                                                                ppo.migrations`),
                                                                :func:`canonical_key` (a
                                                                dotted override)
2026-12-17 metrics columns ``val_*`` -> ``eval_*``                 :func:`renamed_columns`
2026-12-17 a run without ``checkpoints/last.json``                :func:`legacy_run_state`
                                                                (``train``, through
                                                                ``RunFolder.read_run_state``)
2026-12-17 a DAgger run's single-file aggregate ``dataset.npz``  ``legacy_dataset``
                                                                (``reload_aggregate``; in
                                                                :mod:`passnav.algorithms.
                                                                dagger.migrations`)
2026-12-24 DAgger's and SAC/TD3/DDPG's ``ppo.KEY`` -> their own   ``from_ppo`` (their
           section                                              runners' migrations; in
                                                                :mod:`passnav.algorithms.
                                                                ppo.migrations`)
2026-12-24 top-level ``n_envs`` / ``init`` -> ``run:``                :func:`shared_to_run` (a
                                                                config, ``TrainConfig``),
                                                                :func:`canonical_key`
2026-12-25 a quadrotor's recorded env without                   :func:`recorded_env`
           ``drone.quadrotor.controller`` flies the 2026-12-24  (resume) and
           body (``controller: passnav-2026-12-24``: unscaled   ``check_policy_matches``
           gains, hover feed-forward)                           (eval), through
                                                                ``recorded_flight``
2026-12-25 a recorded env without ``drone.model`` (or without     ``recorded_flight``, as
           ``drone:``) flew the sphere (the quadrotor is the     above; ``DroneConfig``
           default body since); a ``drone:`` that gives the     (:func:`passnav.sim.drone.
           sphere's flat settings without ``model`` is the      drone_model`)
           sphere
========== ==================================================== ===========================

Not here: the flights themselves (the sphere's of before 2026-12-15,
``passnav.sim.bodies.sphere.LEGACY_FLIGHT``, and the quadrotor's of before 2026-12-25,
``passnav.sim.bodies.quadrotor.LEGACY_CONTROLLER``: data of the simulator, each body's
``recorded`` classmethod, which :func:`passnav.sim.drone.recorded_flight` applies and a
checkpoint's config goes through too) and ``offpolicy.share_features_extractor`` (2026-12-17, a validator of
:class:`passnav.algorithms.sb3.settings.OffPolicyConfig`, which knows the settings it implies).

Layer: ``rl`` (imports ``core``, ``sim`` and, inside functions, the ``rl`` modules whose
files it reads), so the run folder, the DAgger aggregate and the training config all use it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from passnav.core.errors import ConfigError, notice

# ---------------------------------------------------------------------- 2026-12-15


def recorded_env(data: dict) -> dict:
    """A run's recorded config with its ``env`` in the flight it trained in
    (:func:`passnav.sim.drone.recorded_flight`: a sphere's env of before 2026-12-15 flew the
    240 Hz Euler flight; 2026-12-25: a quadrotor's without ``quadrotor.controller`` flew the
    2026-12-24 body), so it resumes in it."""
    if not isinstance(data.get("env"), dict):
        return data
    from passnav.sim.drone import recorded_flight

    return {**data, "env": recorded_flight(data["env"])}


# ---------------------------------------------------------------------- 2026-12-17

#: Presets renamed for what they do (2026-12-17): the old names still load, with a notice.
PRESET_ALIASES = {"pilot": "dagger_pilot", "pilot_ppo": "ppo_plr"}


def renamed_preset(name: str | None) -> str | None:
    """A preset's name today (an old one with a notice)."""
    if name in PRESET_ALIASES:
        notice(f"preset {name!r} is now {PRESET_ALIASES[name]!r}")
        return PRESET_ALIASES[name]
    return name


#: The keys of the ``run:`` section (``passnav.training.config.RunSettings``) that lived in
#: ``ppo:`` before 2026-12-17 (:func:`passnav.algorithms.ppo.migrations.moved_to_run`).
RUN_KEYS = ("seed", "total_timesteps", "torch_threads", "device")


def into_run(data: dict, moved: dict, old: str, source: str) -> dict:
    """``data`` with ``moved`` (spelled ``old + key`` before, and no longer in ``data``)
    in ``run:``, with a notice each; a key given in both places must agree."""
    run = dict(data.get("run") or {})
    for key, value in moved.items():
        if key in run and run[key] != value:
            raise ConfigError(f"{source}: {old}{key} = {value!r} and run.{key} = "
                              f"{run[key]!r}: give it once, in run:")
        canonical_key(f"{old}{key}")  # its one-line notice
    return {**data, "run": {**run, **moved}}


def canonical_key(dotted: str) -> str:
    """Where a dotted override key lives now: ``ppo.seed`` is ``run.seed`` (2026-12-17),
    ``n_envs`` is ``run.n_envs`` (2026-12-24), with a notice."""
    section, _, leaf = dotted.partition(".")
    if (section == "ppo" and leaf in RUN_KEYS) or dotted in SHARED_RUN_KEYS:
        notice(f"{dotted} is now run.{leaf or section}")
        return f"run.{leaf or section}"
    return dotted


#: Metrics columns renamed on 2026-12-17 (a DAgger run's validation is ``eval_*``, as every
#: runner's periodic evaluation).
RENAMED_COLUMNS = {"val_success_rate": "eval_success_rate",
                   "val_collision_rate": "eval_collision_rate",
                   "val_passages_mean": "eval_passages_mean"}


def renamed_columns(row: dict | None) -> dict | None:
    """A metrics row (or a best evaluation) with the :data:`RENAMED_COLUMNS` keys also under
    their new names."""
    if row is None:
        return None
    return {**row, **{new: row[old] for old, new in RENAMED_COLUMNS.items()
                      if old in row and new not in row}}


def legacy_run_state(last: Path, update_file: Path, best_file: Path, suffix: str
                     ) -> tuple[int, int, Any]:
    """``(update, global_step, best_eval)`` of a run made before 2026-12-17, without
    ``last.json`` (the fields of :class:`passnav.storage.run_folder.RunState`, whose folder names
    the files): a ``.pt`` run's ``last`` checkpoint's counters and ``extra["best_eval"]``; an
    SB3 run's ``update_file`` (``last_update.txt``) and ``best_file`` (``best_eval.json``),
    global step 0 (the model's own count is used)."""
    import json

    if suffix == ".pt":
        from passnav.rl.checkpoint import load_checkpoint

        ckpt = load_checkpoint(last)
        return (int(ckpt["update"]), int(ckpt["global_step"]),
                ckpt.get("extra", {}).get("best_eval"))
    return (int(update_file.read_text()) if update_file.exists() else 0, 0,
            json.loads(best_file.read_text()) if best_file.exists() else None)


# ---------------------------------------------------------------------- 2026-12-24


#: The keys every algorithm shares that were top-level before 2026-12-24 and live in
#: ``run:`` now (issue 37: a run config is ``run:`` plus the chosen runner's section).
SHARED_RUN_KEYS = ("n_envs", "init")


def shared_to_run(data: Any, source: str = "config") -> Any:
    """Top-level ``n_envs`` and ``init`` (configs, run YAMLs, sweeps' base and checkpoints
    written before 2026-12-24) move to ``run:``, with a notice; a key given in both places
    must agree."""
    if not isinstance(data, dict) or not any(k in data for k in SHARED_RUN_KEYS):
        return data
    return into_run({k: v for k, v in data.items() if k not in SHARED_RUN_KEYS},
                     {k: data[k] for k in SHARED_RUN_KEYS if k in data}, "", source)
