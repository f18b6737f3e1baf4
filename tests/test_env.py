"""PassageNavEnv: Gymnasium conformance, physics, success and collision logic, rendering."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from helpers import EXAMPLES, LEVELS

import passnav  # noqa: F401  (registers the id)
from passnav.core.errors import PassnavError
from passnav.envs.passage_nav import ImageNoise, PassageNavEnv
from passnav.envs.registration import ENV_ID
from passnav.levels.model import load_level
from passnav.teachers import fly_scripted, scripted_action


@pytest.fixture(scope="module")
def main_env():
    env = gym.make(ENV_ID, level=str(LEVELS / "main"))
    yield env
    env.close()


def test_check_env_passes_without_warnings():
    env = gym.make(ENV_ID, level=str(LEVELS / "main"), render_mode="rgb_array")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    env.close()
    assert not [str(w.message) for w in caught]


def test_spaces_and_observation_format(main_env):
    obs, info = main_env.reset(seed=1)
    assert obs.shape == (1, 50, 150) and obs.dtype == np.float32
    assert main_env.action_space.shape == (2,)
    assert obs.min() >= -1 and obs.max() <= 1
    assert np.all(obs[:, :, :100] == 0), "reset stack: zeros with the first frame on the right"
    assert np.std(obs[:, :, 100:]) > 0.05
    obs2, *_ = main_env.step(np.zeros(2))
    np.testing.assert_array_equal(obs2[:, :, 50:100], obs[:, :, 100:])  # rolled along width
    # the body's state is in info (for a user's controller, plot or reward), never in obs
    assert set(info) >= {"passages_passed", "distance_to_passage", "position", "velocity",
                         "attitude"}
    assert "rotor_commands" in info  # the default body, the quadrotor, reports its rotors
    sphere = PassageNavEnv(level=LEVELS / "main", drone={"model": "sphere"})
    assert "rotor_commands" not in sphere.reset(seed=1)[1]  # the sphere has none
    sphere.close()


@pytest.mark.parametrize("stack", [1, 2, 5])
@pytest.mark.parametrize("mode, channels", [("gray", 1), ("rgb", 3), ("depth", 1)])
def test_obs_modes_and_stacks(stack, mode, channels):
    env = PassageNavEnv(level=EXAMPLES / "hand_written", frame_stack=stack, obs_mode=mode)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (channels, 50, 50 * stack) == env.observation_space.shape
    assert env.observation_space.contains(obs)
    env.close()


@pytest.mark.parametrize("name", ["main", "gen1", "gen2"])
@pytest.mark.slow
def test_scripted_pilot_flies_every_shipped_level(name):
    env = PassageNavEnv(level=LEVELS / name)
    for i, lvl in enumerate(env.levels):
        r = fly_scripted(env, seed=i, level=i)
        assert r.success and not r.collision, f"{name}/{lvl.name}: {r}"
        assert r.passages == len(lvl.walls)
        assert 95 <= r.steps <= 105 and r.reward > 100
    env.close()


def test_a_blind_teacher_flight_is_the_rendered_flight():
    """fly_scripted skips the camera by default (the teacher reads the true state); with
    wind, tilt and image noise on, every flight equals the rendered one, and the image noise
    still draws from the env's stream (the next rendered episode is the same too)."""
    from passnav.teachers import ScriptedTeacher

    teacher = ScriptedTeacher({"closing_time": 1.5, "lookahead": "blend"})
    cfg = {"disturbances": {"wind_accel": 1.0, "camera_tilt_gain": 0.1},
           "noise": {"strength": 0.15}, "drone": {"model": "sphere"}}
    flights, frames = {}, {}
    for blind in (True, False):
        env = PassageNavEnv(level=LEVELS / "gen2", config=cfg)
        flights[blind] = [fly_scripted(env, 7 + k, k, teacher, blind=blind) for k in range(3)]
        frames[blind] = env.step([0.3, -0.2])[0][..., -50:]  # the newest frame, rendered
        assert env.unwrapped.blind is False
        env.close()
    assert flights[True] == flights[False]
    assert all(f.success for f in flights[True])
    assert np.array_equal(frames[True], frames[False])


