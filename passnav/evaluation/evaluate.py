"""Evaluate a policy the way the paper does: sets of episodes, mean ± std across sets.

Episode ``k`` (0-based over all sets) is reset with seed ``seed + k``; that seed alone picks
its level (from the env's ``np_random``) and start, so the numbers do not depend on how the
episodes are spread over worker processes. Actions are the policy mean by default; with
``stochastic=True`` they are sampled from a torch generator seeded per episode.
"""

from __future__ import annotations

import csv
import io
import json
import os
from collections import Counter
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from functools import partial
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from passnav.core.errors import PassnavError
from passnav.core.files import atomic_write_bytes, report_path
from passnav.core.models import merge_nested
from passnav.evaluation.policies import (
    PolicySpec,
    episode_generator,
    load_actor,
    teacher_actor,
)
from passnav.levels.model import discover_levels
from passnav.rl.episodes import Episode, episode_stats, evaluate_policy
from passnav.sim.drone import DroneConfig, body_settings_keys, recorded_flight, with_model
from passnav.sim.drone import drone_model as model_of

#: Fewer episodes than this per worker process run in the calling process instead.
MIN_EPISODES_PER_WORKER = 25
#: The per-set figures, as in the paper's tables (timeout: truncated by the time limit).
METRICS = ("length", "reward", "success", "collision", "timeout")


def run_episodes(spec: PolicySpec, levels: list[str], env_kwargs: dict, indices: Sequence[int],
                 seed: int, stochastic: bool, record_actions: bool = False) -> list[Episode]:
    """Run the episodes ``indices`` in this process (one env, one policy)."""
    from passnav.envs.passage_nav import PassageNavEnv

    env = PassageNavEnv(level=levels, **env_kwargs)
    act = teacher_actor(spec, env) if spec.scripted == "teacher" else load_actor(spec)
    try:
        return evaluate_policy(act, env, indices, seed,
                               partial(episode_generator, spec, stochastic=stochastic),
                               record_actions)
    finally:
        env.close()


def _chunks(n: int, parts: int) -> list[range]:
    """Split 0..n-1 into ``parts`` contiguous, near-equal ranges (SB3-style even split)."""
    parts = max(1, min(parts, n))
    bounds = [round(i * n / parts) for i in range(parts + 1)]
    return [range(bounds[i], bounds[i + 1]) for i in range(parts)]


