"""Where and how a pilot fails on a body: per failed episode, the wall, its passage, the
bearing the pilot had to steer for, how far off the passage centre it hit, and how tilted
(``passnav analyze failures``).

It flies the same deterministic episodes as ``passnav eval`` (episode k reset with seed k,
the policy's training env with ``drone`` / ``wind`` / ``gust`` / ``max_steps`` on top;
``teacher``: the policy's own privileged teacher, its recorded ``dagger.teacher``, in that
env) and reads every step's body state from ``info`` (position (3,), velocity (3,),
attitude (roll, pitch, yaw) (3,)). For a failed episode (a collision, or the step limit) it
gives:

- ``where``: ``exit edge`` (ended within the body's half length, plus 0.1 m, past the back
  face of the wall just flown through: it clipped that wall's exit edge), ``rim`` (ended at
  the entry face, or inside the slab, of the wall ahead: it hit the passage's rim),
  ``before the wall`` or ``after the last wall`` (other collisions, the step limit);
- ``wall``: the wall it failed at (1-based: the one clipped, else the one ahead) and its
  passage (shape, size m, opening m);
- ``shift_m``: the passage centre's (lateral, vertical) shift from the previous passage (the
  first wall: from the start);
- ``bearing_deg``: the passage centre's (lateral, vertical) bearing from the drone 2 m before
  the wall (atan of the offset over the distance): what the pilot had to steer for;
- ``distance_to_wall_m``: how far before the wall's centre it ended, and
  ``past_previous_wall_m``: how far past the back face of the wall just flown through (a
  body still within its own half-length of that face can clip that wall's exit edge);
- ``off_centre_m``: the drone's (lateral, vertical) offset from the passage centre at the
  end, and ``margin_m``: the opening's half-width minus the largest of the two (negative:
  the body's centre was outside the opening);
- ``tilt_deg``: roll and pitch at the end, and the largest |roll|, |pitch| of the last 2 s;
- ``speed_ms``: the lateral and vertical speeds at the end.

Every episode adds its largest |roll| and |pitch| and, per passage flown through, its
(lateral, vertical) offset from the centre at the wall's plane: the summary compares
failures with the flights that pass (medians, 95th percentiles).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from passnav.analysis.track import InfoTrack
from passnav.core.errors import PassnavError
from passnav.envs.rollout import Start, fly_episodes
from passnav.evaluation.evaluate import check_policy_matches, env_overrides
from passnav.evaluation.policies import PolicySpec, load_actor, teacher_actor
from passnav.levels.model import discover_levels, load_level

#: Seconds before the end whose tilt counts as "the last moments".
TAIL_S = 2.0
#: Beyond the body's half length (m), what still counts as touching a wall's face or edge.
CLIP_MARGIN_M = 0.1
#: Distance before a wall (m) at which the bearing to its passage is read.
BEARING_AT_M = 2.0


@dataclass
class EpisodeReading:
    """What one episode adds: its failure (None: it succeeded), its largest |roll|, |pitch|
    (deg) and the (lateral, vertical) offsets (m) where it crossed each wall it passed."""

    failure: dict[str, Any] | None
    max_tilt_deg: np.ndarray
    passed_offsets: list[list[float]] = field(default_factory=list)


def read_episode(index: int, infos: Sequence[dict], walls: Sequence, reach: float,
                 tail: int) -> EpisodeReading:
    """One episode's reading (see the module docstring) from its ``infos`` (the reset's, then
    one per step), the corridor's ``walls``, the body's half length ``reach`` (m) and the
    steps of the last 2 s, ``tail``."""
    info = infos[-1]
    pos = np.array([t["position"] for t in infos])
    att = np.degrees(np.array([t["attitude"] for t in infos]))
    vel = np.array([t["velocity"] for t in infos])
    offsets = []
    for w in walls[:info["passages_passed"]]:  # the offset where it crossed the wall
        i = int(np.searchsorted(pos[:, 0], w.x))
        i = min(max(i, 1), len(pos) - 1)
        f = (w.x - pos[i - 1, 0]) / max(pos[i, 0] - pos[i - 1, 0], 1e-9)
        at = pos[i - 1] + f * (pos[i] - pos[i - 1])
        offsets.append([at[1] - w.passage.y, at[2] - w.passage.z])
    reading = EpisodeReading(None, np.abs(att[:, :2]).max(axis=0), offsets)
    if info["is_success"]:
        return reading
    j = info["passages_passed"]
    end = pos[-1]
    last = walls[j - 1] if j else None  # the wall just flown through, if any
    past = None if last is None else float(end[0] - last.x - last.thickness / 2)
    if past is not None and past < reach + CLIP_MARGIN_M:
        where, w = "exit edge", last  # its rear still within the wall just passed
    elif j == len(walls):
        where, w = "after the last wall", last
    else:
        w = walls[j]
        near = w.x - end[0] < w.thickness / 2 + reach + CLIP_MARGIN_M
        where = "rim" if near else "before the wall"
    i_w = walls.index(w)
    prev = ((walls[i_w - 1].passage.y, walls[i_w - 1].passage.z) if i_w
            else (pos[0, 1], pos[0, 2]))
    before = pos[pos[:, 0] <= w.x - BEARING_AT_M]
    ref = before[-1] if len(before) else pos[0]
    dist = max(w.x - ref[0], 1e-6)
    off = (float(end[1] - w.passage.y), float(end[2] - w.passage.z))
    half = w.passage.opening(w.thickness) / 2
    reading.failure = {
        "episode": index, "level": info["level"], "collision": bool(info["collision"]),
        "where": where, "wall": i_w + 1, "walls": len(walls),
        "shape": w.passage.shape, "size": round(w.passage.size, 3),
        "opening": round(2 * half, 3),
        "shift_m": [round(float(w.passage.y - prev[0]), 3),
                    round(float(w.passage.z - prev[1]), 3)],
        "bearing_deg": [round(math.degrees(math.atan2(w.passage.y - ref[1], dist)), 1),
                        round(math.degrees(math.atan2(w.passage.z - ref[2], dist)), 1)],
        "distance_to_wall_m": round(float(w.x - end[0]), 3),
        "past_previous_wall_m": None if past is None else round(past, 3),
        "off_centre_m": [round(off[0], 3), round(off[1], 3)],
        "margin_m": round(half - max(abs(off[0]), abs(off[1])), 3),
        "tilt_deg": np.round(att[-1, :2], 1).tolist(),
        "tail_max_tilt_deg": np.round(np.abs(att[-tail:, :2]).max(axis=0), 1).tolist(),
        "speed_ms": np.round(vel[-1, 1:], 3).tolist(),
    }
    return reading


def summarise(readings: Sequence[EpisodeReading]) -> dict[str, Any]:
    """``{"failures": [...], "summary": {...}}`` of the episodes' readings, in order."""
    failures = [r.failure for r in readings if r.failure is not None]
    tilts = np.array([r.max_tilt_deg for r in readings])
    passed = [o for r in readings for o in r.passed_offsets]
    offs = np.abs(np.array(passed)) if passed else np.zeros((0, 2))

    def q(a: np.ndarray, p: float) -> list[float]:
        return np.round(np.percentile(a, p, axis=0), 3).tolist() if len(a) else []

    where = dict(Counter(f["where"] for f in failures))
    return {"failures": failures, "summary": {
        "episodes": len(readings), "failed": len(failures), "where": where,
        "max_tilt_deg_median": q(tilts, 50), "max_tilt_deg_p95": q(tilts, 95),
        "passed_offset_m_median": q(offs, 50), "passed_offset_m_p95": q(offs, 95),
        "passages_flown": len(offs)}}


