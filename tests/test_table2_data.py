"""The committed Table 2 data at the paper's budget (docs/data/table2_100k/, issue 18).

Every committed run trained the full 100k steps in the flight of its config, was evaluated
on main, gen1 and gen2 with 3 sets of 100 episodes, and the committed table is what
:mod:`passnav.studies.compare` makes of the committed runs (``experiments/table2/collect.py``).
"""

from __future__ import annotations

import json

import pytest
from helpers import ROOT, load_script

from passnav.core.files import read_yaml
from passnav.studies.compare import aggregate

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
    assert result["steps"] >= 100_000 - config["ppo"]["n_steps"]
    assert config["ppo"]["total_timesteps"] == 100_000
    assert config["ppo"]["seed"] == result["seed"]
    assert config["env"]["frame_stack"] == result["frame_stack"]
    assert config["algo"] == result["algo"]
    # trained in today's flight (40 Hz, exact gain), not the 240 Hz one before it
    assert config["env"]["drone"]["physics_hz"] == 40
    assert config["env"]["drone"]["response"] == "exact"
    assert set(result["eval"]) == SETS
    for ev in result["eval"].values():
        assert ev["sets"] == 3 and 0.0 <= ev["success_rate"] <= 1.0
    rows = (path.parent / "metrics.csv").read_text().splitlines()
    assert int(rows[-1].split(",")[1]) == result["steps"]  # the last logged global step


def test_the_committed_table_is_the_aggregate_of_the_committed_runs():
    collect = load_script("collect", "experiments/table2")
    assert collect.DEST.as_posix() == "docs/data/table2_100k"
    results = collect.committed_results()
    assert len(results) == len(RESULTS)
    table = json.loads((DATA / "compare.json").read_text())
    # compared as JSON text: a NaN (a loss SB3 did not log) equals itself there
    assert json.dumps(aggregate(results), sort_keys=True) == json.dumps(table, sort_keys=True)


def test_the_off_policy_recipe_runs_are_full_runs_and_their_table_is_their_aggregate():
    """docs/data/table2_100k/offpolicy_recipe/ (issue 24): SAC with the recipe, 2 seeds."""
    recipe = DATA / "offpolicy_recipe"
    paths = sorted((recipe / "per_run").glob("*/result.json"))
    assert [p.parent.name for p in paths] == ["SAC_s2024", "SAC_s2025"]
    results = []
    for path in paths:
        r = json.loads(path.read_text())
        config = read_yaml(path.parent / "config.yaml")
        assert r["steps"] == 100_000 and config["algo"] == "sac"
        off = config["offpolicy"]
        assert (off["encoder"], off["augment"], off["train_freq"]) == ("critic", "shift", 4)
        assert set(r["eval"]) == SETS and all(ev["sets"] == 3 for ev in r["eval"].values())
        r["out"] = str(path.parent)
        results.append(r)
    table = json.loads((recipe / "compare.json").read_text())
    assert json.dumps(aggregate(results), sort_keys=True) == json.dumps(table, sort_keys=True)
