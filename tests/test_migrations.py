"""Each dated conversion of :mod:`passnav.rl.migrations`, on the old layout it converts."""

from __future__ import annotations

import json

import numpy as np
import pytest

from passnav.algorithms.dagger import migrations as dm
from passnav.algorithms.dagger.learner import AggregateDataset
from passnav.algorithms.ppo import migrations as pm
from passnav.core.errors import ConfigError, PassnavError
from passnav.rl import migrations as m
from passnav.storage.run_folder import RunFolder, RunState


def test_2026_12_15_dagger_generator_moves_to_curriculum_random():
    old = {"algo": "dagger", "dagger": {"rounds": 3, "generator": {"shape": "mixed"}}}
    new = dm.moved_generator(old)
    assert new["dagger"] == {"rounds": 3}
    assert new["curriculum"] == {"kind": "random", "random": {"shape": "mixed"}}
    assert dm.moved_generator(new) == new  # today's layout is left as it is


def test_2026_12_15_a_sphere_env_without_response_resumes_in_the_old_flight():
    from passnav.sim.drone import LEGACY_FLIGHT

    old = m.recorded_env({"env": {"drone": {"max_speed": 2.0}}})
    assert old["env"]["drone"] == {**LEGACY_FLIGHT, "max_speed": 2.0, "model": "sphere"}
    today = {"env": {"drone": {"model": "sphere", "response": "exact"}}}
    assert m.recorded_env(today) == today
    assert m.recorded_env({"algo": "ppo"}) == {"algo": "ppo"}


def test_2026_12_25_a_recorded_env_without_a_model_flew_the_sphere():
    """The quadrotor is the default body since 2026-12-25; every config recorded before
    named no model when it flew the sphere (and some recorded no drone: at all)."""
    from passnav.sim.drone import DroneConfig, recorded_flight

    for env in ({}, {"drone": {}}, {"drone": {"forward_speed": 0.4}}):
        flown = recorded_flight({**env, "frame_stack": 3})["drone"]
        assert flown["model"] == "sphere"
        assert DroneConfig.model_validate(flown).model == "sphere"
    assert DroneConfig.model_validate({"forward_speed": 0.4}).model == "quadrotor"  # not recorded
    quad = {"drone": {"model": "quadrotor", "quadrotor": {"controller": "simple_flight"}}}
    assert recorded_flight(quad) == quad


def test_2026_12_17_renamed_presets_load_under_their_new_names():
    assert m.renamed_preset("pilot") == "dagger_pilot"
    assert m.renamed_preset("pilot_ppo") == "ppo_plr"
    assert m.renamed_preset("paper") == "paper"


def test_2026_12_17_ppo_run_keys_move_to_run():
    new = pm.moved_to_run({"ppo": {"seed": 7, "n_steps": 64}, "run": {"device": "cpu"}})
    assert new == {"ppo": {"n_steps": 64}, "run": {"device": "cpu", "seed": 7}}
    assert m.canonical_key("ppo.total_timesteps") == "run.total_timesteps"
    assert m.canonical_key("ppo.n_steps") == "ppo.n_steps"
    with pytest.raises(ConfigError, match="give it once"):
        pm.moved_to_run({"ppo": {"seed": 7}, "run": {"seed": 8}})


def test_2026_12_17_val_columns_are_read_under_eval_names_too():
    row = m.renamed_columns({"val_success_rate": 0.5, "update": 3})
    assert row == {"val_success_rate": 0.5, "update": 3, "eval_success_rate": 0.5}
    assert m.renamed_columns(None) is None


def test_2026_12_17_an_sb3_run_without_last_json_resumes_from_its_old_files(tmp_path):
    folder = RunFolder(tmp_path)
    folder.checkpoints.mkdir()
    folder.legacy_sb3_update.write_text("12")
    folder.legacy_sb3_best.write_text(json.dumps({"success_rate": 0.9}))
    assert folder.read_run_state(".zip", m.legacy_run_state) == RunState(
        12, 0, {"success_rate": 0.9})


