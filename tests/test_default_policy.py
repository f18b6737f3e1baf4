"""The default policy of demo, eval, robustness / noise-test and export is the shipped pilot of
the default body (the quadrotor): the `dagger_quad` recipe (what `passnav train --curriculum`
runs) of the seed the seed rule picks, trained on today's default body; it flies
levels/main. The sphere flies its own shipped pilot, the `dagger_pilot` recipe's."""

from __future__ import annotations

import pytest
from helpers import QUAD_FP32_RECIPE, ROOT, reproduce_first_set

from passnav.cli import DEFAULT_POLICY, PAPER_POLICY
from passnav.cli.common import body_pilot, shipped_policy
from passnav.envs.config import EnvConfig
from passnav.rl.checkpoint import policy_config
from passnav.training.config import TrainConfig, resolve_config, resolve_run
from passnav.training.selection import pick_run

#: A floor for the default pilot on levels/main on a small budget, against regressions: the
#: default pilot flies every one of main's 300 committed episodes (3 x 100), so the first
#: 100 must reach the issue's 0.99 (docs/results.md, "The quadrotor pilot on the faithful
#: body").
MAIN_BAR = 0.99
#: The sphere's shipped pilot (the default until 2026-12-25).
SPHERE_POLICY = shipped_policy("dagger_s2025")


def test_the_default_policy_is_the_default_bodys_recipe_of_the_picked_seed():
    seed, _, _ = pick_run(sorted((ROOT / "docs/data/quadrotor_faithful/confirm").glob("s[0-9]*")))
    assert DEFAULT_POLICY.parent.name == f"dagger_quad_s{seed}"
    saved = TrainConfig.model_validate(policy_config(DEFAULT_POLICY))
    # the recipe of its day: today's with the fit in fp32 and a validation every round
    want = resolve_run(None, None, {"curriculum.kind": "random", "run.seed": seed,
                                    **QUAD_FP32_RECIPE})
    assert saved.model_dump(exclude={"offpolicy"}) == want.model_dump(exclude={"offpolicy"})
    # trained on today's default body, as it is
    assert saved.env.drone.model == "quadrotor"
    assert policy_config(DEFAULT_POLICY)["env"]["drone"] == EnvConfig().drone.model_dump()
    # the checkout's policies/ folder holds the same file as the package data
    assert (ROOT / "policies" / DEFAULT_POLICY.parent.name / "policy.pt").resolve() \
        == DEFAULT_POLICY.resolve()


def test_each_body_flies_its_own_shipped_pilot():
    assert body_pilot(None) == body_pilot("quadrotor") == DEFAULT_POLICY
    assert body_pilot("sphere") == SPHERE_POLICY
    assert policy_config(SPHERE_POLICY)["env"]["drone"].get("model", "sphere") == "sphere"


def test_the_sphere_policy_is_a_pilot_of_the_sphere_recipe():
    raw = policy_config(SPHERE_POLICY)
    # trained before 2026-12-15, in the 240 Hz flight (no drone.response): evaluated in it
    assert raw["env"]["drone"]["physics_hz"] == 240 and "response" not in raw["env"]["drone"]
    saved = TrainConfig.model_validate(raw)
    want = resolve_config("dagger_pilot", overrides={"run.seed": saved.run.seed,
                                              "env.drone.physics_hz": 240})
    # the off-policy baselines' settings (unused by DAgger) have changed since it was trained
    assert saved.model_dump(exclude={"offpolicy"}) == want.model_dump(exclude={"offpolicy"})
    assert SPHERE_POLICY.parent.name.endswith(f"_s{saved.run.seed}")
    assert (ROOT / "policies" / SPHERE_POLICY.parent.name / "policy.pt").resolve() \
        == SPHERE_POLICY.resolve()


def test_the_paper_preset_pilot_is_still_shipped_and_is_table_1():
    saved = TrainConfig.model_validate(policy_config(PAPER_POLICY))
    assert saved.ppo == resolve_config("paper").ppo


