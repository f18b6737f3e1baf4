"""Bodies as classes behind one registry: a third body registered in this one module flies
through ``passnav eval`` and the env, with no change anywhere else; wind as air speed on the
CLI, in the JSON and in the env."""

from __future__ import annotations

import json

import numpy as np
import pybullet as pb
import pytest
from helpers import LEVELS, ROOT, passnav
from test_cli_train_eval import one_line_error
from typer.testing import CliRunner

from passnav.cli import app
from passnav.core.errors import PassnavError
from passnav.core.models import StrictModel
from passnav.envs.passage_nav import PassageNavEnv
from passnav.sim.bodies import BODIES, Body, body_names, register_body
from passnav.sim.drone import DroneConfig


class PointSettings(StrictModel):
    radius: float = 0.2


class PointBody(Body):
    """A kinematic point with a collision ball: its velocity is the command, at once."""

    name = "point"
    settings = PointSettings
    settings_key = "point"

    @classmethod
    def physics_hz(cls, settings):
        return 20

    @classmethod
    def half_extent(cls, settings):
        return (settings.radius,) * 3

    @classmethod
    def cross_section_radius(cls, settings):
        return settings.radius

    def shapes(self):
        r = self.drone.settings.radius
        return (pb.createCollisionShape(pb.GEOM_SPHERE, radius=r, **self.cid),
                pb.createVisualShape(pb.GEOM_SPHERE, radius=r, **self.cid), 0.1)

    def reset(self, position, velocity):
        self.position = np.asarray(position, float).copy()
        self.velocity = np.asarray(velocity, float).copy()

    def fly(self, v_cmd, substeps, level, push=None, air=None):
        dt = 1.0 / self.drone.sim_hz
        self.velocity = np.asarray(v_cmd, float) + (0.0 if air is None else 0.1 * air)
        for k in range(1, substeps + 1):
            self.position = self.position + self.velocity * dt
            pb.resetBasePositionAndOrientation(self.body_id, self.position.tolist(),
                                               [0, 0, 0, 1], **self.cid)
            if level is not None and pb.getClosestPoints(self.body_id, level, 0.0, **self.cid):
                return True, k
        return False, substeps

    @property
    def attitude(self):
        return np.zeros(3)

    def camera(self, roll):
        return ([self.position[0] + 0.3, self.position[1], self.position[2]], (1.0, 0.0, 0.0),
                [0.0, 0.0, 1.0])


@pytest.fixture
def point_body():
    register_body(PointBody)
    yield PointBody
    BODIES.pop(PointBody.name)


def test_a_registered_body_is_a_choice_everywhere_and_its_settings_are_its_own(point_body):
    assert body_names() == ["sphere", "quadrotor", "point"]
    drone = DroneConfig(model="point", point={"radius": 0.15})
    assert drone.settings == PointSettings(radius=0.15) and drone.point.radius == 0.15
    assert drone.cross_section_radius == 0.15 and drone.sim_hz == 20
    assert drone.model_dump()["point"] == {"radius": 0.15}
    with pytest.raises(ValueError, match="radius: 0.3 is a sphere setting; the point has none"):
        DroneConfig(model="point", radius=0.3)
    with pytest.raises(ValueError, match="point: settings of the point, but model is sphere"):
        DroneConfig(model="sphere", point={"radius": 0.1})
    assert DroneConfig(point={"radius": 0.1}).model == "point"  # the body whose settings it gives


def test_a_third_body_flies_through_passnav_eval(point_body, tmp_path, monkeypatch):
    monkeypatch.chdir(ROOT)
    r = CliRunner().invoke(app, ["eval", "--drone", "point", "--levels", "levels/main",
                                 "--sets", "1", "--episodes", "2", "--workers", "1",
                                 "--out", str(tmp_path / "e")])
    assert r.exit_code == 0, r.output
    # no --policy and no shipped pilot of its own: the default body's pilot, zero-shot
    assert "point (trained on the quadrotor: zero-shot)" in " ".join(r.output.split())
    report = json.loads((tmp_path / "e.json").read_text())
    assert report["meta"]["drone_model"] == "point"
    assert report["meta"]["drone"] == {"forward_speed": 0.4, "max_lateral_speed": 0.6,
                                       "max_vertical_speed": 0.6, "action_duration": 0.5,
                                       "model": "point"}  # its own settings: defaults
    assert report["results"][0]["length"]["mean"] > 10  # it flew


