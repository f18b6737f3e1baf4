"""The quadrotor: a 6-DoF rigid body with four rotors under AirSim's ``simple_flight``.

The airframe is AirSim's default multirotor, the one the paper flew (``setupFrameGenericQuad``
in AirSim's ``MultiRotorParams.hpp``, the rotor of ``RotorParams.hpp``; read from AirSim's
public source, microsoft/AirSim): a 1 kg QuadX on an F450 frame with GWS 9x5 propellers.
Every figure is cited where :class:`QuadrotorConfig` declares it.

Frames (the level's, docs/environment.md): world x forward along the corridor, y to the left,
z up, gravity along -z. The body frame is forward-left-up; its orientation is the unit
quaternion ``(w, x, y, z)`` from body to world; ``attitude`` is (roll, pitch, yaw), ZYX Euler
angles, rad, each right-handed about its axis: a positive roll raises the left side and tilts
the thrust toward -y (right), a positive pitch lowers the nose and tilts it toward +x.
AirSim works in NED (x forward, y right, z down): its roll is ours, its pitch and yaw are
minus ours, its y and z minus ours; the code below converts where simple_flight's signs
matter.

Rotors (body frame, QuadX, arms at 45 deg): 0 front-left (+x, +y), 1 front-right (+x, -y),
2 rear-left (-x, +y), 3 rear-right (-x, -y), all ``rotor_z`` from the centre of mass. The
front-right and rear-left rotors turn counter-clockwise seen from above, the front-left and
rear-right clockwise (``MultiRotorParams.hpp``, ``initializeRotorQuadX``); a clockwise
rotor's reaction turns the body counter-clockwise.

The controller (``controller: simple_flight``, the default) is ``simple_flight``'s cascade as
AirSim's ``moveByVelocity`` drives it (``SimpleFlightApi.hpp``, ``commandVelocity``: x, y and
z in velocity mode, yaw in rate mode at 0 rad/s, the API's default ``YawMode``). Every PID's
output is clipped to [-1, 1] (``PidController.hpp``, ``update``; the limits are
``PidConfig``'s defaults in ``interfaces/CommonStructs.hpp``) and multiplied by the next
stage's limit:

    velocity error, body frame (m/s) -> clip(0.2 e) * pi / 5.5  roll / pitch goal (rad)
        (VelocityController.hpp, update; I = 0 on x and y: a gust's drift stays)
    angle error (rad)                 -> clip(2.5 e) * 2.5       body-rate goal (rad/s)
        (AngleLevelController.hpp, update)
    rate error (rad/s)                -> clip(0.25 e)            roll / pitch / yaw output
        (AngleRateController.hpp)
    vertical velocity error, body z   -> max((1 - clip(2.0 e + I)) / 2, 0.3)  throttle
        (VelocityController.hpp, case 3; I: gain 2.0, clipped to [-1, 1], leaking by 0.9999
        an update, StdPidIntegrator.hpp; the gains, iterm_discount and min_throttle in
        Params.hpp, VelocityPid)

There is no hover feed-forward and no tilt compensation: the vertical loop's integral holds
the weight, and its leak leaves a steady sink of about 3 mm/s. The mixer (``Mixer.hpp``)
adds the outputs to the throttle with QuadX signs, lifts all four by the most negative
one's undershoot, scales all four down when one exceeds 1, and clips to [0, 1] (rotor
saturation). The motor signals are low-pass filtered (``FirstOrderFilter``: the motor's time
constant) and give each rotor's thrust and reaction torque linearly, as AirSim's
``RotorActuator`` does (``setOutput``).

Drag (``controller: simple_flight``) is AirSim's (``MultiRotorPhysicsBody.hpp``,
``createDragVertices``; ``FastPhysicsEngine.hpp``, ``getDragWrench``): on the airspeed (the
body's velocity less the wind's) in the body frame, per body face, ``0.5 rho C_d A v^2``
against the motion, where ``A`` is the body box's face plus, per rotor, ``pi D h`` from the
side and ``pi D^2`` from above, and a face whose air speed is below 0.1 m/s feels none.

``controller: passnav-2026-12-24`` is the body every quadrotor run before 2026-12-25 flew:
the same gains without the stage scaling (0.2 rad per m/s, 2.5 /s, an unclipped rate
output), a hover feed-forward divided by ``cos(roll) cos(pitch)`` under a world-frame
vertical PI, independent motor clipping, a held yaw angle, drag per world axis with side
area ``D h`` and top area ``pi D^2 / 4`` per rotor and no dead band, and mirrored spins.
Checkpoints recorded before then fly it (``Quadrotor.recorded``, :mod:`passnav.rl.migrations`).

Integration (:meth:`QuadrotorDynamics.fly`): every physics step of ``1 / physics_hz`` s the
controller reads the true state (no estimator noise), the motors follow their outputs
exactly (a first-order lag integrated in closed form), and the rigid body is advanced by
semi-implicit Euler (velocity, then position; body rate, then the quaternion, renormalised).
AirSim integrates at 3 ms steps by a Verlet-like scheme (``PhysicsWorld.hpp``,
``FastPhysicsEngine.hpp``); the leak is per update there, and here it is 0.9999 per 3 ms.
Plain Python floats: numpy's per-call cost would triple a step's. The rate was chosen by
measurement (``benchmarks/quadrotor_rate.py``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from pydantic import Field

from passnav.core.models import StrictModel
from passnav.sim.bodies.base import Body, register_body

GRAVITY = 9.81


class QuadrotorConfig(StrictModel):
    """Airframe, rotors and controller of the quadrotor (defaults: AirSim's generic quad).

    Sources: AirSim ``MultiRotorParams.hpp`` (``setupFrameGenericQuad``), ``RotorParams.hpp``
    and ``firmwares/simple_flight/firmware/Params.hpp``.
    """

    # -- airframe (MultiRotorParams.hpp, setupFrameGenericQuad) --------------------------------
    mass: float = Field(1.0, gt=0, description="Total mass, kg (AirSim generic quad: 1.0).")
    motor_mass: float = Field(
        0.055, gt=0, description="Mass of one motor assembly, kg (AirSim: MT2212 motor, 0.055); "
        "the rest of the mass is the body box.")
    arm_length: float = Field(
        0.2275, gt=0, description="Centre to rotor axis, m (AirSim: F450 frame, 0.2275).")
    rotor_z: float = Field(
        0.025, ge=0, description="Rotor height above the centre of mass, m (AirSim: 2.5 cm).")
    body_box: list[float] = Field(
        [0.18, 0.11, 0.04], min_length=3, max_length=3,
        description="Central body box x, y, z, m (AirSim: 0.18 x 0.11 x 0.04). Inertia = "
        "this box plus the four motors as point masses (AirSim's computeInertiaMatrix).")
    # -- rotor (RotorParams.hpp: GWS 9x5 propeller, UIUC propeller database) -------------------
    propeller_diameter: float = Field(0.2286, gt=0, description="Propeller diameter, m (9 in).")
    thrust_coefficient: float = Field(
        0.109919, gt=0, description="C_T at 6396.667 RPM (AirSim, from the UIUC database); "
        "thrust = C_T * rho * n^2 * D^4, n in rev/s.")
    torque_coefficient: float = Field(
        0.040164, gt=0, description="C_P at 6396.667 RPM (AirSim); torque = C_P * rho * n^2 * "
        "D^5 / (2 pi).")
    max_rpm: float = Field(6396.667, gt=0, description="Rotor speed limit, RPM (AirSim).")
    air_density: float = Field(1.225, gt=0, description="Air density, kg/m^3.")
    motor_time_constant: float = Field(
        0.005, gt=0, description="First-order lag of the motor signal, s (AirSim "
        "control_signal_filter_tc, 5 ms).")
    propeller_height: float = Field(
        0.01, gt=0, description="Height of the cylinder a spinning propeller sweeps, m "
        "(AirSim: 1 cm); its area counts in the drag and it is the rotor disc's collision "
        "thickness.")
    drag_coefficient: float = Field(
        0.325, ge=0, description="Linear drag coefficient (AirSim linear_drag_coefficient "
        "1.3 / 4); drag = 0.5 rho C_d A v^2 per body face on the airspeed, A the body box's "
        "face plus per rotor pi D h from the side and pi D^2 from above "
        "(MultiRotorPhysicsBody.hpp, createDragVertices).")
    # -- controller (simple_flight Params.hpp) --------------------------------------------------
    controller: Literal["simple_flight", "passnav-2026-12-24"] = Field(
        "simple_flight", description="simple_flight: AirSim's cascade, each PID output clipped "
        "to +-1 and scaled by the next stage's limit, AirSim's drag and spins (the module "
        "docstring). passnav-2026-12-24: the body quadrotor runs flew before 2026-12-25 (the "
        "gains unscaled, a hover feed-forward); kept so that their checkpoints fly their body.")
    velocity_gain: float = Field(
        0.2, gt=0, description="Velocity P on x and y (simple_flight VelocityPid kP 0.2): the "
        "roll/pitch goal is clip(0.2 e, +-1) * max_tilt, 0.114 rad per m/s of error.")
    max_tilt: float = Field(
        math.pi / 5.5, gt=0, lt=math.pi / 2,
        description="Roll and pitch goal limit, rad (simple_flight AngleLevelPid max_limit: "
        "pi / 5.5, 32.7 deg).")
    angle_gain: float = Field(
        2.5, gt=0, description="Angle-level P (simple_flight AngleLevelPid kP 2.5): the body-"
        "rate goal is clip(2.5 e, +-1) * max_rate, 6.25 /s.")
    max_rate: float = Field(
        2.5, gt=0, description="Body-rate goal limit, rad/s (simple_flight AngleRatePid "
        "max_limit 2.5).")
    rate_gain: float = Field(
        0.25, gt=0, description="Angle-rate P (simple_flight AngleRatePid kP 0.25): the "
        "mixer's roll/pitch/yaw input is clip(0.25 e, +-1).")
    vertical_p: float = Field(
        2.0, ge=0, description="Velocity P on z (simple_flight VelocityPid p.z 2.0): "
        "throttle = max((1 - clip(2.0 e + I)) / 2, min_throttle), e in NED body z.")
    vertical_i: float = Field(
        2.0, ge=0, description="Velocity I on z (simple_flight VelocityPid kI 2.0), its term "
        "clipped to +-1: it holds the weight (there is no hover feed-forward).")
    iterm_discount: float = Field(
        0.9999, gt=0, le=1, description="The z integral's leak per firmware update (simple_"
        "flight VelocityPid iterm_discount 0.9999; StdPidIntegrator), applied per "
        "firmware_period of flight whatever physics_hz.")
    firmware_period: float = Field(
        0.003, gt=0, description="AirSim's physics and firmware update period, s "
        "(PhysicsWorld.hpp, update_period_nanos 3 ms): the time base of iterm_discount.")
    min_throttle: float = Field(
        0.3, ge=0, lt=1, description="Throttle floor of the vertical loop (simple_flight "
        "VelocityPid min_throttle: 3 x min_armed_throttle 0.1).")
    drag_dead_band: float = Field(
        0.1, ge=0, description="Air speed across a body face below which it feels no drag, "
        "m/s (AirSim FastPhysicsEngine kDragMinVelocity 0.1).")
    # -- simulation ---------------------------------------------------------------------------
    physics_hz: int = Field(
        200, ge=20, le=8000,
        description="Controller and integrator steps per second. 200 was chosen by "
        "measurement (benchmarks/quadrotor_rate.py): the lowest rate within 1 cm of a 4 kHz "
        "reference after every action of a random flight, calm and in a gust (100 Hz: 1.3 cm).")
    contact_every: int = Field(
        2, ge=1, description="Physics steps between contact checks, and always the last of "
        "an action: 2 at 200 Hz is 100 Hz, at most 7 mm of flight between checks at the "
        "speed limits (the sphere checks at 40 Hz); each check costs about 7 us.")


@dataclass(frozen=True)
class Airframe:
    """Constants derived from a :class:`QuadrotorConfig` (SI units)."""

    mass: float
    inertia: tuple[float, float, float]  # Ixx, Iyy, Izz about the body axes, kg m^2
    lever: float  # arm_length * sin(45 deg): rotor offset along x and along y, m
    max_thrust: float  # one rotor at max_rpm, N
    max_torque: float  # one rotor's reaction torque at max_rpm, N m
    hover_throttle: float  # motor output that holds the weight, in [0, 1]
    drag: tuple[float, float, float]  # 0.5 rho C_d A across the body's x, y, z faces, kg/m
    half_extent: tuple[float, float, float]  # the airframe's half size along x, y, z, m

    @staticmethod
    def from_config(cfg: QuadrotorConfig) -> Airframe:
        lever = cfg.arm_length * math.sqrt(0.5)
        bx, by, bz = cfg.body_box
        box_mass = cfg.mass - 4 * cfg.motor_mass
        if box_mass <= 0:
            raise ValueError(f"quadrotor.motor_mass: four motors of {cfg.motor_mass:g} kg outweigh the "
                             f"mass {cfg.mass:g} kg")
        z2 = cfg.rotor_z ** 2
        inertia = (box_mass / 12 * (by * by + bz * bz) + 4 * cfg.motor_mass * (lever ** 2 + z2),
                   box_mass / 12 * (bx * bx + bz * bz) + 4 * cfg.motor_mass * (lever ** 2 + z2),
                   box_mass / 12 * (bx * bx + by * by) + 4 * cfg.motor_mass * 2 * lever ** 2)
        n = cfg.max_rpm / 60.0
        d = cfg.propeller_diameter
        thrust = cfg.thrust_coefficient * cfg.air_density * n * n * d ** 4
        torque = cfg.torque_coefficient * cfg.air_density * n * n * d ** 5 / (2 * math.pi)
        hover = cfg.mass * GRAVITY / (4 * thrust)
        if hover >= 1.0:
            raise ValueError(f"quadrotor.mass: {cfg.mass:g} kg is more than four rotors of "
                             f"{thrust:.2f} N can lift")
        if cfg.controller == "simple_flight":  # AirSim's areas (createDragVertices)
            side = 4 * math.pi * d * cfg.propeller_height
            disc = 4 * math.pi * d * d
        else:  # the 2026-12-24 body's: the propeller's side rectangle, its disc
            side = 4 * d * cfg.propeller_height
            disc = 4 * math.pi * d * d / 4
        k = 0.5 * cfg.air_density * cfg.drag_coefficient
        drag = (k * (by * bz + side), k * (bx * bz + side), k * (bx * by + disc))
        reach = lever + d / 2
        half = (max(reach, bx / 2), max(reach, by / 2),
                max(bz / 2, cfg.rotor_z + cfg.propeller_height / 2))
        return Airframe(cfg.mass, inertia, lever, thrust, torque, hover, drag, half)

    @property
    def thrust_to_weight(self) -> float:
        return 4 * self.max_thrust / (self.mass * GRAVITY)

    @property
    def cross_section_radius(self) -> float:
        """Radius (m) of the smallest circle about the centre of mass that holds the
        airframe's cross-section in the y-z plane at any roll: what a round passage must
        clear (0.277 m for AirSim's quad, against the sphere's 0.25)."""
        return math.hypot(self.half_extent[1], self.half_extent[2])


def quaternion_to_euler(w: float, x: float, y: float, z: float) -> tuple[float, float, float]:
    """(roll, pitch, yaw), rad, ZYX Euler angles of the body-to-world quaternion."""
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    s = 2.0 * (w * y - z * x)
    pitch = math.asin(1.0 if s > 1.0 else -1.0 if s < -1.0 else s)
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


class QuadrotorDynamics:
    """The quadrotor's state and its flight under its controller (the module docstring).

    State (world frame): ``position`` (3,) m, ``velocity`` (3,) m/s, ``quaternion`` (4,)
    ``(w, x, y, z)`` body to world, ``rates`` (3,) body rates rad/s, ``motors`` (4,) the
    filtered motor signals in [0, 1] (thrust = signal * max thrust), ``outputs`` (4,) the
    controller's last motor commands, and the vertical loop's integral.
    """

    def __init__(self, cfg: QuadrotorConfig):
        self.cfg = cfg
        self.frame = Airframe.from_config(cfg)
        self.dt = 1.0 / cfg.physics_hz
        self._alpha = 1.0 - math.exp(-self.dt / cfg.motor_time_constant)
        self.simple_flight = cfg.controller == "simple_flight"
        #: the z integral's leak per physics step: iterm_discount per firmware_period
        self._leak = cfg.iterm_discount ** (self.dt / cfg.firmware_period)
        self.reset((0.0, 0.0, 2.0), (0.0, 0.0, 0.0))

    def hover_integral(self) -> float:
        """The vertical loop's integral in steady level hover (simple_flight: the I term,
        NED, that holds the weight against its own leak, with the P term of the steady sink
        it leaves; 0 for the 2026-12-24 body, whose feed-forward holds it)."""
        if not self.simple_flight:
            return 0.0
        cfg = self.cfg
        if cfg.vertical_i == 0:
            return 0.0
        out = 1.0 - 2.0 * self.frame.hover_throttle  # the PID output that gives hover
        # I (1 - leak) = dt ki e and out = kp e + I
        return out / (1.0 + cfg.vertical_p * (1.0 - self._leak) / (self.dt * cfg.vertical_i))

    def reset(self, position, velocity) -> None:
        """Level, not rotating, motors at hover, the vertical integral at its hover value
        (AirSim's drone has taken off and hovers before it is commanded)."""
        self.position = [float(c) for c in position]
        self.velocity = [float(c) for c in velocity]
        self.quaternion = [1.0, 0.0, 0.0, 0.0]
        self.rates = [0.0, 0.0, 0.0]
        h = self.frame.hover_throttle
        self.motors = [h, h, h, h]
        self.outputs = [h, h, h, h]
        self.integral = self.hover_integral()

    @property
    def attitude(self) -> tuple[float, float, float]:
        """(roll, pitch, yaw), rad."""
        return quaternion_to_euler(*self.quaternion)

    def fly(self, v_cmd, steps: int, wind=None, each=None, air=None) -> int:
        """Hold velocity command ``v_cmd`` (3,) m/s for ``steps`` physics steps.

        ``wind`` (3,) is the legacy push, an acceleration, m/s^2: the force ``mass * wind``
        acts on the body. ``air`` (3,) is the air's velocity, m/s (a gust): the drag acts on
        the airspeed, the body's velocity less it. ``each(position, quaternion) -> bool`` is
        called after every ``contact_every``-th step and the last (the collision check); a
        True stops the flight. Returns the steps run.
        """
        cfg, fr, dt = self.cfg, self.frame, self.dt
        m, (ixx, iyy, izz), lev = fr.mass, fr.inertia, fr.lever
        tmax, qmax, hover = fr.max_thrust, fr.max_torque, fr.hover_throttle
        dxk, dyk, dzk = fr.drag
        kv, tilt, ka, rmax, kr = (cfg.velocity_gain, cfg.max_tilt, cfg.angle_gain, cfg.max_rate,
                                  cfg.rate_gain)
        kpz, kiz, alpha, leak = cfg.vertical_p, cfg.vertical_i, self._alpha, self._leak
        floor, band, sf = cfg.min_throttle, cfg.drag_dead_band, self.simple_flight
        every = cfg.contact_every
        cx, cy, cz = (float(c) for c in v_cmd)
        wx, wy, wz = (0.0, 0.0, 0.0) if wind is None else (float(c) for c in wind)
        ux, uy, uz = (0.0, 0.0, 0.0) if air is None else (float(c) for c in air)
        px, py, pz = self.position
        vx, vy, vz = self.velocity
        qw, qx, qy, qz = self.quaternion
        p, q, r = self.rates
        m0, m1, m2, m3 = self.motors
        iz = self.integral
        u0, u1, u2, u3 = self.outputs
        atan2, asin, cos, sin, sqrt = math.atan2, math.asin, math.cos, math.sin, math.sqrt
        k = 0
        for k in range(1, steps + 1):  # noqa: B007 (k is returned)
            # -- the controller reads the state --------------------------------------------
            roll = atan2(2.0 * (qw * qx + qy * qz), 1.0 - 2.0 * (qx * qx + qy * qy))
            s = 2.0 * (qw * qy - qz * qx)
            pitch = asin(1.0 if s > 1.0 else -1.0 if s < -1.0 else s)
            # body-to-world rotation R (rows), for the body-frame errors and forces
            r00, r01, r02 = 1.0 - 2.0 * (qy * qy + qz * qz), 2.0 * (qx * qy - qw * qz), \
                2.0 * (qx * qz + qw * qy)
            r10, r11, r12 = 2.0 * (qx * qy + qw * qz), 1.0 - 2.0 * (qx * qx + qz * qz), \
                2.0 * (qy * qz - qw * qx)
            r20, r21, r22 = 2.0 * (qx * qz - qw * qy), 2.0 * (qy * qz + qw * qx), \
                1.0 - 2.0 * (qx * qx + qy * qy)
            ex, ey, ez = cx - vx, cy - vy, cz - vz
            if sf:
                # simple_flight: errors in the body frame (R^T e), each stage clipped to +-1
                # and scaled by the next one's limit
                bx = r00 * ex + r10 * ey + r20 * ez
                by = r01 * ex + r11 * ey + r21 * ez
                bz = r02 * ex + r12 * ey + r22 * ez
                g = kv * bx
                pitch_goal = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * tilt
                g = -kv * by  # NED: +vy (right) is +roll
                roll_goal = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * tilt
                e_ned = -bz  # NED z is down
                iz = iz * leak + dt * e_ned * kiz
                iz = 1.0 if iz > 1.0 else -1.0 if iz < -1.0 else iz
                g = kpz * e_ned + iz
                g = 1.0 if g > 1.0 else -1.0 if g < -1.0 else g
                throttle = (1.0 - g) * 0.5
                throttle = floor if throttle < floor else throttle
                g = ka * (roll_goal - roll)
                pg = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * rmax
                g = ka * (pitch_goal - pitch)
                qg = (1.0 if g > 1.0 else -1.0 if g < -1.0 else g) * rmax
                g = kr * (pg - p)
                o_r = 1.0 if g > 1.0 else -1.0 if g < -1.0 else g
                g = kr * (qg - q)
                o_p = 1.0 if g > 1.0 else -1.0 if g < -1.0 else g
                g = -kr * r  # yaw in rate mode, goal 0 rad/s (moveByVelocity's YawMode)
                o_y = 1.0 if g > 1.0 else -1.0 if g < -1.0 else g
                # Mixer.hpp, QuadX: + roll lifts the left rotors, + pitch (ours) the rear
                # ones, + yaw the clockwise ones (front-left, rear-right)
                u0 = throttle + o_r - o_p + o_y
                u1 = throttle - o_r - o_p - o_y
                u2 = throttle + o_r + o_p - o_y
                u3 = throttle - o_r + o_p + o_y
                low = min(u0, u1, u2, u3)
                if low < 0.0:  # lift all by the undershoot
                    u0, u1, u2, u3 = u0 - low, u1 - low, u2 - low, u3 - low
                high = max(u0, u1, u2, u3)
                if high > 1.0:  # scale all down
                    u0, u1, u2, u3 = u0 / high, u1 / high, u2 / high, u3 / high
                u0 = 0.0 if u0 < 0.0 else 1.0 if u0 > 1.0 else u0
                u1 = 0.0 if u1 < 0.0 else 1.0 if u1 > 1.0 else u1
                u2 = 0.0 if u2 < 0.0 else 1.0 if u2 > 1.0 else u2
                u3 = 0.0 if u3 < 0.0 else 1.0 if u3 > 1.0 else u3
            else:
                # the 2026-12-24 body: unscaled gains, the error in the yaw frame, a hover
                # feed-forward with tilt compensation, a held yaw angle
                yaw = atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
                cyaw, syaw = cos(yaw), sin(yaw)
                fwd, left = cyaw * ex + syaw * ey, cyaw * ey - syaw * ex
                pitch_goal = min(max(kv * fwd, -tilt), tilt)
                roll_goal = min(max(-kv * left, -tilt), tilt)
                iz += ez * dt
                throttle = hover / (cos(roll) * cos(pitch)) + kpz * ez + kiz * iz
                pg = min(max(ka * (roll_goal - roll), -rmax), rmax)
                qg = min(max(ka * (pitch_goal - pitch), -rmax), rmax)
                rg = min(max(-ka * yaw, -rmax), rmax)
                o_r, o_p, o_y = kr * (pg - p), kr * (qg - q), kr * (rg - r)
                u0 = min(max(throttle + o_r - o_p - o_y, 0.0), 1.0)
                u1 = min(max(throttle - o_r - o_p + o_y, 0.0), 1.0)
                u2 = min(max(throttle + o_r + o_p + o_y, 0.0), 1.0)
                u3 = min(max(throttle - o_r + o_p - o_y, 0.0), 1.0)
            # -- motors: exact first-order lag over the step ---------------------------------
            m0 += (u0 - m0) * alpha
            m1 += (u1 - m1) * alpha
            m2 += (u2 - m2) * alpha
            m3 += (u3 - m3) * alpha
            thrust = (m0 + m1 + m2 + m3) * tmax
            tx = lev * tmax * (m0 + m2 - m1 - m3)
            ty = lev * tmax * (m2 + m3 - m0 - m1)
            if sf:  # clockwise rotors (front-left, rear-right) turn the body counter-clockwise
                tz = qmax * (m0 + m3 - m1 - m2)
            else:
                tz = qmax * (m1 + m2 - m0 - m3)
            # -- drag, on the airspeed ----------------------------------------------------------
            ax_, ay_, az_ = vx - ux, vy - uy, vz - uz
            if sf:  # per body face, with AirSim's dead band
                bx = r00 * ax_ + r10 * ay_ + r20 * az_
                by = r01 * ax_ + r11 * ay_ + r21 * az_
                bz = r02 * ax_ + r12 * ay_ + r22 * az_
                fx = -dxk * abs(bx) * bx if abs(bx) > band else 0.0
                fy = -dyk * abs(by) * by if abs(by) > band else 0.0
                fz = -dzk * abs(bz) * bz if abs(bz) > band else 0.0
                dx = (r00 * fx + r01 * fy + r02 * fz) / m
                dy = (r10 * fx + r11 * fy + r12 * fz) / m
                dz = (r20 * fx + r21 * fy + r22 * fz) / m
            else:  # per world axis
                dx = -dxk * abs(ax_) * ax_ / m
                dy = -dyk * abs(ay_) * ay_ / m
                dz = -dzk * abs(az_) * az_ / m
            # -- rigid body: semi-implicit Euler ----------------------------------------------
            f = thrust / m
            ax = f * r02 + dx + wx
            ay = f * r12 + dy + wy
            az = f * r22 - GRAVITY + dz + wz
            vx += ax * dt
            vy += ay * dt
            vz += az * dt
            px += vx * dt
            py += vy * dt
            pz += vz * dt
            p += (tx - (izz - iyy) * q * r) / ixx * dt
            q += (ty - (ixx - izz) * p * r) / iyy * dt
            r += (tz - (iyy - ixx) * p * q) / izz * dt
            hx, hy, hz = 0.5 * p * dt, 0.5 * q * dt, 0.5 * r * dt
            qw, qx, qy, qz = (qw - qx * hx - qy * hy - qz * hz, qx + qw * hx + qy * hz - qz * hy,
                              qy + qw * hy + qz * hx - qx * hz, qz + qw * hz + qx * hy - qy * hx)
            n = 1.0 / sqrt(qw * qw + qx * qx + qy * qy + qz * qz)
            qw, qx, qy, qz = qw * n, qx * n, qy * n, qz * n
            if (each is not None and (k % every == 0 or k == steps)
                    and each((px, py, pz), (qw, qx, qy, qz))):
                break
        self.position = [px, py, pz]
        self.velocity = [vx, vy, vz]
        self.quaternion = [qw, qx, qy, qz]
        self.rates = [p, q, r]
        self.motors = [m0, m1, m2, m3]
        self.outputs = [u0, u1, u2, u3]
        self.integral = iz
        return k


#: The controller every quadrotor config recorded before 2026-12-25 flew (their
#: ``drone.quadrotor`` has no ``controller``): such checkpoints evaluate on that body.
LEGACY_CONTROLLER = "passnav-2026-12-24"


@register_body
class Quadrotor(Body):
    """AirSim's generic quad under simple_flight, integrated by :class:`QuadrotorDynamics`.

    Its PyBullet body (the airframe's shape: the body box, two crossed arms and four rotor
    discs) is moved to the integrated pose every ``contact_every`` physics steps and at the
    end of each action, and asked for contacts there; its camera is fixed to the body at
    the front of the body box: it rolls, pitches and yaws with it.
    """

    name = "quadrotor"
    rank = 1
    dagger_preset = "dagger_quad"
    shipped_pilot = "dagger_quad_s2024"
    settings = QuadrotorConfig
    settings_key = "quadrotor"
    tilt_stand_in = False

    @classmethod
    def check(cls, settings: QuadrotorConfig) -> None:
        Airframe.from_config(settings)  # a mass the rotors cannot lift fails here

    @classmethod
    def physics_hz(cls, settings: QuadrotorConfig) -> int:
        return settings.physics_hz

    @classmethod
    def half_extent(cls, settings: QuadrotorConfig) -> tuple[float, float, float]:
        return Airframe.from_config(settings).half_extent

    @classmethod
    def cross_section_radius(cls, settings: QuadrotorConfig) -> float:
        return Airframe.from_config(settings).cross_section_radius

    @classmethod
    def recorded(cls, drone: dict) -> dict:
        """A quadrotor recorded before 2026-12-25 (no ``quadrotor.controller``) flew the
        2026-12-24 body (:data:`LEGACY_CONTROLLER`)."""
        own = dict(drone.get(cls.settings_key) or {})
        if "controller" in own:
            return drone
        return {**drone, cls.settings_key: {**own, "controller": LEGACY_CONTROLLER}}

    @classmethod
    def label(cls, settings: QuadrotorConfig) -> str:
        """``quadrotor`` (simple_flight), or ``quadrotor (2026-12-24 body)``."""
        return cls.name if settings.controller == "simple_flight" else \
            f"{cls.name} (the 2026-12-24 body)"

    @classmethod
    def drag_accel(cls, settings: QuadrotorConfig, velocity, air) -> np.ndarray:
        """The air's share of the drag (3,) m/s^2 on the level airframe flying at
        ``velocity``: the drag on the airspeed less the drag in still air (AirSim's law for
        ``simple_flight``, per face with its dead band)."""
        fr = Airframe.from_config(settings)
        band = settings.drag_dead_band if settings.controller == "simple_flight" else 0.0

        def drag(v):
            return np.array([-k * abs(c) * c if abs(c) > band else 0.0
                             for k, c in zip(fr.drag, v)]) / fr.mass

        v = np.asarray(velocity, float)
        return drag(v - np.asarray(air, float)) - drag(v)

    def __init__(self, drone, client: int):
        super().__init__(drone, client)
        self.dynamics = QuadrotorDynamics(drone.settings.model_copy(
            update={"physics_hz": drone.sim_hz}))

    def shapes(self) -> tuple[int, int, float]:
        """The collision and visual shapes (body frame): the body box, two arms along the
        diagonals (2 cm square) and a rotor disc (a cylinder of the propeller's diameter and
        swept height) at each arm's end, ``rotor_z`` above the centre."""
        import pybullet as pb  # here: importing it prints a banner
        cfg, cid = self.drone.settings, self.cid
        lev = cfg.arm_length * math.sqrt(0.5)
        bx, by, bz = cfg.body_box
        half_turn = [(0.0, 0.0, math.sin(a / 2), math.cos(a / 2)) for a in (math.pi / 4,
                                                                         -math.pi / 4)]
        types = [pb.GEOM_BOX, pb.GEOM_BOX, pb.GEOM_BOX] + [pb.GEOM_CYLINDER] * 4
        halves = [[bx / 2, by / 2, bz / 2]] + [[cfg.arm_length, 0.01, 0.01]] * 2 + [[0, 0, 0]] * 4
        radii = [0.0] * 3 + [cfg.propeller_diameter / 2] * 4
        lengths = [0.0] * 3 + [cfg.propeller_height] * 4
        where = ([[0.0, 0.0, 0.0]] * 3
                 + [[sx * lev, sy * lev, cfg.rotor_z] for sx, sy in ((1, 1), (1, -1), (-1, 1),
                                                                     (-1, -1))])
        turns = [[0.0, 0.0, 0.0, 1.0], *half_turn] + [[0.0, 0.0, 0.0, 1.0]] * 4
        shape = pb.createCollisionShapeArray(types, radii=radii, halfExtents=halves,
                                             lengths=lengths, collisionFramePositions=where,
                                             collisionFrameOrientations=turns, **cid)
        colours = [[0.2, 0.2, 0.25, 1]] * 3 + [[0.9, 0.3, 0.1, 1]] * 4
        visual = pb.createVisualShapeArray(types, radii=radii, halfExtents=halves,
                                           lengths=lengths, rgbaColors=colours,
                                           visualFramePositions=where,
                                           visualFrameOrientations=turns, **cid)
        return shape, visual, cfg.mass

    def reset(self, position, velocity) -> None:
        super().reset(position, velocity)
        self.dynamics.reset(self.position, self.velocity)

    def fly(self, v_cmd, substeps: int, level: int | None, push=None,
            air=None) -> tuple[bool, int]:
        """The dynamics integrate; every ``contact_every`` physics steps and at the last the
        airframe's shape is moved to the pose and asked for contacts with ``level``, unless
        :attr:`clear` says no surface is within reach there (the same contacts, fewer
        queries: most of a flight is between walls)."""
        import pybullet as pb  # here: importing it prints a banner
        body, cid = self.body_id, self.cid
        reset, closest = pb.resetBasePositionAndOrientation, pb.getClosestPoints
        clear = self.clear
        hit = []

        def contact(pos, q) -> bool:
            reset(body, pos, (q[1], q[2], q[3], q[0]), **cid)
            if clear is not None and clear(*pos):  # nothing within reach: no query needed
                return False
            if closest(body, level, 0.0, **cid):
                hit.append(True)
                return True
            return False

        steps = self.dynamics.fly(v_cmd, substeps, push, None if level is None else contact,
                                  air)
        self.position = np.array(self.dynamics.position)
        self.velocity = np.array(self.dynamics.velocity)
        return bool(hit), steps

    @property
    def attitude(self) -> np.ndarray:
        return np.array(self.dynamics.attitude)

    def camera(self, roll: float):
        """At the front of the body box, along the body's x, its up the body's z."""
        pos = self.position
        w, x, y, z = self.dynamics.quaternion
        forward = (1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y))
        up = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]
        nose = self.drone.settings.body_box[0] / 2 + 0.01
        return [pos[i] + nose * forward[i] for i in range(3)], forward, up

    def info(self) -> dict[str, np.ndarray]:
        """``rotor_commands`` (4,): the last motor commands in [0, 1] (front-left,
        front-right, rear-left, rear-right)."""
        return {"rotor_commands": np.array(self.dynamics.outputs)}

    def caption(self) -> str:
        return "roll {:+5.1f} pitch {:+5.1f} deg".format(*np.degrees(self.attitude[:2]))
