"""Evaluate a policy the way the paper does: sets of episodes, mean ± std across sets.

Episode ``k`` (0-based over all sets) is reset with seed ``seed + k``; that seed alone picks
its level (from the env's ``np_random``) and start, so the numbers do not depend on how the
episodes are spread over worker processes. Actions are the policy mean by default; with
``stochastic=True`` they are sampled from a torch generator seeded per episode.
"""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from multiprocessing import get_context
from pathlib import Path
from typing import Any

import numpy as np

from passnav.config import PassnavError, atomic_write_bytes

#: The per-set figures, as in the paper's tables (timeout: truncated by the time limit).
METRICS = ("length", "reward", "success", "collision", "timeout")


@dataclass
class Episode:
    """One evaluated episode."""

    index: int
    level: str
    reward: float
    length: int
    success: bool
    collision: bool
    timeout: bool
    passages: int = 0
    actions: list[list[float]] = field(default_factory=list)


@dataclass
class PolicySpec:
    """What a worker needs to rebuild the policy: a checkpoint path, or a scripted name."""

    checkpoint: str | None = None
    scripted: str | None = None  # "collide" | "straight" | "random" (tests, baselines)


def _load_actor(spec: PolicySpec):
    """A function ``act(obs (C, H, W) float32, generator or None) -> action (2,)``.

    ``generator`` is None for deterministic (mean) actions.
    """
    if spec.scripted is not None:
        if spec.scripted == "straight":
            return lambda obs, gen: np.zeros(2, np.float32)
        if spec.scripted == "collide":
            return lambda obs, gen: np.array([1.0, 1.0], np.float32)
        if spec.scripted == "random":
            return lambda obs, gen: gen.uniform(-1, 1, 2).astype(np.float32)
        raise PassnavError(f"unknown scripted policy {spec.scripted!r}")
    import torch

    from passnav.rl.checkpoint import load_policy

    torch.set_num_threads(1)
    if str(spec.checkpoint).endswith(".zip"):
        return _sb3_actor(spec.checkpoint)
    policy = load_policy(spec.checkpoint)

    def act(obs, gen):
        with torch.no_grad():
            x = torch.as_tensor(obs, dtype=torch.float32)[None]
            if gen is None:
                return policy.act(x, deterministic=True)[0].numpy()
            dist = policy.distribution(policy.features(x))
            return torch.normal(dist.mean, dist.stddev, generator=gen)[0].numpy()

    return act


def sb3_run_config(checkpoint: str | Path) -> dict:
    """The TrainConfig of the run an SB3 ``.zip`` checkpoint belongs to (RUN/checkpoints/X.zip)."""
    from passnav.config import read_yaml

    cfg_path = Path(checkpoint).resolve().parent.parent / "config.yaml"
    if not Path(checkpoint).exists():
        raise PassnavError(f"{checkpoint}: no such checkpoint")
    if not cfg_path.exists():
        raise PassnavError(f"{checkpoint}: an SB3 checkpoint must sit in its run directory "
                           f"(RUN/checkpoints/*.zip beside RUN/config.yaml); {cfg_path} is missing")
    return read_yaml(cfg_path) or {}


def _sb3_actor(checkpoint: str):
    """Deterministic ``act`` of an SB3 SAC/TD3/DDPG checkpoint (stochastic: SB3's sampling)."""
    from passnav.rl.baselines import load_model

    algo = sb3_run_config(checkpoint).get("algo", "sac")
    model = load_model(algo, checkpoint)

    def act(obs, gen):
        return model.predict(obs, deterministic=gen is None)[0]

    return act


def _generator(spec: PolicySpec, seed: int, stochastic: bool):
    if not stochastic and spec.scripted != "random":
        return None
    if spec.scripted is not None:
        return np.random.default_rng(seed)
    import torch

    return torch.Generator().manual_seed(seed)