def evaluate_episodes(spec: PolicySpec, levels: list[str], env_kwargs: dict, n_episodes: int,
                      seed: int = 0, stochastic: bool = False, workers: int = 1,
                      record_actions: bool = False,
                      progress: Callable[[int], None] | None = None) -> list[Episode]:
    """Run ``n_episodes`` episodes spread over ``workers`` processes; ordered by index.

    A worker process costs seconds to start (it imports torch and pybullet), so at most one
    worker per :data:`MIN_EPISODES_PER_WORKER` episodes is used, and fewer run in this
    process. The results do not depend on it: episode k is seeded ``seed + k`` wherever it runs.
    """
    if n_episodes < 1:
        raise PassnavError(f"episodes must be at least 1, got {n_episodes}")
    workers = min(workers, max(1, n_episodes // MIN_EPISODES_PER_WORKER))
    if workers <= 1:
        chunks = _chunks(n_episodes, max(1, n_episodes // 25))
        episodes: list[Episode] = []
        for c in chunks:
            episodes += run_episodes(spec, levels, env_kwargs, c, seed, stochastic,
                                     record_actions)
            if progress:
                progress(len(c))
        return episodes
    chunks = _chunks(n_episodes, workers * 4)
    episodes = []
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        futures = [pool.submit(run_episodes, spec, levels, env_kwargs, c, seed, stochastic,
                               record_actions) for c in chunks]
        for fut, c in zip(futures, chunks):
            episodes += fut.result()
            if progress:
                progress(len(c))
    return sorted(episodes, key=lambda e: e.index)


#: The per-set figure of each :data:`METRICS` name in :func:`passnav.rl.episodes.episode_stats`.
STAT_OF_METRIC = {"length": "ep_length_mean", "reward": "ep_reward_mean",
                  "success": "success_rate", "collision": "collision_rate",
                  "timeout": "timeout_rate"}


def set_metrics(episodes: list[Episode]) -> dict[str, float]:
    """Average length and reward, success, collision and timeout rates of one set."""
    stats = episode_stats(episodes)
    return {name: stats[key] for name, key in STAT_OF_METRIC.items()}


def summarize(episodes: list[Episode], sets: int) -> dict[str, Any]:
    """Split episodes into ``sets`` equal consecutive sets; mean and std (ddof 0) across them."""
    per = len(episodes) // sets
    rows = [set_metrics(episodes[i * per:(i + 1) * per]) for i in range(sets)]
    out: dict[str, Any] = {"sets": sets, "episodes_per_set": per, "per_set": rows}
    for key in METRICS:
        vals = np.array([r[key] for r in rows])
        out[key] = {"mean": float(vals.mean()), "std": float(vals.std())}
    return out


@dataclass
class EvalRequest:
    """One evaluation: a policy on one level directory or set."""

    spec: PolicySpec
    levels: str
    sets: int = 10
    episodes: int = 100
    seed: int = 0
    stochastic: bool = False
    workers: int = field(default_factory=lambda: os.cpu_count() or 1)
    # PassageNavEnv kwargs; for a checkpoint they go on top of the env it was trained with
    env: dict = field(default_factory=dict)
    record_actions: bool = False


def evaluate(req: EvalRequest, progress: Callable[[int], None] | None = None
             ) -> tuple[dict[str, Any], list[Episode]]:
    """Evaluate ``req``; returns the summary (mean ± std across sets) and the episodes."""
    discover_levels(req.levels)  # clear error for a missing or empty directory first
    # a checkpoint flies the env it was trained in (reward scale, stack, ...) unless req.env
    # says otherwise, as `passnav eval` does
    env = check_policy_matches(req.spec.checkpoint, req.env) if req.spec.checkpoint else req.env
    for member in req.spec.members:  # an ensemble flies the first pilot's env: one stack
        check_policy_matches(member, {"frame_stack": env["frame_stack"]})
    episodes = evaluate_episodes(req.spec, [req.levels], env, req.sets * req.episodes,
                                 req.seed, req.stochastic, req.workers, req.record_actions,
                                 progress)
    summary = summarize(episodes, req.sets)
    passed = np.bincount([e.passages for e in episodes], minlength=1)
    summary["passages_passed_histogram"] = passed.tolist()  # episodes ending after k passages
    summary["per_level"] = per_level_summary(episodes)
    summary["by_difficulty"] = difficulty_of(episodes, req.levels)
    summary.update(levels=req.levels, seed=req.seed, stochastic=req.stochastic,
                   policy=req.spec.label())
    return summary, episodes


def difficulty_of(episodes: list[Episode], levels: str | Path) -> dict[str, list[dict[str, Any]]]:
    """Success by difficulty (:mod:`passnav.evaluation.difficulty`) of episodes flown on the
    level directory or set ``levels`` (an episode names its level; each name is found here)."""
    from passnav.evaluation.difficulty import success_by_difficulty
    from passnav.levels.model import load_level

    dirs = {load_level(d, check_files=False).name: d for d in discover_levels(levels)}
    return success_by_difficulty([(str(dirs[e.level]), e.success) for e in episodes])


def per_level_summary(episodes: list[Episode]) -> dict[str, dict[str, Any]]:
    """Per corridor (by directory name): episodes, success rate, and how many passages the
    failed episodes had passed (``{"k": count}``: k = it crashed or timed out at wall k+1)."""
    by_level: dict[str, list[Episode]] = {}
    for e in episodes:
        by_level.setdefault(Path(e.level).name, []).append(e)
    out = {}
    for name in sorted(by_level):
        group = by_level[name]
        fails = Counter(e.passages for e in group if not e.success)
        out[name] = {"episodes": len(group),
                     "success": sum(e.success for e in group) / len(group),
                     "failed_after_passages": {str(k): n for k, n in sorted(fails.items())}}
    return out


def fmt(stat: dict[str, float], digits: int = 3) -> str:
    return f"{stat['mean']:.{digits}f} ± {stat['std']:.{digits}f}"


def write_reports(summaries: list[dict[str, Any]], out: str | Path, meta: dict) -> list[Path]:
    """Write ``out.json`` (everything) and ``out.csv`` (one row per level dir), atomically."""
    out = Path(out)
    data = {"meta": meta, "results": summaries}
    json_path, csv_path = report_path(out, ".json"), report_path(out, ".csv")
    atomic_write_bytes(json_path, json.dumps(data, indent=2).encode())

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["levels", "sets", "episodes_per_set"]
               + [f"{k}_{s}" for k in METRICS for s in ("mean", "std")])
    for s in summaries:
        w.writerow([s["levels"], s["sets"], s["episodes_per_set"]]
                   + [f"{s[k][m]:.4f}" for k in METRICS for m in ("mean", "std")])
    atomic_write_bytes(csv_path, buf.getvalue().encode())
    return [json_path, csv_path]


#: The physics an evaluation flies: the policy's training env, or today's default flight.
FLIGHTS = ("trained", "current")


def disturbance_overrides(wind: float, tilt: float, gust: float = 0.0) -> dict:
    """Env overrides for wind gusts (``gust``: peak air speed, m/s; ``wind``: the legacy
    push, peak acceleration, m/s^2) and camera tilt (rad per m/s^2); empty when all are 0.
    A negative value, or both winds, is a :class:`PassnavError`."""
    for name, value in (("--wind", wind), ("--tilt", tilt), ("--gust", gust)):
        if value < 0:
            raise PassnavError(f"{name} must be >= 0, got {value}")
    if wind and gust:
        raise PassnavError(f"--gust {gust:g} and --wind {wind:g}: two wind models (air speed "
                           "in m/s, the legacy push in m/s^2); give one")
    # one wind model replaces the other the policy's env may have had
    gusts = ({"wind_accel": wind, "gust_speed": 0.0} if wind else
             {"gust_speed": gust, "wind_accel": 0.0} if gust else {})
    roll = {"camera_tilt_gain": tilt} if tilt else {}
    return {"disturbances": {**gusts, **roll}} if wind or tilt or gust else {}


def drone_override(drone: str | None) -> dict:
    """The env override of ``--drone`` (None: the body the policy trained on); the choices
    are the registered bodies (:func:`passnav.sim.bodies.body_names`)."""
    from passnav.sim.bodies import body_class

    if drone is None:
        return {}
    try:
        body_class(drone)
    except ValueError as err:
        raise PassnavError(f"--drone: {err}") from None
    return {"drone": {"model": drone}}


def env_overrides(noise: float = 0.0, wind: float = 0.0, tilt: float = 0.0,
                  max_steps: str | None = None, flight: str = "trained",
                  drone: str | None = None, speed: float | None = None,
                  gust: float = 0.0) -> dict:
    """The env overrides of an evaluation's options (``passnav eval``), on top of the env the
    policy trained in: image-noise strength in [0, 1], wind (``gust`` m/s, or the legacy
    push ``wind`` m/s^2) and tilt, an episode step limit
    (``N``, ``"auto"`` from each corridor's length, None: the training env's), the flight
    (:data:`FLIGHTS`: ``current`` is today's 40 Hz exact-gain physics of the sphere), the
    body (``drone``: None flies the policy's own) and the speed scale K (``speed``: None
    flies the policy's own). Bad values are a one-line :class:`PassnavError` naming the
    option."""
    from passnav.sim.bodies import body_class
    from passnav.sim.bodies.sphere import SphereSettings

    if not 0.0 <= noise <= 1.0:
        raise PassnavError(f"--noise must be within [0, 1], got {noise}")
    out: dict = {"noise": {"strength": noise}} if noise else {}
    out.update(disturbance_overrides(wind, tilt, gust))
    if max_steps is not None:
        if max_steps != "auto" and not (str(max_steps).isdigit() and int(max_steps) > 0):
            raise PassnavError(f"--max-steps: expected a positive number or auto, got {max_steps!r}")
        out["max_steps"] = None if max_steps == "auto" else int(max_steps)
    if flight not in FLIGHTS:
        raise PassnavError(f"--flight: expected trained or current, got {flight!r}")
    if flight == "current":  # the sphere's flight today (a body without them drops them)
        now = SphereSettings()
        out["drone"] = {"physics_hz": now.physics_hz, "response": now.response}
    if drone is not None:
        out = merge_nested(out, drone_override(drone))
        if tilt and not body_class(drone).tilt_stand_in:
            raise PassnavError(f"--tilt: the {drone}'s camera is fixed to its body, which "
                               "tilts itself; --tilt is the sphere's stand-in for that")
    return merge_nested(out, speed_override(speed))


def speed_override(speed: float | None) -> dict:
    """The env override of ``--speed K`` (None: the policy's own K)."""
    if speed is None:
        return {}
    if not 0 < speed <= 8:
        raise PassnavError(f"--speed: expected a speed scale K in (0, 8], got {speed:g}")
    return {"drone": {"speed_scale": float(speed)}}


def speed_scale(env: dict) -> float:
    """The speed scale K an env config (a dict) flies: ``drone.speed_scale``, 1 if absent."""
    return float((env.get("drone") or {}).get("speed_scale", 1.0))


def drone_model(env: dict) -> str:
    """The body an env config (a dict) flies: ``drone.model``; if absent, the body whose own
    settings ``drone:`` gives (a sphere's config recorded before 2026-12-25 never named its
    model), else the default body (:func:`passnav.sim.drone.drone_model`)."""
    return str(model_of(env.get("drone") or {}))


def fly_on(trained: dict, env_kwargs: dict) -> tuple[dict, dict]:
    """(trained, env_kwargs) made to agree on the body: when ``env_kwargs`` names another
    ``drone.model`` than the recorded env ``trained``, the recorded drone keeps only its
    speeds and action period (:func:`passnav.sim.drone.with_model`); another body's own
    settings in ``env_kwargs`` (the sphere's of ``--flight current``) are dropped."""
    from passnav.sim.bodies import body_class

    model = str((env_kwargs.get("drone") or {}).get("model", drone_model(trained)))
    if model != drone_model(trained):
        trained = with_model(trained, model)
    if "drone" in env_kwargs:
        other = body_settings_keys() - body_class(model).own_keys()
        drone = {k: v for k, v in env_kwargs["drone"].items() if k not in other}
        env_kwargs = {**env_kwargs, "drone": drone}
    return trained, env_kwargs


def recorded_env(checkpoint: str) -> tuple[dict, int]:
    """The env config a checkpoint (``.pt`` or an SB3 ``.zip``) recorded, as a dict in the
    flight it was trained in (:func:`passnav.sim.drone.recorded_flight`: its body named, its
    dated migrations applied; a sphere pilot of before 2026-12-15 flew the 240 Hz Euler
    flight), and the frame stack its network was built for."""
    from passnav.rl.formats import checkpoint_format

    config, stack = checkpoint_format(checkpoint).recorded(str(checkpoint))
    return recorded_flight(dict(config.get("env", {}))), stack


def body_note(checkpoint: str | None, env: dict) -> dict[str, Any]:
    """Which body an evaluation flies (``model``), which one the policy trained on
    (``trained``; None for the teacher) and a note for the table: empty for a pilot on its
    own body when that is the default one, else e.g. "quadrotor (trained on the sphere:
    zero-shot)" or "sphere", with the speed
    scale where it is not 1 (``speeds``: the keys a report's meta records then)."""
    model, k = drone_model(env), speed_scale(env)
    try:  # the body as flown (a quadrotor says which model of it)
        flown = DroneConfig.model_validate(env.get("drone") or {})
        name = flown.body.label(flown.settings)
    except ValueError:
        name = model
    recorded = None if checkpoint is None else recorded_env(checkpoint)[0]
    trained = None if recorded is None else drone_model(recorded)
    trained_k = None if recorded is None else speed_scale(recorded)
    if trained is not None and trained != model:
        note = f"{name} (trained on the {trained}: zero-shot)"
    else:  # the body is named unless it is the default one
        note = "" if name == DroneConfig().model else name
    if k != 1.0 or (trained_k is not None and trained_k != k):
        pace = f"speed x{k:g}" + (f" (trained at x{trained_k:g}: zero-shot)"
                                  if trained_k is not None and trained_k != k else "")
        note = f"{note} · {pace}" if note else pace
    # ``speeds``: a report's speed-scale keys, only where a K is not 1 (older reports stay)
    speeds = ({"speed_scale": k, "trained_speed_scale": trained_k}
              if k != 1.0 or (trained_k or 1.0) != 1.0 else {})
    return {"model": model, "trained": trained, "note": note, "speeds": speeds, "label": name}


def check_policy_matches(checkpoint: str, env_kwargs: dict) -> dict:
    """The env kwargs a checkpoint was trained with, merged with ``env_kwargs``; refuses a
    stack size the network was not built for. ``env_kwargs`` naming another ``drone.model``
    flies the policy on that body (:func:`fly_on`). A checkpoint whose config predates the drone's
    ``response`` field flies :data:`passnav.sim.drone.LEGACY_FLIGHT` (240 Hz, Euler gain),
    the flight it was trained in."""
    trained, stack = recorded_env(checkpoint)
    trained, env_kwargs = fly_on(trained, env_kwargs)  # --drone: another body
    merged = merge_nested(trained, env_kwargs)  # e.g. noise.strength keeps the other noise fields
    want = merged.get("frame_stack", 3)
    if want != stack:
        raise PassnavError(f"{checkpoint}: policy was trained with frame_stack={stack}, "
                           f"the env is asked for frame_stack={want}")
    merged["frame_stack"] = stack
    return merged