def test_flying_straight_from_a_misaligned_start_collides():
    lvl = load_level(EXAMPLES / "hand_written")  # passage 1 at y=+0.8, 2 m wide
    env = PassageNavEnv(level=lvl, randomize_start=False)
    env.reset(seed=0)
    env.unwrapped.world.reset_drone(np.array([0.0, -1.0, 2.0]), np.array([0.4, 0, 0]))
    for _ in range(60):
        _, r, term, trunc, info = env.step(np.zeros(2))
        if term or trunc:
            break
    assert info["collision"] and not info["is_success"] and term
    assert r == env.config.reward.collision_penalty
    x = env.drone_position[0]
    wall = lvl.walls[0]
    assert wall.x - wall.thickness / 2 - 0.3 < x < wall.x  # stopped at the wall's face
    env.close()


def test_thin_wall_is_never_jumped():
    """A 5 cm wall: per-sub-step contacts catch it although an action moves the drone 0.2 m."""
    from passnav.levels.generator import GeneratorConfig, layout
    from passnav.levels.writers import write_level

    lvl = layout(GeneratorConfig(walls=1, wall_thickness=0.05, lateral_offset=(1.5, 1.5)))
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        lvl = write_level(lvl, f"{tmp}/thin", with_map=False)
        env = PassageNavEnv(level=lvl, randomize_start=False)
        env.reset(seed=0)
        for _ in range(40):
            _, _, term, _, info = env.step(np.zeros(2))
            if term:
                break
        assert info["collision"]
        env.close()


def test_a_contact_shorter_than_one_action_is_a_collision(tmp_path):
    """The drone clips the rim of a thin wall's passage and slides into the passage within
    one 0.5 s action: the contact is over before the action ends, so only the per-sub-step
    check sees it (checked once per action, this very flight reaches the exit; see
    scripts/mutation_check.py)."""
    from passnav.levels.generator import GeneratorConfig, layout
    from passnav.levels.writers import write_level

    # passage y in [-0.2, 1.8]; the drone (radius 0.25) starts at y = 0 and overlaps its rim
    lvl = write_level(layout(GeneratorConfig(walls=1, wall_thickness=0.05, lateral_offset=(0.8, 0.8),
                                             vertical_offset=(0, 0))), tmp_path / "graze",
                      with_map=False)
    env = PassageNavEnv(level=lvl, randomize_start=False, drone={"model": "sphere"})
    env.reset(seed=0)
    for t in range(60):  # straight for 13 actions, then full speed into the passage
        _, _, term, trunc, info = env.step(np.array([0.0 if t < 13 else 1.0, 0.0]))
        if term or trunc:
            break
    env.close()
    assert info["collision"] and not info["is_success"], (t, info)
    assert t < 19


def test_flight_stops_at_the_first_contact_substep():
    """World.fly checks contacts after every physics step and stops there, mid-action."""
    from passnav.sim.checks import solid_point

    env = PassageNavEnv(level=LEVELS / "main", randomize_start=False, drone={"model": "sphere"})
    env.reset(seed=0)
    world, cfg = env.world, env.config.drone
    w = env.level.walls[0]
    y, z = solid_point(env.level, 0)  # in front of solid wall, far from the passage
    front = w.x - w.thickness / 2 - cfg.radius  # centre x at first touch
    # 0.125 m before the wall at forward speed: contact after ~0.31 s of the 0.5 s action
    world.reset_drone(np.array([front - 0.125, y, z]), np.array([cfg.forward_speed, 0.0, 0.0]))
    collided, substeps = world.fly(np.array([cfg.forward_speed, 0.0, 0.0]))
    env.close()
    assert collided
    expected = 0.125 / cfg.forward_speed * cfg.physics_hz
    assert abs(substeps - expected) <= 4 and substeps < cfg.substeps, (substeps, expected)