def fly_failures(policy: str, levels: str, episodes: int = 300, drone: str | None = None,
                 wind: float = 0.0, gust: float = 0.0, teacher: bool = False,
                 max_steps: str | None = None,
                 progress: Callable[[int], None] | None = None) -> dict[str, Any]:
    """Fly ``episodes`` deterministic episodes of ``policy`` (or, ``teacher``, of its recorded
    teacher) on the level set ``levels``; returns ``{"failures": [...], "summary": {...}}``.
    ``progress(1)`` is called after each episode. Bad input is a one-line
    :class:`~passnav.core.errors.PassnavError`."""
    from passnav.envs.passage_nav import PassageNavEnv

    env_kwargs = check_policy_matches(policy, env_overrides(wind=wind, drone=drone, gust=gust,
                                                            max_steps=max_steps))
    discover_levels(levels)
    recorded = None
    if teacher:
        from passnav.rl.checkpoint import policy_config

        recorded = (policy_config(policy).get("dagger") or {}).get("teacher")
        if recorded is None:
            raise PassnavError(f"{policy}: --teacher: the policy records no dagger.teacher "
                               "(not a DAgger pilot)")
    env = PassageNavEnv(level=[levels], **env_kwargs)
    try:
        act = (teacher_actor(PolicySpec(scripted="teacher", teacher=recorded), env) if teacher
               else load_actor(PolicySpec(checkpoint=policy)))
        reach = env.config.drone.half_extent[0]  # the body's half length along x, m
        tail = max(1, round(TAIL_S / env.config.drone.action_period))
        layouts, readings = {}, []
        for k in range(episodes):
            track = InfoTrack()
            (episode,) = fly_episodes(act, env, [Start(k, seed=k)], hooks=[track])
            if episode.level not in layouts:  # each corridor's level.yaml read once
                layouts[episode.level] = load_level(Path(levels) / episode.level,
                                                    check_files=False)
            readings.append(read_episode(k, track.episodes[0], layouts[episode.level].walls,
                                         reach, tail))
            if progress is not None:
                progress(1)
    finally:
        env.close()
    return summarise(readings)


