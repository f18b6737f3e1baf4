"""The quadrotor: a 6-DoF rigid body with four rotors and a cascaded velocity controller.

The airframe is AirSim's default multirotor, the one the paper flew (``setupFrameGenericQuad``
in AirSim's ``MultiRotorParams.hpp``, the rotor of ``RotorParams.hpp``; read from AirSim's
public source, microsoft/AirSim): a 1 kg QuadX on an F450 frame with GWS 9x5 propellers.
Every figure is cited where :class:`QuadrotorConfig` declares it.

Frames (the level's, docs/environment.md): world x forward along the corridor, y to the left,
z up, gravity along -z. The body frame is forward-left-up; its orientation is the unit
quaternion ``(w, x, y, z)`` from body to world; ``attitude`` is (roll, pitch, yaw), ZYX Euler
angles, rad, each right-handed about its axis: a positive roll raises the left side and tilts
the thrust toward -y (right), a positive pitch lowers the nose and tilts it toward +x.

Rotors (body frame, QuadX, arms at 45 deg): 0 front-left (+x, +y), 1 front-right (+x, -y),
2 rear-left (-x, +y), 3 rear-right (-x, -y), all ``rotor_z`` above the centre of mass. 0 and
3 turn counter-clockwise seen from above, 1 and 2 clockwise (AirSim's QuadX pattern).

The controller stands in for AirSim's ``moveByVelocity`` through its built-in flight
controller ``simple_flight`` (``firmware/Params.hpp``): a cascade of proportional loops,

    velocity error (m/s) --P 0.2--> roll / pitch goal (rad, capped at pi / 5.5)
    angle error (rad)    --P 2.5--> body-rate goal (rad/s, capped at 2.5)
    rate error (rad/s)   --P 0.25-> motor output differential (of the [0, 1] motor range)

and a vertical velocity loop (P 2.0, I 2.0, in throttle per m/s) on top of the hover
throttle, which is divided by ``cos(roll) cos(pitch)`` so that a tilt keeps its height. The
four motor outputs are clipped to [0, 1] (rotor saturation), low-pass filtered (the motor's
time constant) and give each rotor's thrust and reaction torque linearly, as AirSim's
``RotorActuator`` does. Yaw is held at 0.

Integration (:meth:`QuadrotorDynamics.fly`): every physics step of ``1 / physics_hz`` s the
controller reads the true state (no estimator noise), the motors follow their outputs exactly
(a first-order lag integrated in closed form), and the rigid body is advanced by semi-implicit
Euler (velocity, then position; body rate, then the quaternion, renormalised). Plain Python
floats: numpy's per-call cost would triple a step's. The rate was chosen by measurement
(``benchmarks/quadrotor_rate.py``): the lowest rate whose flight stays within 1 cm of a
4 kHz reference after every action of a random flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pydantic import Field

from passnav.core.models import StrictModel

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
        "1.3 / 4); drag = 0.5 rho C_d A |v| v per world axis, A the body box's and the rotor "
        "cylinders' area across that axis.")
    # -- controller (simple_flight Params.hpp) --------------------------------------------------
    velocity_gain: float = Field(
        0.2, gt=0, description="Roll/pitch goal per m/s of horizontal velocity error, rad "
        "(simple_flight velocity P 0.2).")
    max_tilt: float = Field(
        math.pi / 5.5, gt=0, lt=math.pi / 2,
        description="Roll and pitch goal limit, rad (simple_flight: pi / 5.5, 32.7 deg).")
    angle_gain: float = Field(
        2.5, gt=0, description="Body-rate goal per rad of angle error, 1/s (simple_flight "
        "angle-level P 2.5).")
    max_rate: float = Field(
        2.5, gt=0, description="Body-rate goal limit, rad/s (simple_flight: 2.5).")
    rate_gain: float = Field(
        0.25, gt=0, description="Motor output differential per rad/s of rate error "
        "(simple_flight angle-rate P 0.25).")
    vertical_p: float = Field(
        2.0, ge=0, description="Throttle per m/s of vertical velocity error (simple_flight "
        "velocity P on z, 2.0).")
    vertical_i: float = Field(
        2.0, ge=0, description="Throttle per m of integrated vertical velocity error "
        "(simple_flight velocity I on z, 2.0): it holds height against a disturbance.")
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
    drag: tuple[float, float, float]  # 0.5 rho C_d A per world axis, kg/m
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
        side = 4 * d * cfg.propeller_height  # four propeller cylinders seen from the side
        disc = 4 * math.pi * d * d / 4  # four rotor discs seen from above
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
    """The quadrotor's state and its flight under the cascaded controller.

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
        self.reset((0.0, 0.0, 2.0), (0.0, 0.0, 0.0))

    def reset(self, position, velocity) -> None:
        """Level, not rotating, motors at hover, the vertical integral empty."""
        self.position = [float(c) for c in position]
        self.velocity = [float(c) for c in velocity]
        self.quaternion = [1.0, 0.0, 0.0, 0.0]
        self.rates = [0.0, 0.0, 0.0]
        h = self.frame.hover_throttle
        self.motors = [h, h, h, h]
        self.outputs = [h, h, h, h]
        self.integral = 0.0

    @property
    def attitude(self) -> tuple[float, float, float]:
        """(roll, pitch, yaw), rad."""
        return quaternion_to_euler(*self.quaternion)

    def fly(self, v_cmd, steps: int, wind=None, each=None) -> int:
        """Hold velocity command ``v_cmd`` (3,) m/s for ``steps`` physics steps.

        ``wind`` (3,) is a disturbance acceleration, m/s^2: the force ``mass * wind`` acts on
        the body. ``each(position, quaternion) -> bool`` is called after every
        ``contact_every``-th step and the last (the collision check); a True stops the
        flight. Returns the steps run.
        """
        cfg, fr, dt = self.cfg, self.frame, self.dt
        m, (ixx, iyy, izz), lev = fr.mass, fr.inertia, fr.lever
        tmax, qmax, hover = fr.max_thrust, fr.max_torque, fr.hover_throttle
        dxk, dyk, dzk = fr.drag
        kv, tilt, ka, rmax, kr = (cfg.velocity_gain, cfg.max_tilt, cfg.angle_gain, cfg.max_rate,
                                  cfg.rate_gain)
        kpz, kiz, alpha = cfg.vertical_p, cfg.vertical_i, self._alpha
        every = cfg.contact_every
        cx, cy, cz = (float(c) for c in v_cmd)
        wx, wy, wz = (0.0, 0.0, 0.0) if wind is None else (float(c) for c in wind)
        px, py, pz = self.position
        vx, vy, vz = self.velocity
        qw, qx, qy, qz = self.quaternion
        p, q, r = self.rates
        m0, m1, m2, m3 = self.motors
        iz = self.integral
        atan2, asin, cos, sin, sqrt = math.atan2, math.asin, math.cos, math.sin, math.sqrt
        k = 0
        for k in range(1, steps + 1):  # noqa: B007 (k is returned)
            # -- the controller reads the state --------------------------------------------
            roll = atan2(2.0 * (qw * qx + qy * qz), 1.0 - 2.0 * (qx * qx + qy * qy))
            s = 2.0 * (qw * qy - qz * qx)
            pitch = asin(1.0 if s > 1.0 else -1.0 if s < -1.0 else s)
            yaw = atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
            cyaw, syaw = cos(yaw), sin(yaw)
            ex, ey = cx - vx, cy - vy
            fwd, left = cyaw * ex + syaw * ey, cyaw * ey - syaw * ex  # the error, yaw frame
            pitch_goal = min(max(kv * fwd, -tilt), tilt)
            roll_goal = min(max(-kv * left, -tilt), tilt)
            ez = cz - vz
            iz += ez * dt
            throttle = hover / (cos(roll) * cos(pitch)) + kpz * ez + kiz * iz
            pg = min(max(ka * (roll_goal - roll), -rmax), rmax)
            qg = min(max(ka * (pitch_goal - pitch), -rmax), rmax)
            rg = min(max(-ka * yaw, -rmax), rmax)
            o_r, o_p, o_y = kr * (pg - p), kr * (qg - q), kr * (rg - r)
            # mixer (QuadX): + roll lifts the left rotors, + pitch the rear ones, + yaw speeds
            # up the clockwise rotors (their reaction turns the body counter-clockwise)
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
            tz = qmax * (m1 + m2 - m0 - m3)
            # -- rigid body: semi-implicit Euler ----------------------------------------------
            f = thrust / m
            ax = f * 2.0 * (qx * qz + qw * qy) - dxk * abs(vx) * vx / m + wx
            ay = f * 2.0 * (qy * qz - qw * qx) - dyk * abs(vy) * vy / m + wy
            az = f * (1.0 - 2.0 * (qx * qx + qy * qy)) - GRAVITY - dzk * abs(vz) * vz / m + wz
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
        self.outputs = [u0, u1, u2, u3] if steps else self.outputs
        self.integral = iz
        return k
