"""``drone.speed_scale`` K: the same path per action, flown faster (issue 39).

K multiplies the forward, lateral and vertical speeds, divides the action period and
multiplies the physics rate, so that each action covers the same path with the same sub-steps;
what changes is the dynamics (the accelerations needed grow as K^2)."""

from __future__ import annotations

import numpy as np
import pytest
from helpers import LEVELS, passnav
from test_cli_train_eval import one_line_error

from passnav.analysis import speed as flyability
from passnav.envs.passage_nav import PassageNavEnv
from passnav.evaluation.evaluate import env_overrides
from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DroneConfig, command_velocity
from passnav.sim.world import World
from passnav.teachers.scripted import ScriptedTeacher

BODIES = ("sphere", "quadrotor")


def drone(model: str, k: float) -> DroneConfig:
    return DroneConfig(model=model, speed_scale=k)


def path_per_action(model: str, k: float, action, actions: int) -> np.ndarray:
    """Displacement (actions, 3) of each action, a fixed command held from level flight at
    the cruise speed, in calm air in an empty world."""
    cfg = drone(model, k)
    world = World(cfg, CameraConfig())
    world.reset_drone(np.array([0.0, 0.0, 2.0]), np.array([cfg.cruise_speed, 0.0, 0.0]))
    out = [world.position]
    for _ in range(actions):
        collided, _ = world.fly(command_velocity(np.asarray(action, float), cfg))
        assert not collided
        out.append(world.position)
    world.close()
    return np.diff(np.array(out), axis=0)


@pytest.mark.parametrize("model", BODIES)
def test_k_scales_the_speeds_and_the_action_period_together(model):
    one, two = drone(model, 1.0), drone(model, 2.0)
    assert two.cruise_speed == 2 * one.cruise_speed == 0.8
    assert two.speed_limits == (1.2, 1.2) and one.speed_limits == (0.6, 0.6)
    assert two.action_period == one.action_period / 2 == 0.25
    assert two.substeps == one.substeps and two.sim_hz == 2 * one.sim_hz
    np.testing.assert_allclose(command_velocity(np.array([0.5, -1.0]), two),
                               2 * command_velocity(np.array([0.5, -1.0]), one))


@pytest.mark.parametrize("model", BODIES)
def test_the_path_per_action_is_the_same_at_k_1_and_2_for_a_fixed_command(model):
    a1, a2 = (path_per_action(model, k, (0.6, -0.3), 24) for k in (1.0, 2.0))
    # settled (the last 8 actions): each action covers the same metres, forward and across
    np.testing.assert_allclose(a2[-8:], a1[-8:], atol=2e-3)
    np.testing.assert_allclose(a1[-1], [0.2, 0.6 * 0.6 * 0.5, -0.3 * 0.6 * 0.5], atol=2e-3)
    # ...but not the first: reaching the new velocity takes the same seconds, so at K = 2
    # a larger share of the action is spent on the way there: the dynamics changed
    assert abs(a2[0, 1] - a1[0, 1]) > 5e-3


def test_k_is_recorded_only_when_it_is_not_1():
    assert "speed_scale" not in DroneConfig().model_dump()  # older configs stay as they were
    assert "speed_scale" not in DroneConfig(model="quadrotor").model_dump()
    dumped = DroneConfig(model="quadrotor", speed_scale=2).model_dump()
    assert dumped["speed_scale"] == 2.0
    assert DroneConfig.model_validate(dumped).speed_scale == 2.0


def test_the_teacher_gives_the_same_action_for_the_same_offset_at_any_k():
    teacher = ScriptedTeacher({"closing_time": 1.5, "lookahead": "blend"})
    actions = []
    for k in (1.0, 2.0, 4.0):
        env = PassageNavEnv(str(LEVELS / "main"), config={"drone": {"speed_scale": k}})
        env.reset(seed=3)
        actions.append(teacher(env))
        env.close()
    np.testing.assert_allclose(actions[1], actions[0], rtol=1e-12)
    np.testing.assert_allclose(actions[2], actions[0], rtol=1e-12)
    assert np.any(np.abs(actions[0]) > 0.05)  # a real offset, not a zero action


def test_gusts_come_as_often_per_second_at_any_k():
    env1 = PassageNavEnv(str(LEVELS / "main"))
    env2 = PassageNavEnv(str(LEVELS / "main"), config={"drone": {"speed_scale": 2.0}})
    p = env1.config.disturbances.gust_probability
    assert env1._gust_chance == p  # exactly: K = 1 draws as before
    assert (1 - env2._gust_chance) ** 2 == pytest.approx(1 - p)  # two actions: one 0.5 s
    env1.close()
    env2.close()


def test_an_episode_at_k_2_has_the_k_1_step_limit_and_flies_twice_as_fast():
    envs = {k: PassageNavEnv(str(LEVELS / "main"),
                             config={"drone": {"model": "sphere", "speed_scale": k}})
            for k in (1.0, 2.0)}
    for env in envs.values():
        env.reset(seed=5)
    assert envs[1.0].step_limit == envs[2.0].step_limit
    _, _, _, _, i1 = envs[1.0].step(np.zeros(2))
    _, _, _, _, i2 = envs[2.0].step(np.zeros(2))
    assert i2["velocity"][0] == pytest.approx(2 * i1["velocity"][0], rel=1e-6)
    assert i2["position"][0] == pytest.approx(i1["position"][0], abs=1e-6)  # same path
    for env in envs.values():
        env.close()


