"""PassageNavEnv: the drone, its forward camera and a corridor level behind Gymnasium's API.

    import gymnasium as gym, passnav
    env = gym.make("passnav/PassageNav-v0", level="levels/main")

* Observation (``obs_mode="gray"``, the paper's): the last ``frame_stack`` grayscale camera
  frames in [-1, 1], concatenated along the width, newest on the right: ``(1, 50, 50*N)``
  float32. At reset the stack is zeros with the first frame rolled in. ``rgb`` gives
  ``(3, 50, 50*N)`` and ``depth`` (the depth-sensor baseline) ``(1, 50, 50*N)`` with 0 m at
  -1 and ``camera.depth_range`` at +1. The observation never contains the position.
  ``obs_dtype="uint8"`` gives the same image as uint8 in [0, 255] (the Stable-Baselines3 /
  Atari convention, ``Box(0, 255, (C, 50, 50*N), uint8)``): ``round(255 * img)`` of the
  [0, 1] image ``img`` whose float observation is ``2 * img - 1``, so ``float ~= uint8 /
  127.5 - 1`` (within 1/255); the reset stack is 128 instead of 0.
* Action: ``Box(-1, 1, (2,))``: lateral (y) and vertical (z) velocity as a fraction of the
  maximum speeds; the forward speed is constant. Values outside [-1, 1] are clipped
  (documented); NaN or a wrong shape raises ``ValueError``.
* Reward: :mod:`passnav.envs.reward`; each term is in ``info``.
* Body: ``config.drone.model``, one of :func:`passnav.sim.bodies.body_names`: the sphere
  (default) or the quadrotor (a rigid body whose camera rolls and pitches with it;
  :mod:`passnav.sim.bodies.quadrotor`).
* ``info`` after every step (and reset) holds the body's state as arrays, world frame (x
  forward, y left, z up): ``position`` (3,) m, ``velocity`` (3,) m/s, ``attitude`` (3,)
  roll, pitch, yaw in rad (the sphere's is zero, or its camera roll with
  ``camera_tilt_gain``), and the body's own entries (:meth:`Body.info`; the quadrotor's
  ``rotor_commands`` (4,), the motor commands in [0, 1]: front-left, front-right, rear-left,
  rear-right).
* Wind: ``disturbances.gust_speed`` (m/s, air speed felt through the body's drag) or the
  legacy push ``disturbances.wind_accel`` (m/s^2), in gusts drawn from the env's
  ``np_random`` (:class:`~passnav.sim.drone.DisturbanceConfig`).
* End: a collision (checked at every physics sub-step: 40 Hz sphere, 100 Hz quadrotor) terminates with
  ``info["collision"]``; crossing the exit line after the last wall terminates with
  ``info["is_success"]``; the step limit (``max_steps``, by default from the corridor's
  length: :func:`~passnav.envs.config.auto_step_limit`) truncates.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from passnav.core.errors import PassnavError
from passnav.envs.config import EnvConfig, auto_step_limit
from passnav.envs.noise import NoiseConfig, apply_noise
from passnav.envs.reward import centre_reward, pass_reward
from passnav.levels.model import Level, discover_all, load_level
from passnav.sim.drone import command_velocity
from passnav.sim.world import World

LevelSpec = str | Path | Level | Sequence[str | Path | Level]


def _as_levels(level: LevelSpec) -> list[Level]:
    items = [level] if isinstance(level, str | Path | Level) else list(level)
    if not items:
        raise PassnavError("level: no level given")
    out: list[Level] = []
    for item in items:
        if isinstance(item, Level):
            out.append(item)
        else:
            out.extend(load_level(d) for d in discover_all(item))
    return out


class PassageNavEnv(gym.Env):
    """Vision-only narrow-passage flight (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}

    def __init__(self, level: LevelSpec = "levels/main", config: EnvConfig | dict | None = None,
                 render_mode: str | None = None, **overrides: Any):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, "
                             f"got {render_mode!r}")
        if isinstance(config, EnvConfig):
            config = config.model_dump()
        data = {**(config or {}), **overrides}
        from passnav.core.models import load_model

        self.config = load_model(EnvConfig, data, "env config")
        self.levels = _as_levels(level)
        for lvl in self.levels:
            self._check_fits(lvl)
        self.render_mode = render_mode
        cfg = self.config
        cam = cfg.camera
        channels = 3 if cfg.obs_mode == "rgb" else 1
        self.frame_shape = (channels, cam.height, cam.width)
        shape = (channels, cam.height, cam.width * cfg.frame_stack)
        if cfg.obs_dtype == "uint8":
            self.observation_space = spaces.Box(0, 255, shape, np.uint8)
        else:
            self.observation_space = spaces.Box(-1.0, 1.0, shape, np.float32)
        self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        self.world = World(cfg.drone, cam, cfg.max_cached_levels)
        self.level: Level = self.levels[0]
        self.level_sampler: Callable[[np.random.Generator], Level] | None = None
        #: Level of the next reset without ``options["level"]``, set by a curriculum from the
        #: main process (``VectorEnv.set_attr("pending_level", [...])``): a dict with ``id``,
        #: ``path`` (a level directory) and optional ``noise`` / ``wind`` (the push, m/s^2) /
        #: ``gust`` (air speed, m/s) / ``tilt`` (the camera's ``camera_tilt_gain``; domain
        #: randomisation). It stays until replaced, so
        #: a late update replays the last level.
        self.pending_level: dict[str, Any] | None = None
        self.level_id = ""
        self._base_noise = self.config.noise.strength
        self._base_wind = self.config.disturbances.wind_accel
        self._base_gust = self.config.disturbances.gust_speed
        self._base_tilt = self.config.disturbances.camera_tilt_gain
        self._overridden = False
        #: Fill of the stack at reset: float 0 (mid-gray), in uint8 round(127.5) = 128.
        self._stack_fill = 128 if cfg.obs_dtype == "uint8" else 0
        self._stack = np.zeros(self.observation_space.shape, self.observation_space.dtype)
        self._last_rgb: np.ndarray | None = None
        self._last_frame: np.ndarray | None = None
        self._last_clean: np.ndarray | None = None
        self._steps = 0
        self._step_limit = self.config.max_steps or 0  # set from the level at every reset
        self._passed = 0
        self._gust = np.zeros(3)
        self._gust_left = 0.0
        self._roll = 0.0
        #: Skip the camera (observations stay the reset fill; noise is still drawn, so the
        #: random streams, and with them the flight, are those of a rendered episode). For a
        #: privileged teacher that never reads the image: its flights cost the physics only.
        self.blind = False

    # -- public state (for scripted controllers and logging; never in the observation) ------
    @property
    def drone_position(self) -> np.ndarray:
        """True position (3,), m. Privileged: for tests and scripted baselines only."""
        return self.world.position.copy()

    @property
    def passages_passed(self) -> int:
        return self._passed

    @property
    def step_limit(self) -> int:
        """The current level's time limit in actions: ``max_steps``, or from its length
        (fixed at each reset)."""
        return self._step_limit

    def _level_step_limit(self) -> int:
        if self.config.max_steps is not None:
            return self.config.max_steps
        d = self.config.drone
        return auto_step_limit(self.level.exit_x - self.level.start.x, d.cruise_speed,
                               d.action_period)

    def set_noise(self, noise: NoiseConfig | dict) -> None:
        """Change the image-noise model (used by :class:`ImageNoise` and robustness runs)."""
        self.config.noise = noise if isinstance(noise, NoiseConfig) else NoiseConfig(**noise)
        self._base_noise = self.config.noise.strength

    # -- gymnasium API ---------------------------------------------------------------------
    def _choose_level(self, options: dict | None) -> Level:
        choice = (options or {}).get("level")
        if choice is None:
            if self.level_sampler is not None:
                return self.level_sampler(self.np_random)
            if len(self.levels) == 1:
                return self.levels[0]
            return self.levels[int(self.np_random.integers(len(self.levels)))]
        if isinstance(choice, Level):
            return choice
        if isinstance(choice, int | np.integer):
            if not 0 <= choice < len(self.levels):
                raise ValueError(f"options['level']={choice} is outside 0..{len(self.levels) - 1}")
            return self.levels[int(choice)]
        for lvl in self.levels:
            if choice in (lvl.name, str(lvl.root)):
                return lvl
        return _as_levels(choice)[0]

    def _check_fits(self, level: Level) -> None:
        """A level too narrow for this body (the quadrotor's arms) is a one-line error."""
        drone = self.config.drone
        if not drone.body.checks_fit:
            return  # the level's own validation is the sphere's
        problems = level.geometry_problems(drone.cross_section_radius)
        if problems:
            where = level.root if level._root is not None else level.name
            raise PassnavError(f"{where}: {problems[0]} ({drone.model})")

    def _apply_pending(self) -> Level:
        spec = self.pending_level
        missing = {"id", "path"} - set(spec)
        if missing:
            raise ValueError(f"pending_level lacks {sorted(missing)}: {spec!r}")
        noise, wind, tilt = spec.get("noise"), spec.get("wind"), spec.get("tilt")
        gust = spec.get("gust")
        if tilt and not self.config.drone.body.tilt_stand_in:
            raise PassnavError(f"pending_level: tilt={tilt!r}: the {self.config.drone.model}'s "
                               "camera is fixed to its body, which tilts itself (no "
                               "camera_tilt_gain)")
        self.config.noise.strength = self._base_noise if noise is None else float(noise)
        # a level's wind replaces the env's, of either model (one model at a time)
        push = self._base_wind if wind is None else float(wind)
        air = self._base_gust if gust is None else float(gust)
        if wind is not None and gust is None:
            air = 0.0
        if gust is not None and wind is None:
            push = 0.0
        d = self.config.disturbances
        d.wind_accel = d.gust_speed = 0.0
        d.wind_accel, d.gust_speed = push, air
        self.config.disturbances.camera_tilt_gain = (self._base_tilt if tilt is None
                                                     else float(tilt))
        self._overridden = True
        self.level_id = str(spec["id"])
        level = load_level(spec["path"])
        self._check_fits(level)
        return level

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if (options or {}).get("level") is None and self.pending_level is not None:
            self.level = self._apply_pending()
        else:
            self.level = self._choose_level(options)
            self.level_id = self.level.name
            if self._overridden:  # back to the env's own noise, wind and tilt after a curriculum level
                self.config.noise.strength = self._base_noise
                self.config.disturbances.wind_accel = 0.0
                self.config.disturbances.gust_speed = self._base_gust
                self.config.disturbances.wind_accel = self._base_wind
                self.config.disturbances.camera_tilt_gain = self._base_tilt
                self._overridden = False
        self.world.use_level(self.level)
        self._step_limit = self._level_step_limit()
        start = self.level.start
        if self.config.randomize_start:
            y = float(self.np_random.uniform(*start.y))
            z = float(self.np_random.uniform(*start.z))
        else:
            y, z = sum(start.y) / 2, sum(start.z) / 2
        speed = self.config.drone.cruise_speed
        self.world.reset_drone(np.array([start.x, y, z]), np.array([speed, 0.0, 0.0]))
        self._steps = 0
        self._passed = 0
        self._gust[:] = 0
        self._gust_left = 0.0
        self._roll = 0.0
        self._stack[:] = self._stack_fill
        self._push_frame()
        dist = self._passage_offset()
        return self._stack.copy(), {"level": self.level.name, "level_id": self.level_id,
                                    "passages_passed": 0,
                                    "distance_to_passage": float(np.hypot(dist[1], dist[2])),
                                    **self._body_state()}

    def _body_state(self) -> dict[str, np.ndarray]:
        """``info``'s body state: position, velocity, attitude (and the rotor commands)."""
        body = self.world.body
        state = {"position": body.position.copy(), "velocity": body.velocity.copy()}
        if body.tilt_stand_in:  # the camera's roll is the body's attitude here
            state["attitude"] = np.array([self._roll, 0.0, 0.0])
        else:
            state["attitude"] = body.attitude
        state.update(body.info())
        return state

    def _passage_offset(self) -> np.ndarray:
        """(dx, dy, dz) from the drone to the current (next unpassed, else last) passage."""
        w = self.level.walls[min(self._passed, len(self.level.walls) - 1)]
        pos = self.world.position
        return np.array([pos[0] - w.x, pos[1] - w.passage.y, pos[2] - w.passage.z])

    @property
    def _gust_chance(self) -> float:
        """The chance that a gust starts at an action: ``gust_probability`` is per 0.5 s
        action at K = 1; at speed_scale K an action is 1/K as long, so gusts come as often
        per second (the air does not know how fast the drone flies)."""
        p, k = self.config.disturbances.gust_probability, self.config.drone.speed_scale
        return p if k == 1.0 else 1.0 - (1.0 - p) ** (1.0 / k)

    def _wind(self) -> tuple[np.ndarray | None, np.ndarray | None]:
        """(push, air) during the next action: the gust as the legacy acceleration (m/s^2)
        or as the air's velocity (m/s), whichever wind the config has; both None in calm.
        The same draws from ``np_random`` for either."""
        d = self.config.disturbances
        peak = d.gust_speed or d.wind_accel
        if peak <= 0:
            return None, None
        if self._gust_left <= 0:
            if self.np_random.random() < self._gust_chance:
                ang = self.np_random.uniform(0, 2 * np.pi)
                mag = self.np_random.uniform(0.3, 1.0) * peak
                self._gust = np.array([0.0, mag * np.cos(ang), mag * np.sin(ang)])
                self._gust_left = d.gust_duration
            else:
                self._gust[:] = 0
        self._gust_left -= self.config.drone.action_period
        return (None, self._gust) if d.gust_speed > 0 else (self._gust, None)

    def step(self, action):
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (2,):
            raise ValueError(f"action must have shape (2,), got {np.shape(action)}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"action contains NaN or inf: {a.tolist()}")
        a = np.clip(a, -1.0, 1.0)
        cfg = self.config
        vy_before = self.world.velocity[1]
        push, air = self._wind()
        collided, _ = self.world.fly(command_velocity(a, cfg.drone), push, air)
        tilt = cfg.disturbances.camera_tilt_gain
        if tilt > 0:
            accel_y = (self.world.velocity[1] - vy_before) / cfg.drone.action_period
            self._roll = float(np.clip(tilt * accel_y, -cfg.disturbances.max_tilt,
                                       cfg.disturbances.max_tilt))
        self._steps += 1
        walls = self.level.walls
        r1 = 0.0
        k = cfg.reward.scale
        x = self.world.position[0]
        while not collided and self._passed < len(walls) and x > walls[self._passed].x:
            r1 += pass_reward(self._passed, len(walls), cfg.reward)
            self._passed += 1
        success = (not collided and self._passed == len(walls) and x >= self.level.exit_x)
        d = self._passage_offset()
        r2 = 0.0 if collided else centre_reward(float(d[0]), float(d[1]), float(d[2]), cfg.reward)
        r3 = cfg.reward.exit_reward if success else 0.0
        rc = cfg.reward.collision_penalty if collided else 0.0
        r1, r2, r3, rc = r1 * k, r2 * k, r3 * k, rc * k
        reward = r1 + r2 + r3 + rc
        terminated = bool(collided or success)
        truncated = bool(not terminated and self._steps >= self.step_limit)
        self._push_frame()
        info = {
            "is_success": bool(success),
            "collision": bool(collided),
            "passages_passed": self._passed,
            "distance_to_passage": float(np.hypot(d[1], d[2])),
            "r1_passage": r1, "r2_centre": r2, "r3_exit": r3, "r_collision": rc,
            "level": self.level.name,
            "level_id": self.level_id,
            **self._body_state(),
        }
        return self._stack.copy(), float(reward), terminated, truncated, info

    # -- observation -----------------------------------------------------------------------
    def _push_frame(self) -> None:
        """Render a frame and roll it into the stack: float32 ``2 * img - 1`` or uint8
        ``round(255 * img)`` of the same (C, H, W) image ``img`` in [0, 1]."""
        cfg = self.config
        if self.blind:
            if cfg.noise.strength > 0:  # the draws a rendered frame would make
                apply_noise(np.zeros(self.frame_shape[1:] + self.frame_shape[:1], np.float32),
                            cfg.noise, self.np_random)
            return
        rgb, depth = self.world.render(self._roll, depth=cfg.obs_mode == "depth")
        self._last_rgb = rgb
        if cfg.obs_mode == "depth":
            img = np.clip(depth / cfg.camera.depth_range, 0, 1)[None]
        elif cfg.obs_mode == "rgb":
            img = (rgb.astype(np.float32) / 255.0).transpose(2, 0, 1)
        else:
            img = (rgb.astype(np.float32) @ np.array([0.299, 0.587, 0.114], np.float32) / 255.0)
            img = img[None]
        self._last_clean = img
        if cfg.noise.strength > 0:
            img = apply_noise(img.transpose(1, 2, 0), cfg.noise, self.np_random).transpose(2, 0, 1)
        frame = (img * 2.0 - 1.0).astype(np.float32)
        self._last_frame = frame
        if cfg.obs_dtype == "uint8":
            frame = np.rint(np.clip(img, 0.0, 1.0) * 255.0).astype(np.uint8)
        w = cfg.camera.width
        self._stack[:, :, :-w] = self._stack[:, :, w:]  # oldest frame out (numpy copes with
        self._stack[:, :, -w:] = frame                 # the overlap), newest in

    def render(self):
        """``rgb_array``: the camera view as the agent sees it, enlarged, beside a chase view.

        Returns (250, 500, 3) uint8: left 250x250 the last observation frame, right a chase
        camera 0.9 m behind and 0.4 m above the drone. With image noise on, the clean view is
        added in the middle: (250, 750, 3), noisy | clean | chase. A body with a caption (the
        quadrotor: its roll and pitch in degrees, which the camera shares) has it on the
        chase view.
        """
        if self.render_mode != "rgb_array":
            return None
        size = 250
        if self._last_frame is None:
            return np.zeros((size, 2 * size, 3), np.uint8)
        panels = [self._panel((self._last_frame + 1.0) / 2.0, size)]
        if self.config.noise.strength > 0:
            panels.append(self._panel(self._last_clean, size))
        pos = self.world.position
        chase = self.world.render_view(pos + [-0.9, 0, 0.4], pos + [2.0, 0, 0], size, size, 75)
        caption = self.world.body.caption()
        if caption:
            chase = _caption(chase, caption)
        panels.append(chase)
        return np.concatenate(panels, axis=1)

    @staticmethod
    def _panel(img: np.ndarray, size: int) -> np.ndarray:
        """(C, H, W) in [0, 1] -> (size, size, 3) uint8, nearest-neighbour enlarged."""
        img = (img * 255.0).clip(0, 255).astype(np.uint8).transpose(1, 2, 0)
        if img.shape[2] == 1:
            img = np.repeat(img, 3, axis=2)
        k = size // img.shape[0]
        big = np.kron(img, np.ones((k, k, 1), np.uint8))
        return np.pad(big, ((0, size - big.shape[0]), (0, size - big.shape[1]), (0, 0)))

    def close(self):
        if getattr(self, "world", None) is not None:
            self.world.close()
            self.world = None


def _caption(img: np.ndarray, text: str) -> np.ndarray:
    """``img`` (H, W, 3) uint8 with ``text`` in white on a dark band along its top."""
    from PIL import Image, ImageDraw

    out = Image.fromarray(np.ascontiguousarray(img))
    draw = ImageDraw.Draw(out)
    draw.rectangle((0, 0, img.shape[1], 14), fill=(20, 20, 20))
    draw.text((4, 2), text, fill=(255, 255, 255))
    return np.asarray(out)


class ImageNoise(gym.Wrapper):
    """Wrapper form of the image-noise model: ``ImageNoise(env, strength=0.1)``.

    The noise is drawn per frame, before stacking, from the env's ``np_random``.
    """

    def __init__(self, env: gym.Env, strength: float, **noise: Any):
        super().__init__(env)
        self.env.unwrapped.set_noise(NoiseConfig(strength=strength, **noise))


