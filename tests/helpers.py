"""Helpers shared by the tests (paths, the ``passnav`` CLI runner); fixtures live in conftest.py.

``tests/conftest.py`` puts this directory on ``sys.path``, so test modules import the helper
modules by their plain names, the same way whether pytest runs from the repository root
(``pytest``, ``python -m pytest``) or on one file (``pytest tests/test_env.py``)::

    from helpers import LEVELS, ROOT
    from rl_toy_env import ToyTargetEnv         # tiny image env for the RL tests

The long tests (more than ~8 s each on a laptop core) are marked ``slow``. Plain ``pytest``
(and ``.ci/run``) runs everything; for the quick subset run::

    .venv/bin/python -m pytest -m "not slow"
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LEVELS = ROOT / "levels"
EXAMPLES = ROOT / "examples" / "levels"


def passnav(*args, cwd=ROOT) -> subprocess.CompletedProcess:
    """Run ``python -m passnav ARGS`` as a user would; capture its output (the timeout guards
    against a hang, not a speed: a loaded CI machine is slow)."""
    env = {**os.environ, "COLUMNS": "200"}
    return subprocess.run([sys.executable, "-m", "passnav", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, env=env, timeout=900)


#: What a committed evaluation reproduces to on another machine (docs/results.md,
#: "Reproducibility"), per 100-episode set of deterministic episodes, with the versions of
#: requirements-lock.txt. torch's CPU kernels round differently on different processors, and a
#: long episode amplifies a 1e-7 difference, so a marginal pilot's near-miss can end the other
#: way. Measured from an Intel CPU (where the results were made) to an AMD EPYC, 29 sets of the
#: five shipped pilots: success and collision rates moved by at most 0.03 (8 sets, all of the
#: two PPO pilots that fly near the walls); where a set's outcomes agreed, its mean reward
#: moved by at most 0.051 and its mean length by 0.01 step.
#: What the dagger_quad pilots shipped before 2026-12-25's faster recipe (issue 47) trained
#: with beside today's preset: the fit in fp32, a validation every round (the preset's are bf16
#: and every 4th round).
QUAD_FP32_RECIPE = {"run.precision": "fp32", "dagger.val_every": 1}
#: What the quadrotor pilots of the 2026-12-24 body (policies/dagger_quad1224_*) trained with
#: beside today's dagger_quad preset: the legacy push, no gusts, the body before simple_flight
#: as AirSim runs it (their recorded configs name no controller: rl.migrations).
QUAD_1224_RECIPE = {**QUAD_FP32_RECIPE, "dagger.wind_max": 1.0, "dagger.gust_max": 0.0,
                    "env.drone.quadrotor.controller": "passnav-2026-12-24"}


def recorded_run_config(policy):
    """A policy file's recorded training config as it trained (its dated migrations)."""
    from passnav.rl.checkpoint import policy_config
    from passnav.rl.migrations import recorded_env
    from passnav.training.config import TrainConfig

    return TrainConfig.model_validate(recorded_env(policy_config(policy)))


CROSS_MACHINE_RATE = 0.03
CROSS_MACHINE_REWARD = 0.1  # where success and collision agree
CROSS_MACHINE_LENGTH = 0.1  # where success and collision agree


def reproduce_first_set(policy, committed, levels) -> dict:
    """Evaluate the first set of ``committed``'s ``levels`` (a ``passnav eval`` JSON) again and
    assert that it agrees with the committed figures to the cross-machine claim above: the
    same number within ``CROSS_MACHINE_RATE`` for success and collision, and, where both
    agree exactly, mean reward and length within ``CROSS_MACHINE_REWARD`` / ``_LENGTH``. (On
    the machine and versions that made the file it is identical, to the bit: that is
    checked by ``test_default_policy.py::test_an_evaluation_is_bit_identical_in_one_process_
    and_across_workers``, not here, since the committed files come from another machine.)

    Returns the summary of that set (success, collision, length, reward).
    """
    from passnav.evaluation.evaluate import EvalRequest, evaluate
    from passnav.evaluation.policies import PolicySpec

    data = json.loads((ROOT / committed).read_text())
    result = next(r for r in data["results"] if r["levels"] == levels)
    # deterministic and clean (a sweep's condition file names no stochastic: it never is)
    assert not data["meta"].get("stochastic", False) and not data["meta"].get("noise", 0.0)
    expected = result["per_set"][0]
    summary, _ = evaluate(EvalRequest(
        PolicySpec(checkpoint=str(ROOT / policy)), str(ROOT / levels), sets=1,
        episodes=result["episodes_per_set"], seed=result["seed"], workers=2,
    ))
    got = summary["per_set"][0]
    where = f"{policy} on {levels}, first set: got {got}, committed {expected}"
    for rate in ("success", "collision"):
        assert abs(got[rate] - expected[rate]) <= CROSS_MACHINE_RATE + 1e-9, where
    if got["success"] == expected["success"] and got["collision"] == expected["collision"]:
        assert abs(got["reward"] - expected["reward"]) <= CROSS_MACHINE_REWARD, where
        assert abs(got["length"] - expected["length"]) <= CROSS_MACHINE_LENGTH, where
    return got


def mirrored_set(out: Path) -> Path:
    """Two one-wall levels, passage at y = +1.2 and y = -1.2; each reset picks one (the PPO
    and DAgger smoke tests: no constant action flies both)."""
    from passnav.levels.generator import GeneratorConfig, layout
    from passnav.levels.writers import write_level

    base = layout(GeneratorConfig(walls=1, lateral_offset=(1.2, 1.2), vertical_offset=(0, 0), seed=3))
    wall = base.walls[0]
    for i, sign in enumerate((1, -1)):
        passage = wall.passage.model_copy(update={"y": sign * wall.passage.y})
        level = base.model_copy(update={"name": f"level_{i:03d}",
                                        "walls": [wall.model_copy(update={"passage": passage})]})
        write_level(level, out / f"level_{i:03d}", with_map=False)
    return out


def load_script(name: str):
    """``scripts/NAME.py`` imported as a module (the scripts are not a package)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
