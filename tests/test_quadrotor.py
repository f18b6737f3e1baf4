"""The quadrotor body: physics with numbers in it (hover, step response, saturation, symmetry,
wind), its camera, its collision shape, its config and its env (info, check_env)."""

from __future__ import annotations

import json
import math
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from helpers import LEVELS, ROOT, passnav
from test_cli_train_eval import one_line_error
from typer.testing import CliRunner

from passnav.cli import app
from passnav.core.errors import PassnavError
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.model import Appearance, Corridor, Level, Passage, StartRegion, Wall
from passnav.levels.writers import write_level
from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DroneConfig, command_velocity, with_model
from passnav.sim.quadrotor import GRAVITY, Airframe, QuadrotorConfig, QuadrotorDynamics
from passnav.sim.world import World

QUAD = {"drone": {"model": "quadrotor"}}


def flight(v_cmd, seconds: float, *, velocity=(0.4, 0.0, 0.0), wind=None, cfg=None):
    """Fly ``v_cmd`` for ``seconds`` from level flight at z = 2 m; per physics step the time,
    position (3,), velocity (3,), attitude (3,) and motor commands (4,)."""
    dyn = QuadrotorDynamics(cfg or QuadrotorConfig())
    dyn.reset((0.0, 0.0, 2.0), velocity)
    rows = []
    for k in range(round(seconds / dyn.dt)):
        dyn.fly(v_cmd, 1, wind)
        rows.append(((k + 1) * dyn.dt, list(dyn.position), list(dyn.velocity),
                     list(dyn.attitude), list(dyn.outputs)))
    return rows


def test_airframe_is_airsims_generic_quad():
    fr = Airframe.from_config(QuadrotorConfig())
    assert fr.max_thrust == pytest.approx(4.179446, abs=1e-5)  # RotorParams.hpp's max_thrust
    assert fr.max_torque == pytest.approx(0.055562, abs=1e-5)  # and max_torque
    assert fr.thrust_to_weight == pytest.approx(1.704, abs=1e-3)
    assert fr.hover_throttle == pytest.approx(0.5868, abs=1e-4)
    # the box (0.78 kg) plus four 55 g motors at the arm ends, as AirSim computes it
    assert fr.inertia == pytest.approx((0.0067212, 0.0080407, 0.0142789), abs=1e-6)
    assert fr.cross_section_radius == pytest.approx(0.2768, abs=1e-3)


def test_hover_holds_its_position_for_30_s():
    rows = flight((0.0, 0.0, 0.0), 30.0, velocity=(0.0, 0.0, 0.0))
    drift = max(np.linalg.norm(np.subtract(r[1], (0.0, 0.0, 2.0))) for r in rows)
    assert drift < 1e-3  # stated: 1 mm in 30 s, in calm air
    assert max(abs(a) for r in rows for a in r[3]) < 1e-4  # level all along
    assert all(o == pytest.approx(0.5868, abs=1e-3) for o in rows[-1][4])  # the hover throttle


def test_hover_recovers_from_a_push_and_settles_level():
    rows = flight((0.0, 0.0, 0.0), 10.0, velocity=(0.3, -0.3, 0.2))
    _, pos, vel, att, _ = rows[-1]
    assert np.linalg.norm(vel) < 1e-3 and max(map(abs, att)) < 1e-3
    assert abs(pos[2] - 2.0) < 0.1  # the vertical loop's integral brings the height back


def test_lateral_step_response_time_overshoot_and_tilt():
    rows = flight((0.4, 0.6, 0.0), 4.0)
    t = np.array([r[0] for r in rows])
    vy = np.array([r[2][1] for r in rows])
    roll = np.array([r[3][0] for r in rows])
    t90 = t[np.argmax(vy >= 0.9 * 0.6)]
    assert 0.8 <= t90 <= 1.2  # stated: 90 % of a 0.6 m/s step in 1.0 s (AirSim's cascade)
    overshoot = vy.max() / 0.6 - 1
    assert 0.05 <= overshoot <= 0.18  # stated: 12 %
    accel = np.gradient(vy, t)
    i = int(np.argmax(accel))
    # a quadrotor accelerates by tilting: roll = -atan(a_y / g) (a negative roll pushes +y)
    assert roll[i] == pytest.approx(-math.atan(accel[i] / GRAVITY), abs=math.radians(0.3))
    assert math.degrees(-roll.min()) == pytest.approx(4.05, abs=0.3)
    # and as the velocity overshoots, the body rolls the other way to brake
    assert roll[vy.argmax():].max() > math.radians(0.3)


