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
from passnav.cli.common import shipped_policy
from passnav.core.errors import PassnavError
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.model import Appearance, Corridor, Level, Passage, StartRegion, Wall, load_level
from passnav.levels.writers import write_level
from passnav.sim.bodies.quadrotor import GRAVITY, Airframe, QuadrotorConfig, QuadrotorDynamics
from passnav.sim.camera import CameraConfig
from passnav.sim.drone import DroneConfig, command_velocity, with_model
from passnav.sim.world import World

QUAD = {"drone": {"model": "quadrotor"}}
SPHERE = {"drone": {"model": "sphere"}}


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


#: simple_flight as read (docs/environment.md, ../DESIGN.md): forward 0.4 m/s, lateral step
#: 0 -> 0.6 m/s held 1 s: vy at 0.5 s / 1.0 s, 90 % rise, peak lean / brake roll
SIMPLE_FLIGHT_STEP = {"vy_05": 0.21, "vy_10": 0.40, "t90": 1.8, "lean": 3.1, "brake": 2.1}
#: the velocity loop's lateral time constant, 1 / (g * 0.2 * pi / 5.5), s
TAU = 1.0 / (GRAVITY * 0.2 * math.pi / 5.5)


def test_hover_holds_level_and_sinks_at_the_integral_leaks_rate():
    cfg = QuadrotorConfig()
    rows = flight((0.0, 0.0, 0.0), 30.0, velocity=(0.0, 0.0, 0.0))
    assert max(abs(a) for r in rows for a in r[3]) < 1e-4  # level all along
    assert max(abs(c) for r in rows for c in r[1][:2]) < 1e-6  # no sideways drift
    assert all(o == pytest.approx(0.5868, abs=1e-3) for o in rows[-1][4])  # the hover throttle
    # no hover feed-forward: the z integral holds the weight, and its leak (0.9999 per 3 ms)
    # asks for a steady error e = I (1 - leak) / (dt ki): a sink of about 2.8 mm/s
    dyn = QuadrotorDynamics(cfg)
    leak = 1 - cfg.iterm_discount ** (dyn.dt / cfg.firmware_period)
    sink = -dyn.hover_integral() * leak / (dyn.dt * cfg.vertical_i)
    assert sink == pytest.approx(0.0028, abs=2e-4)
    assert rows[-1][2][2] == pytest.approx(-sink, rel=0.01)
    assert 2.0 - rows[-1][1][2] == pytest.approx(30 * sink, rel=0.03)


def test_hover_recovers_from_a_push_and_settles_level():
    rows = flight((0.0, 0.0, 0.0), 12.0, velocity=(0.3, -0.3, 0.2))
    _, pos, vel, att, _ = rows[-1]
    assert np.linalg.norm(vel[:2]) < 1e-3 and max(map(abs, att)) < 1e-3
    assert abs(vel[2]) < 0.004  # the steady sink only
    assert abs(pos[2] - 2.0) < 0.1  # the push's climb is mostly flown back


