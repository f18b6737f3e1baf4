"""The reward of eqs. 18-20 of the paper, as pure functions of the drone's state.

``r = r1 + r2 + r3``, plus a collision penalty that ends the episode:

* **r1** (eq. 18): on passing passage ``i`` of ``N``, ``a + i (b - a) / (N - 1)``; it grows
  linearly from ``a`` (first passage) to ``b`` (last).
* **r2** (eq. 19): each step, from the drone's (y, z) offset to the centre of the current
  (next unpassed) passage, seen as an imaginary cube of edge ``cube_size``. Inside the cube
  (|dx|, |dy|, |dz| all within half the edge): ``inside_scale * min(sqrt(1/|dy| + 1/|dz|),
  inside_cap)`` with each |d| floored at ``delta_floor`` (bounded, growing toward the centre).
  Outside: ``-outside_scale * sqrt(||(dy, dz)||)``.
* **r3** (eq. 20's third term): ``exit_reward`` once, when all passages are passed and the exit
  line crossed.
* **collision**: ``collision_penalty`` (negative) on the step that collides; that step gets
  no r2.

The paper says its constants were "determined empirically"; ours are DESIGN.md's probe values.
``scale`` multiplies every term (default 1).
"""

from __future__ import annotations

import math

from pydantic import Field

from passnav.core.models import StrictModel


class RewardConfig(StrictModel):
    """Reward constants (defaults: the reading of eqs. 18-20 used in DESIGN.md's probes)."""

    pass_reward_start: float = Field(10.0, description="a of eq. 18: reward for passage 1.")
    pass_reward_end: float = Field(20.0, description="b of eq. 18: reward for the last passage.")
    cube_size: float = Field(2.0, gt=0, description="Edge of the imaginary passage cube, m.")
    inside_scale: float = Field(0.5, ge=0, description="Scale of r2 inside the cube.")
    inside_cap: float = Field(6.0, gt=0, description="Upper bound of sqrt(1/|dy|+1/|dz|).")
    delta_floor: float = Field(0.05, gt=0, description="Floor of |dy|, |dz| inside the cube, m.")
    outside_scale: float = Field(1.0, ge=0, description="Scale of -sqrt(distance) outside.")
    exit_reward: float = Field(100.0, description="r3: reward for passing every passage.")
    collision_penalty: float = Field(-50.0, le=0, description="Reward on a collision.")
    scale: float = Field(
        1.0, gt=0, description="Every term is multiplied by this (1: the paper's reading). "
        "A positive scale leaves the optimal policy unchanged but shrinks returns, and so "
        "the value loss that shares the CNN and the gradient-norm clip with the policy.")


def pass_reward(index: int, n_passages: int, cfg: RewardConfig) -> float:
    """r1 for passing passage ``index`` (0-based) of ``n_passages`` (eq. 18)."""
    if n_passages <= 1:
        return cfg.pass_reward_start
    step = (cfg.pass_reward_end - cfg.pass_reward_start) / (n_passages - 1)
    return cfg.pass_reward_start + index * step


def inside_cube(dx: float, dy: float, dz: float, cfg: RewardConfig) -> bool:
    h = cfg.cube_size / 2
    return abs(dx) <= h and abs(dy) <= h and abs(dz) <= h


def centre_reward(dx: float, dy: float, dz: float, cfg: RewardConfig) -> float:
    """r2 from the offset (dx, dy, dz) of the drone to the current passage centre (eq. 19)."""
    if inside_cube(dx, dy, dz, cfg):
        ay, az = max(abs(dy), cfg.delta_floor), max(abs(dz), cfg.delta_floor)
        return cfg.inside_scale * min(math.sqrt(1.0 / ay + 1.0 / az), cfg.inside_cap)
    return -cfg.outside_scale * math.sqrt(math.hypot(dy, dz))
