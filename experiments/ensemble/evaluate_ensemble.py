"""Screen: does averaging the deterministic actions of several pilots fly more corridors?

    python experiments/ensemble/evaluate_ensemble.py --policy A.pt --policy B.pt [...] \
        --levels levels/main [--levels ...] [--episodes 100] [--seed 0] --out OUT.json

Each pilot sees the same stacked frames; the ensemble's action is the mean of their mean
actions (each of shape (2,)), clipped to the action space by the episode runner. Episode k is
reset with seed ``seed + k``, as in ``passnav eval``, so a one-pilot "ensemble" gives exactly
the figures of ``passnav eval --sets 1`` (tests/test_ensemble_screen.py checks this). The env
is the one the first pilot was trained with, with the automatic step limit (``--max-steps
auto``); all pilots must share its frame stack. Not a product feature: a screen whose result
is in docs/results.md.
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
from datetime import datetime, timezone

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import check_policy_matches, per_level_summary, set_metrics
from passnav.evaluation.policies import PolicySpec, load_actor
from passnav.rl.episodes import evaluate_policy


def ensemble_actor(checkpoints: list[str]):
    """``act(obs (C, H, W), None) -> action (2,)``: the mean of the pilots' mean actions."""
    actors = [load_actor(PolicySpec(checkpoint=c)) for c in checkpoints]

    def act(obs, gen):
        return np.mean([a(obs, None) for a in actors], axis=0).astype(np.float32)

    return act


def evaluate_ensemble(checkpoints: list[str], levels: str, episodes: int, seed: int,
                      noise: float = 0.0) -> dict:
    """Success, collision, length, reward and per-corridor figures of one set of episodes;
    ``noise``: the image noise strength, as ``passnav eval --noise``."""
    env = {"noise": {"strength": noise}} if noise else {}
    env_kwargs = {**check_policy_matches(checkpoints[0], env), "max_steps": None}
    for c in checkpoints[1:]:
        check_policy_matches(c, {"frame_stack": env_kwargs["frame_stack"]})
    sim = PassageNavEnv(level=[levels], **env_kwargs)
    try:
        eps = evaluate_policy(ensemble_actor(checkpoints), sim, range(episodes), seed)
    finally:
        sim.close()
    return {"levels": levels, "episodes": episodes, "seed": seed, "noise": noise,
            **set_metrics(eps),
            "per_level": per_level_summary(eps)}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--policy", action="append", required=True)
    ap.add_argument("--levels", action="append", required=True)
    ap.add_argument("--episodes", type=int, default=100)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--noise", type=float, default=0.0, help="image noise strength, 0-1")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    results = [evaluate_ensemble(args.policy, lv, args.episodes, args.seed, args.noise)
               for lv in args.levels]
    meta = {"policies": args.policy, "command": " ".join(["python", *sys.argv]),
            "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
            "machine": f"{platform.machine()}, {platform.python_version()}"}
    atomic_write_bytes(args.out, json.dumps({"meta": meta, "results": results}, indent=1).encode())
    for r in results:
        print(f"{r['levels']}: success {r['success']:.3f}")


if __name__ == "__main__":
    main()