def test_left_right_and_up_down_are_symmetric():
    left, right = flight((0.4, 0.6, 0.0), 2.0), flight((0.4, -0.6, 0.0), 2.0)
    for a, b in zip(left, right):
        assert a[1][1] == pytest.approx(-b[1][1], abs=1e-9)  # y mirrored
        assert a[3][0] == pytest.approx(-b[3][0], abs=1e-9)  # roll mirrored
        assert a[1][2] == pytest.approx(b[1][2], abs=1e-9)  # same height
    up, down = flight((0.4, 0.0, 0.6), 2.0), flight((0.4, 0.0, -0.6), 2.0)
    rise, fall = up[-1][1][2] - 2.0, 2.0 - down[-1][1][2]
    assert rise == pytest.approx(fall, rel=0.02)  # gravity is compensated, within 2 %
    assert up[-1][2][2] == pytest.approx(0.6, abs=0.01)
    assert down[-1][2][2] == pytest.approx(-0.6, abs=0.01)


def test_rotor_saturation_limits_the_acceleration():
    fr = Airframe.from_config(QuadrotorConfig())
    rows = flight((0.0, 0.0, 20.0), 1.0, velocity=(0.0, 0.0, 0.0))
    t = np.array([r[0] for r in rows])
    az = np.gradient([r[2][2] for r in rows], t)
    limit = 4 * fr.max_thrust / fr.mass - GRAVITY  # all four rotors at full thrust: 6.91
    assert az.max() == pytest.approx(limit, rel=0.01)
    assert all(o == 1.0 for o in rows[-1][4])
    # sideways the tilt limit (pi / 5.5) caps it: about g tan(32.7 deg), height kept
    rows = flight((0.0, 20.0, 0.0), 2.0, velocity=(0.0, 0.0, 0.0))
    ay = np.gradient([r[2][1] for r in rows], [r[0] for r in rows])
    assert ay.max() <= GRAVITY * math.tan(math.pi / 5.5) + 0.05
    assert ay.max() > 5.5
    assert -min(r[3][0] for r in rows) <= math.pi / 5.5 + math.radians(1.0)
    assert abs(rows[-1][1][2] - 2.0) < 0.05


def test_wind_is_a_force_the_controller_leans_into():
    rows = flight((0.4, 0.0, 0.0), 10.0, wind=(0.0, 1.0, 0.0))
    _, pos, vel, att, _ = rows[-1]
    kv = QuadrotorConfig().velocity_gain
    assert vel[1] == pytest.approx(1.0 / (kv * GRAVITY), rel=0.02)  # P-only drift, 0.51 m/s
    assert att[0] == pytest.approx(math.atan(1.0 / GRAVITY), abs=math.radians(0.2))
    assert pos[2] == pytest.approx(2.0, abs=1e-3)


def test_the_physics_rate_is_within_1_cm_of_a_fine_reference():
    fine, chosen = QuadrotorConfig(physics_hz=4000), QuadrotorConfig()
    a = flight((0.4, 0.6, -0.3), 3.0, cfg=fine)[-1][1]
    b = flight((0.4, 0.6, -0.3), 3.0, cfg=chosen)[-1][1]
    assert np.linalg.norm(np.subtract(a, b)) < 0.01


def test_a_hard_command_then_release_rolls_one_way_then_the_other_and_settles():
    def rolls(sign: float) -> list[float]:
        env = PassageNavEnv(str(LEVELS / "main" / "level_000"), config={**QUAD,
                                                                       "randomize_start": False})
        env.reset(seed=3)
        out = []
        for k in range(12):
            *_, info = env.step(np.array([sign if k < 2 else 0.0, 0.0]))
            out.append(float(info["attitude"][0]))
            assert info["rotor_commands"].shape == (4,)
            assert info["position"].shape == info["velocity"].shape == (3,)
        env.close()
        return out

    left, right = rolls(1.0), rolls(-1.0)
    assert left[0] < -math.radians(2)  # accelerating toward +y: rolled right (negative)
    assert max(left[2:6]) > math.radians(2)  # released: rolled the other way to brake
    assert abs(left[-1]) < math.radians(1.0)  # calm air: it settles level
    assert left == pytest.approx([-r for r in right], abs=1e-9)


