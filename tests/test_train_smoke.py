"""A short real training run on an easy PassageNav level learns something measurable."""

from __future__ import annotations

from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.generator import GeneratorConfig
from passnav.levels.writers import generate_set
from passnav.training.config import resolve_config
from passnav.training.train import train


def test_short_training_beats_random_actions(tmp_path):
    # One wall whose passage is offset to y=+1.2: flying straight or at random mostly
    # collides; steering right gets through.
    levels = tmp_path / "easy"
    generate_set(GeneratorConfig(walls=1, lateral_offset=(1.2, 1.2), vertical_offset=(0, 0),
                                 seed=3), levels, 1, with_map=False)
    cfg = resolve_config("fast", overrides={
        "levels": [str(levels)], "ppo.total_timesteps": 3072, "ppo.n_steps": 512,
        "ppo.batch_size": 128, "ppo.n_epochs": 4, "ppo.learning_rate": 1e-3, "ppo.seed": 1,
        "ppo.torch_threads": 1, "eval_every_updates": 0})
    result = train(cfg, tmp_path / "run", progress=False)
    assert result.global_step == 3072
    kw = dict(levels=str(levels), sets=1, episodes=20, seed=500, workers=1)
    trained, _ = evaluate(EvalRequest(PolicySpec(checkpoint=str(result.final_checkpoint)), **kw))
    rand, _ = evaluate(EvalRequest(PolicySpec(scripted="random"), stochastic=True, **kw))
    assert trained["success"]["mean"] >= rand["success"]["mean"] + 0.3, (trained, rand)
    assert trained["reward"]["mean"] > rand["reward"]["mean"] + 20