def test_lateral_step_response_is_simple_flights():
    """The step of docs/environment.md, through the dynamics' public state: within stated
    tolerances of simple_flight as read (vy +-0.02 m/s, rise +-0.15 s, angles +-0.3 deg)."""
    rows = flight((0.4, 0.6, 0.0), 4.0)
    t = np.array([r[0] for r in rows])
    vy = np.array([r[2][1] for r in rows])
    roll = np.array([r[3][0] for r in rows])
    ref = SIMPLE_FLIGHT_STEP
    assert vy[np.searchsorted(t, 0.5 - 1e-9)] == pytest.approx(ref["vy_05"], abs=0.02)
    assert vy[np.searchsorted(t, 1.0 - 1e-9)] == pytest.approx(ref["vy_10"], abs=0.02)
    assert t[np.argmax(vy >= 0.9 * 0.6)] == pytest.approx(ref["t90"], abs=0.15)
    assert vy.max() <= 0.6 * 1.02  # no overshoot (simple_flight's loops are overdamped)
    assert math.degrees(-roll.min()) == pytest.approx(ref["lean"], abs=0.3)
    # a quadrotor accelerates by tilting: roll = -atan(a_y / g) (a negative roll pushes +y)
    accel = np.gradient(vy, t)
    i = int(np.argmax(accel))
    assert roll[i] == pytest.approx(-math.atan(accel[i] / GRAVITY), abs=math.radians(0.3))
    # held 1 s then released: it brakes by rolling the other way
    dyn = QuadrotorDynamics(QuadrotorConfig())
    dyn.reset((0.0, 0.0, 2.0), (0.4, 0.0, 0.0))
    brake = []
    for k in range(round(4.0 / dyn.dt)):
        dyn.fly((0.4, 0.6 if k * dyn.dt < 1.0 - 1e-9 else 0.0, 0.0), 1)
        brake.append(dyn.attitude[0] if k * dyn.dt >= 1.0 else 0.0)
    assert math.degrees(max(brake)) == pytest.approx(ref["brake"], abs=0.3)


def test_left_right_and_up_down_are_symmetric():
    left, right = flight((0.4, 0.6, 0.0), 2.0), flight((0.4, -0.6, 0.0), 2.0)
    for a, b in zip(left, right):
        assert a[1][1] == pytest.approx(-b[1][1], abs=1e-9)  # y mirrored
        assert a[3][0] == pytest.approx(-b[3][0], abs=1e-9)  # roll mirrored
        assert a[1][2] == pytest.approx(b[1][2], abs=1e-9)  # same height
    up, down = flight((0.4, 0.0, 0.6), 3.0), flight((0.4, 0.0, -0.6), 3.0)
    rise, fall = up[-1][1][2] - 2.0, 2.0 - down[-1][1][2]
    assert rise == pytest.approx(fall, rel=0.02)  # the integral holds the weight, within 2 %
    assert up[-1][2][2] == pytest.approx(0.6, abs=0.01)
    assert down[-1][2][2] == pytest.approx(-0.6, abs=0.01)


def test_the_tilt_cap_changes_a_flight_only_where_it_is_reached():
    """simple_flight clips the velocity PID's output to +-1 before it scales it by the cap
    pi / 5.5: below 5 m/s of error the roll goal grows with the error (0.114 rad per m/s),
    beyond it the body rolls to the cap and no further, whatever the error."""
    def peak_roll(error: float) -> float:
        rows = flight((0.0, error, 0.0), 1.0, velocity=(0.0, 0.0, 0.0))
        return -min(r[3][0] for r in rows)

    small, double = peak_roll(1.0), peak_roll(2.0)
    assert double == pytest.approx(2 * small, rel=0.02)  # proportional below the cap
    cap = math.pi / 5.5
    assert peak_roll(10.0) == pytest.approx(cap, abs=math.radians(0.5))
    assert peak_roll(20.0) == pytest.approx(peak_roll(10.0), abs=1e-3)  # capped: the same


