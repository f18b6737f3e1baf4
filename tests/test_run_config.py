"""Run configs typed to the bottom, config.yaml round trips, and training-time evaluation that
matches ``passnav eval``."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from passnav.cli import app
from passnav.core.files import read_yaml
from passnav.curriculum.config import CurriculumSettings, PLRConfig
from passnav.envs.config import EnvConfig
from passnav.evaluation.evaluate import EvalRequest, evaluate
from passnav.evaluation.policies import PolicySpec
from passnav.levels.generator import GeneratorConfig
from passnav.training.config import ConfigError, TrainConfig, resolve_config
from passnav.training.curves import read_metrics
from passnav.training.periodic_eval import EVAL_SEED_OFFSET
from passnav.training.train import train

REPO = Path(__file__).resolve().parents[1]
TINY = {
    "ppo.n_steps": 64,
    "ppo.batch_size": 32,
    "ppo.n_epochs": 1,
    "ppo.total_timesteps": 64,
    "ppo.torch_threads": 1,
    "eval_every_updates": 1,
    "eval_episodes": 3,
    "env.max_steps": 25,
    "levels": [str(REPO / "levels" / "main")],
}


def test_env_and_generator_sections_are_pydantic_models():
    cfg = resolve_config("fast", overrides={"env.reward.scale": 0.1, "curriculum.kind": "plr"})
    assert isinstance(cfg.env, EnvConfig) and cfg.env.reward.scale == 0.1
    assert isinstance(cfg.curriculum.plr, PLRConfig)
    assert isinstance(cfg.curriculum.plr.generator, GeneratorConfig)
    ladder = CurriculumSettings(kind="ladder").ladder
    assert all(isinstance(st.generator, GeneratorConfig) for st in ladder.stages)


@pytest.mark.parametrize("override, field", [
    ({"env.reward.scael": 1.0}, "env.reward.scael"),
    ({"curriculum.kind": "plr", "curriculum.plr.generator.wals": 3},
     "curriculum.plr.generator.wals"),
    ({"curriculum.kind": "ladder",
      "curriculum.ladder": {"stages": [{"name": "a", "generator": {"shap": "cube"}}]}},
     "curriculum.ladder.stages.0.generator.shap"),
])
def test_a_typo_anywhere_fails_at_load_naming_the_field(override, field):
    with pytest.raises(ConfigError, match=field.replace(".", r"\.")):
        resolve_config("paper", overrides=override)


def test_config_yaml_holds_every_field_and_reproduces_the_run(tmp_path):
    overrides = {**TINY, "env.reward.scale": 0.1, "env.frame_stack": 2}
    cfg = resolve_config("fast", overrides=overrides)
    run = tmp_path / "a"
    train(cfg, run, progress=False)
    saved = read_yaml(run / "config.yaml")
    # every field, fully resolved: the dump of the model, not the overrides
    assert saved == cfg.model_dump(mode="json")
    assert saved["env"]["camera"]["width"] == 50 and "noise" in saved["env"]
    assert saved["curriculum"]["kind"] == "none" and "offpolicy" in saved
    # --config RUN/config.yaml gives the same config whatever the preset
    for preset in ("paper", "fast"):
        assert resolve_config(preset, run / "config.yaml") == cfg
    # and through the CLI the new run writes the same config.yaml, byte for byte
    result = CliRunner().invoke(app, ["train", "--config", str(run / "config.yaml"),
                                      "--out", str(tmp_path / "b"), "--no-progress"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "b" / "config.yaml").read_text() == (run / "config.yaml").read_text()


def test_training_evaluation_is_the_figure_passnav_eval_prints(tmp_path):
    """best.pt is chosen by the same episode runner and seeding as `passnav eval`."""
    cfg = resolve_config("fast", overrides=TINY)
    run = tmp_path / "run"
    result = train(cfg, run, progress=False)
    row = read_metrics(run / "metrics.csv")[-1]
    summary, episodes = evaluate(EvalRequest(
        PolicySpec(str(result.final_checkpoint)), str(REPO / "levels" / "main"), sets=1,
        episodes=cfg.eval_episodes, seed=cfg.ppo.seed + EVAL_SEED_OFFSET, workers=1))
    assert row["eval_success_rate"] == pytest.approx(summary["success"]["mean"])
    assert row["eval_collision_rate"] == pytest.approx(summary["collision"]["mean"])
    assert row["eval_reward_mean"] == pytest.approx(summary["reward"]["mean"], rel=1e-6)
    assert row["eval_length_mean"] == pytest.approx(summary["length"]["mean"])
    assert len({e.level for e in episodes}) >= 2  # seed + k picks different corridors


def test_the_env_config_imports_without_pybullet():
    code = ("import sys; import passnav.envs.config, passnav.training.config; "
            "assert 'pybullet' not in sys.modules, 'pybullet imported'; print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr


def test_old_checkpoint_configs_with_partial_env_sections_still_load():
    """A run directory written before configs were typed (env: overrides only) resolves."""
    old = {"ppo": {"seed": 3}, "levels": ["levels/main"], "env": {"reward": {"scale": 0.1}}}
    cfg = TrainConfig.model_validate(old)
    assert cfg.env.reward.scale == 0.1 and cfg.env.frame_stack == 3