def test_passage_is_visible_where_the_level_puts_it():
    """Project the first passage into the image: its interior must contrast with the ring of
    wall around it (the next wall, of the other shade band, shows through)."""
    env = PassageNavEnv(level=LEVELS / "main", frame_stack=1, randomize_start=False,
                        drone={"model": "sphere"})  # the sphere's camera: no tilt
    for i in range(6):
        obs, _ = env.reset(seed=0, options={"level": i})
        lvl, pos = env.level, env.drone_position
        w, c = lvl.walls[0], lvl.corridor
        img = (obs[0] + 1) / 2  # (50, 50) in [0, 1]
        depth = w.x - w.thickness / 2 - (pos[0] + env.config.drone.radius * 1.05)
        f = 25 / np.tan(np.radians(45))  # pixels per unit of tangent (90 deg FOV, 50 px)

        rr, cc = np.mgrid[0:50, 0:50] + 0.5
        # world (y, z) of each pixel on the wall plane
        y = pos[1] - (cc - 25) / f * depth
        z = pos[2] - (rr - 25) / f * depth
        dy, dz = np.abs(y - w.passage.y), np.abs(z - w.passage.z)
        half = w.passage.size / 2
        inside = (dy < 0.6 * half) & (dz < 0.6 * half)
        on_wall = (np.abs(y) < c.width / 2 - 0.1) & (z > 0.1) & (z < c.height - 0.1)
        ring = on_wall & (np.maximum(dy, dz) > 1.25 * half) & (np.maximum(dy, dz) < 1.6 * half)
        assert inside.sum() > 20 and ring.sum() > 20
        wall_shade = np.median(img[ring])
        contrast = np.abs(img[inside] - wall_shade) > 0.08
        assert contrast.mean() > 0.6, (i, wall_shade, contrast.mean())
        assert (np.abs(img[ring] - wall_shade) < 0.08).mean() > 0.8
        # the passage centre projects into the image (world +y is image left, z is up)
        assert 0 <= 25 - (w.passage.y - pos[1]) / depth * f < 50
        assert 0 <= 25 - (w.passage.z - pos[2]) / depth * f < 50
    env.close()


def test_same_seed_and_actions_give_same_observations():
    def run():
        env = PassageNavEnv(level=LEVELS / "main", noise={"strength": 0.1},
                            disturbances={"wind_accel": 0.5})
        obs, _ = env.reset(seed=123)
        out = [obs]
        rng = np.random.default_rng(0)
        for _ in range(15):
            obs, *_ = env.step(rng.uniform(-1, 1, 2))
            out.append(obs)
        env.close()
        return np.stack(out)

    np.testing.assert_array_equal(run(), run())


def test_resets_across_levels_keep_body_count_stable():
    env = PassageNavEnv(level=[LEVELS / "main", LEVELS / "gen2"], max_cached_levels=8)
    env.reset(seed=0)
    counts = []
    for k in range(100):
        env.reset(options={"level": k % len(env.levels)})
        env.step(np.zeros(2))
        counts.append(env.world.num_bodies)
    assert max(counts[20:]) == min(counts[20:]) <= 1 + 8
    env.close()


def test_bad_input():
    with pytest.raises(PassnavError, match="no such level"):
        PassageNavEnv(level="levels/does_not_exist")
    with pytest.raises(PassnavError, match="frame_stack"):
        PassageNavEnv(level=LEVELS / "main", frame_stack=6)
    env = PassageNavEnv(level=EXAMPLES / "hand_written")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    env.step(np.array([5.0, -5.0]))  # clipped to [-1, 1], documented
    assert abs(env.world.velocity[1]) <= env.config.drone.max_lateral_speed + 1e-6
    env.close()


def test_dynamics_have_inertia():
    env = PassageNavEnv(level=EXAMPLES / "hand_written", randomize_start=False,
                        drone={"model": "sphere"})  # the quadrotor's: tests/test_quadrotor.py
    env.reset(seed=0)
    env.step(np.array([1.0, 0.0]))
    vy = env.world.velocity[1]
    assert 0.5 < vy <= 0.6 + 1e-6  # near the commanded 0.6 m/s after 0.5 s, not instantly
    y0 = env.drone_position[1]
    env.step(np.array([-1.0, 0.0]))
    # an instant reversal would move -0.3 m; the velocity lag keeps part of the leftward drift
    assert -0.25 < env.drone_position[1] - y0 < -0.05
    env.close()


def test_wind_and_camera_tilt_disturb():
    sphere = {"model": "sphere"}  # the tilt stand-in is the sphere's

    def final_y(**kw):
        env = PassageNavEnv(level=EXAMPLES / "hand_written", randomize_start=False,
                            drone=sphere, **kw)
        obs, _ = env.reset(seed=4)
        for _ in range(8):
            obs, *_ = env.step(np.zeros(2))
        y = env.drone_position[1]
        env.close()
        return y, obs

    calm, obs_calm = final_y()
    windy, _ = final_y(disturbances={"wind_accel": 2.0, "gust_probability": 1.0})
    assert abs(calm) < 1e-6 and abs(windy) > 0.01
    env = PassageNavEnv(level=EXAMPLES / "hand_written", randomize_start=False,
                        disturbances={"camera_tilt_gain": 0.2}, drone=sphere)
    env.reset(seed=0)
    env.step(np.array([1.0, 0.0]))
    assert env._roll != 0.0
    env.close()


