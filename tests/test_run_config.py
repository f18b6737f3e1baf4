"""Run configs typed to the bottom, config.yaml round trips, and training-time evaluation that
matches ``passnav eval``."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import torch
from typer.testing import CliRunner

from passnav.algorithms.ppo.settings import PPOConfig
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
    "run.total_timesteps": 64,
    "run.torch_threads": 1,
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
    # run:, then the chosen runner's own section; no other runner's
    assert list(saved)[:2] == ["run", "ppo"] and saved["curriculum"]["kind"] == "none"
    assert "offpolicy" not in saved and "dagger" not in saved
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
        episodes=cfg.eval_episodes, seed=cfg.run.seed + EVAL_SEED_OFFSET, workers=1))
    assert row["eval_success_rate"] == pytest.approx(summary["success"]["mean"])
    assert row["eval_collision_rate"] == pytest.approx(summary["collision"]["mean"])
    assert row["eval_reward_mean"] == pytest.approx(summary["reward"]["mean"], rel=1e-6)
    assert row["eval_length_mean"] == pytest.approx(summary["length"]["mean"])
    assert len({e.level for e in episodes}) >= 2  # seed + k picks different corridors


def test_the_configs_and_the_cli_import_without_pybullet_or_torch():
    """A config is read and a bad option answered before any network exists: the env and
    run configs, the sweep config and the CLI load neither pybullet nor torch (a CLI error
    took ~5 s of torch import before)."""
    code = ("import sys; import passnav.envs.config, passnav.training.config, "
            "passnav.studies.schema, passnav.studies.sweep, passnav.cli; "
            "passnav.training.config.resolve_config('paper'); "
            "bad = [m for m in ('pybullet', 'torch') if m in sys.modules]; "
            "assert not bad, f'imported {bad}'; print('ok')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr


def test_old_checkpoint_configs_with_partial_env_sections_still_load():
    """A run directory written before configs were typed (env: overrides only) resolves."""
    old = {"ppo": {"seed": 3}, "levels": ["levels/main"], "env": {"reward": {"scale": 0.1}}}
    cfg = TrainConfig.model_validate(old)
    assert cfg.env.reward.scale == 0.1 and cfg.env.frame_stack == 3


# ------------------------------------------------------------------ the run: section


def test_what_every_algorithm_shares_is_the_run_section():
    cfg = resolve_config("paper", overrides={"run.seed": 7, "run.total_timesteps": 4096})
    assert (cfg.run.seed, cfg.run.total_timesteps, cfg.run.device) == (7, 4096, "cpu")
    assert "seed" not in cfg.model_dump()["ppo"]
    ppo = PPOConfig.from_run(cfg)  # what the PPO algorithm reads: ppo: with run:'s seed, budget
    assert (ppo.seed, ppo.total_timesteps, ppo.learning_rate) == (7, 4096, 7e-5)
    dagger = resolve_config("dagger_pilot")
    assert (dagger.run.total_timesteps, dagger.run.torch_threads) == (80_000, 1)


def test_old_ppo_run_keys_load_into_run_with_a_notice(tmp_path, capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())  # notices are once per process
    old = tmp_path / "old.yaml"
    old.write_text("ppo: {seed: 31, total_timesteps: 3000, torch_threads: 1, n_epochs: 2}\n")
    cfg = resolve_config("finetune", old)  # the preset's run.total_timesteps is 20000
    assert (cfg.run.seed, cfg.run.total_timesteps, cfg.run.torch_threads) == (31, 3000, 1)
    assert cfg.ppo.n_epochs == 2
    assert "ppo.total_timesteps is now run.total_timesteps" in capsys.readouterr().err
    # a saved config.yaml of the old layout, and old dotted overrides, load the same way
    assert TrainConfig.model_validate({"ppo": {"seed": 9}}).run.seed == 9
    assert resolve_config("paper", overrides={"ppo.seed": 11}).run.seed == 11


def test_a_run_key_given_twice_differently_fails_in_one_line(tmp_path):
    both = tmp_path / "both.yaml"
    both.write_text("ppo: {seed: 1}\nrun: {seed: 2}\n")
    with pytest.raises(ConfigError, match=r"both.yaml: ppo.seed = 1 and run.seed = 2"):
        resolve_config("paper", both)


def test_dagger_refuses_a_device_it_cannot_use():
    with pytest.raises(ConfigError, match=r"run.device = 'tpu0': not a torch device"):
        resolve_config("dagger_pilot", overrides={"run.device": "tpu0"})
    if not torch.cuda.is_available():
        with pytest.raises(ConfigError, match="run.device = 'cuda': no CUDA device"):
            resolve_config("dagger_pilot", overrides={"run.device": "cuda"})
    assert resolve_config("dagger_pilot", overrides={"run.device": "cpu:0"}).run.device == "cpu:0"


def test_a_sweep_moves_old_run_keys_of_its_rows(tmp_path):
    from passnav.studies.grid import expand
    from passnav.studies.schema import SweepConfig

    sweep = SweepConfig.model_validate({"base": {"ppo.torch_threads": 2}, "seeds": [4],
                                        "rows": [{"name": "a", "overrides":
                                                  {"ppo.total_timesteps": 500}}]})
    (spec,) = expand(sweep, tmp_path)
    assert spec.overrides["run.torch_threads"] == 2 and spec.overrides["run.seed"] == 4
    assert spec.overrides["run.total_timesteps"] == 500
    assert not any(k.startswith("ppo.") for k in spec.overrides)


# ------------------------------------------------------------------ runners' own sections


def test_a_config_holds_the_chosen_runner_s_section_and_checks_the_others():
    """Each runner's settings are its own section; another runner's section given with it is
    validated (a typo fails) and dropped, so a sweep's base keys for PPO reach its SAC rows."""
    sac = resolve_config("paper", overrides={"algo": "sac", "ppo.n_epochs": 3})
    assert [k for k in sac.model_dump() if k in ("ppo", "offpolicy", "dagger")] == ["offpolicy"]
    assert sac.settings is sac.offpolicy and sac.env.obs_dtype == "uint8"  # it stores frames
    with pytest.raises(ConfigError, match=r"command line: ppo\.n_epoch = 3: Extra inputs"):
        resolve_config("paper", overrides={"algo": "sac", "ppo.n_epoch": 3})
    with pytest.raises(ConfigError, match=r"command line: nope = 1: Extra inputs"):
        resolve_config("paper", overrides={"nope": 1})
    # the PPO runner's own check; another runner's n_envs is not PPO's business
    with pytest.raises(ConfigError,
                       match=r"ppo\.n_steps \(2048\) must be divisible by run\.n_envs"):
        resolve_config("paper", overrides={"run.n_envs": 3})
    assert resolve_config("dagger_pilot", overrides={"run.n_envs": 3}).run.n_envs == 3


