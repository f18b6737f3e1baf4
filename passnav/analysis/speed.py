"""The teacher's flyability at speed scale K, and why it fails where it does (issue 39;
``passnav analyze speed``).

It flies the dagger_pilot preset's scripted teacher (the one every DAgger pilot learns from;
its closing time is 1.5 s / K, so it gives the same action for the same offset at every K)
on the sphere and the quadrotor, on ``levels/main`` and ``levels/heldout``, calm and with
wind gusts of 1.0 m/s^2: the episodes of ``passnav eval --teacher`` (episode k reset with
seed k, three sets of 100). K multiplies the speeds and divides the action period, so every
K flies the same path per action: a failure at K > 1 of an episode the teacher flies at
K = 1 is the dynamics'. Each such failure is put down to the first of these that held in its
last four actions (the same path at every K, 0.8 m of corridor):

- ``tilt limit``: the quadrotor's roll or pitch within 2 % of its limit (simple_flight's
  pi / 5.5) at a physics step;
- ``saturation``: a rotor command at 0 or 1 (quadrotor), or the sphere's acceleration at its
  ``max_accel`` (its one limit) at the start of an action;
- ``lag``: neither: the body follows the command within its limits, too slowly for the
  path (the velocity error at the action's end is reported);

and a failure of an episode that fails at K = 1 too is ``geometry`` (the corridor or the
teacher's law, not the speed). :func:`write` writes ``causes.csv`` / ``causes.json`` (per
body, K, wind and level set: success per set, mean and std, the failures by cause, the
median velocity error and largest tilt) and ``flyability.png`` (success against K).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections import Counter
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from passnav.core.files import atomic_write_bytes
from passnav.envs.rollout import RolloutHook, fly_episodes, seeded
from passnav.evaluation.evaluate import env_overrides
from passnav.evaluation.policies import PolicySpec, teacher_actor
from passnav.levels.model import discover_levels
from passnav.sim.bodies import body_names

TEACHER = {"closing_time": 1.5, "lookahead": "blend", "blend_distance": 1.0}  # dagger_pilot's
LEVEL_SETS = ("levels/main", "levels/heldout")
BODIES = tuple(body_names())
WINDS = (0.0, 1.0)
TAIL_ACTIONS = 4  # the last actions a failure's cause is read from
TILT_NEAR = 0.98  # a tilt at this share of the limit counts as at the limit
CAUSES = ("tilt limit", "saturation", "lag", "geometry")


class Probe:
    """Per physics step of the quadrotor (its ``fly`` wrapped, with the same contact checks)
    or per action of the sphere: whether a limit was reached during the current action."""

    def __init__(self, env):
        self.u = env.unwrapped
        self.world = self.u.world
        self.tilted = self.saturated = False
        rotors = getattr(self.world.body, "dynamics", None)  # a body with rotors
        if rotors is not None:
            self.limit = rotors.cfg.max_tilt * TILT_NEAR
            fly, every = rotors.fly, rotors.cfg.contact_every

            def stepwise(v_cmd, steps, wind=None, each=None, air=None):
                hit, k = [], 0

                def check(pos, q) -> bool:
                    hit.append(each(pos, q))
                    return hit[-1]

                for k in range(1, steps + 1):  # one step at a time, the same contact checks
                    fly(v_cmd, 1, wind, check if each and (k % every == 0 or k == steps)
                        else None, air)
                    roll, pitch, _ = rotors.attitude
                    self.tilted |= max(abs(roll), abs(pitch)) >= self.limit
                    self.saturated |= any(o <= 0.0 or o >= 1.0 for o in rotors.outputs)
                    if hit and hit[-1]:
                        break
                return k

            rotors.fly = stepwise

    def before(self, v_cmd: np.ndarray) -> None:
        """Called with the action's velocity command (3,) before it is flown."""
        self.tilted = self.saturated = False
        if not hasattr(self.world.body, "dynamics"):  # the sphere: its first sub-step errs most
            d = self.u.config.drone
            err = np.abs(v_cmd[1:] - self.world.velocity[1:]).max()
            self.saturated = err * self.world.body.gain > d.max_accel


class LimitWatch(RolloutHook):
    """A rollout's :class:`Probe`: per episode, the limits reached in the last
    :data:`TAIL_ACTIONS` actions, the largest tilt and each action's velocity error
    |v_cmd - v| (lateral, vertical) at its end, m/s."""

    def __init__(self, env) -> None:
        self.probe = Probe(env)
        self.v_cmd = np.zeros(3)

    def on_reset(self, env, obs, info) -> None:
        self.tail, self.tilt, self.errors = [], 0.0, []

    def on_action(self, env, obs, action) -> None:
        from passnav.sim.drone import command_velocity

        self.v_cmd = command_velocity(action, env.config.drone)
        self.probe.before(self.v_cmd)

    def on_step(self, env, obs, reward, info) -> None:
        self.tilt = max(self.tilt, float(np.abs(info["attitude"][:2]).max()))
        self.errors.append(float(np.abs(self.v_cmd[1:] - info["velocity"][1:]).max()))
        self.tail = [*self.tail[-(TAIL_ACTIONS - 1):], (self.probe.tilted, self.probe.saturated)]

    def reading(self, success: bool) -> dict:
        """The episode just flown: success, the limits of its last actions, its largest
        tilt (deg) and the largest velocity error of its last actions."""
        return {"success": success, "tilted": any(t for t, _ in self.tail),
                "saturated": any(s for _, s in self.tail),
                "max_tilt_deg": math.degrees(self.tilt),
                "tail_error": max(self.errors[-TAIL_ACTIONS:])}


