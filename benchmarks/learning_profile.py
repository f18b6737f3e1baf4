"""Where a DAgger round's and a PPO update's seconds go, in one run on one core (issue 47).

Three parts, each instrumented with wall-clock accumulators around the code the trainers
run (one torch thread, the other core of the machine idle or its load stated in the JSON):

  1. **A DAgger round of the default recipe** (``dagger_quad``: the quadrotor, gusts up to
     8 m/s): ``collect_round`` on freshly written corridors, split into the body's flight
     (``World.fly``: the controller, the integrator and the contact checks), the camera
     (``World.render``), the rest of ``env.step`` (reward, stack, noise), ``env.reset``, the
     teacher's label and the student's batch-1 forward; then one validation pass (the
     student on ``val_levels`` corridors) and one corridor's teacher check, scaled to a run.
  2. **The DAgger fit** (``fit_actor``'s minibatch: gather from the uint8 aggregate, the
     forward and MSE loss, the backward, Adam), per precision (``fp32``, ``bf16``: the
     forward under ``torch.autocast("cpu", bfloat16)``), alternated over repeats.
  3. **A PPO update at Table 1's settings** (the ``paper`` preset, sphere): the rollout of
     ``n_steps`` split into the env and the policy's forward, and the minibatch step split
     into forward + loss, backward, the gradient clip and Adam, per precision.

Each part's table is per call and per run (the shipped recipe: 16 rounds, 80k samples;
Table 1: 49 updates of 30 epochs x 16 minibatches). Medians of alternated repeats.

    python benchmarks/learning_profile.py --json docs/data/speed/learning_profile.json
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import platform
import statistics
import sys
import tempfile
import time
from collections import defaultdict
from datetime import date
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from passnav.algorithms.dagger import collect as dagger_collect  # noqa: E402
from passnav.algorithms.dagger.corridors import corridors  # noqa: E402
from passnav.algorithms.dagger.learner import actor_loss, actor_parameters  # noqa: E402
from passnav.envs.passage_nav import PassageNavEnv  # noqa: E402
from passnav.levels.model import load_level  # noqa: E402
from passnav.rl.networks import actor_critic_for  # noqa: E402
from passnav.rl.precision import PRECISIONS, autocast  # noqa: E402
from passnav.sim.world import World  # noqa: E402
from passnav.teachers.scripted import ScriptedTeacher  # noqa: E402
from passnav.training.config import resolve_run  # noqa: E402


class Clock:
    """Seconds and calls per name, accumulated by :meth:`wrap` around functions."""

    def __init__(self) -> None:
        self.s: dict[str, float] = defaultdict(float)
        self.n: dict[str, int] = defaultdict(int)

    def wrap(self, owner, attr: str, name: str):
        """Replace ``owner.attr`` by a timed call of it; returns an undo."""
        inner = getattr(owner, attr)

        def timed(*a, **k):
            t = time.perf_counter()
            try:
                return inner(*a, **k)
            finally:
                self.s[name] += time.perf_counter() - t
                self.n[name] += 1

        setattr(owner, attr, timed)
        return lambda: setattr(owner, attr, inner)

    @contextlib.contextmanager
    def span(self, name: str):
        t = time.perf_counter()
        yield
        self.s[name] += time.perf_counter() - t
        self.n[name] += 1


def _dagger_cfg(steps: int, train_levels: int, val_levels: int):
    return resolve_run("dagger_quad", None, {
        "dagger.steps_per_round": steps, "dagger.train_levels": train_levels,
        "dagger.val_levels": val_levels, "run.seed": 7})


def dagger_round(steps: int, train_levels: int, val_levels: int, beta: float) -> dict:
    """One collection round (teacher share ``beta``), one validation pass, per-part seconds."""
    cfg = _dagger_cfg(steps, train_levels, val_levels)
    root = Path(tempfile.mkdtemp(prefix="passnav_profile_"))
    clock = Clock()
    with clock.span("write corridors"):
        train, val = corridors(cfg, root)
    env_cfg = cfg.env.model_dump(mode="json")
    env = PassageNavEnv(level=[load_level(p) for p in train[:1]], config=env_cfg)
    teacher = ScriptedTeacher(cfg.dagger.teacher)
    policy = actor_critic_for(env.observation_space.shape, 0.0)
    undo = [clock.wrap(World, "fly", "body flight (controller, integrator, contacts)"),
            clock.wrap(World, "render", "camera (World.render)"),
            clock.wrap(PassageNavEnv, "step", "env.step"),
            clock.wrap(PassageNavEnv, "reset", "env.reset"),
            clock.wrap(ScriptedTeacher, "__call__", "teacher label")]
    real_actor = dagger_collect.policy_actor

    def timed_actor(*a, **k):
        act = real_actor(*a, **k)

        def timed(obs, gen):
            with clock.span("student forward (batch 1)"):
                return act(obs, gen)
        return timed

    dagger_collect.policy_actor = timed_actor
    # beta_at(round) = beta_start * decay^round: pick the round with the share asked for
    k = 0 if beta >= 1 else round(math.log(beta) / math.log(cfg.dagger.beta_decay))
    try:
        with clock.span("collect_round"):
            got = dagger_collect.collect_round(env, policy, teacher, train, cfg, k)
            stats, obs, labels = got.stats, got.obs, got.labels
        collect = {name: {"s": clock.s[name], "calls": clock.n[name]} for name in clock.s}
        clock2 = Clock()
        undo2 = [clock2.wrap(World, "render", "camera"), clock2.wrap(World, "fly", "body")]
        venv = dagger_collect._ValEnv(level=[load_level(p) for p in val], config=env_cfg)
        act = real_actor(policy)
        with clock2.span("validation pass"):
            for _ in range(len(val)):
                o, _ = venv.reset(seed=1)
                done = False
                while not done:
                    o, _, term, trunc, _ = venv.step(act(o, None))
                    done = term or trunc
        venv.close()
        for u in undo2:
            u()
    finally:
        dagger_collect.policy_actor = real_actor
        for u in undo:
            u()
        env.close()
    return {"beta": stats["beta"], "student_share": stats["student_share"], "steps": steps,
            "episodes": stats["episodes"], "collect": collect,
            "validation": {"episodes": len(val), "s": clock2.s["validation pass"],
                           "camera_s": clock2.s["camera"], "body_s": clock2.s["body"]},
            "obs": obs, "labels": labels}


def per_precision(step, calls: int, repeats: int) -> dict[str, dict[str, float]]:
    """Median ms per part of ``step(clock, autocast)`` (one minibatch, its parts timed by
    ``clock.span``), per precision, alternated each repeat; the first call of each is a
    warm-up."""
    out: dict[str, dict[str, list[float]]] = {p: defaultdict(list) for p in PRECISIONS}
    for _ in range(repeats):
        for name in PRECISIONS:
            for c in range(calls + 1):
                if c <= 1:  # a fresh clock after the warm-up call
                    clock = Clock()
                step(clock, autocast(name))  # what run.precision runs
            for part, sec in clock.s.items():
                out[name][part].append(sec / calls * 1e3)
    return {p: {part: statistics.median(v) for part, v in parts.items()}
            for p, parts in out.items()}


def fit_parts(obs: np.ndarray, labels: np.ndarray, batch: int, calls: int, repeats: int
              ) -> dict[str, dict[str, float]]:
    """Median ms per fit minibatch part, per precision (alternated each repeat)."""
    policy = actor_critic_for(obs.shape[1:], 0.0)
    opt = torch.optim.Adam(actor_parameters(policy, False), lr=3e-4)
    rng = np.random.default_rng(0)

    def step(clock: Clock, cast) -> None:
        with clock.span("gather"):
            idx = np.sort(rng.choice(len(obs), batch, replace=False))
            x, y = torch.as_tensor(obs[idx]), torch.as_tensor(labels[idx])
        with clock.span("forward + loss"), cast:
            loss = actor_loss(policy, x, y)
        with clock.span("backward"):
            opt.zero_grad(set_to_none=True)
            loss.backward()
        with clock.span("Adam"):
            opt.step()

    return per_precision(step, calls, repeats)


def ppo_parts(calls: int, repeats: int, rollout_steps: int) -> dict:
    """Table 1's PPO: a rollout's env and forward seconds, and a minibatch's parts (ms)."""
    from passnav.algorithms.ppo.learner import PPO, make_vector_env
    from passnav.algorithms.ppo.settings import PPOConfig
    from passnav.training.env_factory import default_env_factory

    cfg = resolve_run("paper", None, {"run.seed": 7, "run.torch_threads": 1})
    make = default_env_factory(cfg)
    venv = make_vector_env([lambda: make(0, 7)])
    ppo = PPO(venv, PPOConfig.from_run(cfg).model_copy(update={"n_steps": rollout_steps}))
    clock = Clock()
    undo = [clock.wrap(PassageNavEnv, "step", "env.step"),
            clock.wrap(World, "render", "camera (World.render)"),
            clock.wrap(World, "fly", "body flight"),
            clock.wrap(ppo.policy, "sample", "policy forward (batch 1)")]
    ppo._reset_envs()
    with clock.span("rollout"):
        ro, _ = ppo.collect_rollout()
    for u in undo:
        u()
    rollout = {name: {"s": clock.s[name], "calls": clock.n[name]} for name in clock.s}
    venv.close()
    b_obs = ro.obs.reshape(-1, *ppo.obs_shape)
    b_act = ro.actions.reshape(-1, 2)
    policy, opt = ppo.policy, ppo.optimizer
    batch = ppo.config.batch_size
    rng = np.random.default_rng(1)

    def step(clock: Clock, cast) -> None:
        idx = torch.as_tensor(rng.choice(len(b_obs), batch, replace=False))
        with clock.span("forward + loss"), cast:
            _, logp, ent, value = policy.get_action_and_value(b_obs[idx], b_act[idx])
            loss = (-(logp - logp.detach()).exp().mean() + (value ** 2).mean()
                    - 0.0 * ent.mean())
        with clock.span("backward"):
            opt.zero_grad(set_to_none=True)
            loss.backward()
        with clock.span("gradient clip"):
            torch.nn.utils.clip_grad_norm_(policy.parameters(), 0.5)
        with clock.span("Adam (fused)"):
            opt.step()

    return {"rollout_steps": rollout_steps, "rollout": rollout,
            "minibatch_ms": per_precision(step, calls, repeats)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=5000, help="env steps of the DAgger round")
    ap.add_argument("--beta", type=float, default=0.0625,
                    help="teacher share of the profiled round (the recipe's 5th round)")
    ap.add_argument("--calls", type=int, default=10, help="minibatches per repeat")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--ppo-rollout", type=int, default=2048)
    ap.add_argument("--load", default="alone: the other core idle")
    ap.add_argument("--json", default="docs/data/speed/learning_profile.json")
    args = ap.parse_args()
    torch.set_num_threads(1)
    t0 = time.process_time()
    rnd = dagger_round(args.steps, 30, 20, args.beta)
    obs, labels = rnd.pop("obs"), rnd.pop("labels")
    fit = fit_parts(obs, labels, 256, args.calls, args.repeats)
    ppo = ppo_parts(args.calls, args.repeats, args.ppo_rollout)
    # per run: the shipped recipe (16 rounds x 5000 steps, 5184 fit steps, 16 validation
    # passes of 20 corridors) and Table 1 (49 updates x 30 epochs x 16 minibatches)
    fit_steps, rounds, ppo_updates, n_mb = 5184, 16, 49, 30 * 16 * 49
    c = {k: v["s"] / args.steps * 80_000 for k, v in rnd["collect"].items()}
    body, cam = c["body flight (controller, integrator, contacts)"], c["camera (World.render)"]
    reset, teach = c.get("env.reset", 0.0), c["teacher label"]
    student = c.get("student forward (batch 1)", 0.0)
    same = {  # (part, seconds a run), whatever the precision
        "collection: body flight (controller, integrator, contacts)": body,
        "collection: camera (TinyRenderer)": cam,
        "collection: rest of env.step (reward, frame stack)": c["env.step"] - body - cam,
        "collection: env.reset (corridor load)": reset,
        "collection: teacher label": teach,
        "collection: student forward (batch 1, fp32)": student,
        "collection: loop, aggregate": c["collect_round"] - c["env.step"] - reset - teach
        - student,
        "validation: 20 corridors every round": rnd["validation"]["s"] * rounds,
    }
    rows = [("dagger", part, v, v) for part, v in same.items()]
    rows += [("dagger", f"fit: {part}", fit["fp32"][part] * fit_steps / 1e3,
              fit["bf16"][part] * fit_steps / 1e3) for part in fit["fp32"]]
    r = ppo["rollout"]
    scale = 2048 / args.ppo_rollout * ppo_updates
    rows += [("ppo", "rollout: env.step", r["env.step"]["s"] * scale,
              r["env.step"]["s"] * scale),
             ("ppo", "rollout: policy forward (batch 1, fp32)",
              r["policy forward (batch 1)"]["s"] * scale,
              r["policy forward (batch 1)"]["s"] * scale)]
    mb = ppo["minibatch_ms"]
    rows += [("ppo", f"update: {part}", mb["fp32"][part] * n_mb / 1e3,
              mb["bf16"][part] * n_mb / 1e3) for part in mb["fp32"]]
    totals = {(a, p): sum(row[2 if p == "fp32" else 3] for row in rows if row[0] == a)
              for a in ("dagger", "ppo") for p in ("fp32", "bf16")}
    table = ["algo,part,fp32_s_per_run,fp32_share,bf16_s_per_run,bf16_share"]
    for a, part, f, b in rows:
        table.append(f"{a},{part},{f:.1f},{f / totals[(a, 'fp32')]:.3f},{b:.1f},"
                     f"{b / totals[(a, 'bf16')]:.3f}")
    for a in ("dagger", "ppo"):
        table.append(f"{a},total,{totals[(a, 'fp32')]:.1f},1.000,{totals[(a, 'bf16')]:.1f},"
                     "1.000")
    parts = {"rows": [dict(zip(("algo", "part", "fp32_s", "bf16_s"), row)) for row in rows],
             "totals_s": {f"{a}_{p}": v for (a, p), v in totals.items()}}
    out = {"dagger_round": rnd, "dagger_fit_ms": fit, "ppo": ppo, "per_run_s": parts,
           "per_run_note": "DAgger: 80k collected steps, 5184 fit minibatches of 256, 16 "
           "validation passes (the shipped dagger_quad recipe); PPO: 49 updates of 2048 steps "
           "and 480 minibatches of 128 (Table 1). The corridor writing and teacher check at "
           "a run's start are not included (dagger_round.collect['write corridors'] is 50 "
           "corridors' writing).",
           "machine": f"{platform.platform()}, {platform.processor() or 'cpu'}, 1 torch thread, "
           f"torch {torch.__version__}, capability {torch.backends.cpu.get_cpu_capability()}",
           "load": args.load, "cpu_s": time.process_time() - t0, "date": str(date.today()),
           "command": "python benchmarks/learning_profile.py " + " ".join(sys.argv[1:])}
    Path(args.json).parent.mkdir(parents=True, exist_ok=True)
    Path(args.json).write_text(json.dumps(out, indent=1) + "\n")
    Path(args.json).with_suffix(".csv").write_text("\n".join(table) + "\n")
    print("\n".join(table))


if __name__ == "__main__":
    main()