def test_noise_config_and_wrapper():
    env = ImageNoise(PassageNavEnv(level=EXAMPLES / "hand_written", frame_stack=1), 0.15)
    clean = PassageNavEnv(level=EXAMPLES / "hand_written", frame_stack=1)
    a, _ = env.reset(seed=3)
    b, _ = clean.reset(seed=3)
    assert a.shape == b.shape and 0.01 < np.abs(a - b).mean() < 0.3
    env.close()
    clean.close()


def test_render_rgb_array_shows_camera_and_chase_view():
    env = PassageNavEnv(level=EXAMPLES / "hand_written", render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (250, 500, 3) and frame.dtype == np.uint8
    assert frame[:, :250].std() > 5 and frame[:, 250:].std() > 5
    env.close()
    env = PassageNavEnv(level=EXAMPLES / "hand_written", render_mode="rgb_array",
                        noise={"strength": 0.15})
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (250, 750, 3)  # noisy | clean | chase
    assert np.abs(frame[:, :250].astype(int) - frame[:, 250:500]).mean() > 2
    env.close()


def test_reward_terms_in_info_sum_to_reward(main_env):
    main_env.reset(seed=5)
    for _ in range(40):
        _, r, term, trunc, info = main_env.step(scripted_action(main_env))
        parts = info["r1_passage"] + info["r2_centre"] + info["r3_exit"] + info["r_collision"]
        assert r == pytest.approx(parts)
        if term or trunc:
            break


def test_async_vector_env():
    envs = gym.vector.AsyncVectorEnv(
        [lambda: gym.make(ENV_ID, level=str(LEVELS / "main")) for _ in range(2)]
    )
    obs, _ = envs.reset(seed=0)
    assert obs.shape == (2, 1, 50, 150)
    for _ in range(3):
        obs, r, term, trunc, info = envs.step(envs.action_space.sample())
    assert r.shape == (2,)
    envs.close()


@pytest.mark.slow
def test_sb3_subproc_vec_env():
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    # "module:id" makes gymnasium import passnav in the worker processes
    venv = make_vec_env(f"passnav:{ENV_ID}", n_envs=2, vec_env_cls=SubprocVecEnv,
                        env_kwargs={"level": str(LEVELS / "main")})
    obs = venv.reset()
    assert obs.shape == (2, 1, 50, 150)
    obs, r, done, infos = venv.step(np.zeros((2, 2), np.float32))
    assert "passages_passed" in infos[0]
    venv.close()


RENDER_AT_A_FACE = """
import sys, numpy as np
from passnav.envs.passage_nav import PassageNavEnv
from passnav.levels.generator import GeneratorConfig, layout
from passnav.levels.writers import write_level
level = layout(GeneratorConfig(walls=1, shape="sphere", first_wall=3.5125,
                               passage_size=(1.8147, 1.8147), lateral_offset=(0.3, 0.3),
                               vertical_offset=(-0.57, -0.57), seed=1), name="face")
write_level(level, sys.argv[1], with_map=False)
env = PassageNavEnv(level=sys.argv[1], drone={"model": "sphere"})
env.reset(seed=0)
w, p = env.level.walls[0], env.level.walls[0].passage
x = w.x + w.thickness / 2 - env.world.drone_cfg.radius * 1.05   # the eye on the back face
env.world.render(-0.008648859645098924, position=np.array([x, p.y + 0.069, p.z + 0.059]))
print("rendered")
"""


def test_a_rolled_camera_in_the_plane_of_a_wall_face_renders(tmp_path):
    """TinyRenderer hung in getCameraImage with the eye exactly on a wall's face and the
    camera rolled (found in DAgger training); World.render moves such an eye 0.1 mm back."""
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-c", RENDER_AT_A_FACE, str(tmp_path / "lvl")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "rendered" in r.stdout, r.stderr[-500:]
