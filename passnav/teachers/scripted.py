"""The scripted teacher: a proportional pilot on the drone's true position.

It steers the drone's lateral and vertical velocity toward a target point in the y-z plane:

    action = clip((target - position) / (v_max * closing_time), -1, 1)        (2,)

``closing_time`` is the time in which the commanded velocity would close the offset (at
``drone.speed_scale`` K, ``closing_time / K`` with K times the speed limits: the same action
for the same offset, so the teacher's path is the same at every K; only the flight differs). At 0.5 s
(the historical feasibility pilot, ``TeacherConfig(closing_time=0.5)``) it saturates whenever
the drone is more than 0.3 m off-centre, a near bang-bang law; at 1.5 s (the default) it is
proportional over +-0.9 m, which a camera student imitates far better (docs/results.md,
"A teacher for the camera pilot").

With ``angle_gain`` c the closing time grows with the distance d to the next wall,
``max(closing_time, d / (c * forward speed))``: far from the wall the action is ``c * speed *
tan(bearing) / v_max``, a function of the passage's bearing alone (what the camera sees; the
metric offset needs the distance, which a 50-px frame gives only through the hole's size,
and passages differ 2.3x in size), and the offset closes like d^c on the way in.

The target is the next unpassed passage's centre. ``lookahead`` says what happens once a wall
is passed (the drone's centre beyond the wall's mid-plane):

* ``next``: the target jumps to the next passage at once;
* ``blend``: the target stays on the passed passage until the drone has cleared the slab
  (half its thickness plus the drone's half length), then slides linearly to the next passage over
  ``blend_distance`` metres, so the drone does not clip the passage's back edge;
* ``corner``: while the drone is inside a wall's slab (its centre within half the thickness
  plus its radius of the wall's mid-plane) the target is the point of that passage's safe
  opening (the opening less the drone's radius and ``corner_margin``: a square for a cube, a
  disc for a sphere) nearest the next passage's centre; elsewhere it is the next unpassed
  passage's centre. It starts the shift to the next passage as early as the walls allow.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from passnav.teachers.config import TeacherConfig

if TYPE_CHECKING:
    from passnav.envs.passage_nav import PassageNavEnv


class ScriptedTeacher:
    """``teacher(env) -> action (2,)`` in [-1, 1] from the env's privileged state.

    Args:
        config: a :class:`TeacherConfig` (or a dict of its fields); None: the defaults.
    """

    def __init__(self, config: TeacherConfig | dict | None = None) -> None:
        self.config = (config if isinstance(config, TeacherConfig)
                       else TeacherConfig.model_validate(config or {}))

    def target(self, env: PassageNavEnv) -> np.ndarray:
        """The (y, z) point the teacher steers to, m, shape (2,)."""
        u = env.unwrapped
        walls = u.level.walls
        i = min(u.passages_passed, len(walls) - 1)
        nxt = np.array([walls[i].passage.y, walls[i].passage.z])
        if self.config.lookahead == "corner":
            return self._corner_target(u, nxt)
        if self.config.lookahead == "next" or u.passages_passed == 0:
            return nxt
        prev_wall = walls[u.passages_passed - 1]
        prev = np.array([prev_wall.passage.y, prev_wall.passage.z])
        clear = prev_wall.x + prev_wall.thickness / 2 + u.config.drone.half_extent[0]
        s = np.clip((u.drone_position[0] - clear) / self.config.blend_distance, 0.0, 1.0)
        return prev + s * (nxt - prev)

    def _corner_target(self, u, nxt: np.ndarray) -> np.ndarray:
        """``corner``: inside wall j's slab, aim at the point of passage j's safe opening
        nearest passage j + 1's centre; else at the next unpassed passage's centre."""
        walls, x, drone = u.level.walls, u.drone_position[0], u.config.drone
        radius, reach = drone.cross_section_radius, drone.half_extent[0]
        for j in (u.passages_passed - 1, u.passages_passed):
            if not 0 <= j < len(walls) - 1:
                continue
            w = walls[j]
            if abs(x - w.x) >= w.thickness / 2 + reach:
                continue
            here = np.array([w.passage.y, w.passage.z])
            there = np.array([walls[j + 1].passage.y, walls[j + 1].passage.z])
            slack = max(w.passage.opening(w.thickness) / 2 - radius - self.config.corner_margin,
                        0.0)
            delta = there - here
            if w.passage.shape == "cube":
                delta = np.clip(delta, -slack, slack)
            elif np.linalg.norm(delta) > slack:
                delta = delta * (slack / np.linalg.norm(delta))
            return here + delta
        return nxt

    def __call__(self, env: PassageNavEnv) -> np.ndarray:
        u = env.unwrapped
        d = u.config.drone
        err = self.target(env) - u.drone_position[1:3]
        # at speed_scale K the limits are K times higher and the closing time 1/K as long:
        # the same action for the same offset, so the teacher's path is K's for every K
        v_max = np.array(d.speed_limits)
        return np.clip(err / (v_max * self.closing_time(u)), -1.0, 1.0)

    def closing_time(self, u: PassageNavEnv) -> float:
        """The closing time of this step, s: ``closing_time / K``, or with ``angle_gain`` c at
        least the distance to the next wall's entry face over c times the forward speed."""
        d = u.config.drone
        base = self.config.closing_time / d.speed_scale
        if self.config.angle_gain is None:
            return base
        walls = u.level.walls
        w = walls[min(u.passages_passed, len(walls) - 1)]
        ahead = w.x - w.thickness / 2 - u.drone_position[0]
        return max(base, ahead / (self.config.angle_gain * d.cruise_speed))


def scripted_action(env: PassageNavEnv) -> np.ndarray:
    """The historical feasibility pilot (closing time 0.5 s, lookahead ``next``): action (2,)."""
    return _FULL_GAIN(env)


_FULL_GAIN = ScriptedTeacher(TeacherConfig(closing_time=0.5))