def rows(got: dict[str, Any]) -> list[dict[str, Any]]:
    """One flat row per failure, for the CSV: a pair field split into its two components
    (``_roll`` / ``_pitch`` for the tilts, ``_lateral`` / ``_vertical`` for the others)."""
    out = []
    for f in got["failures"]:
        row: dict[str, Any] = {}
        for k, v in f.items():
            if isinstance(v, list) and len(v) == 2:
                a, b = ("roll", "pitch") if "tilt" in k else ("lateral", "vertical")
                row[f"{k}_{a}"], row[f"{k}_{b}"] = v
            else:
                row[k] = v
        out.append(row)
    return out


def plot(got: dict[str, Any], title: str) -> bytes:
    """Two panels: the failures per wall (1-based), stacked by where they ended; and each
    failure's bearing (lateral, vertical, deg) to the passage 2 m before its wall, marked by
    where. PNG bytes."""
    import matplotlib.pyplot as plt

    from passnav.core.figures import figure_png

    failures = got["failures"]
    kinds = sorted({f["where"] for f in failures})
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9.6, 3.8))
    walls = range(1, max((f["wall"] for f in failures), default=1) + 1)
    bottom = np.zeros(len(walls))
    for kind in kinds:
        n = np.array([sum(f["wall"] == w and f["where"] == kind for f in failures)
                      for w in walls], float)
        ax1.bar(list(walls), n, bottom=bottom, label=kind)
        ax2.scatter([f["bearing_deg"][0] for f in failures if f["where"] == kind],
                    [f["bearing_deg"][1] for f in failures if f["where"] == kind], s=14,
                    label=kind)
        bottom += n
    ax1.set_xlabel("wall (1-based)")
    ax1.set_ylabel("failed episodes")
    s = got["summary"]
    ax1.set_title(f"{s['failed']} of {s['episodes']} episodes failed", fontsize=9)
    ax2.set_xlabel("lateral bearing, deg")
    ax2.set_ylabel("vertical bearing, deg")
    ax2.set_title(f"bearing to the passage {BEARING_AT_M:g} m before the wall", fontsize=9)
    ax2.axhline(0, color="0.8", lw=0.8)
    ax2.axvline(0, color="0.8", lw=0.8)
    if kinds:
        ax1.legend(fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    return figure_png(fig, dpi=110)