def run_episodes(spec: PolicySpec, levels: list[str], env_kwargs: dict, indices: Sequence[int],
                 seed: int, stochastic: bool, record_actions: bool = False) -> list[Episode]:
    """Run the episodes ``indices`` in this process (one env, one policy)."""
    from passnav.env import PassageNavEnv

    act = _load_actor(spec)
    env = PassageNavEnv(level=levels, **env_kwargs)
    out = []
    try:
        for k in indices:
            obs, info = env.reset(seed=seed + k)
            gen = _generator(spec, seed + k, stochastic)
            total, steps, actions = 0.0, 0, []
            while True:
                a = np.clip(np.asarray(act(obs, gen), dtype=np.float64), -1.0, 1.0)
                if record_actions:
                    actions.append([round(float(a[0]), 5), round(float(a[1]), 5)])
                obs, r, term, trunc, info = env.step(a)
                total += r
                steps += 1
                if term or trunc:
                    break
            out.append(Episode(k, info["level"], total, steps, bool(info["is_success"]),
                               bool(info["collision"]), bool(trunc and not term),
                               int(info["passages_passed"]), actions))
    finally:
        env.close()
    return out


def _chunks(n: int, parts: int) -> list[range]:
    """Split 0..n-1 into ``parts`` contiguous, near-equal ranges (SB3-style even split)."""
    parts = max(1, min(parts, n))
    bounds = [round(i * n / parts) for i in range(parts + 1)]
    return [range(bounds[i], bounds[i + 1]) for i in range(parts)]


def evaluate_episodes(spec: PolicySpec, levels: list[str], env_kwargs: dict, n_episodes: int,
                      seed: int = 0, stochastic: bool = False, workers: int = 1,
                      record_actions: bool = False,
                      progress: Callable[[int], None] | None = None) -> list[Episode]:
    """Run ``n_episodes`` episodes spread over ``workers`` processes; ordered by index."""
    if n_episodes < 1:
        raise PassnavError(f"episodes must be at least 1, got {n_episodes}")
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


def set_metrics(episodes: list[Episode]) -> dict[str, float]:
    """Average length and reward, success, collision and timeout rates of one set."""
    n = len(episodes)
    return {
        "length": sum(e.length for e in episodes) / n,
        "reward": sum(e.reward for e in episodes) / n,
        "success": sum(e.success for e in episodes) / n,
        "collision": sum(e.collision for e in episodes) / n,
        "timeout": sum(e.timeout for e in episodes) / n,
    }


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
    from passnav.level import discover_levels

    discover_levels(req.levels)  # clear error for a missing or empty directory first
    # a checkpoint flies the env it was trained in (reward scale, stack, ...) unless req.env
    # says otherwise, as `passnav eval` does
    env = check_policy_matches(req.spec.checkpoint, req.env) if req.spec.checkpoint else req.env
    episodes = evaluate_episodes(req.spec, [req.levels], env, req.sets * req.episodes,
                                 req.seed, req.stochastic, req.workers, req.record_actions,
                                 progress)
    summary = summarize(episodes, req.sets)
    passed = np.bincount([e.passages for e in episodes], minlength=1)
    summary["passages_passed_histogram"] = passed.tolist()  # episodes ending after k passages
    summary.update(levels=req.levels, seed=req.seed, stochastic=req.stochastic,
                   policy=req.spec.checkpoint or f"scripted:{req.spec.scripted}")
    return summary, episodes


def fmt(stat: dict[str, float], digits: int = 3) -> str:
    return f"{stat['mean']:.{digits}f} ± {stat['std']:.{digits}f}"


def write_reports(summaries: list[dict[str, Any]], out: str | Path, meta: dict) -> list[Path]:
    """Write ``out.json`` (everything) and ``out.csv`` (one row per level dir), atomically."""
    out = Path(out)
    data = {"meta": meta, "results": summaries}
    json_path, csv_path = out.with_suffix(".json"), out.with_suffix(".csv")
    atomic_write_bytes(json_path, json.dumps(data, indent=2).encode())
    import io

    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(["levels", "sets", "episodes_per_set"]
               + [f"{k}_{s}" for k in METRICS for s in ("mean", "std")])
    for s in summaries:
        w.writerow([s["levels"], s["sets"], s["episodes_per_set"]]
                   + [f"{s[k][m]:.4f}" for k in METRICS for m in ("mean", "std")])
    atomic_write_bytes(csv_path, buf.getvalue().encode())
    return [json_path, csv_path]