def test_the_camera_rolls_with_the_body():
    level = PassageNavEnv(str(LEVELS / "main" / "level_000")).levels[0]
    quad = World(DroneConfig(model="quadrotor"), CameraConfig())
    sphere = World(DroneConfig(), CameraConfig())
    for w in (quad, sphere):
        w.use_level(level)
    pos = np.array([0.5, 0.2, 1.8])
    quad.reset_drone(pos, np.zeros(3))
    level_view, _ = quad.render()
    phi = 0.3
    quad.quad.quaternion = [math.cos(phi / 2), math.sin(phi / 2), 0.0, 0.0]  # roll phi
    rolled, _ = quad.render()
    assert np.mean(np.abs(rolled.astype(int) - level_view.astype(int))) > 5
    # the same view as a camera at the quadrotor's nose rolled by phi about its axis
    nose = QuadrotorConfig().body_box[0] / 2 + 0.01
    eye = pos + [nose - sphere.drone_cfg.radius * 1.05, 0.0, 0.0]
    expected, _ = sphere.render(roll=phi, position=eye)
    assert np.mean(np.abs(rolled.astype(int) - expected.astype(int))) < 1.0
    quad.close()
    sphere.close()


def _narrow_level(tmp_path, start_y: float):
    """One wall with a 0.6 m square passage at y = 0 and a start ``start_y`` off its centre."""
    level = Level(name="narrow", corridor=Corridor(length=8.0, width=4.0, height=4.0),
                  start=StartRegion(x=0.0, y=(start_y, start_y), z=(2.0, 2.0)), exit_x=5.0,
                  walls=[Wall(x=2.5, thickness=0.3, appearance=Appearance(shade=0.3),
                              passage=Passage(shape="cube", y=0.0, z=2.0, size=0.6),
                              mesh="meshes/wall_00.obj")])
    return write_level(level, tmp_path / "narrow", with_map=False)


def test_a_passage_the_sphere_clears_but_the_arms_hit(tmp_path):
    # the env refuses this level for the quadrotor (too narrow, next test): fly the worlds
    level = _narrow_level(tmp_path, 0.04)  # sphere edge at 0.29 < 0.3; rotor rim at 0.315
    outcomes = {}
    for drone in (DroneConfig(), DroneConfig(model="quadrotor")):
        world = World(drone, CameraConfig())
        world.use_level(level)
        world.reset_drone(np.array([0.0, 0.04, 2.0]), np.array([0.4, 0.0, 0.0]))
        hit = False
        while not hit and world.position[0] < level.exit_x:
            hit, _ = world.fly(command_velocity(np.zeros(2), drone))
        outcomes[drone.model] = (hit, float(world.position[0]))
        world.close()
    assert outcomes["sphere"][0] is False and outcomes["sphere"][1] >= level.exit_x
    hit, x = outcomes["quadrotor"]
    assert hit and 2.5 - 0.15 - 0.3 < x < 2.5  # it hit the wall's face, rotors first


def test_a_level_too_narrow_for_the_quadrotor_is_a_clear_error(tmp_path):
    env_level = Level(name="tight", corridor=Corridor(length=8.0, width=4.0, height=4.0),
                      start=StartRegion(x=0.0, y=(0.0, 0.0), z=(2.0, 2.0)), exit_x=5.0,
                      walls=[Wall(x=2.5, thickness=0.3, appearance=Appearance(shade=0.3),
                                  passage=Passage(shape="cube", y=0.0, z=2.0, size=0.62),
                                  mesh="meshes/wall_00.obj")])
    level = write_level(env_level, tmp_path / "tight", with_map=False)
    PassageNavEnv(level).close()  # the sphere fits (0.6 m needed)
    with pytest.raises(PassnavError, match=r"walls.0.passage.size: .* too narrow .*quadrotor"):
        PassageNavEnv(level, config=QUAD)


def test_config_errors_name_the_field_and_value():
    with pytest.raises(PassnavError, match=r"drone: .*response_time: 0.2 is a sphere setting"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"model": "quadrotor", "response_time": 0.2}})
    with pytest.raises(PassnavError, match=r"quadrotor: settings of the quadrotor, but model "
                       "is sphere"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"quadrotor": {"mass": 1.2}}})
    with pytest.raises(PassnavError, match=r"drone.model: .*got 'hexa'"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"), config={"drone": {"model": "hexa"}})
    with pytest.raises(PassnavError, match=r"camera_tilt_gain: 0.1 is the sphere's stand-in"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={**QUAD, "disturbances": {"camera_tilt_gain": 0.1}})
    with pytest.raises(PassnavError, match=r"quadrotor.mass: .* more than four rotors"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"model": "quadrotor", "quadrotor": {"mass": 2.0}}})


