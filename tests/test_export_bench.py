"""ONNX export parity, the cost benchmark and the robustness sweep on tiny budgets."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from helpers import EXAMPLES

from passnav.evaluation.plots import action_gaussians_png, action_histograms_png, noise_summary_png
from passnav.evaluation.policies import PolicySpec
from passnav.evaluation.robustness import robustness
from passnav.rl.networks import ActorCritic


@pytest.mark.slow
def test_onnx_actor_gives_the_same_actions():
    pytest.importorskip("onnxruntime")
    from passnav.evaluation.export import DeterministicActor, export_onnx, onnx_act, onnx_session

    torch.manual_seed(0)
    policy = ActorCritic(3)
    with torch.no_grad():  # make actions non-trivial (the init keeps them near 0)
        policy.actor_mean[-1].weight.mul_(100)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        session = onnx_session(export_onnx(policy, f"{tmp}/actor.onnx"))
        obs = np.random.default_rng(0).uniform(-1, 1, (8, 1, 50, 150)).astype(np.float32)
        ours = DeterministicActor(policy)(torch.as_tensor(obs)).detach().numpy()
        theirs = onnx_act(session, obs)
    assert np.abs(ours).max() > 0.05
    np.testing.assert_allclose(theirs, ours, atol=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize("obs_dtype", ["float32", "uint8"])
def test_an_onnx_session_flies_the_episodes_the_torch_policy_flies(obs_dtype):
    """onnx_actor is a rollout actor: fly_episodes flies it as it flies the policy, and on
    the states the policy flew it chooses the policy's actions. (The two flights part after
    some steps: float rounding moves a pixel, and the dynamics carry it on.)"""
    pytest.importorskip("onnxruntime")
    import tempfile

    from passnav.envs.passage_nav import PassageNavEnv
    from passnav.envs.rollout import fly_episodes, seeded
    from passnav.evaluation.export import export_onnx, onnx_actor, onnx_session
    from passnav.rl.networks import policy_actor

    torch.manual_seed(1)
    policy = ActorCritic(3)
    with torch.no_grad():  # actions that steer (the init keeps them near 0)
        policy.actor_mean[-1].weight.mul_(20)
    env = PassageNavEnv(level=str(EXAMPLES / "hand_written"), obs_dtype=obs_dtype)
    try:
        ours = fly_episodes(policy_actor(policy), env, seeded(2), record_actions=True,
                            record_observations=True)
        with tempfile.TemporaryDirectory() as tmp:
            act = onnx_actor(onnx_session(export_onnx(policy, f"{tmp}/actor.onnx")))
            theirs = fly_episodes(act, env, seeded(2), record_actions=True)
            on_ours = np.array([act(o, None) for e in ours for o in e.observations])
    finally:
        env.close()
    flown = np.concatenate([e.actions for e in ours])
    assert np.abs(flown).max() > 0.05
    np.testing.assert_allclose(np.clip(on_ours, -1, 1), flown, atol=1e-4)
    assert [e.index for e in theirs] == [0, 1] and all(e.finished for e in theirs)
    np.testing.assert_allclose(theirs[0].actions[0], ours[0].actions[0], atol=1e-4)


@pytest.mark.slow
def test_bench_reports_the_paper_parameter_counts():
    from passnav.evaluation.bench import PAPER, bench_stack

    row = bench_stack(2, calls=20, decisions=20, levels=str(EXAMPLES / "hand_written"),
                      onnx=False)
    assert row["params"] == PAPER[2]["params"]
    assert row["inference_ms"] > 0 and row["decisions_per_s"] > 0 and row["memory_mb"] > 2.8


@pytest.mark.slow
def test_robustness_sweep_and_figures():
    summaries, actions = robustness(PolicySpec(scripted="straight"), str(EXAMPLES / "one_wall"),
                                    [0.0, 0.15], {}, sets=1, episodes=2, workers=1)
    assert [s["noise"] for s in summaries] == [0.0, 0.15]
    assert all(s["success"]["mean"] == 1.0 for s in summaries)  # flying straight ignores noise
    assert actions[0.15].shape[1] == 2 and len(actions[0.15]) == 2 * summaries[1]["length"]["mean"]
    for png in (action_gaussians_png(actions), action_histograms_png(actions),
                noise_summary_png(summaries)):
        assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_noise_outside_unit_interval_is_refused():
    from passnav.core.errors import PassnavError

    with pytest.raises(PassnavError, match="noise"):
        robustness(PolicySpec(scripted="straight"), str(EXAMPLES / "one_wall"), [1.5], {},
                   sets=1, episodes=1)