def check_policy_matches(checkpoint: str, env_kwargs: dict) -> dict:
    """The env kwargs a checkpoint was trained with, merged with ``env_kwargs``; refuses a
    stack size the network was not built for."""
    from passnav.rl.checkpoint import load_checkpoint

    if str(checkpoint).endswith(".zip"):
        trained = dict(sb3_run_config(checkpoint).get("env", {}))
        stack = int(trained.get("frame_stack", 3))
    else:
        ckpt = load_checkpoint(checkpoint, formats=("passnav-ckpt-v1", "passnav-policy-v1"))
        trained = dict(ckpt["config"].get("env", {}))
        stack = int(ckpt["meta"]["stack"])
    merged = {**trained, **env_kwargs}
    want = merged.get("frame_stack", 3)
    if want != stack:
        raise PassnavError(f"{checkpoint}: policy was trained with frame_stack={stack}, "
                           f"the env is asked for frame_stack={want}")
    merged["frame_stack"] = stack
    return merged


def record_video(spec: PolicySpec, levels: str, env_kwargs: dict, out: str | Path,
                 episodes: int = 1, seed: int = 0, fps: int = 8) -> dict[str, Any]:
    """Fly ``episodes`` deterministic episodes and write an animated GIF of ``env.render()``.

    Each frame is the camera view as the agent sees it (noise included), enlarged, beside a
    chase view. Returns a summary of the recorded episodes.
    """
    from PIL import Image

    from passnav.env import PassageNavEnv

    out = Path(out)
    if out.suffix.lower() != ".gif":
        raise PassnavError(f"--video {out}: only .gif is supported")
    act = _load_actor(spec)
    env = PassageNavEnv(level=levels, render_mode="rgb_array", **env_kwargs)
    frames, results = [], []
    try:
        for k in range(episodes):
            obs, info = env.reset(seed=seed + k)
            frames.append(env.render())
            while True:
                obs, r, term, trunc, info = env.step(np.clip(act(obs, None), -1, 1))
                frames.append(env.render())
                if term or trunc:
                    break
            results.append({"level": info["level"], "success": info["is_success"],
                            "collision": info["collision"], "steps": len(frames)})
    finally:
        env.close()
    images = [Image.fromarray(f).quantize(colors=128) for f in frames]
    import io

    buf = io.BytesIO()
    images[0].save(buf, format="GIF", save_all=True, append_images=images[1:],
                   duration=int(1000 / fps), loop=0)
    atomic_write_bytes(out, buf.getvalue())
    return {"video": str(out), "frames": len(frames), "episodes": results}


def robustness(spec: PolicySpec, levels: str, noises: Sequence[float], env_kwargs: dict,
               sets: int = 10, episodes: int = 100, seed: int = 0, workers: int = 1,
               progress: Callable[[int], None] | None = None
               ) -> tuple[list[dict[str, Any]], dict[float, np.ndarray]]:
    """Evaluate under each image-noise strength (the paper's Table 4).

    Returns one summary per strength (with ``noise`` added) and, per strength, every action
    taken, (n_actions, 2) float, for the action-distribution figures.
    """
    summaries, actions = [], {}
    for s in noises:
        if not 0.0 <= s <= 1.0:
            raise PassnavError(f"noise strength must be within [0, 1], got {s}")
        env = {**env_kwargs, "noise": {**env_kwargs.get("noise", {}), "strength": float(s)}}
        req = EvalRequest(spec, levels, sets, episodes, seed, False, workers, env,
                          record_actions=True)
        summary, eps = evaluate(req, progress)
        summary["noise"] = float(s)
        summaries.append(summary)
        actions[float(s)] = np.array([a for e in eps for a in e.actions], dtype=float)
    return summaries, actions