def fly(body: str, k: float, wind: float, levels: str, episodes: int, teacher_cfg: dict,
        progress: Callable[[int], None] | None = None) -> list[dict]:
    """Per episode of the teacher on ``body`` at K = ``k``: success, and for the last actions
    the limits reached and the velocity error (:class:`LimitWatch`); ``progress(1)`` after
    each episode."""
    from passnav.envs.passage_nav import PassageNavEnv

    discover_levels(levels)
    env = PassageNavEnv(level=[levels], **env_overrides(wind=wind, drone=body, speed=k))
    out = []
    try:
        act = teacher_actor(PolicySpec(scripted="teacher", teacher=teacher_cfg), env)
        watch = LimitWatch(env)
        for start in seeded(episodes):
            (episode,) = fly_episodes(act, env, [start], hooks=[watch])
            out.append(watch.reading(episode.success))
            if progress is not None:
                progress(1)
    finally:
        env.close()
    return out


def cause(ep: dict, at_k1: dict) -> str | None:
    if ep["success"]:
        return None
    if not at_k1["success"]:
        return "geometry"
    return "tilt limit" if ep["tilted"] else "saturation" if ep["saturated"] else "lag"


def table(ks: Sequence[float], episodes: int, sets: int, teacher_cfg: dict,
          bodies: Sequence[str] = BODIES, progress: Callable[[int], None] | None = None,
          row_done: Callable[[dict], None] | None = None) -> list[dict]:
    """One row per body, wind, level set and K (in that order); each cell's episodes are
    flown at K = 1 too (for the ``geometry`` cause). ``progress(1)`` after each episode,
    ``row_done(row)`` after each row."""
    rows = []
    for body in bodies:
        for wind in WINDS:
            for levels in LEVEL_SETS:
                flights = {k: fly(body, k, wind, levels, episodes, teacher_cfg, progress)
                           for k in sorted({1.0, *ks})}
                for k in ks:
                    eps = flights[k]
                    per_set = [float(np.mean([e["success"] for e in chunk]))
                               for chunk in np.array_split(np.array(eps, dtype=object), sets)]
                    causes = Counter(c for e, e1 in zip(eps, flights[1.0], strict=True)
                                     if (c := cause(e, e1)) is not None)
                    failed = [e for e in eps if not e["success"]]
                    rows.append({
                        "body": body, "k": k, "wind": wind, "levels": levels,
                        "episodes": episodes, "success_mean": round(float(np.mean(per_set)), 4),
                        "success_std": round(float(np.std(per_set)), 4),
                        "failed": len(failed), **{c: causes.get(c, 0) for c in CAUSES},
                        "max_tilt_deg_median": round(float(np.median(
                            [e["max_tilt_deg"] for e in eps])), 1),
                        "failed_tail_error_median": round(float(np.median(
                            [e["tail_error"] for e in failed])), 3) if failed else None})
                    if row_done is not None:
                        row_done(rows[-1])
    return rows


def episodes_flown(ks: Sequence[float], episodes: int, bodies: Sequence[str] = BODIES) -> int:
    """How many episodes :func:`table` flies (its progress total)."""
    return len(bodies) * len(WINDS) * len(LEVEL_SETS) * len({1.0, *ks}) * episodes


def figure(rows: list[dict], ks: Sequence[float]) -> bytes:
    """Success against K, per level set (a panel), body (a colour) and wind (a line style)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, levels in zip(axes, LEVEL_SETS, strict=True):
        for body, colour in zip(BODIES, ("tab:orange", "tab:blue"), strict=True):
            if not any(r["body"] == body for r in rows):
                continue
            for wind, style in zip(WINDS, ("-", "--"), strict=True):
                pts = [r for r in rows
                       if (r["body"], r["wind"], r["levels"]) == (body, wind, levels)]
                ax.errorbar([r["k"] for r in pts], [r["success_mean"] for r in pts],
                            yerr=[r["success_std"] for r in pts], color=colour, ls=style,
                            marker="o", capsize=3,
                            label=f"{body}, {'wind 1.0' if wind else 'calm'}")
        ax.set_xscale("log", base=2)
        ax.set_xticks(ks, [f"{k:g}" for k in ks])
        ax.set_xlabel("speed scale K (0.4 K m/s forward)")
        ax.set_title(f"the teacher on {levels}")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("success (3 x 100, mean ± std over sets)")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return buf.getvalue()


def output_paths(out: Path) -> list[Path]:
    """What :func:`write` writes in ``out``: causes.csv, causes.json, flyability.png."""
    return [out / "causes.csv", out / "causes.json", out / "flyability.png"]


def write(out: Path, rows: list[dict], ks: Sequence[float], teacher_cfg: dict,
          command: str) -> list[Path]:
    """``out/causes.csv``, ``out/causes.json`` (the rows, the command, the teacher) and
    ``out/flyability.png``; the paths written."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    paths = output_paths(out)
    atomic_write_bytes(paths[0], buf.getvalue().encode())
    atomic_write_bytes(paths[1], json.dumps(
        {"command": command, "teacher": teacher_cfg, "tail_actions": TAIL_ACTIONS,
         "rows": rows}, indent=1).encode())
    atomic_write_bytes(paths[2], figure(rows, ks))
    return paths