def test_speed_options_refuse_bad_values_in_one_line(tmp_path):
    assert env_overrides(speed=2.0) == {"drone": {"speed_scale": 2.0}}
    assert env_overrides() == {}
    one_line_error(passnav("eval", "--speed", "0", "--sets", "1", "--episodes", "1"),
                   "--speed", "0")
    one_line_error(passnav("eval", "--speed", "9", "--sets", "1", "--episodes", "1"),
                   "--speed", "9")


def test_the_flyability_probe_flies_the_same_episode_as_eval():
    """``passnav analyze speed`` (passnav.analysis.speed) watches every physics step of the
    quadrotor: its wrapped flight must be the one ``passnav eval`` flies, contact checks
    included."""
    mod = flyability
    tracks = []
    for probed in (False, True):
        env = PassageNavEnv(str(LEVELS / "main"), config={
            "drone": {"model": "quadrotor", "speed_scale": 4.0},
            "disturbances": {"wind_accel": 1.0}})
        probe = mod.Probe(env) if probed else None
        teacher = ScriptedTeacher(mod.TEACHER)
        env.reset(seed=11)
        track = []
        for _ in range(60):
            a = teacher(env)
            if probe is not None:
                probe.before(command_velocity(a, env.config.drone))
            _, _, term, trunc, info = env.step(a)
            track.append(info["position"])
            if term or trunc:
                break
        tracks.append(np.array(track))
        env.close()
    np.testing.assert_array_equal(tracks[0], tracks[1])
    assert len(tracks[0]) < 60  # K = 4 with the path-invariant law: it crashes (the table's)


def test_a_failure_is_the_dynamics_only_where_k_1_flies_it():
    cause = flyability.cause
    ok, bad = {"success": True}, {"success": False, "tilted": False, "saturated": False}
    assert cause(ok, ok) is None
    assert cause(bad, bad) == "geometry"
    assert cause(bad, ok) == "lag"
    assert cause({**bad, "saturated": True}, ok) == "saturation"
    assert cause({**bad, "saturated": True, "tilted": True}, ok) == "tilt limit"


def test_the_2026_12_24_k2_pilot_is_the_cli_recipe_of_its_day_and_the_picked_seed():
    """policies/dagger_quad1224_k2_sNNNN: the seed the rule picks on the runs' own validation
    corridors, trained as `passnav train --curriculum --drone quadrotor --speed 2` trained on
    2026-12-24 (today's preset with that day's wind and body)."""
    from helpers import QUAD_1224_RECIPE, ROOT, recorded_run_config

    from passnav.training.config import resolve_run
    from passnav.training.selection import pick_run

    seed, _, _ = pick_run(sorted((ROOT / "docs/data/speed_scale/pilot_k2").glob("s[0-9]*")))
    folder = ROOT / f"policies/dagger_quad1224_k2_s{seed}"
    saved = recorded_run_config(folder / "policy.pt")
    cli = resolve_run(None, None, {"curriculum.kind": "random", "env.drone.model": "quadrotor",
                                   "env.drone.speed_scale": 2.0, "run.seed": seed,
                                   **QUAD_1224_RECIPE})
    assert saved.env.drone.speed_scale == 2.0 and saved.env.drone.model == "quadrotor"
    assert saved.model_dump(exclude={"offpolicy"}) == cli.model_dump(exclude={"offpolicy"})
    assert (folder / "README.md").is_file()


# (the 2026-12-24 body's K = 2 pilot, a history pilot, is not re-flown against its card: see
# tests/test_quadrotor_pilot.py; the faithful body's K = 2 option is, below)


def test_the_shipped_k2_pilot_is_the_default_recipe_at_k_2():
    """policies/dagger_quad_k2_s2024 (the faithful body's K = 2 option, one seed): trained as
    `passnav train --curriculum --speed 2 --seed 2024` trained on 2026-12-25 (today's recipe
    with the fit in fp32 and a validation every round), on today's default body."""
    from helpers import QUAD_FP32_RECIPE, ROOT, recorded_run_config

    from passnav.envs.config import EnvConfig
    from passnav.rl.checkpoint import policy_config
    from passnav.training.config import resolve_run

    folder = ROOT / "policies/dagger_quad_k2_s2024"
    saved = recorded_run_config(folder / "policy.pt")
    cli = resolve_run(None, None, {"curriculum.kind": "random", "env.drone.speed_scale": 2.0,
                                   "run.seed": 2024, **QUAD_FP32_RECIPE})
    assert saved.model_dump(exclude={"offpolicy"}) == cli.model_dump(exclude={"offpolicy"})
    drone = policy_config(folder / "policy.pt")["env"]["drone"]
    assert drone == {**EnvConfig().drone.model_dump(), "speed_scale": 2.0}
    assert (folder / "README.md").is_file()


@pytest.mark.slow
def test_the_shipped_k2_pilot_flies_main_at_k_2_as_its_card_says():
    from helpers import ROOT, reproduce_first_set

    folder = ROOT / "policies/dagger_quad_k2_s2024"
    got = reproduce_first_set(folder.relative_to(ROOT) / "policy.pt",
                              folder.relative_to(ROOT) / "eval_3x100.json", "levels/main")
    assert got["success"] >= 0.99
