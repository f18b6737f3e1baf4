"""The physics sub-step count (40 Hz, 20 sub-steps an action since 2026-12-15): no wall is
ever jumped, and flights stay within a stated tolerance of the 240 Hz flight before it.

The numbers behind the choice are ``benchmarks/substeps.py``'s
(``docs/data/speed/substeps.json``, docs/results.md "Faster trainers").
"""

from __future__ import annotations

import numpy as np
import pytest

from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.writers import write_level
from passnav.sim.bodies.sphere import response_gain
from passnav.sim.checks import solid_point
from passnav.sim.drone import DroneConfig, command_velocity
from passnav.sim.world import open_loop_flight

#: The flight before 2026-12-15, the reference of the tolerance.
LEGACY = {"physics_hz": 240, "response": "euler"}
#: Stated tolerance: after every action, the default flight is within this of the legacy one.
TOLERANCE_M = 0.01


def test_default_is_40_hz_exact_gain():
    cfg = DroneConfig(model="sphere")
    assert (cfg.physics_hz, cfg.substeps, cfg.response) == (40, 20, "exact")
    # the exact gain decays an unclipped error by exp(-dt / tau) a sub-step, at any rate
    for hz in (10, 40, 240):
        c = DroneConfig(physics_hz=hz)
        gain = response_gain(c.settings, c.sim_hz)
        assert 1 - gain / hz == pytest.approx(np.exp(-1 / (hz * c.response_time)))
    legacy = DroneConfig(**LEGACY)
    assert response_gain(legacy.settings, legacy.sim_hz) == pytest.approx(1 / 0.15)


def _open_loop(drone: dict, seed: int) -> np.ndarray:
    """100 random actions (full-swing steps held 1-4 actions), with a gust on every sub-step."""
    return open_loop_flight(DroneConfig(model="sphere", **drone), seed, 100,
                            np.array([0.0, 0.3, -0.2]))


@pytest.mark.parametrize("seed", [0, 7])
def test_trajectories_stay_within_tolerance_of_the_240_hz_flight(seed):
    new, old = _open_loop({}, seed), _open_loop(LEGACY, seed)
    deviation = np.linalg.norm(new - old, axis=1)
    assert deviation.max() < TOLERANCE_M, deviation.max()
    assert np.abs(new[-1] - new[0]).max() > 1.0  # it really flew (not a frozen drone)
    # the Euler gain at 40 Hz would not meet the tolerance: the exact gain is what buys it
    euler = _open_loop({"physics_hz": 40, "response": "euler"}, seed)
    assert np.linalg.norm(euler - old, axis=1).max() > deviation.max()


def _thin_level(tmp_path, thickness: float, shape: str):
    cfg = GeneratorConfig(walls=1, shape=shape, wall_thickness=thickness, textures=False,
                          passage_size=(1.2, 1.2), lateral_offset=(1.0, 1.0),
                          vertical_offset=(0.0, 0.0), seed=3)
    out = tmp_path / f"wall_{shape}_{thickness}"
    return write_level(layout(cfg, 0, name=out.name), out, with_map=False,
                       sphere_subdivisions=cfg.sphere_subdivisions)


@pytest.mark.parametrize("thickness,shape", [(0.001, "cube"), (0.3, "sphere"), (1.0, "cube")])
def test_no_wall_is_jumped(tmp_path, thickness, shape):
    """Validation allows any thickness > 0; a 1 mm slab (hollow: a body wholly inside a
    triangle mesh touches nothing), the default 0.3 m and a 1 m slab thicker than the drone
    are hit at every sub-step phase, at the drone's top speed and with a gust."""
    level = _thin_level(tmp_path, thickness, shape)
    env = PassageNavEnv(level=level, randomize_start=False, drone={"model": "sphere"})
    env.reset(seed=0)
    world, cfg = env.world, env.config.drone
    wall = level.walls[0]
    y, z = solid_point(level, 0)
    front = wall.x - wall.thickness / 2 - cfg.radius  # centre x at first touch
    per_substep = cfg.forward_speed / cfg.physics_hz
    for phase in np.linspace(0.0, 1.0, 9):
        for vy in (-1.0, 0.0, 1.0):  # straight in, and sliding sideways at full speed
            start = front - 0.3 - phase * per_substep
            world.reset_drone(np.array([start, y, z]), np.array([cfg.forward_speed, 0, 0]))
            hit = False
            for _ in range(10):
                hit, _ = world.fly(command_velocity(np.array([vy, 0.0]), cfg),
                                   np.array([0.0, 0.5, 0.5]))
                if hit or world.position[0] > wall.x + 1.0:
                    break
            assert hit, (thickness, phase, vy, world.position)
            # stopped at the first contact: the centre is less than one sub-step past touch
            assert world.position[0] < front + per_substep * 1.5 + 1e-3, world.position
    env.close()
