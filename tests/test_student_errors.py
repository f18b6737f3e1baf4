"""passnav.analysis.student (``passnav analyze student``): the flight phases and the
per-phase gain."""

from __future__ import annotations

import numpy as np
from helpers import mirrored_set

from passnav.analysis import student as se
from passnav.envs.passage_nav import PassageNavEnv


def test_the_gain_is_the_slope_of_the_students_lateral_action_on_the_label():
    rng = np.random.default_rng(0)
    labels = rng.uniform(-1, 1, (200, 2))
    half = [("approach", 0.5 * y, y) for y in labels[:100]]  # steers half as hard
    anti = [("blend", -y, y) for y in labels[100:]]  # against its label
    out = se.summary(half + anti)
    assert abs(out["approach"]["gain"] - 0.5) < 1e-9 and abs(out["blend"]["gain"] + 1) < 1e-9
    assert set(out) == {"approach", "blend"}
    assert abs(out["approach"]["share"] - 0.5) < 1e-9
    assert abs(sum(r["share_of_error"] for r in out.values()) - 1.0) < 1e-3


def test_the_phases_follow_the_drone_along_a_corridor(tmp_path):
    env = PassageNavEnv(level=mirrored_set(tmp_path), config={"randomize_start": False})
    env.reset(seed=0, options={"level": 0})
    u = env.unwrapped
    w = u.level.walls[0]
    entry, reach = w.x - w.thickness / 2, u.config.drone.half_extent[0]
    cases = [(entry - 3.0, 0, "approach"), (entry - 1.0, 0, "near"), (w.x - 0.01, 0, "in next slab"),
             (w.x + 0.05, 1, "passed slab"), (w.x + w.thickness / 2 + reach + 0.5, 1, "blend"),
             (w.x + w.thickness / 2 + reach + 1.5, 1, "approach")]
    for x, passed, want in cases:
        u.world.reset_drone(np.array([x, w.passage.y, w.passage.z]), np.array([0.4, 0, 0]))
        u._passed = passed
        assert se.phase(u) == want, (x, want)
    env.close()