@pytest.mark.slow
def test_the_default_policy_flies_main_on_a_small_budget():
    """First 100 episodes of main (seed 0): the committed 10 x 100 evaluation's first set, to
    the cross-machine claim (helpers.CROSS_MACHINE_RATE: it was made on another CPU), and at
    least MAIN_BAR."""
    got = reproduce_first_set(DEFAULT_POLICY, ROOT / "policies" / DEFAULT_POLICY.parent.name
                              / "eval_3x100.json", "levels/main")
    assert got["success"] >= MAIN_BAR
    sphere = reproduce_first_set(SPHERE_POLICY, ROOT / "policies" / SPHERE_POLICY.parent.name
                                 / "eval_10x100.json", "levels/main")
    assert sphere["success"] >= MAIN_BAR


@pytest.mark.slow
def test_an_evaluation_is_bit_identical_in_one_process_and_across_workers(monkeypatch):
    """On one machine and one set of versions an evaluation is reproducible to the bit: the
    same episodes twice in one process, and spread over two worker processes, give the same
    reward, length and outcome, episode by episode (a seed other than 0: episode k is
    seeded seed + k)."""
    import passnav.evaluation.evaluate as evaluation
    from passnav.evaluation.evaluate import EvalRequest, evaluate
    from passnav.evaluation.policies import PolicySpec

    monkeypatch.setattr(evaluation, "MIN_EPISODES_PER_WORKER", 1)  # really use 2 processes
    base = dict(spec=PolicySpec(checkpoint=str(DEFAULT_POLICY)), levels=str(ROOT / "levels/gen2"),
                sets=1, episodes=4, seed=7)

    def outcomes(workers):
        _, episodes = evaluate(EvalRequest(workers=workers, **base))
        return [(e.index, e.level, e.reward, e.length, e.success, e.collision) for e in episodes]

    once = outcomes(1)
    assert once == outcomes(1) == outcomes(2)
    assert [e[0] for e in once] == [0, 1, 2, 3]
    other = dict(base, seed=8)
    _, shifted = evaluate(EvalRequest(workers=1, **other))
    # seed 8's episode k is seed 7's episode k + 1: the same seed reaches the same episode
    assert [(e.level, e.reward) for e in shifted[:3]] == [(e[1], e[2]) for e in once[1:]]


@pytest.mark.slow
def test_a_float64_evaluation_does_not_depend_on_the_cpu_kernels():
    """``--precision float64``: the same episodes, bit for bit, whether torch runs its AVX2 /
    AVX-512 kernels or its plain ones (ATEN_CPU_CAPABILITY=default, oneDNN held to SSE4.1,
    numpy's SIMD paths off): a stand-in for another CPU (docs/results.md,
    "Reproducibility")."""
    import os
    import subprocess
    import sys

    code = ("import json; from passnav.evaluation.evaluate import EvalRequest, evaluate; "
            "from passnav.evaluation.policies import PolicySpec; "
            f"_, eps = evaluate(EvalRequest(PolicySpec(checkpoint={str(DEFAULT_POLICY)!r}, "
            "precision='float64'), 'levels/gen2', sets=1, episodes=3, seed=5, workers=1)); "
            "print(json.dumps([[e.reward, e.length, e.success] for e in eps]))")

    def run(**env):
        r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                           text=True, env={**os.environ, **env}, timeout=300)
        assert r.returncode == 0, r.stderr
        return r.stdout.strip().splitlines()[-1]

    assert run() == run(ATEN_CPU_CAPABILITY="default", ONEDNN_MAX_CPU_ISA="SSE41",
                        NPY_DISABLE_CPU_FEATURES="AVX2 FMA3 F16C AVX")


@pytest.mark.parametrize("drone, pilot, trained", [(None, "dagger_quad_s2024", "quadrotor"),
                                                    ("sphere", "dagger_s2025", "sphere")])
def test_eval_without_policy_flies_the_bodys_own_pilot(drone, pilot, trained, tmp_path,
                                                       monkeypatch):
    import json

    from typer.testing import CliRunner

    from passnav.cli import app

    monkeypatch.chdir(ROOT)
    args = ["eval", "--levels", "levels/main", "--sets", "1", "--episodes", "1", "--workers",
            "1", "--out", str(tmp_path / "e"), *(["--drone", drone] if drone else [])]
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 0, r.output
    meta = json.loads((tmp_path / "e.json").read_text())["meta"]
    assert f"/{pilot}/" in meta["policy"]
    assert meta["drone_model"] == meta["trained_drone_model"] == trained  # its own, no zero-shot
