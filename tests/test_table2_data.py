"""The committed Table 2 data at the paper's budget (docs/data/table2_100k/, issue 18).

Every committed run trained the full 100k steps in the flight of its config, was evaluated
on main, gen1 and gen2 with 3 sets of 100 episodes, and the committed table is what
:mod:`passnav.studies.compare` makes of the committed runs (``passnav report
experiments/table2/report.yaml``, which also writes summary.* byte for byte).
"""

from __future__ import annotations

import json

import pytest
from helpers import ROOT
from typer.testing import CliRunner

from passnav.cli import app
from passnav.core.files import read_yaml
from passnav.storage.run_record import RunRecord
from passnav.studies.compare import aggregate
from passnav.studies.tables import compare_results, load_report, rows
from passnav.training.config import update_work

DATA = ROOT / "docs" / "data" / "table2_100k"
RESULTS = sorted((DATA / "per_run").glob("*/*/result.json"))
SETS = {"levels/main", "levels/gen1", "levels/gen2"}


def test_there_are_committed_runs():
    assert RESULTS, "no committed Table 2 run"


@pytest.mark.parametrize("path", RESULTS, ids=lambda p: f"{p.parent.parent.name}/{p.parent.name}")
def test_each_run_is_a_full_budget_run_evaluated_3_x_100(path):
    result = json.loads(path.read_text())
    config = read_yaml(path.parent / "config.yaml")
    assert result["status"] == "ok" and result["budget"] == 100_000
    # "steps" is the last metrics row's: PPO logs after each update (100,352 = 49 x 2048); the
    # SB3 runs train exactly 100k and log every 2,048 steps, so their last row is 98,304
    # (a metrics row: ppo.n_steps, or offpolicy.steps_per_row once runners own their settings)
    row = (config.get("ppo") or {}).get("n_steps") or config["offpolicy"]["steps_per_row"]
    assert result["steps"] >= 100_000 - row
    run = config.get("run") or config["ppo"]  # ppo: held the run keys before 2026-12-17
    assert run["total_timesteps"] == 100_000
    assert run["seed"] == result["seed"]
    assert config["env"]["frame_stack"] == result["frame_stack"]
    assert config["algo"] == result["algo"]
    # trained in today's flight (40 Hz, exact gain), not the 240 Hz one before it
    assert config["env"]["drone"]["physics_hz"] == 40
    assert config["env"]["drone"]["response"] == "exact"
    assert {k for k in result["eval"] if ":" not in k} == SETS  # (CONDITION:LEVELS besides)
    for ev in result["eval"].values():
        assert ev["sets"] == 3 and 0.0 <= ev["success_rate"] <= 1.0
    rows = (path.parent / "metrics.csv").read_text().splitlines()
    assert int(rows[-1].split(",")[1]) == result["steps"]  # the last logged global step


def test_the_committed_table_is_the_aggregate_of_the_committed_runs(monkeypatch, tmp_path):
    monkeypatch.chdir(ROOT)  # the report's sources are named from the repository root
    spec, publish, conditions, _ = load_report(ROOT / "experiments" / "table2" / "report.yaml")
    assert publish.as_posix() == "docs/data/table2_100k"
    results = compare_results(rows(spec, None, conditions))
    assert len(results) == len(RESULTS)
    assert {r["row"] for r in results} >= {"paper: PPO-3", "pilot_ppo: PPO-3", "offpolicy: SAC"}
    table = json.loads((DATA / "compare.json").read_text())
    # compared as JSON text: a NaN (a loss SB3 did not log) equals itself there
    assert json.dumps(aggregate(results), sort_keys=True) == json.dumps(table, sort_keys=True)
    r = CliRunner().invoke(app, ["report", "experiments/table2/report.yaml", "--data",
                                 str(tmp_path)])
    assert r.exit_code == 0, r.output
    for name in ("summary.csv", "summary.json", "summary.md", "summary.png", "curves.png",
                 "compare.json", "compare.csv", "compare.md", "compare_curves.png"):
        assert (tmp_path / name).read_bytes() == (DATA / name).read_bytes(), name


def test_the_off_policy_rows_are_the_recipe_and_the_first_rows_are_kept():
    """Issue 24: per_run/offpolicy/ holds the recipe's runs (the critic trains the CNN, the
    shift); per_run/offpolicy_shared_cnn/ the first rows (shared actor-trained CNN, ratio
    1/16: does not learn), kept."""
    for path in sorted((DATA / "per_run" / "offpolicy").glob("*/config.yaml")):
        off = read_yaml(path)["offpolicy"]
        assert (off["encoder"], off["augment"]) == ("critic", "shift"), path
        assert off["train_freq"] in (1, 2, 4)
    assert {p.name for p in (DATA / "per_run" / "offpolicy").iterdir()} >= {"SAC_s2024",
                                                                             "SAC_s2025"}
    for path in sorted((DATA / "per_run" / "offpolicy_shared_cnn").glob("*/config.yaml")):
        off = read_yaml(path)["offpolicy"]
        assert off["train_freq"] == 16 and off["share_features_extractor"] is True, path


def test_the_table_pools_the_rollouts_and_states_the_update_work():
    """Issue 36: the rollout column pools 75-100k (each row weighted by its episodes) with its
    episode count; the update work is batch x gradient steps / train_freq (PPO: its epochs)."""
    metrics = [{"global_step": "74000", "episodes": "10", "success_rate": "1.0"},
               {"global_step": "80000", "episodes": "30", "success_rate": "0.1"},
               {"global_step": "100000", "episodes": "10", "success_rate": "0.6"}]
    record = RunRecord(ROOT, "r", 1, None, {}, metrics, {}, None)
    assert record.pooled_rollout(75_000, 100_000) == (pytest.approx(0.225), 40)
    sac = {"algo": "sac", "offpolicy": {"batch_size": 64, "train_freq": 2, "gradient_steps": 1}}
    assert update_work(sac) == 32
    assert update_work({"algo": "ppo", "ppo": {"n_epochs": 30}}) == 30
    table = json.loads((DATA / "summary.json").read_text())["seeds"]
    row = next(r for r in table if r["name"] == "offpolicy: SAC_ratio2")
    assert row["update_work"] == 32 and row["window_episodes"] == 379
    assert row["window_rollout_success"] == pytest.approx(18 / 379)  # 0.047: the read
    assert round(row["window_ep_length"], 1) == 69.1
