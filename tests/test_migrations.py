"""Each dated conversion of :mod:`passnav.rl.migrations`, on the old layout it converts."""

from __future__ import annotations

import json

import numpy as np
import pytest

from passnav.core.errors import ConfigError, PassnavError
from passnav.rl import migrations as m
from passnav.rl.imitation import AggregateDataset
from passnav.rl.run_folder import RunFolder, RunState


def test_2026_12_15_dagger_generator_moves_to_curriculum_random():
    old = {"algo": "dagger", "dagger": {"rounds": 3, "generator": {"shape": "mixed"}}}
    new = m.moved_generator(old)
    assert new["dagger"] == {"rounds": 3}
    assert new["curriculum"] == {"kind": "random", "random": {"shape": "mixed"}}
    assert m.moved_generator(new) == new  # today's layout is left as it is


def test_2026_12_15_a_sphere_env_without_response_resumes_in_the_old_flight():
    from passnav.sim.drone import LEGACY_FLIGHT

    old = m.recorded_env({"env": {"drone": {"max_speed": 2.0}}})
    assert old["env"]["drone"] == {**LEGACY_FLIGHT, "max_speed": 2.0}
    today = {"env": {"drone": {"response": "exact"}}}
    assert m.recorded_env(today) == today
    assert m.recorded_env({"algo": "ppo"}) == {"algo": "ppo"}


def test_2026_12_17_renamed_presets_load_under_their_new_names():
    assert m.renamed_preset("pilot") == "dagger_pilot"
    assert m.renamed_preset("pilot_ppo") == "ppo_plr"
    assert m.renamed_preset("paper") == "paper"


def test_2026_12_17_ppo_run_keys_move_to_run():
    new = m.moved_to_run({"ppo": {"seed": 7, "n_steps": 64}, "run": {"device": "cpu"}})
    assert new == {"ppo": {"n_steps": 64}, "run": {"device": "cpu", "seed": 7}}
    assert m.canonical_key("ppo.total_timesteps") == "run.total_timesteps"
    assert m.canonical_key("ppo.n_steps") == "ppo.n_steps"
    with pytest.raises(ConfigError, match="give it once"):
        m.moved_to_run({"ppo": {"seed": 7}, "run": {"seed": 8}})


def test_2026_12_17_val_columns_are_read_under_eval_names_too():
    row = m.renamed_columns({"val_success_rate": 0.5, "update": 3})
    assert row == {"val_success_rate": 0.5, "update": 3, "eval_success_rate": 0.5}
    assert m.renamed_columns(None) is None


def test_2026_12_17_an_sb3_run_without_last_json_resumes_from_its_old_files(tmp_path):
    folder = RunFolder(tmp_path)
    folder.checkpoints.mkdir()
    folder.legacy_sb3_update.write_text("12")
    folder.legacy_sb3_best.write_text(json.dumps({"success_rate": 0.9}))
    assert folder.read_run_state(".zip") == RunState(12, 0, {"success_rate": 0.9})


def test_2026_12_17_a_dagger_single_file_aggregate_is_replayed(tmp_path):
    old = AggregateDataset((1, 2, 2), 0.1)
    old.add(np.zeros((8, 1, 2, 2), np.uint8), np.zeros((8, 2), np.float32))
    path = old.save(tmp_path / "dataset.npz")  # two rounds of 4 samples
    new = AggregateDataset((1, 2, 2), 0.1)
    assert m.legacy_dataset(new, path, rounds=3, steps_per_round=4) == 3
    assert new.seen == 8
    with pytest.raises(PassnavError, match="killed between"):
        m.legacy_dataset(AggregateDataset((1, 2, 2), 0.1), path, rounds=1, steps_per_round=4)


def test_2026_12_24_a_runner_takes_what_it_read_from_ppo():
    migrate = m.from_ppo("dagger", "dagger", log_std_init="log_std")
    new = migrate({"algo": "dagger", "ppo": {"log_std_init": -1.0}})
    assert new["dagger"] == {"log_std": -1.0}
    sac = {"algo": "sac", "ppo": {"log_std_init": -1.0}}
    assert migrate(sac) == sac  # another runner's config is its own runner's business