def test_rotor_saturation_limits_the_climb():
    fr = Airframe.from_config(QuadrotorConfig())
    rows = flight((0.0, 0.0, 20.0), 1.0, velocity=(0.0, 0.0, 0.0))
    t = np.array([r[0] for r in rows])
    az = np.gradient([r[2][2] for r in rows], t)
    limit = 4 * fr.max_thrust / fr.mass - GRAVITY  # all four rotors at full thrust: 6.91
    assert az.max() == pytest.approx(limit, rel=0.01)
    assert all(o == 1.0 for o in rows[-1][4])
    # then the top faces' drag (pi D^2 a rotor) brakes it: dv/dt = limit - c v^2 / m gives
    # v(t) = v_t tanh(limit t / v_t), v_t = sqrt(limit m / c) (about 7.2 m/s)
    vt = math.sqrt(limit * fr.mass / fr.drag[2])
    assert rows[-1][2][2] == pytest.approx(vt * math.tanh(limit * 1.0 / vt), rel=0.02)
    # climbing flat out and rolling hard at once, the mixer saturates: it scales all four
    # rotors down so that none exceeds full thrust, keeping the roll differential
    dyn = QuadrotorDynamics(QuadrotorConfig(drag_coefficient=0.0))
    dyn.reset((0.0, 0.0, 2.0), (0.0, 0.0, 0.0))
    peak, scaled = 0.0, 0
    for _ in range(round(1.0 / dyn.dt)):
        v0 = list(dyn.velocity)
        dyn.fly((0.0, 20.0, 20.0), 1)
        peak = max(peak, max(dyn.outputs))
        scaled += max(dyn.outputs) == 1.0 and min(dyn.outputs) < 1.0
        a = [(dyn.velocity[i] - v0[i]) / dyn.dt for i in range(3)]
        # drag off: |a + g| is the thrust per kg, at most all four rotors at full
        assert math.hypot(a[0], a[1], a[2] + GRAVITY) <= 4 * fr.max_thrust / fr.mass + 1e-6
    assert peak == 1.0 and scaled > 20
    assert -dyn.attitude[0] > math.radians(20)  # it rolled all the same


def test_the_thrust_tilts_with_the_body():
    """Sideways at the tilt cap (drag off) the thrust's lateral and vertical parts follow the
    attitude: a_y = -(T / m) sin(roll) and a_z = (T / m) cos(roll) cos(pitch) - g, T from the
    motors (simple_flight has no tilt compensation: only its height loop adds thrust)."""
    dyn = QuadrotorDynamics(QuadrotorConfig(drag_coefficient=0.0))
    fr = dyn.frame
    dyn.reset((0.0, 0.0, 2.0), (0.0, 0.0, 0.0))
    checked = 0
    for _ in range(round(0.8 / dyn.dt)):
        v0, (roll, pitch, _) = list(dyn.velocity), dyn.attitude
        dyn.fly((0.0, 20.0, 0.0), 1)
        f = sum(dyn.motors) * fr.max_thrust / fr.mass
        ay, az = ((dyn.velocity[i] - v0[i]) / dyn.dt for i in (1, 2))
        if abs(roll) > math.radians(10):
            assert ay == pytest.approx(-f * math.sin(roll), abs=0.02)
            assert az == pytest.approx(f * math.cos(roll) * math.cos(pitch) - GRAVITY, abs=0.02)
            checked += 1
    assert checked > 20


def test_the_yaw_rate_loop_damps_a_spin_through_the_rotors_reaction():
    """Yaw is in rate mode at 0 rad/s: a spin of 0.5 rad/s dies out through the rotors'
    reaction torques, whose signs are AirSim's spins (front-right and rear-left turning
    counter-clockwise); with the spins swapped the loop would drive the spin up instead."""
    dyn = QuadrotorDynamics(QuadrotorConfig())
    dyn.reset((0.0, 0.0, 2.0), (0.0, 0.0, 0.0))
    dyn.rates = [0.0, 0.0, 0.5]
    dyn.fly((0.0, 0.0, 0.0), round(0.2 / dyn.dt))
    assert 0.0 < dyn.rates[2] < 0.5  # slowing
    assert dyn.motors[0] + dyn.motors[3] < dyn.motors[1] + dyn.motors[2]  # clockwise ones eased
    dyn.fly((0.0, 0.0, 0.0), round(3.0 / dyn.dt))
    assert abs(dyn.rates[2]) < 0.01


def test_the_vertical_loop_reads_its_error_in_the_body_frame():
    """simple_flight takes the velocity errors in the body frame: rolled 30 deg toward a
    20 m/s lateral error, half of that error lies along the body's up axis, and the height
    loop climbs; a 0.6 m/s step (3 deg) barely moves the height."""
    hard = flight((0.0, 20.0, 0.0), 0.7, velocity=(0.0, 0.0, 0.0))
    assert hard[-1][2][2] > 1.0 and hard[-1][1][2] > 2.3
    soft = flight((0.4, 0.6, 0.0), 2.0)
    assert abs(soft[-1][1][2] - 2.0) < 0.02