def test_what_dagger_and_sac_read_from_ppo_before_2026_12_24_moves_to_their_own(
        capsys, monkeypatch):
    """DAgger's student log-std and the off-policy rows' size were ppo.log_std_init and
    ppo.n_steps: a config that gives those (and not the new keys) trains as it did."""
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())
    old = {"algo": "dagger", "ppo": {"log_std_init": -1.0, "n_steps": 512, "batch_size": 64}}
    assert TrainConfig.model_validate(old).dagger.log_std_init == -1.0
    sac = TrainConfig.model_validate({**old, "algo": "sac"})
    assert sac.offpolicy.steps_per_row == 512
    err = capsys.readouterr().err
    assert "dagger read ppo.log_std_init before 2026-12-24; it is dagger.log_std_init" in err
    assert "sac read ppo.n_steps before 2026-12-24; it is offpolicy.steps_per_row" in err
    # the new key wins; PPO's defaults (the new keys' defaults) move silently
    given = {**old, "dagger": {"log_std_init": -2.0}}
    assert TrainConfig.model_validate(given).dagger.log_std_init == -2.0
    paper = resolve_config("paper", overrides={"algo": "sac"})
    assert paper.offpolicy.steps_per_row == 2048 and capsys.readouterr().err == ""
    # every committed DAgger and off-policy run loads with what it trained with (a run
    # written since 2026-12-24 holds its own section only: it borrows nothing)
    for path in sorted((REPO / "docs" / "data").rglob("config.yaml")):
        raw = read_yaml(path)
        if raw.get("algo") in ("dagger", "sac", "td3", "ddpg"):
            cfg = TrainConfig.model_validate(raw)
            borrowed = (raw.get("ppo") or {}).get(
                "log_std_init" if cfg.algo == "dagger" else "n_steps")
            mine = cfg.dagger.log_std_init if cfg.algo == "dagger" else \
                cfg.offpolicy.steps_per_row
            assert borrowed in (None, mine), path