def test_a_sphere_config_dumps_as_before_and_a_quadrotor_round_trips():
    sphere = DroneConfig().model_dump()
    assert "model" not in sphere and "quadrotor" not in sphere  # recorded configs unchanged
    quad = DroneConfig(model="quadrotor").model_dump()
    assert "radius" not in quad and quad["quadrotor"]["mass"] == 1.0
    assert DroneConfig.model_validate(quad) == DroneConfig(model="quadrotor")
    env = {"drone": {**sphere, "response_time": 0.3}, "frame_stack": 3}
    moved = with_model(env, "quadrotor")
    assert moved["drone"] == {"forward_speed": 0.4, "max_lateral_speed": 0.6,
                              "max_vertical_speed": 0.6, "action_duration": 0.5,
                              "model": "quadrotor"}


def test_check_env_is_clean_on_the_quadrotor():
    env = gym.make("passnav/PassageNav-v0", level=str(LEVELS / "main"), config=QUAD,
                   render_mode="rgb_array")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    assert not [str(w.message) for w in caught]


def test_the_chase_view_captions_the_bodys_roll_and_pitch():
    """A video of the quadrotor says how tilted the body (and so the camera) is: the chase
    panel's top band is dark with light text on the quadrotor, and is not on the sphere."""
    frames = {}
    for name, cfg in (("quad", QUAD), ("sphere", {})):
        env = PassageNavEnv(str(LEVELS / "main"), config=cfg, render_mode="rgb_array")
        env.reset(seed=3)
        for a in (1.0, 1.0, -1.0):  # a lateral reversal: the quadrotor rolls
            env.step(np.array([a, 0.0]))
        frames[name] = env.render()
        env.close()
    band = frames["quad"][:14, 250:]
    assert frames["quad"].shape == frames["sphere"].shape == (250, 500, 3)
    assert np.median(band) <= 20 and band.max() >= 200  # the band, and its text
    assert np.median(frames["sphere"][:14, 250:]) > 20


def test_the_same_seed_flies_the_same_quadrotor_episode():
    def episode(seed):
        env = PassageNavEnv(str(LEVELS / "main"), config={**QUAD, "disturbances":
                                                          {"wind_accel": 1.0}})
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for _ in range(15):
            obs, r, *_ = env.step(np.array([0.5, -0.3]))
            out.append(obs)
        env.close()
        return np.stack(out)

    a, b, c = episode(7), episode(7), episode(8)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_eval_flies_a_sphere_pilot_on_the_quadrotor_and_says_so(tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    r = CliRunner().invoke(app, ["eval", "--drone", "quadrotor", "--levels", "levels/main",
                                 "--sets", "1", "--episodes", "2", "--workers", "1",
                                 "--out", str(tmp_path / "e")])
    assert r.exit_code == 0, r.output
    assert "quadrotor (trained on the sphere: zero-shot)" in " ".join(r.output.split())
    meta = json.loads((tmp_path / "e.json").read_text())["meta"]
    assert (meta["drone_model"], meta["trained_drone_model"]) == ("quadrotor", "sphere")
    assert meta["drone"]["model"] == "quadrotor" and "physics_hz" not in meta["drone"]


def test_drone_options_refuse_bad_input_in_one_line(tmp_path):
    one_line_error(passnav("eval", "--drone", "hexa", "--sets", "1", "--episodes", "1"),
                   "--drone", "hexa")
    one_line_error(passnav("eval", "--drone", "quadrotor", "--tilt", "0.1", "--sets", "1",
                           "--episodes", "1"), "--tilt", "quadrotor")
    narrow = _narrow_level(tmp_path, 0.0)
    r = passnav("levels", "validate", "--drone", "quadrotor", narrow.root)
    assert r.returncode == 1 and "too narrow" in r.stdout + r.stderr
    assert passnav("levels", "validate", narrow.root).returncode == 0  # the sphere fits
    one_line_error(passnav("generate", "--drone", "quadrotor", "--passage-size", "0.62", "0.64",
                           "--out", tmp_path / "g"), "passage.size", "too narrow")