def _drift(body: str, air_speed: float, seconds: float = 1.0) -> float:
    """The lateral displacement (m) a gust of ``air_speed`` m/s along +y held ``seconds``
    leaves on ``body`` flying straight at 0.4 m/s, against the same calm flight, 8 s on."""
    drone = DroneConfig(model=body)
    ys = []
    for air in (np.zeros(3), np.array([0.0, air_speed, 0.0])):
        world = World(drone, CameraConfig())
        world.reset_drone(np.array([0.0, 0.0, 2.0]), np.array([0.4, 0.0, 0.0]))
        cmd = command_velocity(np.zeros(2), drone)
        for k in range(16):
            world.fly(cmd, None, air if k * drone.action_period < seconds - 1e-9 else None)
        ys.append(world.position[1])
        world.close()
    return ys[1] - ys[0]


@pytest.mark.parametrize(("body", "speed", "tau"), [("quadrotor", 8.0, TAU),
                                                    ("quadrotor", 12.0, TAU),
                                                    ("sphere", 3.0, 0.15)])
def test_a_gust_of_known_speed_drifts_as_the_drag_law_predicts(body, speed, tau):
    """A gust of air speed U pushes the body with its drag's share a (Body.drag_accel); a
    first-order velocity loop of time constant tau turns a 1 s push into a permanent drift
    of a * tau * 1 s (the quadrotor: x/y velocity has no I term in simple_flight; the sphere:
    its lag tau = response_time). Within 12 %: the drag falls as the body drifts with the
    air, and the tilted quadrotor's top face meets the air too."""
    drone = DroneConfig(model=body)
    a = drone.body.drag_accel(drone.settings, (0.4, 0.0, 0.0), (0.0, speed, 0.0))[1]
    assert a > 0
    assert _drift(body, speed) == pytest.approx(a * tau * 1.0, rel=0.12)


def test_a_gust_on_the_quadrotor_converts_to_airsims_push():
    """AirSim's lateral drag on this airframe: 0.00715 U^2 m/s^2 (1 m/s^2 near 12 m/s)."""
    drone = DroneConfig(model="quadrotor")
    for u in (5.0, 8.0, 12.0):
        a = drone.body.drag_accel(drone.settings, (0.0, 0.0, 0.0), (0.0, u, 0.0))[1]
        assert a == pytest.approx(0.00715 * u * u, rel=0.01)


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
    sphere = World(DroneConfig(model="sphere"), CameraConfig())
    for w in (quad, sphere):
        w.use_level(level)
    pos = np.array([0.5, 0.2, 1.8])
    quad.reset_drone(pos, np.zeros(3))
    level_view, _ = quad.render()
    phi = 0.3
    quad.body.dynamics.quaternion = [math.cos(phi / 2), math.sin(phi / 2), 0.0, 0.0]  # roll phi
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
    for drone in (DroneConfig(model="sphere"), DroneConfig(model="quadrotor")):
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
    PassageNavEnv(level, config=SPHERE).close()  # the sphere fits (0.6 m needed)
    with pytest.raises(PassnavError, match=r"walls.0.passage.size: .* too narrow .*quadrotor"):
        PassageNavEnv(level, config=QUAD)
    with pytest.raises(PassnavError, match=r"walls.0.passage.size: .* too narrow .*quadrotor"):
        PassageNavEnv(level)  # the default body