def test_the_env_flies_the_body_it_is_given(point_body):
    env = PassageNavEnv(str(LEVELS / "main" / "level_000"), config={"drone": {"model": "point"}})
    _, info = env.reset(seed=5)
    x0 = info["position"][0]
    _, _, _, _, info = env.step(np.array([1.0, 0.0]))
    # kinematic: 0.5 s at (0.4, 0.6, 0) m/s, to the metre
    np.testing.assert_allclose(info["position"][:2] - [x0, info["position"][1] - 0.3],
                               [0.2, 0.3], atol=1e-9)
    np.testing.assert_allclose(info["velocity"], [0.4, 0.6, 0.0])
    env.close()


def test_eval_gust_runs_on_the_quadrotor_and_its_json_records_speed_and_body(tmp_path,
                                                                            monkeypatch):
    monkeypatch.chdir(ROOT)
    pilot = ROOT / "policies" / "dagger_quad1224_s2024" / "policy.pt"
    r = CliRunner().invoke(app, ["eval", "--drone", "quadrotor", "--gust", "8", "--policy",
                                 str(pilot), "--levels", "levels/main", "--sets", "1",
                                 "--episodes", "2", "--workers", "1", "--out",
                                 str(tmp_path / "g")])
    assert r.exit_code == 0, r.output
    said = " ".join(r.output.split())
    assert "gusts 8 m/s" in said and "quadrotor (the 2026-12-24 body)" in said
    meta = json.loads((tmp_path / "g.json").read_text())["meta"]
    assert meta["gust_speed"] == 8.0 and meta["drone_model"] == "quadrotor"
    # the pilot trained on the 2026-12-24 body flies it (its dated migration)
    assert meta["drone"]["quadrotor"]["controller"] == "passnav-2026-12-24"
    assert meta["body"] == "quadrotor (the 2026-12-24 body)"


def test_gust_options_refuse_bad_input_in_one_line():
    one_line_error(passnav("eval", "--gust", "-1", "--sets", "1", "--episodes", "1"),
                   "--gust", "-1")
    one_line_error(passnav("eval", "--gust", "5", "--wind", "1", "--sets", "1",
                           "--episodes", "1"), "--gust", "two wind models")
    with pytest.raises(PassnavError, match="gust_speed: 5 m/s and wind_accel 1 m/s.2 are two"):
        PassageNavEnv(str(LEVELS / "main" / "level_000"),
                      config={"disturbances": {"gust_speed": 5.0, "wind_accel": 1.0}})


def test_gusts_in_m_s_draw_as_the_push_does_and_cost_the_quadrotor_more_when_stronger():
    """The same gust law (the same draws) for either wind; a stronger air speed moves the
    quadrotor further off the calm path."""
    def path(disturbances):
        env = PassageNavEnv(str(LEVELS / "main" / "level_000"),
                            config={"drone": {"model": "quadrotor"},
                                    "disturbances": disturbances, "randomize_start": False})
        env.reset(seed=6)
        ys, gusts = [], []
        for _ in range(24):
            _, _, term, _, info = env.step(np.zeros(2))
            ys.append(info["position"][1])
            gusts.append(env._gust.copy())
            if term:
                break
        env.close()
        return np.array(ys), np.array(gusts)

    calm, _ = path({})
    five, g5 = path({"gust_speed": 5.0})
    ten, g10 = path({"gust_speed": 10.0})
    push, gp = path({"wind_accel": 1.0})
    n = min(len(calm), len(five), len(ten), len(push))
    np.testing.assert_allclose(g10[:n], 2 * g5[:n])  # the same draws, scaled by the peak
    np.testing.assert_allclose(gp[:n], g5[:n] / 5.0)
    assert np.abs(g5[:n]).max() > 1.0  # a gust blew
    off5, off10 = (np.abs(p[:n] - calm[:n]).max() for p in (five, ten))
    assert 0 < off5 < off10