def test_2026_12_17_a_dagger_single_file_aggregate_is_replayed(tmp_path):
    old = AggregateDataset((1, 2, 2), 0.1)
    old.add(np.zeros((8, 1, 2, 2), np.uint8), np.zeros((8, 2), np.float32))
    path = old.save(tmp_path / "dataset.npz")  # two rounds of 4 samples
    new = AggregateDataset((1, 2, 2), 0.1)
    assert dm.legacy_dataset(new, path, rounds=3, steps_per_round=4) == 3
    assert new.seen == 8
    with pytest.raises(PassnavError, match="killed between"):
        dm.legacy_dataset(AggregateDataset((1, 2, 2), 0.1), path, rounds=1, steps_per_round=4)


def test_2026_12_24_a_runner_takes_what_it_read_from_ppo():
    migrate = pm.from_ppo("dagger", "dagger", log_std_init="log_std")
    new = migrate({"algo": "dagger", "ppo": {"log_std_init": -1.0}})
    assert new["dagger"] == {"log_std": -1.0}
    sac = {"algo": "sac", "ppo": {"log_std_init": -1.0}}
    assert migrate(sac) == sac  # another runner's config is its own runner's business


def test_2026_12_24_n_envs_and_init_move_to_run(capsys, monkeypatch):
    import passnav.core.errors

    monkeypatch.setattr(passnav.core.errors, "_SAID", set())  # notices are once per process
    new = m.shared_to_run({"n_envs": 2, "init": None, "run": {"seed": 7}, "levels": ["x"]})
    assert new == {"levels": ["x"], "run": {"seed": 7, "n_envs": 2, "init": None}}
    assert m.shared_to_run(new) == new  # today's layout is left as it is
    assert "n_envs is now run.n_envs" in capsys.readouterr().err
    assert m.canonical_key("init") == "run.init" and m.canonical_key("n_envs") == "run.n_envs"
    assert m.canonical_key("run.init") == "run.init"
    with pytest.raises(ConfigError, match="n_envs = 2 and run.n_envs = 3: give it once"):
        m.shared_to_run({"n_envs": 2, "run": {"n_envs": 3}})


@pytest.mark.parametrize("run", ["dagger/finetune_s2024", "ablation/plr200_s2024",
                                 "pilot/s2024", "table2_100k/per_run/offpolicy/SAC_s2024"])
def test_2026_12_24_committed_configs_resolve_as_their_new_spelling(run, tmp_path):
    """A committed config.yaml of the old spelling (n_envs, init top-level) and the same file
    spelled today (moved by hand) resolve to the same settings, as a file, as a resumed run's
    config and as dotted overrides."""
    import yaml
    from helpers import ROOT

    from passnav.training.config import TrainConfig, resolve_config, resolve_resume_config

    old = yaml.safe_load((ROOT / "docs/data" / run / "config.yaml").read_text())
    moved = {k: old[k] for k in ("n_envs", "init") if k in old}
    assert "n_envs" in moved
    new = {**{k: v for k, v in old.items() if k not in moved},
           "run": {**(old.get("run") or {}), **moved}}
    today = TrainConfig.model_validate(new)
    assert TrainConfig.model_validate(old) == today
    assert today.run.n_envs == old["n_envs"] and today.run.init == old.get("init")
    for name, data in (("old", old), ("new", new)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "config.yaml").write_text(yaml.safe_dump(data))
    assert resolve_resume_config(tmp_path / "old") == resolve_resume_config(tmp_path / "new")
    assert resolve_config("fast", tmp_path / "old/config.yaml") == resolve_config(
        "fast", tmp_path / "new/config.yaml")
    # the old dotted keys of a command line or a sweep's base land where the new ones do
    assert resolve_config("fast", overrides={"n_envs": 4, "init": "s.pt"}) == resolve_config(
        "fast", overrides={"run.n_envs": 4, "run.init": "s.pt"})


def test_2026_12_25_a_pilot_recorded_without_a_drone_is_reported_as_the_spheres():
    """policies/paper_s2024 recorded no drone: at all; eval must say it trained on the
    sphere (recorded_env reads every checkpoint through recorded_flight)."""
    from helpers import ROOT

    from passnav.evaluation.evaluate import body_note, check_policy_matches

    paper = str(ROOT / "policies/paper_s2024/policy.pt")
    note = body_note(paper, check_policy_matches(paper, {}))
    assert (note["model"], note["trained"]) == ("sphere", "sphere")
    assert "zero-shot" not in note["note"]