def test_config_errors_name_the_field_and_value():
    with pytest.raises(PassnavError, match=r"drone: .*response_time: 0.2 is a sphere setting"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"model": "quadrotor", "response_time": 0.2}})
    with pytest.raises(PassnavError, match=r"quadrotor: settings of the quadrotor, but model "
                       "is sphere"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"model": "sphere", "quadrotor": {"mass": 1.2}}})
    with pytest.raises(PassnavError, match=r"drone: model: expected one of sphere, quadrotor, got 'hexa'"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"), config={"drone": {"model": "hexa"}})
    with pytest.raises(PassnavError, match=r"camera_tilt_gain: 0.1 is the sphere's stand-in"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={**QUAD, "disturbances": {"camera_tilt_gain": 0.1}})
    with pytest.raises(PassnavError, match=r"quadrotor.mass: .* more than four rotors"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"drone": {"model": "quadrotor", "quadrotor": {"mass": 2.0}}})


def test_a_sphere_config_dumps_as_before_and_a_quadrotor_round_trips():
    sphere = DroneConfig(model="sphere").model_dump()
    assert list(sphere)[:2] == ["model", "radius"] and "quadrotor" not in sphere
    # as every sphere config recorded before 2026-12-25, without model: still the sphere
    old = {k: v for k, v in sphere.items() if k != "model"}
    assert DroneConfig.model_validate(old) == DroneConfig(model="sphere")
    assert DroneConfig().model == "quadrotor"  # the default body names none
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
    for name, cfg in (("quad", QUAD), ("sphere", SPHERE)):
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
                                 "--policy", str(shipped_policy("dagger_s2025")),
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


def test_the_clearance_test_is_the_corridor_less_the_walls_slabs():
    from passnav.sim.world import clearance

    level = load_level(LEVELS / "main" / "level_000")
    r = 0.4
    clear = clearance(level, r)
    c, w = level.corridor, level.walls[0]
    mid_z = c.height / 2
    between = (w.x + w.thickness / 2 + level.walls[1].x - level.walls[1].thickness / 2) / 2
    assert clear(between, 0.0, mid_z)
    assert not clear(w.x, 0.0, mid_z)  # in a wall's slab, its passage or not
    assert not clear(w.x - w.thickness / 2 - r + 0.01, 0.0, mid_z)  # within reach of a face
    assert clear(w.x - w.thickness / 2 - r - 0.01, 0.0, mid_z) or \
        w.x - w.thickness / 2 - r - 0.01 <= -1.0 + r
    assert not clear(between, 0.0, r - 0.01) and not clear(between, 0.0, c.height - r + 0.01)
    assert not clear(between, c.width / 2 - r + 0.01, mid_z)
    assert not clear(between, -c.width / 2 + r - 0.01, mid_z)
    assert not clear(-1.0 + r - 0.01, 0.0, mid_z)  # the back wall


@pytest.mark.parametrize("gust", [0.0, 8.0])
def test_the_quadrotor_skips_contact_queries_only_where_none_can_hit(gust):
    """The same flights, collisions and frames with the clearance test as with a contact
    query at every check: random actions into the walls and the shell."""
    config = {"obs_dtype": "uint8", "disturbances": {"gust_speed": gust}}
    a, b = (PassageNavEnv(level=str(LEVELS / "main"), config=config) for _ in range(2))
    rng = np.random.default_rng(3)
    collisions = 0
    for _ in range(6):
        seed = int(rng.integers(10**6))
        oa, _ = a.reset(seed=seed)
        ob, _ = b.reset(seed=seed)
        b.world.body.clear = None  # query at every check
        assert a.world.body.clear is not None
        done = False
        while not done:
            act = rng.uniform(-1, 1, 2)
            oa, ra, ta, ua, ia = a.step(act)
            ob, rb, tb, ub, ib = b.step(act)
            assert np.array_equal(oa, ob) and ra == rb and (ta, ua) == (tb, ub)
            assert np.array_equal(ia["position"], ib["position"])
            assert ia["collision"] == ib["collision"]
            done = ta or ua
        collisions += ia["collision"]
    a.close()
    b.close()
    assert collisions >= 4  # the flights did end against a surface
